/*---------------------------------------------------------------------------*\
  ddaFoam: a user's velocity law and shear profile, in a library of their
  own that a case loads with libs (...) (tests/userModels)
-------------------------------------------------------------------------------
Description
    velocityModel constantCoefficients: drag and lift of the form
    F = C rho_f u*^2 d^2 (C_D = 2, C_L = 0.5), so that the rolling and
    lifting thresholds of a grain on two grains are known in closed form:
    theta_rolling = (pi/6)/(C_L + C_D tan 60 deg), theta_lifting =
    (pi/6)/C_L, the same at every d.

    shear profile doubled: u* = 2 u*_0 over the whole heap (leeFactor on
    the lee face), so that a heap's threshold u*_0 is half the one under
    profile uniform.

\*---------------------------------------------------------------------------*/

#include "velocityModel.H"
#include "shearProfileModel.H"
#include "addToRunTimeSelectionTable.H"

#include <algorithm>
#include <memory>

// * * * * * * * * * * * * * * * * The laws  * * * * * * * * * * * * * * * * //

namespace
{

class constantCoefficientsLaw final : public dda::VelocityLaw
{
public:
    static constexpr double dragCoefficient = 2.0;
    static constexpr double liftCoefficient = 0.5;

    const char* name() const override { return "constantCoefficients"; }

    dda::GrainFlowForces forces
    (
        double uStar,
        double d,
        const dda::Fluid& fluid,
        const dda::FluidForceSettings&
    ) const override
    {
        const double tauD2 = fluid.rho*uStar*uStar*d*d;
        dda::GrainFlowForces f{};
        f.drag = dragCoefficient*tauD2;
        f.lift = liftCoefficient*tauD2;
        f.Vf = uStar;
        f.shearRate = uStar/d;
        f.Rep = uStar*d/fluid.nu;
        f.Cd = 0.0;
        f.laminar = false;
        return f;
    }
};


class doubledShearLaw final : public dda::ShearProfileLaw
{
public:
    const char* name() const override { return "doubled"; }

    double uStar
    (
        double uStar0,
        const dda::ShearPoint& p,
        double leeFactor
    ) const override
    {
        return 2.0*uStar0*(p.x > 0.0 ? leeFactor : 1.0);
    }

    double largestFactor(double leeFactor) const override
    {
        return 2.0*std::max(1.0, leeFactor);
    }
};

} // End anonymous namespace


// * * * * * * * * * * * * * * * * The models  * * * * * * * * * * * * * * * //

namespace Foam
{
namespace ddaFoam
{

//- One law for every run that selects it
class constantCoefficientsVelocityModel : public velocityModel
{
    const std::shared_ptr<const constantCoefficientsLaw> law_;

public:
    TypeName("constantCoefficients");

    explicit constantCoefficientsVelocityModel(const dictionary&)
    :
        law_(std::make_shared<constantCoefficientsLaw>())
    {}

    void apply(dda::FluidForceSettings& settings) const override
    {
        settings.velocityLaw = law_;
    }
};

defineTypeNameAndDebug(constantCoefficientsVelocityModel, 0);
addToRunTimeSelectionTable
(
    velocityModel, constantCoefficientsVelocityModel, dictionary
);


class doubledShearProfile : public shearProfileModel
{
public:
    TypeName("doubled");
    explicit doubledShearProfile(const dictionary&) {}
    void apply(dda::PrescribedShear& shear) const override
    {
        shear.law = std::make_shared<doubledShearLaw>();
    }
};

defineTypeNameAndDebug(doubledShearProfile, 0);
addToRunTimeSelectionTable(shearProfileModel, doubledShearProfile, dictionary);

} // End namespace ddaFoam
} // End namespace Foam


// ************************************************************************* //
