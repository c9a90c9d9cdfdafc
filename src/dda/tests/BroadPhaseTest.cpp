// The cell grid finds exactly the candidate pairs that checking all pairs finds.
#include "TestScenes.hpp"
#include "dda/BroadPhase.hpp"
#include "dda/NarrowPhase.hpp"

#include <gtest/gtest.h>

#include <random>

using namespace ddaTest;

namespace {

dda::World randomScene(unsigned seed, int n, double boxSize, bool farDisc = true)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> pos(0.0, boxSize), dia(0.3, 1.5), coin(0.0, 1.0);
    std::vector<dda::Disc> discs;
    for (int a = 0; a < n; ++a)
    {
        dda::Disc c = disc(pos(rng), pos(rng), dia(rng), 2650);
        c.fixed = coin(rng) < 0.2;
        discs.push_back(c);
    }
    // one far-away disc: the grid falls back to hashed cells (its bounding box would be huge)
    if (farDisc) discs.push_back(disc(1e9, -3e8, 1.0, 2650));
    return dda::World(frictionless(1e6), discs,
                      {wall(0, 0, boxSize, 0), wall(0, 0, 0.3*boxSize, boxSize), wall(2, 2, 2.5, 2.5)});
}

bool samePairs(const std::vector<dda::CandidatePair>& a, const std::vector<dda::CandidatePair>& b)
{
    if (a.size() != b.size()) return false;
    for (std::size_t p = 0; p < a.size(); ++p)
        if (a[p].i != b[p].i || a[p].k != b[p].k || a[p].wall != b[p].wall) return false;
    return true;
}

} // namespace

TEST(BroadPhase, CellGridFindsExactlyTheBruteForcePairs)
{
    for (unsigned seed : {1u, 2u, 3u, 4u, 5u})
    for (bool farDisc : {false, true})            // dense grid, hashed grid
        for (double box : {8.0, 20.0, 60.0})   // much overlap to sparse
        {
            dda::World world = randomScene(seed, 400, box, farDisc);
            ASSERT_EQ(world.models.broadPhase, dda::BroadPhaseKind::cellGrid);
            std::vector<dda::CandidatePair> grid, brute;
            dda::BroadPhase bp;
            bp.findPairs(world, grid);
            dda::allPairs(world, brute);
            EXPECT_TRUE(samePairs(grid, brute)) << "seed " << seed << " box " << box << " far " << farDisc
                << ": grid " << grid.size() << " pairs, brute force " << brute.size();
            EXPECT_FALSE(brute.empty());
        }
}

TEST(BroadPhase, EveryOverlappingPairIsACandidate)
{
    dda::World world = randomScene(7, 400, 10.0);
    std::vector<dda::CandidatePair> grid;
    dda::BroadPhase bp;
    bp.findPairs(world, grid);
    std::size_t overlapping = 0, found = 0;
    for (int i = 0; i < int(world.discs.size()); ++i)
        for (int k = i + 1; k < int(world.discs.size()); ++k)
        {
            if (world.discs[i].fixed && world.discs[k].fixed) continue;
            if (dda::discDiscGeometry(world.discs[i], world.discs[k]).gN >= 0.0) continue;
            ++overlapping;
            for (const auto& p : grid) if (!p.wall && p.i == i && p.k == k) { ++found; break; }
        }
    EXPECT_GT(overlapping, 100u);
    EXPECT_EQ(found, overlapping);
}

TEST(BroadPhase, FewDiscsUseAllPairsAndFixedPairsAreSkipped)
{
    dda::Disc a = disc(0, 0, 1, 2650), b = disc(0.5, 0, 1, 2650);
    a.fixed = b.fixed = true;
    dda::World world(frictionless(1e6), {a, b, disc(0, 0.5, 1, 2650)});
    EXPECT_EQ(world.models.broadPhase, dda::BroadPhaseKind::allPairs);
    EXPECT_FALSE(world.models.walls);
    std::vector<dda::CandidatePair> pairs;
    dda::BroadPhase bp;
    bp.findPairs(world, pairs);
    ASSERT_EQ(pairs.size(), 2u);   // (0,2), (1,2); not the fixed pair (0,1)
    EXPECT_EQ(pairs[0].i, 0); EXPECT_EQ(pairs[0].k, 2);
    EXPECT_EQ(pairs[1].i, 1); EXPECT_EQ(pairs[1].k, 2);
}

TEST(NarrowPhase, DiscDiscGapNegativeWhenOverlapping)
{
    const auto g = dda::discDiscGeometry(disc(0, 0, 1.0, 1), disc(0.6, 0.8, 1.2, 1));
    EXPECT_NEAR(g.gN, 1.0 - 1.1, 1e-15);
    EXPECT_NEAR(g.nx, 0.6, 1e-15);
    EXPECT_NEAR(g.ny, 0.8, 1e-15);
    EXPECT_NEAR(g.li + g.lk, 1.0, 1e-15);   // lever arms meet at the contact point
}

TEST(NarrowPhase, DiscWallGapUsesClosestPointOfSegment)
{
    const dda::Wall w = wall(0, 0, 1, 0);
    auto g = dda::discWallGeometry(disc(0.5, 0.3, 1.0, 1), w);     // over the segment
    EXPECT_NEAR(g.gN, 0.3 - 0.5, 1e-15);
    EXPECT_NEAR(g.ny, -1.0, 1e-15);
    g = dda::discWallGeometry(disc(1.3, 0.4, 1.0, 1), w);          // beyond the end point
    EXPECT_NEAR(g.gN, 0.5 - 0.5, 1e-15);
    EXPECT_NEAR(g.nx, -0.6, 1e-15);
    g = dda::discWallGeometry(disc(0.5, -0.2, 1.0, 1), w);         // two-sided: from below
    EXPECT_NEAR(g.gN, 0.2 - 0.5, 1e-15);
    EXPECT_NEAR(g.ny, 1.0, 1e-15);
}
