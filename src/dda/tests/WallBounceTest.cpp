// A disc bouncing on a wall: restitution 1 when elastic, exp(-pi z/sqrt(1-z^2)) when damped.
#include "TestScenes.hpp"
#include "dda/ContactLaw.hpp"

#include <gtest/gtest.h>

using namespace ddaTest;

namespace {

//! Drops a disc at 1 m/s onto a floor (no gravity) and returns the rebound speed ratio.
double restitution(double zeta, dda::ParticleShape shape)
{
    dda::SceneSettings s = frictionless(1e5);
    s.shape = shape;
    s.contact.normalDamping = zeta;
    const double d = 0.01;
    dda::World world(s, {disc(0.0, 0.5*d + 1e-4, d, 2650, 0.0, -1.0)}, {wall(-1, 0, 1, 0)});
    const double m = world.discs[0].mass;
    const double contactTime = pi*std::sqrt(m/s.contact.kn);
    const double dt = contactTime/2000.0;
    dda::ExplicitIntegrator verlet;
    bool touched = false;
    for (int n = 0; n < 100000; ++n)
    {
        verlet.step(world, dt);
        touched = touched || !world.contacts.empty();
        if (touched && world.contacts.empty()) return world.discs[0].vy/1.0;
    }
    ADD_FAILURE() << "disc never left the wall";
    return 0.0;
}

} // namespace

TEST(WallBounce, ElasticRestitutionIsOne)
{
    EXPECT_NEAR(restitution(0.0, dda::ParticleShape::sphere), 1.0, 1e-3);
    EXPECT_NEAR(restitution(0.0, dda::ParticleShape::cylinder), 1.0, 1e-3);
}

TEST(WallBounce, DampedRestitutionMatchesDampingRatio)
{
    for (double zeta : {0.05, 0.2, 0.5})
    {
        const double e = dda::restitutionFromDamping(zeta);
        EXPECT_NEAR(restitution(zeta, dda::ParticleShape::sphere), e, 0.01*e) << "zeta " << zeta;
    }
}

TEST(WallBounce, DampingFromRestitutionInvertsTheFormula)
{
    EXPECT_NEAR(dda::dampingFromRestitution(dda::restitutionFromDamping(0.3)), 0.3, 1e-14);
    EXPECT_NEAR(dda::restitutionFromDamping(0.0), 1.0, 0.0);
}

TEST(WallBounce, DampedBounceBudgetBalances)
{
    // whatever the kinetic energy loses is in dissipatedDamping
    dda::SceneSettings s = frictionless(1e5);
    s.contact.normalDamping = 0.2;
    dda::World world(s, {disc(0.0, 0.006, 0.01, 2650, 0.0, -1.0)}, {wall(-1, 0, 1, 0)});
    const double e0 = world.energy.total();
    dda::ExplicitIntegrator verlet;
    run(world, verlet, 1e-7, 20000);
    EXPECT_GT(world.energy.dissipatedDamping, 0.3*e0);
    EXPECT_NEAR(world.energy.total(), e0, 1e-3*e0);
}
