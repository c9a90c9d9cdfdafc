/*---------------------------------------------------------------------------*\
  ddaFoam: the OpenFOAM adapter of the DDA library (src/dda)
\*---------------------------------------------------------------------------*/

#include "velocityModel.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- The type named by fluidForces (the library's default when absent)
Foam::word velocityType(const Foam::dictionary& fluidForces)
{
    return fluidForces.getOrDefault<Foam::word>
    (
        "velocityModel",
        dda::toString(dda::FluidForceSettings().velocityModel),
        Foam::keyType::LITERAL
    );
}

} // End anonymous namespace


// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace ddaFoam
{
    defineTypeNameAndDebug(velocityModel, 0);
    defineRunTimeSelectionTable(velocityModel, dictionary);
    defineTypeNameAndDebug(libraryVelocityModel, 0);
    addNamedToRunTimeSelectionTable
    (
        velocityModel, libraryVelocityModel, dictionary, ling
    );
    addNamedToRunTimeSelectionTable
    (
        velocityModel, libraryVelocityModel, dictionary, spalding
    );
}
}


// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::ddaFoam::velocityModel>
Foam::ddaFoam::velocityModel::New(const dictionary& fluidForces)
{
    return selectModel<velocityModel>
    (
        fluidForces, "velocityModel", velocityType(fluidForces), fluidForces
    );
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::ddaFoam::libraryVelocityModel::libraryVelocityModel
(
    const dictionary& fluidForces
)
:
    model_(dda::VelocityModel::lingSwitch)
{
    // The table holds this class under the library's names only
    dda::parseVelocityModel(velocityType(fluidForces), model_);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::ddaFoam::libraryVelocityModel::apply
(
    dda::FluidForceSettings& settings
) const
{
    settings.velocityModel = model_;
    settings.velocityLaw.reset();
}


// ************************************************************************* //
