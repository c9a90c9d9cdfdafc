/*---------------------------------------------------------------------------*\
  ddaFoam: the OpenFOAM adapter of the DDA library (src/dda)
\*---------------------------------------------------------------------------*/

#include "velocityModel.H"
#include "addToRunTimeSelectionTable.H"
#include "ddaDictionaries.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace ddaFoam
{
    defineTypeNameAndDebug(velocityModel, 0);
    defineRunTimeSelectionTable(velocityModel, dictionary);
    defineTypeNameAndDebug(lingVelocityModel, 0);
    addToRunTimeSelectionTable(velocityModel, lingVelocityModel, dictionary);
    defineTypeNameAndDebug(spaldingVelocityModel, 0);
    addToRunTimeSelectionTable(velocityModel, spaldingVelocityModel, dictionary);
}
}


// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::ddaFoam::velocityModel>
Foam::ddaFoam::velocityModel::New(const dictionary& fluidForces)
{
    const word type
    (
        fluidForces.getOrDefault<word>
        (
            "velocityModel",
            dda::toString(dda::FluidForceSettings().velocityModel),
            keyType::LITERAL
        )
    );
    auto cstrIter = dictionaryConstructorTablePtr_->cfind(type);
    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            entryStream(fluidForces, "velocityModel"),
            "velocityModel",
            type,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }
    return autoPtr<velocityModel>(cstrIter()(fluidForces));
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

std::string Foam::ddaFoam::velocityModel::choices()
{
    std::string text;
    for (const word& type : dictionaryConstructorTablePtr_->sortedToc())
    {
        text += (text.empty() ? "" : " | ") + type;
    }
    return text;
}


// ************************************************************************* //
