#include "dda/HexPile.hpp"
#include "dda/Error.hpp"

#include <cmath>
#include <string>

namespace dda {

std::vector<Disc> makeHexPile(int nBase, int rows, double d, double rho, bool fixedBase)
{
    if (nBase < 1 || rows < 1 || rows > nBase || !(d > 0.0) || !(rho > 0.0))
        throw Error("dda::makeHexPile: need 1 <= rows <= nBase, d > 0, rho > 0 (nBase "
                    + std::to_string(nBase) + ", rows " + std::to_string(rows) + ")");
    std::vector<Disc> discs;
    discs.reserve(std::size_t(rows)*(2*nBase - rows + 1)/2);
    const double dy = 0.5*std::sqrt(3.0)*d;
    for (int r = 0; r < rows; ++r)
        for (int j = 0; j < nBase - r; ++j)
        {
            Disc disc;
            disc.x = (0.5*r + j)*d;
            disc.y = 0.5*d + r*dy;
            disc.d = d;
            disc.rho = rho;
            disc.fixed = fixedBase && r == 0;
            discs.push_back(disc);
        }
    return discs;
}

Wall hexPileFloor(int nBase, double d)
{
    Wall w;
    w.x0 = -1.5*d; w.y0 = 0.0;
    w.x1 = (nBase + 0.5)*d; w.y1 = 0.0;
    w.name = "floor";
    return w;
}

int hexPileBaseFor(int n)
{
    int b = 1;
    while (b*(b + 1)/2 < n) ++b;
    return b;
}

} // namespace dda
