// The explicit step's general path: velocity Verlet over every body of a World with polygons
// and the contact pass by shape pair (ExplicitIntegrator.hpp, the stages 1 - 8).
#include "dda/ContactPass.hpp"
#include "dda/Error.hpp"
#include "dda/ExplicitIntegrator.hpp"

#include <cmath>
#include <sstream>

namespace dda {

namespace {

template<class Body>
double bodyKickDrift(Body& b, double fx, double fy, double tz, double h, double dt)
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
bool bodyKick(Body& b, double fx, double fy, double tz, double h)
{
    b.vx += h*fx/b.mass;
    b.vy += h*fy/b.mass;
    b.omega += h*tz/b.inertia;
    return std::isfinite(b.x + b.y + b.theta + b.vx + b.vy + b.omega);
}

template<class Body, class Kin>
void save(const std::vector<Body>& bodies, std::vector<Kin>& out)
{
    out.resize(bodies.size());
    for (std::size_t a = 0; a < bodies.size(); ++a)
    {
        const Body& b = bodies[a];
        out[a] = {b.x, b.y, b.theta, b.vx, b.vy, b.omega};
    }
}

template<class Body, class Kin>
void restore(std::vector<Body>& bodies, const std::vector<Kin>& in)
{
    for (std::size_t a = 0; a < bodies.size(); ++a)
    {
        Body& b = bodies[a];
        const Kin& k = in[a];
        b.x = k.x; b.y = k.y; b.theta = k.theta; b.vx = k.vx; b.vy = k.vy; b.omega = k.omega;
    }
}

} // namespace

// the state at n of every body, for a step that goes wrong
void ExplicitIntegrator::backUpBodies(const World& world)
{
    save(world.discs.vec(), discBackup_);
    save(world.polygons, polygonBackup_);
}

// 8. non-finite state: the world as it was (bodies and contact list), and the reason
void ExplicitIntegrator::restoreBodiesAndThrow(World& world, double dt)
{
    world.contacts.contacts.swap(next_.contacts);
    restore(world.discs.edit(), discBackup_);
    restore(world.polygons, polygonBackup_);
    std::ostringstream os;
    os << "dda::ExplicitIntegrator: non-finite state in the step from time "
       << world.time << " s with deltaT = " << dt << " s (step "
       << world.diagnostics.steps + 1 << "); the state before the step is kept";
    throw Error(os.str());
}

StepReport ExplicitIntegrator::stepBodies(World& world, double dt)
{
    // 1. stable step (the disc path's cache is not used here: drop it)
    sceneValid_ = false;
    continuing_ = false;
    const double dtMax = stableStep(world);
    if (!(dt > 0.0) || dt > dtMax) refuseStep(world, dt, dtMax);
    if (!world.contactsCurrent) evaluateContacts(world);
    std::vector<Disc>& discs = world.discs;
    std::vector<PolygonBody>& polys = world.polygons;
    backUpBodies(world);

    // 2.-4. F_n, half kick, drift
    accumulateForces(world, discForces_, polygonForces_);
    const double h = 0.5*dt;
    double discWork = 0.0, polygonWork = 0.0;
    for (std::size_t a = 0; a < discs.size(); ++a)
        if (!discs[a].fixed)
            discWork += bodyKickDrift(discs[a], discForces_.fx[a], discForces_.fy[a],
                                  discForces_.torque[a], h, dt);
    for (std::size_t a = 0; a < polys.size(); ++a)
        if (!polys[a].fixed)
            polygonWork += bodyKickDrift(polys[a], polygonForces_.fx[a], polygonForces_.fy[a],
                                     polygonForces_.torque[a], h, dt);

    // 5.-6. contact pass at x_{n+1} with v_{n+1/2}
    const ContactPassResult pass = updateContacts(world, world.contacts, dt, broadPhase_,
                                                  candidates_, next_);
    world.contacts.contacts.swap(next_.contacts);

    // 7. F_{n+1}, second half kick
    accumulateForces(world, discForces_, polygonForces_);
    bool finite = true;
    for (std::size_t a = 0; a < discs.size(); ++a)
        if (!discs[a].fixed)
            finite = bodyKick(discs[a], discForces_.fx[a], discForces_.fy[a], discForces_.torque[a], h)
                  && finite;
    for (std::size_t a = 0; a < polys.size(); ++a)
        if (!polys[a].fixed)
            finite = bodyKick(polys[a], polygonForces_.fx[a], polygonForces_.fy[a],
                          polygonForces_.torque[a], h) && finite;

    // 8. commit or restore
    if (!finite) restoreBodiesAndThrow(world, dt);
    world.time += dt;
    world.energy.dissipatedFriction += pass.frictionDissipation;
    world.energy.dissipatedDamping += pass.dampingDissipation;
    world.energy.externalWork += discWork + polygonWork;
    world.updateEnergy();
    world.contactsCurrent = true;
    world.diagnostics.ccdFallbacks += pass.ccdFallbacks;
    world.diagnostics.largestOverlapRatio = pass.largestOverlapRatio;
    world.diagnostics.largestPolygonOverlapRatio = pass.largestPolygonOverlapRatio;
    ++world.diagnostics.steps;
    return StepReport{};
}

} // namespace dda
