#pragma once
// Narrow phase: the contact geometry of a disc-disc or disc-wall pair (physics.md, "Contact").

#include "dda/Disc.hpp"
#include "dda/Wall.hpp"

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
//! n = (0, 1).
ContactGeometry discDiscGeometry(const Disc& i, const Disc& k);

//! g_N = dist(x_i, segment) - r_i, n from the centre to the closest point of the segment,
//! contact point on the segment, so l_i = dist, l_k = 0. A centre on the segment gets
//! the segment's left normal, reversed.
ContactGeometry discWallGeometry(const Disc& i, const Wall& w);

} // namespace dda
