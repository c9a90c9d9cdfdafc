/*---------------------------------------------------------------------------*\
  ddaFoam: the OpenFOAM adapter of the DDA library (src/dda)
-------------------------------------------------------------------------------
Class
    Foam::ddaFoam::utilityCase

Description
    The set-up every ddaFoam utility shares, in this order: the note of its
    -help, serial only, no function objects, -entries (validEntries.H), the
    case's argList and Time (as setRootCase.H and createTime.H), then
    constant/ddaProperties and system/<dictName> read and checked against
    their entry lists, so that an unknown entry stops the run before any
    input is used. -help prints the note and the files read. The header
    brings the adapter's readers and writers a utility uses: the
    dictionaries' (ddaDictionaries.H, ddaSceneDictionaries.H,
    validEntries.H), the table's (postProcessingTable.H, ddaFormat.H) and
    the progress lines (progressLine.H). A utility's main() is then its own stages: read the
    settings, set up, run, write.
    \verbatim
        ddaFoam::utilityCase utility
        (
            argc, argv, "What it does ...", "shieldsCurveDict",
            shieldsCurveDictEntries()
        );
        const dictionary& dict = utility.dict();
    \endverbatim

SourceFiles
    utilityCase.C

\*---------------------------------------------------------------------------*/

#ifndef ddaFoam_utilityCase_H
#define ddaFoam_utilityCase_H

#include "argList.H"
#include "Time.H"
#include "IOdictionary.H"

#include "ddaDictionaries.H"
#include "ddaSceneDictionaries.H"
#include "ddaFormat.H"
#include "postProcessingTable.H"
#include "progressLine.H"
#include "validEntries.H"

#include "dda/Fluid.hpp"
#include "dda/LingFluidForces.hpp"
#include "dda/ParticleShape.hpp"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace ddaFoam
{

class utilityCase
{
    // Private Data

        //- Set before args_ is built: the options argList reads
        bool optionsSet_;

        argList args_;

        Time runTime_;

        IOdictionary ddaProperties_;

        IOdictionary dict_;


public:

    // Constructors

        //- The case of a utility reading system/<dictName> (its entries
        //- dictEntries) and constant/ddaProperties; note says what it
        //- does (-help adds the files it reads)
        utilityCase
        (
            int& argc,
            char**& argv,
            const std::string& note,
            const word& dictName,
            const validEntries& dictEntries
        );


    // Member Functions

        Time& runTime() { return runTime_; }

        const Time& runTime() const { return runTime_; }

        const IOdictionary& ddaProperties() const { return ddaProperties_; }

        const IOdictionary& dict() const { return dict_; }

        //- Stops with a FatalIOError on discs.rho when a grain of density
        //- rhoS [kg/m^3] does not sink in the fluid of density rhoF: it has
        //- no threshold of motion
        void requireGrainSinks(const scalar rhoS, const scalar rhoF) const;

        //- Prints "Wrote <file, relative to the case>" and "End"
        void end(const fileName& written) const;
};


//- Prints the grain and fluid block of the single-grain utilities' summary:
//- particleShape, gravity [m/s^2], fluid, discs (rho, s) and fluidForces
void printMaterial
(
    const dda::ParticleShape shape,
    const scalar g,
    const dda::Fluid& fluid,
    const scalar rhoS,
    const dda::FluidForceSettings& forces
);


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace ddaFoam
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
