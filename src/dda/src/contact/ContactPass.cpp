#include "dda/ContactPass.hpp"
#include "dda/NarrowPhase.hpp"
#include "dda/PenaltyCoulombContact.hpp"

#include <algorithm>

namespace dda {

StepDissipation contactStepDissipation(const ContactSettings& law, const ActiveModels& models,
                                       double dt, double vt, double gTstart, double fTstart,
                                       double gNstart, double fDstart, double gNend,
                                       const ContactLawResult& end)
{
    StepDissipation e;
    if (models.friction)
        e.friction = 0.5*(fTstart + end.fT)*vt*dt - 0.5*law.kt*(end.gT*end.gT - gTstart*gTstart);
    if (models.damping)
    {
        const double fDend = end.fN + law.kn*gNend;
        e.damping = -(0.5*(fDstart + fDend)*(gNend - gNstart));
    }
    return e;
}

StepDissipation openedStepDissipation(const ContactSettings& law, const ActiveModels& models,
                                      double gT, double fN, double gNstart, double dgN)
{
    StepDissipation e;
    e.friction = 0.5*law.kt*gT*gT;
    if (models.damping) e.damping = -(0.5*(fN + law.kn*gNstart)*dgN);
    return e;
}

ContactPassResult updateContacts(const World& world, const ContactList& previous, double dt,
                                 BroadPhase& broadPhase, std::vector<CandidatePair>& pairs,
                                 ContactList& next)
{
    ContactPassResult result;
    const ContactSettings& law = world.settings.contact;
    const ActiveModels& models = world.models;
    const std::vector<Contact>& old = previous.contacts;
    std::size_t o = 0;  // merge cursor into old (both sorted by key)
    // a disc pair through its nearest image when the scene is periodic
    auto pairGeometry = [&](const Disc& a, const Disc& b)
    {
        return discDiscGeometry(world.imageDx(b.x - a.x), b.y - a.y, a.radius(), b.radius());
    };

    // The part-steps in which a contact opens or closes need the gap on the open side
    // (openedStepDissipation, contactStepDissipation). The world holds x_{n+1} and v_{n+1/2},
    // so x_n = x_{n+1} - dt v: exact for the gap of discs, which does not depend on their
    // rotation. Only with damping (without it the gap's change does no work).
    auto gapChange = [&](const Contact& c)
    {
        if (!models.damping) return 0.0;
        const Disc& a = world.discs[c.i];
        const double gNow = c.wall ? discWallGeometry(a, world.walls[c.k]).gN
                                   : pairGeometry(a, world.discs[c.k]).gN;
        return gNow - c.gN;
    };
    auto gapBefore = [&](const CandidatePair& p)
    {
        const Disc& a = world.discs[p.i];
        const double xa = a.fixed ? a.x : a.x - dt*a.vx, ya = a.fixed ? a.y : a.y - dt*a.vy;
        if (p.wall) return discWallGeometry(xa, ya, a.radius(), world.walls[p.k]).gN;
        const Disc& b = world.discs[p.k];
        const double xb = b.fixed ? b.x : b.x - dt*b.vx, yb = b.fixed ? b.y : b.y - dt*b.vy;
        return discDiscGeometry(world.imageDx(xb - xa), yb - ya, a.radius(), b.radius()).gN;
    };
    auto opened = [&](const Contact& c)
    {
        const StepDissipation e = openedStepDissipation(law, models, c.gT, c.fN, c.gN, gapChange(c));
        result.frictionDissipation += e.friction;
        result.dampingDissipation += e.damping;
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
                                         : pairGeometry(a, *b);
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
            // a contact that closed in this step: from its gap at x_n (> 0) on
            const double gNstart = before ? before->gN
                                 : models.damping ? std::max(0.0, gapBefore(p)) : 0.0;
            const StepDissipation e = contactStepDissipation(
                law, models, dt, vt, gTold, before ? before->fT : 0.0, gNstart,
                before ? before->fN + law.kn*before->gN : 0.0, g.gN, r);
            result.frictionDissipation += e.friction;
            result.dampingDissipation += e.damping;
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
