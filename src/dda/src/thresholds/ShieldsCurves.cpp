#include "dda/ShieldsCurves.hpp"

#include <cmath>
#include <stdexcept>

namespace dda {

const char* shieldsFitSource(ShieldsFit fit)
{
    switch (fit)
    {
        case ShieldsFit::paphitis2001:          return "Paphitis (2001)";
        case ShieldsFit::soulsbyWhitehouse1997: return "Soulsby & Whitehouse (1997)";
        case ShieldsFit::brownlie1981:          return "Brownlie (1981)";
    }
    return "unknown";
}

double paphitisTheta(double ReStar)
{
    // Paphitis (2001), mean curve (physics.md, Experimental Shields curve)
    return 0.188/(1.0 + ReStar) + 0.0475*(1.0 - 0.699*std::exp(-0.015*ReStar));
}

double soulsbyWhitehouseTheta(double Dstar)
{
    // Soulsby & Whitehouse (1997) (physics.md, Experimental Shields curve)
    return 0.30/(1.0 + 1.2*Dstar) + 0.055*(1.0 - std::exp(-0.020*Dstar));
}

double brownlieTheta(double Rep)
{
    // Brownlie (1981) (physics.md, Experimental Shields curve)
    const double x = std::pow(Rep, -0.6);
    return 0.22*x + 0.06*std::pow(10.0, -7.7*x);
}

double dimensionlessGrainSize(double d, double s, double g, double nu)
{
    return d*std::cbrt((s - 1.0)*g/(nu*nu));
}

double grainReynolds(double d, double s, double g, double nu)
{
    return std::sqrt((s - 1.0)*g*d)*d/nu;
}

ShieldsPoint shieldsFitPoint(ShieldsFit fit, double d, double s, double g, double nu)
{
    if (!(d > 0.0) || !(s > 1.0) || !(g > 0.0) || !(nu > 0.0))
        throw std::invalid_argument("shieldsFitPoint: need d > 0, s > 1, g > 0, nu > 0");
    // theta = u*^2/((s-1) g d) gives Re* = u* d/nu = Re_p sqrt(theta).
    const double Rep = grainReynolds(d, s, g, nu);
    ShieldsPoint p{};
    switch (fit)
    {
        case ShieldsFit::soulsbyWhitehouse1997:
            p.theta = soulsbyWhitehouseTheta(dimensionlessGrainSize(d, s, g, nu));
            p.ReStar = Rep*std::sqrt(p.theta);
            break;
        case ShieldsFit::brownlie1981:
            p.theta = brownlieTheta(Rep);
            p.ReStar = Rep*std::sqrt(p.theta);
            break;
        case ShieldsFit::paphitis2001:
        {
            // Solve R = Re_p sqrt(theta(R)). theta(R) < 0.188 + 0.0475, so the root lies in
            // [0, Re_p sqrt(0.2355)]; R - Re_p sqrt(theta(R)) is increasing there.
            double lo = 0.0, hi = Rep*std::sqrt(0.188 + 0.0475);
            for (int it = 0; it < 200 && hi - lo > 1e-14*hi; ++it)
            {
                const double mid = 0.5*(lo + hi);
                if (mid - Rep*std::sqrt(paphitisTheta(mid)) >= 0.0) hi = mid; else lo = mid;
            }
            p.ReStar = 0.5*(lo + hi);
            p.theta = paphitisTheta(p.ReStar);
            break;
        }
    }
    p.uStar = p.ReStar*nu/d;
    return p;
}

} // namespace dda
