// Sliding accuracy of the polygon energy-consistent integrator: a slipping contact point's
// force is the Coulomb force of the step's normal force (DiscreteGradient.hpp, the tangential
// law), so a block's slide is second order in dt also when its normal force varies. Undamped.
#include "PolygonTestScenes.hpp"

#include "dda/EnergyConsistentIntegrator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

using namespace ddaPolyTest;

namespace {

// the scene type of PolygonTestScenes.hpp's scenes
using Scene = decltype(blockOnSlope(0.0, 0.0));

// A square block of side 1 cm (2650 kg/m^3) set on the floor at gap 0 under gravity tilted by
// 20 degrees, kn = kt = 1e7, mu 0.2, undamped: its two corner springs vibrate about the static
// overlap (the normal force swings between 0 and twice the weight's normal part) while it
// slides at g (sin a - mu cos a). Relative error of the distance after T = 0.5 s.
double blockSlopeError(double dt)
{
    const double a = 20.0*pi/180.0, mu = 0.2, side = 0.01, T = 0.5;
    dda::SceneSettings s = settings(1e7, 1e7, mu, 0.0, g*std::sin(a), -g*std::cos(a));
    dda::PolygonBody block = dda::rectanglePolygon(side, side, 0.0, 0.5*side, 2650, false);
    Scene scene(s, {}, {wall(-1, 0, 1, 0, "floor")}, {block});
    dda::EnergyConsistentIntegrator ec;
    const double x0 = scene.polygons[0].x;
    run(scene, ec, dt, std::lround(T/dt));
    const double expected = 0.5*g*(std::sin(a) - mu*std::cos(a))*T*T;
    return (scene.polygons[0].x - x0)/expected - 1.0;
}

// The block on a horizontal floor at its static overlap, launched sliding at 0.5 m/s, pushed
// along x by 0.5 m g and pressed down by its weight plus F0 sin(omega t), F0 = m g/2, period
// 0.05 s (set at mid-step: a load is held constant over a step), kn = kt = 1e7, mu 0.2 (the
// friction, at most 0.3 m g, never stops it). Position after T = 0.2 s.
double pushedBlockX(double dt)
{
    const double side = 0.01, T = 0.2, omega = 2.0*pi/0.05, kn = 1e7;
    dda::SceneSettings s = settings(kn, kn, 0.2, 0.0, 0.0, -g);
    dda::PolygonBody block = dda::rectanglePolygon(side, side, 0.0, 0.5*side, 2650, false);
    const double m = 2650*side*side;
    block.y -= 0.5*m*g/kn;
    block.vx = 0.5;
    Scene scene(s, {}, {wall(-1, 0, 1, 0, "floor")}, {block});
    ddaTest::slideUnderOscillatingLoad(scene, &dda::World::polygons, 0.5*m*g, 0.5*m*g, omega, T,
                                       dt);
    return scene.polygons[0].x;
}

} // namespace

TEST(PolygonSlideAccuracy, BlockOnASlopeWithVibratingContactsSlidesAtTheCoulombAcceleration)
{
    // Measured (2026-12-17) at dt = 1e-4: 1.2e-4; a slipping force kt (gT0' + cap)/2, which lags
    // the normal force by half a step, gives 22 % (6.2 % with kn = 1e6)
    const double e = blockSlopeError(1e-4);
    std::printf("block on a slope, dt 1e-4: relative error of the distance %.3e\n", e);
    EXPECT_LT(std::abs(e), 1e-2);
    EXPECT_LT(std::abs(e), 1e-3);
}

TEST(PolygonSlideAccuracy, SlideUnderAnOscillatingNormalLoadIsSecondOrderInDeltaT)
{
    ddaTest::expectSecondOrder(pushedBlockX, 2e-4, "block, oscillating load");
}
