// libccd's answers (GJK + EPA through PolygonCollision) against hand-computed depths and
// normals, and the contact manifold built on them.
#include "dda/polygons/PolygonCollision.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using dda::Point2;
using namespace dda::poly;

namespace {

std::vector<Point2> square(double cx, double cy, double a, double s)
{
    const double h = 0.5*a;
    return {{s*(cx - h), s*(cy - h)}, {s*(cx + h), s*(cy - h)},
            {s*(cx + h), s*(cy + h)}, {s*(cx - h), s*(cy + h)}};
}

std::vector<Point2> scaled(std::vector<Point2> v, double s)
{
    for (Point2& p : v) { p.x *= s; p.y *= s; }
    return v;
}

ConvexShape shape(const std::vector<Point2>& v) { return {v.data(), int(v.size()), {}, 0.0}; }

struct Case { const char* name; std::vector<Point2> a, b; double depth; Point2 n; };

//! Hand-computed pairs at scale 1: the minimum translation of b out of a.
std::vector<Case> cases()
{
    const double r2 = std::sqrt(0.5);
    return {
        // two unit squares overlapping by 0.1 along x
        {"squares side by side", square(0, 0, 1, 1), square(0.9, 0, 1, 1), 0.1, {1, 0}},
        // a diamond (square turned 45 deg, circumradius 0.5) whose left vertex is 0.05 inside
        // the right face of the unit square
        {"vertex into face", square(0, 0, 1, 1),
         {{0.45, 0}, {0.45 + 0.5, -0.5}, {0.45 + 1.0, 0}, {0.45 + 0.5, 0.5}}, 0.05, {1, 0}},
        // a triangle standing on the top face, 0.03 below it
        {"triangle on top", square(0, 0, 1, 1), {{-0.3, 0.47}, {0.3, 0.47}, {0, 1.0}}, 0.03, {0, 1}},
        // a square 0.02 deep into the lower-left corner of a diamond's lower-left face:
        // diamond vertices (0,-1),(1,0),(0,1),(-1,0); its lower-left face has normal (-1,-1)/sqrt2;
        // a unit square whose upper-right vertex is at depth 0.02 along that normal
        {"corner into inclined face", {{0, -1}, {1, 0}, {0, 1}, {-1, 0}},
         square(-0.5 + 0.02*r2 - 0.5, -0.5 + 0.02*r2 - 0.5, 1, 1), 0.02, {-r2, -r2}},
        // a unit square and a segment (a wall) 0.02 below its top face
        {"square and segment", square(0, 0, 1, 1), {{-2, 0.48}, {2, 0.48}}, 0.02, {0, 1}},
    };
}

} // namespace

class LibccdAnswers : public ::testing::TestWithParam<double> {};

TEST_P(LibccdAnswers, DepthAndNormalMatchHandComputedValues)
{
    const double s = GetParam();
    for (const Case& c : cases())
    {
        const std::vector<Point2> a = scaled(c.a, s), b = scaled(c.b, s);
        const Penetration p = ccdPenetration(shape(a), shape(b));
        ASSERT_TRUE(p.intersect) << c.name;
        EXPECT_NEAR(p.depth, c.depth*s, 1e-9*s) << c.name << " scale " << s;
        EXPECT_NEAR(p.normal.x, c.n.x, 1e-9) << c.name;
        EXPECT_NEAR(p.normal.y, c.n.y, 1e-9) << c.name;
        // and the exact separating-axis reference agrees
        const SatResult sat = separatingAxis(a, b);
        EXPECT_NEAR(-sat.separation, c.depth*s, 1e-12*s) << c.name;
    }
}

TEST_P(LibccdAnswers, SeparatedPairsDoNotIntersect)
{
    const double s = GetParam();
    const std::vector<Point2> a = square(0, 0, 1, s), b = square(1.001, 0.3, 1, s);
    EXPECT_FALSE(ccdPenetration(shape(a), shape(b)).intersect);
    EXPECT_FALSE(ccdIntersect(shape(a), shape(b)));
    const std::vector<Point2> c = square(0.999, 0.3, 1, s);
    EXPECT_TRUE(ccdIntersect(shape(a), shape(c)));
}

TEST_P(LibccdAnswers, PolygonAndDiscAgreeWithClosestFeature)
{
    const double s = GetParam();
    const std::vector<Point2> a = square(0, 0, 1, s);
    struct DiscCase { Point2 c; double r, depth; Point2 n; };
    const double r2 = std::sqrt(0.5);
    const DiscCase discs[] = {
        {{0.8, 0.0}, 0.35, 0.05, {1, 0}},                            // face
        {{0.6, 0.6}, 0.2, 0.2 - std::sqrt(0.02), {r2, r2}},          // corner
    };
    for (const DiscCase& d : discs)
    {
        const Point2 c{d.c.x*s, d.c.y*s};
        const ConvexShape disc{nullptr, 0, c, d.r*s};
        ASSERT_TRUE(ccdIntersect(shape(a), disc));
        const Penetration p = ccdPenetration(shape(a), disc);
        ASSERT_TRUE(p.intersect);
        // EPA on a round shape converges to its tolerance only (measured: normal off by 6e-4)
        EXPECT_NEAR(p.depth, d.depth*s, 1e-6*s);
        EXPECT_NEAR(p.normal.x, d.n.x, 2e-3);
        EXPECT_NEAR(p.normal.y, d.n.y, 2e-3);
        const Manifold m = polygonDiscManifold(a, c, d.r*s);
        ASSERT_EQ(m.count, 1);
        EXPECT_NEAR(-m.points[0].gN, d.depth*s, 1e-12*s);
        EXPECT_NEAR(m.n.x, d.n.x, 1e-12);
        EXPECT_NEAR(m.n.y, d.n.y, 1e-12);
    }
}

INSTANTIATE_TEST_SUITE_P(Scales, LibccdAnswers, ::testing::Values(1.0, 0.01));

TEST(PolygonManifold, FaceOnFaceGivesTwoPointsWithTheirGaps)
{
    // block B (side 0.01) on block A, B tilted so that its two bottom vertices are 1e-6 and
    // 3e-6 below A's top face: two points, gaps exact, normal up, feature ids distinct
    const double a = 0.01;
    const std::vector<Point2> A = square(0, 0, a, 1);
    const double yL = 0.5*a - 1e-6, yR = 0.5*a - 3e-6;
    const double ang = std::asin((yR - yL)/(0.6*a));
    const double c = std::cos(ang), s = std::sin(ang);
    const Point2 p0{-0.3*a, yL};
    const std::vector<Point2> B = {p0, {p0.x + 0.6*a*c, p0.y + 0.6*a*s},
                                   {p0.x + 0.6*a*c - 0.6*a*s, p0.y + 0.6*a*s + 0.6*a*c},
                                   {p0.x - 0.6*a*s, p0.y + 0.6*a*c}};
    const Manifold m = polygonManifold(A, B, 0.3*a);
    ASSERT_EQ(m.count, 2);
    EXPECT_FALSE(m.ccdFailed);
    EXPECT_NEAR(m.n.x, 0.0, 1e-12);
    EXPECT_NEAR(m.n.y, 1.0, 1e-12);
    double g[2] = {m.points[0].gN, m.points[1].gN};
    if (g[0] < g[1]) std::swap(g[0], g[1]);
    EXPECT_NEAR(g[0], -1e-6, 1e-15);
    EXPECT_NEAR(g[1], -3e-6, 1e-15);
    EXPECT_NE(m.points[0].feature, m.points[1].feature);
}

TEST(PolygonManifold, EdgeOverhangingAFaceIsClippedToIt)
{
    // a long bar (B) lying across the top face of a small square (A): the points are clipped to
    // A's face ends, at x = +-a/2
    const double a = 0.01, d = 2e-6;
    const std::vector<Point2> A = square(0, 0, a, 1);
    const std::vector<Point2> B = {{-2*a, 0.5*a - d}, {2*a, 0.5*a - d}, {2*a, a}, {-2*a, a}};
    const Manifold m = polygonManifold(A, B, 0.5*a);
    ASSERT_EQ(m.count, 2);
    double x0 = m.points[0].p.x, x1 = m.points[1].p.x;
    if (x0 > x1) std::swap(x0, x1);
    EXPECT_NEAR(x0, -0.5*a, 1e-15);
    EXPECT_NEAR(x1, 0.5*a, 1e-15);
    EXPECT_NEAR(m.points[0].gN, -d, 1e-15);
    EXPECT_NEAR(m.points[0].p.y, 0.5*a - 0.5*d, 1e-15);   // middle of the overlap
}

TEST(PolygonManifold, BlockOnWallUsesTheWallAsReferenceAndVertexIds)
{
    const double a = 0.01, d = 1e-6;
    const std::vector<Point2> A = square(0, 0.5*a - d, a, 1);   // bottom at -d
    const std::vector<Point2> floor = {{-0.02, 0}, {0.02, 0}};
    const Manifold m = polygonManifold(A, floor, 0.5*a, true);
    ASSERT_EQ(m.count, 2);
    EXPECT_TRUE(m.referenceIsB);
    EXPECT_NEAR(m.n.y, -1.0, 1e-12);   // from the block to the floor
    EXPECT_NEAR(m.points[0].gN, -d, 1e-15);
    // incident vertices 0 and 1 (the bottom corners) are the features
    EXPECT_EQ(m.points[0].feature & 0x7fffu, 0u);
    EXPECT_EQ(m.points[1].feature & 0x7fffu, 1u);
    EXPECT_EQ(m.points[0].feature & 0x8000u, 0u);
}
