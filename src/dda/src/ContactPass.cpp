#include "dda/ContactPass.hpp"
#include "dda/NarrowPhase.hpp"
#include "dda/PenaltyCoulombContact.hpp"

#include <algorithm>

namespace dda {

ContactPassResult updateContacts(const World& world, const ContactList& previous, double dt,
                                 BroadPhase& broadPhase, std::vector<CandidatePair>& pairs,
                                 ContactList& next)
{
    ContactPassResult result;
    const ContactSettings& law = world.settings.contact;
    const ActiveModels& models = world.models;
    const std::vector<Contact>& old = previous.contacts;
    std::size_t o = 0;  // merge cursor into old (both sorted by key)

    // The part-steps in which a contact opens or closes (dt > 0, with damping): the damping
    // force's work over them, counted as for a contact, with the real gaps (F_D = 0 on the
    // open side). Left out, the damping budget is first order in dt (ExplicitIntegrator.cpp,
    // 6b, does the same). The world holds x_{n+1} and v_{n+1/2}, so x_n = x_{n+1} - dt v
    // (exact for the gap of discs: it does not depend on their rotation).
    const bool countParts = dt > 0.0 && models.damping;
    auto gapNow = [&](const Contact& c)
    {
        const Disc& a = world.discs[c.i];
        return c.wall ? discWallGeometry(a, world.walls[c.k]).gN
                      : discDiscGeometry(a, world.discs[c.k]).gN;
    };
    auto gapBefore = [&](const CandidatePair& p)
    {
        Disc a = world.discs[p.i];
        if (!a.fixed) { a.x -= dt*a.vx; a.y -= dt*a.vy; }
        if (p.wall) return discWallGeometry(a, world.walls[p.k]).gN;
        Disc b = world.discs[p.k];
        if (!b.fixed) { b.x -= dt*b.vx; b.y -= dt*b.vy; }
        return discDiscGeometry(a, b).gN;
    };
    // an old contact that is no longer one: its spring energy to friction, its damping work
    // over the step in which it opened
    auto opened = [&](const Contact& c)
    {
        result.frictionDissipation += 0.5*law.kt*c.gT*c.gT;
        if (countParts)
            result.dampingDissipation -= 0.5*(c.fN + law.kn*c.gN)*(gapNow(c) - c.gN);
    };

    // 1. candidates
    broadPhase.findPairs(world, pairs);
    next.contacts.clear();

    for (const CandidatePair& p : pairs)
    {
        const Disc& a = world.discs[p.i];
        const Disc* b = p.wall ? nullptr : &world.discs[p.k];

        // 2. narrow phase
        const ContactGeometry g = p.wall ? discWallGeometry(a, world.walls[p.k])
                                         : discDiscGeometry(a, *b);
        if (g.gN >= 0.0) continue;

        // 3. history; contacts of the old list passed over are gone
        const std::uint64_t key = Contact::makeKey(p.i, p.k, p.wall);
        const Contact* before = nullptr;
        while (o < old.size() && old[o].key() < key)
        {
            if (dt > 0.0) opened(old[o]);
            ++o;
        }
        if (o < old.size() && old[o].key() == key) before = &old[o++];
        const double gTold = before ? before->gT : 0.0;

        // 4. relative velocity of the contact points (fixed bodies do not move)
        const double tx = -g.ny, ty = g.nx;
        double dvx = 0.0, dvy = 0.0, spin = 0.0;
        if (!a.fixed) { dvx -= a.vx; dvy -= a.vy; spin += g.li*a.omega; }
        if (b && !b->fixed) { dvx += b->vx; dvy += b->vy; spin += g.lk*b->omega; }
        const double vn = dvx*g.nx + dvy*g.ny;
        const double vt = dvx*tx + dvy*ty - spin;

        const double mEff = models.damping ? contactEffectiveMass(a, b) : 0.0;
        const ContactLawResult r = evaluatePenaltyCoulomb(law, models, g.gN, gTold, vt*dt, vn, mEff);
        if (dt > 0.0)
        {
            // Work-consistent budget: the contact forces do the work of the average of their
            // start- and end-of-step values over the step's relative displacement (which is
            // the work velocity Verlet does); what the springs do not store is dissipated.
            if (models.friction)
            {
                const double fTold = before ? before->fT : 0.0;
                result.frictionDissipation += 0.5*(fTold + r.fT)*vt*dt
                                            - 0.5*law.kt*(r.gT*r.gT - gTold*gTold);
            }
            if (models.damping)
            {
                // a contact that closed in this step: from its gap at x_n (> 0) on
                const double gNold = before ? before->gN : std::max(0.0, gapBefore(p));
                const double fDold = before ? before->fN + law.kn*before->gN : 0.0;
                const double fDnew = r.fN + law.kn*g.gN;
                result.dampingDissipation -= 0.5*(fDold + fDnew)*(g.gN - gNold);
            }
        }

        // 5. the new contact
        Contact c;
        c.i = p.i; c.k = p.k; c.wall = p.wall;
        c.gT = r.gT;
        c.gN = g.gN; c.nx = g.nx; c.ny = g.ny; c.li = g.li; c.lk = g.lk;
        c.fN = r.fN; c.fT = r.fT; c.slipping = r.slipping;
        next.contacts.push_back(c);

        const double dRef = b ? std::min(a.d, b->d) : a.d;
        result.largestOverlapRatio = std::max(result.largestOverlapRatio, -g.gN/dRef);
    }
    if (dt > 0.0)
        for (; o < old.size(); ++o) opened(old[o]);
    return result;
}

void evaluateContacts(World& world)
{
    BroadPhase broadPhase;
    std::vector<CandidatePair> pairs;
    ContactList next;
    const ContactPassResult r = updateContacts(world, world.contacts, 0.0, broadPhase, pairs, next);
    world.contacts = std::move(next);
    world.contactsCurrent = true;
    world.diagnostics.largestOverlapRatio = r.largestOverlapRatio;
    world.updateEnergy();   // (dt = 0: no dissipation to add)
}

} // namespace dda
