#include "dda/PolygonBody.hpp"
#include "dda/Error.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

namespace dda {

namespace {

constexpr double pi = 3.14159265358979323846;

double cross(Point2 a, Point2 b) { return a.x*b.y - a.y*b.x; }

std::string str(double v)
{
    std::ostringstream os;
    os.precision(17);
    os << v;
    return os.str();
}

//! Area, centroid and polar second moment about the centroid of a ccw polygon, computed
//! about its first vertex (less round-off for polygons far from the origin).
void areaMoments(const std::vector<Point2>& v, double& area, Point2& centroid, double& J)
{
    const Point2 o = v[0];
    double a2 = 0.0, cx = 0.0, cy = 0.0, j = 0.0;
    for (std::size_t k = 1; k + 1 < v.size(); ++k)
    {
        // triangle (o, v[k], v[k+1]) relative to o
        const Point2 p{v[k].x - o.x, v[k].y - o.y}, q{v[k+1].x - o.x, v[k+1].y - o.y};
        const double c = cross(p, q);
        a2 += c;
        cx += c*(p.x + q.x);
        cy += c*(p.y + q.y);
        j  += c*(p.x*p.x + p.y*p.y + p.x*q.x + p.y*q.y + q.x*q.x + q.y*q.y);
    }
    area = 0.5*a2;
    centroid = {cx/(3.0*a2), cy/(3.0*a2)};        // relative to o
    J = j/12.0 - area*(centroid.x*centroid.x + centroid.y*centroid.y);
    centroid.x += o.x;
    centroid.y += o.y;
}

void validateVertices(const std::vector<Point2>& v, const char* who)
{
    if (v.size() < 3)
        throw Error(std::string(who) + ": a polygon needs at least 3 vertices, got "
                    + std::to_string(v.size()));
    for (const Point2& p : v)
        if (!std::isfinite(p.x) || !std::isfinite(p.y))
            throw Error(std::string(who) + ": vertices must be finite");
    // strictly convex and counter-clockwise: every other vertex strictly left of each edge
    const std::size_t n = v.size();
    for (std::size_t j = 0; j < n; ++j)
    {
        const Point2 a = v[j], b = v[(j + 1) % n];
        const Point2 e{b.x - a.x, b.y - a.y};
        const double len = std::hypot(e.x, e.y);
        if (!(len > 0.0))
            throw Error(std::string(who) + ": vertices " + std::to_string(j) + " and "
                        + std::to_string((j + 1) % n) + " coincide");
        for (std::size_t m = 0; m < n; ++m)
        {
            if (m == j || m == (j + 1) % n) continue;
            const double side = cross(e, Point2{v[m].x - a.x, v[m].y - a.y})/len;
            if (!(side > 1e-12*len))
                throw Error(std::string(who) + ": vertices must be counter-clockwise and "
                            "strictly convex (vertex " + std::to_string(m) + " is not left of "
                            "edge " + std::to_string(j) + "-" + std::to_string((j + 1) % n) + ")");
        }
    }
}

} // namespace

Point2 PolygonBody::vertex(std::size_t j) const
{
    const double c = std::cos(theta), s = std::sin(theta);
    const Point2 l = local[j];
    return {x + c*l.x - s*l.y, y + s*l.x + c*l.y};
}

void PolygonBody::worldVertices(std::vector<Point2>& out) const
{
    const double c = std::cos(theta), s = std::sin(theta);
    out.resize(local.size());
    for (std::size_t j = 0; j < local.size(); ++j)
        out[j] = {x + c*local[j].x - s*local[j].y, y + s*local[j].x + c*local[j].y};
}

void computeMassProperties(PolygonBody& p, ParticleShape shape, const char* who)
{
    validateVertices(p.local, who);
    if (!(std::isfinite(p.rho) && p.rho > 0.0))
        throw Error(std::string(who) + ": rho must be > 0, got " + str(p.rho));
    double A = 0.0, J = 0.0;
    Point2 c;
    areaMoments(p.local, A, c, J);
    p.area = A;
    if (shape == ParticleShape::cylinder)
    {
        p.volume = A;
        p.mass = p.rho*A;
        p.inertia = p.rho*J;
    }
    else
    {
        const double dEq = std::sqrt(4.0*A/pi);
        p.volume = 2.0/3.0*dEq*A;
        p.mass = p.rho*p.volume;
        p.inertia = 0.8*p.mass*J/A;
    }
    p.boundingRadius = 0.0;
    for (const Point2& l : p.local)
        p.boundingRadius = std::max(p.boundingRadius, std::hypot(l.x - c.x, l.y - c.y));
}

PolygonBody makePolygon(const std::vector<Point2>& v, double rho, bool fixed)
{
    validateVertices(v, "dda::makePolygon");
    double A = 0.0, J = 0.0;
    Point2 c;
    areaMoments(v, A, c, J);
    PolygonBody p;
    p.x = c.x;
    p.y = c.y;
    p.local.resize(v.size());
    for (std::size_t j = 0; j < v.size(); ++j) p.local[j] = {v[j].x - c.x, v[j].y - c.y};
    p.rho = rho;
    p.fixed = fixed;
    computeMassProperties(p, ParticleShape::cylinder, "dda::makePolygon");
    return p;
}

PolygonBody polygonFromBodyFrame(const std::vector<Point2>& local, double x, double y,
                                 double theta, double rho, bool fixed)
{
    validateVertices(local, "dda::polygonFromBodyFrame");
    double A = 0.0, J = 0.0;
    Point2 c;
    areaMoments(local, A, c, J);
    PolygonBody p;
    p.x = x; p.y = y; p.theta = theta;
    p.local = local;
    p.rho = rho;
    p.fixed = fixed;
    double size = 0.0;
    for (const Point2& l : local) size = std::max(size, std::hypot(l.x, l.y));
    if (std::hypot(c.x, c.y) > 1e-9*size)
    {
        for (Point2& l : p.local) { l.x -= c.x; l.y -= c.y; }
        const double cs = std::cos(theta), sn = std::sin(theta);
        p.x += cs*c.x - sn*c.y;
        p.y += sn*c.x + cs*c.y;
    }
    computeMassProperties(p, ParticleShape::cylinder, "dda::polygonFromBodyFrame");
    return p;
}

PolygonBody regularPolygon(int n, double R, double x, double y, double rho, bool fixed,
                           double phase)
{
    if (n < 3) throw Error("dda::regularPolygon: n must be >= 3, got " + std::to_string(n));
    std::vector<Point2> v(n);
    for (int j = 0; j < n; ++j)
    {
        const double a = phase + 2.0*pi*j/n;
        v[j] = {x + R*std::cos(a), y + R*std::sin(a)};
    }
    PolygonBody p = makePolygon(v, rho, fixed);
    // exact centre (the centroid computed from the vertices differs by round-off)
    p.x = x; p.y = y;
    for (int j = 0; j < n; ++j)
    {
        const double a = phase + 2.0*pi*j/n;
        p.local[j] = {R*std::cos(a), R*std::sin(a)};
    }
    return p;
}

PolygonBody rectanglePolygon(double w, double h, double x, double y, double rho, bool fixed)
{
    PolygonBody p = makePolygon({{x - 0.5*w, y - 0.5*h}, {x + 0.5*w, y - 0.5*h},
                                 {x + 0.5*w, y + 0.5*h}, {x - 0.5*w, y + 0.5*h}}, rho, fixed);
    p.x = x; p.y = y;
    p.local = {{-0.5*w, -0.5*h}, {0.5*w, -0.5*h}, {0.5*w, 0.5*h}, {-0.5*w, 0.5*h}};
    return p;
}

} // namespace dda
