/*---------------------------------------------------------------------------*\
  ddaFoam: the OpenFOAM adapter of the DDA library (src/dda)
-------------------------------------------------------------------------------
Class
    Foam::ddaFoam::integratorModel

Description
    The time integrator a case chooses, by run-time selection:
    \verbatim
    integrator      explicit;              // a type of the table below
    explicit        { safetyFactor 0.3; }  // optional: that type's settings
    \endverbatim
    A model reads its own sub-dictionary (named after its type) and builds
    the plain dda integrators (src/dda knows nothing of OpenFOAM). The types
    are those of the constructor table: the library's explicit and
    energyConsistent (libraryIntegratorModel.H) and any a case's libs (...)
    adds; an unknown type stops the run with OpenFOAM's list of the valid
    ones.

    Adding one in a user library:
    \verbatim
        class myIntegrator : public ddaFoam::integratorModel
        {
        public:
            TypeName("myIntegrator");
            myIntegrator(const dictionary& ddaProperties);
            ...
        };
        addToRunTimeSelectionTable(integratorModel, myIntegrator, dictionary);
    \endverbatim

SourceFiles
    integratorModel.C
    integratorModelNew.C

\*---------------------------------------------------------------------------*/

#ifndef ddaFoam_integratorModel_H
#define ddaFoam_integratorModel_H

#include "autoPtr.H"
#include "dictionary.H"
#include "typeInfo.H"
#include "wordList.H"

#include "modelSelection.H"

#include "dda/ExplicitIntegrator.hpp"
#include "dda/Integrator.hpp"

#include <memory>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace ddaFoam
{

class validEntries;

//- The integrator a case asks for in the library's terms: its name (for the
//- threshold searches' messages and their stability advice) and its settings.
//- The searches build their runs' integrators with newIntegrator().
struct integratorSettings
{
    //- The name of the library's scheme
    word name;
    dda::ExplicitSettings explicitSettings;
    dda::ImplicitSettings implicitSettings;
};


class integratorModel
{
public:

    //- Runtime type information
    TypeName("integratorModel");

    //- The table, New() (the model of 'integrator <type>;' of
    //- ddaProperties, mandatory) and choices() ("a | b")
    declareModelSelection(integratorModel, ddaProperties);


    // Constructors

        integratorModel() = default;


    //- Destructor
    virtual ~integratorModel() = default;


    // Member Functions

        //- The types of the table, sorted
        static wordList types();

        //- The entries of the type's sub-dictionary (ddaProperties' list
        //- names one sub-dictionary per type of the table)
        static const validEntries& entries(const word& type);

        //- The entries of this model's sub-dictionary
        virtual const validEntries& subDictEntries() const = 0;

        //- A new integrator of scenes of discs, polygons or both
        virtual std::unique_ptr<dda::Integrator> newIntegrator() const = 0;

        //- The choice in the library's terms (the threshold searches'
        //- messages, the explicit step of their settling)
        virtual integratorSettings settings() const = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace ddaFoam
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
