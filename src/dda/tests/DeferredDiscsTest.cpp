// world.discs after explicit steps holds its state in the integrator's arrays and is written
// when it is read (DiscVector::defer): the records are those the step would have committed,
// whenever, how often and through whichever access they are read; a load or a position written
// between steps (a non-const access) is seen by the next step.
#include "TestScenes.hpp"
#include "dda/Error.hpp"
#include "dda/HexPile.hpp"
#include "dda/Threads.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <thread>

using namespace ddaTest;

namespace {

// A hex pile of free discs sliding down a floor (gravity along x) against a wall, one disc
// fixed: contacts open, close and slip, and the pair list is rebuilt
dda::World slidingHeap()
{
    std::vector<dda::Disc> discs = dda::makeHexPile(10, 8, 0.01, 2650, false);
    for (std::size_t a = 0; a < discs.size(); ++a)
    {
        discs[a].vy = -0.05*double(a % 3);
        discs[a].omega = 2.0*double(a % 5);
    }
    discs[3].fixed = true;
    discs[3].vx = 0.25;   // ignored by the steps, kept in the record
    return dda::World(slidingPile(), discs, {wall(-0.1, 0.0, 0.15, 0.0), wall(0.15, 0.0, 0.15, 0.2)});
}

// every field of every record equal, bit for bit
int differingDiscs(const std::vector<dda::Disc>& a, const std::vector<dda::Disc>& b)
{
    if (a.size() != b.size()) return -1;
    int differing = 0;
    for (std::size_t q = 0; q < a.size(); ++q)
    {
        const dda::Disc &p = a[q], &r = b[q];
        differing += p.x != r.x || p.y != r.y || p.theta != r.theta || p.vx != r.vx
                  || p.vy != r.vy || p.omega != r.omega || p.d != r.d || p.rho != r.rho
                  || p.fixed != r.fixed || p.halo != r.halo || p.mass != r.mass
                  || p.inertia != r.inertia || p.volume != r.volume || p.extFx != r.extFx
                  || p.extFy != r.extFy || p.extTorque != r.extTorque;
    }
    return differing;
}

int differingContacts(const dda::ContactList& a, const dda::ContactList& b)
{
    if (a.size() != b.size()) return -1;
    int differing = 0;
    for (std::size_t q = 0; q < a.size(); ++q)
    {
        const dda::Contact &p = a.contacts[q], &r = b.contacts[q];
        differing += p.key() != r.key() || p.slipping != r.slipping || p.gT != r.gT
                  || p.gN != r.gN || p.nx != r.nx || p.ny != r.ny || p.li != r.li
                  || p.lk != r.lk || p.fN != r.fN || p.fT != r.fT;
    }
    return differing;
}

//! A source that moves disc 0 to x = 1 and counts its calls
struct CountingSource : dda::DiscSource
{
    int fills = 0, releases = 0;
    void fillDiscs(std::vector<dda::Disc>& out) override { ++fills; out[0].x = 1.0; }
    void discsReleased(const dda::DiscVector*) override { ++releases; }
};

} // namespace

TEST(DeferredDiscs, ReadsFillOnceAndKeepTheVersionChangesGiveANewOne)
{
    CountingSource source;
    dda::DiscVector v(std::vector<dda::Disc>(3));
    v.defer(&source);
    const std::uint64_t deferred = v.version();
    EXPECT_EQ(v.size(), 3u);                     // the count is never owed
    EXPECT_EQ(v.records()[0].x, 0.0);            // the records as stored: not filled
    EXPECT_EQ(source.fills, 0);
    const dda::DiscVector& read = v;
    EXPECT_EQ(read[0].x, 1.0);
    EXPECT_EQ(source.fills, 1);
    for (const dda::Disc& d : read) EXPECT_EQ(d.y, 0.0);
    EXPECT_EQ(source.fills, 1);
    EXPECT_EQ(v.version(), deferred);            // reading is not a change
    EXPECT_EQ(v.deferredTo(), nullptr);

    v.defer(&source);
    std::uint64_t version = v.version();
    v[1].extFx = 2.0;                            // a write: filled first, a new version
    EXPECT_EQ(source.fills, 2);
    EXPECT_NE(v.version(), version);
    version = v.version();
    EXPECT_EQ(v.version(), version);             // (one new version per change, not per call)
    std::vector<dda::Disc>& raw = v;
    raw[2].vy = 3.0;
    EXPECT_NE(v.version(), version);

    v.defer(&source);
    const dda::DiscVector copy = v;              // a copy holds the discs, not the source
    EXPECT_EQ(source.fills, 3);
    EXPECT_EQ(copy.deferredTo(), nullptr);
    EXPECT_EQ(copy[1].extFx, 2.0);
    EXPECT_EQ(copy[2].vy, 3.0);

    v.defer(&source);
    v = std::vector<dda::Disc>(2);               // assigned: the source is told, not asked
    EXPECT_EQ(source.fills, 3);
    EXPECT_EQ(source.releases, 1);
    EXPECT_EQ(v[0].x, 0.0);
    {
        dda::DiscVector gone(std::vector<dda::Disc>(1));
        gone.defer(&source);
    }
    EXPECT_EQ(source.releases, 2);               // destroyed while owed
}

TEST(DeferredDiscs, ReadEveryStepWrittenEveryStepOrOnlyAtTheEndGiveTheSameRecords)
{
    // one world read through a const reference after every step (no re-read of the records
    // by the integrator), one written through a non-const access after every step (the
    // records read again every step: every state taken from the records), one never read
    // until the end
    dda::World read = slidingHeap(), written = slidingHeap(), unread = slidingHeap();
    dda::ExplicitIntegrator a, b, c;
    const double dt = 0.5*a.stableStep(read);
    double sumX = 0.0;
    for (int n = 0; n < 1500; ++n)
    {
        a.step(read, dt);
        for (const dda::Disc& d : static_cast<const dda::World&>(read).discs) sumX += d.x;
        b.step(written, dt);
        written.discs[5].extTorque = 0.0;        // the same value: a write all the same
        c.step(unread, dt);
    }
    EXPECT_TRUE(std::isfinite(sumX));
    EXPECT_EQ(differingDiscs(read.discs, unread.discs), 0);
    EXPECT_EQ(differingDiscs(written.discs, unread.discs), 0);
    EXPECT_EQ(differingContacts(read.contacts, unread.contacts), 0);
    EXPECT_EQ(differingContacts(written.contacts, unread.contacts), 0);
    EXPECT_EQ(read.energy.total(), unread.energy.total());
    EXPECT_EQ(written.energy.externalWork, unread.energy.externalWork);
    EXPECT_EQ(a.pairListBuilds(), c.pairListBuilds());
    EXPECT_GT(a.pairListBuilds(), 1);

    // the heap moved (the records are not those of the start), its fixed disc did not, and
    // the fixed disc's ignored velocity is kept
    const dda::World start = slidingHeap();
    EXPECT_GT(std::abs(unread.discs[40].x - start.discs[40].x), 1e-3);
    EXPECT_EQ(unread.discs[3].x, start.discs[3].x);
    EXPECT_EQ(unread.discs[3].vx, 0.25);
    // the energy budget the steps summed from the arrays is that of the filled records
    dda::World check = unread;
    const double kinetic = unread.energy.kinetic, gravitational = unread.energy.gravitational;
    check.updateEnergy();
    EXPECT_NEAR(check.energy.kinetic, kinetic, 1e-12*kinetic);
    EXPECT_NEAR(check.energy.gravitational, gravitational, 1e-12*std::abs(gravitational));
}

TEST(DeferredDiscs, ALoadWrittenBetweenStepsIsSeenByTheNextStep)
{
    // a free disc in empty space, no gravity: v = F/m t from the step the load is written on
    dda::SceneSettings s = frictionless(1e5);
    dda::World w(s, {disc(0.0, 0.0, 0.01, 2650), disc(1.0, 0.0, 0.01, 2650)});
    dda::ExplicitIntegrator integrator;
    const double dt = 0.5*integrator.stableStep(w), F = 2e-3;
    for (int n = 0; n < 10; ++n) integrator.step(w, dt);
    w.discs[0].extFx = F;
    for (int n = 0; n < 20; ++n) integrator.step(w, dt);
    const double m = w.discs[0].mass;
    EXPECT_NEAR(w.discs[0].vx, F/m*20*dt, 1e-13*F/m*20*dt);
    // x = a t^2/2 over the 20 steps (velocity Verlet is exact for a constant force)
    EXPECT_NEAR(w.discs[0].x, 0.5*F/m*std::pow(20*dt, 2), 1e-12*0.5*F/m*std::pow(20*dt, 2));
    EXPECT_NEAR(w.energy.externalWork, F*w.discs[0].x, 1e-12*F*w.discs[0].x);
    // removed again: the velocity stays
    const double v = w.discs[0].vx;
    w.discs[0].extFx = 0.0;
    for (int n = 0; n < 5; ++n) integrator.step(w, dt);
    EXPECT_EQ(w.discs[0].vx, v);
    // a disc moved by the caller continues from where it was put
    w.discs[1].x = 2.0;
    integrator.step(w, dt);
    EXPECT_EQ(w.discs[1].x, 2.0);
    EXPECT_EQ(w.discs[1].vx, 0.0);
}

TEST(DeferredDiscs, AnAssignedWorldRestartsFromItsRecords)
{
    // w: 100 steps, a copy taken, 100 more, then the copy assigned back (as a caller
    // restores its last good state) and 100 steps: the same records as the uninterrupted
    // twin's 200, bit for bit (the integrator re-reads the discs, and restarts its contact
    // forces from the contacts)
    dda::World w = slidingHeap(), twin = slidingHeap();
    dda::ExplicitIntegrator a, b;
    const double dt = 0.5*a.stableStep(w);
    run(w, a, dt, 100);
    const dda::World kept = w;
    run(w, a, dt, 100);
    EXPECT_GT(std::abs(w.discs[40].x - kept.discs[40].x), 1e-5);
    w = kept;
    run(w, a, dt, 100);
    run(twin, b, dt, 200);
    EXPECT_EQ(differingDiscs(w.discs, twin.discs), 0);
    EXPECT_EQ(differingContacts(w.contacts, twin.contacts), 0);
}

TEST(DeferredDiscs, AFailedStepKeepsTheRecordsOfTheStateBefore)
{
    // a load near the largest double blows a disc up within a few hundred steps that start
    // from the integrator's arrays (nothing written between them): the step that fails
    // leaves the state of the one before. w is not read until then; its twin, the same scene,
    // is copied before every step (a read: it keeps the version)
    dda::SceneSettings s = frictionless(1e5);
    s.gy = -9.81;
    const std::vector<dda::Disc> discs{disc(0.0, 0.0, 0.01, 2650, 0.5),
                                       disc(1.0, 0.0, 0.01, 2650, 0.0, 0.3),
                                       disc(2.0, 0.0, 0.01, 2650)};
    dda::World w(s, discs), twin(s, discs);
    dda::ExplicitIntegrator a, b;
    const double dt = 0.5*a.stableStep(w);
    w.discs[2].extFy = 1e307;
    twin.discs[2].extFy = 1e307;
    dda::World before = twin;
    int steps = 0;
    bool failed = false, twinFailed = false;
    for (; steps < 1000 && !failed; ++steps)
    {
        before = twin;
        try { b.step(twin, dt); }
        catch (const dda::Error&) { twinFailed = true; }
        try { a.step(w, dt); }
        catch (const dda::Error&) { failed = true; }
    }
    ASSERT_TRUE(failed);
    EXPECT_TRUE(twinFailed);
    EXPECT_GT(steps, 10);
    EXPECT_EQ(differingDiscs(w.discs, before.discs), 0);
    EXPECT_NEAR(w.discs[0].x, 0.5*double(steps - 1)*dt, 1e-12);   // the free disc where it was
    EXPECT_EQ(w.diagnostics.steps, before.diagnostics.steps);
    // and the next step, the load taken off, goes on from there
    w.discs[2].extFy = 0.0;
    w.discs[2].vy = 0.0;
    a.step(w, dt);
    EXPECT_NEAR(w.discs[1].vy, before.discs[1].vy - 9.81*dt, 1e-12*9.81*dt);
}

TEST(DeferredDiscs, ThreadsReadingAtOnceSeeOneFill)
{
    dda::World w = slidingHeap();
    dda::ExplicitIntegrator a;
    const double dt = 0.5*a.stableStep(w);
    run(w, a, dt, 200);
    dda::World twin = slidingHeap();
    dda::ExplicitIntegrator b;
    run(twin, b, dt, 200);
    const dda::World& r = w;
    double sums[4] = {0.0, 0.0, 0.0, 0.0};
    std::vector<std::thread> readers;
    for (int t = 0; t < 4; ++t)
        readers.emplace_back([&r, &sums, t]() { for (const dda::Disc& d : r.discs) sums[t] += d.x; });
    for (std::thread& t : readers) t.join();
    double expected = 0.0;
    for (const dda::Disc& d : static_cast<const dda::World&>(twin).discs) expected += d.x;
    for (double s : sums) EXPECT_EQ(s, expected);
}
