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
    constant/ddaProperties (see src/ddaFoam/bodyScene/bodyScene.H).

Usage
    ddaSolver [-case DIR]
\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "Time.H"
#include "bodyScene.H"
#include "progressLine.H"
#include "ddaFormat.H"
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

    // a line every few seconds of wall clock (progressLine.H), and the
    // last; made before the scene, so that a bad DDAFOAM_PROGRESS_INTERVAL
    // stops the run before the scene writes anything
    ddaFoam::progressLine progress
    (
        "time", runTime.startTime().value(), runTime.endTime().value(), "s"
    );

    ddaFoam::bodyScene scene(runTime);

    // free bodies: the rate's unit (polygons count as bodies)
    label nFree = 0;
    for (const dda::Disc& d : scene.world().discs) nFree += d.fixed ? 0 : 1;
    for (const dda::PolygonBody& p : scene.world().polygons)
    {
        nFree += p.fixed ? 0 : 1;
    }
    const char* rateUnit =
        scene.hasPolygons() ? "body-steps/s" : "disc-steps/s";

    label stepsAtLine = 0;
    const auto progressUpdate = [&](const bool force)
    {
        if (!force && !progress.due()) return;
        const label steps = scene.stepsThisRun();
        const scalar dt = progress.sinceLastLine();
        progress.update
        (
            runTime.value(),
            ddaFoam::format
            (
                "%.4g %s", dt > 0 ? nFree*(steps - stepsAtLine)/dt : 0.0,
                rateUnit
            ),
            true
        );
        stepsAtLine = steps;
    };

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
        const bool lastStep =
            runTime.value() > runTime.endTime().value() - 0.5*runTime.deltaTValue();
        if (!lastStep) progressUpdate(false);
    }
    progressUpdate(true);

    scene.summary();

    Info<< "End\n" << endl;

    return 0;
}

// ************************************************************************* //
