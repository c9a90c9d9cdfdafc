/*---------------------------------------------------------------------------*\
  ddaFoam: the OpenFOAM adapter of the DDA library (src/dda)
-------------------------------------------------------------------------------
Class
    Foam::ddaFoam::bodyScene

Description
    The scene of bodies of an OpenFOAM case (discs, and polygons when the
    case has them): reads constant/ddaProperties and the bodies' files (or,
    on a restart, the state in the start time folder), builds the dda::World
    and its integrator, advances it, and writes its state into the case's
    time folders.

    \verbatim
    particleShape   cylinder;              // cylinder | sphere
    gravity         (0 -9.81);
    fluid           { rho 1000; nu 1e-6; } // optional: buoyancy
    integrator      energyConsistent;      // energyConsistent | explicit
    energyConsistent { tolerance 1e-10; maxIterations 25; }   // optional
    explicit        { safetyFactor 0.3; }                     // optional
    contact         { kn 1e7; kt 1e7; mu 0.5; normalDamping 0; }
    discs           { file "constant/discs.csv"; rho 2650; }
    walls           ( floor { start (-1 0); end (1 0); } );  // optional
    maxInitialOverlap 0.01;                // optional, fraction of d
    energyInterval  10;                    // optional: steps between energy rows
    guard                                  // optional: the blow-up guard
    {
        maxEnergyGrowth 0.1;  // growth of the conserved total / energy scale
        maxOverlap      0.1;  // largest overlap / d
        checkFinite     yes;
        checkInterval   100;  // steps between complete scans
    }
    polygons        ( { vertices ((0 0) (0.01 0) (0.01 0.01) (0 0.01));
                        rho 2650; fixed no; } );                // optional
    periodic        { origin 0; length 0.1; }  // optional: periodic along x
    \endverbatim

    Periodic scenes (optional; dda::Period, World.hpp): a disc whose centre
    leaves [origin, origin + length) re-enters at the other end with its
    velocity, spin and contacts, and pairs across the ends are found through
    their nearest image (fixed discs included, walls not). length must exceed
    twice (1 + broadPhaseMargin) d_max and every disc must start inside the
    period. A caller may impose the period (ddaPisoFoam: the mesh's, when its
    streamwise ends are a cyclic pair): an entry that differs from it by more
    than 1e-9 of its length is an error; without the entry the imposed one is
    taken. Restart files record the period and must match it.

    Polygons (optional, physics.md "Polygon bodies"): with a
    'polygons' entry (polygonDictionaries.H: the list above or
    polygons { file "constant/polygons.csv"; }) the World holds polygon
    bodies next to the discs, advanced by the integrators of polygon scenes
    (explicit or energyConsistent, both with the discs' contact law),
    'discs' becomes optional, and every
    write time also holds polygons.csv, polygonContacts.csv and
    polygonState.csv (restart), with VTK/polygons_<time>.vtk and
    VTK/polygons.vtk.series. Without 'polygons' nothing of this is built:
    the scene is a plain dda::World and libccd (linked into
    libddaFoam.so through libdda_polygons.a) is never called; the summary
    prints the number of libccd calls of the run.

    Output, per write time:
        <time>/discs.csv        id,x,y,theta,vx,vy,omega,d,fixed,rho
        <time>/contacts.csv     contact list with tangential history
        <time>/ddaState.csv     time, step count and the energy accumulators
        VTK/discs_<time>.vtk and VTK/discs.vtk.series
    and a row of postProcessing/dda/<startTime>/energy.dat every
    energyInterval DDA steps (default 10: a row, twelve numbers printed,
    costs about a step of 100 discs), at every write time and at the end
    time (its newtonIterations the sum over the steps since the previous
    row, its residual their largest); at
    the end postProcessing/dda/<startTime>/summary.dat, a '#' line naming
    the columns and one row:
        integrator steps freeDiscs energyDrift relativeEnergyDrift
        largestOverlap newtonPerStep cpu_s discStepsPerSecond discCpu_s
    cpu_s the run's CPU seconds since the scene was built, discCpu_s those
    of the DDA steps alone (step, advance), discStepsPerSecond over
    discCpu_s (in ddaPisoFoam the flow is the rest of cpu_s).

    Everything is read and checked in the constructor, before any output;
    unknown entries are checked by the caller before it builds the scene
    (ddaPropertiesEntries().check: ddaSolver, bedCoupling::New), so that
    ddaPisoFoam checks the file once, with or without the coupling.
    A step that fails (Newton does not converge, explicit step above the
    stable step, non-finite state) leaves the World at its last good state,
    which is written to its time folder before the FatalError.  The guard
    (StabilityGuard.hpp) checks the budget, the overlap and the energy
    growth every step, and scans every disc and contact (and copies the
    state as the last good one) every checkInterval steps and before every
    write: a failure restores the state of its last scan, at most
    checkInterval steps old (scenes above keepLastGoodLimit discs keep no
    copy: the last written time folder is then the last good state).

    In a parallel run (ddaPisoFoam -parallel) every rank holds the whole
    scene and advances it identically (or, with discDecomposition shared,
    each rank advances its share and the scene is merged back:
    advancedOutside); files are read from and written to the global case
    folder (not processorN), by the master only.

SourceFiles
    bodyScene.C

\*---------------------------------------------------------------------------*/

#ifndef ddaFoam_bodyScene_H
#define ddaFoam_bodyScene_H

#include "Time.H"
#include "IOdictionary.H"
#include "OFstream.H"
#include "autoPtr.H"
#include "clockTime.H"
#include "cpuTime.H"

#include "dda/World.hpp"
#include "dda/Integrator.hpp"
#include "dda/VtkWriter.hpp"
#include "dda/EnergyLog.hpp"
#include "dda/StabilityGuard.hpp"

#include <ctime>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

namespace Foam
{
namespace ddaFoam
{

//- What each rank's guard watches and keeps in a scene shared out over
//  ranks (parallel/discDecomposition.H): its own discs and contacts, with
//  the scene's budget, time and overlap; the ranks' verdicts are reduced
class sharedGuard
{
public:

    virtual ~sharedGuard() = default;

    //- The World this rank's guard looks at, the scene's budget, time and
    //  diagnostics in it (scene: the scene's discs and these), until
    //  guardLooked
    virtual const dda::World& guardView(const dda::World& scene) = 0;

    //- After the look (kept: every rank's guard passed a complete scan
    //  that keeps, so the view is the last good state; the same on every
    //  rank)
    virtual void guardLooked(bool kept) = 0;

    //- Restores the last good state into scene (its discs and contacts on
    //  the master, its budget, time and diagnostics on every rank);
    //  collective; false when none is kept
    virtual bool restoreLastGood(dda::World& scene) = 0;

    //- The scene's numbers of the view's discs (the guard's messages name
    //  them so; empty: the view is the scene)
    virtual const std::vector<int>& discIds() const = 0;
};


class bodyScene
{
    // Private data

        const Time& runTime_;
        IOdictionary ddaProperties_;
        std::unique_ptr<dda::World> world_;
        std::unique_ptr<dda::Integrator> integrator_;

        //- Blow-up guard after every step: guard { ... }
        std::unique_ptr<dda::StabilityGuard> guard_;

        //- Where the guard looks and what it keeps in a shared scene
        //  (shareGuard; not owned), else nullptr
        sharedGuard* sharedGuard_ = nullptr;

        //- The guard's copy was asked for (keepLastGoodLimit), whoever
        //  keeps it
        bool keepLastGood_ = false;

        //- The case has 'polygons' (the World holds them next to the discs)
        bool polygons_ = false;
        std::vector<dda::SeriesEntry> polygonVtkSeries_;

        //- Energy total at the start of this run, and the largest
        //  kinetic + elastic energy seen (the scale of the drift)
        scalar startTotal_;
        scalar energyScale_;
        scalar largestOverlap_;
        label stepsThisRun_;
        label newtonIterations_;
        cpuTime cpu_;

        //- CPU seconds inside step() and advance(): the discs' own time,
        //  apart from a flow solver's.  The clock of step() runs across
        //  consecutive calls (a CPU clock is a system call, ~1 us: per step
        //  it would cost 2 % of a step of 1,000 discs) and is read when
        //  something else starts: write(), advance(), summary()
        mutable scalar stepCpu_;
        mutable std::clock_t stepClock_;
        mutable bool stepClockRunning_;

        //- Adds the running step() clock to stepCpu_ and stops it
        void stopStepClock() const;

        //- The period the caller imposes (constructor), and its source
        std::optional<dda::Period> imposedPeriod_;
        string imposedBy_;

        fileName outDir_;
        std::unique_ptr<dda::EnergyLog> energyLog_;

        //- DDA steps between energy rows; steps at the last row, and the
        //  steps' report since it (Newton iterations summed)
        label energyInterval_;
        label stepsAtRow_;
        dda::StepReport sinceRow_;
        std::vector<dda::SeriesEntry> vtkSeries_;


    // Private Member Functions

        //- Reads settings, discs and walls; restarts from the start time
        void read();

        //- The World of read() with polygons: polygons, discs (optional),
        //  walls, integrator; restarts from the start time
        void readPolygonScene
        (
            const dda::SceneSettings& settings,
            std::vector<dda::Wall> walls
        );

        //- Energy of the whole scene (discs and polygons)
        const dda::EnergyBudget& energy() const { return world_->energy; }

        //- Largest overlap ratio of the last step (discs and polygons)
        scalar largestOverlapRatio() const;

        //- Writes the polygons' VTK file of the current time, and the series
        void writePolygonVtk(const word& timeName);

        //- Writes the state of the World into the folder of time t
        void writeState(const word& timeName) const;

        void writeEnergyRow(const dda::StepReport& report);

        //- Adds report to the row's and writes the row when energyInterval
        //  steps have passed since the last one, at write times and at the
        //  end time
        void energyRowAfter(const dda::StepReport& report);

        //- Restores the guard's last good state (when it keeps one), writes
        //  it and stops with the verdict's message
        void guardFailed(const dda::GuardVerdict& v, scalar dt);

        //- The guard's look at the scene (at a shared scene's view, the
        //  verdict reduced over the ranks, every failing rank's message in
        //  it)
        dda::GuardVerdict look(bool full, int steps);

        //- Restores the guard's last good state (when it keeps one; from
        //  the ranks' parts in a shared scene), writes it, flushes the
        //  energy rows and waits for the master's write; the folder written
        //  (collective in a parallel run)
        word writeLastGood();

        //- Every rank waits here for the others (after the master's write:
        //  a parallel stop aborts the run)
        void waitForMaster() const;

        //- The non-empty texts of every rank, in rank order, on every rank
        //  (collective in a parallel run); nameRanks: each distinct text
        //  once, after the ranks that gave it ("ranks 0 and 1: ...")
        static std::string everyRanksText
        (
            const std::string& mine,
            bool nameRanks = false
        );

        //- The energy rows written so far onto the disk, before a stop (a
        //  parallel stop aborts without closing the file)
        void flushEnergyLog() const;

        //- The 'explicit' integrator's step check, before any output
        void checkStableStep(scalar deltaT) const;

        //- Stops the run after a failed DDA step (or its loads): the World,
        //  still at its state before the step, written first
        [[noreturn]] void stepFailed(const std::string& why, scalar dt);

        //- One DDA step, without the energy row; keep: a passing state
        //  becomes the guard's last good state; endTime: the World's time
        //  after the step (the caller's clock at the end of a fluid step)
        dda::StepReport stepOnce
        (
            scalar dt,
            bool keep = true,
            const std::optional<scalar>& endTime = std::nullopt
        );

        //- The case folder: the global one in a parallel run
        fileName casePath() const { return runTime_.globalPath(); }


public:

    //- Defaults: DDA steps between energy rows (entry energyInterval),
    //  between the guard's complete scans (guard/checkInterval), and the
    //  largest scene whose last good state the guard keeps a copy of
    static constexpr label defaultEnergyInterval = 10;
    static constexpr label defaultGuardInterval = 100;
    static constexpr label keepLastGoodLimit = 200000;

    //- Reads constant/ddaProperties of runTime's case; FatalError on any
    //  bad entry, before any output is written.  checkedStep: the step
    //  the 'explicit' integrator's stable step is checked against: < 0
    //  controlDict's deltaT (ddaSolver), 0 none (the caller chooses its
    //  sub-steps from the stable step), > 0 that step.
    //  imposedPeriod: a period the scene must have (with the words saying
    //  where it comes from, for the messages), or none.
    explicit bodyScene
    (
        const Time& runTime,
        const scalar checkedStep = -1,
        const std::optional<dda::Period>& imposedPeriod = std::nullopt,
        const string& imposedBy = string()
    );

    //- Access
    dda::World& world() { return *world_; }
    const dda::World& world() const { return *world_; }
    //- The case has polygon bodies
    bool hasPolygons() const { return polygons_; }
    const dda::Integrator& integrator() const { return *integrator_; }
    const IOdictionary& dict() const { return ddaProperties_; }

    //- Advances the discs by dt.  FatalError (after writing the last good
    //  state) when the step fails.
    void step(scalar dt);

    //- Advances the discs by dt in nSub equal steps; one energy row at
    //  the end (its Newton count the sum over the sub-steps). The guard
    //  checks every sub-step; its last good state, restored and written
    //  when one fails, is the state at the start of the (fluid) step dt
    void advance(scalar dt, label nSub);

    //- The same, calling beforeStep(h) before each sub-step of length h
    //  (loads that follow the discs' state within a fluid step)
    void advance
    (
        scalar dt,
        label nSub,
        const std::function<void(scalar)>& beforeStep
    );

    //- nSub sub-steps of dt/nSub taken outside this scene (a rank's share
    //  of the discs, parallel/discDecomposition.H) and already merged into
    //  world(): counts them and their CPU seconds, runs the guard once
    //  (keeping the state; the call counts as nSub towards its
    //  checkInterval) and writes the energy row when one is due
    void advancedOutside(scalar dt, label nSub, scalar cpuSeconds);

    //- For the tests only, off by default: the environment variable
    //  DDAFOAM_TEST_FAIL_STEP="STEP RANK" makes the DDA step number STEP
    //  (diagnostics.steps + 1 before it) throw a dda::Error, on rank RANK
    //  of a shared run (shared), on every rank otherwise (every rank of a
    //  serial or replicated run holds the whole scene); a malformed value
    //  is a FatalError naming the variable
    static bool testStepFails(label step, bool shared);

    //- A DDA sub-step of a shared run failed on some rank, every rank
    //  having learnt it at the same sub-step (mine: this rank's reason,
    //  empty on the others): restores the guard's last good state, writes
    //  it and stops with every failing rank's reason (collective)
    void stepFailedOnSomeRank(const std::string& mine);

    //- The guard's last good state (nullptr: none kept)
    const dda::World* lastGood() const
    {
        return guard_ && guard_->lastGood() ? &*guard_->lastGood() : nullptr;
    }

    //- From here on the guard looks at shared's view of this rank's part
    //  and shared keeps the last good state (the guard's own copy freed);
    //  whether a last good state is to be kept (keepLastGoodLimit)
    bool shareGuard(sharedGuard& shared);

    //- Total DDA steps taken in this run
    label stepsThisRun() const { return stepsThisRun_; }

    //- Writes the state at the current time (call at write times)
    void write();

    //- The error-against-run-time lines, headed "<solver>:": energy
    //  drift, largest overlap, the CPU seconds split into the discs' steps
    //  and the rest (named 'rest': set-up and output, or the flow), and
    //  disc-steps per second of the discs' CPU; also written to
    //  postProcessing/dda/<startTime>/summary.dat
    void summary
    (
        const word& solver = "ddaSolver",
        const std::string& rest = "set-up and output"
    ) const;
};

} // End namespace ddaFoam
} // End namespace Foam

#endif

// ************************************************************************* //
