// A block on a floor under tilted gravity: it stays for tan a < mu and slides
// with g (sin a - mu cos a) above.
#include "PolygonTestScenes.hpp"

#include <gtest/gtest.h>

using namespace ddaPolyTest;

namespace {

constexpr double mu = 0.5;

//! The block of blockOnSlope (PolygonTestScenes.hpp), explicit at half the stable step.
SlideResult slide(double a)
{
    dda::World scene = blockOnSlope(a, mu);
    dda::ExplicitIntegrator verlet;
    return measureSlide(scene, verlet, 0.5*verlet.stableStep(scene));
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
