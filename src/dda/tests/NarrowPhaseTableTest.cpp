// The narrow phase by shape pair (NarrowPhase.hpp) and the one contact record (Contact.hpp), as
// the disc library sees them: without libdda_polygons linked (this test binary links dda only).
#include "dda/ContactPass.hpp"
#include "dda/Error.hpp"
#include "dda/NarrowPhase.hpp"
#include "dda/World.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

namespace {

dda::Disc disc(double x, double y, double d, bool fixed = false)
{
    dda::Disc c;
    c.x = x; c.y = y; c.d = d; c.fixed = fixed;
    return c;
}

dda::PolygonBody square()
{
    dda::PolygonBody p;
    p.local = {{-0.005, -0.005}, {0.005, -0.005}, {0.005, 0.005}, {-0.005, 0.005}};
    p.y = 0.005;
    return p;
}

} // namespace

TEST(NarrowPhaseTable, DiscEntriesGiveTheInlineGeometry)
{
    dda::Wall floor;
    floor.x0 = -1.0; floor.x1 = 1.0;
    dda::SceneSettings s;
    // two discs overlapping by 1e-4 m along a 3-4-5 line; the first 2e-4 m into the floor
    const dda::World w(s, {disc(0.0, 0.0048, 0.01), disc(0.00594, 0.0048 + 0.00792, 0.01)}, {floor});
    const std::vector<std::vector<dda::Point2>> noPolygons;
    const dda::NarrowPhaseInput in{w, noPolygons};

    const dda::Manifold dd = dda::narrowPhase(dda::ContactKind::discDisc)(in, 0, 1);
    const dda::ContactGeometry g = dda::discDiscGeometry(w.discs[0], w.discs[1]);
    ASSERT_EQ(dd.count, 1);
    EXPECT_NEAR(g.gN, -1e-4, 1e-15);
    EXPECT_EQ(dd.points[0].gN, g.gN);
    EXPECT_EQ(dd.n.x, g.nx);
    EXPECT_EQ(dd.n.y, g.ny);
    EXPECT_DOUBLE_EQ(dd.n.x, 0.6);
    // the point at l_i along n: the middle of the overlap
    EXPECT_NEAR(dd.points[0].p.x, 0.6*(0.005 - 0.5e-4), 1e-15);
    EXPECT_NEAR(dd.points[0].p.y, 0.0048 + 0.8*(0.005 - 0.5e-4), 1e-15);

    const dda::Manifold dw = dda::narrowPhase(dda::ContactKind::discWall)(in, 0, 0);
    ASSERT_EQ(dw.count, 1);
    EXPECT_NEAR(dw.points[0].gN, -2e-4, 1e-15);
    EXPECT_EQ(dw.n.y, -1.0);
    EXPECT_NEAR(dw.points[0].p.y, 0.0, 1e-15);   // on the wall
    // apart: no point
    EXPECT_EQ(dda::narrowPhase(dda::ContactKind::discWall)(in, 1, 0).count, 0);
}

TEST(NarrowPhaseTable, PolygonKindsAreEmptyWithoutThePolygonLibrary)
{
    EXPECT_FALSE(dda::polygonContactsRegistered());
    EXPECT_EQ(dda::narrowPhase(dda::ContactKind::polygonPolygon), nullptr);
    dda::SceneSettings s;
    try
    {
        dda::World w(s, {}, {}, {square()});
        FAIL() << "a World with a polygon was built without the polygon narrow phase";
    }
    catch (const dda::Error& e)
    {
        EXPECT_NE(std::string(e.what()).find("registerPolygonContacts"), std::string::npos) << e.what();
    }
}

TEST(ContactRecord, DiscContactsSortBeforeContactsWithAPolygonAndPointsByFeature)
{
    dda::Contact wallOf7, discOf9, polygon0Disc, polygon0Square, polygon0SquarePoint1;
    wallOf7.i = 7; wallOf7.k = 0; wallOf7.wall = true; wallOf7.kind = dda::ContactKind::discWall;
    discOf9.i = 9; discOf9.k = 12;
    polygon0Disc.i = 0; polygon0Disc.k = 3; polygon0Disc.kind = dda::ContactKind::polygonDisc;
    polygon0Square.i = 0; polygon0Square.k = 1; polygon0Square.kind = dda::ContactKind::polygonPolygon;
    polygon0Square.feature = 5;
    polygon0SquarePoint1 = polygon0Square;
    polygon0SquarePoint1.feature = 9;
    std::vector<dda::Contact> v = {polygon0Disc, polygon0SquarePoint1, discOf9, polygon0Square, wallOf7};
    std::sort(v.begin(), v.end());
    // discs first, by (i, wall, k); then polygon 0: its polygon pair (two points, by feature),
    // then its disc pair
    EXPECT_EQ(v[0].i, 7);
    EXPECT_EQ(v[1].i, 9);
    EXPECT_EQ(v[2].feature, 5u);
    EXPECT_EQ(v[3].feature, 9u);
    EXPECT_EQ(v[4].kind, dda::ContactKind::polygonDisc);
    EXPECT_TRUE(v[2].key() == v[3].key() && !v[2].sameKey(v[3]));
    dda::ContactList list;
    list.contacts = v;
    EXPECT_EQ(list.polygonBegin(), 2u);
    EXPECT_EQ(list.find(7, 0, true), &list.contacts[0]);
    // disc 3 is touched by polygon 0, disc 12 by disc 9; disc 0 is not (polygon 0 is)
    EXPECT_TRUE(list.touchesDisc(3));
    EXPECT_TRUE(list.touchesDisc(12));
    EXPECT_TRUE(list.touchesDisc(7));
    EXPECT_FALSE(list.touchesDisc(0));
    EXPECT_FALSE(list.touchesDisc(1));
    // a disc contact's key is the disc library's (i, wall, k) key
    EXPECT_EQ(discOf9.key(), dda::Contact::makeKey(9, 12, false));
}
