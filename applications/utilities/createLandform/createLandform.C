/*---------------------------------------------------------------------------*\
  ddaFoam: the OpenFOAM adapter of the DDA library (src/dda)
-------------------------------------------------------------------------------
Application
    createLandform

Group
    grpDdaFoamUtilities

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

#include "argList.H"
#include "Time.H"
#include "IOdictionary.H"
#include "OSspecific.H"
#include "clockTime.H"

#include "ddaDictionaries.H"
#include "ddaSceneDictionaries.H"
#include "landformDictionaries.H"
#include "ddaFormat.H"
#include "progressLine.H"
#include "integratorModel.H"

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
//- (readLandformGeometry) and the settling's, read in main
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

} // End anonymous namespace


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Builds a triangular bedform of equal discs in hexagonal packing"
        " (system/createLandformDict), settles it under gravity with the DDA"
        " and writes constant/discs.csv.\n"
        "Reads constant/ddaProperties and system/createLandformDict:"
        " -entries lists their entries, docs/dictionaries.md describes them"
    );
    argList::noParallel();
    argList::noFunctionObjects();
    ddaFoam::entriesOption
    (
        argc, argv,
        {&ddaFoam::ddaPropertiesEntries(), &createLandformDictEntries()}
    );

    #include "setRootCase.H"
    #include "createTime.H"

    IOdictionary ddaProperties(ddaFoam::ddaPropertiesIO(runTime));
    IOdictionary landformDict
    (
        ddaFoam::systemDictIO(runTime, "createLandformDict")
    );
    ddaFoam::ddaPropertiesEntries().check(ddaProperties);
    createLandformDictEntries().check(landformDict);

    // --- input, all checked before anything is computed ---------------------
    dda::SceneSettings scene;
    scene.shape = ddaFoam::readParticleShape(ddaProperties);
    const vector2D gravity = ddaFoam::readGravity(ddaProperties);
    if (!(gravity.x() == 0 && gravity.y() < 0))
    {
        FatalIOErrorInFunction(ddaFoam::entryStream(ddaProperties, "gravity"))
            << "createLandform builds the heap on a horizontal bed: gravity"
            << " must point along -y, found " << gravity << nl
            << exit(FatalIOError);
    }
    scene.gx = 0;
    scene.gy = gravity.y();
    if (ddaProperties.found("fluid", keyType::LITERAL))
    {
        scene.fluid = ddaFoam::readFluid(ddaProperties);
    }
    scene.contact = ddaFoam::readContactSettings(ddaProperties);
    const autoPtr<ddaFoam::integratorModel> integratorChoice =
        ddaFoam::integratorModel::New(ddaProperties);
    // the settling's step is the explicit one's (its safety factor when given)
    const ddaFoam::integratorSettings integ = integratorChoice->settings();
    const dictionary& discsDict = ddaProperties.subDict("discs", keyType::LITERAL);
    const scalar rhoS = ddaFoam::readGrainDensity(ddaProperties);
    const fileName discsFile =
        discsDict.getOrDefault<fileName>("file", "constant/discs.csv");

    dda::LandformGeometry geometry = ddaFoam::readLandformGeometry(landformDict);
    geometry.rho = rhoS;
    const scalar alphaDeg = landformDict.get<scalar>("alpha", keyType::LITERAL);
    ddaFoam::checkLandformAngle(landformDict, alphaDeg, scene.contact);

    const scalar settleTime = ddaFoam::getNonNegativeOrDefault
        (landformDict, "settleTime", 10, "[t_g]");
    const scalar restTime = ddaFoam::getPositiveOrDefault
        (landformDict, "restTime", 2, "[t_g]");
    const scalar settleDamping = ddaFoam::getNonNegativeOrDefault
        (landformDict, "settleDamping", 0.3, "damping ratio while settling");
    const scalar viscousRate = ddaFoam::getNonNegativeOrDefault
        (landformDict, "settleViscousRate", 2, "[1/t_g]");
    const label maxSteps = ddaFoam::getLabelOrDefault
        (landformDict, "maxSteps", 2000000, 1, "settling steps");
    if (!(settleDamping < 1))
    {
        FatalIOErrorInFunction(ddaFoam::entryStream(landformDict, "settleDamping"))
            << "Entry 'settleDamping' must be below 1, found " << settleDamping
            << nl << exit(FatalIOError);
    }

    // --- the heap -------------------------------------------------------------
    dda::Landform heap;
    try
    {
        heap = dda::makeLandform(geometry);
    }
    catch (const dda::Error& e)
    {
        FatalIOErrorInFunction(landformDict) << e.what() << nl << exit(FatalIOError);
    }
    Info<< "Landform: alpha " << alphaDeg << " deg, d " << geometry.d << " m, "
        << heap.discs.size() << " discs in " << heap.rows << " rows, "
        << heap.nBase << " base grains ("
        << (geometry.fixedBase ? "fixed" : "free, on a floor wall at y = 0") << ")"
        << nl
        << "    base length " << heap.baseLength() << " m, height "
        << heap.topY << " m, friction angle atan(mu) "
        << std::atan(scene.contact.mu)*180/M_PI << " deg" << nl;

    std::vector<dda::Wall> walls;
    if (!geometry.fixedBase)
    {
        walls.push_back(dda::landformFloor(heap));
        const dda::Wall& w = walls.back();
        Info<< "    free base: a case that runs these discs needs the wall" << nl
            << "        walls ( floor { start (" << w.x0 << " 0); end ("
            << w.x1 << " 0); } );" << nl;
    }

    const scalar runDamping = scene.contact.normalDamping;
    const scalar damping = std::max(runDamping, settleDamping);
    if (runDamping < settleDamping)
    {
        Info<< "    contact normalDamping " << runDamping << " in ddaProperties:"
            << " settling with the settling-only damping ratio " << damping
            << " (settleDamping)" << nl;
    }

    std::unique_ptr<dda::World> world;
    std::unique_ptr<dda::Integrator> integrator;
    try
    {
        world.reset(new dda::World(scene, heap.discs, walls));
        dda::evaluateContacts(*world);
        integrator = integratorChoice->newIntegrator();
    }
    catch (const dda::Error& e)
    {
        FatalErrorInFunction << e.what() << nl << exit(FatalError);
    }
    dda::setContactDamping(*world, damping);

    const scalar g = mag(gravity);
    const dda::Disc& probeDisc = world->discs.back();
    const scalar W = probeDisc.mass*g
        - (scene.fluid ? scene.fluid->rho*probeDisc.volume*g : 0.0);
    const scalar tg = std::sqrt(geometry.d*probeDisc.mass/W);
    const dda::ExplicitIntegrator probe(integ.explicitSettings);
    const scalar dt = probe.stableStep(*world);

    dda::SettleSettings settle;
    settle.dt = dt;
    settle.steps = long(std::ceil(settleTime*tg/dt));
    settle.dampedSteps = long(0.7*settle.steps);
    settle.viscousRate = viscousRate/tg;
    settle.windowSteps = settle.steps - settle.dampedSteps;
    dda::SettleSettings rest;
    rest.dt = dt;
    rest.steps = long(std::ceil(restTime*tg/dt));
    rest.windowSteps = rest.steps;
    const long total = settle.steps + rest.steps;

    Info<< "Settling (" << integ.name << " integrator): t_g = " << tg
        << " s, deltaT " << dt << " s (explicit stable step), "
        << settleTime << " t_g settling + " << restTime << " t_g rest = "
        << total << " steps" << nl;
    if (total > maxSteps)
    {
        FatalIOErrorInFunction(landformDict)
            << "Settling needs " << total << " steps, more than maxSteps "
            << maxSteps << ": the contact stiffness kn = " << scene.contact.kn
            << " N/m gives kn d/W = " << scene.contact.kn*geometry.d/W
            << "; a kn of about 1e4 W/d = " << 1e4*W/geometry.d
            << " N/m keeps overlaps ~1e-4 d per row with ~"
            << label(std::ceil((settleTime + restTime)*tg
                   /(dt*std::sqrt(scene.contact.kn*geometry.d/W/1e4))))
            << " steps. Lower kn, settleTime or raise maxSteps" << nl
            << exit(FatalIOError);
    }

    clockTime clock;
    dda::SettleReport settled, atRest;
    // a progress line every few seconds (progressLine.H) and at the end;
    // the clock is read every 1000 steps only
    ddaFoam::progressLine progress("step", 0, total);
    const label nDiscs = label(heap.discs.size());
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
        settled = dda::settle
        (
            *world, *integrator, settle,
            [&](long n) { progressAt(n, "settling"); }
        );
        dda::setContactDamping(*world, runDamping);
        atRest = dda::settle
        (
            *world, *integrator, rest,
            [&](long n) { progressAt(settle.steps + n, "rest window"); }
        );
    }
    catch (const dda::Error& e)
    {
        FatalErrorInFunction << "Settling failed: " << e.what() << nl
            << exit(FatalError);
    }
    const scalar seconds = clock.elapsedTime();

    const dda::FaceFit left = dda::fitFace
        (world->discs, geometry.d, geometry.alpha, heap.halfWidth, -1);
    const dda::FaceFit right = dda::fitFace
        (world->discs, geometry.d, geometry.alpha, heap.halfWidth, 1);

    Info<< "Settled after " << settled.time << " s (" << settled.steps << " steps):"
        << " largest speed " << settled.largestSpeed << " m/s, largest"
        << " displacement over the last 30 % " << settled.largestDisplacement
        << " d" << nl
        << "Residual motion over the rest window (" << atRest.time << " s, "
        << "contact damping " << runDamping << ", no background damping):" << nl
        << "    largest speed        " << atRest.largestSpeed << " m/s ("
        << atRest.largestSpeed/std::sqrt(g*geometry.d) << " sqrt(g d))" << nl
        << "    largest spin |w| r   " << atRest.largestSpin << " m/s" << nl
        << "    largest displacement " << atRest.largestDisplacement << " d" << nl
        << "    largest overlap      " << atRest.largestOverlap << " d" << nl
        << "    faces (fit of the outermost grain of each row): left "
        << left.angle*180/M_PI << " deg, right " << right.angle*180/M_PI
        << " deg (alpha " << alphaDeg << ")" << nl
        << "    " << total*heap.discs.size()/max(seconds, 1e-9)
        << " disc-steps/s, " << seconds << " s" << nl;

    // the discs at rest: velocities as settled (tiny), time 0
    const fileName out = runTime.path()/discsFile;
    const fileName vtk = runTime.path()/"VTK"/"landform.vtk";
    try
    {
        mkDir(out.path());
        dda::writeDiscsCsv(out, *world);
        mkDir(vtk.path());
        dda::writeVtk(vtk, *world);
    }
    catch (const dda::Error& e)
    {
        FatalErrorInFunction << e.what() << nl << exit(FatalError);
    }
    Info<< "Wrote " << heap.discs.size() << " discs to " << discsFile
        << " and VTK/landform.vtk" << nl << nl << "End" << nl << endl;
    return 0;
}

// ************************************************************************* //
