// Head-on elastic impact of two equal frictionless discs (physics.md regression set-up:
// m = 1, r = 0.5, speeds +-1).
#include "TestScenes.hpp"

#include <gtest/gtest.h>

using namespace ddaTest;

TEST(HeadOnImpact, EqualDiscsExchangeVelocitiesAndConserveMomentum)
{
    dda::SceneSettings s = frictionless(1e4);
    s.shape = dda::ParticleShape::cylinder;
    const double rho = 4.0/pi;   // cylinder of d = 1: m = rho pi/4 = 1
    dda::World world(s, {disc(-0.6, 0.0, 1.0, rho, 1.0, 0.0), disc(0.6, 0.0, 1.0, rho, -1.0, 0.0)});
    ASSERT_NEAR(world.discs[0].mass, 1.0, 1e-15);
    const double contactTime = pi/std::sqrt(2.0*s.contact.kn/1.0);
    const double dt = contactTime/1000.0;
    const double e0 = world.energy.total();
    dda::ExplicitIntegrator verlet;
    double largestOverlap = 0.0;
    bool touched = false;
    for (int n = 0; n < 200000; ++n)
    {
        verlet.step(world, dt);
        largestOverlap = std::max(largestOverlap, world.diagnostics.largestOverlapRatio);
        touched = touched || !world.contacts.empty();
        if (touched && world.contacts.empty()) break;
        const double p = world.discs[0].vx + world.discs[1].vx;
        ASSERT_NEAR(p, 0.0, 1e-12) << "step " << n;
    }
    ASSERT_TRUE(touched && world.contacts.empty());
    EXPECT_NEAR(world.discs[0].vx, -1.0, 1e-3);
    EXPECT_NEAR(world.discs[1].vx, 1.0, 1e-3);
    EXPECT_NEAR(world.discs[0].vx + world.discs[1].vx, 0.0, 1e-12);
    EXPECT_EQ(world.discs[0].vy, 0.0);
    EXPECT_NEAR(world.energy.total(), e0, 1e-3*e0);
    // peak penetration 2 v0/omega, omega = sqrt(2 kn/m) (physics.md), relative to d = 1
    EXPECT_NEAR(largestOverlap, 2.0/std::sqrt(2.0*s.contact.kn), 1e-3*largestOverlap);
}
