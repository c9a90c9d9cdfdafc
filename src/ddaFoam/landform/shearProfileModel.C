/*---------------------------------------------------------------------------*\
  ddaFoam: the OpenFOAM adapter of the DDA library (src/dda)
\*---------------------------------------------------------------------------*/

#include "shearProfileModel.H"
#include "addToRunTimeSelectionTable.H"
#include "ddaDictionaries.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace ddaFoam
{
    defineTypeNameAndDebug(shearProfileModel, 0);
    defineRunTimeSelectionTable(shearProfileModel, dictionary);
    defineTypeNameAndDebug(uniformShearProfile, 0);
    addToRunTimeSelectionTable(shearProfileModel, uniformShearProfile, dictionary);
    defineTypeNameAndDebug(crestSpeedUpShearProfile, 0);
    addToRunTimeSelectionTable
    (
        shearProfileModel,
        crestSpeedUpShearProfile,
        dictionary
    );
    defineTypeNameAndDebug(wallShearProfile, 0);
    addToRunTimeSelectionTable(shearProfileModel, wallShearProfile, dictionary);
}
}


// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::ddaFoam::shearProfileModel>
Foam::ddaFoam::shearProfileModel::New(const dictionary& shear)
{
    const word type
    (
        shear.getOrDefault<word>
        (
            "profile",
            dda::toString(dda::PrescribedShear().profile),
            keyType::LITERAL
        )
    );
    auto cstrIter = dictionaryConstructorTablePtr_->cfind(type);
    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            entryStream(shear, "profile"),
            "profile",
            type,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }
    return autoPtr<shearProfileModel>(cstrIter()(shear));
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

std::string Foam::ddaFoam::shearProfileModel::choices()
{
    std::string text;
    for (const word& type : dictionaryConstructorTablePtr_->sortedToc())
    {
        text += (text.empty() ? "" : " | ") + type;
    }
    return text;
}


// ************************************************************************* //
