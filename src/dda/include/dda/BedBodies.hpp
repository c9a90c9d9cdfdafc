#pragma once
// The grains of a bed as one list of bodies, for the code that treats every grain alike (the
// exposure, the fluid forces, the coupling): the discs of a World first, then its polygons.
// Body index b: b < discs.size() is disc b, otherwise polygon b - discs.size().
//
// Shape accessors (units as Disc.hpp and PolygonBody.hpp):
//   centre:   the disc's centre, the polygon's centroid [m];
//   diameter: the disc's d, the polygon's equivalent diameter d_eq = sqrt(4 A/pi) [m], the d of
//             the sphere rule of PolygonBody.hpp and of the prescribed-shear polygon threshold
//             (PolygonGrain.hpp), so the coupled and prescribed-shear paths load a polygon alike.

#include "dda/World.hpp"

#include <cmath>
#include <cstddef>

namespace dda {

inline std::size_t bodyCount(const World& w) { return w.discs.size() + w.polygons.size(); }

inline bool isPolygon(const World& w, std::size_t b) { return b >= w.discs.size(); }

//! d_eq = sqrt(4 A/pi) [m] of a polygon (area from computeMassProperties).
inline double equivalentDiameter(const PolygonBody& p)
{
    return std::sqrt(4.0*p.area/3.14159265358979323846);
}

inline double bodyX(const World& w, std::size_t b)
{
    return isPolygon(w, b) ? w.polygons[b - w.discs.size()].x : w.discs[b].x;
}

inline double bodyY(const World& w, std::size_t b)
{
    return isPolygon(w, b) ? w.polygons[b - w.discs.size()].y : w.discs[b].y;
}

inline bool bodyFixed(const World& w, std::size_t b)
{
    return isPolygon(w, b) ? w.polygons[b - w.discs.size()].fixed : w.discs[b].fixed;
}

//! The disc's d, the polygon's d_eq [m].
inline double bodyDiameter(const World& w, std::size_t b)
{
    return isPolygon(w, b) ? equivalentDiameter(w.polygons[b - w.discs.size()]) : w.discs[b].d;
}

//! Sets the external force of body b [N] (or [N/m]); its torque is left alone.
inline void setBodyForce(World& w, std::size_t b, double fx, double fy)
{
    if (isPolygon(w, b))
    {
        PolygonBody& p = w.polygons[b - w.discs.size()];
        p.extFx = fx;
        p.extFy = fy;
    }
    else
    {
        w.discs[b].extFx = fx;
        w.discs[b].extFy = fy;
    }
}

//! Zeroes the external loads (forces and torques) of every body.
inline void clearBodyLoads(World& w)
{
    for (Disc& d : w.discs) { d.extFx = 0.0; d.extFy = 0.0; d.extTorque = 0.0; }
    for (PolygonBody& p : w.polygons) { p.extFx = 0.0; p.extFy = 0.0; p.extTorque = 0.0; }
}

} // namespace dda
