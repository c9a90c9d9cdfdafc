// Schiller-Naumann drag on grains in flight (FlightDrag.hpp).

#include "dda/FlightDrag.hpp"
#include "dda/Error.hpp"
#include "common/Checks.hpp"

#include <cmath>
#include <sstream>

namespace dda {

namespace {

constexpr double pi = 3.14159265358979323846;

// Drag of the sphere [N] per unit slip speed, at slip speed w >= 0 (physics.md: Schiller-
// Naumann, the Newton value above the cap). Finite at w = 0: the Stokes limit 3 pi rho nu d.
double sphereDragRate(double d, double w, const Fluid& fluid, const FluidForceSettings& s)
{
    const double Rep = w*d/fluid.nu;
    if (Rep > s.newtonReynolds) return pi/8.0*s.newtonDragCd*fluid.rho*w*d*d;
    return 3.0*pi*fluid.rho*fluid.nu*d*(1.0 + 0.15*std::pow(Rep, 0.687));
}

} // namespace

double FlightDrag::dragRate(double d, double w) const
{
    return shapeFactor(d)*sphereDragRate(d, std::abs(w), fluid_, settings_);
}

FlightLoad FlightDrag::load(double d, double ux, double uy, double vx, double vy) const
{
    if (!(d > 0.0) || !std::isfinite(d))
    {
        std::ostringstream os;
        os << "dda::FlightDrag: diameter must be > 0, got " << d;
        throw Error(os.str());
    }
    if (!std::isfinite(ux) || !std::isfinite(uy) || !std::isfinite(vx) || !std::isfinite(vy))
    {
        std::ostringstream os;
        os << "dda::FlightDrag: non-finite velocity: fluid (" << ux << ", " << uy
           << "), grain (" << vx << ", " << vy << ")";
        throw Error(os.str());
    }
    const double wx = ux - vx, wy = uy - vy;
    FlightLoad l;
    l.slip = std::hypot(wx, wy);
    l.Rep = l.slip*d/fluid_.nu;
    l.Cd = l.Rep > 0.0 ? schillerNaumannCd(l.Rep, settings_) : 0.0;
    const double k = dragRate(d, l.slip);
    l.fx = k*wx;
    l.fy = k*wy;
    return l;
}

double terminalSettlingSpeed(ParticleShape shape, double d, double rhoS, double g,
                             const Fluid& fluid, const FluidForceSettings& settings)
{
    if (!(rhoS > fluid.rho) || !(d > 0.0) || !(g > 0.0))
    {
        std::ostringstream os;
        os << "dda::terminalSettlingSpeed: needs rhoS > rho_f, d > 0, g > 0; got rhoS " << rhoS
           << ", rho_f " << fluid.rho << ", d " << d << ", g " << g;
        throw Error(os.str());
    }
    const FlightDrag drag(fluid, settings, shape);
    const double W = (rhoS - fluid.rho)*g*grainVolume(shape, d);
    auto excess = [&](double w) { return drag.dragRate(d, w)*w - W; };
    // the drag grows monotonically with w (also across the cap, where C_d jumps up from
    // 0.438 to 0.44): bracket from the Stokes speed, above the root since C_d >= 24/Re_p
    double lo = 0.0, hi = W/drag.dragRate(d, 0.0);
    while (excess(hi) < 0.0) hi *= 2.0;
    for (int k = 0; k < 200 && hi - lo > 1e-14*hi; ++k)
    {
        const double m = 0.5*(lo + hi);
        (excess(m) < 0.0 ? lo : hi) = m;
    }
    return 0.5*(lo + hi);
}

} // namespace dda
