#pragma once
// Broad phase: candidate pairs for the narrow phase.
//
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

#include "dda/World.hpp"

#include <cstdint>
#include <vector>

namespace dda {

struct CandidatePair
{
    int  i = 0;         //!< disc index
    int  k = 0;         //!< disc index (> i), or wall index
    bool wall = false;  //!< k is a wall
};

class BroadPhase
{
public:
    //! Candidate pairs of the world's current state, sorted by key; out is overwritten.
    void findPairs(const World& world, std::vector<CandidatePair>& out);

    //! The same with the disc centres taken from x, y [m] (one entry per disc) instead of
    //! world.discs: the explicit integrator's state inside a step.
    void findPairs(const World& world, const std::vector<double>& x, const std::vector<double>& y,
                   std::vector<CandidatePair>& out);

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
};

//! Reference: the same candidates by checking all pairs (tests, small scenes).
void allPairs(const World& world, std::vector<CandidatePair>& out);

//! Half the margin of the boxes, h = broadPhaseMargin d_max / 2 [m]: the pairs found stay
//! complete while no disc has moved farther than this.
double broadPhaseInflation(const World& world);

} // namespace dda
