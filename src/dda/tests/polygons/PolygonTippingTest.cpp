// A square tips over a step at the angle statics predicts; a falling block comes to rest
//.
#include "PolygonTestScenes.hpp"

#include <gtest/gtest.h>

#include <cstdio>

using namespace ddaPolyTest;

namespace {

constexpr double side = 0.01;       // [m]
constexpr double stepHeight = 0.25*side;

//! Square of side a on the floor y = 0, its right face against the top corner (a/2, h) of a
//! fixed step whose riser is chamfered (the corner is the only point of the step it touches).
//! Frictionless: the floor pushes up at the two bottom corners, the step's corner horizontally.
//! The square tips about the corner P = (a/2, h) when the weight's line of action passes P:
//!     tan a_c = (a/2) / (a/2 - h)
//! Gravity is turned from a_c - 5 deg to a over 0.05 s, then held; returns the rotation [rad]
//! at t = 0.4 s (clockwise = negative: tipping over the step).
double rotationAfterHolding(double a)
{
    const double aStart = std::atan(0.5*side/(0.5*side - stepHeight)) - 5.0*pi/180.0;
    dda::SceneSettings s = settings(1e6, 0.0, 0.0, 0.3, g*std::sin(aStart), -g*std::cos(aStart));
    dda::PolygonBody square = dda::rectanglePolygon(side, side, 0.0, 0.5*side, 2650, false);
    const double x0 = 0.5*side, h = stepHeight;
    dda::PolygonBody step = dda::makePolygon({{x0 + h, 0.0}, {x0 + h + side, 0.0},
                                              {x0 + h + side, h}, {x0, h}}, 2650, true);
    dda::World scene(s, {}, {wall(-1, 0, 1, 0, "floor")}, {square, step});
    dda::ExplicitIntegrator verlet;
    const double dt = 0.5*verlet.stableStep(scene);
    const long ramp = long(0.05/dt), total = long(0.4/dt);
    for (long n = 0; n < total; ++n)
    {
        const double alpha = n < ramp ? aStart + (a - aStart)*double(n)/ramp : a;
        scene.settings.gx = g*std::sin(alpha);
        scene.settings.gy = -g*std::cos(alpha);
        verlet.step(scene, dt);
        if (scene.polygons[0].theta < -0.2) break;   // well over
    }
    return scene.polygons[0].theta;
}

} // namespace

TEST(PolygonSquareOnStep, TipsAtTheStaticAngle)
{
    const double aCrit = std::atan(0.5*side/(0.5*side - stepHeight));   // 63.435 deg
    // 0.2 deg either side: held / over
    EXPECT_GT(rotationAfterHolding(aCrit - 0.2*pi/180.0), -1e-3);
    EXPECT_LT(rotationAfterHolding(aCrit + 0.2*pi/180.0), -0.1);
    // bisection for the numerical tipping angle
    double lo = aCrit - 0.2*pi/180.0, hi = aCrit + 0.2*pi/180.0;
    for (int it = 0; it < 8; ++it)
    {
        const double mid = 0.5*(lo + hi);
        (rotationAfterHolding(mid) < -0.05 ? hi : lo) = mid;
    }
    const double aNum = 0.5*(lo + hi);
    std::printf("tipping angle: statics %.5f deg, DDA %.5f deg (bracket %.5f deg), relative error %.2e\n",
                aCrit*180/pi, aNum*180/pi, (hi - lo)*180/pi, aNum/aCrit - 1.0);
    EXPECT_NEAR(aNum, aCrit, 1e-3*aCrit);
}

TEST(PolygonFallingBlock, ComesToRestLyingOnAFace)
{
    // a block turned by 20 deg dropped from 2 sides above the floor, with friction and damping
    dda::SceneSettings s = settings(1e6, 1e6, 0.5, 0.3, 0.0, -g);
    dda::PolygonBody block = dda::rectanglePolygon(side, 0.6*side, 0.0, 2.0*side, 2650, false);
    block.theta = 20.0*pi/180.0;
    dda::World scene(s, {}, {wall(-1, 0, 1, 0, "floor")}, {block});
    dda::ExplicitIntegrator verlet;
    const double dt = 0.5*verlet.stableStep(scene);
    const double e0 = scene.energy.total();
    run(scene, verlet, dt, long(0.6/dt));
    const dda::PolygonBody& p = scene.polygons[0];
    EXPECT_LT(std::hypot(p.vx, p.vy), 1e-5);
    EXPECT_LT(std::abs(p.omega), 1e-3);
    // lying on a long face (theta a multiple of pi), centre at half the short side less the
    // static overlap m g/(2 kn)
    const double turns = p.theta/pi;
    EXPECT_NEAR(turns, std::round(turns), 1e-4);
    const double overlap = 0.5*p.mass*g/s.contact.kn;
    EXPECT_NEAR(p.y, 0.3*side - overlap, 1e-8);
    EXPECT_EQ(scene.contacts.size(), 2u);
    // what was lost went into friction and damping; the budget never gains energy (the
    // explicit estimate of the damping work is first order in dt: it under-records the loss by
    // about 10% at this step, as for discs; the friction part closes to second order, see
    // PolygonEnergy.FrictionBudgetClosesToSecondOrder)
    const dda::EnergyBudget e = scene.energy;
    EXPECT_GT(e.dissipatedDamping, 0.0);
    EXPECT_GT(e.dissipatedFriction, 0.0);
    EXPECT_LT(e.total(), e0*(1.0 + 1e-6));
}
