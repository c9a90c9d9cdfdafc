// The library's interfaces for a law of one's own (VelocityLaw.hpp, ShearProfileLaw.hpp): the
// library's own laws through them equal their functions, and a user's law set in the settings
// replaces the library's choice where the forces and the shear are computed.
#include "dda/LandformThreshold.hpp"
#include "dda/LingCriterion.hpp"
#include "dda/LingFluidForces.hpp"
#include "dda/ShearProfileLaw.hpp"
#include "dda/VelocityLaw.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>

namespace {

constexpr double pi = 3.14159265358979323846;

// F_d = C_D tau d^2, F_l = C_L tau d^2 (tau = rho_f u*^2): thresholds in closed form
class ConstantCoefficients final : public dda::VelocityLaw
{
public:
    static constexpr double cD = 2.0, cL = 0.5;
    const char* name() const override { return "constantCoefficients"; }
    dda::GrainFlowForces forces(double uStar, double d, const dda::Fluid& fluid,
                                const dda::FluidForceSettings&) const override
    {
        dda::GrainFlowForces f{};
        f.drag = cD*fluid.rho*uStar*uStar*d*d;
        f.lift = cL*fluid.rho*uStar*uStar*d*d;
        f.Vf = uStar;
        return f;
    }
};

// u* = 2 u*_0 everywhere (leeFactor on the lee face)
class Doubled final : public dda::ShearProfileLaw
{
public:
    const char* name() const override { return "doubled"; }
    double uStar(double uStar0, const dda::ShearPoint& p, double leeFactor) const override
    {
        return 2.0*uStar0*(p.x > 0.0 ? leeFactor : 1.0);
    }
    double largestFactor(double leeFactor) const override { return 2.0*std::max(1.0, leeFactor); }
};

void expectSameForces(const dda::GrainFlowForces& a, const dda::GrainFlowForces& b)
{
    EXPECT_EQ(a.drag, b.drag);
    EXPECT_EQ(a.lift, b.lift);
    EXPECT_EQ(a.Vf, b.Vf);
    EXPECT_EQ(a.shearRate, b.shearRate);
    EXPECT_EQ(a.laminar, b.laminar);
}

} // namespace

TEST(VelocityLaw, LibraryLawsThroughTheInterfaceAreTheirFunctions)
{
    const dda::Fluid water{1000.0, 1e-6};
    dda::FluidForceSettings ling, spalding;
    spalding.velocityModel = dda::VelocityModel::spalding;
    EXPECT_STREQ(dda::velocityLawOf(ling).name(), "ling");
    EXPECT_STREQ(dda::velocityLawOf(spalding).name(), "spalding");
    const double d = 1e-3;
    for (const double ReStar : {0.5, 29.9, 30.0, 300.0})
    {
        const double u = ReStar*water.nu/d;
        expectSameForces(dda::velocityLawOf(ling).forces(u, d, water, ling),
                         ReStar < 30.0 ? dda::lingLaminarForces(u, d, water, ling)
                                       : dda::lingTurbulentForces(u, d, water, ling));
        expectSameForces(dda::lingForces(u, d, water, spalding),
                         dda::spaldingForces(u, d, water, spalding));
    }
    EXPECT_TRUE(dda::jumpsAtLaminarLimit(ling));
    EXPECT_FALSE(dda::jumpsAtLaminarLimit(spalding));
}

TEST(VelocityLaw, UserLawReplacesTheLibrarysChoiceAndGivesItsThresholds)
{
    const dda::Fluid water{1000.0, 1e-6};
    dda::FluidForceSettings s;
    s.velocityLaw = std::make_shared<ConstantCoefficients>();
    EXPECT_STREQ(dda::velocityLawOf(s).name(), "constantCoefficients");
    EXPECT_FALSE(dda::jumpsAtLaminarLimit(s));
    const dda::GrainFlowForces f = dda::lingForces(0.02, 1e-3, water, s);
    EXPECT_DOUBLE_EQ(f.drag, 2.0*1000.0*0.02*0.02*1e-6);
    EXPECT_DOUBLE_EQ(f.lift, 0.5*1000.0*0.02*0.02*1e-6);
    // grain on two grains at 60 degrees: (C_L + C_D tan 60) tau d^2 = W = (rho_s - rho_f) g pi d^3/6
    for (const double d : {1e-5, 1e-3, 1e-1})
    {
        const dda::CriticalShear rolling = dda::lingCriticalShear(
            dda::ThresholdLimit::rolling, d, 2650.0, 9.81, water, s);
        const dda::CriticalShear lifting = dda::lingCriticalShear(
            dda::ThresholdLimit::lifting, d, 2650.0, 9.81, water, s);
        EXPECT_NEAR(rolling.theta/((pi/6.0)/(0.5 + 2.0*std::sqrt(3.0))), 1.0, 1e-10) << d;
        EXPECT_NEAR(lifting.theta/((pi/6.0)/0.5), 1.0, 1e-10) << d;
    }
}

TEST(ShearProfileLaw, UserProfileRunAtUStarIsTheUniformRunAtTwiceIt)
{
    dda::LandformThresholdSettings uniform;
    uniform.contact = {1e7, 1e7, 0.7, 0.3};
    uniform.shear.leeFactor = 0.5;
    dda::LandformThresholdSettings doubled = uniform;
    doubled.shear.law = std::make_shared<Doubled>();
    const dda::LandformGeometry heap{20*pi/180, 1e-3, 21, 0.0, true, 2650};
    const dda::LandformThreshold a(uniform, heap), b(doubled, heap);
    EXPECT_STREQ(a.shearLaw().name(), "uniform");
    EXPECT_STREQ(b.shearLaw().name(), "doubled");
    EXPECT_EQ(b.largestShearFactor(), 2.0);
    EXPECT_EQ(b.shearFactor(0.3, true), 1.0);   // 2 x leeFactor on the lee face
    const double uStar0 = 0.03;
    const dda::LandformRun ra = a.run(2.0*uStar0, {}, 0, false);
    const dda::LandformRun rb = b.run(uStar0, {}, 0, false);
    // the run moves grains, and fewer move at u*_0 under the uniform profile: the comparison
    // tells the profiles apart
    EXPECT_GT(ra.left, a.run(uStar0, {}, 0, false).left);
    EXPECT_EQ(rb.left, ra.left);
    EXPECT_EQ(rb.exposed, ra.exposed);
    EXPECT_EQ(rb.largestDisplacement, ra.largestDisplacement);
}
