/*---------------------------------------------------------------------------*\
  ddaFoam: the OpenFOAM adapter of the DDA library (src/dda)
-------------------------------------------------------------------------------
Description
    The two halves of run-time selection every model family of the adapter
    shares (integratorModel, velocityModel, shearProfileModel): the New()
    look-up of a type in the family's dictionary constructor table, which
    stops with OpenFOAM's list of the valid types (FatalIOErrorInLookup on
    the entry, so the message names the file, the entry and its line), and
    the sorted list of the types as "a | b | c" for the entry tables. The
    table holds the library's types and any a case's libs (...) adds.

\*---------------------------------------------------------------------------*/

#ifndef ddaFoam_modelSelection_H
#define ddaFoam_modelSelection_H

#include "autoPtr.H"
#include "dictionary.H"
#include "error.H"

#include "ddaDictionaries.H"

#include <string>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace ddaFoam
{

//- The Model of type 'type', named by entry key of dict, built from arg
template<class Model, class Arg>
autoPtr<Model> selectModel
(
    const dictionary& dict,
    const word& key,
    const word& type,
    const Arg& arg
)
{
    auto cstrIter = Model::dictionaryConstructorTablePtr_->cfind(type);
    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            entryStream(dict, key),
            key,
            type,
            *Model::dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }
    return autoPtr<Model>(cstrIter()(arg));
}


//- The types of Model's table, sorted, as "a | b | c"
template<class Model>
std::string modelChoices()
{
    std::string text;
    if (!Model::dictionaryConstructorTablePtr_) return text;
    for (const word& type : Model::dictionaryConstructorTablePtr_->sortedToc())
    {
        text += (text.empty() ? "" : " | ") + type;
    }
    return text;
}

} // End namespace ddaFoam
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
