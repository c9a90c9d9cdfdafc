/*---------------------------------------------------------------------------*\
  ddaFoam: the OpenFOAM adapter of the DDA library (src/dda)
\*---------------------------------------------------------------------------*/

#include "integratorModel.H"
#include "ddaDictionaries.H"

// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::ddaFoam::integratorModel>
Foam::ddaFoam::integratorModel::New(const dictionary& ddaProperties)
{
    const word type(ddaProperties.get<word>("integrator", keyType::LITERAL));

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(type);
    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            entryStream(ddaProperties, "integrator"),
            "integrator",
            type,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }
    return autoPtr<integratorModel>(cstrIter()(ddaProperties));
}


// ************************************************************************* //
