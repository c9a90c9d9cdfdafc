// The explicit integrator refuses unstable steps and never stores a non-finite state.
#include "TestScenes.hpp"
#include "dda/Error.hpp"
#include "dda/IntegratorFactory.hpp"

#include <gtest/gtest.h>

using namespace ddaTest;

TEST(ExplicitIntegrator, RefusesDeltaTAboveCriticalStepWithClearMessage)
{
    dda::SceneSettings s;
    s.contact = {1e7, 1e7, 0.5, 0.0};
    dda::World world(s, {disc(0, 0, 0.01, 2650), disc(0.02, 0, 0.01, 2650)});
    dda::ExplicitIntegrator verlet;
    const double dtMax = verlet.stableStep(world);
    // pair estimate: tangential m_eff = m/7 for spheres, 2 sqrt(m_eff/kt)
    const double m = world.discs[0].mass;
    EXPECT_NEAR(dda::explicitCriticalStep(world), 2.0*std::sqrt(m/7.0/1e7), 1e-12*dtMax);
    EXPECT_NO_THROW(verlet.step(world, dtMax));
    const double x0 = world.discs[0].x;
    try
    {
        verlet.step(world, 2.0*dtMax);
        FAIL() << "no error";
    }
    catch (const dda::Error& e)
    {
        const std::string m = e.what();
        EXPECT_NE(m.find("deltaT"), std::string::npos) << m;
        EXPECT_NE(m.find("critical step"), std::string::npos) << m;
        EXPECT_NE(m.find("kn = 1e+07"), std::string::npos) << m;
        EXPECT_NE(m.find("energyConsistent"), std::string::npos) << m;
    }
    EXPECT_EQ(world.discs[0].x, x0);
}

TEST(ExplicitIntegrator, CriticalStepFollowsDampingAndFrictionlessNormalSpring)
{
    dda::SceneSettings s = frictionless(1e6);
    s.contact.normalDamping = 0.5;
    dda::World pair(s, {disc(0, 0, 0.01, 2650), disc(1, 0, 0.01, 2650)});
    const double m = pair.discs[0].mass;
    EXPECT_NEAR(dda::explicitCriticalStep(pair),
                2.0*std::sqrt(0.5*m/1e6)*(std::sqrt(1.25) - 0.5), 1e-15);
    // one disc and a wall: the full mass; one disc alone: no contact, no limit
    dda::World onWall(s, {disc(0, 0, 0.01, 2650)}, {wall(-1, 0, 1, 0)});
    EXPECT_NEAR(dda::explicitCriticalStep(onWall),
                2.0*std::sqrt(m/1e6)*(std::sqrt(1.25) - 0.5), 1e-15);
    dda::World alone(s, {disc(0, 0, 0.01, 2650)});
    EXPECT_TRUE(std::isinf(dda::explicitCriticalStep(alone)));
}

TEST(IntegratorContract, StableStepThroughTheBaseIsTheSchemesOwn)
{
    dda::SceneSettings s;
    s.contact = {1e7, 1e7, 0.5, 0.2};
    dda::World world(s, {disc(0, 0, 0.01, 2650), disc(0.02, 0, 0.01, 2650)});
    const std::unique_ptr<dda::Integrator> verlet = dda::makeIntegrator("explicit", {0.25});
    const std::unique_ptr<dda::Integrator> implicit = dda::makeIntegrator("energyConsistent");
    // explicit: safetyFactor times the pair's critical step (tangential, m_eff = m/7)
    const double m = world.discs[0].mass;
    EXPECT_NEAR(verlet->stableStep(world), 0.25*2.0*std::sqrt(m/7.0/1e7), 1e-15);
    const std::string basis = verlet->stableStepBasis(world);
    EXPECT_NE(basis.find("safety factor 0.25"), std::string::npos) << basis;
    EXPECT_NE(basis.find("kn 1e+07"), std::string::npos) << basis;
    // the implicit scheme has no stability limit
    EXPECT_TRUE(std::isinf(implicit->stableStep(world)));
    EXPECT_GT(implicit->stableStep(world), 0.0);
    EXPECT_EQ(implicit->stableStepBasis(world), "");
}

TEST(ExplicitIntegrator, NonFiniteStepThrowsAndKeepsThePreviousState)
{
    dda::World world(frictionless(1e6, -9.81), {disc(0, 0.0049, 0.01, 2650, 1, 0)}, {wall(-1, 0, 1, 0)});
    dda::ExplicitIntegrator verlet;
    run(world, verlet, 1e-6, 10);
    const dda::Disc before = world.discs[0];
    const double t = world.time;
    const std::size_t contacts = world.contacts.size();
    world.discs[0].extFx = std::nan("");
    try { verlet.step(world, 1e-6); FAIL() << "no error"; }
    catch (const dda::Error& e) { EXPECT_NE(std::string(e.what()).find("non-finite"), std::string::npos); }
    EXPECT_EQ(world.discs[0].x, before.x);
    EXPECT_EQ(world.discs[0].vy, before.vy);
    EXPECT_EQ(world.time, t);
    EXPECT_EQ(world.contacts.size(), contacts);
}

namespace {

//! Damped bounce (zeta = 0.2, no gravity, 1 m/s) of a disc on a wall or on a disc at rest,
//! at dt = t_c/steps (t_c = pi sqrt(m/kn)), run for 4 t_c (one bounce, the discs part):
//! |budget total - E_0|/E_0.
double bounceBudgetError(bool onDisc, double stepsPerContact)
{
    dda::SceneSettings s = frictionless(1e5);
    s.contact.normalDamping = 0.2;
    // the start gap (1.23e-6 m) is not a multiple of the step's travel: the contact closes
    // and opens inside a step, as it does in a packing
    dda::World world = onDisc
        ? dda::World(s, {disc(0, 0, 0.01, 2650), disc(0, 0.0100123, 0.01, 2650, 0, -1)})
        : dda::World(s, {disc(0, 0.0050123, 0.01, 2650, 0, -1)}, {wall(-1, 0, 1, 0)});
    dda::ExplicitIntegrator verlet;
    const double m = world.discs.back().mass;
    const double contactTime = pi*std::sqrt(m/s.contact.kn);
    const double e0 = world.energy.total();
    run(world, verlet, contactTime/stepsPerContact, long(4.0*stepsPerContact));
    EXPECT_TRUE(world.contacts.empty());
    EXPECT_GT(world.energy.dissipatedDamping, 0.3*e0);   // 72 % (wall), 36 % (disc) damped
    return std::abs(world.energy.total() - e0)/e0;
}

} // namespace

TEST(ExplicitIntegrator, DampingBudgetIsSecondOrderInDeltaT)
{
    // The damping work of the part-steps in which a contact closes or opens is counted
    // (ExplicitIntegrator.cpp, 6b): the budget closes to O(dt^2). Without them it was O(dt):
    // 5.9e-3 (wall) and 4.2e-3 (disc) of E_0 at t_c/200, 3.6e-4 and 2.5e-4 at t_c/1600.
    for (bool onDisc : {false, true})
    {
        const double coarse = bounceBudgetError(onDisc, 200.0);
        const double fine = bounceBudgetError(onDisc, 1600.0);
        EXPECT_LT(coarse, 1e-4) << (onDisc ? "disc" : "wall");   // measured 3.9e-5, 4.1e-5
        EXPECT_LT(fine, 2e-6) << (onDisc ? "disc" : "wall");     // measured 4.5e-7, 3.1e-7
        // 8x smaller dt: >= 20x smaller error (64x for exactly second order; the phase of
        // opening and closing within a step scatters it), first order would give 8x
        EXPECT_GT(coarse/fine, 20.0) << (onDisc ? "disc" : "wall");
    }
}

TEST(World, RejectsBadSettingsNamingTheEntry)
{
    auto message = [](dda::SceneSettings s, std::vector<dda::Disc> d, std::vector<dda::Wall> w) {
        try { dda::World world(s, d, w); } catch (const dda::Error& e) { return std::string(e.what()); }
        return std::string();
    };
    dda::SceneSettings s;
    s.contact.kn = 0.0;
    EXPECT_NE(message(s, {}, {}).find("kn"), std::string::npos);
    s = {}; s.contact.mu = -1;
    EXPECT_NE(message(s, {}, {}).find("mu"), std::string::npos);
    s = {};
    EXPECT_NE(message(s, {disc(0, 0, -1, 2650)}, {}).find("disc 0: d"), std::string::npos);
    EXPECT_NE(message(s, {}, {wall(1, 1, 1, 1)}).find("zero length"), std::string::npos);
}

TEST(World, RefusesStatesWhoseEnergyOverflowsBeforeComputingIt)
{
    // m = 2650 pi 0.01^3/6 = 1.4e-3 kg: v^2 m overflows from |v| ~ 1e154 (log sum >= 300);
    // the refusal must come before the arithmetic (an overflow traps in the applications)
    auto message = [](std::vector<dda::Disc> d) {
        try { dda::World world(dda::SceneSettings{}, d, {}); }
        catch (const dda::Error& e) { return std::string(e.what()); }
        return std::string();
    };
    dda::Disc fast = disc(0, 0, 0.01, 2650);
    fast.vx = 1e308;
    EXPECT_NE(message({fast}).find("disc 0: velocity (vx 1e+308"), std::string::npos);
    fast.vx = 0; fast.omega = -1e160;
    EXPECT_NE(message({fast}).find("kinetic energy"), std::string::npos);
    dda::Disc far = disc(0, 1e305, 0.01, 2650);
    EXPECT_NE(message({far}).find("disc 0: position"), std::string::npos);
    dda::Disc huge = disc(0, 0, 1e100, 1e30);
    EXPECT_NE(message({huge}).find("give a mass beyond"), std::string::npos);
    // large but representable: accepted, and its energy is the finite 0.5 m v^2
    dda::Disc quick = disc(0, 0, 0.01, 2650);
    quick.vx = 1e140;
    EXPECT_EQ(message({quick}), "");
    dda::World w(dda::SceneSettings{}, {quick}, {});
    EXPECT_DOUBLE_EQ(w.energy.kinetic, 0.5*w.discs[0].mass*1e280);
}

TEST(World, SelectsOnlyTheModelsTheSceneUses)
{
    dda::World bare(frictionless(1e6), {disc(0, 0, 1, 1)});
    EXPECT_FALSE(bare.models.walls);
    EXPECT_FALSE(bare.models.friction);
    EXPECT_FALSE(bare.models.damping);
    EXPECT_FALSE(bare.models.buoyancy);
    dda::SceneSettings s;
    s.contact = {1e6, 1e6, 0.0, 0.0};       // kt without mu: no tangential work
    s.fluid = dda::Fluid{};
    dda::World w(s, {disc(0, 0, 1, 1)}, {wall(0, 0, 1, 0)});
    EXPECT_TRUE(w.models.walls);
    EXPECT_FALSE(w.models.friction);
    EXPECT_TRUE(w.models.buoyancy);
}

TEST(IntegratorFactory, MakesByNameAndListsValidNamesForUnknown)
{
    EXPECT_STREQ(dda::makeIntegrator("explicit")->name(), "explicit");
    EXPECT_STREQ(dda::makeIntegrator("energyConsistent")->name(), "energyConsistent");
    try { dda::makeIntegrator("rk4"); FAIL() << "no error"; }
    catch (const dda::Error& e)
    {
        const std::string m = e.what();
        EXPECT_NE(m.find("'rk4'"), std::string::npos) << m;
        EXPECT_NE(m.find("explicit, energyConsistent"), std::string::npos) << m;
    }
}
