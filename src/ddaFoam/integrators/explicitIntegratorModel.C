/*---------------------------------------------------------------------------*\
  ddaFoam: the OpenFOAM adapter of the DDA library (src/dda)
-------------------------------------------------------------------------------
    integrator explicit (libraryIntegratorModel.H): velocity Verlet over
    discs and polygons, refused above its stable step.
    \verbatim
    explicit        { safetyFactor 0.3; }   // optional; in (0, 1]
    \endverbatim
\*---------------------------------------------------------------------------*/

#include "libraryIntegratorModel.H"
#include "addToRunTimeSelectionTable.H"
#include "validEntries.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTemplateTypeNameAndDebugWithName
    (
        ddaFoam::explicitIntegratorModel, "explicit", 0
    );
namespace ddaFoam
{
    addToRunTimeSelectionTable
    (
        integratorModel,
        explicitIntegratorModel,
        dictionary
    );
}
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<>
void Foam::ddaFoam::explicitIntegratorModel::read(const dictionary& sub)
{
    settings_.safetyFactor =
        sub.getOrDefault<scalar>("safetyFactor", settings_.safetyFactor);
    if (!(settings_.safetyFactor > 0 && settings_.safetyFactor <= 1))
    {
        FatalIOErrorInFunction(sub)
            << "Entry 'safetyFactor' must be in (0, 1], found "
            << settings_.safetyFactor << exit(FatalIOError);
    }
}


template<>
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


// ************************************************************************* //
