#include "dda/NarrowPhase.hpp"
#include "dda/World.hpp"

#include <atomic>
#include <cmath>

namespace dda {

namespace {

//! The general form of the disc entries: one point at l_i along n from the centre of i.
Manifold onePoint(const Disc& a, const ContactGeometry& g)
{
    Manifold m;
    m.n = {g.nx, g.ny};
    if (!(g.gN < 0.0)) return m;
    m.count = 1;
    m.points[0].gN = g.gN;
    m.points[0].p = {a.x + g.li*g.nx, a.y + g.li*g.ny};
    m.points[0].w = {g.nx, g.ny};
    return m;
}

Manifold discDiscEntry(const NarrowPhaseInput& in, int i, int k)
{
    const Disc& a = in.world.discs[i];
    const Disc& b = in.world.discs[k];
    return onePoint(a, discDiscGeometry(in.world.imageDx(b.x - a.x), b.y - a.y,
                                        a.radius(), b.radius()));
}

Manifold discWallEntry(const NarrowPhaseInput& in, int i, int w)
{
    const Disc& a = in.world.discs[i];
    return onePoint(a, discWallGeometry(a, in.world.walls[w]));
}

//! The table (relaxed atomics: entries are written once, at start-up, by whoever registers)
std::atomic<NarrowPhaseFunction> table[contactKinds] = {
    {&discDiscEntry}, {&discWallEntry}, {nullptr}, {nullptr}, {nullptr}};

} // namespace

void registerNarrowPhase(ContactKind kind, NarrowPhaseFunction f)
{
    table[int(kind)].store(f, std::memory_order_relaxed);
}

NarrowPhaseFunction narrowPhase(ContactKind kind)
{
    return table[int(kind)].load(std::memory_order_relaxed);
}

bool polygonContactsRegistered()
{
    return narrowPhase(ContactKind::polygonPolygon) && narrowPhase(ContactKind::polygonDisc)
        && narrowPhase(ContactKind::polygonWall);
}

ContactGeometry discWallGeometry(double x, double y, double r, const Wall& w)
{
    ContactGeometry g;
    const WallClosestPoint c = closestPoint(w, x, y);
    if (c.distance > 0.0)
    {
        g.nx = (c.cx - x)/c.distance;
        g.ny = (c.cy - y)/c.distance;
    }
    else
    {
        // centre on the segment: push along the segment's left normal (-ey, ex)
        const double L = w.length();
        g.nx =  (w.y1 - w.y0)/L;
        g.ny = -(w.x1 - w.x0)/L;
    }
    g.gN = c.distance - r;
    g.li = c.distance;
    g.lk = 0.0;
    return g;
}

} // namespace dda
