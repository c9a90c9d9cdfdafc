/*---------------------------------------------------------------------------*\
  ddaFoam: the OpenFOAM adapter of the DDA library (src/dda)
-------------------------------------------------------------------------------
    integrator energyConsistent (libraryIntegratorModel.H): the implicit
    discrete-gradient step for discs, polygons and both, stable at any step.
    \verbatim
    energyConsistent                                  // optional
    {
        tolerance 1e-10; maxIterations 25;
        highFrequencyDissipation 0;                   // chi in [0, 1)
    }
    \endverbatim
\*---------------------------------------------------------------------------*/

#include "libraryIntegratorModel.H"
#include "addToRunTimeSelectionTable.H"
#include "ddaDictionaries.H"
#include "validEntries.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTemplateTypeNameAndDebugWithName
    (
        ddaFoam::energyConsistentIntegratorModel, "energyConsistent", 0
    );
namespace ddaFoam
{
    addToRunTimeSelectionTable
    (
        integratorModel,
        energyConsistentIntegratorModel,
        dictionary
    );
}
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<>
void Foam::ddaFoam::energyConsistentIntegratorModel::read(const dictionary& sub)
{
    settings_.tolerance = getPositiveOrDefault
    (
        sub, "tolerance", settings_.tolerance, "Newton tolerance"
    );
    settings_.maxIterations =
        sub.getOrDefault<label>("maxIterations", settings_.maxIterations);
    if (settings_.maxIterations < 1)
    {
        FatalIOErrorInFunction(sub)
            << "Entry 'maxIterations' must be >= 1, found "
            << settings_.maxIterations << exit(FatalIOError);
    }
    settings_.highFrequencyDissipation = getNonNegativeOrDefault
    (
        sub, "highFrequencyDissipation", settings_.highFrequencyDissipation,
        "numerical dissipation of the stiff contact modes [-]"
    );
    if (!(settings_.highFrequencyDissipation < 1))
    {
        FatalIOErrorInFunction(entryStream(sub, "highFrequencyDissipation"))
            << "Entry 'highFrequencyDissipation' must be below 1, found "
            << settings_.highFrequencyDissipation << exit(FatalIOError);
    }
    // the library refuses it on polygon contacts at the first step; here before any output
    if
    (
        settings_.highFrequencyDissipation > 0
     && sub.parent().found("polygons", keyType::LITERAL)
    )
    {
        FatalIOErrorInFunction(entryStream(sub, "highFrequencyDissipation"))
            << "Entry 'highFrequencyDissipation' " << settings_.highFrequencyDissipation
            << " is for disc contacts only, and the scene has 'polygons' (set it to 0)"
            << exit(FatalIOError);
    }
}


template<>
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
            {"highFrequencyDissipation", shown(d.highFrequencyDissipation), "-",
                "chi in [0, 1): the stiff contact modes of disc pairs damped by "
                "(1 - chi)/(1 + chi) per step (0: energy conserved)"},
        }
    );
    return list;
}


// ************************************************************************* //
