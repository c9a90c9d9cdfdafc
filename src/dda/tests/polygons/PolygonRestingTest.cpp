// Polygons at rest on polygons and on discs: contact forces carry the weight.
#include "PolygonTestScenes.hpp"

#include <gtest/gtest.h>

using namespace ddaPolyTest;

namespace {

constexpr double side = 0.01;

//! Sum over contacts of the force component along +y on body i of kind kind.
double upwardForceOn(const dda::World& s, int i)
{
    double fy = 0.0;
    for (const dda::Contact& c : s.contacts.contacts)
    {
        const double f = -c.fN*c.ny + c.fT*c.nx;   // on i
        if (c.i == i) fy += f;
        else if (c.kind == dda::ContactKind::polygonPolygon && c.k == i) fy -= f;
    }
    return fy;
}

} // namespace

TEST(PolygonStack, TwoBlocksOnAFloorSettleAndCarryTheirWeight)
{
    dda::SceneSettings s = settings(1e6, 1e6, 0.5, 0.3, 0.0, -g);
    dda::PolygonBody lower = dda::rectanglePolygon(2*side, side, 0.0, 0.5*side, 2650, false);
    dda::PolygonBody upper = dda::rectanglePolygon(side, side, 0.2*side, 1.5*side + 1e-4, 2650, false);
    dda::World scene(s, {}, {wall(-1, 0, 1, 0, "floor")}, {lower, upper});
    dda::ExplicitIntegrator verlet;
    const double dt = 0.5*verlet.stableStep(scene);
    run(scene, verlet, dt, long(0.2/dt));
    const dda::PolygonBody& L = scene.polygons[0];
    const dda::PolygonBody& U = scene.polygons[1];
    EXPECT_LT(std::hypot(U.vx, U.vy), 1e-6);
    EXPECT_LT(std::hypot(L.vx, L.vy), 1e-6);
    EXPECT_NEAR(U.x, 0.2*side, 1e-5);      // it landed where it was put (the landing rocks the
                                           // lower block: 1.9 um of slip)
    // two points block-block, two block-floor
    int pp = 0, pw = 0;
    for (const dda::Contact& c : scene.contacts.contacts)
        (c.kind == dda::ContactKind::polygonPolygon ? pp : pw) += 1;
    EXPECT_EQ(pp, 2);
    EXPECT_EQ(pw, 2);
    // forces balance the weights
    EXPECT_NEAR(upwardForceOn(scene, 1), U.mass*g, 1e-6*U.mass*g);
    EXPECT_NEAR(upwardForceOn(scene, 0), L.mass*g, 1e-6*L.mass*g);
}

TEST(PolygonOnDiscs, SquareRestsSymmetricallyOnTwoFixedDiscs)
{
    // a square (side a) on two fixed discs of diameter a touching each other: by symmetry each
    // carries W/2, along the normal of the square's bottom face (vertical)
    dda::SceneSettings s = settings(1e6, 1e6, 0.5, 0.3, 0.0, -g);
    dda::Disc d1, d2;
    d1.x = -0.5*side; d2.x = 0.5*side;
    d1.y = d2.y = 0.5*side;
    d1.d = d2.d = side;
    d1.fixed = d2.fixed = true;
    dda::PolygonBody sq = dda::rectanglePolygon(side, side, 0.0, 1.5*side + 1e-4, 2650, false);
    dda::World scene(s, {d1, d2}, {}, {sq});
    dda::ExplicitIntegrator verlet;
    const double dt = 0.5*verlet.stableStep(scene);
    run(scene, verlet, dt, long(0.2/dt));
    const dda::PolygonBody& p = scene.polygons[0];
    ASSERT_EQ(scene.contacts.size(), 2u);
    EXPECT_LT(std::hypot(p.vx, p.vy), 1e-6);
    EXPECT_NEAR(p.x, 0.0, 1e-9);
    EXPECT_NEAR(p.theta, 0.0, 1e-6);
    for (const dda::Contact& c : scene.contacts.contacts)
    {
        EXPECT_EQ(c.kind, dda::ContactKind::polygonDisc);
        EXPECT_NEAR(c.ny, -1.0, 1e-9);
        EXPECT_NEAR(c.fN, 0.5*p.mass*g, 1e-6*p.mass*g);
    }
    // static overlap (W/2)/kn
    EXPECT_NEAR(p.y, 1.5*side - 0.5*p.mass*g/s.contact.kn, 1e-10);
}

TEST(PolygonPile, MixedPolygonsDroppedIntoABoxSettle)
{
    // 12 regular polygons of 3 to 7 sides, sizes 0.8-1.2 cm, dropped in rows into a box
    dda::SceneSettings s = settings(1e6, 1e6, 0.5, 0.3, 0.0, -g);
    std::vector<dda::PolygonBody> polys;
    const int cols = 6;
    for (int i = 0; i < 12; ++i)
    {
        const int nv = 3 + (i*3) % 5;
        const double R = 0.5*side*(0.8 + 0.4*((i*7) % 10)/10.0);
        const double x = (i % cols - cols/2.0 + 0.5)*1.3*side, y = 0.6*side + (i/cols)*1.3*side;
        polys.push_back(dda::regularPolygon(nv, R, x, y, 2650, false, 0.7*i));
    }
    const double W = cols*1.3*side/2 + 0.2*side;
    dda::World scene(s, {}, {wall(-W, 0, W, 0, "floor"), wall(-W, 0, -W, 1, "left"),
                                    wall(W, 1, W, 0, "right")}, polys);
    dda::ExplicitIntegrator verlet;
    const double dt = 0.5*verlet.stableStep(scene);
    double worstOverlap = 0.0;
    for (long n = 0; n < long(0.4/dt); ++n)
    {
        verlet.step(scene, dt);
        worstOverlap = std::max(worstOverlap, scene.diagnostics.largestPolygonOverlapRatio);
    }
    double vmax = 0.0;
    for (const dda::PolygonBody& p : scene.polygons)
    {
        vmax = std::max(vmax, std::hypot(p.vx, p.vy));
        EXPECT_GT(p.y, 0.0);
        EXPECT_LT(std::abs(p.x), W);
    }
    std::printf("pile of 12: largest overlap %.2e of the size, largest speed at rest %.2e m/s, "
                "%ld of the libccd answers replaced by the separating-axis search\n",
                worstOverlap, vmax, scene.diagnostics.ccdFallbacks);
    EXPECT_LT(vmax, 1e-3);
    EXPECT_LT(worstOverlap, 0.03);
    EXPECT_GT(scene.contacts.size(), 12u);
}
