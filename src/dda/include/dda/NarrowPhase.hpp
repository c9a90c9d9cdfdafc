#pragma once
// Narrow phase: the contact geometry of a disc-disc or disc-wall pair (physics.md, "Contact").

#include "dda/Disc.hpp"
#include "dda/Wall.hpp"

#include <cmath>

namespace dda {

struct ContactGeometry
{
    double gN = 0.0;            //!< gap [m]; negative = overlap
    double nx = 0.0, ny = 1.0;  //!< unit normal from body i to body k
    double li = 0.0;            //!< lever arm of i: centre to contact point [m]
    double lk = 0.0;            //!< lever arm of k [m] (0 for a wall)
};

//! g_N = |x_k - x_i| - (r_i + r_k), n along the line of centres; the contact point is the
//! middle of the overlap, so l_i = r_i + g_N/2, l_k = r_k + g_N/2. Coincident centres get
//! n = (0, 1). dx, dy = x_k - x_i [m]; ri, rk radii [m]. (sqrt, not std::hypot: no overflow
//! at grain scales, and hypot costs several times as much.)
inline ContactGeometry discDiscGeometry(double dx, double dy, double ri, double rk)
{
    ContactGeometry g;
    const double dist = std::sqrt(dx*dx + dy*dy);
    if (dist > 0.0) { const double inv = 1.0/dist; g.nx = dx*inv; g.ny = dy*inv; }
    else            { g.nx = 0.0; g.ny = 1.0; }
    g.gN = dist - (ri + rk);
    g.li = ri + 0.5*g.gN;
    g.lk = rk + 0.5*g.gN;
    return g;
}

//! True when the discs are certainly apart (g_N > 0 as discDiscGeometry computes it), decided
//! without the square root: for the loops that test many pairs. False does not mean touching.
inline bool discsApart(double dx, double dy, double ri, double rk)
{
    const double rs = ri + rk;
    return dx*dx + dy*dy > rs*rs*(1.0 + 1e-12);   // margin >> the rounding of both sides
}

inline ContactGeometry discDiscGeometry(const Disc& i, const Disc& k)
{
    return discDiscGeometry(k.x - i.x, k.y - i.y, i.radius(), k.radius());
}

//! g_N = dist(x_i, segment) - r_i, n from the centre to the closest point of the segment,
//! contact point on the segment, so l_i = dist, l_k = 0. A centre on the segment gets
//! the segment's left normal, reversed. (x, y) centre, r radius of disc i [m].
ContactGeometry discWallGeometry(double x, double y, double r, const Wall& w);

inline ContactGeometry discWallGeometry(const Disc& i, const Wall& w)
{
    return discWallGeometry(i.x, i.y, i.radius(), w);
}

} // namespace dda
