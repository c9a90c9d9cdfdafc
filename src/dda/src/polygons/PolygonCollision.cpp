#include "dda/polygons/PolygonCollision.hpp"

#include <ccd/ccd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>

namespace dda {
namespace poly {

namespace {

std::atomic<long> ccdCallCount{0};

//! Half height of the prisms handed to libccd, in scaled units (file comment of the header).
constexpr double prismHalfHeight = 0.5;

//! A shape in libccd's scaled coordinates: (p - origin)/scale.
struct ScaledShape
{
    Point2 vertices[64];
    std::vector<Point2> many;   // more than 64 vertices (rare)
    const Point2* v = nullptr;
    int n = 0;
    Point2 centre;
    double radius = 0.0;
};

void scale(const ConvexShape& s, Point2 origin, double inv, ScaledShape& out)
{
    out.n = s.n;
    Point2* dst = out.vertices;
    if (s.n > 64) { out.many.resize(s.n); dst = out.many.data(); }
    for (int j = 0; j < s.n; ++j)
        dst[j] = {(s.vertices[j].x - origin.x)*inv, (s.vertices[j].y - origin.y)*inv};
    out.v = dst;
    out.centre = {(s.centre.x - origin.x)*inv, (s.centre.y - origin.y)*inv};
    out.radius = s.radius*inv;
}

void support(const void* obj, const ccd_vec3_t* dir, ccd_vec3_t* out)
{
    const ScaledShape& s = *static_cast<const ScaledShape*>(obj);
    const double dx = dir->v[0], dy = dir->v[1];
    const double z = dir->v[2] >= 0.0 ? prismHalfHeight : -prismHalfHeight;
    if (s.n == 0)
    {
        const double len = std::hypot(dx, dy);
        const double ux = len > 0.0 ? dx/len : 0.0, uy = len > 0.0 ? dy/len : 0.0;
        ccdVec3Set(out, s.centre.x + s.radius*ux, s.centre.y + s.radius*uy, z);
        return;
    }
    int best = 0;
    double bestDot = s.v[0].x*dx + s.v[0].y*dy;
    for (int j = 1; j < s.n; ++j)
    {
        const double d = s.v[j].x*dx + s.v[j].y*dy;
        if (d > bestDot) { bestDot = d; best = j; }
    }
    ccdVec3Set(out, s.v[best].x, s.v[best].y, z);
}

void centre(const void* obj, ccd_vec3_t* out)
{
    const ScaledShape& s = *static_cast<const ScaledShape*>(obj);
    if (s.n == 0) { ccdVec3Set(out, s.centre.x, s.centre.y, 0.0); return; }
    double cx = 0.0, cy = 0.0;
    for (int j = 0; j < s.n; ++j) { cx += s.v[j].x; cy += s.v[j].y; }
    ccdVec3Set(out, cx/s.n, cy/s.n, 0.0);
}

//! Origin and size of the scaled frame of a pair.
void frame(const ConvexShape& a, const ConvexShape& b, Point2& origin, double& size)
{
    auto extent = [](const ConvexShape& s, Point2 o) {
        if (s.n == 0) return std::hypot(s.centre.x - o.x, s.centre.y - o.y) + s.radius;
        double r = 0.0;
        for (int j = 0; j < s.n; ++j)
            r = std::max(r, std::hypot(s.vertices[j].x - o.x, s.vertices[j].y - o.y));
        return r;
    };
    origin = a.n == 0 ? a.centre : a.vertices[0];
    size = std::max(extent(a, origin), extent(b, origin));
    if (!(size > 0.0)) size = 1.0;
}

void setUp(ccd_t& ccd)
{
    CCD_INIT(&ccd);
    ccd.support1 = support;
    ccd.support2 = support;
    ccd.center1 = centre;
    ccd.center2 = centre;
    ccd.max_iterations = 500;
    ccd.epa_tolerance = 1e-12;
    ccd.mpr_tolerance = 1e-12;
    ccd.dist_tolerance = 1e-12;
}

double dot(Point2 a, Point2 b) { return a.x*b.x + a.y*b.y; }

Point2 faceNormal(const std::vector<Point2>& v, std::size_t j)
{
    const Point2 a = v[j], b = v[(j + 1) % v.size()];
    const double ex = b.x - a.x, ey = b.y - a.y, len = std::hypot(ex, ey);
    return {ey/len, -ex/len};
}

//! min over the vertices of other of n_j . (w - v_j): negative = the deepest penetration of
//! other below face j of v.
double separation(const std::vector<Point2>& v, std::size_t j, const std::vector<Point2>& other)
{
    const Point2 n = faceNormal(v, j), a = v[j];
    double s = std::numeric_limits<double>::infinity();
    for (const Point2& w : other) s = std::min(s, n.x*(w.x - a.x) + n.y*(w.y - a.y));
    return s;
}

std::size_t faceClosestTo(const std::vector<Point2>& v, Point2 dir)
{
    std::size_t best = 0;
    double bestDot = -std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < v.size(); ++j)
    {
        const double d = dot(faceNormal(v, j), dir);
        if (d > bestDot) { bestDot = d; best = j; }
    }
    return best;
}

std::size_t faceOfLargestSeparation(const std::vector<Point2>& v, const std::vector<Point2>& other,
                                    double& sep)
{
    std::size_t best = 0;
    sep = -std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < v.size(); ++j)
    {
        const double s = separation(v, j, other);
        if (s > sep) { sep = s; best = j; }
    }
    return best;
}

struct ClipPoint { Point2 q; std::uint32_t feature; };

//! Keeps the part of segment (p[0], p[1]) with d <= 0, d = the signed distances given;
//! a point made by the cut gets feature id cutId. Returns the number of points kept.
int clip(const ClipPoint in[2], double d0, double d1, std::uint32_t cutId, ClipPoint out[2])
{
    int n = 0;
    if (d0 <= 0.0) out[n++] = in[0];
    if (d1 <= 0.0) out[n++] = in[1];
    if (d0*d1 < 0.0)
    {
        const double t = d0/(d0 - d1);
        out[n].q = {in[0].q.x + t*(in[1].q.x - in[0].q.x), in[0].q.y + t*(in[1].q.y - in[0].q.y)};
        out[n].feature = cutId;
        ++n;
    }
    return n;
}

constexpr std::uint32_t featureId(bool refIsB, std::size_t face, bool cut, std::size_t index)
{
    return (std::uint32_t(refIsB) << 31) | (std::uint32_t(face & 0x7fff) << 16)
         | (std::uint32_t(cut) << 15) | std::uint32_t(index & 0x7fff);
}

//! A pair handed to libccd: both shapes in the pair's scaled frame, the settings; counts the
//! call it is made for.
struct CcdQuery
{
    Point2 origin;
    double size = 1.0;
    ScaledShape sa, sb;
    ccd_t ccd;
    CcdQuery(const ConvexShape& a, const ConvexShape& b)
    {
        frame(a, b, origin, size);
        scale(a, origin, 1.0/size, sa);
        scale(b, origin, 1.0/size, sb);
        setUp(ccd);
        ccdCallCount.fetch_add(1, std::memory_order_relaxed);
    }
};

} // namespace

long libccdCalls() { return ccdCallCount.load(std::memory_order_relaxed); }

Penetration ccdPenetration(const ConvexShape& a, const ConvexShape& b)
{
    CcdQuery q(a, b);
    const Point2 origin = q.origin;
    const double size = q.size;
    ccd_real_t depth = 0.0;
    ccd_vec3_t dir, pos;
    const int r = ccdGJKPenetration(&q.sa, &q.sb, &q.ccd, &depth, &dir, &pos);
    Penetration p;
    if (r != 0) return p;
    p.intersect = true;
    p.depth = depth*size;
    const double len = std::hypot(dir.v[0], dir.v[1]);
    if (len > 0.0) p.normal = {dir.v[0]/len, dir.v[1]/len};
    else p.normal = {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
    p.point = {origin.x + pos.v[0]*size, origin.y + pos.v[1]*size};
    return p;
}

bool ccdIntersect(const ConvexShape& a, const ConvexShape& b)
{
    CcdQuery q(a, b);
    return ccdGJKIntersect(&q.sa, &q.sb, &q.ccd) != 0;
}

SatResult separatingAxis(const std::vector<Point2>& a, const std::vector<Point2>& b)
{
    SatResult r;
    double sA = 0.0, sB = 0.0;
    const std::size_t fA = faceOfLargestSeparation(a, b, sA);
    const std::size_t fB = faceOfLargestSeparation(b, a, sB);
    if (sA >= sB) { r.separation = sA; r.normal = faceNormal(a, fA); }
    else { r.separation = sB; const Point2 n = faceNormal(b, fB); r.normal = {-n.x, -n.y}; }
    return r;
}

Manifold polygonManifold(const std::vector<Point2>& a, const std::vector<Point2>& b, double scale,
                         bool preferB)
{
    Manifold m;
    const Penetration pen = ccdPenetration(ConvexShape{a.data(), int(a.size()), {}, 0.0},
                                           ConvexShape{b.data(), int(b.size()), {}, 0.0});
    if (!pen.intersect) return m;

    // 2. candidate reference faces, from libccd's direction (full search if it gave none)
    std::size_t faceA = 0, faceB = 0;
    double sepA = 0.0, sepB = 0.0;
    if (std::isfinite(pen.normal.x) && std::isfinite(pen.normal.y))
    {
        faceA = faceClosestTo(a, pen.normal);
        faceB = faceClosestTo(b, Point2{-pen.normal.x, -pen.normal.y});
        sepA = separation(a, faceA, b);
        sepB = separation(b, faceB, a);
    }
    else m.ccdFailed = true;
    // EPA's answer checked against the exact depth of its own faces: where it is off (libccd
    // returns depth ~1e-18 with an arbitrary direction when GJK's simplex has the origin on
    // its boundary, i.e. for a contact just closing; and EPA's depth is good to ~1e-7 of the
    // size only), the faces come from the full separating-axis search and the manifold says so
    if (!m.ccdFailed && std::abs(std::max(sepA, sepB) + pen.depth) > 1e-6*scale + 1e-3*pen.depth)
        m.ccdFailed = true;
    if (m.ccdFailed)
    {
        faceA = faceOfLargestSeparation(a, b, sepA);
        faceB = faceOfLargestSeparation(b, a, sepB);
    }
    if (std::max(sepA, sepB) >= 0.0) return m;   // touching: no force

    m.referenceIsB = preferB ? !(sepA > sepB + 1e-3*scale) : sepB > sepA + 1e-3*scale;
    const std::vector<Point2>& R = m.referenceIsB ? b : a;
    const std::vector<Point2>& I = m.referenceIsB ? a : b;
    const std::size_t j = m.referenceIsB ? faceB : faceA;
    const Point2 nr = faceNormal(R, j);
    const Point2 v1 = R[j], v2 = R[(j + 1) % R.size()];

    // 3. incident edge, clipped to the side planes of the reference face
    std::size_t inc = 0;
    double most = std::numeric_limits<double>::infinity();
    for (std::size_t f = 0; f < I.size(); ++f)
    {
        const double d = dot(faceNormal(I, f), nr);
        if (d < most) { most = d; inc = f; }
    }
    const std::size_t i1 = inc, i2 = (inc + 1) % I.size();
    const double ex = v2.x - v1.x, ey = v2.y - v1.y, L = std::hypot(ex, ey);
    const Point2 t{ex/L, ey/L};
    ClipPoint seg[2] = {{I[i1], featureId(m.referenceIsB, j, false, i1)},
                        {I[i2], featureId(m.referenceIsB, j, false, i2)}};
    ClipPoint c1[2], c2[2];
    const double s0 = dot(t, {seg[0].q.x - v1.x, seg[0].q.y - v1.y});
    const double s1 = dot(t, {seg[1].q.x - v1.x, seg[1].q.y - v1.y});
    if (clip(seg, -s0, -s1, featureId(m.referenceIsB, j, true, j), c1) < 2) return m;
    const double u0 = dot(t, {c1[0].q.x - v1.x, c1[0].q.y - v1.y}) - L;
    const double u1 = dot(t, {c1[1].q.x - v1.x, c1[1].q.y - v1.y}) - L;
    if (clip(c1, u0, u1, featureId(m.referenceIsB, j, true, (j + 1) % R.size()), c2) < 2) return m;

    // 4. points below the reference face. The gap's gradient w (NarrowPhase.hpp): an incident
    // vertex moves with its body, g = n_ref . (v - v1), so w = n; a cut point stays on the side
    // plane and slides along the incident edge, whose line n_inc . (x - b) = 0 moves by
    // n_inc . delta under a relative displacement delta of the incident body, so that
    // g = n_inc . (b - a)/(n_inc . n_ref) changes by (n_inc . delta)/(n_inc . n_ref). In i -> k
    // terms delta is the displacement of k relative to i when i is the reference, its opposite
    // otherwise. |n_inc . n_ref| >= cos(pi/3): the incident face is the most opposed one.
    m.n = m.referenceIsB ? Point2{-nr.x, -nr.y} : nr;
    const Point2 ni = faceNormal(I, inc);
    const double sw = (m.referenceIsB ? -1.0 : 1.0)/dot(ni, nr);
    for (const ClipPoint& c : c2)
    {
        const double g = dot(nr, {c.q.x - v1.x, c.q.y - v1.y});
        if (g >= 0.0) continue;
        ManifoldPoint& p = m.points[m.count++];
        p.gN = g;
        p.p = {c.q.x - 0.5*g*nr.x, c.q.y - 0.5*g*nr.y};
        p.feature = c.feature;
        const bool cut = (c.feature >> 15) & 1u;
        p.w = cut ? Point2{sw*ni.x, sw*ni.y} : m.n;
    }
    return m;
}

Manifold polygonDiscManifold(const std::vector<Point2>& a, Point2 c, double r)
{
    Manifold m;
    const std::size_t n = a.size();
    // largest face separation of the centre: > 0 for some face when outside
    double sMax = -std::numeric_limits<double>::infinity();
    std::size_t fMax = 0;
    for (std::size_t j = 0; j < n; ++j)
    {
        const Point2 nj = faceNormal(a, j);
        const double s = nj.x*(c.x - a[j].x) + nj.y*(c.y - a[j].y);
        if (s > sMax) { sMax = s; fMax = j; }
    }
    Point2 p, nrm;
    double dist = 0.0;
    if (sMax <= 0.0)
    {
        // centre inside: out through the nearest face
        nrm = faceNormal(a, fMax);
        dist = sMax;
        p = {c.x - sMax*nrm.x, c.y - sMax*nrm.y};
    }
    else
    {
        // closest point of the boundary
        double best = std::numeric_limits<double>::infinity();
        for (std::size_t j = 0; j < n; ++j)
        {
            const Point2 u = a[j], w = a[(j + 1) % n];
            const double ex = w.x - u.x, ey = w.y - u.y;
            double s = ((c.x - u.x)*ex + (c.y - u.y)*ey)/(ex*ex + ey*ey);
            s = std::clamp(s, 0.0, 1.0);
            const Point2 q{u.x + s*ex, u.y + s*ey};
            const double d = std::hypot(c.x - q.x, c.y - q.y);
            if (d < best) { best = d; p = q; }
        }
        dist = best;
        nrm = dist > 0.0 ? Point2{(c.x - p.x)/dist, (c.y - p.y)/dist} : faceNormal(a, fMax);
    }
    const double g = dist - r;
    if (g >= 0.0) return m;
    m.n = nrm;
    m.count = 1;
    m.points[0].gN = g;
    m.points[0].p = {p.x + 0.5*g*nrm.x, p.y + 0.5*g*nrm.y};
    m.points[0].feature = 0;
    m.points[0].w = nrm;
    return m;
}

} // namespace poly
} // namespace dda
