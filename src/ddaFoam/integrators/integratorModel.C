/*---------------------------------------------------------------------------*\
  ddaFoam: the OpenFOAM adapter of the DDA library (src/dda)
\*---------------------------------------------------------------------------*/

#include "integratorModel.H"
#include "validEntries.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace ddaFoam
{
    defineTypeNameAndDebug(integratorModel, 0);
    defineRunTimeSelectionTable(integratorModel, dictionary);
}
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::wordList Foam::ddaFoam::integratorModel::types()
{
    return dictionaryConstructorTablePtr_
        ? dictionaryConstructorTablePtr_->sortedToc()
        : wordList();
}


const Foam::ddaFoam::validEntries&
Foam::ddaFoam::integratorModel::entries(const word& type)
{
    // A model with its defaults (an empty sub-dictionary) names its list
    dictionary ddaProperties;
    ddaProperties.add("integrator", type);
    return New(ddaProperties)->subDictEntries();
}


// ************************************************************************* //
