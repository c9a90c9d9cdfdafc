#include "dda/polygons/PolygonGrainThreshold.hpp"
#include "dda/Error.hpp"
#include "dda/LingCriterion.hpp"
#include "dda/ContactPass.hpp"
#include "dda/polygons/PolygonCollision.hpp"
#include "dda/polygons/PolygonEnergyConsistentIntegrator.hpp"

#include "common/Checks.hpp"
#include "thresholds/RampedLoadRun.hpp"
#include "thresholds/ThresholdBisection.hpp"

#include <cmath>
#include <memory>
#include <vector>

namespace dda {

namespace {

using detail::pi;
using detail::str;

const detail::Checks checks{"dda::PolygonGrainThreshold"};

//! Vertical contact force on polygon 0 [N] at the current state (dt = 0: no history).
double contactLift(World& scene)
{
    evaluateContacts(scene);
    double fy = 0.0;
    for (const Contact& c : scene.contacts.contacts)
        if (polygonKind(c.kind)) fy += -c.fN*c.ny + c.fT*c.nx;     // force on i (accumulateForces)
    return fy;
}

} // namespace

std::string describe(const PolygonGrainShape& shape)
{
    if (shape.kind == PolygonGrainShape::Kind::rectangle)
        return "rectangle (aspect ratio " + str(shape.aspectRatio) + ")";
    return "regular " + std::to_string(shape.sides) + "-gon";
}

PolygonBody makeGrainPolygon(const PolygonGrainShape& shape, double dEq, double x, double y,
                             double rho, bool fixed)
{
    checks.requirePositive(dEq, "equivalent diameter d");
    const double A = 0.25*pi*dEq*dEq;
    if (shape.kind == PolygonGrainShape::Kind::rectangle)
    {
        checks.requirePositive(shape.aspectRatio, "aspectRatio");
        const double h = std::sqrt(A/shape.aspectRatio);
        return rectanglePolygon(shape.aspectRatio*h, h, x, y, rho, fixed);
    }
    const int n = shape.sides;
    if (n < 3) checks.fail("sides must be >= 3, got " + std::to_string(n));
    const double R = std::sqrt(2.0*A/(n*std::sin(2.0*pi/n)));
    // vertices 0 and 1 at -pi/2 -+ pi/n: the face between them is horizontal, at the bottom
    return regularPolygon(n, R, x, y, rho, fixed, -0.5*pi - pi/n);
}

PolygonGrainThreshold::PolygonGrainThreshold(const SingleGrainSettings& settings,
                                             const PolygonGrainShape& shape, double d)
:
    settings_(settings),
    shape_(shape),
    d_(d),
    fluidForces_(settings.fluid, settings.forces, settings.shape)
{
    const SingleGrainSettings& s = settings_;
    checks.requirePositive(d, "equivalent diameter d");
    checks.requirePositive(s.g, "gravity |g|");
    checks.requireDenserThanFluid(s.rhoS, s.fluid.rho);
    checks.requirePositive(s.stepsPerContactTime, "stepsPerContactTime");
    checks.requirePositive(s.window, "window");
    checks.requirePositive(s.motionTolerance, "motionTolerance");
    checks.requirePositive(s.maxStaticOverlap, "maxStaticOverlap");
    checks.requireNonNegative(s.rampTime, "rampTime");

    // W: the polygon's volume is the disc's of diameter d (A = pi d^2/4, PolygonBody.hpp)
    W_ = submergedWeight(s.shape, d, s.rhoS, s.g, s.fluid);
    const ContactSettings contact = checks.scaledContact(s.contact, s.knScaled, W_, d);
    kn_ = contact.kn;

    SceneSettings scene;
    scene.shape = s.shape;
    scene.gx = 0.0;
    scene.gy = -s.g;
    scene.fluid = s.fluid;
    scene.contact = contact;
    const double r = 0.5*d;
    Disc a, b;
    a.x = -r; b.x = r;
    a.d = b.d = d;
    a.rho = b.rho = s.rhoS;
    a.fixed = b.fixed = true;
    PolygonBody grain = makeGrainPolygon(shape, d, 0.0, 0.0, s.rhoS, false);
    const double R = grain.boundingRadius;
    try
    {
        registerPolygonContacts();
        scene_.emplace(scene, std::vector<Disc>{a, b}, std::vector<Wall>{},
                       std::vector<PolygonBody>{grain});
    }
    catch (const Error& e)
    {
        checks.fail(std::string("building the set-up: ") + e.what());
    }
    World& sc = *scene_;
    PolygonBody& p = sc.polygons[0];

    // --- seat: the height at which the contacts carry W ---------------------------------
    // first contact: bisection between a height clear of the discs and y = 0
    double yFree = r + R + 0.01*d, yIn = 0.0;
    for (int it = 0; it < 200 && yFree - yIn > 1e-14*d; ++it)
    {
        const double y = 0.5*(yFree + yIn);
        p.y = y;
        evaluateContacts(sc);
        (sc.contacts.empty() ? yFree : yIn) = y;
    }
    // then the overlap that carries W (the force grows monotonically as y drops)
    double yHi = yFree, yLo = yFree - 0.05*d;
    p.y = yLo;
    if (!(contactLift(sc) > W_))
        checks.fail("seating the grain: no equilibrium within 0.05 d overlap");
    for (int it = 0; it < 200 && yHi - yLo > 1e-15*d; ++it)
    {
        const double y = 0.5*(yHi + yLo);
        p.y = y;
        (contactLift(sc) > W_ ? yLo : yHi) = y;
    }
    p.y = 0.5*(yHi + yLo);
    evaluateContacts(sc);
    overlap_ = 0.0;
    const Contact* pivot = nullptr;
    for (const Contact& c : sc.contacts.contacts)
    {
        overlap_ = std::max(overlap_, -c.gN/d);
        if (c.kind == ContactKind::polygonDisc && c.k == 1 && (!pivot || c.px > pivot->px))
            pivot = &c;
    }
    if (!pivot) checks.fail("seating the grain: it does not touch the downstream grain");
    if (!(overlap_ <= s.maxStaticOverlap))
        checks.fail("the static overlap of the grain, " + str(overlap_) + " d (d = " + str(d)
                    + " m, kn = " + str(kn_) + " N/m), exceeds maxStaticOverlap "
                    + str(s.maxStaticOverlap) + ": raise knScaled");
    beta_ = std::atan2(p.y - pivot->py, pivot->px - p.x);
    pivotNx_ = pivot->nx;
    pivotNy_ = pivot->ny;

    // --- time scales (SingleGrainThreshold.hpp), the polygon's effective contact mass ----------
    const double mEff = 1.0/(1.0/p.mass + R*R/p.inertia);
    double mk = mEff/kn_;
    if (sc.models.friction) mk = std::min(mk, mEff/contact.kt);
    tc_ = pi*std::sqrt(mk);
    tg_ = std::sqrt(d*p.mass/W_);
    dt_ = tc_/s.stepsPerContactTime;
    std::unique_ptr<Integrator> probe;
    try
    {
        probe = s.newPolygonIntegrator ? s.newPolygonIntegrator()
              : makePolygonIntegrator(s.integrator, s.explicitSettings, s.implicitSettings);
    }
    catch (const Error& e)
    {
        checks.fail(e.what());
    }
    if (probe)
    {
        const double stable = probe->stableStep(sc);
        if (dt_ > stable)
            checks.fail("deltaT = t_c/stepsPerContactTime = " + str(dt_) + " s is above the "
                        + std::string(probe->name()) + " integrator's stable step "
                        + str(stable) + " s: raise stepsPerContactTime above "
                        + str(tc_/stable));
    }
    nRamp_ = long(std::ceil(s.rampTime*tg_/dt_));
    nWindow_ = long(std::ceil(s.window*tg_/dt_));
    if (double(nRamp_) + double(nWindow_) > double(s.maxStepsPerRun))
        checks.fail("a run needs " + str(nRamp_ + nWindow_) + " steps, more than maxStepsPerRun "
                    + str(s.maxStepsPerRun) + ": lower knScaled, stepsPerContactTime or window");
}

double PolygonGrainThreshold::theta(double uStar) const
{
    return shieldsNumber(uStar, d_, settings_.rhoS, settings_.g, settings_.fluid);
}

double PolygonGrainThreshold::uStarOfTheta(double th) const
{
    return uStarOfShieldsNumber(th, d_, settings_.rhoS, settings_.g, settings_.fluid);
}

double PolygonGrainThreshold::tippingTheta() const
{
    const SingleGrainSettings& s = settings_;
    LingCriterionSettings ling;
    ling.shape = ParticleShape::sphere;   // F/W does not depend on the shape
    ling.compacityAngle = beta_;
    return lingCriticalShear(ThresholdLimit::rolling, d_, s.rhoS, s.g, s.fluid, s.forces, ling)
        .theta;
}

double PolygonGrainThreshold::tippingFriction() const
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

MotionResult PolygonGrainThreshold::isMoving(double uStar) const
{
    if (!(uStar >= 0.0) || !std::isfinite(uStar)) checks.fail("u* must be >= 0, got " + str(uStar));
    World scene = *scene_;
    const SingleGrainSettings& s = settings_;
    std::unique_ptr<Integrator> integrator = s.newPolygonIntegrator
        ? s.newPolygonIntegrator()
        : makePolygonIntegrator(s.integrator, s.explicitSettings, s.implicitSettings);
    ExposedGrain exposed;       // flow along +x, bed normal +y
    exposed.uStar = uStar;
    const GrainLoad load = fluidForces_.load(d_, exposed);

    const PolygonBody& start = scene_->polygons[0];
    return detail::rampedLoadRun(
        uStar, load, start,
        [&]() -> PolygonBody& { return scene.polygons[0]; },
        [&] { integrator->step(scene, dt_); },
        [&] { return !scene.contacts.empty(); },
        [&](long n, const Error& e) {
            checks.fail("d = " + str(d_) + " m, u* = " + str(uStar) + " m/s, step " + str(n)
                        + " of " + str(nRamp_ + nWindow_) + ": " + e.what());
        },
        nRamp_, nWindow_, dt_, d_, settings_.motionTolerance*d_);
}

MotionResult PolygonGrainThreshold::run(double uStar, ThresholdSearch& s) const
{
    const MotionResult r = isMoving(uStar);
    ++s.runs;
    s.steps += r.steps;
    return r;
}

ThresholdSearch PolygonGrainThreshold::bisection(double relativeWidth, double uStarEstimate,
                                                 int maxRuns) const
{
    // SingleGrainThreshold::bisection, for the polygon's runs
    checks.requirePositive(relativeWidth, "relativeWidth");
    checks.requirePositive(uStarEstimate, "the u* estimate");
    ThresholdSearch s;
    const auto bracket = detail::bisectThreshold<MotionResult>(
        relativeWidth, uStarEstimate,
        [&](double u) { return run(u, s); },
        [&](double u) { return theta(u); },
        [&](const char* what, double, double) {
            if (s.runs >= maxRuns)
                checks.fail("d = " + str(d_) + " m: " + what + " within " + str(maxRuns)
                            + " runs");
        });
    const double lo = bracket.lo, hi = bracket.hi;
    const MotionResult& atHi = bracket.atHi;
    s.uStarLo = lo;
    s.uStarHi = hi;
    s.thetaLo = theta(lo);
    s.thetaHi = theta(hi);
    s.theta = 0.5*(s.thetaLo + s.thetaHi);
    s.uStar = uStarOfTheta(s.theta);
    s.relativeWidth = (s.thetaHi - s.thetaLo)/s.theta;
    s.mode = atHi.mode;
    return s;
}

} // namespace dda
