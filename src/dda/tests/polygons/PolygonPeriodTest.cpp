// Polygon scenes are not periodic: a period is refused rather than wrapping the discs alone.
#include "dda/Error.hpp"
#include "dda/ContactPass.hpp"
#include "dda/World.hpp"
#include "dda/polygons/PolygonCollision.hpp"

#include <gtest/gtest.h>

TEST(PolygonPeriod, PeriodicPolygonSceneIsRefused)
{
    dda::SceneSettings s;
    s.period = dda::Period{0.0, 1.0};
    const dda::PolygonBody square =
        dda::makePolygon({{0.495, 0.495}, {0.505, 0.495}, {0.505, 0.505}, {0.495, 0.505}}, 2650, false);
    EXPECT_THROW(dda::World(s, {}, {}, {square}), dda::Error);
    s.period.reset();
    EXPECT_NO_THROW(dda::World(s, {}, {}, {square}));
}
