#include "dda/Landform.hpp"
#include "dda/Error.hpp"

#include "common/Checks.hpp"

#include <cmath>
#include <map>
#include <string>

namespace dda {

namespace {

using detail::pi;
using detail::str;

const detail::Checks checks{"dda::makeLandform"};
const double rowPitch = 0.5*std::sqrt(3.0);   // row spacing / d

// Half width of the centres' triangle at row r, in units of d
double rowHalfWidth(int nBase, double alpha, int r)
{
    return 0.5*(nBase - 1) - r*rowPitch/std::tan(alpha);
}

// Lattice points of row r inside [-w, w] (units of d), with the tolerance of the file comment
int countRow(int nBase, int r, double w)
{
    if (w < -1e-9) return 0;
    const bool centred = (nBase - 1 + r) % 2 == 0;   // lattice contains x = 0
    return centred ? 2*int(std::floor(w + 1e-9)) + 1 : 2*int(std::floor(w + 0.5 + 1e-9));
}

} // namespace

int landformRowCount(int nBase, double alpha, int r)
{
    if (nBase < 1 || r < 0 || !(alpha > 0.0)) return 0;
    return countRow(nBase, r, rowHalfWidth(nBase, alpha, r));
}

Landform makeLandform(const LandformGeometry& g)
{
    if (!(g.alpha > 0.0) || !(g.alpha <= pi/3.0 + 1e-12))
        checks.fail("alpha must be in (0, 60] degrees, got " + str(g.alpha*180.0/pi) + " degrees");
    if (!(g.d > 0.0) || !std::isfinite(g.d)) checks.fail("d must be > 0, got " + str(g.d));
    if (!(g.rho > 0.0) || !std::isfinite(g.rho)) checks.fail("rho must be > 0, got " + str(g.rho));

    int nBase = g.nBase;
    if (nBase == 0)
    {
        if (!(g.height >= 2.0*g.d) || !std::isfinite(g.height))
            checks.fail("height must be >= 2 d = " + str(2.0*g.d) + " m, got " + str(g.height)
                        + " m");
        // d + W0 tan(alpha) <= h with W0 = (nBase - 1) d/2
        const double w0 = (g.height - g.d)/std::tan(g.alpha);
        nBase = 1 + int(std::floor(2.0*w0/g.d + 1e-9));
        if (nBase < 2) nBase = 2;
    }
    if (nBase < 2) checks.fail("nBase must be >= 2, got " + std::to_string(nBase));
    if (nBase > 200000) checks.fail("nBase " + std::to_string(nBase) + " is unreasonably large");

    Landform heap;
    heap.nBase = nBase;
    heap.alpha = g.alpha;
    heap.d = g.d;
    heap.halfWidth = 0.5*(nBase - 1)*g.d;
    heap.apexY = 0.5*g.d + heap.halfWidth*std::tan(g.alpha);

    for (int r = 0;; ++r)
    {
        const double w = rowHalfWidth(nBase, g.alpha, r);
        const int n = countRow(nBase, r, w);
        if (n == 0) break;
        // leftmost lattice point inside [-w, w]: x = (-(n - 1)/2 + j) d, j = 0 .. n-1
        // (the row's points are symmetric about 0, spaced d)
        const double y = 0.5*g.d + r*rowPitch*g.d;
        for (int j = 0; j < n; ++j)
        {
            Disc disc;
            disc.x = (j - 0.5*(n - 1))*g.d;
            disc.y = y;
            disc.d = g.d;
            disc.rho = g.rho;
            disc.fixed = g.fixedBase && r == 0;
            heap.discs.push_back(disc);
            heap.row.push_back(r);
            if (y + 0.5*g.d > heap.topY) heap.topY = y + 0.5*g.d;
        }
        heap.rows = r + 1;
    }
    return heap;
}

Wall landformFloor(const Landform& heap)
{
    Wall w;
    w.x0 = -heap.halfWidth - 1.5*heap.d; w.y0 = 0.0;
    w.x1 =  heap.halfWidth + 1.5*heap.d; w.y1 = 0.0;
    w.name = "floor";
    return w;
}

FaceFit fitFace(const std::vector<Disc>& discs, double d, double alpha, double halfWidth,
                int side)
{
    // outermost disc of every row on the chosen side
    std::map<int, const Disc*> outer;
    for (const Disc& disc : discs)
    {
        const int r = int(std::lround((disc.y - 0.5*d)/(rowPitch*d)));
        auto it = outer.find(r);
        if (it == outer.end() || side*disc.x > side*it->second->x) outer[r] = &disc;
    }
    FaceFit fit;
    if (outer.size() < 3) return fit;
    outer.erase(std::prev(outer.end()));   // the apex row belongs to both faces

    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    const double n = double(outer.size());
    // ideal side line through (side W0, d/2) at alpha: unit normal (cos a, side sin a)... use
    // distance = |(x - x0) sin a * side... | written out below
    const double x0 = side*halfWidth, y0 = 0.5*d;
    const double sa = std::sin(alpha), ca = std::cos(alpha);
    for (const auto& [r, disc] : outer)
    {
        sx += disc->x; sy += disc->y; sxx += disc->x*disc->x; sxy += disc->x*disc->y;
        // the line's direction (-side cos a, sin a): distance = |cross product|
        const double ex = disc->x - x0, ey = disc->y - y0;
        const double dist = std::abs(ex*sa + side*ey*ca);
        if (dist > fit.largestOffset) fit.largestOffset = dist;
    }
    const double slope = (n*sxy - sx*sy)/(n*sxx - sx*sx);
    fit.angle = std::atan(std::abs(slope));
    fit.points = int(outer.size());
    return fit;
}

} // namespace dda
