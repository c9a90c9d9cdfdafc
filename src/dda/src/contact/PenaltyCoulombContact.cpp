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

namespace {

//! forces = effective weight + external loads of every body (Disc or PolygonBody)
template<class Body>
void loads(const World& world, const std::vector<Body>& bodies, DiscForces& forces)
{
    const std::size_t n = bodies.size();
    forces.fx.resize(n);
    forces.fy.resize(n);
    forces.torque.resize(n);
    for (std::size_t a = 0; a < n; ++a)
    {
        const Body& b = bodies[a];
        forces.fx[a] = world.weightX(b) + b.extFx;
        forces.fy[a] = world.weightY(b) + b.extFy;
        forces.torque[a] = b.extTorque;
    }
}

} // namespace

void accumulateForces(const World& world, DiscForces& forces)
{
    loads(world, world.discs.vec(), forces);
    for (const Contact& c : world.contacts.contacts)
    {
        if (polygonKind(c.kind)) break;   // the disc contacts come first (Contact.hpp)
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

void accumulateForces(const World& world, DiscForces& discForces, DiscForces& polygonForces)
{
    accumulateForces(world, discForces);
    loads(world, world.polygons, polygonForces);
    const std::size_t n = world.polygons.size();
    const std::vector<Contact>& contacts = world.contacts.contacts;
    for (std::size_t q = n ? world.contacts.polygonBegin() : contacts.size(); q < contacts.size(); ++q)
    {
        const Contact& c = contacts[q];
        // on i: F = -fN n + fT t at the contact point; on k: -F
        const double fx = -c.fN*c.nx - c.fT*c.ny;
        const double fy = -c.fN*c.ny + c.fT*c.nx;
        const PolygonBody& P = world.polygons[c.i];
        polygonForces.fx[c.i] += fx;
        polygonForces.fy[c.i] += fy;
        polygonForces.torque[c.i] += (c.px - P.x)*fy - (c.py - P.y)*fx;
        if (c.kind == ContactKind::polygonPolygon)
        {
            const PolygonBody& Q = world.polygons[c.k];
            polygonForces.fx[c.k] -= fx;
            polygonForces.fy[c.k] -= fy;
            polygonForces.torque[c.k] -= (c.px - Q.x)*fy - (c.py - Q.y)*fx;
        }
        else if (c.kind == ContactKind::polygonDisc)
        {
            const Disc& D = world.discs[c.k];
            discForces.fx[c.k] -= fx;
            discForces.fy[c.k] -= fy;
            discForces.torque[c.k] -= (c.px - D.x)*fy - (c.py - D.y)*fx;
        }
    }
}

} // namespace dda
