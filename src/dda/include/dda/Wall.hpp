#pragma once
// A wall: a fixed, two-sided line segment from start to end (physics.md, "Contact").
// A disc touches it where the distance from its centre to the segment is below its radius.

#include <cmath>
#include <string>

namespace dda {

struct Wall
{
    double x0 = 0.0, y0 = 0.0;  //!< start [m]
    double x1 = 0.0, y1 = 0.0;  //!< end [m]
    std::string name;           //!< for messages and output ("floor"); may be empty

    double length() const { return std::hypot(x1 - x0, y1 - y0); }  //!< [m]
};

//! The point of a wall closest to (px, py).
struct WallClosestPoint
{
    double cx = 0.0, cy = 0.0;  //!< closest point on the segment [m]
    double distance = 0.0;      //!< |p - c| [m], >= 0
    double s = 0.0;             //!< segment parameter of c, in [0, 1] (0 = start, 1 = end)
};

//! Closest point of segment w to (px, py). Requires w.length() > 0.
inline WallClosestPoint closestPoint(const Wall& w, double px, double py)
{
    const double ex = w.x1 - w.x0, ey = w.y1 - w.y0;
    double s = ((px - w.x0)*ex + (py - w.y0)*ey)/(ex*ex + ey*ey);
    s = s < 0.0 ? 0.0 : (s > 1.0 ? 1.0 : s);
    WallClosestPoint c;
    c.s = s;
    c.cx = w.x0 + s*ex;
    c.cy = w.y0 + s*ey;
    c.distance = std::hypot(px - c.cx, py - c.cy);
    return c;
}

} // namespace dda
