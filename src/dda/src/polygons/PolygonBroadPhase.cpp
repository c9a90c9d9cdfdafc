// Broad phase of the polygon contacts (PolygonBroadPhase.hpp).
#include "dda/polygons/PolygonBroadPhase.hpp"

#include <algorithm>
#include <cmath>

namespace dda {

namespace {

//! Centre and bounding radius of body b: polygons 0 .. np-1, then discs.
struct Bodies
{
    const std::vector<PolygonBody>& polygons;
    const std::vector<Disc>& discs;
    std::size_t size() const { return polygons.size() + discs.size(); }
    bool isPolygon(std::size_t b) const { return b < polygons.size(); }
    double x(std::size_t b) const { return isPolygon(b) ? polygons[b].x : discs[b - polygons.size()].x; }
    double y(std::size_t b) const { return isPolygon(b) ? polygons[b].y : discs[b - polygons.size()].y; }
    double r(std::size_t b) const
    {
        return isPolygon(b) ? polygons[b].boundingRadius : discs[b - polygons.size()].radius();
    }
    bool fixed(std::size_t b) const
    {
        return isPolygon(b) ? polygons[b].fixed : discs[b - polygons.size()].fixed;
    }
};

//! The test of updatePolygonContacts (PolygonScene.cpp), written the same way so that both
//! broad phases and the former all-pairs loop agree to the last bit.
bool reaches(const Bodies& s, std::size_t a, std::size_t b, double margin)
{
    if (s.fixed(a) && s.fixed(b)) return false;
    const double reach = s.r(a) + s.r(b) + margin;
    const double dx = s.x(b) - s.x(a), dy = s.y(b) - s.y(a);
    return !(dx*dx + dy*dy > reach*reach);
}

PolygonCandidate candidate(const Bodies& s, std::size_t a, std::size_t b)
{
    PolygonCandidate c;
    c.i = int(a);
    if (s.isPolygon(b)) { c.kind = PolygonContactKind::polygonPolygon; c.k = int(b); }
    else { c.kind = PolygonContactKind::polygonDisc; c.k = int(b - s.polygons.size()); }
    return c;
}

bool byKey(const PolygonCandidate& p, const PolygonCandidate& q)
{
    if (p.i != q.i) return p.i < q.i;
    if (p.kind != q.kind) return p.kind < q.kind;
    return p.k < q.k;
}

// Cell coordinate, clamped so that far-away bodies cannot overflow (as BroadPhase.cpp).
std::int64_t cellCoord(double x, double invCell)
{
    const double c = std::floor(x*invCell);
    return std::int64_t(std::max(-1.0e15, std::min(1.0e15, c)));
}

std::uint32_t cellHash(std::int64_t cx, std::int64_t cy, std::uint32_t mask)
{
    const std::uint64_t h = std::uint64_t(cx)*0x9E3779B97F4A7C15ull
                          ^ std::uint64_t(cy)*0xC2B2AE3D27D4EB4Full;
    return std::uint32_t((h ^ (h >> 29)) & mask);
}

} // namespace

void allPolygonPairs(const std::vector<PolygonBody>& polygons, const std::vector<Disc>& discs,
                     double margin, std::vector<PolygonCandidate>& out)
{
    out.clear();
    const Bodies s{polygons, discs};
    for (std::size_t a = 0; a < polygons.size(); ++a)
        for (std::size_t b = a + 1; b < s.size(); ++b)
            if (reaches(s, a, b, margin)) out.push_back(candidate(s, a, b));
}

void PolygonBroadPhase::findPairs(const std::vector<PolygonBody>& polygons,
                                  const std::vector<Disc>& discs, double margin,
                                  std::vector<PolygonCandidate>& out)
{
    out.clear();
    const Bodies s{polygons, discs};
    const std::size_t n = s.size();
    if (polygons.empty()) return;
    double rMax = 0.0;
    for (std::size_t b = 0; b < n; ++b) rMax = std::max(rMax, s.r(b));
    // Two bodies that reach each other have centres at most 2 rMax + margin apart: in the same
    // or in neighbouring cells.
    const double cell = 2.0*rMax + margin;
    const double invCell = cell > 0.0 ? 1.0/cell : 1.0;

    std::uint32_t tableSize = 1;
    while (tableSize < 2*n) tableSize <<= 1;
    const std::uint32_t mask = tableSize - 1;

    // counting sort of the bodies by bucket
    cellOfBody_.resize(n);
    bucketOfBody_.resize(n);
    bucketStart_.assign(std::size_t(tableSize) + 1, 0);
    sortedBodies_.resize(n);
    for (std::size_t b = 0; b < n; ++b)
    {
        cellOfBody_[b] = {cellCoord(s.x(b), invCell), cellCoord(s.y(b), invCell)};
        bucketOfBody_[b] = cellHash(cellOfBody_[b].x, cellOfBody_[b].y, mask);
        ++bucketStart_[bucketOfBody_[b] + 1];
    }
    for (std::uint32_t c = 0; c < tableSize; ++c) bucketStart_[c + 1] += bucketStart_[c];
    {
        // fill with the start of the next bucket as running cursor, then shift back
        std::vector<std::uint32_t>& cursor = bucketStart_;
        for (std::size_t b = 0; b < n; ++b) sortedBodies_[cursor[bucketOfBody_[b]]++] = std::uint32_t(b);
        for (std::uint32_t c = tableSize; c > 0; --c) cursor[c] = cursor[c - 1];
        cursor[0] = 0;
    }

    for (std::size_t a = 0; a < polygons.size(); ++a)
    {
        const Cell ca = cellOfBody_[a];
        local_.clear();
        for (std::int64_t dy = -1; dy <= 1; ++dy)
        for (std::int64_t dx = -1; dx <= 1; ++dx)
        {
            const Cell c{ca.x + dx, ca.y + dy};
            const std::uint32_t bucket = cellHash(c.x, c.y, mask);
            for (std::uint32_t j = bucketStart_[bucket]; j < bucketStart_[bucket + 1]; ++j)
            {
                const std::size_t b = sortedBodies_[j];
                if (b <= a) continue;   // polygon pairs once; discs come after all polygons
                // the bucket may hold other cells too: only this cell's bodies
                if (cellOfBody_[b].x != c.x || cellOfBody_[b].y != c.y) continue;
                if (reaches(s, a, b, margin)) local_.push_back(candidate(s, a, b));
            }
        }
        std::sort(local_.begin(), local_.end(), byKey);
        out.insert(out.end(), local_.begin(), local_.end());
    }
}

} // namespace dda
