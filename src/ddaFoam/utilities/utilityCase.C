/*---------------------------------------------------------------------------*\
  ddaFoam: the OpenFOAM adapter of the DDA library (src/dda)
\*---------------------------------------------------------------------------*/

#include "utilityCase.H"
#include "ddaDictionaries.H"
#include "ddaSceneDictionaries.H"
#include "validEntries.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- The static options of argList, set before it parses the command line
bool setOptions
(
    int argc,
    char* argv[],
    const std::string& note,
    const Foam::word& dictName,
    const Foam::ddaFoam::validEntries& dictEntries
)
{
    using namespace Foam;
    argList::addNote
    (
        note + "\nReads constant/ddaProperties and system/" + dictName
      + ": -entries lists their entries, docs/dictionaries.md describes them"
    );
    argList::noParallel();
    argList::noFunctionObjects();
    ddaFoam::entriesOption
    (
        argc, argv, {&ddaFoam::ddaPropertiesEntries(), &dictEntries}
    );
    return true;
}

//- The argList of the case, its root checked (setRootCase.H)
Foam::argList& checkedRoot(Foam::argList& args)
{
    if (!args.checkRootCase())
    {
        Foam::FatalError.exit();
    }
    Foam::Info<< "Create time\n" << Foam::endl;
    return args;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::ddaFoam::utilityCase::utilityCase
(
    int& argc,
    char**& argv,
    const std::string& note,
    const word& dictName,
    const validEntries& dictEntries
)
:
    optionsSet_(setOptions(argc, argv, note, dictName, dictEntries)),
    args_(argc, argv),
    runTime_(Time::controlDictName, checkedRoot(args_)),
    ddaProperties_(ddaPropertiesIO(runTime_)),
    dict_(systemDictIO(runTime_, dictName))
{
    ddaPropertiesEntries().check(ddaProperties_);
    dictEntries.check(dict_);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::ddaFoam::utilityCase::requireGrainSinks
(
    const scalar rhoS,
    const scalar rhoF
) const
{
    if (!(rhoS > rhoF))
    {
        FatalIOErrorInFunction
        (
            entryStream
            (
                ddaProperties_.subDict("discs", keyType::LITERAL), "rho"
            )
        )
            << "Entry 'rho' of 'discs' (grain density, " << rhoS
            << " kg/m^3) must exceed 'rho' of 'fluid' (" << rhoF
            << " kg/m^3): a grain no denser than the fluid has no threshold"
            << " of motion" << nl << exit(FatalIOError);
    }
}


void Foam::ddaFoam::utilityCase::end(const fileName& written) const
{
    Info<< "Wrote " << runTime_.relativePath(written) << nl << nl
        << "End" << nl << endl;
}


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

void Foam::ddaFoam::printMaterial
(
    const dda::ParticleShape shape,
    const scalar g,
    const dda::Fluid& fluid,
    const scalar rhoS,
    const dda::FluidForceSettings& forces
)
{
    Info<< "    particleShape   " << dda::toString(shape) << nl
        << "    gravity         " << g << " m/s^2" << nl
        << "    fluid           rho " << fluid.rho << " kg/m^3, nu "
        << fluid.nu << " m^2/s" << nl
        << "    discs           rho " << rhoS << " kg/m^3 (s = "
        << rhoS/fluid.rho << ")" << nl
        << "    fluidForces     velocityModel "
        << dda::velocityLawOf(forces).name()
        << ", laminarLimit " << forces.laminarLimit
        << ", liftCoefficient " << forces.liftCoefficient << nl;
}


// ************************************************************************* //
