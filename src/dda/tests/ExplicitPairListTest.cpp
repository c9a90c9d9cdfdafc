// The explicit integrator's pair list is a cache: the trajectory does not depend on when it
// was last rebuilt, and the integrator notices a changed scene.
#include "TestScenes.hpp"
#include "dda/Error.hpp"
#include "dda/HexPile.hpp"

#include <gtest/gtest.h>

using namespace ddaTest;

namespace {

// Two runs of the same scene end in the same state, bit for bit: every disc's position and
// spin, every contact's tangential spring
void expectSameDiscsAndSprings(const dda::World& p, const dda::World& q)
{
    ASSERT_EQ(p.contacts.size(), q.contacts.size());
    for (std::size_t d = 0; d < p.discs.size(); ++d)
    {
        EXPECT_EQ(p.discs[d].x, q.discs[d].x) << "disc " << d;
        EXPECT_EQ(p.discs[d].y, q.discs[d].y) << "disc " << d;
        EXPECT_EQ(p.discs[d].omega, q.discs[d].omega) << "disc " << d;
    }
    for (std::size_t c = 0; c < p.contacts.size(); ++c)
        EXPECT_EQ(p.contacts.contacts[c].gT, q.contacts.contacts[c].gT) << "contact " << c;
}

// A hex pile of free discs, two in three of them falling at the start
std::vector<dda::Disc> fallingPile()
{
    std::vector<dda::Disc> discs = dda::makeHexPile(8, 6, 0.01, 2650, false);
    for (std::size_t a = 0; a < discs.size(); ++a) discs[a].vy = -0.05*double(a % 3);
    return discs;
}

// The pile on a floor against a wall on the right, in the sliding pile's settings
dda::World fallingPileScene()
{
    return dda::World(slidingPile(), fallingPile(),
                      {wall(-0.1, 0.0, 0.15, 0.0), wall(0.15, 0.0, 0.15, 0.2)});
}

} // namespace

TEST(ExplicitPairList, TrajectoryDoesNotDependOnWhenTheListWasBuilt)
{
    dda::World cached = fallingPileScene(), rebuilt = fallingPileScene();
    dda::ExplicitIntegrator a, b;
    const double dt = 0.5*a.stableStep(cached);
    for (int n = 0; n < 2000; ++n)
    {
        a.step(cached, dt);
        b.sceneChanged();             // list rebuilt and forces summed from world.contacts
        b.step(rebuilt, dt);
    }
    EXPECT_GT(a.pairListBuilds(), 1);            // the discs moved more than half the skin
    EXPECT_LT(a.pairListBuilds(), 2000 / 4);     // ... but the list was mostly reused
    EXPECT_EQ(b.pairListBuilds(), 2000);
    expectSameDiscsAndSprings(cached, rebuilt);
    EXPECT_NEAR(cached.energy.total(), rebuilt.energy.total(), 1e-12*std::abs(cached.energy.total()));
}

TEST(ExplicitPairList, NoticesChangedSettingsAndDiscsMovedByTheCaller)
{
    dda::SceneSettings s = frictionless(1e6);
    dda::World world(s, {disc(0, 0, 0.01, 2650), disc(0.02, 0, 0.01, 2650)});  // 1 d apart
    dda::ExplicitIntegrator verlet;
    const double dtElastic = verlet.stableStep(world);
    verlet.step(world, dtElastic);
    // damping lowers the stable step: the cached one must not be used
    world.settings.contact.normalDamping = 0.5;
    world.models.damping = true;
    EXPECT_THROW(verlet.step(world, dtElastic), dda::Error);
    EXPECT_NO_THROW(verlet.step(world, verlet.stableStep(world)));
    // a disc moved into contact between steps is found, although the pair was no candidate
    EXPECT_TRUE(world.contacts.empty());
    const long builds = verlet.pairListBuilds();
    world.discs[1].x = 0.0099;
    verlet.step(world, verlet.stableStep(world));
    EXPECT_EQ(world.contacts.size(), 1u);
    EXPECT_EQ(verlet.pairListBuilds(), builds + 1);
}

// A caller that sets world.time between steps (ddaPisoFoam puts the sum of its sub-steps on
// the fluid's time after each fluid step) changes no stage of the step: the list and the
// contact forces carried over stay valid, so neither the builds nor the trajectory change.
TEST(ExplicitPairList, KeepsTheListWhenTheCallerSetsTheTime)
{
    dda::World kept = fallingPileScene(), reset = fallingPileScene();
    dda::ExplicitIntegrator a, b;
    const double dt = 0.5*a.stableStep(kept);
    const int substeps = 5;
    for (int n = 1; n <= 600; ++n)
    {
        a.step(kept, dt);
        b.step(reset, dt);
        // a time that the sum of the steps misses by round-off
        if (n % substeps == 0) reset.time = std::nextafter(reset.time, 1.0);
    }
    EXPECT_NE(kept.time, reset.time);
    EXPECT_GT(a.pairListBuilds(), 1);            // the pile slides: the list is rebuilt ...
    EXPECT_LT(a.pairListBuilds(), 600 / substeps);   // ... less often than the time is set
    EXPECT_EQ(b.pairListBuilds(), a.pairListBuilds());
    expectSameDiscsAndSprings(kept, reset);
    EXPECT_EQ(kept.energy.total(), reset.energy.total());
    EXPECT_EQ(kept.energy.dissipatedFriction, reset.energy.dissipatedFriction);
}
