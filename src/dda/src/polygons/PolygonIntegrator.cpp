#include "dda/polygons/PolygonIntegrator.hpp"
#include "dda/ContactPass.hpp"
#include "dda/Error.hpp"
#include "dda/polygons/PolygonEnergyConsistentIntegrator.hpp"

#include <cmath>
#include <limits>
#include <sstream>

namespace dda {

double polygonSceneCriticalStep(const PolygonScene& scene)
{
    const World& world = scene.world;
    const std::size_t bodies = world.discs.size() + scene.polygons.size();
    if (bodies == 0 || (bodies == 1 && !world.models.walls))
        return std::numeric_limits<double>::infinity();
    const double share = bodies > 1 ? 2.0 : 1.0;
    const ContactSettings& law = world.settings.contact;
    const double zeta = world.models.damping ? law.normalDamping : 0.0;
    const double dampingFactor = std::sqrt(1.0 + zeta*zeta) - zeta;

    double dtCrit = std::numeric_limits<double>::infinity();
    auto body = [&](double mNormal, double mTangential) {
        dtCrit = std::min(dtCrit, 2.0*std::sqrt(mNormal/share/law.kn)*dampingFactor);
        if (world.models.friction)
            dtCrit = std::min(dtCrit, 2.0*std::sqrt(mTangential/share/law.kt));
    };
    for (const Disc& d : world.discs)
    {
        if (d.fixed) continue;
        const double r = d.radius();
        body(d.mass, 1.0/(1.0/d.mass + r*r/d.inertia));
    }
    for (const PolygonBody& p : scene.polygons)
    {
        if (p.fixed) continue;
        const double R = p.boundingRadius;
        const double m = 1.0/(1.0/p.mass + R*R/p.inertia);
        body(m, m);
    }
    return dtCrit;
}

PolygonExplicitIntegrator::PolygonExplicitIntegrator(ExplicitSettings settings)
:
    settings_(settings)
{
    if (!(settings_.safetyFactor > 0.0 && settings_.safetyFactor <= 1.0))
    {
        std::ostringstream os;
        os << "dda::PolygonExplicitIntegrator: safetyFactor must be in (0, 1], got "
           << settings_.safetyFactor;
        throw Error(os.str());
    }
}

double PolygonExplicitIntegrator::stableStep(const PolygonScene& scene) const
{
    return settings_.safetyFactor*polygonSceneCriticalStep(scene);
}

std::string PolygonExplicitIntegrator::stableStepBasis(const PolygonScene& scene) const
{
    std::ostringstream os;
    os << "safety factor " << settings_.safetyFactor << " times the critical step "
       << polygonSceneCriticalStep(scene) << " of the stiffest contact of the polygon scene, kn "
       << scene.world.settings.contact.kn;
    return os.str();
}

void accumulateForces(const PolygonScene& scene, DiscForces& discForces, DiscForces& polygonForces)
{
    accumulateForces(scene.world, discForces);
    const std::size_t n = scene.polygons.size();
    polygonForces.fx.resize(n);
    polygonForces.fy.resize(n);
    polygonForces.torque.resize(n);
    for (std::size_t a = 0; a < n; ++a)
    {
        const PolygonBody& p = scene.polygons[a];
        polygonForces.fx[a] = scene.weightX(p) + p.extFx;
        polygonForces.fy[a] = scene.weightY(p) + p.extFy;
        polygonForces.torque[a] = p.extTorque;
    }
    for (const PolygonContact& c : scene.contacts.contacts)
    {
        // on i: F = -fN n + fT t at the contact point; on k: -F
        const double fx = -c.fN*c.nx - c.fT*c.ny;
        const double fy = -c.fN*c.ny + c.fT*c.nx;
        const PolygonBody& P = scene.polygons[c.i];
        polygonForces.fx[c.i] += fx;
        polygonForces.fy[c.i] += fy;
        polygonForces.torque[c.i] += (c.px - P.x)*fy - (c.py - P.y)*fx;
        if (c.kind == PolygonContactKind::polygonPolygon)
        {
            const PolygonBody& Q = scene.polygons[c.k];
            polygonForces.fx[c.k] -= fx;
            polygonForces.fy[c.k] -= fy;
            polygonForces.torque[c.k] -= (c.px - Q.x)*fy - (c.py - Q.y)*fx;
        }
        else if (c.kind == PolygonContactKind::polygonDisc)
        {
            const Disc& D = scene.world.discs[c.k];
            discForces.fx[c.k] -= fx;
            discForces.fy[c.k] -= fy;
            discForces.torque[c.k] -= (c.px - D.x)*fy - (c.py - D.y)*fx;
        }
    }
}

namespace {

template<class Body>
double kickDrift(Body& b, double fx, double fy, double tz, double h, double dt)
{
    b.vx += h*fx/b.mass;
    b.vy += h*fy/b.mass;
    b.omega += h*tz/b.inertia;
    b.x += dt*b.vx;
    b.y += dt*b.vy;
    b.theta += dt*b.omega;
    return dt*(b.extFx*b.vx + b.extFy*b.vy + b.extTorque*b.omega);
}

template<class Body>
bool kick(Body& b, double fx, double fy, double tz, double h)
{
    b.vx += h*fx/b.mass;
    b.vy += h*fy/b.mass;
    b.omega += h*tz/b.inertia;
    return std::isfinite(b.x + b.y + b.theta + b.vx + b.vy + b.omega);
}

} // namespace

// 1. stable step: dt checked against it
void PolygonExplicitIntegrator::checkStep(const PolygonScene& scene, double dt) const
{
    const World& world = scene.world;
    const double dtMax = stableStep(scene);
    if (!(dt > 0.0) || dt > dtMax)
    {
        std::ostringstream os;
        os.precision(6);
        os << "dda::PolygonExplicitIntegrator: deltaT = " << dt << " s ";
        if (!(dt > 0.0)) os << "must be > 0";
        else
            os << "exceeds the stable step " << dtMax << " s (critical step "
               << polygonSceneCriticalStep(scene) << " s, kn = " << world.settings.contact.kn
               << " N/m, kt = " << world.settings.contact.kt << " N/m, safety factor "
               << settings_.safetyFactor << "); lower deltaT";
        throw Error(os.str());
    }
}

// the state at n of every body, for a step that goes wrong
void PolygonExplicitIntegrator::backUp(const PolygonScene& scene)
{
    const std::vector<Disc>& discs = scene.world.discs;
    const std::vector<PolygonBody>& polys = scene.polygons;
    discBackup_.resize(discs.size());
    polygonBackup_.resize(polys.size());
    for (std::size_t a = 0; a < discs.size(); ++a)
    {
        const Disc& d = discs[a];
        discBackup_[a] = {d.x, d.y, d.theta, d.vx, d.vy, d.omega};
    }
    for (std::size_t a = 0; a < polys.size(); ++a)
    {
        const PolygonBody& p = polys[a];
        polygonBackup_[a] = {p.x, p.y, p.theta, p.vx, p.vy, p.omega};
    }
}

// 7. non-finite state: the scene as it was (bodies and contact lists), and the reason
void PolygonExplicitIntegrator::restoreAndThrow(PolygonScene& scene, double dt)
{
    World& world = scene.world;
    world.contacts.contacts.swap(next_.contacts);
    scene.contacts.contacts.swap(polygonNext_.contacts);
    for (std::size_t a = 0; a < world.discs.size(); ++a)
    {
        Disc& d = world.discs[a];
        const Kinematics& k = discBackup_[a];
        d.x = k.x; d.y = k.y; d.theta = k.theta; d.vx = k.vx; d.vy = k.vy; d.omega = k.omega;
    }
    for (std::size_t a = 0; a < scene.polygons.size(); ++a)
    {
        PolygonBody& p = scene.polygons[a];
        const Kinematics& k = polygonBackup_[a];
        p.x = k.x; p.y = k.y; p.theta = k.theta; p.vx = k.vx; p.vy = k.vy; p.omega = k.omega;
    }
    std::ostringstream os;
    os << "dda::PolygonExplicitIntegrator: non-finite state in the step from time "
       << world.time << " s with deltaT = " << dt << " s (step "
       << world.diagnostics.steps + 1 << "); the state before the step is kept";
    throw Error(os.str());
}

StepReport PolygonExplicitIntegrator::step(PolygonScene& scene, double dt)
{
    World& world = scene.world;
    checkStep(scene, dt);
    if (!scene.contactsCurrent || !world.contactsCurrent) evaluateContacts(scene);
    std::vector<Disc>& discs = world.discs;
    std::vector<PolygonBody>& polys = scene.polygons;
    backUp(scene);

    // 2.-4. F_n, half kick, drift
    accumulateForces(scene, discForces_, polygonForces_);
    const double h = 0.5*dt;
    double discWork = 0.0, polygonWork = 0.0;
    for (std::size_t a = 0; a < discs.size(); ++a)
        if (!discs[a].fixed)
            discWork += kickDrift(discs[a], discForces_.fx[a], discForces_.fy[a],
                                  discForces_.torque[a], h, dt);
    for (std::size_t a = 0; a < polys.size(); ++a)
        if (!polys[a].fixed)
            polygonWork += kickDrift(polys[a], polygonForces_.fx[a], polygonForces_.fy[a],
                                     polygonForces_.torque[a], h, dt);

    // 5. contact passes at x_{n+1} with v_{n+1/2}
    const ContactPassResult pass = updateContacts(world, world.contacts, dt, broadPhase_, pairs_, next_);
    long fallbacks = 0;
    const PolygonContactPassResult ppass = updatePolygonContacts(scene, scene.contacts, dt,
                                                                 polygonNext_, &fallbacks);
    world.contacts.contacts.swap(next_.contacts);
    scene.contacts.contacts.swap(polygonNext_.contacts);

    // 6. F_{n+1}, second half kick
    accumulateForces(scene, discForces_, polygonForces_);
    bool finite = true;
    for (std::size_t a = 0; a < discs.size(); ++a)
        if (!discs[a].fixed)
            finite = kick(discs[a], discForces_.fx[a], discForces_.fy[a], discForces_.torque[a], h) && finite;
    for (std::size_t a = 0; a < polys.size(); ++a)
        if (!polys[a].fixed)
            finite = kick(polys[a], polygonForces_.fx[a], polygonForces_.fy[a],
                          polygonForces_.torque[a], h) && finite;

    // 7. commit or restore
    if (!finite) restoreAndThrow(scene, dt);
    world.time += dt;
    world.energy.dissipatedFriction += pass.frictionDissipation;
    world.energy.dissipatedDamping += pass.dampingDissipation;
    world.energy.externalWork += discWork;
    scene.polygonEnergy.dissipatedFriction += ppass.frictionDissipation;
    scene.polygonEnergy.dissipatedDamping += ppass.dampingDissipation;
    scene.polygonEnergy.externalWork += polygonWork;
    scene.updateEnergy();
    scene.ccdFallbacks += fallbacks;
    world.diagnostics.largestOverlapRatio = pass.largestOverlapRatio;
    scene.largestPolygonOverlapRatio = ppass.largestOverlapRatio;
    ++world.diagnostics.steps;
    return StepReport{};
}

std::unique_ptr<PolygonIntegrator> makePolygonIntegrator(const std::string& name,
                                                         const ExplicitSettings& settings,
                                                         const ImplicitSettings& implicitSettings)
{
    if (name == "explicit") return std::make_unique<PolygonExplicitIntegrator>(settings);
    if (name == "energyConsistent")
        return std::make_unique<PolygonEnergyConsistentIntegrator>(implicitSettings);
    throw Error("dda::makePolygonIntegrator: unknown integrator '" + name
                + "'; valid integrators for polygon scenes are explicit, energyConsistent");
}

} // namespace dda
