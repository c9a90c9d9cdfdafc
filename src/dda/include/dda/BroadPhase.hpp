#pragma once
// Broad phase: candidate pairs for the narrow phase (issue 3, "Contact").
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

private:
    void gridDiscPairs(const World& world, std::vector<CandidatePair>& out);

    // cell grid buffers, reused from step to step
    std::vector<std::uint32_t> cellOfDisc_;
    std::vector<std::uint32_t> cellStart_;
    std::vector<std::uint32_t> sortedDiscs_;
    std::vector<int>           neighbours_;
};

//! Reference: the same candidates by checking all pairs (tests, small scenes).
void allPairs(const World& world, std::vector<CandidatePair>& out);

} // namespace dda
