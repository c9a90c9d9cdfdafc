// The polygon grain of the single-grain threshold (dda/polygons/PolygonGrain.hpp): its shape
// and SingleGrainThreshold's constructor that seats it on the two discs.
#include "dda/polygons/PolygonGrain.hpp"
#include "dda/Error.hpp"
#include "dda/LingCriterion.hpp"
#include "dda/ContactPass.hpp"
#include "dda/polygons/PolygonCollision.hpp"
#include "dda/IntegratorFactory.hpp"

#include "common/Checks.hpp"
#include "thresholds/ThresholdScene.hpp"

#include <cmath>
#include <limits>
#include <memory>
#include <vector>

namespace dda {

namespace {

using detail::pi;
using detail::str;

const detail::Checks checks{"dda::SingleGrainThreshold"};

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

SingleGrainThreshold::SingleGrainThreshold(const SingleGrainSettings& settings,
                                           const PolygonGrainShape& shape, double d)
:
    settings_(settings),
    d_(d),
    fluidForces_(settings.fluid, settings.forces, settings.shape)
{
    const SingleGrainSettings& s = settings_;
    checkSettings("equivalent diameter d");

    // W: the polygon's volume is the disc's of diameter d (A = pi d^2/4, PolygonBody.hpp)
    W_ = submergedWeight(s.shape, d, s.rhoS, s.g, s.fluid);
    const ContactSettings contact = checks.scaledContact(s.contact, s.knScaled, W_, d);
    kn_ = contact.kn;
    kt_ = contact.kt;
    penaltyAngle_ = std::numeric_limits<double>::quiet_NaN();

    const SceneSettings scene = detail::thresholdScene(s.shape, s.g, s.fluid, contact);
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
    m_ = p.mass;
    newIntegrator_ = s.newIntegrator;
    if (!newIntegrator_)
        newIntegrator_ = [name = s.integrator, e = s.explicitSettings, i = s.implicitSettings]
                         { return makeIntegrator(name, e, i); };
    setUpRuns();
}

} // namespace dda
