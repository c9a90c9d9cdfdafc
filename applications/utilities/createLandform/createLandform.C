/*---------------------------------------------------------------------------*\
  ddaFoam: the OpenFOAM adapter of the DDA library (src/dda)
-------------------------------------------------------------------------------
Application
    createLandform

Description
    Builds a triangular bedform (paper 7.2.1; physics.md "Bedforms";
    dda/Landform.hpp): equal discs in the densest (hexagonal) packing with
    sides at alpha, settles it under gravity (and buoyancy) with the DDA,
    reports the residual motion and writes the discs for ddaSolver /
    ddaPisoFoam.

    Reads system/createLandformDict:
    \verbatim
    alpha       20;         // side angle [deg], < atan(mu) of ddaProperties
    d           1e-3;       // grain diameter [m]
    height      0.02;       // [m] bed to heap top, or
    nBase       61;         //   number of base grains
    fixedBase   yes;        // no: free base row on a floor wall at y = 0
    settleTime  10;         // optional [t_g], t_g = sqrt(d/g'), g' = (s-1)/s g
    restTime    2;          // optional [t_g]: the residual-motion window
    settleDamping 0.3;      // optional: contact damping ratio while
                            //   settling when ddaProperties has less
    settleViscousRate 2;    // optional [1/t_g]: background damping over the
                            //   first 70 % of settleTime (dda/Settling.hpp)
    maxSteps    2000000;    // optional: refuse a settling longer than this
    \endverbatim
    and constant/ddaProperties: particleShape, gravity (along -y), fluid
    (optional: buoyancy), contact (kn, kt, mu, normalDamping), integrator,
    explicit { safetyFactor; }, discs { file; rho; }.

    Refuses alpha >= atan(mu) (the heap would collapse, paper 7.2.1) and
    warns within 3 degrees of it. The step is the explicit integrator's
    stable step (dda::ExplicitIntegrator::stableStep) with the settling
    damping. If ddaProperties has normalDamping 0, the heap settles with
    settleDamping (a settling-only damping; the written state is at rest,
    and a ddaSolver run keeps its own damping).

    Writes discs { file } (default constant/discs.csv): id,x,y,theta,vx,vy,
    omega,d,fixed,rho of the settled heap, and VTK/landform.vtk.

Usage
    createLandform [-case dir]

\*---------------------------------------------------------------------------*/

#include "clockTime.H"

#include "landformDictionaries.H"
#include "integratorModel.H"
#include "utilityCase.H"

#include "dda/ContactPass.hpp"
#include "dda/DiscIo.hpp"
#include "dda/Error.hpp"
#include "dda/ExplicitIntegrator.hpp"
#include "dda/Landform.hpp"
#include "dda/Settling.hpp"
#include "dda/VtkWriter.hpp"
#include "dda/World.hpp"

#include <cmath>

using namespace Foam;

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- The entries of system/createLandformDict: the geometry's
//- (readLandformGeometry) and the settling's, read by readInput
const Foam::ddaFoam::validEntries& createLandformDictEntries()
{
    using namespace Foam::ddaFoam;
    static const validEntries list
    (
        "system/createLandformDict",
        landformGeometryEntries() + entryList
        {
            {"settleTime", "10", "t_g",
                "settling time, >= 0 (t_g = sqrt(d/g'), g' = (s-1)/s g)"},
            {"restTime", "2", "t_g", "residual-motion window, > 0"},
            {"settleDamping", "0.3", "-",
                "contact damping ratio while settling when contact has less,"
                " in [0, 1)"},
            {"settleViscousRate", "2", "1/t_g",
                "background damping over the first 70 % of settleTime, >= 0"},
            {"maxSteps", "2000000", "", "refuse a longer settling, >= 1"},
        }
    );
    return list;
}


//- The heap's scene, geometry and settling, as read
struct landformInput
{
    dda::SceneSettings scene;
    scalar g;
    autoPtr<ddaFoam::integratorModel> integrator;
    fileName discsFile;
    dda::LandformGeometry geometry;
    scalar alphaDeg;
    scalar settleTime, restTime, settleDamping, viscousRate;
    label maxSteps;
};


//- Stage 1: the input, all checked before anything is computed
landformInput readInput(const ddaFoam::utilityCase& utility)
{
    const dictionary& ddaProperties = utility.ddaProperties();
    const dictionary& landformDict = utility.dict();
    landformInput in;
    dda::SceneSettings& scene = in.scene;
    scene.shape = ddaFoam::readParticleShape(ddaProperties);
    const vector2D gravity = ddaFoam::readGravity(ddaProperties);
    if (!(gravity.x() == 0 && gravity.y() < 0))
    {
        FatalIOErrorInFunction(ddaFoam::entryStream(ddaProperties, "gravity"))
            << "createLandform builds the heap on a horizontal bed: gravity"
            << " must point along -y, found " << gravity << nl
            << exit(FatalIOError);
    }
    in.g = mag(gravity);
    scene.gx = 0;
    scene.gy = gravity.y();
    if (ddaProperties.found("fluid", keyType::LITERAL))
    {
        scene.fluid = ddaFoam::readFluid(ddaProperties);
    }
    scene.contact = ddaFoam::readContactSettings(ddaProperties);
    in.integrator = ddaFoam::integratorModel::New(ddaProperties);
    const dictionary& discsDict =
        ddaProperties.subDict("discs", keyType::LITERAL);
    const scalar rhoS = ddaFoam::readGrainDensity(ddaProperties);
    in.discsFile =
        discsDict.getOrDefault<fileName>("file", "constant/discs.csv");

    in.geometry = ddaFoam::readLandformGeometry(landformDict);
    in.geometry.rho = rhoS;
    in.alphaDeg = landformDict.get<scalar>("alpha", keyType::LITERAL);
    ddaFoam::checkLandformAngle(landformDict, in.alphaDeg, scene.contact);

    in.settleTime = ddaFoam::getNonNegativeOrDefault
        (landformDict, "settleTime", 10, "[t_g]");
    in.restTime = ddaFoam::getPositiveOrDefault
        (landformDict, "restTime", 2, "[t_g]");
    in.settleDamping = ddaFoam::getNonNegativeOrDefault
        (landformDict, "settleDamping", 0.3, "damping ratio while settling");
    in.viscousRate = ddaFoam::getNonNegativeOrDefault
        (landformDict, "settleViscousRate", 2, "[1/t_g]");
    in.maxSteps = ddaFoam::getLabelOrDefault
        (landformDict, "maxSteps", 2000000, 1, "settling steps");
    if (!(in.settleDamping < 1))
    {
        FatalIOErrorInFunction
        (
            ddaFoam::entryStream(landformDict, "settleDamping")
        )
            << "Entry 'settleDamping' must be below 1, found "
            << in.settleDamping << nl << exit(FatalIOError);
    }
    return in;
}


//- Stage 2: the heap, its walls (a free base stands on a floor) and the
//- World at the settling's damping
std::unique_ptr<dda::World> buildHeap
(
    const landformInput& in,
    const dictionary& landformDict,
    dda::Landform& heap
)
{
    const dda::LandformGeometry& geometry = in.geometry;
    try
    {
        heap = dda::makeLandform(geometry);
    }
    catch (const dda::Error& e)
    {
        FatalIOErrorInFunction(landformDict)
            << e.what() << nl << exit(FatalIOError);
    }
    Info<< "Landform: alpha " << in.alphaDeg << " deg, d " << geometry.d
        << " m, " << heap.discs.size() << " discs in " << heap.rows
        << " rows, " << heap.nBase << " base grains ("
        << (geometry.fixedBase ? "fixed" : "free, on a floor wall at y = 0")
        << ")" << nl
        << "    base length " << heap.baseLength() << " m, height "
        << heap.topY << " m, friction angle atan(mu) "
        << std::atan(in.scene.contact.mu)*180/M_PI << " deg" << nl;

    std::vector<dda::Wall> walls;
    if (!geometry.fixedBase)
    {
        walls.push_back(dda::landformFloor(heap));
        const dda::Wall& w = walls.back();
        Info<< "    free base: a case that runs these discs needs the wall"
            << nl
            << "        walls ( floor { start (" << w.x0 << " 0); end ("
            << w.x1 << " 0); } );" << nl;
    }

    const scalar runDamping = in.scene.contact.normalDamping;
    const scalar damping = std::max(runDamping, in.settleDamping);
    if (runDamping < in.settleDamping)
    {
        Info<< "    contact normalDamping " << runDamping
            << " in ddaProperties: settling with the settling-only damping"
            << " ratio " << damping << " (settleDamping)" << nl;
    }

    std::unique_ptr<dda::World> world;
    try
    {
        world.reset(new dda::World(in.scene, heap.discs, walls));
        dda::evaluateContacts(*world);
    }
    catch (const dda::Error& e)
    {
        FatalErrorInFunction << e.what() << nl << exit(FatalError);
    }
    dda::setContactDamping(*world, damping);
    return world;
}


//- The settling and the rest window of the heap
struct settlingPlan
{
    scalar tg;
    scalar W;
    dda::SettleSettings settle;
    dda::SettleSettings rest;
    long total;
};


//- Stage 3: the time scale, the step (the explicit stable step) and the
//- step counts, refused beyond maxSteps
settlingPlan planSettling
(
    const landformInput& in,
    const dictionary& landformDict,
    const dda::World& world
)
{
    const dda::Disc& probeDisc = world.discs.back();
    settlingPlan p;
    p.W = probeDisc.mass*in.g
        - (in.scene.fluid ? in.scene.fluid->rho*probeDisc.volume*in.g : 0.0);
    p.tg = std::sqrt(in.geometry.d*probeDisc.mass/p.W);
    // the settling's step is the explicit one's (its safety factor when given)
    const ddaFoam::integratorSettings integ = in.integrator->settings();
    const dda::ExplicitIntegrator probe(integ.explicitSettings);
    const scalar dt = probe.stableStep(world);

    p.settle.dt = dt;
    p.settle.steps = long(std::ceil(in.settleTime*p.tg/dt));
    p.settle.dampedSteps = long(0.7*p.settle.steps);
    p.settle.viscousRate = in.viscousRate/p.tg;
    p.settle.windowSteps = p.settle.steps - p.settle.dampedSteps;
    p.rest.dt = dt;
    p.rest.steps = long(std::ceil(in.restTime*p.tg/dt));
    p.rest.windowSteps = p.rest.steps;
    p.total = p.settle.steps + p.rest.steps;

    Info<< "Settling (" << integ.name << " integrator): t_g = " << p.tg
        << " s, deltaT " << dt << " s (explicit stable step), "
        << in.settleTime << " t_g settling + " << in.restTime
        << " t_g rest = " << p.total << " steps" << nl;
    if (p.total > in.maxSteps)
    {
        const scalar kn = in.scene.contact.kn;
        const scalar d = in.geometry.d;
        FatalIOErrorInFunction(landformDict)
            << "Settling needs " << p.total << " steps, more than maxSteps "
            << in.maxSteps << ": the contact stiffness kn = " << kn
            << " N/m gives kn d/W = " << kn*d/p.W
            << "; a kn of about 1e4 W/d = " << 1e4*p.W/d
            << " N/m keeps overlaps ~1e-4 d per row with ~"
            << label(std::ceil((in.settleTime + in.restTime)*p.tg
                   /(dt*std::sqrt(kn*d/p.W/1e4))))
            << " steps. Lower kn, settleTime or raise maxSteps" << nl
            << exit(FatalIOError);
    }
    return p;
}


//- Stage 4: settles, then the rest window at the run's own damping, with a
//- progress line every few seconds (progressLine.H; the clock is read
//- every 1000 steps only); returns the CPU seconds
scalar settleHeap
(
    const landformInput& in,
    const settlingPlan& plan,
    dda::World& world,
    dda::SettleReport& settled,
    dda::SettleReport& atRest
)
{
    clockTime clock;
    const long total = plan.total;
    ddaFoam::progressLine progress("step", 0, total);
    const label nDiscs = label(world.discs.size());
    long stepsAtLine = 0;
    const auto progressAt = [&](const long step, const char* phase)
    {
        if (step % 1000 != 0 && step != total) return;
        if (step != total && !progress.due()) return;
        const scalar dt = progress.sinceLastLine();
        progress.update
        (
            step,
            ddaFoam::format
            (
                "%s, %.4g disc-steps/s", phase,
                dt > 0 ? nDiscs*(step - stepsAtLine)/dt : 0.0
            ),
            true
        );
        stepsAtLine = step;
    };
    try
    {
        const std::unique_ptr<dda::Integrator> integrator =
            in.integrator->newIntegrator();
        settled = dda::settle
        (
            world, *integrator, plan.settle,
            [&](long n) { progressAt(n, "settling"); }
        );
        dda::setContactDamping(world, in.scene.contact.normalDamping);
        atRest = dda::settle
        (
            world, *integrator, plan.rest,
            [&](long n) { progressAt(plan.settle.steps + n, "rest window"); }
        );
    }
    catch (const dda::Error& e)
    {
        FatalErrorInFunction << "Settling failed: " << e.what() << nl
            << exit(FatalError);
    }
    return clock.elapsedTime();
}


//- Stage 5: the residual motion and the fitted faces on screen
void reportRest
(
    const landformInput& in,
    const dda::Landform& heap,
    const dda::World& world,
    const settlingPlan& plan,
    const dda::SettleReport& settled,
    const dda::SettleReport& atRest,
    const scalar seconds
)
{
    const dda::LandformGeometry& geometry = in.geometry;
    const dda::FaceFit left = dda::fitFace
        (world.discs, geometry.d, geometry.alpha, heap.halfWidth, -1);
    const dda::FaceFit right = dda::fitFace
        (world.discs, geometry.d, geometry.alpha, heap.halfWidth, 1);

    Info<< "Settled after " << settled.time << " s (" << settled.steps
        << " steps): largest speed " << settled.largestSpeed
        << " m/s, largest displacement over the last 30 % "
        << settled.largestDisplacement << " d" << nl
        << "Residual motion over the rest window (" << atRest.time << " s, "
        << "contact damping " << in.scene.contact.normalDamping
        << ", no background damping):" << nl
        << "    largest speed        " << atRest.largestSpeed << " m/s ("
        << atRest.largestSpeed/std::sqrt(in.g*geometry.d) << " sqrt(g d))"
        << nl
        << "    largest spin |w| r   " << atRest.largestSpin << " m/s" << nl
        << "    largest displacement " << atRest.largestDisplacement << " d"
        << nl
        << "    largest overlap      " << atRest.largestOverlap << " d" << nl
        << "    faces (fit of the outermost grain of each row): left "
        << left.angle*180/M_PI << " deg, right " << right.angle*180/M_PI
        << " deg (alpha " << in.alphaDeg << ")" << nl
        << "    " << plan.total*heap.discs.size()/max(seconds, 1e-9)
        << " disc-steps/s, " << seconds << " s" << nl;
}


//- Stage 6: the discs at rest (velocities as settled, tiny; time 0) and
//- VTK/landform.vtk
void writeHeap
(
    const Time& runTime,
    const fileName& discsFile,
    const dda::World& world
)
{
    const fileName out = runTime.path()/discsFile;
    const fileName vtk = runTime.path()/"VTK"/"landform.vtk";
    try
    {
        mkDir(out.path());
        dda::writeDiscsCsv(out, world);
        mkDir(vtk.path());
        dda::writeVtk(vtk, world);
    }
    catch (const dda::Error& e)
    {
        FatalErrorInFunction << e.what() << nl << exit(FatalError);
    }
    Info<< "Wrote " << world.discs.size() << " discs to " << discsFile
        << " and VTK/landform.vtk" << nl << nl << "End" << nl << endl;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    ddaFoam::utilityCase utility
    (
        argc, argv,
        "Builds a triangular bedform of equal discs in hexagonal packing"
        " (system/createLandformDict), settles it under gravity with the DDA"
        " and writes constant/discs.csv.",
        "createLandformDict", createLandformDictEntries()
    );

    const landformInput in = readInput(utility);
    dda::Landform heap;
    const std::unique_ptr<dda::World> world =
        buildHeap(in, utility.dict(), heap);
    const settlingPlan plan = planSettling(in, utility.dict(), *world);
    dda::SettleReport settled, atRest;
    const scalar seconds = settleHeap(in, plan, *world, settled, atRest);
    reportRest(in, heap, *world, plan, settled, atRest, seconds);
    writeHeap(utility.runTime(), in.discsFile, *world);
    return 0;
}

// ************************************************************************* //
