#pragma once
// Narrow phase: the contact points of a pair of bodies (physics.md, "Contact"), one function
// per pair of shapes, picked from a table by the pair's ContactKind (Contact.hpp), as Box2D v3
// registers its collision functions by shape pair:
//     discDisc, discWall                      this file (inline, below), always registered
//     polygonPolygon, polygonDisc, polygonWall   PolygonCollision.cpp (libdda_polygons, libccd),
//                                              registered by registerPolygonContacts()
// The table's disc entries are the general form of discDiscGeometry and discWallGeometry; the
// contact passes of discs (ContactPass.cpp, and the explicit integrator's SSE2 loop over its
// pair list, ExplicitIntegrator.cpp) call those inline functions directly: the specialised
// entries of the table, so that a scene of discs only pays no indirect call and never reaches
// the polygon code or libccd.

#include "dda/Contact.hpp"
#include "dda/Disc.hpp"
#include "dda/PolygonBody.hpp"
#include "dda/Wall.hpp"

#include <cmath>
#include <cstdint>
#include <vector>

namespace dda {

class World;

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

// --- the table by shape pair ------------------------------------------------------------

//! One contact point of a manifold.
struct ManifoldPoint
{
    Point2 p;                  //!< contact point: middle of the overlap [m]
    double gN = 0.0;           //!< gap [m], < 0
    std::uint32_t feature = 0; //!< feature id (PolygonCollision.hpp; 0 for disc pairs)
    //! the gap's gradient by the displacement of k's material point at p relative to i's [-]
    //! (first order, bodies held at their orientation): the normal n for a vertex of the
    //! incident edge and for a disc; for a point where a side plane of the reference face cut
    //! the incident edge, the point slides along that edge, and w = +-n_inc/(n_inc . n_ref)
    //! (PolygonCollision.cpp). The energy-consistent step's point forces act along it.
    Point2 w;
};

//! The contact points of a pair: one normal, at most two points.
struct Manifold
{
    Point2 n;              //!< unit normal from i to k
    int    count = 0;      //!< 0, 1 or 2 points
    ManifoldPoint points[2];
    bool   referenceIsB = false;  //!< polygon pairs: the reference face is k's
    bool   ccdFailed = false;     //!< libccd gave no usable answer: counted as a fallback
                                  //!< (World's StepDiagnostics::ccdFallbacks)
};

//! What a narrow-phase function reads: the scene, and the polygons' vertices in world
//! coordinates, computed once per contact pass (one entry per polygon of the world).
struct NarrowPhaseInput
{
    const World& world;
    const std::vector<std::vector<Point2>>& polygonVertices;
};

//! The contact points of the pair (i, k) of the kind it is registered for (indices as
//! Contact.hpp's kinds); count 0 when the bodies do not touch. Points sorted by feature.
using NarrowPhaseFunction = Manifold (*)(const NarrowPhaseInput& in, int i, int k);

//! Registers f for the pairs of kind (replacing what was there).
void registerNarrowPhase(ContactKind kind, NarrowPhaseFunction f);

//! The function registered for kind, or nullptr.
NarrowPhaseFunction narrowPhase(ContactKind kind);

//! True when all three polygon kinds have a function (registerPolygonContacts() was called).
bool polygonContactsRegistered();

} // namespace dda
