#include "dda/NarrowPhase.hpp"

#include <cmath>

namespace dda {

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
