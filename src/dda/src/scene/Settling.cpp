#include "dda/Settling.hpp"
#include "dda/Error.hpp"
#include "dda/Integrator.hpp"
#include "dda/World.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace dda {

SettleReport settle(World& world, Integrator& integrator, const SettleSettings& s,
                    const SettleProgress& progress)
{
    if (!(s.dt > 0.0) || !std::isfinite(s.dt))
        throw Error("dda::settle: dt must be > 0, got " + std::to_string(s.dt));
    if (s.steps < 0 || s.dampedSteps < 0 || s.dampedSteps > s.steps || s.windowSteps < 0
        || s.windowSteps > s.steps || !(s.viscousRate >= 0.0))
        throw Error("dda::settle: need 0 <= dampedSteps, windowSteps <= steps and"
                    " viscousRate >= 0");

    std::vector<double> x0(world.discs.size()), y0(world.discs.size());
    const long windowStart = s.steps - s.windowSteps;
    for (long n = 0; n < s.steps; ++n)
    {
        if (n == windowStart)
            for (std::size_t i = 0; i < world.discs.size(); ++i)
            {
                x0[i] = world.discs[i].x;
                y0[i] = world.discs[i].y;
            }
        const bool damped = n < s.dampedSteps;
        if (damped || n == s.dampedSteps)
            for (Disc& disc : world.discs)
            {
                const double c = damped && !disc.fixed ? s.viscousRate : 0.0;
                disc.extFx = -c*disc.mass*disc.vx;
                disc.extFy = -c*disc.mass*disc.vy;
                disc.extTorque = -c*disc.inertia*disc.omega;
            }
        integrator.step(world, s.dt);
        if (progress) progress(n + 1);
    }
    if (s.dampedSteps == s.steps)
        for (Disc& disc : world.discs) disc.extFx = disc.extFy = disc.extTorque = 0.0;
    if (s.windowSteps == 0)
        for (std::size_t i = 0; i < world.discs.size(); ++i)
        {
            x0[i] = world.discs[i].x;
            y0[i] = world.discs[i].y;
        }

    SettleReport r;
    r.steps = s.steps;
    r.time = s.steps*s.dt;
    for (std::size_t i = 0; i < world.discs.size(); ++i)
    {
        const Disc& disc = world.discs[i];
        if (disc.fixed) continue;
        r.largestSpeed = std::max(r.largestSpeed, std::hypot(disc.vx, disc.vy));
        r.largestSpin = std::max(r.largestSpin, std::abs(disc.omega)*disc.radius());
        r.largestDisplacement = std::max(r.largestDisplacement,
                                         std::hypot(world.imageDx(disc.x - x0[i]), disc.y - y0[i])/disc.d);
    }
    for (const Contact& c : world.contacts.contacts)
    {
        const double dmin = c.wall ? world.discs[c.i].d
                                   : std::min(world.discs[c.i].d, world.discs[c.k].d);
        r.largestOverlap = std::max(r.largestOverlap, -c.gN/dmin);
    }
    world.updateEnergy();
    r.kineticEnergy = world.energy.kinetic;
    return r;
}

void setContactDamping(World& world, double zeta)
{
    if (!(zeta >= 0.0 && zeta < 1.0))
        throw Error("dda::setContactDamping: the damping ratio must be in [0, 1), got "
                    + std::to_string(zeta));
    world.settings.contact.normalDamping = zeta;
    world.models.damping = world.settings.contact.hasDamping();
}

} // namespace dda
