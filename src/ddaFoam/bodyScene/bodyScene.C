/*---------------------------------------------------------------------------*\
  ddaFoam: the OpenFOAM adapter of the DDA library (src/dda)
\*---------------------------------------------------------------------------*/

#include "bodyScene.H"
#include "ddaDictionaries.H"
#include "ddaSceneDictionaries.H"
#include "ddaFormat.H"
#include "integratorModel.H"
#include "landformDictionaries.H"
#include "OSspecific.H"
#include "vector2D.H"

#include "dda/EnergyLog.hpp"
#include "dda/Restart.hpp"
#include "dda/ContactPass.hpp"
#include "dda/DiscIo.hpp"
#include "dda/Error.hpp"
#include "dda/Threads.hpp"
#include "dda/polygons/PolygonCollision.hpp"
#include "dda/polygons/PolygonIo.hpp"
#include "dda/polygons/PolygonSceneRestart.hpp"
#include "polygonDictionaries.H"
#include "libccdFpeGuard.H"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <sstream>
#include <utility>
#include <vector>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * //

namespace
{

using namespace Foam;

//- The time value of "<prefix><time>.vtk" (prefix "discs_" or
//- "polygons_"), or -1
scalar vtkFileTime(const fileName& name, const word& prefix = "discs_")
{
    const word stem = name.lessExt();
    if (name.ext() != "vtk" || stem.compare(0, prefix.size(), prefix) != 0)
    {
        return -1;
    }
    scalar t = -1;
    return readScalar(stem.substr(prefix.size()), t) ? t : -1;
}

//- The VTK files "<prefix><time>.vtk" of vtkDir before time tStart, sorted
std::vector<dda::SeriesEntry> earlierVtkFiles
(
    const fileName& vtkDir,
    const word& prefix,
    const scalar tStart
)
{
    std::vector<dda::SeriesEntry> series;
    if (!isDir(vtkDir)) return series;
    for (const fileName& f : readDir(vtkDir, fileName::FILE))
    {
        const scalar t = vtkFileTime(f, prefix);
        if (t >= 0 && t < tStart) series.push_back({f, t});
    }
    std::sort
    (
        series.begin(), series.end(),
        [](const dda::SeriesEntry& a, const dda::SeriesEntry& b)
        { return a.time < b.time; }
    );
    return series;
}

//- The discs' file of 'discs { file ...; }' (relative: to the case);
//- FatalIOError when it does not exist
fileName discsFileOf(const dictionary& discsDict, const fileName& casePath)
{
    fileName file = discsDict.get<fileName>("file");
    file.expand();
    if (!file.isAbsolute()) file = casePath/file;
    if (!isFile(file))
    {
        FatalIOErrorInFunction(discsDict)
            << "Entry 'file': cannot find " << file << exit(FatalIOError);
    }
    return file;
}

//- The discs of file; FatalError naming what is wrong
std::vector<dda::Disc> readDiscs(const fileName& file, const dda::DiscDefaults& defaults)
{
    std::vector<dda::Disc> discs;
    try
    {
        discs = dda::readDiscsCsv(file, defaults);
    }
    catch (const dda::Error& e)
    {
        FatalErrorInFunction
            << "Reading the discs: " << e.what() << exit(FatalError);
    }
    return discs;
}

} // End anonymous namespace


const Foam::ddaFoam::validEntries& Foam::ddaFoam::periodicEntries()
{
    static const validEntries list
    (
        "periodic",
        {
            {"origin", mandatory, "m", "x0: the period is [x0, x0 + length)"},
            {"length", mandatory, "m",
                "L > 2 (1 + broadPhaseMargin) x the largest diameter"},
        }
    );
    return list;
}


namespace
{

using namespace Foam;

//- periodic { origin ..; length ..; } (optional), reconciled with a period
//  the caller imposes: the imposed one wins, an entry that differs from it
//  is an error
std::optional<dda::Period> readPeriod
(
    const dictionary& dict,
    const std::optional<dda::Period>& imposed,
    const string& imposedBy
)
{
    std::optional<dda::Period> period;
    const entry* e = dict.findEntry("periodic", keyType::LITERAL);
    if (e && !e->isDict())
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'periodic' must be a dictionary"
            << " { origin <x0 [m]>; length <L [m]>; }" << exit(FatalIOError);
    }
    if (e)
    {
        const dictionary& pd = e->dict();
        dda::Period p;
        p.origin = pd.get<scalar>("origin", keyType::LITERAL);
        if (!std::isfinite(p.origin))
        {
            FatalIOErrorInFunction(pd)
                << "Entry 'origin' of 'periodic' must be finite, found "
                << p.origin << exit(FatalIOError);
        }
        p.length = ddaFoam::getPositive(pd, "length", "period length [m]");
        period = p;
    }
    if (!imposed) return period;

    const scalar tol = 1e-9*imposed->length;
    if
    (
        period
     && (
            mag(period->origin - imposed->origin) > tol
         || mag(period->length - imposed->length) > tol
        )
    )
    {
        FatalIOErrorInFunction(e->dict())
            << "Entry 'periodic' { origin " << period->origin << "; length "
            << period->length << "; } conflicts with the period (origin "
            << imposed->origin << ", length " << imposed->length << ") of "
            << imposedBy.c_str() << ": remove the entry or make it match"
            << exit(FatalIOError);
    }
    return imposed;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

const Foam::ddaFoam::validEntries& Foam::ddaFoam::discsEntries()
{
    static const validEntries list
    (
        "discs",
        {
            {"file", mandatory, "",
                "the discs' csv file (x,y,d required; rho,fixed,vx,vy,omega"
                " optional), relative to the case; createLandform writes it"
                " (default there constant/discs.csv)"},
            {"rho", mandatory, "kg/m^3", "grain density, > 0"},
            {"fixed", "no", "", "the default of the csv's fixed column"},
        }
    );
    return list;
}


const Foam::ddaFoam::validEntries& Foam::ddaFoam::wallEntries()
{
    static const validEntries list
    (
        "wall",
        {
            {"start", mandatory, "m", "first end (x y)"},
            {"end", mandatory, "m", "second end (x y), not start"},
        }
    );
    return list;
}


const Foam::ddaFoam::validEntries& Foam::ddaFoam::guardEntries()
{
    const dda::GuardSettings d;
    static const validEntries list
    (
        "guard",
        {
            {"maxEnergyGrowth", shown(d.maxEnergyGrowth), "-",
                "growth of the conserved total / energy scale; <= 0: off"},
            {"maxOverlap", shown(d.maxOverlap), "-",
                "largest overlap / d; <= 0: off"},
            {"checkFinite", d.checkFinite ? "yes" : "no", "",
                "stop on a non-finite state"},
            {"checkInterval", Foam::name(bodyScene::defaultGuardInterval), "steps",
                "steps between the complete scans of every disc and contact"
                " (and the copies of the last good state); the budget, the"
                " overlap and the energy growth are checked every step, and"
                " the scan is made before every write; >= 1"},
        }
    );
    return list;
}


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::ddaFoam::bodyScene::read()
{
    const dictionary& dict = ddaProperties_;

    // --- settings --------------------------------------------------------
    dda::SceneSettings settings;
    settings.shape = readParticleShape(dict, dda::ParticleShape::sphere);
    const vector2D g = readGravity(dict, true);   // (0 0): collisions, free bodies
    settings.gx = g.x();
    settings.gy = g.y();
    if (dict.found("fluid"))
    {
        settings.fluid = readFluid(dict);
    }

    settings.contact = readContactSettings(dict);
    settings.period = readPeriod(dict, imposedPeriod_, imposedBy_);

    // --- walls -----------------------------------------------------------
    std::vector<dda::Wall> walls;
    if (dict.found("walls"))
    {
        PtrList<entry> wallEntries(dict.lookup("walls"));
        for (const entry& e : wallEntries)
        {
            if (!e.isDict())
            {
                FatalIOErrorInFunction(dict)
                    << "Entry 'walls': '" << e.keyword()
                    << "' must be a dictionary { start (x y); end (x y); }"
                    << exit(FatalIOError);
            }
            const dictionary& wd = e.dict();
            const vector2D a = wd.get<vector2D>("start");
            const vector2D b = wd.get<vector2D>("end");
            dda::Wall w;
            w.x0 = a.x(); w.y0 = a.y(); w.x1 = b.x(); w.y1 = b.y();
            w.name = e.keyword();
            if (!(w.length() > 0) || !std::isfinite(w.length()))
            {
                FatalIOErrorInFunction(wd)
                    << "Wall '" << e.keyword() << "' has zero length: start "
                    << a << ", end " << b << exit(FatalIOError);
            }
            walls.push_back(w);
        }
    }

    // --- polygons (optional): bodies of the World next to the discs, read
    //     by their own reader; a scene without them takes the path below
    if (dict.found("polygons"))
    {
        if (settings.period)
        {
            FatalIOErrorInFunction(dict)
                << "A periodic scene (periodic entry, or a mesh with cyclic"
                << " ends) takes discs only: 'polygons' are not periodic"
                << exit(FatalIOError);
        }
        readPolygonScene(settings, std::move(walls));
        return;
    }

    // --- discs: the start time folder on a restart, else discs.file -------
    const dictionary& discsDict = dict.subDict("discs");
    dda::DiscDefaults defaults;
    defaults.rho = readGrainDensity(dict);
    defaults.fixed = discsDict.getOrDefault<bool>("fixed", false);

    const fileName startDir = casePath()/runTime_.timeName();
    const bool restart = isFile(startDir/"discs.csv");
    fileName discsFile;
    if (restart)
    {
        discsFile = startDir/"discs.csv";
    }
    else
    {
        discsFile = discsFileOf(discsDict, casePath());
    }
    std::vector<dda::Disc> discs = readDiscs(discsFile, defaults);

    try
    {
        world_.reset(new dda::World(settings, std::move(discs), std::move(walls)));
    }
    catch (const dda::Error& e)
    {
        FatalIOErrorInFunction(dict)
            << e.what() << nl << "    (discs from " << discsFile << ")"
            << exit(FatalIOError);
    }
    dda::World& world = *world_;
    world.time = runTime_.value();
    // (on a restart the World is rebuilt below from the start time folder;
    // it is built here first so that bad discs files are reported the same)

    if (restart)
    {
        // discs.csv + contacts.csv + ddaState.csv of the start time folder
        try
        {
            const dda::World restored =
                dda::readRestart(startDir, world.settings, world.walls, defaults);
            *world_ = restored;
        }
        catch (const dda::Error& e)
        {
            FatalErrorInFunction
                << "Restart from " << startDir << ": " << e.what()
                << exit(FatalError);
        }
        Info<< "ddaSolver: restart from " << startDir << ", "
            << world.discs.size() << " discs, " << world.contacts.size()
            << " contacts" << endl;
    }
    else
    {
        dda::evaluateContacts(world);
        const scalar maxOverlap =
            dict.getOrDefault<scalar>("maxInitialOverlap", 0.01);
        if (world.diagnostics.largestOverlapRatio > maxOverlap)
        {
            // Name the worst pair (line numbers: header is line 1)
            const dda::Contact* worst = nullptr;
            scalar worstRatio = 0;
            for (const dda::Contact& c : world.contacts.contacts)
            {
                const scalar dmin = c.wall
                  ? world.discs[c.i].d
                  : std::min(world.discs[c.i].d, world.discs[c.k].d);
                if (-c.gN/dmin > worstRatio) { worstRatio = -c.gN/dmin; worst = &c; }
            }
            FatalIOErrorInFunction(dict)
                << "Discs overlap at the start by " << worstRatio
                << " of their diameter, more than maxInitialOverlap "
                << maxOverlap << ": disc on line " << worst->i + 2 << " of "
                << discsFile << " and "
                << (worst->wall ? "wall " : "disc on line ")
                << (worst->wall ? worst->k : worst->k + 2)
                << exit(FatalIOError);
        }
        Info<< "ddaSolver: " << world.discs.size() << " discs from "
            << discsFile << ", " << world.walls.size() << " walls" << endl;
    }
    if (world.settings.period)
    {
        Info<< "ddaSolver: periodic along x: [" << world.settings.period->origin
            << ", " << world.settings.period->origin + world.settings.period->length
            << "), length " << world.settings.period->length
            << (imposedPeriod_ ? " (from " + imposedBy_ + ")" : string(" (periodic entry)")).c_str()
            << endl;
    }

    // --- integrator ------------------------------------------------------
    integrator_ = integratorModel::New(dict)->newIntegrator();
}


void Foam::ddaFoam::bodyScene::readPolygonScene
(
    const dda::SceneSettings& settings,
    std::vector<dda::Wall> walls
)
{
    const dictionary& dict = ddaProperties_;
    const fileName startDir = casePath()/runTime_.timeName();
    const bool restart = isFile(startDir/"polygons.csv");

    // Read and checked also on a restart, so that bad input reads the same
    std::vector<dda::PolygonBody> polygons = readPolygons(dict, casePath());

    // discs are optional next to polygons
    std::vector<dda::Disc> discs;
    fileName discsFile;
    if (dict.found("discs"))
    {
        const dictionary& discsDict = dict.subDict("discs");
        dda::DiscDefaults defaults;
        defaults.rho = readGrainDensity(dict);
        defaults.fixed = discsDict.getOrDefault<bool>("fixed", false);
        discsFile = discsFileOf(discsDict, casePath());
        discs = readDiscs(discsFile, defaults);
    }

    polygons_ = true;
    try
    {
        dda::registerPolygonContacts();
        world_.reset
        (
            new dda::World(settings, std::move(discs), walls, std::move(polygons))
        );
    }
    catch (const dda::Error& e)
    {
        FatalIOErrorInFunction(dict)
            << e.what() << exit(FatalIOError);
    }

    // --- integrator: both take polygon scenes with the whole contact law
    //     (ExplicitIntegrator.hpp, EnergyConsistentIntegrator.hpp)
    integrator_ = integratorModel::New(dict)->newIntegrator();

    dda::World& scene = *world_;
    if (restart)
    {
        // discs, contacts, ddaState, polygons, polygonContacts, polygonState
        try
        {
            libccdFpeGuard guard;
            scene = dda::readPolygonSceneRestart(startDir, settings, walls);
        }
        catch (const dda::Error& e)
        {
            FatalErrorInFunction
                << "Restart from " << startDir << ": " << e.what()
                << exit(FatalError);
        }
        Info<< "ddaSolver: restart from " << startDir << ", "
            << scene.polygons.size() << " polygons, "
            << scene.discs.size() << " discs, "
            << scene.contacts.size()
            << " contacts" << endl;
        return;
    }

    scene.time = runTime_.value();
    {
        libccdFpeGuard guard;
        dda::evaluateContacts(scene);
    }
    const scalar maxOverlap =
        dict.getOrDefault<scalar>("maxInitialOverlap", 0.01);
    if (scene.diagnostics.largestOverlapRatio > maxOverlap)
    {
        FatalIOErrorInFunction(dict)
            << "Discs overlap at the start by "
            << scene.diagnostics.largestOverlapRatio
            << " of their diameter, more than maxInitialOverlap "
            << maxOverlap << " (discs of " << discsFile << ")"
            << exit(FatalIOError);
    }
    if (scene.diagnostics.largestPolygonOverlapRatio > maxOverlap)
    {
        // name the worst contact with a polygon
        const dda::Contact* worst = nullptr;
        for (const dda::Contact& c : scene.contacts.contacts)
        {
            if (dda::polygonKind(c.kind) && (!worst || c.gN < worst->gN)) worst = &c;
        }
        const char* kinds[] = {"polygon", "disc", "wall"};
        FatalIOErrorInFunction(entryStream(dict, "polygons"))
            << "Entry 'polygons': polygons overlap at the start by "
            << scene.diagnostics.largestPolygonOverlapRatio
            << " of the smaller size,"
            << " more than maxInitialOverlap " << maxOverlap << ": polygon "
            << worst->i << " and "
            << kinds[int(worst->kind) - int(dda::ContactKind::polygonPolygon)]
            << ' ' << worst->k << " (gap " << worst->gN << " m)"
            << exit(FatalIOError);
    }
    Info<< "ddaSolver: " << scene.polygons.size() << " polygons, "
        << scene.discs.size() << " discs, " << scene.walls.size()
        << " walls; integrator " << integrator_->name() << endl;
}


Foam::scalar Foam::ddaFoam::bodyScene::largestOverlapRatio() const
{
    const scalar discs = world().diagnostics.largestOverlapRatio;
    return polygons_
        ? max(discs, world().diagnostics.largestPolygonOverlapRatio) : discs;
}


void Foam::ddaFoam::bodyScene::writePolygonVtk(const word& timeName)
{
    if (!Pstream::master() || !polygons_) return;
    const fileName vtkDir = casePath()/"VTK";
    mkDir(vtkDir);
    const word name = "polygons_" + timeName + ".vtk";
    try
    {
        dda::writePolygonsVtk(vtkDir/name, *world_);
        polygonVtkSeries_.push_back({name, world().time});
        dda::writeVtkSeries(vtkDir/"polygons.vtk.series", polygonVtkSeries_);
    }
    catch (const dda::Error& e)
    {
        FatalErrorInFunction << e.what() << exit(FatalError);
    }
}


void Foam::ddaFoam::bodyScene::checkStableStep(scalar deltaT) const
{
    const scalar stable = integrator_->stableStep(*world_);
    if (deltaT > stable)
    {
        const std::string basis = integrator_->stableStepBasis(*world_);
        FatalIOErrorInFunction(runTime_.controlDict())
            << "Entry 'deltaT' " << deltaT << " is above the stable step "
            << stable << " of the " << integrator_->name() << " integrator ("
            << basis.c_str() << ")." << nl
            << "    Lower deltaT, or use 'integrator energyConsistent;' in "
            << ddaProperties_.objectPath() << exit(FatalIOError);
    }
}


void Foam::ddaFoam::bodyScene::writeState(const word& timeName) const
{
    if (!Pstream::master()) return;
    const fileName dir = casePath()/timeName;
    mkDir(dir);
    try
    {
        if (polygons_) dda::writePolygonRestart(dir, *world_);
        else dda::writeRestart(dir, *world_);
    }
    catch (const dda::Error& e)
    {
        FatalErrorInFunction << e.what() << exit(FatalError);
    }
}


void Foam::ddaFoam::bodyScene::flushEnergyLog() const
{
    if (!energyLog_) return;
    try
    {
        energyLog_->flush();
    }
    catch (const dda::Error& e)
    {
        FatalErrorInFunction << e.what() << exit(FatalError);
    }
}


void Foam::ddaFoam::bodyScene::writeEnergyRow(const dda::StepReport& report)
{
    if (!energyLog_) return;   // not the master
    if (!polygons_)
    {
        energyLog_->write(*world_, report);
        return;
    }
    // The same row for the whole scene: the World's overlap is replaced by
    // the largest of discs and polygons for the write, then restored.
    dda::World& w = *world_;
    const double discOverlap = w.diagnostics.largestOverlapRatio;
    w.diagnostics.largestOverlapRatio = largestOverlapRatio();
    energyLog_->write(w, report);
    w.diagnostics.largestOverlapRatio = discOverlap;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * //

Foam::ddaFoam::bodyScene::bodyScene
(
    const Time& runTime,
    const scalar checkedStep,
    const std::optional<dda::Period>& imposedPeriod,
    const string& imposedBy
)
:
    runTime_(runTime),
    ddaProperties_(ddaPropertiesIO(runTime)),
    startTotal_(0),
    energyScale_(0),
    largestOverlap_(0),
    stepsThisRun_(0),
    newtonIterations_(0),
    stepCpu_(0),
    stepClock_(0),
    stepClockRunning_(false),
    imposedPeriod_(imposedPeriod),
    imposedBy_(imposedBy),
    energyInterval_(defaultEnergyInterval),
    stepsAtRow_(0)
{
    // The library's threads (dda/Threads.hpp): OMP_NUM_THREADS when set, else the cores
    // available in a serial run and 1 per rank in a parallel one (its ranks share the cores,
    // so no rank pins its threads to them: the cores are the MPI launcher's to hand out).
    try
    {
        const bool fromEnvironment =
            std::getenv("OMP_NUM_THREADS") || !Pstream::parRun();
        dda::setThreadCount(fromEnvironment ? dda::defaultThreadCount() : 1);
        dda::setThreadPinning(!Pstream::parRun() && dda::defaultThreadPinning());
    }
    catch (const dda::Error& e)
    {
        FatalErrorInFunction << e.what() << exit(FatalError);
    }
    Info<< "DDA: " << dda::threadCount() << " thread(s) per process" << endl;
    read();
    energyInterval_ =
        getLabelOrDefault
        (
            ddaProperties_, "energyInterval", defaultEnergyInterval, 1,
            "DDA steps between energy rows"
        );
    if (checkedStep < 0) checkStableStep(runTime_.deltaTValue());
    else if (checkedStep > 0) checkStableStep(checkedStep);

    // --- the blow-up guard (StabilityGuard.hpp)
    {
        dda::GuardSettings gs;
        gs.integrator = integrator_->name();
        // the copy doubles the World's memory: above the limit the last
        // written time folder is the last good state
        gs.keepLastGood =
            label(world_->discs.size() + world_->polygons.size())
         <= keepLastGoodLimit;
        gs.checkInterval = defaultGuardInterval;
        if (const dictionary* gd = ddaProperties_.findDict("guard"))
        {
            gs.maxEnergyGrowth =
                gd->getOrDefault<scalar>("maxEnergyGrowth", gs.maxEnergyGrowth);
            gs.maxOverlap = gd->getOrDefault<scalar>("maxOverlap", gs.maxOverlap);
            gs.checkFinite = gd->getOrDefault<bool>("checkFinite", gs.checkFinite);
            gs.checkInterval =
                getLabelOrDefault
                (
                    *gd, "checkInterval", gs.checkInterval, 1,
                    "DDA steps between complete scans"
                );
        }
        try
        {
            guard_.reset(new dda::StabilityGuard(gs));
        }
        catch (const dda::Error& e)
        {
            FatalIOErrorInFunction(ddaProperties_)
                << "Entry 'guard': " << e.what() << exit(FatalIOError);
        }
        guard_->reset(*world_);
        keepLastGood_ = gs.keepLastGood;
    }

    // --- checks done: outputs from here on
    world_->updateEnergy();
    startTotal_ = energy().total();
    energyScale_ = energy().kinetic + energy().elastic();
    largestOverlap_ = largestOverlapRatio();

    outDir_ = casePath()/"postProcessing"/"dda"/runTime_.timeName();
    if (!Pstream::master())
    {
        cpu_.cpuTimeIncrement();
        return;     // the files are the master's
    }
    mkDir(outDir_);
    try
    {
        energyLog_.reset(new dda::EnergyLog(outDir_/"energy.dat"));
    }
    catch (const dda::Error& e)
    {
        FatalErrorInFunction << e.what() << exit(FatalError);
    }
    writeEnergyRow(dda::StepReport());

    // VTK series: keep the files of earlier runs up to the start time
    const fileName vtkDir = casePath()/"VTK";
    const scalar tStart = runTime_.value() - 0.5*runTime_.deltaTValue();
    vtkSeries_ = earlierVtkFiles(vtkDir, "discs_", tStart);
    if (polygons_)
    {
        polygonVtkSeries_ = earlierVtkFiles(vtkDir, "polygons_", tStart);
        if (runTime_.timeIndex() == 0 || polygonVtkSeries_.empty())
        {
            writePolygonVtk(runTime_.timeName());
        }
    }
    const bool discsVtk = !polygons_ || !world().discs.empty();
    if (discsVtk && (runTime_.timeIndex() == 0 || vtkSeries_.empty()))
    {
        // the start state in the series (its time folder already exists)
        mkDir(vtkDir);
        const word name = "discs_" + runTime_.timeName() + ".vtk";
        dda::writeVtk(vtkDir/name, world());
        vtkSeries_.push_back({name, runTime_.value()});
        dda::writeVtkSeries(vtkDir/"discs.vtk.series", vtkSeries_);
    }
    cpu_.cpuTimeIncrement();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * //

void Foam::ddaFoam::bodyScene::step(scalar dt)
{
    if (!stepClockRunning_)
    {
        stepClock_ = std::clock();
        stepClockRunning_ = true;
    }
    energyRowAfter(stepOnce(dt));
}


void Foam::ddaFoam::bodyScene::stopStepClock() const
{
    if (!stepClockRunning_) return;
    stepCpu_ += scalar(std::clock() - stepClock_)/CLOCKS_PER_SEC;
    stepClockRunning_ = false;
}


void Foam::ddaFoam::bodyScene::energyRowAfter(const dda::StepReport& report)
{
    sinceRow_.newtonIterations += report.newtonIterations;
    sinceRow_.residual = max(sinceRow_.residual, report.residual);
    const bool due =
        stepsThisRun_ - stepsAtRow_ >= energyInterval_
     || runTime_.writeTime()
     || runTime_.value() > runTime_.endTime().value() - 0.5*runTime_.deltaTValue();
    if (!due) return;
    writeEnergyRow(sinceRow_);
    sinceRow_ = dda::StepReport();
    stepsAtRow_ = stepsThisRun_;
}


void Foam::ddaFoam::bodyScene::advance(scalar dt, label nSub)
{
    advance(dt, nSub, std::function<void(scalar)>());
}


void Foam::ddaFoam::bodyScene::advance
(
    scalar dt,
    label nSub,
    const std::function<void(scalar)>& beforeStep
)
{
    stopStepClock();
    const std::clock_t c0 = std::clock();
    const scalar h = dt/max(nSub, label(1));
    // the caller's clock steps by dt (the fluid's: its time plus deltaT)
    const scalar end = world_->time + dt;
    dda::StepReport total;
    for (label k = 0; k < max(nSub, label(1)); ++k)
    {
        if (beforeStep)
        {
            // the caller's loads of this sub-step (the drag of the grains in
            // flight) fail as a step does: the World is still good
            try
            {
                beforeStep(h);
            }
            catch (const dda::Error& e)
            {
                stepFailed(e.what(), h);
            }
        }
        // the copy of the last good state once per fluid step, not per
        // sub-step: a restart from it starts at a time of the flow fields
        const bool last = k == max(nSub, label(1)) - 1;
        const dda::StepReport r =
            stepOnce(h, last, last ? std::optional<scalar>(end) : std::nullopt);
        total.newtonIterations += r.newtonIterations;
        total.residual = max(total.residual, r.residual);
    }
    energyRowAfter(total);
    stepCpu_ += scalar(std::clock() - c0)/CLOCKS_PER_SEC;
}


void Foam::ddaFoam::bodyScene::advancedOutside
(
    scalar dt,
    label nSub,
    scalar cpuSeconds
)
{
    stopStepClock();
    if (guard_)
    {
        // the nSub sub-steps count towards the guard's checkInterval as
        // in a run that observes each: its scans (and last good states)
        // fall at the same steps
        const dda::GuardVerdict v = look(false, int(max(nSub, label(1))));
        if (!v.ok()) guardFailed(v, dt/max(nSub, label(1)));
    }
    stepsThisRun_ += nSub;
    energyScale_ = max(energyScale_, energy().kinetic + energy().elastic());
    largestOverlap_ = max(largestOverlap_, largestOverlapRatio());
    energyRowAfter(dda::StepReport());
    stepCpu_ += cpuSeconds;
}


void Foam::ddaFoam::bodyScene::stepFailed(const std::string& why, scalar dt)
{
    // The World is still at its last good state: keep it on disk. Every
    // rank of a replicated run fails here (the same scene): none aborts
    // the run before the master has written it
    const word lastGood = Time::timeName(world().time);
    writeState(lastGood);
    flushEnergyLog();
    waitForMaster();
    FatalErrorInFunction
        << "The DDA step from time " << world().time << " (step "
        << label(world().diagnostics.steps) + 1 << ", deltaT " << dt
        << ") failed:" << nl << "    " << why.c_str() << nl
        << "    The last good state is written in "
        << casePath()/lastGood << exit(FatalError);
}


dda::StepReport Foam::ddaFoam::bodyScene::stepOnce
(
    scalar dt,
    bool keep,
    const std::optional<scalar>& endTime
)
{
    dda::StepReport report;
    try
    {
        if (testStepFails(label(world_->diagnostics.steps) + 1, false))
        {
            throw dda::Error("DDAFOAM_TEST_FAIL_STEP: a failure for the tests");
        }
        if (polygons_)
        {
            libccdFpeGuard guard;
            report = integrator_->step(*world_, dt);
        }
        else
        {
            report = integrator_->step(*world_, dt);
        }
    }
    catch (const dda::Error& e)
    {
        stepFailed(e.what(), dt);
    }
    // the sum of the sub-steps differs from the caller's clock in the last
    // bits: the state the guard keeps has the caller's time
    if (endTime) world_->time = *endTime;
    if (guard_)
    {
        const dda::GuardVerdict v = guard_->observe(*world_, keep);
        if (!v.ok()) guardFailed(v, dt);
    }
    ++stepsThisRun_;
    newtonIterations_ += report.newtonIterations;
    energyScale_ = max
    (
        energyScale_,
        energy().kinetic + energy().elastic()
    );
    largestOverlap_ = max(largestOverlap_, largestOverlapRatio());
    return report;
}


bool Foam::ddaFoam::bodyScene::testStepFails(const label step, const bool shared)
{
    static const char* const name = "DDAFOAM_TEST_FAIL_STEP";
    static const std::pair<label, label> at = []
    {
        const char* env = std::getenv(name);
        if (!env || !*env) return std::make_pair(label(-1), label(-1));
        std::istringstream is(env);
        long s = -1, r = -1;
        std::string rest;
        if (!(is >> s >> r) || (is >> rest) || s < 1 || r < 0)
        {
            FatalErrorInFunction
                << "Environment variable " << name << " = '" << env
                << "': expected 'STEP RANK' (a DDA step >= 1, a rank >= 0)"
                << exit(FatalError);
        }
        return std::make_pair(label(s), label(r));
    }();
    if (at.first < 0 || step != at.first) return false;
    return !shared || at.second == Pstream::myProcNo();
}


void Foam::ddaFoam::bodyScene::waitForMaster() const
{
    if (Pstream::parRun())
    {
        bool written = true;
        reduce(written, andOp<bool>());
    }
}


std::string Foam::ddaFoam::bodyScene::everyRanksText
(
    const std::string& mine,
    const bool nameRanks
)
{
    if (!Pstream::parRun()) return mine;
    List<string> all(Pstream::nProcs());
    all[Pstream::myProcNo()] = mine;
    Pstream::gatherList(all);
    Pstream::scatterList(all);
    // nameRanks: one line per distinct text, after the ranks that gave it
    // (the guard's verdict on the scene's budget reads the same on every
    // rank that finds it)
    std::vector<std::pair<std::string, std::vector<label>>> texts;
    forAll(all, r)
    {
        if (all[r].empty()) continue;
        auto same = std::find_if
        (
            texts.begin(), texts.end(),
            [&](const auto& t) { return nameRanks && t.first == all[r]; }
        );
        if (same == texts.end())
        {
            texts.push_back({std::string(all[r]), {r}});
        }
        else
        {
            same->second.push_back(r);
        }
    }
    std::string joined;
    for (const auto& t : texts)
    {
        std::string who;
        if (nameRanks)
        {
            const std::vector<label>& ranks = t.second;
            who = ranks.size() == 1 ? "rank " : "ranks ";
            for (std::size_t k = 0; k < ranks.size(); ++k)
            {
                if (k > 0) who += k + 1 == ranks.size() ? " and " : ", ";
                who += std::to_string(ranks[k]);
            }
            who += ": ";
        }
        joined += (joined.empty() ? "" : "\n    ") + who + t.first;
    }
    return joined;
}


bool Foam::ddaFoam::bodyScene::shareGuard(sharedGuard& shared)
{
    sharedGuard_ = &shared;
    if (guard_) guard_->dropLastGood();
    return guard_ && keepLastGood_;
}


dda::GuardVerdict Foam::ddaFoam::bodyScene::look
(
    const bool full,
    const int steps
)
{
    const dda::World& w =
        sharedGuard_ ? sharedGuard_->guardView(*world_) : *world_;
    if (sharedGuard_) guard_->nameDiscs(&sharedGuard_->discIds());
    dda::GuardVerdict v = guard_->observe(w, true, full, steps);
    guard_->nameDiscs(nullptr);
    bool ok = v.ok();
    if (Pstream::parRun())
    {
        // each rank has looked at its part (a shared scene's, or at a
        // write the master alone at the contacts): every rank stops with
        // any rank's verdict (the stop's gathers are collective)
        reduce(ok, andOp<bool>());
        if (!ok)
        {
            const std::string why =
                everyRanksText(v.ok() ? "" : v.message, true);
            if (v.ok())
            {
                v.failure = dda::GuardFailure::nonFinite;
                v.time = world_->time;
            }
            v.message = why;
        }
    }
    // a complete scan that passed on every rank has kept this state
    if (sharedGuard_) sharedGuard_->guardLooked(ok && guard_->callsSinceScan() == 0);
    return v;
}


Foam::word Foam::ddaFoam::bodyScene::writeLastGood()
{
    word where = "the last written time folder";
    if
    (
        sharedGuard_
      ? sharedGuard_->restoreLastGood(*world_)
      : guard_ && guard_->lastGood()
    )
    {
        if (!sharedGuard_) *world_ = *guard_->lastGood();
        where = Time::timeName(world_->time);
        writeState(where);
        where = casePath()/where;
    }
    flushEnergyLog();
    // none aborts the run before the master has written the last good state
    waitForMaster();
    return where;
}


void Foam::ddaFoam::bodyScene::guardFailed
(
    const dda::GuardVerdict& v,
    const scalar dt
)
{
    // every rank stops here (the same scene, the same verdict)
    const label failedStep = world_->diagnostics.steps;
    const word where = writeLastGood();
    FatalErrorInFunction
        << "The DDA run went wrong in the step to time " << v.time
        << " (step " << failedStep << ", deltaT "
        << dt << "):" << nl << "    " << v.message.c_str() << nl
        << "    The last good state is in " << where.c_str() << nl
        << "    (the limits are in the 'guard' dictionary of "
        << ddaProperties_.objectPath() << ")" << exit(FatalError);
}


void Foam::ddaFoam::bodyScene::stepFailedOnSomeRank(const std::string& mine)
{
    const std::string reason = everyRanksText(mine);
    const word where = writeLastGood();
    FatalErrorInFunction
        << "A DDA sub-step failed:" << nl << "    " << reason.c_str() << nl
        << "    The last good state is in " << where.c_str()
        << exit(FatalError);
}


void Foam::ddaFoam::bodyScene::write()
{
    stopStepClock();
    // the complete scan before anything of this state is written
    if (guard_)
    {
        const dda::GuardVerdict v = look(true, 1);
        if (!v.ok()) guardFailed(v, runTime_.deltaTValue());
    }
    const word timeName = runTime_.timeName();
    writeState(timeName);
    if (!Pstream::master()) return;
    writePolygonVtk(timeName);
    if (polygons_ && world().discs.empty()) return;
    const word name = "discs_" + timeName + ".vtk";
    const fileName vtkDir = casePath()/"VTK";
    mkDir(vtkDir);
    dda::writeVtk(vtkDir/name, world());
    vtkSeries_.push_back({name, world().time});
    dda::writeVtkSeries(vtkDir/"discs.vtk.series", vtkSeries_);
}


void Foam::ddaFoam::bodyScene::summary
(
    const word& solver,
    const std::string& rest
) const
{
    stopStepClock();
    const scalar cpu = const_cast<cpuTime&>(cpu_).elapsedCpuTime();
    label nFree = 0;
    for (const dda::Disc& d : world().discs) nFree += d.fixed ? 0 : 1;
    label nFreePolygons = 0;
    for (const dda::PolygonBody& p : world().polygons)
    {
        nFreePolygons += p.fixed ? 0 : 1;
    }
    const scalar drift = energy().total() - startTotal_;
    const scalar scale = max(energyScale_, VSMALL);
    // body-steps: free discs and free polygons, over the steps' CPU only
    const scalar rate =
        stepCpu_ > 0 ? (nFree + nFreePolygons)*stepsThisRun_/stepCpu_ : 0;
    const scalar newtonPerStep =
        stepsThisRun_ > 0 ? scalar(newtonIterations_)/stepsThisRun_ : 0;

    Info<< nl << solver << ": " << integrator_->name() << ", " << stepsThisRun_
        << " steps of " << nFree << " free discs";
    if (polygons_)
    {
        Info<< " and " << nFreePolygons << " free polygons";
    }
    Info<< ":" << nl
        << "    energy drift " << drift << " J (" << drift/scale
        << " of the largest kinetic+elastic energy " << scale << " J)" << nl
        << "    largest overlap " << largestOverlap_ << " d" << nl
        << "    Newton iterations per step " << newtonPerStep << nl
        << "    CPU "
        << format
           (
               "%.4g s: %s %.4g s (%.4g %s over them), %s %.4g s",
               cpu, polygons_ ? "bodies" : "discs", stepCpu_, rate,
               polygons_ ? "body-steps/s" : "disc-steps/s", rest.c_str(),
               max(cpu - stepCpu_, scalar(0))
           ).c_str() << nl
        << "    libccd calls " << dda::poly::libccdCalls() << endl;

    if (!Pstream::master()) return;
    OFstream os(outDir_/"summary.dat");
    os.precision(10);
    os  << "# integrator steps freeDiscs energyDrift relativeEnergyDrift"
        << " largestOverlap newtonPerStep cpu_s discStepsPerSecond"
        << " discCpu_s\n"
        << integrator_->name() << ' ' << stepsThisRun_ << ' ' << nFree << ' '
        << drift << ' ' << drift/scale << ' ' << largestOverlap_ << ' '
        << newtonPerStep << ' ' << cpu << ' ' << rate << ' ' << stepCpu_
        << '\n';
}


// ************************************************************************* //
