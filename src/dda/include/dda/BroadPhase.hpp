#pragma once
// Broad phase: candidate pairs for the narrow phase, of every kind (Contact.hpp).
//
// Discs:
// A pair is a candidate when the bounding boxes of its two bodies, each inflated by
// h = margin d_max / 2, overlap. Pairs of two fixed discs are never candidates (they carry no
// force). Walls are candidates of a disc when its inflated box meets the wall's box.
// cellGrid sorts the discs into square cells of side (1 + margin) d_max (counting sort, no
// allocation once the buffers have grown) and checks the 3x3 neighbouring cells: O(N) per
// step. The cells are a dense row-major grid over the discs' bounding box when it has at most
// 4N cells, else hashed into 2N..4N buckets (a disc flying far away costs nothing).
// allPairs checks every pair (for a handful of discs). Both give the same pairs, sorted by
// Contact key (i, wall, k), k > i for disc pairs.
//
// In a periodic scene (World.hpp, Period) the columns of cells tile the period and wrap
// around its ends, and boxes overlap through the nearest image of the pair: a pair across the
// seam is a candidate like any other. The period must exceed twice the reach d_max + 2h
// (throws dda::Error otherwise).
//
// The explicit integrator keeps the pairs as a Verlet list: since the boxes are inflated by h,
// the pairs found at some state still contain every touching pair as long as no disc has moved
// more than h from where it was then (two discs close in by at most 2h = the margin).
//
// Pairs with a polygon, on bounding radii (a polygon's boundingRadius about its centroid, a
// disc's radius): a candidate when the two circles, each grown by m/2, overlap,
//     |x_k - x_i| <= R_i + R_k + m,   m = broadPhaseMargin max(d_max, 2 R_max),
// and not both bodies are fixed; a wall is a candidate of a free polygon whose grown circle
// reaches it. cellGrid puts every body (polygons and discs) into the square cell of side
// 2 R_max + m that holds its centre, hashed into 2N..4N buckets (the same counting sort and hash
// as the discs' grid), and checks each polygon's 3x3 cells: O(N). They follow the disc pairs,
// sorted by (polygon i, kind, k): polygon-polygon (k > i), polygon-disc, polygon-wall.

#include "dda/Contact.hpp"
#include "dda/World.hpp"

#include <cstdint>
#include <vector>

namespace dda {

struct CandidatePair
{
    int  i = 0;         //!< disc index, or polygon index for the polygon kinds
    int  k = 0;         //!< disc or polygon index (> i for one shape), or wall index
    bool wall = false;  //!< k is a wall
    ContactKind kind = ContactKind::discDisc;
    bool operator==(const CandidatePair& o) const
    {
        return i == o.i && k == o.k && wall == o.wall && kind == o.kind;
    }
};

class BroadPhase
{
public:
    //! Candidate pairs of the world's current state, every kind, sorted by key; out is
    //! overwritten.
    void findPairs(const World& world, std::vector<CandidatePair>& out);

    //! The disc kinds only (disc-disc, disc-wall); out is overwritten.
    void findDiscPairs(const World& world, std::vector<CandidatePair>& out);

    //! The disc kinds with the disc centres taken from x, y [m] (one entry per disc) instead
    //! of world.discs: the explicit integrator's state inside a step.
    void findPairs(const World& world, const std::vector<double>& x, const std::vector<double>& y,
                   std::vector<CandidatePair>& out);

    //! The polygon kinds, appended to out.
    void appendPolygonPairs(const World& world, std::vector<CandidatePair>& out);

    //! The polygon-polygon and polygon-disc candidates of the cell grid, margin m [m] as
    //! above; out is overwritten.
    void polygonGridPairs(const std::vector<PolygonBody>& polygons, const std::vector<Disc>& discs,
                          double margin, std::vector<CandidatePair>& out);

private:
    template<class Centres>
    void findPairsAt(const World& world, const Centres& centres, std::vector<CandidatePair>& out);
    template<class Centres, class X>
    void gridDiscPairs(const World& world, const Centres& centres, const X& xs,
                       std::vector<CandidatePair>& out);

    // cell grid buffers, reused from step to step
    std::vector<std::uint32_t> cellOfDisc_;
    std::vector<std::uint32_t> cellStart_;
    std::vector<std::uint32_t> sortedDiscs_;
    std::vector<int>           neighbours_;
    //! the disc queries on threads 1 .. T-1: their pairs and neighbour scratch
    std::vector<std::vector<CandidatePair>> threadPairs_;
    std::vector<std::vector<int>>           threadNeighbours_;

    // bounding-circle grid buffers
    struct Cell { std::int64_t x, y; };
    std::vector<Cell>          cellOfBody_;
    std::vector<std::uint32_t> bucketOfBody_;
    std::vector<std::uint32_t> bucketStart_;
    std::vector<std::uint32_t> sortedBodies_;
    std::vector<CandidatePair> local_, polygonPairs_;
};

//! Reference: the same disc candidates by checking all pairs (tests, small scenes).
void allPairs(const World& world, std::vector<CandidatePair>& out);

//! Reference: polygonGridPairs's candidates by checking every pair (tests, small scenes).
void allPolygonPairs(const std::vector<PolygonBody>& polygons, const std::vector<Disc>& discs,
                     double margin, std::vector<CandidatePair>& out);

//! The margin m [m] of the bounding circles (above).
double polygonBroadPhaseMargin(const World& world);

//! Half the margin of the boxes, h = broadPhaseMargin d_max / 2 [m]: the pairs found stay
//! complete while no disc has moved farther than this.
double broadPhaseInflation(const World& world);

} // namespace dda
