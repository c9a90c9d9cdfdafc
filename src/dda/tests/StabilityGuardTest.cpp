// The blow-up guard (StabilityGuard.hpp): each check trips on the failure it is for,
// with the value in the message, and stays quiet on sound runs.
#include "TestScenes.hpp"

#include "dda/EnergyConsistentIntegrator.hpp"
#include "dda/Error.hpp"
#include "dda/HexPile.hpp"
#include "dda/StabilityGuard.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

using namespace ddaTest;

namespace {

constexpr double d = 0.01;

std::string fmt(double v)
{
    std::ostringstream os;
    os.precision(4);
    os << v;
    return os.str();
}

//! A sphere dropped from touching height onto a floor (static overlap m g/kn), damped.
dda::World sphereOnFloor(double kn)
{
    dda::SceneSettings s = frictionless(kn, -9.81);
    s.contact.normalDamping = 0.5;
    return dda::World(s, {disc(0.0, 0.5*d, d, 2650)}, {wall(-1, 0, 1, 0)});
}


// A 5-row resting hex pile stepped by velocity Verlet at half its stable step, watched by a
// guard that scans every checkInterval calls (reset at the start)
struct GuardedPile
{
    explicit GuardedPile(int checkInterval)
    :
        world(frictionless(1e6, -9.81), dda::makeHexPile(5, 5, d, 2650), {}),
        dt(0.5*verlet.stableStep(world)),
        guard(withInterval(checkInterval))
    {
        guard.reset(world);
    }
    static dda::GuardSettings withInterval(int checkInterval)
    {
        dda::GuardSettings gs;
        gs.checkInterval = checkInterval;
        return gs;
    }
    dda::World world;
    dda::ExplicitIntegrator verlet;
    double dt;
    dda::StabilityGuard guard;
};

} // namespace

TEST(StabilityGuard, OverlapCheckTripsWhenKnIsTooSoftForTheLoad)
{
    // m = 2650 pi d^3/6 = 1.3875e-3 kg, W = 1.3612e-2 N; kn = 10 N/m: static overlap
    // W/kn = 1.36e-3 m = 0.136 d > 0.1 d
    dda::World world = sphereOnFloor(10.0);
    dda::ExplicitIntegrator verlet;
    const double dt = 1e-4;   // the overlap grows by < 2e-3 d per step (v < 0.2 m/s)
    dda::StabilityGuard guard;  // maxOverlap 0.1
    guard.reset(world);
    dda::GuardVerdict v;
    long n = 0;
    for (; n < 200000 && v.ok(); ++n)
    {
        verlet.step(world, dt);
        v = guard.observe(world);
    }
    ASSERT_FALSE(v.ok());
    EXPECT_EQ(v.failure, dda::GuardFailure::overlap);
    EXPECT_GT(v.value, 0.1);
    EXPECT_LT(v.value, 0.1 + 2e-3);              // caught at the first step beyond the limit
    EXPECT_DOUBLE_EQ(v.value, world.diagnostics.largestOverlapRatio);
    EXPECT_NE(v.message.find("largest overlap " + fmt(v.value)), std::string::npos) << v.message;
    EXPECT_NE(v.message.find("maxOverlap 0.1"), std::string::npos) << v.message;
    EXPECT_NE(v.message.find("kn = 10 N/m"), std::string::npos) << v.message;
    EXPECT_NE(v.message.find("raise kn"), std::string::npos) << v.message;
    // the last good state is the step before, still below the limit
    ASSERT_TRUE(guard.lastGood().has_value());
    EXPECT_LE(guard.lastGood()->diagnostics.largestOverlapRatio, 0.1);
    EXPECT_NEAR(guard.lastGoodTime(), world.time - dt, 1e-12);
}

TEST(StabilityGuard, KeepingOncePerOuterStepRestoresItsStart)
{
    // the overlap case above in outer steps of 10 sub-steps, the state kept at the end of
    // each outer step only: the same verdict at the same sub-step, and the last good state
    // the end of the last whole outer step, bit for bit
    const double dt = 1e-4;
    const int nSub = 10;
    dda::World every = sphereOnFloor(10.0);
    dda::World outer = sphereOnFloor(10.0);
    dda::ExplicitIntegrator verlet;
    dda::StabilityGuard guardEvery, guardOuter;
    guardEvery.reset(every);
    guardOuter.reset(outer);
    dda::World outerStart = outer;
    dda::GuardVerdict vEvery, vOuter;
    long n = 0;
    for (; n < 200000 && vOuter.ok(); ++n)
    {
        const int k = int(n % nSub);
        if (k == 0) outerStart = outer;
        verlet.step(every, dt);
        verlet.step(outer, dt);
        vEvery = guardEvery.observe(every);
        vOuter = guardOuter.observe(outer, k == nSub - 1);
        ASSERT_EQ(vEvery.ok(), vOuter.ok()) << "sub-step " << n;
    }
    ASSERT_FALSE(vOuter.ok());
    EXPECT_EQ(vOuter.failure, dda::GuardFailure::overlap);
    EXPECT_EQ(vOuter.value, vEvery.value);
    EXPECT_NE(n % nSub, 0) << "the failure should fall inside an outer step for this check";
    ASSERT_TRUE(guardOuter.lastGood().has_value());
    EXPECT_EQ(guardOuter.lastGood()->time, outerStart.time);
    EXPECT_EQ(guardOuter.lastGood()->discs[0].y, outerStart.discs[0].y);
    EXPECT_EQ(guardOuter.lastGood()->discs[0].vy, outerStart.discs[0].vy);
    EXPECT_EQ(guardOuter.lastGoodTime(), outerStart.time);
    EXPECT_LT(guardOuter.lastGoodTime(), guardEvery.lastGoodTime());
}

TEST(StabilityGuard, StiffEnoughContactPassesAllChecks)
{
    // kn = 1e6 N/m: static overlap 1.4e-8 m = 1.4e-6 d; damped landing, energy accounted
    dda::World world = sphereOnFloor(1e6);
    dda::ExplicitIntegrator verlet;
    const double dt = 0.5*verlet.stableStep(world);
    dda::StabilityGuard guard;
    for (long n = 0; n < 20000; ++n)
    {
        verlet.step(world, dt);
        const dda::GuardVerdict v = guard.observe(world);
        ASSERT_TRUE(v.ok()) << v.message;
    }
}

TEST(StabilityGuard, EnergyCheckTripsOnUnrecordedExternalWork)
{
    // A free sphere at 1 m/s, no gravity, pushed by F = 1e-3 N along its motion. Recorded in the
    // budget, the work keeps the total constant; erased from it (externalWork reset to 0
    // after each step) the total grows by F x: the check trips once F x > 1e-3 K_0.
    dda::SceneSettings s = frictionless(1e6, 0.0);
    const auto start = [&] {
        dda::World w(s, {disc(0.0, 0.0, d, 2650, 1.0, 0.0)});
        w.discs[0].extFx = 1e-3;
        return w;
    };
    const double dt = 1e-4;
    {
        dda::World world = start();
        dda::ExplicitIntegrator verlet;
        dda::GuardSettings gs;
        gs.maxEnergyGrowth = 1e-3;
        dda::StabilityGuard guard(gs);
        for (int n = 0; n < 2000; ++n)
        {
            verlet.step(world, dt);
            const dda::GuardVerdict v = guard.observe(world);
            ASSERT_TRUE(v.ok()) << v.message;
        }
        EXPECT_GT(world.energy.externalWork, 1e-4);  // F x with x ~ 0.2 m
    }
    dda::World world = start();
    const double K0 = world.energy.kinetic;   // 0.5 m = 6.94e-4 J
    dda::ExplicitIntegrator verlet;
    dda::GuardSettings gs;
    gs.maxEnergyGrowth = 1e-3;
    dda::StabilityGuard guard(gs);
    guard.reset(world);
    EXPECT_NEAR(guard.energyScale(world), K0, 1e-15);
    dda::GuardVerdict v;
    for (int n = 0; n < 2000 && v.ok(); ++n)
    {
        verlet.step(world, dt);
        world.energy.externalWork = 0.0;   // the pump: work done, not recorded
        v = guard.observe(world);
    }
    ASSERT_FALSE(v.ok());
    EXPECT_EQ(v.failure, dda::GuardFailure::energyGrowth);
    // growth F x over K0, first step past 1e-3: x = 1e-3 K0/F = 6.9e-4 m, about 7 steps
    EXPECT_GT(v.value, 1e-3);
    EXPECT_LT(v.value, 1e-3 + 1.01*1e-3*1.0*dt/K0);   // + one step of F v dt
    EXPECT_NEAR(world.discs[0].x, 1e-3*K0/1e-3, 2.0*dt);
    EXPECT_NE(v.message.find(fmt(v.value) + " of the energy scale " + fmt(K0) + " J"),
              std::string::npos) << v.message;
    EXPECT_NE(v.message.find("maxEnergyGrowth 0.001"), std::string::npos) << v.message;
    EXPECT_NE(v.message.find("use integrator energyConsistent"), std::string::npos) << v.message;
}

TEST(StabilityGuard, CheckComparesTwoStatesOfASyntheticSequence)
{
    dda::World before(frictionless(1e6, -9.81), {disc(0.0, 0.5*d, d, 2650)}, {wall(-1, 0, 1, 0)});
    dda::World after = before;
    after.time = 1e-5;
    dda::GuardSettings gs;
    gs.maxEnergyGrowth = 1e-3;
    dda::StabilityGuard guard(gs);
    // scale: lift by d against the weight, m g d (K0 = 0, no contact yet)
    const double W = before.discs[0].mass*9.81;
    EXPECT_NEAR(guard.energyScale(before), W*d, 1e-15);
    EXPECT_TRUE(guard.check(before, after).ok());
    after.energy.kinetic += 0.5e-3*W*d;           // half the limit
    EXPECT_TRUE(guard.check(before, after).ok());
    after.energy.kinetic += 1.0e-3*W*d;           // 1.5e-3 of the scale
    const dda::GuardVerdict v = guard.check(before, after);
    EXPECT_EQ(v.failure, dda::GuardFailure::energyGrowth);
    EXPECT_NEAR(v.value, 1.5e-3, 1e-9);
    // energy lost is never flagged
    after.energy.kinetic -= 1.0;
    EXPECT_TRUE(guard.check(before, after).ok());
}

TEST(StabilityGuard, NonFiniteCheckTripsOnNaNAndNamesTheValue)
{
    dda::World world(frictionless(1e6, -9.81), dda::makeHexPile(5, 5, d, 2650), {});
    dda::ExplicitIntegrator verlet;
    const double dt = 0.5*verlet.stableStep(world);
    dda::StabilityGuard guard;
    for (int n = 0; n < 10; ++n)
    {
        verlet.step(world, dt);
        ASSERT_TRUE(guard.observe(world).ok());
    }
    const double goodTime = world.time;
    verlet.step(world, dt);
    world.discs[7].vy = std::numeric_limits<double>::quiet_NaN();
    const dda::GuardVerdict v = guard.observe(world);
    EXPECT_EQ(v.failure, dda::GuardFailure::nonFinite);
    EXPECT_TRUE(std::isnan(v.value));
    EXPECT_NE(v.message.find("disc 7 vy = nan"), std::string::npos) << v.message;
    EXPECT_NE(v.message.find("lower deltaT"), std::string::npos) << v.message;
    EXPECT_DOUBLE_EQ(guard.lastGoodTime(), goodTime);
    ASSERT_TRUE(guard.lastGood().has_value());
    EXPECT_TRUE(std::isfinite(guard.lastGood()->discs[7].vy));
    // Inf in a load is caught too
    world.discs[7].vy = 0.0;
    world.discs[3].extFx = std::numeric_limits<double>::infinity();
    EXPECT_NE(guard.observe(world).message.find("disc 3 extFx = inf"), std::string::npos);
}

TEST(StabilityGuard, RestingHeapOfBothIntegratorsPasses)
{
    // 28 discs (nBase 7), kn = kt = 1e6, mu 0.5, zeta 0.3: no false alarm in 0.02 s
    dda::SceneSettings s;
    s.contact = {1e6, 1e6, 0.5, 0.3};
    for (const std::string name : {"explicit", "energyConsistent"})
    {
        dda::World world(s, dda::makeHexPile(7, 7, d, 2650));
        dda::ExplicitIntegrator verlet;
        const double dt = 0.5*verlet.stableStep(world);
        std::unique_ptr<dda::Integrator> integrator;
        if (name == "explicit") integrator = std::make_unique<dda::ExplicitIntegrator>();
        else integrator = std::make_unique<dda::EnergyConsistentIntegrator>();
        dda::GuardSettings gs;
        gs.integrator = name;
        gs.keepLastGood = false;
        dda::StabilityGuard guard(gs);
        const long steps = name == "explicit" ? long(0.02/dt) : 200;
        for (long n = 0; n < steps; ++n)
        {
            integrator->step(world, dt);
            const dda::GuardVerdict v = guard.observe(world);
            ASSERT_TRUE(v.ok()) << name << ": " << v.message;
        }
        EXPECT_FALSE(guard.lastGood().has_value());
    }
}

TEST(StabilityGuard, DefaultsPassAnExplicitImpactAtItsStableStepAndStopOneBeyond)
{
    // Two equal frictionless discs, m = 1, r = 0.5, +-1 m/s, kn = 1e6 (physics.md set-up);
    // dtCrit = 2 sqrt(m/(2 kn)) = 1.414e-3 s.
    dda::SceneSettings s = frictionless(1e6, 0.0);
    s.shape = dda::ParticleShape::cylinder;
    const double rho = 4.0/pi;
    const auto run = [&](double safety, double dtOverCrit) {
        dda::World w(s, {disc(-0.51, 0, 1, rho, 1, 0), disc(0.51, 0, 1, rho, -1, 0)});
        dda::ExplicitIntegrator verlet(dda::ExplicitSettings{safety});
        const double dt = dtOverCrit*dda::explicitCriticalStep(w);
        dda::StabilityGuard guard;   // maxEnergyGrowth 0.1
        for (int n = 0; n < int(0.02/dt); ++n)
        {
            verlet.step(w, dt);
            const dda::GuardVerdict v = guard.observe(w);
            if (!v) return v;
        }
        return dda::GuardVerdict{};
    };
    // shipped safety factor 0.3: energy error 8.2e-2 inside the contact, below 0.1
    EXPECT_TRUE(run(0.3, 0.3).ok()) << run(0.3, 0.3).message;
    // safety factor 1 at 0.9 dtCrit: the impact creates 1.8 times the impact energy
    const dda::GuardVerdict v = run(1.0, 0.9);
    EXPECT_EQ(v.failure, dda::GuardFailure::energyGrowth);
    EXPECT_GT(v.value, 0.1);
    EXPECT_NE(v.message.find("= 0.9 of it"), std::string::npos) << v.message;
}

TEST(StabilityGuard, RejectsNonFiniteSettings)
{
    dda::GuardSettings gs;
    gs.maxOverlap = std::numeric_limits<double>::quiet_NaN();
    EXPECT_THROW(dda::StabilityGuard{gs}, dda::Error);
    dda::GuardSettings gi;
    gi.checkInterval = 0;
    EXPECT_THROW(dda::StabilityGuard{gi}, dda::Error);
}

TEST(StabilityGuard, CheckIntervalScansAndKeepsEveryKthCall)
{
    // checkInterval 10: after 25 steps the last good state is the one of step 20, bit for bit,
    // and 5 calls have passed since its scan
    GuardedPile pile(10);
    auto& [world, verlet, dt, guard] = pile;
    dda::World atStep20 = world;
    for (int n = 1; n <= 25; ++n)
    {
        verlet.step(world, dt);
        ASSERT_TRUE(guard.observe(world).ok());
        if (n == 20) atStep20 = world;
    }
    EXPECT_EQ(guard.callsSinceScan(), 5);
    ASSERT_TRUE(guard.lastGood().has_value());
    EXPECT_EQ(guard.lastGoodTime(), atStep20.time);
    EXPECT_EQ(guard.lastGood()->time, atStep20.time);
    for (std::size_t a = 0; a < world.discs.size(); ++a)
    {
        EXPECT_EQ(guard.lastGood()->discs[a].y, atStep20.discs[a].y) << a;
        EXPECT_EQ(guard.lastGood()->discs[a].vx, atStep20.discs[a].vx) << a;
    }
    EXPECT_NE(guard.lastGood()->discs[7].y, world.discs[7].y);

    // a NaN that is in no energy term (an angle) waits for the scan: a call that asks for it
    // (full, which bodyScene asks for ahead of every write) finds it
    world.discs[7].theta = std::numeric_limits<double>::quiet_NaN();
    EXPECT_TRUE(guard.observe(world).ok());
    const dda::GuardVerdict v = guard.observe(world, true, true);
    EXPECT_EQ(v.failure, dda::GuardFailure::nonFinite);
    EXPECT_NE(v.message.find("disc 7 theta = nan"), std::string::npos) << v.message;
    EXPECT_EQ(guard.lastGoodTime(), atStep20.time);
}

TEST(StabilityGuard, DroppingTheCopyKeepsTheCadenceAndTheChecks)
{
    // a caller that keeps its own copy: after dropLastGood the guard holds none, its scans and
    // its last good time fall at the same calls as a guard that copies, and it still trips
    GuardedPile copying(10), dropping(10);
    dropping.guard.dropLastGood();
    EXPECT_FALSE(dropping.guard.lastGood().has_value());
    EXPECT_FALSE(dropping.guard.settings().keepLastGood);
    for (int n = 1; n <= 25; ++n)
    {
        copying.verlet.step(copying.world, copying.dt);
        dropping.verlet.step(dropping.world, dropping.dt);
        ASSERT_TRUE(copying.guard.observe(copying.world).ok());
        ASSERT_TRUE(dropping.guard.observe(dropping.world).ok());
        EXPECT_EQ(dropping.guard.callsSinceScan(), copying.guard.callsSinceScan()) << n;
        EXPECT_EQ(dropping.guard.lastGoodTime(), copying.guard.lastGoodTime()) << n;
    }
    EXPECT_EQ(dropping.guard.callsSinceScan(), 5);
    EXPECT_FALSE(dropping.guard.lastGood().has_value());
    dropping.world.discs[7].theta = std::numeric_limits<double>::quiet_NaN();
    const dda::GuardVerdict v = dropping.guard.observe(dropping.world, true, true);
    EXPECT_EQ(v.failure, dda::GuardFailure::nonFinite);
    EXPECT_NE(v.message.find("disc 7 theta = nan"), std::string::npos) << v.message;
}

TEST(StabilityGuard, NamedDiscsAreReportedByTheirNames)
{
    // a World that is a part of a larger scene: its discs and the discs of its contacts are
    // named by their numbers there
    GuardedPile pile(1);
    auto& [world, verlet, dt, guard] = pile;
    for (int n = 0; n < 20; ++n) verlet.step(world, dt);
    ASSERT_TRUE(guard.observe(world).ok());
    std::vector<int> ids(world.discs.size());
    for (std::size_t a = 0; a < ids.size(); ++a) ids[a] = int(1000 + 3*a);
    guard.nameDiscs(&ids);
    dda::World bad = world;
    bad.discs[7].theta = std::numeric_limits<double>::quiet_NaN();
    dda::GuardVerdict v = guard.observe(bad, true, true);
    EXPECT_EQ(v.failure, dda::GuardFailure::nonFinite);
    EXPECT_NE(v.message.find("disc 1021 theta = nan"), std::string::npos) << v.message;

    bad = world;
    ASSERT_FALSE(bad.contacts.contacts.empty());
    dda::Contact& c = bad.contacts.contacts.front();
    ASSERT_FALSE(c.wall);
    c.fT = std::numeric_limits<double>::quiet_NaN();
    v = guard.observe(bad, true, true);
    const std::string named = "contact (" + std::to_string(1000 + 3*c.i) + ", disc "
                            + std::to_string(1000 + 3*c.k) + ") fT = nan";
    EXPECT_NE(v.message.find(named), std::string::npos) << v.message;

    // unnamed again: the index
    guard.nameDiscs(nullptr);
    bad = world;
    bad.discs[7].theta = std::numeric_limits<double>::quiet_NaN();
    v = guard.observe(bad, true, true);
    EXPECT_NE(v.message.find("disc 7 theta = nan"), std::string::npos) << v.message;
}

TEST(StabilityGuard, ACallOverSeveralStepsCountsThemTowardsTheInterval)
{
    // checkInterval 10: one call per step scans and keeps at steps 10 and 20; calls that
    // each look back over 5 steps (observe(w, true, false, 5) every 5th step) scan and keep
    // at the same steps, the same states to the bit
    GuardedPile perStep(10), perFive(10);
    for (int n = 1; n <= 23; ++n)
    {
        perStep.verlet.step(perStep.world, perStep.dt);
        ASSERT_TRUE(perStep.guard.observe(perStep.world).ok());
        perFive.verlet.step(perFive.world, perFive.dt);
        if (n % 5 == 0)
        {
            ASSERT_TRUE(perFive.guard.observe(perFive.world, true, false, 5).ok());
            EXPECT_EQ(perFive.guard.callsSinceScan(), perStep.guard.callsSinceScan()) << n;
            EXPECT_EQ(perFive.guard.lastGoodTime(), perStep.guard.lastGoodTime()) << n;
        }
    }
    ASSERT_TRUE(perFive.guard.lastGood().has_value());
    EXPECT_EQ(perFive.guard.lastGood()->time, perStep.guard.lastGood()->time);
    EXPECT_GT(perFive.guard.lastGood()->time, 19.5*perStep.dt);
    EXPECT_LT(perFive.guard.lastGood()->time, 20.5*perStep.dt);
    for (std::size_t a = 0; a < perStep.world.discs.size(); ++a)
    {
        EXPECT_EQ(perFive.guard.lastGood()->discs[a].y, perStep.guard.lastGood()->discs[a].y);
    }
    // steps < 1 counts as one
    perFive.guard.reset(perFive.world);
    ASSERT_TRUE(perFive.guard.observe(perFive.world, true, false, 0).ok());
    EXPECT_EQ(perFive.guard.callsSinceScan(), 1);
}

TEST(StabilityGuard, NonFiniteStateInTheBudgetIsCaughtBetweenScans)
{
    // A step that makes a velocity NaN makes the kinetic energy NaN in the same step: the call
    // without a scan stops at once, names the disc, and the last good state stays finite.
    GuardedPile pile(100);
    auto& [world, verlet, dt, guard] = pile;
    for (int n = 0; n < 3; ++n)
    {
        verlet.step(world, dt);
        ASSERT_TRUE(guard.observe(world).ok());
    }
    ASSERT_EQ(guard.callsSinceScan(), 3);
    world.discs[7].vy = std::numeric_limits<double>::quiet_NaN();
    world.energy.kinetic = std::numeric_limits<double>::quiet_NaN();
    const dda::GuardVerdict v = guard.observe(world);
    EXPECT_EQ(v.failure, dda::GuardFailure::nonFinite);
    EXPECT_NE(v.message.find("disc 7 vy = nan"), std::string::npos) << v.message;
    EXPECT_EQ(guard.lastGoodTime(), 0.0);
    ASSERT_TRUE(guard.lastGood().has_value());
    EXPECT_TRUE(std::isfinite(guard.lastGood()->discs[7].vy));

    // an overlap past the limit, and energy growth, are caught between scans too
    world.discs[7].vy = 0.0;
    world.energy.kinetic = 0.0;
    world.diagnostics.largestOverlapRatio = 0.2;
    EXPECT_EQ(guard.observe(world).failure, dda::GuardFailure::overlap);
    world.diagnostics.largestOverlapRatio = 0.0;
    world.energy.kinetic = 1.0;   // ~700 times the energy scale (10 free grains lifted by d)
    EXPECT_EQ(guard.observe(world).failure, dda::GuardFailure::energyGrowth);
}
