#pragma once
// Broad phase of the polygon contacts: the polygon-polygon and polygon-disc pairs the
// narrow phase (PolygonCollision.hpp) is asked about.
//
// A pair is a candidate when the bounding circles of its two bodies (a polygon's
// boundingRadius about its centroid, a disc's radius), each grown by margin/2, overlap:
//     |x_k - x_i| <= R_i + R_k + margin,
// and not both bodies are fixed (such a pair carries no force). Disc-disc pairs are the disc
// broad phase's (BroadPhase.hpp), polygon-wall pairs are few and checked per polygon
// (PolygonScene.cpp).
//
// cellGrid: every body goes into the square cell of side 2 R_max + margin (R_max the largest
// bounding radius of the polygons and discs) that holds its centre; a pair that can be a
// candidate has its two centres in the same or in neighbouring cells, so each polygon checks
// the bodies of its 3x3 cells only: O(N) per call for bodies of similar size. The cells are
// hashed into 2N..4N buckets (counting sort, the buffers kept from call to call), so that a
// body far from the others costs nothing; a bucket's bodies are checked against the cell asked
// for, so two cells that share a bucket give no pair twice. This is BroadPhase.cpp's scheme on
// bounding circles; that class takes a World's discs only, hence a class of its own here.
//
// Both functions give the same candidates, sorted by (i, kind, k): all pairs of polygon i,
// polygon-polygon (k > i) before polygon-disc, as PolygonContact's key sorts.

#include "dda/Disc.hpp"
#include "dda/polygons/PolygonScene.hpp"

#include <cstdint>
#include <vector>

namespace dda {

struct PolygonCandidate
{
    int i = 0;                                                  //!< polygon index
    PolygonContactKind kind = PolygonContactKind::polygonPolygon;  //!< polygonPolygon or polygonDisc
    int k = 0;                                                  //!< polygon (> i) or disc index
    bool operator==(const PolygonCandidate& o) const { return i == o.i && kind == o.kind && k == o.k; }
};

class PolygonBroadPhase
{
public:
    //! Candidates of the polygons and discs at their current positions, margin [m] as above;
    //! out is overwritten.
    void findPairs(const std::vector<PolygonBody>& polygons, const std::vector<Disc>& discs,
                   double margin, std::vector<PolygonCandidate>& out);

private:
    struct Cell { std::int64_t x, y; };
    std::vector<Cell>          cellOfBody_;
    std::vector<std::uint32_t> bucketStart_;
    std::vector<std::uint32_t> sortedBodies_;
    std::vector<std::uint32_t> bucketOfBody_;
    std::vector<PolygonCandidate> local_;
};

//! Reference: the same candidates by checking every pair (tests).
void allPolygonPairs(const std::vector<PolygonBody>& polygons, const std::vector<Disc>& discs,
                     double margin, std::vector<PolygonCandidate>& out);

} // namespace dda
