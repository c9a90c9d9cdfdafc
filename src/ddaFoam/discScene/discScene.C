/*---------------------------------------------------------------------------*\
  ddaFoam: the OpenFOAM adapter of the DDA library (src/dda)
\*---------------------------------------------------------------------------*/

#include "discScene.H"
#include "ddaDictionaries.H"
#include "ddaSceneDictionaries.H"
#include "OSspecific.H"
#include "vector2D.H"

#include "dda/EnergyLog.hpp"
#include "dda/IntegratorFactory.hpp"
#include "dda/Restart.hpp"
#include "dda/ContactPass.hpp"
#include "dda/DiscIo.hpp"
#include "dda/Error.hpp"
#include "dda/ExplicitIntegrator.hpp"

#include <algorithm>
#include <cmath>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * //

namespace
{

using namespace Foam;

//- The time value of "discs_<time>.vtk", or -1
scalar vtkFileTime(const fileName& name)
{
    const word stem = name.lessExt();
    if (name.ext() != "vtk" || stem.compare(0, 6, "discs_") != 0) return -1;
    scalar t = -1;
    return readScalar(stem.substr(6), t) ? t : -1;
}

} // End anonymous namespace


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::ddaFoam::discScene::read()
{
    const dictionary& dict = ddaProperties_;

    // --- settings --------------------------------------------------------
    dda::SceneSettings settings;
    settings.shape = readParticleShape(dict, dda::ParticleShape::sphere);
    const vector2D g = readGravity(dict);
    settings.gx = g.x();
    settings.gy = g.y();
    if (dict.found("fluid"))
    {
        settings.fluid = readFluid(dict);
    }

    settings.contact = readContactSettings(dict);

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
        discsFile = discsDict.get<fileName>("file");
        discsFile.expand();
        if (!discsFile.isAbsolute()) discsFile = casePath()/discsFile;
        if (!isFile(discsFile))
        {
            FatalIOErrorInFunction(discsDict)
                << "Entry 'file': cannot find " << discsFile
                << exit(FatalIOError);
        }
    }

    std::vector<dda::Disc> discs;
    try
    {
        discs = dda::readDiscsCsv(discsFile, defaults);
    }
    catch (const dda::Error& e)
    {
        FatalErrorInFunction
            << "Reading the discs: " << e.what() << exit(FatalError);
    }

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

    // --- integrator ------------------------------------------------------
    const integratorSettings integrator = readIntegrator(dict);
    integrator_ = dda::makeIntegrator
    (
        integrator.name, integrator.explicitSettings, integrator.implicitSettings
    );
}


void Foam::ddaFoam::discScene::checkStableStep(scalar deltaT) const
{
    const auto* expl = dynamic_cast<const dda::ExplicitIntegrator*>(integrator_.get());
    if (!expl) return;
    const scalar stable = expl->stableStep(*world_);
    if (deltaT > stable)
    {
        FatalIOErrorInFunction(runTime_.controlDict())
            << "Entry 'deltaT' " << deltaT << " is above the stable step "
            << stable << " of the explicit integrator (safety factor "
            << expl->settings().safetyFactor << " times the critical step "
            << dda::explicitCriticalStep(*world_) << " of the stiffest contact,"
            << " kn " << world_->settings.contact.kn << ")." << nl
            << "    Lower deltaT, or use 'integrator energyConsistent;' in "
            << ddaProperties_.objectPath() << exit(FatalIOError);
    }
}


void Foam::ddaFoam::discScene::writeState(const word& timeName) const
{
    if (!Pstream::master()) return;
    const fileName dir = casePath()/timeName;
    mkDir(dir);
    try
    {
        dda::writeRestart(dir, *world_);
    }
    catch (const dda::Error& e)
    {
        FatalErrorInFunction << e.what() << exit(FatalError);
    }
}


void Foam::ddaFoam::discScene::writeEnergyRow(const dda::StepReport& report)
{
    if (!energyLog_) return;   // not the master
    energyLog_->write(*world_, report);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * //

Foam::ddaFoam::discScene::discScene
(
    const Time& runTime,
    const scalar checkedStep
)
:
    runTime_(runTime),
    ddaProperties_
    (
        IOobject
        (
            "ddaProperties",
            runTime.constant(),
            runTime,
            IOobject::MUST_READ,
            IOobject::NO_WRITE
        )
    ),
    startTotal_(0),
    energyScale_(0),
    largestOverlap_(0),
    stepsThisRun_(0),
    newtonIterations_(0)
{
    read();
    if (checkedStep < 0) checkStableStep(runTime_.deltaTValue());
    else if (checkedStep > 0) checkStableStep(checkedStep);

    // --- checks done: outputs from here on
    world_->updateEnergy();
    startTotal_ = world_->energy.total();
    energyScale_ = world_->energy.kinetic + world_->energy.elastic();
    largestOverlap_ = world_->diagnostics.largestOverlapRatio;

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
    if (isDir(vtkDir))
    {
        for (const fileName& f : readDir(vtkDir, fileName::FILE))
        {
            const scalar t = vtkFileTime(f);
            if (t >= 0 && t < runTime_.value() - 0.5*runTime_.deltaTValue())
            {
                vtkSeries_.push_back({f, t});
            }
        }
        std::sort
        (
            vtkSeries_.begin(), vtkSeries_.end(),
            [](const dda::SeriesEntry& a, const dda::SeriesEntry& b)
            { return a.time < b.time; }
        );
    }
    if (runTime_.timeIndex() == 0 || vtkSeries_.empty())
    {
        // the start state in the series (its time folder already exists)
        mkDir(vtkDir);
        const word name = "discs_" + runTime_.timeName() + ".vtk";
        dda::writeVtk(vtkDir/name, *world_);
        vtkSeries_.push_back({name, runTime_.value()});
        dda::writeVtkSeries(vtkDir/"discs.vtk.series", vtkSeries_);
    }
    cpu_.cpuTimeIncrement();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * //

void Foam::ddaFoam::discScene::step(scalar dt)
{
    writeEnergyRow(stepOnce(dt));
}


void Foam::ddaFoam::discScene::advance(scalar dt, label nSub)
{
    const scalar h = dt/max(nSub, label(1));
    dda::StepReport total;
    for (label k = 0; k < max(nSub, label(1)); ++k)
    {
        const dda::StepReport r = stepOnce(h);
        total.newtonIterations += r.newtonIterations;
        total.residual = max(total.residual, r.residual);
    }
    writeEnergyRow(total);
}


dda::StepReport Foam::ddaFoam::discScene::stepOnce(scalar dt)
{
    dda::StepReport report;
    try
    {
        report = integrator_->step(*world_, dt);
    }
    catch (const dda::Error& e)
    {
        // The World is still at its last good state: keep it on disk.
        const word lastGood = Time::timeName(world_->time);
        writeState(lastGood);
        FatalErrorInFunction
            << "The DDA step from time " << world_->time << " (step "
            << label(world_->diagnostics.steps) + 1 << ", deltaT " << dt
            << ") failed:" << nl << "    " << e.what() << nl
            << "    The last good state is written in "
            << casePath()/lastGood << exit(FatalError);
    }
    ++stepsThisRun_;
    newtonIterations_ += report.newtonIterations;
    energyScale_ = max
    (
        energyScale_,
        world_->energy.kinetic + world_->energy.elastic()
    );
    largestOverlap_ = max(largestOverlap_, world_->diagnostics.largestOverlapRatio);
    return report;
}


void Foam::ddaFoam::discScene::write()
{
    const word timeName = runTime_.timeName();
    writeState(timeName);
    if (!Pstream::master()) return;
    const word name = "discs_" + timeName + ".vtk";
    const fileName vtkDir = casePath()/"VTK";
    mkDir(vtkDir);
    dda::writeVtk(vtkDir/name, *world_);
    vtkSeries_.push_back({name, world_->time});
    dda::writeVtkSeries(vtkDir/"discs.vtk.series", vtkSeries_);
}


void Foam::ddaFoam::discScene::summary() const
{
    const scalar cpu = const_cast<cpuTime&>(cpu_).elapsedCpuTime();
    label nFree = 0;
    for (const dda::Disc& d : world_->discs) nFree += d.fixed ? 0 : 1;
    const scalar drift = world_->energy.total() - startTotal_;
    const scalar scale = max(energyScale_, VSMALL);
    const scalar rate = cpu > 0 ? nFree*stepsThisRun_/cpu : 0;
    const scalar newtonPerStep =
        stepsThisRun_ > 0 ? scalar(newtonIterations_)/stepsThisRun_ : 0;

    Info<< nl << "ddaSolver: " << integrator_->name() << ", " << stepsThisRun_
        << " steps of " << nFree << " free discs:" << nl
        << "    energy drift " << drift << " J (" << drift/scale
        << " of the largest kinetic+elastic energy " << scale << " J)" << nl
        << "    largest overlap " << largestOverlap_ << " d" << nl
        << "    Newton iterations per step " << newtonPerStep << nl
        << "    CPU " << cpu << " s, " << rate << " disc-steps/s" << endl;

    if (!Pstream::master()) return;
    OFstream os(outDir_/"summary.dat");
    os.precision(10);
    os  << "# integrator steps freeDiscs energyDrift relativeEnergyDrift"
        << " largestOverlap newtonPerStep cpu_s discStepsPerSecond\n"
        << integrator_->name() << ' ' << stepsThisRun_ << ' ' << nFree << ' '
        << drift << ' ' << drift/scale << ' ' << largestOverlap_ << ' '
        << newtonPerStep << ' ' << cpu << ' ' << rate << '\n';
}


// ************************************************************************* //
