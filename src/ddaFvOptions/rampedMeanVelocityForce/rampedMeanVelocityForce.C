/*---------------------------------------------------------------------------*\
  ddaFoam: finite-volume sources
\*---------------------------------------------------------------------------*/

#include "rampedMeanVelocityForce.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * * //

namespace Foam
{
namespace fv
{
    defineTypeNameAndDebug(rampedMeanVelocityForce, 0);
    addToRunTimeSelectionTable(option, rampedMeanVelocityForce, dictionary);
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::fv::rampedMeanVelocityForce::setUbar()
{
    Ubar_ = Ubar();
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::fv::rampedMeanVelocityForce::rampedMeanVelocityForce
(
    const word& sourceName,
    const word& modelType,
    const dictionary& dict,
    const fvMesh& mesh
)
:
    meanVelocityForce(sourceName, modelType, dict, mesh),
    Ubar0_(Ubar_),
    scale_(Function1<scalar>::New("scale", coeffs_))
{
    setUbar();
    Info<< "    Ubar(t) = " << Ubar0_ << " scale(t); at t = "
        << mesh.time().value() << ": " << Ubar_ << nl << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * * //

Foam::vector Foam::fv::rampedMeanVelocityForce::Ubar() const
{
    const scalar t = mesh_.time().value();
    const scalar f = scale_->value(t);
    // A factor <= 0 would turn or stop the flow while flowDir_ stays: the
    // correction would then drive the mean velocity against its direction
    if (!(f > 0))
    {
        FatalIOErrorInFunction(coeffs_)
            << "Entry 'scale' of source '" << name_ << "' is " << f
            << " at time " << t << ": it must stay positive (Ubar(t) = Ubar"
            << " scale(t), along the direction of Ubar)"
            << exit(FatalIOError);
    }
    return f*Ubar0_;
}


void Foam::fv::rampedMeanVelocityForce::correct(volVectorField& U)
{
    setUbar();
    meanVelocityForce::correct(U);
}


// ************************************************************************* //
