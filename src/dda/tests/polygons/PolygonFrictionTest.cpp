// A block on a floor under tilted gravity (issue 8, "Tests"): it stays for tan a < mu and slides
// with g (sin a - mu cos a) above.
#include "PolygonTestScenes.hpp"

#include <gtest/gtest.h>

using namespace ddaPolyTest;

namespace {

constexpr double side = 0.01;   // [m]
constexpr double mu = 0.5;

struct SlideResult { double acceleration, displacement, speed; };

//! Square block of side 0.01 on the floor y = 0 under gravity tilted by a; measures the
//! least-squares slope of vx(t) over [0.01, 0.06] s.
SlideResult slide(double a)
{
    dda::SceneSettings s = settings(1e6, 1e6, mu, 0.3, g*std::sin(a), -g*std::cos(a));
    dda::PolygonBody block = dda::rectanglePolygon(side, side, 0.0, 0.5*side, 2650, false);
    const double m = 2650*side*side;
    block.y -= 0.5*m*g*std::cos(a)/s.contact.kn;   // static overlap of the two corner springs
    dda::PolygonScene scene(s, {}, {wall(-1, 0, 1, 0, "floor")}, {block});
    dda::PolygonExplicitIntegrator verlet;
    const double dt = 0.5*verlet.stableStep(scene);
    run(scene, verlet, dt, long(0.01/dt));
    const double x0 = scene.polygons[0].x;
    const long n = long(0.05/dt);
    double st = 0, sv = 0, stt = 0, stv = 0;
    for (long k = 0; k < n; ++k)
    {
        verlet.step(scene, dt);
        const double t = scene.world.time, v = scene.polygons[0].vx;
        st += t; sv += v; stt += t*t; stv += t*v;
    }
    return {(n*stv - st*sv)/(n*stt - st*st), scene.polygons[0].x - x0, scene.polygons[0].vx};
}

} // namespace

TEST(PolygonBlockOnSlope, StaysBelowTheFrictionAngle)
{
    const double phi = std::atan(mu);
    for (double a : {20.0*pi/180.0, phi - 1.0*pi/180.0})
    {
        const SlideResult r = slide(a);
        // sliding at the lowest slope tested above would move it by 0.5*0.19*0.05^2 = 2.4e-4 m
        EXPECT_LT(std::abs(r.displacement), 1e-7) << "a = " << a*180/pi;
        EXPECT_LT(std::abs(r.speed), 1e-5) << "a = " << a*180/pi;
    }
}

TEST(PolygonBlockOnSlope, SlidesWithCoulombAccelerationAbove)
{
    const double phi = std::atan(mu);
    for (double a : {phi + 1.0*pi/180.0, 35.0*pi/180.0, 50.0*pi/180.0})
    {
        const double expected = g*(std::sin(a) - mu*std::cos(a));
        const SlideResult r = slide(a);
        EXPECT_NEAR(r.acceleration, expected, 1e-3*expected) << "a = " << a*180/pi;
        RecordProperty("relativeError_a" + std::to_string(int(std::lround(a*180/pi))),
                       std::to_string(r.acceleration/expected - 1.0));
        std::printf("slide a = %.3f deg: acceleration %.6f m/s^2, expected %.6f, relative error %.2e\n",
                    a*180/pi, r.acceleration, expected, r.acceleration/expected - 1.0);
    }
}
