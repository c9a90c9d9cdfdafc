#include "dda/NarrowPhase.hpp"

#include <cmath>

namespace dda {

ContactGeometry discDiscGeometry(const Disc& i, const Disc& k)
{
    ContactGeometry g;
    const double dx = k.x - i.x, dy = k.y - i.y;
    const double dist = std::hypot(dx, dy);
    if (dist > 0.0) { g.nx = dx/dist; g.ny = dy/dist; }
    else            { g.nx = 0.0;     g.ny = 1.0; }
    g.gN = dist - (i.radius() + k.radius());
    g.li = i.radius() + 0.5*g.gN;
    g.lk = k.radius() + 0.5*g.gN;
    return g;
}

ContactGeometry discWallGeometry(const Disc& i, const Wall& w)
{
    ContactGeometry g;
    const WallClosestPoint c = closestPoint(w, i.x, i.y);
    if (c.distance > 0.0)
    {
        g.nx = (c.cx - i.x)/c.distance;
        g.ny = (c.cy - i.y)/c.distance;
    }
    else
    {
        // centre on the segment: push along the segment's left normal (-ey, ex)
        const double L = w.length();
        g.nx =  (w.y1 - w.y0)/L;
        g.ny = -(w.x1 - w.x0)/L;
    }
    g.gN = c.distance - i.radius();
    g.li = c.distance;
    g.lk = 0.0;
    return g;
}

} // namespace dda
