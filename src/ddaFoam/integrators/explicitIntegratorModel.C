/*---------------------------------------------------------------------------*\
  ddaFoam: the OpenFOAM adapter of the DDA library (src/dda)
\*---------------------------------------------------------------------------*/

#include "explicitIntegratorModel.H"
#include "addToRunTimeSelectionTable.H"
#include "validEntries.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace ddaFoam
{
    defineTypeNameAndDebug(explicitIntegratorModel, 0);
    addToRunTimeSelectionTable
    (
        integratorModel,
        explicitIntegratorModel,
        dictionary
    );
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::ddaFoam::explicitIntegratorModel::explicitIntegratorModel
(
    const dictionary& ddaProperties
)
{
    const dictionary* sub = ddaProperties.findDict(typeName);
    if (!sub) return;
    settings_.safetyFactor =
        sub->getOrDefault<scalar>("safetyFactor", settings_.safetyFactor);
    if (!(settings_.safetyFactor > 0 && settings_.safetyFactor <= 1))
    {
        FatalIOErrorInFunction(*sub)
            << "Entry 'safetyFactor' must be in (0, 1], found "
            << settings_.safetyFactor << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

const Foam::ddaFoam::validEntries&
Foam::ddaFoam::explicitIntegratorModel::entryList()
{
    static const validEntries list
    (
        typeName,
        {
            {"safetyFactor", shown(dda::ExplicitSettings().safetyFactor), "-",
                "step / critical step, in (0, 1]"},
        }
    );
    return list;
}


std::unique_ptr<dda::Integrator>
Foam::ddaFoam::explicitIntegratorModel::newIntegrator() const
{
    return std::make_unique<dda::ExplicitIntegrator>(settings_);
}


Foam::ddaFoam::integratorSettings
Foam::ddaFoam::explicitIntegratorModel::settings() const
{
    integratorSettings s;
    s.name = typeName;
    s.explicitSettings = settings_;
    return s;
}


// ************************************************************************* //
