#include "dda/LingFluidForces.hpp"

#include "common/Names.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace dda {

namespace {

constexpr double pi = 3.14159265358979323846;

// Spalding's law constants (smooth wall), physics.md "Drag and lift laws" option.
constexpr double spaldingKappa = 0.41;
constexpr double spaldingB = 5.0;

void checkArguments(double uStar, double d, const Fluid& fluid)
{
    if (!(uStar >= 0.0) || !std::isfinite(uStar))
        throw std::invalid_argument("lingForces: uStar must be finite and >= 0");
    if (!(d > 0.0))
        throw std::invalid_argument("lingForces: grain diameter d must be > 0");
    if (!(fluid.nu > 0.0))
        throw std::invalid_argument("lingForces: viscosity nu must be > 0");
}

// Saffman-form lift, both regimes (physics.md, Drag and lift laws; paper eq. 2 and 5 with the
// exponent of (u* d/nu) corrected to -0.5): F_l = C_L rho_f nu^0.5 d^2 V_f G^0.5.
double saffmanLift(double Vf, double G, double d, const Fluid& fluid,
                   const FluidForceSettings& settings)
{
    return settings.liftCoefficient*fluid.rho*std::sqrt(fluid.nu)*d*d*Vf*std::sqrt(G);
}

// Drag (pi/8) C_d rho_f V_f^2 d^2 with Schiller-Naumann C_d, written as
// 3 pi rho_f nu d V_f (1 + 0.15 Re_p^0.687) below the Newton cap so that V_f -> 0 never
// divides by Re_p = 0.
double schillerNaumannDrag(double Vf, double Rep, double d, const Fluid& fluid,
                           const FluidForceSettings& settings)
{
    if (Rep > settings.newtonReynolds)
        return pi/8.0*settings.newtonDragCd*fluid.rho*Vf*Vf*d*d;
    return 3.0*pi*fluid.rho*fluid.nu*d*Vf*(1.0 + 0.15*std::pow(Rep, 0.687));
}

double reportedCd(double Rep, const FluidForceSettings& settings)
{
    return Rep > 0.0 ? schillerNaumannCd(Rep, settings) : 0.0;
}

} // namespace

const detail::Names<VelocityModel> models{{VelocityModel::lingSwitch, "ling"},
                                          {VelocityModel::spalding, "spalding"}};
const char* toString(VelocityModel model) { return models.word(model); }
bool parseVelocityModel(const std::string& w, VelocityModel& m) { return models.parse(w, m); }

double sphereForceFactor(ParticleShape shape, double d)
{
    return shape == ParticleShape::sphere ? 1.0 : 1.5/d;
}

double schillerNaumannCd(double Rep, const FluidForceSettings& settings)
{
    // Schiller & Naumann (1933), capped at the Newton value (physics.md, Drag and lift laws)
    if (Rep > settings.newtonReynolds) return settings.newtonDragCd;
    return 24.0/Rep*(1.0 + 0.15*std::pow(Rep, 0.687));
}

GrainFlowForces lingLaminarForces(double uStar, double d, const Fluid& fluid,
                                  const FluidForceSettings& settings)
{
    checkArguments(uStar, d, fluid);
    // Linear profile u = u*^2 z/nu sampled at z = d/2 (physics.md, Drag and lift laws;
    // paper eq. 2): V_f = u*^2 d/(2 nu), G = u*^2/nu.
    GrainFlowForces f{};
    f.laminar = true;
    f.Vf = uStar*uStar*d/(2.0*fluid.nu);
    f.shearRate = uStar*uStar/fluid.nu;
    f.Rep = f.Vf*d/fluid.nu;
    // Stokes drag 3 pi rho_f nu d V_f = (3/2) pi tau d^2, i.e. C_d = 24/Re_p.
    f.drag = 3.0*pi*fluid.rho*fluid.nu*d*f.Vf;
    f.Cd = f.Rep > 0.0 ? 24.0/f.Rep : 0.0;
    // Reduces to the paper's F_l = (1/2) Re* tau d^2 for C_L = 1.
    f.lift = saffmanLift(f.Vf, f.shearRate, d, fluid, settings);
    return f;
}

GrainFlowForces lingTurbulentForces(double uStar, double d, const Fluid& fluid,
                                    const FluidForceSettings& settings)
{
    checkArguments(uStar, d, fluid);
    // Rough-bed log law u/u* = 2.5 ln(z/z0), z0 = k_s/30, k_s = d, at z = d/2
    // (physics.md, Drag and lift laws; paper eq. 4): V_f = 2.5 u* ln 15, G = 2.5 u*/z = 5 u*/d.
    // Drag: paper eq. 5 with (V_f/u*)^2 and the V_f in C_d's Reynolds number restored.
    return sampledFlowForces(2.5*uStar*std::log(15.0), 5.0*uStar/d, d, fluid, settings, false);
}

GrainFlowForces sampledFlowForces(double Vf, double G, double d, const Fluid& fluid,
                                  const FluidForceSettings& settings, bool laminar)
{
    GrainFlowForces f{};
    f.laminar = laminar;
    f.Vf = Vf;
    f.shearRate = G;
    f.Rep = f.Vf*d/fluid.nu;
    f.drag = schillerNaumannDrag(f.Vf, f.Rep, d, fluid, settings);
    f.Cd = reportedCd(f.Rep, settings);
    f.lift = saffmanLift(f.Vf, f.shearRate, d, fluid, settings);
    return f;
}

GrainFlowForces spaldingForces(double uStar, double d, const Fluid& fluid,
                               const FluidForceSettings& settings)
{
    checkArguments(uStar, d, fluid);
    // Option beyond the paper (physics.md, Drag and lift laws: "a smooth law of the wall valid
    // across all Re*"): Spalding's law at z+ = u* (d/2)/nu gives V_f = u* u+ and
    // G = du/dz = (u*^2/nu) du+/dy+.
    const double zPlus = uStar*0.5*d/fluid.nu;
    return sampledFlowForces(uStar*spaldingUPlus(zPlus),
                             uStar*uStar/fluid.nu*spaldingSlope(zPlus), d, fluid, settings,
                             uStar*d/fluid.nu < settings.laminarLimit);
}

namespace {

//! velocityModel ling: the paper's switch at Re* = Re_lam (physics.md, Drag and lift laws)
class LingSwitchLaw final : public VelocityLaw
{
public:
    const char* name() const override { return "ling"; }
    GrainFlowForces forces(double uStar, double d, const Fluid& fluid,
                           const FluidForceSettings& settings) const override
    {
        const double ReStar = uStar*d/fluid.nu;
        return ReStar < settings.laminarLimit
            ? lingLaminarForces(uStar, d, fluid, settings)
            : lingTurbulentForces(uStar, d, fluid, settings);
    }
};

//! velocityModel spalding: Spalding's law of the wall, one law at every Re*
class SpaldingLaw final : public VelocityLaw
{
public:
    const char* name() const override { return "spalding"; }
    GrainFlowForces forces(double uStar, double d, const Fluid& fluid,
                           const FluidForceSettings& settings) const override
    {
        return spaldingForces(uStar, d, fluid, settings);
    }
};

} // namespace

const VelocityLaw& velocityLawOf(const FluidForceSettings& settings)
{
    static const LingSwitchLaw ling;
    static const SpaldingLaw spalding;
    if (settings.velocityLaw) return *settings.velocityLaw;
    return settings.velocityModel == VelocityModel::spalding
        ? static_cast<const VelocityLaw&>(spalding) : ling;
}

bool jumpsAtLaminarLimit(const FluidForceSettings& settings)
{
    return !settings.velocityLaw && settings.velocityModel == VelocityModel::lingSwitch;
}

GrainFlowForces lingForces(double uStar, double d, const Fluid& fluid,
                           const FluidForceSettings& settings)
{
    checkArguments(uStar, d, fluid);
    return velocityLawOf(settings).forces(uStar, d, fluid, settings);
}

double spaldingYPlus(double uPlus)
{
    const double k = spaldingKappa*uPlus;
    return uPlus + std::exp(-spaldingKappa*spaldingB)
        *(std::exp(k) - 1.0 - k - k*k/2.0 - k*k*k/6.0);
}

namespace {

// dy+/du+ of Spalding's law; >= 1 because exp(k) >= 1 + k + k^2/2 for k >= 0.
double spaldingDYPlusDUPlus(double uPlus)
{
    const double k = spaldingKappa*uPlus;
    return 1.0 + std::exp(-spaldingKappa*spaldingB)
        *spaldingKappa*(std::exp(k) - 1.0 - k - k*k/2.0);
}

} // namespace

double spaldingUPlus(double yPlus)
{
    if (!(yPlus >= 0.0))
        throw std::invalid_argument("spaldingUPlus: y+ must be >= 0");
    if (yPlus == 0.0) return 0.0;
    // y+(u+) is increasing with y+(u+) >= u+, so the root lies in [0, y+].
    double lo = 0.0, hi = yPlus;
    // Start from the smaller of the viscous-sublayer and log-law values.
    double u = std::min(yPlus, std::log(yPlus)/spaldingKappa + spaldingB);
    if (!(u > lo && u < hi)) u = 0.5*(lo + hi);
    for (int it = 0; it < 200; ++it)
    {
        const double r = spaldingYPlus(u) - yPlus;
        if (r > 0.0) hi = u; else lo = u;
        double next = u - r/spaldingDYPlusDUPlus(u);
        if (!(next > lo && next < hi)) next = 0.5*(lo + hi);  // safeguard: bisection
        if (std::abs(next - u) <= 1e-15*std::max(1.0, u)) return next;
        u = next;
    }
    return u;
}

double spaldingSlope(double yPlus)
{
    return 1.0/spaldingDYPlusDUPlus(spaldingUPlus(yPlus));
}

} // namespace dda
