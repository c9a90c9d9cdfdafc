#include "dda/SingleGrainThreshold.hpp"
#include "dda/ContactPass.hpp"
#include "dda/Error.hpp"
#include "dda/IntegratorFactory.hpp"
#include "dda/LingCriterion.hpp"

#include "common/Checks.hpp"
#include "thresholds/RampedLoadRun.hpp"
#include "thresholds/ThresholdBisection.hpp"
#include "thresholds/ThresholdScene.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace dda {

namespace {

using detail::pi;
using detail::str;

const detail::Checks checks{"dda::SingleGrainThreshold"};

constexpr int grainIndex = 2;  // grain 3 of the paper's Fig. 1

} // namespace

const char* toString(MotionMode mode)
{
    switch (mode)
    {
        case MotionMode::rolling: return "rolling";
        case MotionMode::sliding: return "sliding";
        case MotionMode::lifting: return "lifting";
        default: return "none";
    }
}

SingleGrainThreshold::SingleGrainThreshold(const SingleGrainSettings& settings, double d)
:
    settings_(settings),
    d_(d),
    fluidForces_(settings.fluid, settings.forces, settings.shape)
{
    const SingleGrainSettings& s = settings_;
    checkSettings("grain diameter d");

    m_ = grainMass(s.shape, d, s.rhoS);
    W_ = submergedWeight(s.shape, d, s.rhoS, s.g, s.fluid);
    const double r = 0.5*d;

    // --- stiffness: knScaled = kn d/W, or kn as given -------------------------------------
    const ContactSettings contact = checks.scaledContact(s.contact, s.knScaled, W_, d);
    kn_ = contact.kn;
    kt_ = contact.kt;

    // --- static seat: N = W/(2 sin a), |x3 - x_1,2| = d - N/kn -----------------------------
    double delta = 0.0;
    for (int it = 0; it < 100; ++it)
    {
        const double l = d - delta;
        const double sinA = std::sqrt(l*l - r*r)/l;
        const double next = W_/(2.0*sinA)/kn_;
        if (!(next < 0.5*d)) { delta = next; break; }  // hopelessly soft
        if (std::abs(next - delta) <= 1e-15*d) { delta = next; break; }
        delta = next;
    }
    overlap_ = delta/d;
    if (!(overlap_ <= s.maxStaticOverlap))
        checks.fail("the static overlap of the grain, " + str(overlap_) + " d (d = " + str(d)
                    + " m, kn = " + str(kn_) + " N/m), exceeds maxStaticOverlap "
                    + str(s.maxStaticOverlap) + ": raise "
                    + (s.knScaled > 0 ? std::string("knScaled")
                       : std::string("contact kn (or give knScaled, kn = knScaled W/d)")));
    const double l = d - delta;
    const double h = std::sqrt(l*l - r*r);
    beta_ = pivotNx_ = pivotNy_ = std::numeric_limits<double>::quiet_NaN();

    // --- the scene --------------------------------------------------------------------------
    const SceneSettings scene = detail::thresholdScene(s.shape, s.g, s.fluid, contact);
    Disc a, b, c;
    a.x = -r; b.x = r; c.x = 0.0;
    a.y = b.y = 0.0; c.y = h;
    a.d = b.d = c.d = d;
    a.rho = b.rho = c.rho = s.rhoS;
    a.fixed = b.fixed = true;
    try
    {
        scene_.emplace(scene, std::vector<Disc>{a, b, c});
        evaluateContacts(*scene_);
    }
    catch (const Error& e)
    {
        checks.fail(std::string("building the set-up: ") + e.what());
    }

    // --- time scales ----------------------------------------------------------------------
    const Disc& grain = scene_->discs[grainIndex];
    double mk = m_/kn_;                                      // normal, against a fixed grain
    if (scene_->models.friction)
    {
        const double mT = m_/(1.0 + m_*r*r/grain.inertia);    // contact point with spin
        mk = std::min(mk, mT/kt_);
    }
    tc_ = pi*std::sqrt(mk);
    tg_ = std::sqrt(d*m_/W_);                                // sqrt(d/g'), g' = W/m
    dt_ = tc_/s.stepsPerContactTime;

    newIntegrator_ = s.newIntegrator;
    if (!newIntegrator_)
        newIntegrator_ = [name = s.integrator, e = s.explicitSettings, i = s.implicitSettings]
                         { return makeIntegrator(name, e, i); };
    setUpRuns();

    // --- the penalty's contact angle at the threshold -------------------------------------
    // F/W does not depend on the shape (GrainFluidForces.hpp): solve with the sphere's laws.
    LingCriterionSettings ling;
    ling.shape = ParticleShape::sphere;
    const double Wsph = submergedWeight(ParticleShape::sphere, d, s.rhoS, s.g, s.fluid);
    double angle = pi/3.0;
    for (int it = 0; it < 20; ++it)
    {
        ling.compacityAngle = angle;
        const CriticalShear crit = lingCriticalShear(ThresholdLimit::rolling, d, s.rhoS, s.g,
                                                     s.fluid, s.forces, ling);
        const GrainFlowForces f = lingForces(crit.uStar, d, s.fluid, s.forces);
        const double N2overW = std::hypot(f.drag, Wsph - f.lift)/Wsph;
        const double eps = N2overW*W_/(kn_*d);
        const double next = std::acos(std::min(1.0, 0.5*(1.0 - eps)));
        if (std::abs(next - angle) < 1e-14) { angle = next; break; }
        angle = next;
    }
    penaltyAngle_ = angle;
}

void SingleGrainThreshold::setUpRuns()
{
    const SingleGrainSettings& s = settings_;
    std::unique_ptr<Integrator> probe;
    try
    {
        probe = newIntegrator_();
    }
    catch (const Error& e)
    {
        checks.fail(e.what());
    }
    if (probe)
    {
        const double stable = probe->stableStep(*scene_);
        if (dt_ > stable)
            checks.fail("deltaT = t_c/stepsPerContactTime = " + str(dt_) + " s is above the "
                        + std::string(probe->name()) + " integrator's stable step "
                        + str(stable) + " s: raise stepsPerContactTime above "
                        + str(tc_/stable));
    }

    const double d = d_;
    nRamp_ = long(std::ceil(s.rampTime*tg_/dt_));
    nWindow_ = long(std::ceil(s.window*tg_/dt_));
    const double total = double(nRamp_) + double(nWindow_);
    if (total > double(s.maxStepsPerRun))
        checks.fail("a run needs " + str(total) + " steps (rampTime + window = "
                    + str(s.rampTime + s.window) + " t_g, t_g = " + str(tg_) + " s, deltaT = "
                    + str(dt_) + " s, kn = " + str(kn_) + " N/m, kn d/W = " + str(kn_*d/W_)
                    + "), more than maxStepsPerRun " + str(s.maxStepsPerRun) + ": lower "
                    + (s.knScaled > 0 ? "knScaled"
                       : "contact kn (or give knScaled, kn = knScaled W/d)")
                    + ", stepsPerContactTime or window, or raise maxStepsPerRun");
}

void SingleGrainThreshold::checkSettings(const char* dName) const
{
    const SingleGrainSettings& s = settings_;
    checks.requirePositive(d_, dName);
    checks.requirePositive(s.g, "gravity |g|");
    checks.requireDenserThanFluid(s.rhoS, s.fluid.rho,
                                  " (a grain that floats has no threshold of motion)");
    checks.requirePositive(s.stepsPerContactTime, "stepsPerContactTime");
    checks.requirePositive(s.window, "window");
    checks.requirePositive(s.motionTolerance, "motionTolerance");
    checks.requirePositive(s.maxStaticOverlap, "maxStaticOverlap");
    checks.requireNonNegative(s.rampTime, "rampTime");
    if (s.maxStepsPerRun < 1)
        checks.fail("maxStepsPerRun must be >= 1, got " + str(s.maxStepsPerRun));
}

double SingleGrainThreshold::theta(double uStar) const
{
    return shieldsNumber(uStar, d_, settings_.rhoS, settings_.g, settings_.fluid);
}

double SingleGrainThreshold::uStarOfTheta(double th) const
{
    return uStarOfShieldsNumber(th, d_, settings_.rhoS, settings_.g, settings_.fluid);
}

double SingleGrainThreshold::penaltyRollingTheta() const
{
    const SingleGrainSettings& s = settings_;
    LingCriterionSettings ling;
    ling.shape = ParticleShape::sphere;
    ling.compacityAngle = penaltyAngle_;
    return lingCriticalShear(ThresholdLimit::rolling, d_, s.rhoS, s.g, s.fluid, s.forces, ling)
        .theta;
}

MotionResult SingleGrainThreshold::isMoving(double uStar) const
{
    if (!(uStar >= 0.0) || !std::isfinite(uStar)) checks.fail("u* must be >= 0, got " + str(uStar));
    World world = *scene_;
    std::unique_ptr<Integrator> integrator = newIntegrator_();
    const bool polygon = !world.polygons.empty();   // grain 3 a polygon: polygons[0]

    ExposedGrain exposed;       // flow along +x, bed normal +y (see the header)
    if (!polygon) exposed.disc = grainIndex;
    exposed.uStar = uStar;
    const GrainLoad load = fluidForces_.load(d_, exposed);

    auto runOf = [&](const auto& start, auto&& grain, auto&& touching)
    {
        return detail::rampedLoadRun(
            uStar, load, start, grain,
            [&] { integrator->step(world, dt_); },
            touching,
            [&](long n, const Error& e) {
                checks.fail("d = " + str(d_) + " m, u* = " + str(uStar) + " m/s, step "
                            + str(n) + " of " + str(nRamp_ + nWindow_) + ": " + e.what());
            },
            nRamp_, nWindow_, dt_, d_, settings_.motionTolerance*d_);
    };
    if (polygon)
        return runOf(scene_->polygons[0], [&]() -> PolygonBody& { return world.polygons[0]; },
                     [&] { return !world.contacts.empty(); });
    return runOf(scene_->discs[grainIndex], [&]() -> Disc& { return world.discs[grainIndex]; },
                 [&] { return world.contacts.touchesDisc(grainIndex); });
}

double SingleGrainThreshold::tippingTheta() const
{
    const SingleGrainSettings& s = settings_;
    LingCriterionSettings ling;
    ling.shape = ParticleShape::sphere;   // F/W does not depend on the shape
    ling.compacityAngle = beta_;
    return lingCriticalShear(ThresholdLimit::rolling, d_, s.rhoS, s.g, s.fluid, s.forces, ling)
        .theta;
}

double SingleGrainThreshold::tippingFriction() const
{
    const SingleGrainSettings& s = settings_;
    const double u = uStarOfTheta(tippingTheta());
    const GrainFlowForces f = lingForces(u, d_, s.fluid, s.forces);
    const double W = submergedWeight(ParticleShape::sphere, d_, s.rhoS, s.g, s.fluid);
    // force of the downstream grain on the polygon: (-F_d, W - F_l); n from polygon to disc
    const double Fx = -f.drag, Fy = W - f.lift;
    const double Fn = Fx*pivotNx_ + Fy*pivotNy_, Ft = -Fx*pivotNy_ + Fy*pivotNx_;
    return std::abs(Ft)/std::abs(Fn);
}

MotionResult SingleGrainThreshold::run(double uStar, ThresholdSearch& s) const
{
    const MotionResult r = isMoving(uStar);
    ++s.runs;
    s.steps += r.steps;
    return r;
}

void SingleGrainThreshold::finish(ThresholdSearch& s, const MotionResult& atHi) const
{
    s.thetaLo = theta(s.uStarLo);
    s.thetaHi = theta(s.uStarHi);
    s.theta = 0.5*(s.thetaLo + s.thetaHi);
    s.uStar = uStarOfTheta(s.theta);
    s.relativeWidth = (s.thetaHi - s.thetaLo)/s.theta;
    s.mode = atHi.mode;
}

ThresholdSearch SingleGrainThreshold::bisection(double relativeWidth, double uStarEstimate,
                                                int maxRuns) const
{
    checks.requirePositive(relativeWidth, "relativeWidth");
    checks.requirePositive(uStarEstimate, "the u* estimate");
    ThresholdSearch s;
    const auto bracket = detail::bisectThreshold<MotionResult>(
        relativeWidth, uStarEstimate,
        [&](double u) { return run(u, s); },
        [&](double u) { return theta(u); },
        [&](const char* what, double lo, double hi) {
            if (s.runs >= maxRuns)
                checks.fail("d = " + str(d_) + " m: " + what + " within " + str(maxRuns)
                            + " runs (last bracket u* " + str(lo) + " .. " + str(hi)
                            + " m/s); check motionTolerance and window");
        });
    s.uStarLo = bracket.lo;
    s.uStarHi = bracket.hi;
    finish(s, bracket.atHi);
    return s;
}

ThresholdSearch SingleGrainThreshold::ramp(double uStarStart, double deltaUStar, int maxRuns) const
{
    checks.requirePositive(uStarStart, "the ramp's start u*");
    checks.requirePositive(deltaUStar, "deltaUStar");
    ThresholdSearch s;
    MotionResult r = run(uStarStart, s);
    if (r.moving)
        checks.fail("d = " + str(d_) + " m: the grain moves already at the ramp's start u* = "
                    + str(uStarStart) + " m/s: start lower");
    long k = 0;
    while (!r.moving)
    {
        if (s.runs >= maxRuns)
            checks.fail("d = " + str(d_) + " m: no motion within " + str(maxRuns)
                        + " ramp runs (u* up to " + str(uStarStart + k*deltaUStar)
                        + " m/s): raise deltaUStar");
        ++k;
        r = run(uStarStart + k*deltaUStar, s);
    }
    s.uStarLo = uStarStart + (k - 1)*deltaUStar;
    s.uStarHi = uStarStart + k*deltaUStar;
    finish(s, r);
    return s;
}

} // namespace dda
