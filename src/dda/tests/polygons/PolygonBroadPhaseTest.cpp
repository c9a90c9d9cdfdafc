// The broad phase of the pairs with a polygon: the bounding-circle cell grid gives exactly the candidates of the all-pairs
// check, on random scenes of several hundred polygons and discs.
#include "PolygonTestScenes.hpp"
#include "dda/BroadPhase.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <random>
#include <tuple>

using namespace ddaPolyTest;

namespace {

struct RandomScene { std::vector<dda::PolygonBody> polygons; std::vector<dda::Disc> discs; };

//! nPolygons polygons (3 to 8 vertices, circumradius 0.5 to 2 mm, random orientation) and nDiscs
//! discs (diameter 0.5 to 4 mm) at random in a square of side L [m]; every seventh body fixed;
//! far is a polygon 1 km away (a hashed cell of its own).
RandomScene randomScene(int nPolygons, int nDiscs, double L, unsigned seed, bool far)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    RandomScene s;
    for (int a = 0; a < nPolygons; ++a)
    {
        const int n = 3 + int(u(rng)*6.0);
        dda::PolygonBody p = dda::regularPolygon(n, 0.0005 + 0.0015*u(rng), L*u(rng), L*u(rng), 2650,
                                                 a % 7 == 0, 2.0*pi*u(rng));
        dda::computeMassProperties(p, dda::ParticleShape::cylinder);
        s.polygons.push_back(p);
    }
    if (far)
    {
        dda::PolygonBody p = dda::regularPolygon(5, 0.001, 1000.0, -1000.0, 2650, false);
        dda::computeMassProperties(p, dda::ParticleShape::cylinder);
        s.polygons.push_back(p);
    }
    for (int d = 0; d < nDiscs; ++d)
    {
        dda::Disc c;
        c.x = L*u(rng); c.y = L*u(rng); c.d = 0.0005 + 0.0035*u(rng); c.fixed = d % 7 == 3;
        s.discs.push_back(c);
    }
    return s;
}

} // namespace

TEST(BroadPhasePolygonPairs, CellGridGivesTheCandidatesOfAllPairs)
{
    dda::BroadPhase grid;
    std::vector<dda::CandidatePair> a, b;
    long total = 0;
    // dense (about 40 % of the area covered) and sparse scenes, and one body far away
    for (const auto& [nPolygons, nDiscs, L, far] :
         {std::tuple<int, int, double, bool>{400, 300, 0.06, false},
          std::tuple<int, int, double, bool>{300, 200, 0.3, true},
          std::tuple<int, int, double, bool>{500, 0, 0.05, false},
          std::tuple<int, int, double, bool>{1, 400, 0.05, false}})
        for (unsigned seed : {1u, 2u, 3u})
            for (double margin : {0.0, 0.0004})
            {
                const RandomScene s = randomScene(nPolygons, nDiscs, L, seed, far);
                dda::allPolygonPairs(s.polygons, s.discs, margin, a);
                grid.polygonGridPairs(s.polygons, s.discs, margin, b);
                ASSERT_EQ(a.size(), b.size()) << nPolygons << " polygons, " << nDiscs << " discs, L " << L
                                              << ", seed " << seed << ", margin " << margin;
                EXPECT_TRUE(a == b);
                total += long(a.size());
            }
    std::printf("cell grid against all pairs: 24 scenes, %ld candidates, all equal\n", total);
    // the scenes do have candidates to compare
    EXPECT_GT(total, 10000);
}

TEST(BroadPhasePolygonPairs, SceneContactsAreTheSameWithEitherBroadPhase)
{
    // a settled pile would do; random overlapping bodies exercise more features: every contact
    // of the all-pairs pass, with the same gaps and points, comes out of the cell-grid pass
    const RandomScene r = randomScene(200, 100, 0.04, 7, false);
    dda::SceneSettings s = settings(1e6, 1e6, 0.5, 0.0, 0.0, -g);
    dda::World grid(s, r.discs, {wall(0, 0, 0.04, 0)}, r.polygons);
    dda::World brute(s, r.discs, {wall(0, 0, 0.04, 0)}, r.polygons);
    brute.models.broadPhase = dda::BroadPhaseKind::allPairs;
    ASSERT_EQ(grid.models.broadPhase, dda::BroadPhaseKind::cellGrid);
    dda::evaluateContacts(grid);
    dda::evaluateContacts(brute);
    ASSERT_EQ(grid.contacts.size(), brute.contacts.size());
    EXPECT_GT(grid.contacts.size(), 100u);
    for (std::size_t c = 0; c < grid.contacts.size(); ++c)
    {
        const dda::Contact& p = grid.contacts.contacts[c];
        const dda::Contact& q = brute.contacts.contacts[c];
        EXPECT_TRUE(p.sameKey(q));
        EXPECT_EQ(p.gN, q.gN);
        EXPECT_EQ(p.px, q.px);
        EXPECT_EQ(p.py, q.py);
    }
}
