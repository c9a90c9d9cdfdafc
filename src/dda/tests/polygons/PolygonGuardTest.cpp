// The blow-up guard (StabilityGuard.hpp) on a scene with polygons: a non-finite polygon state
// is named, a polygon overlap above maxOverlap trips it, a block resting on a floor passes.
#include "PolygonTestScenes.hpp"
#include "dda/StabilityGuard.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

using namespace ddaPolyTest;

TEST(PolygonGuard, RestingBlockPassesAndANonFinitePolygonIsNamed)
{
    dda::World scene = blockOnSlope(0.0, 0.5);
    dda::ExplicitIntegrator verlet;
    dda::GuardSettings gs;
    gs.integrator = "explicit";
    dda::StabilityGuard guard(gs);
    guard.reset(scene);
    const double dt = 0.5*verlet.stableStep(scene);
    for (int n = 0; n < 2000; ++n)
    {
        verlet.step(scene, dt);
        ASSERT_TRUE(guard.observe(scene).ok()) << "step " << n;
    }
    // at rest on its two corner springs: the overlap is m g/(2 kn) per corner, 1.3e-5 of its side
    EXPECT_NEAR(scene.diagnostics.largestPolygonOverlapRatio, 2650*1e-4*g/(2e6)/0.0141421356, 2e-7);

    dda::World broken = scene;
    broken.polygons[0].vx = std::numeric_limits<double>::quiet_NaN();
    const dda::GuardVerdict v = guard.observe(broken);
    EXPECT_EQ(v.failure, dda::GuardFailure::nonFinite);
    EXPECT_NE(v.message.find("polygon 0 vx"), std::string::npos) << v.message;
}

TEST(PolygonGuard, PolygonOverlapAboveTheLimitTrips)
{
    // the block pressed 2 mm deeper than its static overlap m g/(2 kn) into the floor: 0.14 of
    // its bounding diameter 2 R = 14.1 mm
    dda::World scene = blockOnSlope(0.0, 0.5);
    scene.polygons[0].y -= 0.002;
    dda::evaluateContacts(scene);
    const double ratio = scene.diagnostics.largestPolygonOverlapRatio;
    const double staticOverlap = 2650*1e-4*g/(2.0*1e6);
    EXPECT_NEAR(ratio, (0.002 + staticOverlap)/(2.0*scene.polygons[0].boundingRadius), 1e-12);
    dda::GuardSettings gs;
    gs.maxOverlap = 0.1;
    dda::StabilityGuard guard(gs);
    const dda::GuardVerdict v = guard.check(scene, scene);
    EXPECT_EQ(v.failure, dda::GuardFailure::overlap);
    EXPECT_DOUBLE_EQ(v.value, ratio);
}
