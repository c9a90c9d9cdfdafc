// The single grain on a bed of physics.md ("Single grain on a bed", paper 2 and 7.1): grain 3
// rests on fixed grains 1 and 2, contacts at the compacity angle 60 degrees. A horizontal
// force F_d at its centre starts it moving when F_d tan(60) = W (eq. 1 with F_l = 0),
// with or without friction.
#include "TestScenes.hpp"

#include <gtest/gtest.h>

using namespace ddaTest;

namespace {

//! Largest displacement of grain 3 [in d] under F_d = ratio x W/tan(60) over 0.15 s.
double displacement(double ratio, double mu)
{
    const double d = 0.01;
    dda::SceneSettings s;
    s.gy = -9.81;
    s.contact = {1e6, mu > 0 ? 1e6 : 0.0, mu, 0.3};
    dda::Disc a = disc(0.0, 0.5*d, d, 2650), b = disc(d, 0.5*d, d, 2650);
    a.fixed = b.fixed = true;
    dda::World world(s, {a, b, disc(0.5*d, 0.5*d + 0.5*std::sqrt(3.0)*d, d, 2650)});
    dda::Disc& grain = world.discs[2];
    const double W = -world.weightY(grain);
    grain.extFx = ratio*W/std::sqrt(3.0);
    const double x0 = grain.x, y0 = grain.y;
    dda::ExplicitIntegrator verlet;
    const double dt = 0.5*verlet.stableStep(world);
    double largest = 0.0;
    for (long n = 0; n < long(0.15/dt); ++n)
    {
        verlet.step(world, dt);
        largest = std::max(largest, std::hypot(world.discs[2].x - x0, world.discs[2].y - y0));
    }
    return largest/d;
}

} // namespace

TEST(GrainOnBed, StaysBelowAndMovesAboveTheRollingLimit)
{
    for (double mu : {0.0, 0.5})
    {
        EXPECT_LT(displacement(0.97, mu), 1e-3) << "mu " << mu;
        EXPECT_GT(displacement(1.03, mu), 0.1) << "mu " << mu;
    }
}
