#pragma once
// Narrow phase of the polygon bodies: libccd for the collision query, the library for
// what libccd does not give.
//
// libccd is a 3D library. A convex 2D shape is handed to it as a prism, its cross-section
// extruded to z in [-H, H] with H = 10 (scaled units, below): every in-plane penetration is far
// below 2H, so GJK + EPA return the in-plane minimum translation. Coordinates are shifted to the
// first shape and scaled by the pair's size, and the tolerances are set in those units
// (epa_tolerance, dist_tolerance 1e-12): libccd's defaults (1e-4, 1e-6) are absolute lengths,
// far above the micrometre overlaps of millimetre grains.
//
// libccd gives the depth and direction of the minimum translation and one point; a penalty
// contact needs more: the points where the force acts, each with its own gap, stable from
// step to step so that the tangential spring can be kept (ContactLaw.hpp). For two polygons
// (and a polygon and a wall, taken as a two-sided segment, a polygon of two vertices) the
// library therefore builds a manifold the way Box2D does:
//   1. libccd: intersection (GJK) and the minimum-translation direction n (EPA), A -> B;
//   2. the face of A whose outward normal is closest to n and the face of B closest to -n; the
//      exact separation of each, s = min over the other's vertices of n_face . (v - a_face);
//      if the larger of the two is not libccd's depth (EPA fails on some near-touching and
//      degenerate configurations), the faces of the full separating-axis search (counted:
//      StepDiagnostics::ccdFallbacks);
//      the reference face is A's unless B's separation is larger by 1e-3 of the smaller size
//      (hysteresis: a face-on-face contact keeps its reference); for a wall (B) the other way
//      round, so that a block on a floor has its vertices as contact points;
//   3. the incident edge of the other body (outward normal most opposed to the reference
//      normal), clipped to the reference face's side planes: 1 or 2 points q;
//   4. each q below the reference face (gap g = n_ref . (q - a) < 0) is a contact point, placed
//      at the middle of the overlap, q - g n_ref/2, with a feature id (reference body and face,
//      and the incident vertex or the reference vertex whose side plane clipped it) under
//      which its tangential history persists (Shi's vertex-to-edge contacts of DDA).
// For a polygon and a disc the exact closest feature gives depth, normal and point (EPA on a
// round shape converges only to its tolerance), one contact point per pair, and decides the
// intersection too: libccd's GJK (with the disc's support function) misses shallow overlaps
// (~1e-4 of the size); the table's polygon-disc entry still asks it and counts a disagreement.
//
// Every call into libccd goes through this file and is counted (libccdCalls), so that a test
// can show a scene of discs only never reaches it.

#include "dda/NarrowPhase.hpp"
#include "dda/PolygonBody.hpp"

#include <cstdint>
#include <vector>

namespace dda {
namespace poly {

//! A convex 2D shape for libccd: a polygon (n >= 2 vertices, ccw; n = 2 is a segment) or,
//! with n = 0, the disc (centre, radius).
struct ConvexShape
{
    const Point2* vertices = nullptr;
    int    n = 0;
    Point2 centre;          //!< disc centre [m] (n = 0)
    double radius = 0.0;    //!< disc radius [m] (n = 0)
};

//! libccd's answer (ccdGJKPenetration: GJK, then EPA).
struct Penetration
{
    bool   intersect = false;
    double depth = 0.0;   //!< length of the minimum translation [m], >= 0
    Point2 normal;        //!< unit direction in which B must move to separate (A -> B)
    Point2 point;         //!< libccd's contact position [m]
};

//! GJK + EPA (ccdGJKPenetration). Counts one libccd call.
Penetration ccdPenetration(const ConvexShape& a, const ConvexShape& b);

//! GJK intersection test (ccdGJKIntersect). Counts one libccd call.
bool ccdIntersect(const ConvexShape& a, const ConvexShape& b);

//! Calls into libccd since the program started (both functions above).
long libccdCalls();

using dda::Manifold;
using dda::ManifoldPoint;

//! Contact manifold of two convex polygons (a: n >= 3 ccw, b: n >= 2 ccw; b may be a
//! segment). scale: the smaller size of the two [m] (hysteresis of the reference face);
//! preferB: ties go to B's face (walls).
Manifold polygonManifold(const std::vector<Point2>& a, const std::vector<Point2>& b, double scale,
                         bool preferB = false);

//! Exact contact of a polygon (a) and a disc (centre c, radius r): n from the polygon to the
//! disc centre, at most one point (feature id 0); count 0 when they do not overlap.
Manifold polygonDiscManifold(const std::vector<Point2>& a, Point2 c, double r);

//! Separating-axis reference (tests): the largest over the faces of a and of b of the
//! separation (negative = penetration depth) and the face normal, oriented a -> b.
struct SatResult { double separation = 0.0; Point2 normal; };
SatResult separatingAxis(const std::vector<Point2>& a, const std::vector<Point2>& b);

} // namespace poly

//! Registers the polygon kinds' narrow phase (polygon-polygon, polygon-disc, polygon-wall,
//! PolygonContacts.cpp) in the table of NarrowPhase.hpp; a World with polygons needs it. Safe
//! to call more than once.
void registerPolygonContacts();

} // namespace dda
