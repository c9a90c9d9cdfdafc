/*---------------------------------------------------------------------------*\
Application
    ddaPisoFoam

Group
    ddaFoam solvers

Description
    Transient incompressible flow over a sediment bed with pisoFoam's PISO
    algorithm and turbulence choices (laminar, RAS, LES), coupled one way to
    the DDA disc library: the wall shear stress of the bed drives drag and
    lift on the exposed grains, which the DDA advances in sub-steps of each
    fluid step.

    pisoFoam's createFields.H, UEqn.H and pEqn.H are used unchanged from the
    OpenFOAM source tree (see Make/options).

    The coupling is read from constant/ddaProperties (the disc scene of
    src/ddaFoam/bodyScene/bodyScene.H plus):
    \verbatim
    fluid       { rho 1000; nu 1e-6; }  // nu as in transportProperties
    coupling
    {
        couple          on;         // on | off
        bedPatches      (bed);      // wall patches over the discs
        bedNormal       (0 1);      // optional; default -gravity/|gravity|
        substeps        auto;       // auto | N: DDA steps per fluid step
        moveBed         no;         // optional; yes: the bed follows
        stepsPerContact 20;         // optional, auto + energyConsistent
        maxSubsteps     1000000;    // optional, auto: stop above this
    }
    fluidForces { ... }             // optional (Ling laws' settings)
    \endverbatim
    No constant/ddaProperties, no coupling dictionary or 'couple off': the
    solver is pisoFoam (nothing of the coupling is built).  The mesh is a
    dynamicFvMesh: without constant/dynamicMeshDict a staticFvMesh, i.e. the
    plain fvMesh; only 'moveBed yes' moves it (a dynamicMotionSolverFvMesh
    with a displacement motion solver, see src/ddaFoamCoupling/bedMotion).

    Each time step, in this order:
      0. moveBed yes: bed patch pointDisplacement = the change of the discs'
         envelope since constant/discs.csv (smoothed over a grain), the
         motion solver's new points checked (stops before a cell inverts),
         the mesh moved, phi made relative
      1. PISO: momentum predictor, pressure correctors; turbulence->correct()
      2. bed shear: wallShearStress = (-Sf/|Sf|) & turbulence->devReff() on
         the bed faces, exactly OpenFOAM's wallShearStress function object
         (kinematic [m^2/s^2], the stress of the wall on the fluid)
      3. exposure: the discs on the upper envelope of the assembly, seen
         along -bedNormal, and their exposed widths
      4. mapping: a disc's shear is the area-weighted mean of the bed faces
         above its exposed width (each face's area shared out by the part
         of its span along the bed over each disc); per-disc sums over this
         rank's faces, summed over the ranks (listCombineGather/Scatter)
      5. forces: u* = sqrt(|tau|), Ling drag along the bed in the direction
         of the flow (-tau) and lift along bedNormal, at the centre
      6. DDA: n sub-steps of deltaT/n with these loads (explicit:
         n = ceil(deltaT/stableStep); energyConsistent:
         n = ceil(deltaT stepsPerContact/t_c), t_c the contact time);
         skipped when every disc is fixed
      7. write: the flow fields and wallShearStress; the discs
         (<time>/discs.csv and the disc scene's other restart files) and
         <time>/grainForces.csv, by the master only, into the case folder

    Parallel: each rank holds the whole disc scene and advances it with the
    same reduced loads, so the disc state is identical on every rank.
    startFrom latestTime continues from the discs in the start time folder.

    A wallShearStress function object in the same run finds the solver's
    field (same name) and fills the same values on its patches;
    'pisoFoam -postProcess -func wallShearStress' on written times gives
    the same values, bit for bit (tests/flatBed).

Usage
    ddaPisoFoam [-case DIR] [-parallel] [-postProcess ...]
\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "dynamicFvMesh.H"
#include "singlePhaseTransportModel.H"
#include "turbulentTransportModel.H"
#include "pisoControl.H"
#include "fvOptions.H"
#include "bedCoupling.H"
#include "progressLine.H"
#include "ddaFormat.H"
#include "ddaDictionaries.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    #include "checkDecomposed.H"

    argList::addNote
    (
        "Transient incompressible flow over a sediment bed (PISO), coupled to"
        " the DDA discs through the bed wall shear stress."
        "\nReads pisoFoam's dictionaries (constant/transportProperties,"
        " constant/turbulenceProperties, system/fvSchemes, system/fvSolution,"
        " optional constant/dynamicMeshDict) and constant/ddaProperties (the"
        " disc scene and its coupling { }; optional): -entries lists the"
        " entries of constant/ddaProperties, docs/dictionaries.md describes"
        " them"
    );
    ddaFoam::entriesOption(argc, argv, {&ddaFoam::ddaPropertiesEntries()});

    #include "postProcess.H"
    #include "addCheckCaseOptions.H"
    #include "setRootCaseLists.H"
    #include "createTime.H"
    #include "createDynamicFvMesh.H"
    #include "createControl.H"
    #include "createFields.H"
    #include "initContinuityErrs.H"

    turbulence->validate();

    // A line every few seconds of wall clock (progressLine.H), and the
    // last; made before the coupling, so that a bad
    // DDAFOAM_PROGRESS_INTERVAL stops the run before anything is written
    ddaFoam::progressLine progress
    (
        "time", runTime.startTime().value(), runTime.endTime().value(), "s"
    );

    // The coupling, or nothing (pisoFoam)
    autoPtr<ddaFoam::bedCoupling> coupling
    (
        ddaFoam::bedCoupling::New
        (
            mesh,
            gAverage(laminarTransport.nu()().primitiveField())
        )
    );

    // The progress line's details: the fluid steps, the DDA sub-steps of
    // the last one and the disc-steps per second of wall clock (flow
    // included) since the last line
    label fluidSteps = 0;
    const auto progressUpdate = [&](const bool force)
    {
        if (!force && !progress.due()) return;
        std::string details = ddaFoam::format("fluid step %d", int(fluidSteps));
        if (coupling.valid()) details += coupling->progress(progress.sinceLastLine());
        progress.update(runTime.value(), details, true);
    };

    Info<< "\nStarting time loop\n" << endl;

    while (runTime.loop())
    {
        ++fluidSteps;
        Info<< "Time = " << runTime.timeName() << nl << endl;

        #include "CourantNo.H"

        // moveBed: the bed patch follows the discs, the flux is made
        // relative to the moving mesh for the momentum equation (pEqn.H
        // returns it absolute)
        if (coupling.valid() && coupling->moveBed())
        {
            // the old-time flux is the absolute one (on a restart it would
            // otherwise be taken from the relative flux on first use)
            phi.oldTime();
            coupling->setBedDisplacement();
            coupling->moveMesh(mesh);   // mesh.update(), checked first
            fvc::makeRelative(phi, U);
        }

        // Momentum predictor, then the PISO pressure correctors
        {
            #include "UEqn.H"

            while (piso.correct())
            {
                #include "pEqn.H"
            }
        }

        laminarTransport.correct();
        turbulence->correct();

        // Bed shear -> exposed grains -> forces -> DDA sub-steps
        if (coupling.valid())
        {
            coupling->update(turbulence->devReff());
        }

        runTime.write();
        if (coupling.valid() && runTime.writeTime())
        {
            coupling->write();
        }

        runTime.printExecutionTime(Info);
        const bool lastStep =
            runTime.value() > runTime.endTime().value() - 0.5*runTime.deltaTValue();
        if (!lastStep) progressUpdate(false);
    }
    progressUpdate(true);

    if (coupling.valid())
    {
        coupling->summary();
    }

    Info<< "End\n" << endl;

    return 0;
}

// ************************************************************************* //
