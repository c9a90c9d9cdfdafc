// A hexagonal pile of 253 discs on a fixed base, started touching, stays at rest.
#include "TestScenes.hpp"
#include "dda/HexPile.hpp"

#include <gtest/gtest.h>

using namespace ddaTest;

TEST(RestingPile, StaysAtRestAndItsEnergyNeverGrows)
{
    const double d = 0.01;
    dda::SceneSettings s;
    s.shape = dda::ParticleShape::sphere;
    s.gy = -9.81;
    s.contact = {1e6, 1e6, 0.5, 0.3};
    dda::World world(s, dda::makeHexPile(22, 22, d, 2650));
    ASSERT_EQ(world.discs.size(), 253u);
    const std::vector<dda::Disc> start = world.discs;

    dda::ExplicitIntegrator verlet;
    const double dt = 0.5*verlet.stableStep(world);
    const double e0 = world.energy.total();
    double largestGrowth = 0.0, largestDisplacement = 0.0;
    const long n = long(0.05/dt);
    for (long step = 0; step < n; ++step)
    {
        verlet.step(world, dt);
        largestGrowth = std::max(largestGrowth, world.energy.total() - e0);
        if (step % 50 == 0)
            for (std::size_t a = 0; a < start.size(); ++a)
                largestDisplacement = std::max(largestDisplacement,
                    std::hypot(world.discs[a].x - start[a].x, world.discs[a].y - start[a].y));
    }
    // the pile only compresses by its contacts' static overlaps
    EXPECT_LT(largestDisplacement, 1e-3*d);
    EXPECT_LT(world.diagnostics.largestOverlapRatio, 1e-4);
    // energy released by the compression, against which growth is measured
    const double released = world.energy.dissipatedDamping + world.energy.dissipatedFriction
                          + world.energy.kinetic;
    EXPECT_GT(released, 0.0);
    EXPECT_LT(largestGrowth, 1e-3*released) << "released " << released;
    // settled: kinetic energy a tiny fraction of what was released
    EXPECT_LT(world.energy.kinetic, 1e-3*released);
}
