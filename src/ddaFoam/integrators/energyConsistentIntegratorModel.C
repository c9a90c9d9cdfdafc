/*---------------------------------------------------------------------------*\
  ddaFoam: the OpenFOAM adapter of the DDA library (src/dda)
\*---------------------------------------------------------------------------*/

#include "energyConsistentIntegratorModel.H"
#include "addToRunTimeSelectionTable.H"
#include "ddaDictionaries.H"
#include "validEntries.H"

#include "dda/EnergyConsistentIntegrator.hpp"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace ddaFoam
{
    defineTypeNameAndDebug(energyConsistentIntegratorModel, 0);
    addToRunTimeSelectionTable
    (
        integratorModel,
        energyConsistentIntegratorModel,
        dictionary
    );
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::ddaFoam::energyConsistentIntegratorModel::energyConsistentIntegratorModel
(
    const dictionary& ddaProperties
)
{
    const dictionary* sub = ddaProperties.findDict(typeName);
    if (!sub) return;
    settings_.tolerance = getPositiveOrDefault
    (
        *sub, "tolerance", settings_.tolerance, "Newton tolerance"
    );
    settings_.maxIterations =
        sub->getOrDefault<label>("maxIterations", settings_.maxIterations);
    if (settings_.maxIterations < 1)
    {
        FatalIOErrorInFunction(*sub)
            << "Entry 'maxIterations' must be >= 1, found "
            << settings_.maxIterations << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

const Foam::ddaFoam::validEntries&
Foam::ddaFoam::energyConsistentIntegratorModel::entryList()
{
    const dda::ImplicitSettings d;
    static const validEntries list
    (
        typeName,
        {
            {"tolerance", shown(d.tolerance), "-",
                "relative Newton residual at which a step stops, > 0"},
            {"maxIterations", shown(d.maxIterations), "",
                "Newton iterations per step at most, >= 1"},
        }
    );
    return list;
}


std::unique_ptr<dda::Integrator>
Foam::ddaFoam::energyConsistentIntegratorModel::newIntegrator() const
{
    return std::make_unique<dda::EnergyConsistentIntegrator>(settings_);
}


Foam::ddaFoam::integratorSettings
Foam::ddaFoam::energyConsistentIntegratorModel::settings() const
{
    integratorSettings s;
    s.name = typeName;
    s.implicitSettings = settings_;
    return s;
}


// ************************************************************************* //
