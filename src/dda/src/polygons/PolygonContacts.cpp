// The narrow phase of the pairs with a polygon: the entries of the table by shape pair
// (NarrowPhase.hpp) that need libccd, through PolygonCollision.hpp.
#include "dda/World.hpp"
#include "dda/polygons/PolygonCollision.hpp"

#include <algorithm>

namespace dda {

namespace {

Manifold polygonPolygonEntry(const NarrowPhaseInput& in, int i, int k)
{
    const std::vector<PolygonBody>& polys = in.world.polygons;
    return poly::polygonManifold(in.polygonVertices[i], in.polygonVertices[k],
                                 std::min(polys[i].boundingRadius, polys[k].boundingRadius));
}

Manifold polygonDiscEntry(const NarrowPhaseInput& in, int i, int k)
{
    const std::vector<Point2>& v = in.polygonVertices[i];
    const Disc& D = in.world.discs[k];
    const poly::ConvexShape sp{v.data(), int(v.size()), {}, 0.0};
    const poly::ConvexShape sd{nullptr, 0, {D.x, D.y}, D.radius()};
    // The exact closest feature decides, not libccd's GJK: on the disc's round support GJK
    // misses shallow overlaps (a square seated on two discs at -g_N = 1e-4 d: GJK said
    // "apart" for one of the two mirror-image contacts, which then carried no force;
    // PolygonGrainTest). A GJK answer that disagrees is counted as a fallback.
    const bool ccdHit = poly::ccdIntersect(sp, sd);
    Manifold m = poly::polygonDiscManifold(v, {D.x, D.y}, D.radius());
    if (m.count > 0 && !ccdHit) m.ccdFailed = true;
    return m;
}

//! The part of the wall within 2 R of the centroid, as a polygon of two vertices.
Manifold polygonWallEntry(const NarrowPhaseInput& in, int i, int w)
{
    const PolygonBody& P = in.world.polygons[i];
    const Wall& W = in.world.walls[w];
    const double Ra = P.boundingRadius;
    const double L = W.length();
    const double ex = W.x1 - W.x0, ey = W.y1 - W.y0;
    const double sc = ((P.x - W.x0)*ex + (P.y - W.y0)*ey)/(L*L);
    const double s0 = std::max(0.0, sc - 2.0*Ra/L), s1 = std::min(1.0, sc + 2.0*Ra/L);
    if (!(s1 > s0)) return Manifold{};
    thread_local std::vector<Point2> segment(2);
    segment[0] = {W.x0 + s0*ex, W.y0 + s0*ey};
    segment[1] = {W.x0 + s1*ex, W.y0 + s1*ey};
    return poly::polygonManifold(in.polygonVertices[i], segment, Ra, true);
}

} // namespace

void registerPolygonContacts()
{
    registerNarrowPhase(ContactKind::polygonPolygon, &polygonPolygonEntry);
    registerNarrowPhase(ContactKind::polygonDisc, &polygonDiscEntry);
    registerNarrowPhase(ContactKind::polygonWall, &polygonWallEntry);
}

} // namespace dda
