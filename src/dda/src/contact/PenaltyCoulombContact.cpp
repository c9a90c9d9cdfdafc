#include "dda/PenaltyCoulombContact.hpp"

#include <cmath>

namespace dda {

double contactEffectiveMass(const Disc& i, const Disc* k)
{
    const bool kFree = k && !k->fixed;
    if (i.fixed) return kFree ? k->mass : 0.0;
    if (!kFree) return i.mass;
    return i.mass*k->mass/(i.mass + k->mass);
}

void accumulateForces(const World& world, DiscForces& forces)
{
    const std::size_t n = world.discs.size();
    forces.fx.resize(n);
    forces.fy.resize(n);
    forces.torque.resize(n);
    for (std::size_t a = 0; a < n; ++a)
    {
        const Disc& d = world.discs[a];
        forces.fx[a] = world.weightX(d) + d.extFx;
        forces.fy[a] = world.weightY(d) + d.extFy;
        forces.torque[a] = d.extTorque;
    }
    for (const Contact& c : world.contacts.contacts)
    {
        // on i: -fN n + fT t, t = (-ny, nx); torque l_i fT. On k: the opposite, torque l_k fT.
        const double fx = -c.fN*c.nx - c.fT*c.ny;
        const double fy = -c.fN*c.ny + c.fT*c.nx;
        forces.fx[c.i] += fx;
        forces.fy[c.i] += fy;
        forces.torque[c.i] += c.li*c.fT;
        if (!c.wall)
        {
            forces.fx[c.k] -= fx;
            forces.fy[c.k] -= fy;
            forces.torque[c.k] += c.lk*c.fT;
        }
    }
}

} // namespace dda
