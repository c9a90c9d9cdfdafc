// The envelope of a scene split into strips along s (Exposure::piece, Exposure::assemble):
// each strip's envelope from its own discs plus those whose centre is within d_max of it,
// clipped to the strip, the pieces joined, against the whole scene's envelope to the bit.
#include "dda/Error.hpp"
#include "dda/Exposure.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace {

dda::Disc at(double x, double y, double d)
{
    dda::Disc c;
    c.x = x; c.y = y; c.d = d;
    return c;
}

// 6 jittered layers of mixed sizes over [0, 40): most discs buried
std::vector<dda::Disc> heap()
{
    std::vector<dda::Disc> discs;
    unsigned seed = 4242;
    auto uniform = [&seed]() { seed = seed*1103515245u + 12345u; return (seed >> 8)*(1.0/16777216.0); };
    for (int layer = 0; layer < 6; ++layer)
    {
        double x = 0.7;
        while (x < 39.3)
        {
            const double d = 0.6 + 0.8*uniform();
            discs.push_back(at(x, 0.8*layer + 0.3*uniform(), d));
            x += (0.5 + 0.5*uniform())*d;
        }
    }
    return discs;
}

// Distance along s from x to [lo, hi), through the period L when L > 0
double gap(double x, double lo, double hi, double L)
{
    auto g = [&](double y) { return y < lo ? lo - y : (y >= hi ? y - hi : 0.0); };
    return L > 0 ? std::min(g(x), std::min(g(x - L), g(x + L))) : g(x);
}

// The envelope of discs assembled from the strips [cuts[p], cuts[p + 1]] (increasing; the
// outer ends the scene's or the period's), each from the discs within d_max of it
dda::Exposure assembled(const std::vector<dda::Disc>& discs, const std::vector<double>& cuts,
                        double L, std::vector<char> inBed = std::vector<char>(),
                        bool withCircles = false)
{
    std::vector<dda::EnvelopeCircle> circles;
    double dMax = 0.0;
    for (const dda::Disc& c : discs) dMax = std::max(dMax, c.d);
    std::vector<dda::EnvelopeSegment> pieces;
    for (std::size_t p = 0; p + 1 < cuts.size(); ++p)
    {
        std::vector<dda::Disc> held;
        std::vector<int> ids;
        std::vector<char> mask;
        for (std::size_t i = 0; i < discs.size(); ++i)
        {
            if (gap(discs[i].x, cuts[p], cuts[p + 1], L) > dMax) continue;
            held.push_back(discs[i]);
            ids.push_back(int(i));
            if (!inBed.empty()) mask.push_back(inBed[i]);
        }
        dda::Exposure e(0.0, 1.0);
        if (L > 0) e.setPeriod(0.0, L);
        e.update(held, mask);
        const std::vector<dda::EnvelopeSegment> mine = e.piece(cuts[p], cuts[p + 1], ids);
        pieces.insert(pieces.begin(), mine.begin(), mine.end());   // any order
        for (const dda::EnvelopeSegment& seg : mine)
        {
            if (seg.disc < 0) continue;
            const std::size_t a = std::size_t
            (
                std::lower_bound(ids.begin(), ids.end(), seg.disc) - ids.begin()
            );
            circles.push_back(e.circle(int(a), seg.disc));
        }
    }
    dda::Exposure whole(0.0, 1.0);
    if (L > 0) whole.setPeriod(0.0, L);
    if (withCircles)
        whole.assemble(pieces, discs.size(), circles);
    else
        whole.assemble(pieces, discs.size());
    return whole;
}

void expectSame(const dda::Exposure& a, const dda::Exposure& b)
{
    ASSERT_EQ(a.segments().size(), b.segments().size());
    for (std::size_t k = 0; k < a.segments().size(); ++k)
    {
        EXPECT_EQ(a.segments()[k].s0, b.segments()[k].s0) << "segment " << k;
        EXPECT_EQ(a.segments()[k].s1, b.segments()[k].s1) << "segment " << k;
        EXPECT_EQ(a.segments()[k].disc, b.segments()[k].disc) << "segment " << k;
    }
    ASSERT_EQ(a.exposedWidth().size(), b.exposedWidth().size());
    for (std::size_t i = 0; i < a.exposedWidth().size(); ++i)
    {
        EXPECT_EQ(a.exposedWidth()[i], b.exposedWidth()[i]) << "disc " << i;
    }
    EXPECT_EQ(a.nExposed(), b.nExposed());
}

} // namespace

TEST(ExposurePieces, ThreeStripsWithTheirNeighboursGiveTheWholeEnvelopeToTheBit)
{
    const std::vector<dda::Disc> discs = heap();
    dda::Exposure whole(0.0, 1.0);
    whole.update(discs);
    const double inf = std::numeric_limits<double>::infinity();
    // edges at disc centres and between them: a disc straddling each edge
    const dda::Exposure joined = assembled(discs, {-inf, discs[7].x, 23.456, inf}, 0.0);
    expectSame(whole, joined);
    EXPECT_GT(whole.nExposed(), 20);
    // an owner that spans an edge is one segment, as in the whole envelope
    int across = 0;
    for (const dda::EnvelopeSegment& seg : joined.segments())
        across += (seg.s0 < 23.456 && seg.s1 > 23.456) ? 1 : 0;
    EXPECT_EQ(across, 1);
}

TEST(ExposurePieces, PeriodicStripsAndABedMaskGiveTheWholeEnvelopeToTheBit)
{
    const std::vector<dda::Disc> discs = heap();
    const double L = 40.0;
    std::vector<char> inBed(discs.size(), 1);
    for (std::size_t i = 0; i < discs.size(); i += 5) inBed[i] = 0;   // grains in flight
    dda::Exposure whole(0.0, 1.0);
    whole.setPeriod(0.0, L);
    whole.update(discs, inBed);
    // the outer strips end at the period's ends, neighbours through the seam
    expectSame(whole, assembled(discs, {0.0, 13.3, 27.0, L}, L, inBed));
    expectSame(whole, assembled(discs, {0.0, 20.0, L}, L, inBed));
}

TEST(ExposurePieces, AnAssembledEnvelopeRefusesHeightAndOverlaps)
{
    dda::Exposure e(0.0, 1.0);
    e.assemble({{1.0, 2.0, 0}, {0.0, 1.0, 0}, {2.0, 3.0, -1}}, 1);
    ASSERT_EQ(e.segments().size(), 2u);
    EXPECT_EQ(e.segments()[0].s0, 0.0);
    EXPECT_EQ(e.segments()[0].s1, 2.0);
    EXPECT_EQ(e.exposedWidth()[0], 2.0);
    EXPECT_THROW(e.height(0.5), dda::Error);
    EXPECT_THROW(e.assemble({{0.0, 2.0, 0}, {1.0, 3.0, 0}}, 1), dda::Error);
    EXPECT_THROW(e.assemble({{0.0, 1.0, 3}}, 1), dda::Error);
    // an update() frames it again
    e.update({at(0.0, 0.0, 1.0)});
    EXPECT_DOUBLE_EQ(e.height(0.0), 0.5);
}

// H(s) at n points over [lo, hi] of two envelopes, to the bit; the number finite in a
int expectSameHeights(const dda::Exposure& a, const dda::Exposure& b, double lo, double hi,
                      int n)
{
    int finite = 0;
    for (int k = 0; k <= n; ++k)
    {
        const double s = lo + (hi - lo)*k/n;
        const double ha = a.height(s), hb = b.height(s);
        finite += std::isfinite(ha) ? 1 : 0;
        if (std::isfinite(ha) || std::isfinite(hb)) EXPECT_EQ(ha, hb) << "s = " << s;
        else EXPECT_EQ(std::isinf(ha), std::isinf(hb)) << "s = " << s;
    }
    return finite;
}

TEST(ExposurePieces, StripsWithTheOwnersCirclesGiveTheWholeHeightToTheBit)
{
    const std::vector<dda::Disc> discs = heap();
    const double inf = std::numeric_limits<double>::infinity();
    dda::Exposure whole(0.0, 1.0);
    whole.update(discs);
    const dda::Exposure joined =
        assembled(discs, {-inf, discs[7].x, 23.456, inf}, 0.0, {}, true);
    expectSame(whole, joined);
    // beyond both ends too (-infinity there)
    EXPECT_GT(expectSameHeights(whole, joined, -1.0, 41.0, 4201), 3900);

    // periodic, with grains in flight left out (the seam's images included)
    const double L = 40.0;
    std::vector<char> inBed(discs.size(), 1);
    for (std::size_t i = 0; i < discs.size(); i += 5) inBed[i] = 0;
    dda::Exposure ring(0.0, 1.0);
    ring.setPeriod(0.0, L);
    ring.update(discs, inBed);
    const dda::Exposure ringJoined = assembled(discs, {0.0, 13.3, 27.0, L}, L, inBed, true);
    expectSame(ring, ringJoined);
    EXPECT_GT(expectSameHeights(ring, ringJoined, -2.0, 42.0, 4401), 4000);   // 4356: gaps

    // an owner without its circle, or two different circles of one disc, are refused
    dda::Exposure e(0.0, 1.0);
    EXPECT_THROW(e.assemble({{0.0, 1.0, 0}, {1.0, 2.0, 1}}, 2, {{0, 0.5, 0.0, 0.5}}),
                 dda::Error);
    EXPECT_THROW(e.assemble({{0.0, 1.0, 0}}, 1, {{0, 0.5, 0.0, 0.5}, {0, 0.5, 0.1, 0.5}}),
                 dda::Error);
    e.assemble({{0.0, 1.0, 0}, {1.0, 2.0, -1}}, 1, {{0, 0.5, 0.0, 0.5}, {0, 0.5, 0.0, 0.5}});
    EXPECT_EQ(e.height(0.5), 0.5);
    EXPECT_EQ(e.height(1.5), -std::numeric_limits<double>::infinity());
    EXPECT_THROW(e.circle(0, 0), dda::Error);
}
