// The upper envelope of a disc assembly and the bed-face mapping (Exposure.hpp), on
// configurations with exact answers.
#include "dda/Error.hpp"
#include "dda/Exposure.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace {

dda::Disc at(double x, double y, double d)
{
    dda::Disc c;
    c.x = x; c.y = y; c.d = d;
    return c;
}

double sumWidths(const dda::Exposure& e)
{
    double s = 0;
    for (double w : e.exposedWidth()) s += w;
    return s;
}

} // namespace

TEST(Exposure, RowOfTouchingEqualDiscsEachExposedOverItsDiameter)
{
    const double d = 1e-3;
    std::vector<dda::Disc> row;
    for (int i = 0; i < 10; ++i) row.push_back(at((i + 0.5)*d, -0.5*d, d));
    dda::Exposure e(0, 1);
    e.update(row);
    ASSERT_EQ(e.nExposed(), 10);
    for (int i = 0; i < 10; ++i) EXPECT_NEAR(e.exposedWidth()[i], d, 1e-15) << i;
    ASSERT_EQ(e.segments().size(), 10u);
    for (std::size_t k = 0; k + 1 < e.segments().size(); ++k)
    {
        EXPECT_EQ(e.segments()[k].s1, e.segments()[k + 1].s0);  // contiguous
    }
}

TEST(Exposure, GrainOnTwoGrainsOwnsTheMiddleDiameter)
{
    // physics.md "Single grain on a bed": grain 3 on grains 1, 2 (touching, fixed) at 60 deg.
    // Its top h = sqrt(3) r + r is above the lower grains (h <= r) over all of its span.
    const double d = 2.0, r = 1.0;
    const std::vector<dda::Disc> discs{at(-r, 0, d), at(r, 0, d), at(0, std::sqrt(3.0)*r, d)};
    dda::Exposure e(0, 1);
    e.update(discs);
    EXPECT_NEAR(e.exposedWidth()[0], r, 1e-14);
    EXPECT_NEAR(e.exposedWidth()[1], r, 1e-14);
    EXPECT_NEAR(e.exposedWidth()[2], d, 1e-14);
    ASSERT_EQ(e.segments().size(), 3u);
    EXPECT_EQ(e.segments()[1].disc, 2);
    EXPECT_NEAR(e.segments()[1].s0, -r, 1e-14);
    EXPECT_NEAR(e.segments()[1].s1, r, 1e-14);
}

TEST(Exposure, OwnerChangesWhereTheUpperArcsCross)
{
    // A: centre (0, 0), B: centre (1.5, 0.5), both r = 1. The circles cross at
    // 10 s^2 - 15 s + 5.25 = 0; the root s = (15 - sqrt 15)/20 lies on both upper arcs.
    const std::vector<dda::Disc> discs{at(0, 0, 2), at(1.5, 0.5, 2)};
    dda::Exposure e(0, 1);
    e.update(discs);
    const double sx = (15 - std::sqrt(15.0))/20;
    EXPECT_NEAR(e.exposedWidth()[0], sx + 1, 1e-14);
    EXPECT_NEAR(e.exposedWidth()[1], 2.5 - sx, 1e-14);
    ASSERT_EQ(e.segments().size(), 2u);
    EXPECT_NEAR(e.segments()[0].s1, sx, 1e-14);
}

TEST(Exposure, BuriedDiscIsNotExposedAndGapsBelongToNoDisc)
{
    // small disc inside the big one's shadow; a third disc apart, leaving a gap
    const std::vector<dda::Disc> discs{at(0, 0, 2), at(0.2, -0.3, 0.5), at(5, 0, 2)};
    dda::Exposure e(0, 1);
    e.update(discs);
    EXPECT_EQ(e.exposedWidth()[1], 0.0);
    EXPECT_FALSE(e.exposed(1));
    EXPECT_NEAR(e.exposedWidth()[0], 2, 1e-14);
    EXPECT_NEAR(e.exposedWidth()[2], 2, 1e-14);
    ASSERT_EQ(e.segments().size(), 3u);
    EXPECT_EQ(e.segments()[1].disc, -1);
    EXPECT_NEAR(e.segments()[1].s0, 1, 1e-14);
    EXPECT_NEAR(e.segments()[1].s1, 4, 1e-14);
}

TEST(Exposure, RotatedBedNormalGivesTheSameWidths)
{
    // the grain-on-two-grains scene rotated by 30 degrees together with the bed normal
    const double r = 1.0, a = M_PI/6, c = std::cos(a), s = std::sin(a);
    auto rot = [&](double x, double y) { return at(c*x - s*y, s*x + c*y, 2*r); };
    const std::vector<dda::Disc> discs{rot(-r, 0), rot(r, 0), rot(0, std::sqrt(3.0)*r)};
    dda::Exposure e(-s, c);  // n = R (0, 1)
    e.update(discs);
    EXPECT_NEAR(e.exposedWidth()[0], r, 1e-13);
    EXPECT_NEAR(e.exposedWidth()[1], r, 1e-13);
    EXPECT_NEAR(e.exposedWidth()[2], 2*r, 1e-13);
    EXPECT_NEAR(e.tx(), c, 1e-15);
    EXPECT_NEAR(e.ty(), s, 1e-15);
}

TEST(Exposure, WidthsOfAHexPileWithGapsAddUpToItsOutline)
{
    // Hexagonal pile of 3 layers, the top layer with gaps: the widths add up to the outline
    // length minus the gaps, and every width is at most the diameter.
    const double d = 1.0;
    std::vector<dda::Disc> discs;
    for (int layer = 0; layer < 3; ++layer)
    {
        for (int i = 0; i < 8; ++i)
        {
            if (layer == 2 && i % 3 == 1) continue;
            discs.push_back(at(i*d + 0.5*d*(layer % 2), layer*std::sqrt(3.0)/2*d, d));
        }
    }
    dda::Exposure e(0, 1);
    e.update(discs);
    double gaps = 0, first = e.segments().front().s0, last = e.segments().back().s1;
    for (const auto& seg : e.segments()) if (seg.disc < 0) gaps += seg.s1 - seg.s0;
    EXPECT_NEAR(sumWidths(e) + gaps, last - first, 1e-12);
    EXPECT_NEAR(first, -0.5, 1e-14);
    EXPECT_NEAR(last, 8.0, 1e-14);  // layer 1 ends at 7.5 + 0.5
    for (double w : e.exposedWidth()) EXPECT_LE(w, d + 1e-14);
    // the bottom layer is buried except where neither upper layer covers it: none here
    for (int i = 0; i < 8; ++i) EXPECT_LT(e.exposedWidth()[i], 0.5*d) << i;
}

TEST(Exposure, ZeroBedNormalIsRejected)
{
    EXPECT_THROW(dda::Exposure(0, 0), dda::Error);
    EXPECT_THROW(dda::Exposure(NAN, 1), dda::Error);
}

TEST(BedFaceMapping, LinearShearOnAlignedFacesGivesTheValueAtTheMiddleOfTheExposedWidth)
{
    // Row of 4 discs of d = 1, faces of width 0.25 tiling [0, 4]; tau_x(s) = a + b s at the
    // face centres. Over an exposed interval of whole faces, the area-weighted mean of a linear
    // field is its value at the interval's middle: a + b (i + 0.5).
    std::vector<dda::Disc> row;
    for (int i = 0; i < 4; ++i) row.push_back(at(i + 0.5, -0.5, 1));
    dda::Exposure e(0, 1);
    e.update(row);
    const double a = -2e-3, b = 5e-4, depth = 0.1, h = 0.25;
    std::vector<double> sums(4*row.size(), 0.0);
    for (int f = 0; f < 16; ++f)
    {
        const double s0 = f*h, s1 = s0 + h, sc = 0.5*(s0 + s1);
        dda::addBedFace(e, s0, s1, h*depth, a + b*sc, 0, 7, sums);
    }
    for (int i = 0; i < 4; ++i)
    {
        EXPECT_NEAR(sums[4*i], 1.0*depth, 1e-15);
        EXPECT_NEAR(sums[4*i + 1]/sums[4*i], a + b*(i + 0.5), 1e-15);
        EXPECT_NEAR(sums[4*i + 3]/sums[4*i], 7, 1e-14);
    }
}

TEST(BedFaceMapping, StraddlingFaceIsSharedInProportionToItsSpan)
{
    // discs owning [0,1] and [1,2]; one face over [0.75, 1.5] of area 3 with tau = (1, 2, 0)
    const std::vector<dda::Disc> row{at(0.5, 0, 1), at(1.5, 0, 1)};
    dda::Exposure e(0, 1);
    e.update(row);
    std::vector<double> sums(8, 0.0);
    dda::addBedFace(e, 1.5, 0.75, 3.0, 1, 2, 0, sums);  // reversed span is accepted
    EXPECT_NEAR(sums[0], 3.0*0.25/0.75, 1e-15);
    EXPECT_NEAR(sums[4], 3.0*0.5/0.75, 1e-15);
    EXPECT_NEAR(sums[2]/sums[0], 2, 1e-15);
    // a disc narrower than a face still gets that face's shear
    const std::vector<dda::Disc> narrow{at(0, 0, 0.1)};
    dda::Exposure en(0, 1);
    en.update(narrow);
    std::vector<double> s1(4, 0.0);
    dda::addBedFace(en, -1, 1, 2.0, 3, 0, 0, s1);
    EXPECT_NEAR(s1[0], 2.0*0.1/2, 1e-15);
    EXPECT_NEAR(s1[1]/s1[0], 3, 1e-15);
    // a face over a gap gives nothing
    std::vector<double> s2(4, 0.0);
    dda::addBedFace(en, 2, 3, 1.0, 3, 0, 0, s2);
    EXPECT_EQ(s2[0], 0.0);
}

TEST(Exposure, DeepRandomHeapMatchesBruteForceSampling)
{
    // 6 jittered layers of mixed sizes (most discs buried: the pruning pass drops them);
    // widths against the owner of 400,000 sample points.
    std::vector<dda::Disc> discs;
    unsigned seed = 12345;
    auto uniform = [&seed]() { seed = seed*1103515245u + 12345u; return (seed >> 8)*(1.0/16777216.0); };
    for (int layer = 0; layer < 6; ++layer)
    {
        double x = 0.0;
        while (x < 40.0)
        {
            const double d = 0.6 + 0.8*uniform();
            discs.push_back(at(x, 0.8*layer + 0.3*uniform(), d));
            x += (0.5 + 0.5*uniform())*d;
        }
    }
    dda::Exposure e(0, 1);
    e.update(discs);

    double lo = INFINITY, hi = -INFINITY;
    for (const auto& c : discs) { lo = std::min(lo, c.x - 0.5*c.d); hi = std::max(hi, c.x + 0.5*c.d); }
    const int N = 400000;
    const double ds = (hi - lo)/N;
    std::vector<double> sampled(discs.size(), 0.0);
    for (int k = 0; k < N; ++k)
    {
        const double s = lo + (k + 0.5)*ds;
        int owner = -1;
        double best = -INFINITY;
        for (std::size_t i = 0; i < discs.size(); ++i)
        {
            const double r = 0.5*discs[i].d, q = r*r - (s - discs[i].x)*(s - discs[i].x);
            if (q > 0 && discs[i].y + std::sqrt(q) > best) { best = discs[i].y + std::sqrt(q); owner = int(i); }
        }
        if (owner >= 0) sampled[owner] += ds;
    }
    int buried = 0;
    for (std::size_t i = 0; i < discs.size(); ++i)
    {
        EXPECT_NEAR(e.exposedWidth()[i], sampled[i], 8*ds) << "disc " << i;
        buried += e.exposedWidth()[i] == 0.0 ? 1 : 0;
    }
    EXPECT_GT(buried, int(discs.size())/2);
}

TEST(Exposure, HeightIsTheEnvelopeAndMinusInfinityOverGaps)
{
    const double r = 1.0;
    const std::vector<dda::Disc> discs{at(-r, 0, 2*r), at(r, 0, 2*r), at(0, std::sqrt(3.0)*r, 2*r),
                                       at(10, 0, 2*r)};
    dda::Exposure e(0, 1);
    e.update(discs);
    EXPECT_NEAR(e.height(0.0), std::sqrt(3.0)*r + r, 1e-14);                      // grain 3's top
    EXPECT_NEAR(e.height(-1.5*r), std::sqrt(r*r - 0.25*r*r), 1e-14);              // grain 1's arc
    EXPECT_NEAR(e.height(0.5*r), std::sqrt(3.0)*r + std::sqrt(0.75)*r, 1e-14);   // grain 3's arc
    EXPECT_EQ(e.height(5.0), -INFINITY);                                          // gap
    EXPECT_EQ(e.height(-3.0), -INFINITY);                                         // beyond
}
