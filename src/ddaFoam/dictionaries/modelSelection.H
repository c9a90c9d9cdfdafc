/*---------------------------------------------------------------------------*\
  ddaFoam: the OpenFOAM adapter of the DDA library (src/dda)
-------------------------------------------------------------------------------
Description
    What run-time selection costs every model family of the adapter
    (integratorModel, velocityModel, shearProfileModel), written once:
    declareModelSelection(Model, arg) in the family's base class declares
    its constructor table from (const dictionary& arg), New(arg) and
    choices(); selectModel is the New() look-up of a type in the table,
    which stops with OpenFOAM's list of the valid types (FatalIOErrorInLookup
    on the entry, so the message names the file, the entry and its line);
    modelChoices the sorted list of the types as "a | b | c" for the entry
    tables. The table holds the library's types and any a case's libs (...)
    adds.
    \verbatim
        class velocityModel
        {
        public:
            TypeName("velocityModel");
            declareModelSelection(velocityModel, fluidForces);
            ...
        };
    \endverbatim

\*---------------------------------------------------------------------------*/

#ifndef ddaFoam_modelSelection_H
#define ddaFoam_modelSelection_H

#include "autoPtr.H"
#include "dictionary.H"
#include "error.H"
#include "runTimeSelectionTables.H"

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


//- In the base class Model of a family: the table of its types built from
//- (const dictionary& arg), New(arg) (defined by the family: which entry
//- names the type, and its default) and choices()
#define declareModelSelection(Model, arg)                                     \
                                                                              \
    declareRunTimeSelectionTable                                              \
    (                                                                         \
        autoPtr, Model, dictionary, (const dictionary& arg), (arg)            \
    );                                                                        \
                                                                              \
    static ::Foam::autoPtr<Model> New(const ::Foam::dictionary& arg);         \
                                                                              \
    static std::string choices()                                              \
    {                                                                         \
        return ::Foam::ddaFoam::modelChoices<Model>();                        \
    }

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
