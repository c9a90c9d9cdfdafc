// Friction and rotation: a disc launched sliding ends rolling; rolling or sliding down a slope.
#include "TestScenes.hpp"

#include <gtest/gtest.h>

#include <utility>

using namespace ddaTest;

namespace {

constexpr double g = 9.81;
constexpr double d = 0.01;

dda::SceneSettings frictional(double mu, dda::ParticleShape shape, double gx, double gy)
{
    dda::SceneSettings s;
    s.shape = shape;
    s.gx = gx; s.gy = gy;
    s.contact.kn = 1e6;
    s.contact.kt = 1e6;
    s.contact.mu = mu;
    s.contact.normalDamping = 0.3;   // removes the normal oscillation of the landing
    return s;
}

//! A disc resting on a floor y = 0 at its static overlap, under gravity (gx, gy).
dda::World discOnFloor(double mu, dda::ParticleShape shape, double gx, double gy, double vx)
{
    dda::SceneSettings s = frictional(mu, shape, gx, gy);
    dda::Disc c = disc(0.0, 0.5*d, d, 2650, vx, 0.0);
    dda::World probe(s, {c});
    c.y -= probe.discs[0].mass*std::abs(gy)/s.contact.kn;
    return dda::World(s, {c}, {wall(-100, 0, 100, 0)});
}

//! I/(m r^2): 2/5 sphere, 1/2 cylinder.
double kappa(dda::ParticleShape shape) { return shape == dda::ParticleShape::sphere ? 0.4 : 0.5; }

//! Mean of vx and of omega over a window, to average out the tangential spring's ringing.
void slideThenRoll(dda::ParticleShape shape, double mu)
{
    const double v0 = 1.0;
    dda::World world = discOnFloor(mu, shape, 0.0, -g, v0);
    dda::ExplicitIntegrator verlet;
    const double dt = 0.5*verlet.stableStep(world);
    const double slideTime = v0*kappa(shape)/(1.0 + kappa(shape))/(mu*g);
    run(world, verlet, dt, long(1.2*slideTime/dt));
    double vSum = 0.0, wSum = 0.0;
    const long window = long(0.01/dt);
    for (long n = 0; n < window; ++n)
    {
        verlet.step(world, dt);
        vSum += world.discs[0].vx;
        wSum += world.discs[0].omega;
    }
    const double v = vSum/window, omega = wSum/window;
    const double expected = v0/(1.0 + kappa(shape));
    EXPECT_NEAR(v, expected, 1e-3*expected) << dda::toString(shape) << " mu " << mu;
    // rolling: the contact point is at rest (lever arm = r less the tiny overlap)
    EXPECT_NEAR(-omega*0.5*d, v, 1e-3*expected) << dda::toString(shape) << " mu " << mu;
    EXPECT_GT(world.energy.dissipatedFriction, 0.0);
}

//! Least-squares slope of vx(t) over [t0, t0 + T] on a slope of angle a (tilted gravity).
double slopeAcceleration(dda::ParticleShape shape, double mu, double a)
{
    dda::World world = discOnFloor(mu, shape, g*std::sin(a), -g*std::cos(a), 0.0);
    dda::ExplicitIntegrator verlet;
    const double dt = 0.5*verlet.stableStep(world);
    run(world, verlet, dt, long(0.005/dt));
    return leastSquaresSlope(long(0.05/dt), [&] {
        verlet.step(world, dt);
        return std::pair<double, double>{world.time, world.discs[0].vx};
    });
}

} // namespace

TEST(SlidingToRolling, SphereEndsRollingAtFiveSevenths)
{
    slideThenRoll(dda::ParticleShape::sphere, 0.5);
    slideThenRoll(dda::ParticleShape::sphere, 0.2);
}

TEST(SlidingToRolling, CylinderEndsRollingAtTwoThirds)
{
    slideThenRoll(dda::ParticleShape::cylinder, 0.5);
    slideThenRoll(dda::ParticleShape::cylinder, 0.2);
}

// On a slope of angle a, rolling needs the friction force m g sin(a) kappa/(1 + kappa) to stay
// below mu m g cos(a): tan(a) <= mu (1 + kappa)/kappa = mu (1 + m r^2/I).
TEST(Slope, RollsAtReducedAccelerationWhenFrictionAllows)
{
    const double a = 30.0*pi/180.0;
    for (auto shape : {dda::ParticleShape::sphere, dda::ParticleShape::cylinder})
    {
        const double mu = 0.5;
        ASSERT_LT(std::tan(a), mu*(1.0 + kappa(shape))/kappa(shape));
        const double expected = g*std::sin(a)/(1.0 + kappa(shape));
        EXPECT_NEAR(slopeAcceleration(shape, mu, a), expected, 2e-3*expected) << dda::toString(shape);
    }
}

TEST(Slope, SlidesAtCoulombAccelerationWhenFrictionIsTooLow)
{
    const double a = 30.0*pi/180.0;
    for (auto shape : {dda::ParticleShape::sphere, dda::ParticleShape::cylinder})
    {
        const double mu = 0.1;
        ASSERT_GT(std::tan(a), mu*(1.0 + kappa(shape))/kappa(shape));
        const double expected = g*(std::sin(a) - mu*std::cos(a));
        EXPECT_NEAR(slopeAcceleration(shape, mu, a), expected, 2e-3*expected) << dda::toString(shape);
    }
}
