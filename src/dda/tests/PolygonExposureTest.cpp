// The bed envelope and the fluid forces with polygon grains (Exposure.hpp "Polygons",
// BedBodies.hpp, GrainFluidForces.hpp) and the flight rule beside polygons, on configurations
// with exact answers.
#include "dda/BedBodies.hpp"
#include "dda/BedMembership.hpp"
#include "dda/Contact.hpp"
#include "dda/Error.hpp"
#include "dda/Exposure.hpp"
#include "dda/GrainFluidForces.hpp"
#include "dda/World.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

namespace {

dda::Disc at(double x, double y, double d)
{
    dda::Disc c;
    c.x = x; c.y = y; c.d = d;
    return c;
}

} // namespace

TEST(PolygonExposure, SquareOnTwoDiscsOwnsItsWidthTheDiscsTheRest)
{
    // discs of radius r at -+r (touching), a square of side a above them: its top chain is
    // flat at yTop over [-a/2, a/2], above the discs' arcs there
    const double r = 1e-3, a = 1.5e-3, yc = 1.2e-3;
    const std::vector<dda::Disc> discs{at(-r, 0, 2*r), at(r, 0, 2*r)};
    const std::vector<dda::PolygonBody> squares{dda::rectanglePolygon(a, a, 0, yc, 2650, false)};
    dda::Exposure e(0, 1);
    e.update(discs, squares, {});
    ASSERT_EQ(e.exposedWidth().size(), 3u);
    EXPECT_NEAR(e.exposedWidth()[2], a, 1e-15);
    EXPECT_NEAR(e.exposedWidth()[0], 2*r - 0.5*a, 1e-15);
    EXPECT_NEAR(e.exposedWidth()[1], 2*r - 0.5*a, 1e-15);
    EXPECT_NEAR(e.height(0.3*a), yc + 0.5*a, 1e-15);
    EXPECT_NEAR(e.height(-1.9*r), std::sqrt(r*r - 0.81*r*r), 1e-15);
    EXPECT_EQ(e.nExposed(), 3);
}

TEST(PolygonExposure, DiamondEdgeCrossingACircleAtTheRootOfTheQuadratic)
{
    // a square rotated 45 deg (vertices at (-+c, h0), (0, h0 -+ c)) beside a disc of radius
    // R at (x1, 0): the diamond's upper right edge y = h0 + c - x meets the circle's top at
    // the root x* in [x1 - R, c] of (x - x1)^2 + (h0 + c - x)^2 = R^2
    const double c = 1.0, h0 = 0.5, R = 1.2, x1 = 1.6;
    const std::vector<dda::Point2> v{{0, h0 - c}, {c, h0}, {0, h0 + c}, {-c, h0}};
    const std::vector<dda::PolygonBody> diamond{dda::makePolygon(v, 2650, false)};
    const std::vector<dda::Disc> discs{at(x1, 0, 2*R)};
    dda::Exposure e(0, 1);
    e.update(discs, diamond, {});
    // 2 x^2 - 2 (x1 + k) x + x1^2 + k^2 - R^2 = 0, k = h0 + c
    const double k = h0 + c;
    const double B = x1 + k, C = x1*x1 + k*k - R*R;
    const double xs = 0.5*(B - std::sqrt(B*B - 2*C));
    ASSERT_GT(xs, x1 - R);
    ASSERT_LT(xs, c);
    EXPECT_NEAR(e.exposedWidth()[1], xs + c, 1e-14);
    EXPECT_NEAR(e.exposedWidth()[0], x1 + R - xs, 1e-14);
    EXPECT_NEAR(e.height(0.5*xs), h0 + c - 0.5*xs, 1e-14);
    EXPECT_NEAR(e.height(2.0), std::sqrt(R*R - 0.16), 1e-14);
}

TEST(PolygonExposure, TwoPolygonsSplitAtTheirEdgesIntersection)
{
    // a 2 x 1 block and a right triangle whose hypotenuse y = x - 0.5 crosses the block's
    // top y = 1 at x = 1.5
    const std::vector<dda::PolygonBody> p{
        dda::rectanglePolygon(2, 1, 1, 0.5, 2650, true),
        dda::makePolygon({{0.5, 0}, {2.5, 0}, {2.5, 2}}, 2650, false)};
    dda::Exposure e(0, 1);
    e.update({}, p, {});
    EXPECT_NEAR(e.exposedWidth()[0], 1.5, 1e-14);
    EXPECT_NEAR(e.exposedWidth()[1], 1.0, 1e-14);
    EXPECT_NEAR(e.height(2.0), 1.5, 1e-14);
    // the mask: without the triangle the block owns all of its width
    e.update({}, p, {1, 0});
    EXPECT_NEAR(e.exposedWidth()[0], 2.0, 1e-15);
    EXPECT_EQ(e.exposedWidth()[1], 0.0);
}

TEST(PolygonExposure, ManySidedPolygonApproachesTheDiscAsOneOverNSquared)
{
    // a grain of radius r at (0, r/2) among two touching discs of radius r at -+r (their
    // arcs cross at s = -+s*), as a disc and as regular N-gons inscribed in it: the N-gon's
    // top lies below the arc by at most the sagitta delta = r (1 - cos(pi/N)) along the radius,
    // delta/cos(phi) along n (phi: the radius' angle to n), which moves each crossing by at
    // most that over m = |H_3' - H_1'|, the difference of the arcs' slopes there
    const double r = 1e-4, yc = 0.5*r;
    const std::vector<dda::Disc> bed{at(-r, 0, 2*r), at(r, 0, 2*r)};
    std::vector<dda::Disc> withDisc(bed);
    withDisc.push_back(at(0, yc, 2*r));
    dda::Exposure e(0, 1);
    e.update(withDisc);
    const double discWidth = e.exposedWidth()[2];
    const double ss = 0.5*discWidth;
    // the crossing: r^2 - s^2 = ... checked against the arcs
    const double h3 = yc + std::sqrt(r*r - ss*ss), h1 = std::sqrt(r*r - (ss - r)*(ss - r));
    ASSERT_NEAR(h3, h1, 1e-15);
    const double m = std::abs(-ss/std::sqrt(r*r - ss*ss)
                              + (ss - r)/std::sqrt(r*r - (ss - r)*(ss - r)));
    const double cosPhi = std::sqrt(r*r - ss*ss)/r;
    for (int n : {32, 64, 128})
    {
        const std::vector<dda::PolygonBody> g{dda::regularPolygon(n, r, 0, yc, 2650, false)};
        e.update(bed, g, {});
        const double delta = r*(1 - std::cos(M_PI/n));
        const double err = std::abs(e.exposedWidth()[2] - discWidth);
        EXPECT_LE(e.exposedWidth()[2], discWidth + 1e-15) << n;   // inscribed: never wider
        EXPECT_LT(err, 2*delta/(cosPhi*m)*1.01) << n;
        std::printf("N = %d: exposed width %.6e m, disc %.6e m, difference %.3e (bound %.3e)\n",
                    n, e.exposedWidth()[2], discWidth, err, 2*delta/(cosPhi*m));
        EXPECT_NEAR(e.exposedWidth()[0] + e.exposedWidth()[1] + e.exposedWidth()[2], 4*r, 1e-15);
    }
}

TEST(PolygonExposure, MaskSizeAndPeriodAreChecked)
{
    const std::vector<dda::PolygonBody> p{dda::rectanglePolygon(1, 1, 0, 0, 2650, false)};
    dda::Exposure e(0, 1);
    EXPECT_THROW(e.update({at(0, -2, 1)}, p, {1}), dda::Error);
    e.setPeriod(-5, 10);
    EXPECT_THROW(e.update({}, p, {}), dda::Error);
}

TEST(PolygonExposure, BedFacesLoadAPolygonByBodyIndex)
{
    // one face over the square and the right disc: shared in proportion to the span over each
    const double r = 1e-3, a = 1.5e-3;
    const std::vector<dda::Disc> discs{at(-r, 0, 2*r), at(r, 0, 2*r)};
    const std::vector<dda::PolygonBody> sq{dda::rectanglePolygon(a, a, 0, 1.2e-3, 2650, false)};
    dda::Exposure e(0, 1);
    e.update(discs, sq, {});
    std::vector<double> sums(4*3, 0.0);
    // span [0, 2 r]: a/2 over the square, 2 r - a/2 over disc 1
    dda::addBedFace(e, 0, 2*r, 1e-6, 2.0, 0, 0, sums);
    EXPECT_NEAR(sums[4*2], 1e-6*(0.5*a)/(2*r), 1e-21);
    EXPECT_NEAR(sums[4*1], 1e-6*(2*r - 0.5*a)/(2*r), 1e-21);
    EXPECT_NEAR(sums[4*2 + 1], 2.0*sums[4*2], 1e-21);
    EXPECT_EQ(sums[0], 0.0);
}

TEST(PolygonFluidForces, PolygonTakesTheLoadOfTheSphereOfItsEquivalentDiameter)
{
    dda::SceneSettings s;
    s.fluid = dda::Fluid{1000, 1e-6};
    s.contact = {1e3, 1e3, 0.5, 0.0};
    const double d = 2e-4;
    std::vector<dda::Disc> discs{at(-0.5*d, 0, d), at(0.5*d, 0, d)};
    for (dda::Disc& c : discs) c.fixed = true;
    // a square of the disc's area: side sqrt(pi) d/2
    const double side = 0.5*std::sqrt(M_PI)*d;
    dda::PolygonBody sq = dda::rectanglePolygon(side, side, 0, d, 2650, false);
    for (const dda::ParticleShape shape : {dda::ParticleShape::sphere, dda::ParticleShape::cylinder})
    {
        s.shape = shape;
        // bodies: the World's accessors; the loads with no narrow phase needed
        dda::World w(s, discs, {});
        w.polygons.push_back(sq);
        dda::computeMassProperties(w.polygons[0], shape);
        ASSERT_EQ(dda::bodyCount(w), 3u);
        EXPECT_NEAR(dda::bodyDiameter(w, 2), d, 1e-18);
        const dda::GrainFluidForces f(*s.fluid, dda::FluidForceSettings(), shape);
        dda::ExposedGrain g;
        g.disc = 2;
        g.uStar = 0.015;
        const std::vector<dda::GrainLoad> l = f.apply(w, {g}, 0.5);
        const dda::GrainLoad ref = f.load(d, g);
        EXPECT_NEAR(l[0].fx, ref.fx, 1e-12*std::abs(ref.fx));
        EXPECT_NEAR(w.polygons[0].extFx, 0.5*l[0].fx, 1e-12*std::abs(ref.fx));
        EXPECT_NEAR(w.polygons[0].extFy, 0.5*l[0].fy, 1e-12*std::abs(ref.fy));
        EXPECT_GT(l[0].fx, 0.0);
        EXPECT_GT(l[0].fy, 0.0);
        EXPECT_EQ(w.discs[0].extFx, 0.0);
        g.disc = 3;
        EXPECT_THROW(f.apply(w, {g}), dda::Error);
        dda::clearBodyLoads(w);
        EXPECT_EQ(w.polygons[0].extFx, 0.0);
    }
}

TEST(PolygonBedMembership, DiscTouchingAPolygonIsInTheBedAndPolygonPairsAreSkipped)
{
    // a free disc high above everything (clearance +infinity: no disc or wall below it) is a
    // grain released in flight, unless it touches a polygon, a grain of the bed. Contacts with
    // a polygon are keyed by the polygon (i = polygon index): a polygon-wall or polygon-polygon
    // contact says nothing about disc i, even where that index exists.
    dda::SceneSettings s;
    s.contact = {1e3, 1e3, 0.5, 0.0};
    const double d = 1e-3;
    dda::World w(s, {at(0, 10*d, d), at(0.1, 10*d, d)}, {});
    for (dda::Disc& c : w.discs) c.fixed = false;
    auto contact = [](int i, dda::ContactKind kind, int k, bool wall)
    {
        dda::Contact c;
        c.i = i; c.kind = kind; c.k = k; c.wall = wall; c.gN = -1e-9;
        return c;
    };
    dda::BedMembership m(0, 1, dda::FlightSettings{});
    m.initialise(w);
    EXPECT_TRUE(m.inFlight(0));
    EXPECT_TRUE(m.inFlight(1));
    // polygon 0 touches disc 1; polygon 1 touches a wall and polygon 0 (indices 0 and 1 are
    // discs too: they must not count for discs 0 and 1)
    w.contacts.contacts = std::vector<dda::Contact>{
        contact(0, dda::ContactKind::polygonDisc, 1, false),
        contact(1, dda::ContactKind::polygonWall, 0, true),
        contact(0, dda::ContactKind::polygonPolygon, 1, false)};
    m.initialise(w);
    EXPECT_TRUE(m.inFlight(0));
    EXPECT_FALSE(m.inFlight(1));
    // in flight, it lands on touching the polygon
    m.setState(1, true, 0.0);
    m.update(w, 1e-3);
    EXPECT_FALSE(m.inFlight(1));
    EXPECT_TRUE(m.inFlight(0));
}
