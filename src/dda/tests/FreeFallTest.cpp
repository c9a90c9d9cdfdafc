// Free fall: velocity Verlet integrates a constant force exactly.
#include "TestScenes.hpp"

#include <gtest/gtest.h>

using namespace ddaTest;

TEST(FreeFall, MatchesParabolaToRoundOff)
{
    dda::World world(frictionless(1e6, -9.81), {disc(0.1, 2.0, 0.01, 2650, 1.5, 3.0)});
    dda::ExplicitIntegrator verlet;
    const double dt = 1e-4;
    const long n = 5000;
    run(world, verlet, dt, n);
    const double t = n*dt;
    EXPECT_NEAR(world.time, t, 1e-12);
    EXPECT_NEAR(world.discs[0].x, 0.1 + 1.5*t, 1e-12);
    EXPECT_NEAR(world.discs[0].y, 2.0 + 3.0*t - 0.5*9.81*t*t, 1e-11);
    EXPECT_NEAR(world.discs[0].vy, 3.0 - 9.81*t, 1e-11);
    EXPECT_DOUBLE_EQ(world.discs[0].vx, 1.5);
}

TEST(FreeFall, BuoyancyReducesGravityBySubmergedWeight)
{
    dda::SceneSettings s = frictionless(1e6, -9.81);
    s.fluid = dda::Fluid{1000.0, 1e-6};
    dda::World world(s, {disc(0.0, 0.0, 0.01, 2650, 0.0, 0.0)});
    dda::ExplicitIntegrator verlet;
    run(world, verlet, 1e-4, 1000);
    const double g = 9.81*(1.0 - 1000.0/2650.0);
    EXPECT_NEAR(world.discs[0].y, -0.5*g*0.01, 1e-13);
}

TEST(FreeFall, EnergyBudgetTotalIsConserved)
{
    dda::SceneSettings s = frictionless(1e6, -9.81);
    s.fluid = dda::Fluid{1000.0, 1e-6};
    dda::World world(s, {disc(0.0, 1.0, 0.01, 2650, 0.3, 1.0)});
    world.discs[0].extFx = 1e-3;           // constant external load: its work enters the budget
    const double e0 = world.energy.total();
    dda::ExplicitIntegrator verlet;
    run(world, verlet, 1e-4, 3000);
    EXPECT_GT(world.energy.externalWork, 0.0);
    EXPECT_NEAR(world.energy.total(), e0, 1e-12*std::abs(world.energy.kinetic));
}
