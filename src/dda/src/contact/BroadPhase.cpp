#include "dda/BroadPhase.hpp"

#include "dda/Error.hpp"
#include "dda/Threads.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dda {

namespace {

double inflation(const World& world) { return broadPhaseInflation(world); }

//! Disc centres: those of world.discs, or given arrays (the explicit integrator's state).
struct WorldCentres
{
    const World& world;
    double x(std::size_t a) const { return world.discs[a].x; }
    double y(std::size_t a) const { return world.discs[a].y; }
};

struct GivenCentres
{
    const std::vector<double>& xs;
    const std::vector<double>& ys;
    double x(std::size_t a) const { return xs[a]; }
    double y(std::size_t a) const { return ys[a]; }
};

// Cell coordinate, clamped so that far-away discs cannot overflow.
std::int64_t cellCoord(double x, double invCell)
{
    const double c = std::floor(x*invCell);
    return std::int64_t(std::max(-1.0e15, std::min(1.0e15, c)));
}

//! How the broad phase sees x in a scene without a period: as it is.
struct OpenX
{
    double dx(double d) const { return d; }
    std::int64_t cellX(double x, double invCell) const { return cellCoord(x, invCell); }
    std::int64_t neighbourX(std::int64_t cx) const { return cx; }
    static constexpr bool periodic = false;
};

//! ... and with a period L from x0 (World.hpp, Period): n columns of width L/n >= the cell
//! size, so that the columns tile the period; a column's neighbours wrap around the seam and
//! pair distances are to the nearest image.
struct PeriodicX
{
    double x0 = 0.0, L = 0.0, invWidth = 0.0;
    std::int64_t n = 1;
    PeriodicX(const Period& p, double cell)
    :
        x0(p.origin), L(p.length), n(std::int64_t(std::floor(p.length/cell)))
    {
        // nearest images are unique while L > 2 x the reach of a pair (<= cell)
        if (!(p.length > 2.0*cell))
            throw Error("dda::BroadPhase: the period length " + std::to_string(p.length)
                        + " m is not above twice the broad phase's reach " + std::to_string(cell)
                        + " m (d_max + its margin): a pair would meet two images of each other");
        invWidth = double(n)/L;
    }
    double dx(double d) const { return nearestImage(d, L); }
    std::int64_t cellX(double x, double) const
    {
        const double c = std::floor((x - x0)*invWidth);
        const std::int64_t m = std::int64_t(std::max(-1.0e15, std::min(1.0e15, c))) % n;
        return m < 0 ? m + n : m;
    }
    std::int64_t neighbourX(std::int64_t cx) const { return cx < 0 ? cx + n : cx >= n ? cx - n : cx; }
    static constexpr bool periodic = true;
};

template<class Centres, class X>
bool boxesOverlap(const World& world, const Centres& c, const X& xs, int a, int b, double h)
{
    // (radii: properties, never owed: DiscVector::records)
    const std::vector<Disc>& d = world.discs.records();
    const double reach = d[a].radius() + d[b].radius() + 2.0*h;
    return std::abs(xs.dx(c.x(b) - c.x(a))) < reach && std::abs(c.y(b) - c.y(a)) < reach;
}

bool boxMeetsWall(double x, double y, double radius, const Wall& w, double h)
{
    const double r = radius + h;
    return x + r > std::min(w.x0, w.x1) && x - r < std::max(w.x0, w.x1)
        && y + r > std::min(w.y0, w.y1) && y - r < std::max(w.y0, w.y1);
}

template<class Centres>
void wallPairs(const World& world, const Centres& c, int i, double h, std::vector<CandidatePair>& out)
{
    const Disc& a = world.discs.records()[i];   // (its radius and flag)
    if (a.fixed) return;
    for (int w = 0; w < int(world.walls.size()); ++w)
        if (boxMeetsWall(c.x(i), c.y(i), a.radius(), world.walls[w], h)) out.push_back({i, w, true, ContactKind::discWall});
}

template<class Centres, class X>
void allPairsAt(const World& world, const Centres& c, const X& xs, std::vector<CandidatePair>& out)
{
    out.clear();
    const double h = inflation(world);
    const int n = int(world.discs.size());
    for (int i = 0; i < n; ++i)
    {
        const std::vector<Disc>& d = world.discs.records();   // (the fixed flags)
        const Disc& a = d[i];
        for (int k = i + 1; k < n; ++k)
        {
            if (a.fixed && d[k].fixed) continue;
            if (boxesOverlap(world, c, xs, i, k, h)) out.push_back({i, k, false});
        }
        if (world.models.walls) wallPairs(world, c, i, h, out);
    }
}

std::uint32_t cellHash(std::int64_t cx, std::int64_t cy, std::uint32_t mask)
{
    const std::uint64_t h = std::uint64_t(cx)*0x9E3779B97F4A7C15ull
                          ^ std::uint64_t(cy)*0xC2B2AE3D27D4EB4Full;
    return std::uint32_t((h ^ (h >> 29)) & mask);
}

} // namespace

double broadPhaseInflation(const World& world)
{
    return 0.5*world.settings.broadPhaseMargin*world.largestDiameter;
}

void allPairs(const World& world, std::vector<CandidatePair>& out)
{
    if (world.settings.period)
        allPairsAt(world, WorldCentres{world},
                   PeriodicX(*world.settings.period, world.largestDiameter + 2.0*inflation(world)), out);
    else allPairsAt(world, WorldCentres{world}, OpenX{}, out);
}

template<class Centres>
void BroadPhase::findPairsAt(const World& world, const Centres& c, std::vector<CandidatePair>& out)
{
    const bool all = world.models.broadPhase == BroadPhaseKind::allPairs;
    if (world.settings.period)
    {
        const PeriodicX xs(*world.settings.period, world.largestDiameter + 2.0*inflation(world));
        if (all) allPairsAt(world, c, xs, out);
        else gridDiscPairs(world, c, xs, out);
    }
    else if (all) allPairsAt(world, c, OpenX{}, out);
    else gridDiscPairs(world, c, OpenX{}, out);
}

void BroadPhase::findDiscPairs(const World& world, std::vector<CandidatePair>& out)
{
    findPairsAt(world, WorldCentres{world}, out);
}

void BroadPhase::findPairs(const World& world, std::vector<CandidatePair>& out)
{
    findPairsAt(world, WorldCentres{world}, out);
    if (!world.polygons.empty()) appendPolygonPairs(world, out);
}

void BroadPhase::findPairs(const World& world, const std::vector<double>& x,
                           const std::vector<double>& y, std::vector<CandidatePair>& out)
{
    findPairsAt(world, GivenCentres{x, y}, out);
}

template<class Centres, class X>
void BroadPhase::gridDiscPairs(const World& world, const Centres& centres, const X& xs,
                               std::vector<CandidatePair>& out)
{
    out.clear();
    const std::size_t n = world.discs.size();
    if (n == 0) return;
    const double h = inflation(world);
    // A box is at most d_max + 2h = cell wide: overlapping boxes sit in neighbouring cells.
    const double cell = world.largestDiameter + 2.0*h;
    const double invCell = 1.0/cell;

    // Dense row-major grid over the discs' bounding box when it has at most 4N cells
    // (neighbouring cells are neighbours in memory); otherwise (a few discs far apart) a
    // hashed grid of 2N..4N buckets. Either way O(N) memory and work.
    // (the discs' cells, here and below, on the step's threads: each a contiguous run of
    // discs; the bounds are minima and maxima, the same for every T)
    const int threads = threadCount();
    constexpr std::int64_t below = std::numeric_limits<std::int64_t>::min();
    constexpr std::int64_t above = std::numeric_limits<std::int64_t>::max();
    struct Bounds { std::int64_t cx0 = above, cy0 = above, cx1 = below, cy1 = below; };
    std::vector<Bounds> bounds(static_cast<std::size_t>(threads), Bounds{});
    runOnThreads([&](int t, int T)
    {
        Bounds b;
        const auto share = shareOf(n, t, T);
        for (std::size_t a = share.first; a < share.second; ++a)
        {
            const std::int64_t cx = xs.cellX(centres.x(a), invCell);
            const std::int64_t cy = cellCoord(centres.y(a), invCell);
            b.cx0 = std::min(b.cx0, cx); b.cx1 = std::max(b.cx1, cx);
            b.cy0 = std::min(b.cy0, cy); b.cy1 = std::max(b.cy1, cy);
        }
        bounds[std::size_t(t)] = b;
    }, n, discsPerThread());
    std::int64_t cx0 = above, cy0 = above, cx1 = below, cy1 = below;
    for (const Bounds& b : bounds)
    {
        cx0 = std::min(cx0, b.cx0); cx1 = std::max(cx1, b.cx1);
        cy0 = std::min(cy0, b.cy0); cy1 = std::max(cy1, b.cy1);
    }
    const double denseCells = double(cx1 - cx0 + 1)*double(cy1 - cy0 + 1);
    const bool dense = denseCells <= 4.0*double(n) + 16.0;
    const std::int64_t nx = cx1 - cx0 + 1, ny = cy1 - cy0 + 1;

    std::uint32_t tableSize = 1, mask = 0;
    if (dense) tableSize = std::uint32_t(nx*ny);
    else
    {
        while (tableSize < 2*n) tableSize <<= 1;
        mask = tableSize - 1;
    }
    // cell of (cx, cy); tableSize for a dense cell outside the grid
    auto cellIndex = [&](std::int64_t cx, std::int64_t cy) -> std::uint32_t {
        if (!dense) return cellHash(cx, cy, mask);
        if (cx < cx0 || cx > cx1 || cy < cy0 || cy > cy1) return tableSize;
        return std::uint32_t((cy - cy0)*nx + (cx - cx0));
    };

    // counting sort of the discs by cell
    cellOfDisc_.resize(n);
    cellStart_.assign(std::size_t(tableSize) + 2, 0);
    sortedDiscs_.resize(n);
    runOnThreads([&](int t, int T)
    {
        const auto share = shareOf(n, t, T);
        for (std::size_t a = share.first; a < share.second; ++a)
            cellOfDisc_[a] = cellIndex(xs.cellX(centres.x(a), invCell), cellCoord(centres.y(a), invCell));
    }, n, discsPerThread());
    for (std::size_t a = 0; a < n; ++a) ++cellStart_[cellOfDisc_[a] + 1];
    for (std::uint32_t c = 0; c <= tableSize; ++c) cellStart_[c + 1] += cellStart_[c];
    {
        // fill, using the start of the next bucket as running cursor, then shift back
        std::vector<std::uint32_t>& cursor = cellStart_;
        for (std::size_t a = 0; a < n; ++a) sortedDiscs_[cursor[cellOfDisc_[a]]++] = std::uint32_t(a);
        for (std::uint32_t c = tableSize + 1; c > 0; --c) cursor[c] = cursor[c - 1];
        cursor[0] = 0;
    }
    // (bucket tableSize, "outside the dense grid", stays empty: its start equals its end)

    // The queries of the discs on T threads (Threads.hpp), each over a contiguous run of
    // discs into its own list, the lists joined in thread order: the pairs come in the order
    // of one thread's loop, for every T.
    threadPairs_.resize(threads);
    threadNeighbours_.resize(threads);
    int parts = 1;
    runOnThreads([&](int t, int T)
    {
        if (t == 0) parts = T;
        std::vector<CandidatePair>& list = t == 0 ? out : threadPairs_[t];
        std::vector<int>& neighbours = t == 0 ? neighbours_ : threadNeighbours_[t];
        list.clear();
        const auto share = shareOf(n, t, T);
        for (int i = int(share.first); i < int(share.second); ++i)
        {
            // (properties only: a centre comes from centres)
            const std::vector<Disc>& d = world.discs.records();
            const Disc& a = d[i];
            const std::int64_t cx = xs.cellX(centres.x(i), invCell), cy = cellCoord(centres.y(i), invCell);
            neighbours.clear();
            for (std::int64_t dy = -1; dy <= 1; ++dy)
            for (std::int64_t dx = -1; dx <= 1; ++dx)
            {
                const std::uint32_t c = cellIndex(xs.neighbourX(cx + dx), cy + dy);
                for (std::uint32_t s = cellStart_[c]; s < cellStart_[c + 1]; ++s)
                {
                    const int k = int(sortedDiscs_[s]);
                    if (k <= i) continue;
                    if (a.fixed && d[k].fixed) continue;
                    if (boxesOverlap(world, centres, xs, i, k, h)) neighbours.push_back(k);
                }
            }
            // sorted, and unique: two neighbouring cells may share a hash bucket, and with a
            // period of two columns the left and right neighbours are the same column
            std::sort(neighbours.begin(), neighbours.end());
            if (!dense || X::periodic)
                neighbours.erase(std::unique(neighbours.begin(), neighbours.end()), neighbours.end());
            for (int k : neighbours) list.push_back({i, k, false});
            if (world.models.walls) wallPairs(world, centres, i, h, list);
        }
    }, n, discsPerThread());   // (the step's threads: Threads.hpp)
    for (int t = 1; t < parts; ++t)
        out.insert(out.end(), threadPairs_[t].begin(), threadPairs_[t].end());
}

// --- pairs with a polygon: bounding circles --------------------------------------------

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

//! One test for the grid and the all-pairs reference, so that both agree to the last bit.
bool reaches(const Bodies& s, std::size_t a, std::size_t b, double margin)
{
    if (s.fixed(a) && s.fixed(b)) return false;
    const double reach = s.r(a) + s.r(b) + margin;
    const double dx = s.x(b) - s.x(a), dy = s.y(b) - s.y(a);
    return !(dx*dx + dy*dy > reach*reach);
}

CandidatePair polygonCandidate(const Bodies& s, std::size_t a, std::size_t b)
{
    CandidatePair c;
    c.i = int(a);
    if (s.isPolygon(b)) { c.kind = ContactKind::polygonPolygon; c.k = int(b); }
    else { c.kind = ContactKind::polygonDisc; c.k = int(b - s.polygons.size()); }
    return c;
}

bool byKey(const CandidatePair& p, const CandidatePair& q)
{
    if (p.i != q.i) return p.i < q.i;
    if (p.kind != q.kind) return p.kind < q.kind;
    return p.k < q.k;
}

} // namespace

double polygonBroadPhaseMargin(const World& world)
{
    double largest = world.largestDiameter;
    for (const PolygonBody& p : world.polygons) largest = std::max(largest, 2.0*p.boundingRadius);
    return world.settings.broadPhaseMargin*largest;
}

void allPolygonPairs(const std::vector<PolygonBody>& polygons, const std::vector<Disc>& discs,
                     double margin, std::vector<CandidatePair>& out)
{
    out.clear();
    const Bodies s{polygons, discs};
    for (std::size_t a = 0; a < polygons.size(); ++a)
        for (std::size_t b = a + 1; b < s.size(); ++b)
            if (reaches(s, a, b, margin)) out.push_back(polygonCandidate(s, a, b));
}

void BroadPhase::polygonGridPairs(const std::vector<PolygonBody>& polygons,
                                  const std::vector<Disc>& discs, double margin,
                                  std::vector<CandidatePair>& out)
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
                if (reaches(s, a, b, margin)) local_.push_back(polygonCandidate(s, a, b));
            }
        }
        std::sort(local_.begin(), local_.end(), byKey);
        out.insert(out.end(), local_.begin(), local_.end());
    }
}

void BroadPhase::appendPolygonPairs(const World& world, std::vector<CandidatePair>& out)
{
    const std::vector<PolygonBody>& polys = world.polygons;
    const double margin = polygonBroadPhaseMargin(world);
    if (world.models.broadPhase == BroadPhaseKind::allPairs)
        allPolygonPairs(polys, world.discs, margin, polygonPairs_);
    else
        polygonGridPairs(polys, world.discs, margin, polygonPairs_);
    // each polygon's pairs, then its walls: the part of a wall within reach of a free polygon
    std::size_t c = 0;
    for (std::size_t a = 0; a < polys.size(); ++a)
    {
        for (; c < polygonPairs_.size() && polygonPairs_[c].i == int(a); ++c)
            out.push_back(polygonPairs_[c]);
        const PolygonBody& P = polys[a];
        if (P.fixed) continue;
        for (std::size_t w = 0; w < world.walls.size(); ++w)
            if (!(closestPoint(world.walls[w], P.x, P.y).distance > P.boundingRadius + margin))
                out.push_back({int(a), int(w), true, ContactKind::polygonWall});
    }
}

} // namespace dda
