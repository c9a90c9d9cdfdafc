/*---------------------------------------------------------------------------*\
Application
    ddaSolver

Group
    ddaFoam solvers

Description
    Runs a disc scene of the DDA library with no fluid solver: discs under
    gravity (and buoyancy when constant/ddaProperties has a fluid), penalty
    contact with Coulomb friction, the explicit or the energy-consistent
    integrator.  Time control (startFrom, endTime, deltaT, writeControl,
    writeInterval) from system/controlDict; the scene from
    constant/ddaProperties (see src/ddaFoam/discScene/discScene.H).

Usage
    ddaSolver [-case DIR]
\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "Time.H"
#include "discScene.H"
#include "ddaDictionaries.H"
#include "ddaSceneDictionaries.H"

using namespace Foam;

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Runs a DDA disc scene (no fluid solver): gravity, buoyancy, penalty"
        " contact with Coulomb friction, explicit or energy-consistent steps."
        "\nReads system/controlDict (time control) and"
        " constant/ddaProperties (the scene): -entries lists the entries of"
        " constant/ddaProperties, docs/dictionaries.md describes them"
    );
    argList::noParallel();
    argList::noFunctionObjects();
    ddaFoam::entriesOption(argc, argv, {&ddaFoam::ddaPropertiesEntries()});

    #include "setRootCase.H"
    #include "createTime.H"

    // Unknown entries stop the run before the scene is read
    ddaFoam::ddaPropertiesEntries().check
    (
        IOdictionary(ddaFoam::ddaPropertiesIO(runTime))
    );
    ddaFoam::discScene scene(runTime);

    Info<< "\nStarting time loop\n" << endl;

    while (runTime.loop())
    {
        scene.step(runTime.deltaTValue());

        if (runTime.writeTime())
        {
            scene.write();
            Info<< "Time = " << runTime.timeName() << "  ("
                << scene.world().diagnostics.steps << " steps)" << endl;
        }
    }

    scene.summary();

    Info<< "End\n" << endl;

    return 0;
}

// ************************************************************************* //
