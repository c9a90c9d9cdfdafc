#include "dda/LingCriterion.hpp"

#include "common/Names.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>

namespace dda {

namespace {

constexpr double pi = 3.14159265358979323846;

using Residual = std::function<double(double)>;

// Grows hi from the scale until residual(hi) >= 0; residual(lo) < 0 is the caller's.
double expandBracket(const Residual& residual, double lo, double scale)
{
    double hi = std::max(2.0*lo, scale);
    for (int it = 0; it < 2100; ++it)
    {
        if (residual(hi) >= 0.0) return hi;
        hi *= 2.0;
        if (!std::isfinite(hi)) break;
    }
    throw std::runtime_error("lingCriticalShear: no u* reaches the limit (no bracket found)");
}

// Bisection on [lo, hi] with residual(lo) < 0 <= residual(hi). On a residual that is
// increasing with upward jumps (each branch of the Ling laws, C_d's Newton cap included)
// it converges to the first point where the residual reaches zero.
double bisect(const Residual& residual, double lo, double hi, double relTol)
{
    for (int it = 0; it < 400 && hi - lo > relTol*hi; ++it)
    {
        const double mid = 0.5*(lo + hi);
        if (residual(mid) >= 0.0) hi = mid; else lo = mid;
    }
    return 0.5*(lo + hi);
}

} // namespace

const detail::Names<ThresholdLimit> limits{{ThresholdLimit::rolling, "rolling"},
                                           {ThresholdLimit::lifting, "lifting"}};
const char* toString(ThresholdLimit limit) { return limits.word(limit); }
bool parseThresholdLimit(const std::string& w, ThresholdLimit& l) { return limits.parse(w, l); }

double shieldsNumber(double uStar, double d, double rhoS, double g, const Fluid& fluid)
{
    return fluid.rho*uStar*uStar/((rhoS - fluid.rho)*g*d);
}

double uStarOfShieldsNumber(double theta, double d, double rhoS, double g, const Fluid& fluid)
{
    return std::sqrt(theta*(rhoS - fluid.rho)*g*d/fluid.rho);
}

double submergedWeight(ParticleShape shape, double d, double rhoS, double g, const Fluid& fluid)
{
    // physics.md, Notation: W = (rho_s - rho_f) g V
    return (rhoS - fluid.rho)*g*grainVolume(shape, d);
}

CriticalShear lingCriticalShear(ThresholdLimit limit, double d, double rhoS, double g,
                                const Fluid& fluid, const FluidForceSettings& forces,
                                const LingCriterionSettings& settings)
{
    if (!(d > 0.0)) throw std::invalid_argument("lingCriticalShear: d must be > 0");
    if (!(rhoS > fluid.rho))
        throw std::invalid_argument("lingCriticalShear: rho_s must exceed rho_f");
    if (!(g > 0.0)) throw std::invalid_argument("lingCriticalShear: g must be > 0");

    const double W = submergedWeight(settings.shape, d, rhoS, g, fluid);
    const double tanC = std::tan(settings.compacityAngle);
    // physics.md, Single grain on a bed: paper eq. 1 (rolling) and F_l = W (lifting).
    // Positive once the grain moves; -W at u* = 0.
    const auto balance = [&](const GrainFlowForces& f) {
        return limit == ThresholdLimit::rolling ? f.lift + f.drag*tanC - W : f.lift - W;
    };
    // u* at which tau d^2 = W: the natural scale to start the bracket from.
    const double uScale = std::sqrt(W/(fluid.rho*d*d));
    const double tol = settings.relativeTolerance;

    CriticalShear c{};
    c.limit = limit;
    c.atRegimeSwitch = false;

    if (!jumpsAtLaminarLimit(forces))
    {
        // One smooth law (spalding, a user's VelocityLaw): a single bracket from u* = 0.
        const Residual r = [&](double u) { return balance(lingForces(u, d, fluid, forces)); };
        c.uStar = bisect(r, 0.0, expandBracket(r, 0.0, uScale), tol);
        c.laminar = c.uStar*d/fluid.nu < forces.laminarLimit;
    }
    else
    {
        // The paper's switch: the forces jump at u*_sw = Re_lam nu/d (upwards for the rolling
        // balance, downwards for the lift), so solve each monotone branch in turn and take
        // the first u* at which the grain moves.
        const Residual rLam = [&](double u) {
            return balance(lingLaminarForces(u, d, fluid, forces)); };
        const Residual rTurb = [&](double u) {
            return balance(lingTurbulentForces(u, d, fluid, forces)); };
        const double uSwitch = std::max(0.0, forces.laminarLimit)*fluid.nu/d;

        if (uSwitch > 0.0 && (!std::isfinite(uSwitch) || rLam(uSwitch) >= 0.0))
        {
            const double hi = std::isfinite(uSwitch) ? uSwitch : expandBracket(rLam, 0.0, uScale);
            c.uStar = bisect(rLam, 0.0, hi, tol);
            c.laminar = true;
        }
        else if (uSwitch > 0.0 && rTurb(uSwitch) >= 0.0)
        {
            // Holds under the laminar law up to the switch, moves under the turbulent one.
            c.uStar = uSwitch;
            c.laminar = false;
            c.atRegimeSwitch = true;
        }
        else
        {
            c.uStar = bisect(rTurb, uSwitch, expandBracket(rTurb, uSwitch, uScale), tol);
            c.laminar = false;
        }
    }

    c.ReStar = c.uStar*d/fluid.nu;
    c.tau = fluid.rho*c.uStar*c.uStar;
    c.theta = c.tau/((rhoS - fluid.rho)*g*d);
    return c;
}

double lingThetaAtReStar(ThresholdLimit limit, double ReStar, const FluidForceSettings& forces,
                         double compacityAngle)
{
    if (!(ReStar > 0.0)) throw std::invalid_argument("lingThetaAtReStar: Re* must be > 0");
    // Unit grain in a unit fluid (d = nu = rho_f = 1): u* = Re* and tau d^2 = Re*^2, so the
    // forces divided by Re*^2 are F/(tau d^2). W/(tau d^2) = (pi/6)/theta for a sphere.
    const Fluid unit{1.0, 1.0};
    const GrainFlowForces f = lingForces(ReStar, 1.0, unit, forces);
    const double tauD2 = ReStar*ReStar;
    const double push = limit == ThresholdLimit::rolling
        ? (f.lift + f.drag*std::tan(compacityAngle))/tauD2
        : f.lift/tauD2;
    return (pi/6.0)/push;
}

double lingLaminarRollingTheta(double ReStar, double compacityAngle)
{
    // paper eq. 3 with (3/2) pi tan(theta_c) (physics.md, Drag and lift laws, typos).
    return (pi/6.0)/(1.5*pi*std::tan(compacityAngle) + 0.5*ReStar);
}

} // namespace dda
