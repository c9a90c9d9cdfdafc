#include "dda/WallShearProfile.hpp"
#include "dda/Error.hpp"

#include "io/CsvTable.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace dda {

std::vector<BedShearFace> readBedShearCsv(const std::string& path)
{
    const csv::Table t = csv::read(path);
    const std::vector<std::string> names{"x", "y", "z", "tauX", "tauY", "tauZ", "area"};
    const std::vector<int> col = csv::columns(t, names, {"x", "y", "tauX", "tauY", "area"});
    std::vector<BedShearFace> faces;
    faces.reserve(t.rows.size());
    for (const csv::Row& r : t.rows)
    {
        BedShearFace f;
        f.x = csv::number(t, r, col[0]);
        f.y = csv::number(t, r, col[1]);
        f.tauX = csv::number(t, r, col[3]);
        f.tauY = csv::number(t, r, col[4]);
        if (col[5] >= 0) f.tauZ = csv::number(t, r, col[5]);
        f.area = csv::number(t, r, col[6]);
        if (!(f.area > 0.0))
            throw Error(path + " line " + std::to_string(r.line) + ": area must be > 0, found "
                        + csv::format(f.area));
        faces.push_back(f);
    }
    if (faces.empty()) throw Error(path + ": no bed faces");
    return faces;
}

double WallShearProfile::at(double x) const
{
    if (xi.empty()) return 1.0;
    if (x <= xi.front()) return factor.front();
    if (x >= xi.back()) return factor.back();
    const std::size_t k = std::size_t(std::upper_bound(xi.begin(), xi.end(), x) - xi.begin());
    const double w = (x - xi[k - 1])/(xi[k] - xi[k - 1]);
    return (1.0 - w)*factor[k - 1] + w*factor[k];
}

double WallShearProfile::largest(double leeFactor) const
{
    double m = 0.0;
    for (std::size_t k = 0; k < xi.size(); ++k)
        m = std::max(m, std::abs(factor[k])*(xi[k] > 0.0 ? leeFactor : 1.0));
    return m;
}

WallShearProfile makeWallShearProfile(const std::vector<BedShearFace>& faces, double d,
                                      double xCrest, double refLo, double refHi,
                                      const std::string& source)
{
    const std::string where = source.empty() ? std::string("wall shear profile") : source;
    if (!(d > 0.0) || !std::isfinite(d))
        throw Error(where + ": the grain diameter d must be > 0, found " + csv::format(d));
    if (!(refLo < refHi))
        throw Error(where + ": the reference window (" + csv::format(refLo) + " "
                    + csv::format(refHi) + ") must have its first value below the second");

    // the approach flow: area-weighted mean |tau| of the reference window
    double sumA = 0.0, sumTau = 0.0;
    for (const BedShearFace& f : faces)
    {
        const double xi = (f.x - xCrest)/d;
        if (xi < refLo || xi > refHi) continue;
        sumA += f.area;
        sumTau += f.area*std::sqrt(f.tauX*f.tauX + f.tauY*f.tauY + f.tauZ*f.tauZ);
    }
    if (!(sumA > 0.0))
        throw Error(where + ": no bed face in the reference window (" + csv::format(refLo) + " "
                    + csv::format(refHi) + ") [d from the crest]");
    if (!(sumTau > 0.0))
        throw Error(where + ": the bed shear of the reference window is zero");

    WallShearProfile p;
    p.source = source;
    p.uStarRef = std::sqrt(sumTau/sumA);

    std::vector<std::size_t> order(faces.size());
    std::iota(order.begin(), order.end(), std::size_t(0));
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b) { return faces[a].x < faces[b].x; });
    std::vector<int> count;
    for (const std::size_t k : order)
    {
        const BedShearFace& f = faces[k];
        const double xi = (f.x - xCrest)/d;
        const double mag = std::sqrt(f.tauX*f.tauX + f.tauY*f.tauY + f.tauZ*f.tauZ);
        // the wall's stress on the fluid points against the flow
        const double value = (f.tauX > 0.0 ? -1.0 : 1.0)*std::sqrt(mag)/p.uStarRef;
        if (!p.xi.empty() && xi == p.xi.back())
        {
            // faces at the same x (a 3D bed): their mean
            p.factor.back() += value;
            ++count.back();
            continue;
        }
        p.xi.push_back(xi);
        p.factor.push_back(value);
        count.push_back(1);
    }
    for (std::size_t k = 0; k < p.factor.size(); ++k) p.factor[k] /= count[k];
    return p;
}

} // namespace dda
