#include "dda/ExplicitIntegrator.hpp"
#include "dda/ContactPass.hpp"
#include "dda/Error.hpp"

#include <cmath>
#include <limits>
#include <sstream>

namespace dda {

double explicitCriticalStep(const World& world)
{
    // stiffest contact: smallest free disc (its r^2/I sets the tangential effective mass)
    const Disc* lightest = nullptr;
    for (const Disc& d : world.discs)
        if (!d.fixed && (!lightest || d.mass < lightest->mass)) lightest = &d;
    // a lone disc without walls never has a contact
    const bool pairs = world.discs.size() > 1;
    if (!lightest || (!pairs && !world.models.walls)) return std::numeric_limits<double>::infinity();
    // against another free disc the effective mass is halved; against a wall it is not
    const double share = pairs ? 2.0 : 1.0;

    const ContactSettings& law = world.settings.contact;
    const double m = lightest->mass;
    const double zeta = world.models.damping ? law.normalDamping : 0.0;

    // central differences on m x'' + c x' + k x = 0: stable for dt < 2/omega (sqrt(1+z^2) - z)
    const double mN = m/share;
    double dtCrit = 2.0*std::sqrt(mN/law.kn)*(std::sqrt(1.0 + zeta*zeta) - zeta);
    if (world.models.friction)
    {
        const double r = lightest->radius();
        const double mT = 1.0/(share*(1.0/m + r*r/lightest->inertia));
        dtCrit = std::min(dtCrit, 2.0*std::sqrt(mT/law.kt));
    }
    return dtCrit;
}

ExplicitIntegrator::ExplicitIntegrator(ExplicitSettings settings)
:
    settings_(settings)
{
    if (!(settings_.safetyFactor > 0.0 && settings_.safetyFactor <= 1.0))
    {
        std::ostringstream os;
        os << "dda::ExplicitIntegrator: safetyFactor must be in (0, 1], got " << settings_.safetyFactor;
        throw Error(os.str());
    }
}

double ExplicitIntegrator::stableStep(const World& world) const
{
    return settings_.safetyFactor*explicitCriticalStep(world);
}

StepReport ExplicitIntegrator::step(World& world, double dt)
{
    // 1. stable step
    const double dtMax = stableStep(world);
    if (!(dt > 0.0) || dt > dtMax)
    {
        std::ostringstream os;
        os.precision(6);
        os << "dda::ExplicitIntegrator: deltaT = " << dt << " s ";
        if (!(dt > 0.0)) os << "must be > 0";
        else
            os << "exceeds the stable step " << dtMax << " s (critical step "
               << explicitCriticalStep(world) << " s of the stiffest contact, kn = "
               << world.settings.contact.kn << " N/m, kt = " << world.settings.contact.kt
               << " N/m, smallest free mass " << world.smallestFreeMass << " kg, safety factor "
               << settings_.safetyFactor << "); lower deltaT or use integrator energyConsistent";
        throw Error(os.str());
    }

    if (!world.contactsCurrent) evaluateContacts(world);

    std::vector<Disc>& discs = world.discs;
    const std::size_t n = discs.size();
    backup_.resize(n);
    for (std::size_t a = 0; a < n; ++a)
    {
        const Disc& d = discs[a];
        backup_[a] = {d.x, d.y, d.theta, d.vx, d.vy, d.omega};
    }

    // 2. F_n
    accumulateForces(world, forces_);

    // 3.-4. half kick and drift
    const double h = 0.5*dt;
    double externalWork = 0.0;
    for (std::size_t a = 0; a < n; ++a)
    {
        Disc& d = discs[a];
        if (d.fixed) continue;
        d.vx += h*forces_.fx[a]/d.mass;
        d.vy += h*forces_.fy[a]/d.mass;
        d.omega += h*forces_.torque[a]/d.inertia;
        d.x += dt*d.vx;
        d.y += dt*d.vy;
        d.theta += dt*d.omega;
        externalWork += dt*(d.extFx*d.vx + d.extFy*d.vy + d.extTorque*d.omega);
    }

    // 5. contact pass at x_{n+1} with v_{n+1/2}
    const ContactPassResult pass = updateContacts(world, world.contacts, dt, broadPhase_, pairs_, next_);
    world.contacts.contacts.swap(next_.contacts);   // tentatively; swapped back on failure

    // 6. F_{n+1}, second half kick
    accumulateForces(world, forces_);
    bool finite = true;
    for (std::size_t a = 0; a < n; ++a)
    {
        Disc& d = discs[a];
        if (d.fixed) continue;
        d.vx += h*forces_.fx[a]/d.mass;
        d.vy += h*forces_.fy[a]/d.mass;
        d.omega += h*forces_.torque[a]/d.inertia;
        finite = finite && std::isfinite(d.x + d.y + d.theta + d.vx + d.vy + d.omega);
    }

    // 7. commit or restore
    if (!finite)
    {
        world.contacts.contacts.swap(next_.contacts);
        for (std::size_t a = 0; a < n; ++a)
        {
            Disc& d = discs[a];
            const Kinematics& k = backup_[a];
            d.x = k.x; d.y = k.y; d.theta = k.theta; d.vx = k.vx; d.vy = k.vy; d.omega = k.omega;
        }
        std::ostringstream os;
        os << "dda::ExplicitIntegrator: non-finite state in the step from time " << world.time
           << " s with deltaT = " << dt << " s (step " << world.diagnostics.steps + 1
           << "); the state before the step is kept";
        throw Error(os.str());
    }

    world.time += dt;
    world.energy.dissipatedFriction += pass.frictionDissipation;
    world.energy.dissipatedDamping += pass.dampingDissipation;
    world.energy.externalWork += externalWork;
    world.updateEnergy();
    world.diagnostics.largestOverlapRatio = pass.largestOverlapRatio;
    ++world.diagnostics.steps;
    return StepReport{};
}

} // namespace dda
