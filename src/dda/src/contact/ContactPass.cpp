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

namespace {

//! The disc kinds: candidates [first, last), the old list's disc contacts [0, oldEnd); the new
//! contacts appended to next.
ContactPassResult discPass(const World& world, const std::vector<Contact>& old, std::size_t oldEnd,
                           double dt, const CandidatePair* first, const CandidatePair* last,
                           std::vector<Contact>& next)
{
    ContactPassResult result;
    const ContactSettings& law = world.settings.contact;
    const ActiveModels& models = world.models;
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

    for (const CandidatePair* pp = first; pp != last; ++pp)
    {
        const CandidatePair& p = *pp;
        const Disc& a = world.discs[p.i];
        const Disc* b = p.wall ? nullptr : &world.discs[p.k];

        // 2. narrow phase
        const ContactGeometry g = p.wall ? discWallGeometry(a, world.walls[p.k])
                                         : pairGeometry(a, *b);
        if (g.gN >= 0.0) continue;

        // 3. history; contacts of the old list passed over are gone
        const std::uint64_t key = Contact::makeKey(p.i, p.k, p.wall);
        const Contact* before = nullptr;
        while (o < oldEnd && old[o].key() < key)
        {
            if (dt > 0.0) opened(old[o]);
            ++o;
        }
        if (o < oldEnd && old[o].key() == key) before = &old[o++];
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
        c.i = p.i; c.k = p.k; c.wall = p.wall; c.kind = p.kind;
        c.gT = r.gT;
        c.gN = g.gN; c.nx = g.nx; c.ny = g.ny; c.li = g.li; c.lk = g.lk;
        c.fN = r.fN; c.fT = r.fT; c.slipping = r.slipping;
        next.push_back(c);

        const double dRef = b ? std::min(a.d, b->d) : a.d;
        result.largestOverlapRatio = std::max(result.largestOverlapRatio, -g.gN/dRef);
    }
    if (dt > 0.0)
        for (; o < oldEnd; ++o) opened(old[o]);
    return result;
}

//! Velocity of the material point at (px, py) of a body with centre (x, y).
inline Point2 pointVelocity(double x, double y, double vx, double vy, double omega,
                            double px, double py)
{
    return {vx - omega*(py - y), vy + omega*(px - x)};
}

//! The polygon kinds: candidates [first, last) through the narrow-phase table, the old list's
//! polygon contacts [oldBegin, old.size()); the new contacts appended to next. The law as the
//! disc pass: one penalty spring kn and one tangential spring kt per contact point, the
//! Coulomb cap, optional normal damping with m_eff = m_i m_k/(m_i + m_k) of the two bodies.
ContactPassResult polygonPass(const World& world, const std::vector<Contact>& old,
                              std::size_t oldBegin, double dt, const CandidatePair* first,
                              const CandidatePair* last, std::vector<Contact>& next)
{
    ContactPassResult result;
    const ContactSettings& law = world.settings.contact;
    const ActiveModels& models = world.models;
    std::size_t o = oldBegin;

    const std::vector<PolygonBody>& polys = world.polygons;
    const std::size_t np = polys.size();
    thread_local std::vector<std::vector<Point2>> verts;
    verts.resize(np);
    for (std::size_t a = 0; a < np; ++a) polys[a].worldVertices(verts[a]);
    const NarrowPhaseInput input{world, verts};
    NarrowPhaseFunction table[contactKinds];
    for (int kind = 0; kind < contactKinds; ++kind) table[kind] = narrowPhase(ContactKind(kind));

    // velocity of the material point at (px, py) of body k of a contact of polygon i, and
    // its mass (0: immovable)
    auto bodyK = [&](ContactKind kind, int k, double px, double py, Point2& v) -> double
    {
        v = {0.0, 0.0};
        if (kind == ContactKind::polygonPolygon)
        {
            const PolygonBody& Q = polys[k];
            if (Q.fixed) return 0.0;
            v = pointVelocity(Q.x, Q.y, Q.vx, Q.vy, Q.omega, px, py);
            return Q.mass;
        }
        if (kind == ContactKind::polygonDisc)
        {
            const Disc& D = world.discs[k];
            if (D.fixed) return 0.0;
            v = pointVelocity(D.x, D.y, D.vx, D.vy, D.omega, px, py);
            return D.mass;
        }
        return 0.0;
    };
    auto relativeVelocity = [&](int i, ContactKind kind, int k, double px, double py)
    {
        const PolygonBody& P = polys[i];
        Point2 vi{0.0, 0.0}, vk;
        if (!P.fixed) vi = pointVelocity(P.x, P.y, P.vx, P.vy, P.omega, px, py);
        bodyK(kind, k, px, py, vk);
        return Point2{vk.x - vi.x, vk.y - vi.y};
    };
    // The part-steps in which a contact point opens or closes (openedStepDissipation,
    // contactStepDissipation) need the gap on the open side: from the gap on the other and the
    // normal speed at v_{n+1/2} (the world holds x_{n+1}, v_{n+1/2}; the gap's change over the
    // step is vn dt to O(dt^2)). Only with damping.
    const bool countParts = dt > 0.0 && models.damping;
    // an old contact point that is no longer one (the gap rises from g_N,n to >= 0)
    auto opened = [&](const Contact& c)
    {
        double dg = 0.0;
        if (countParts)
        {
            const Point2 dv = relativeVelocity(c.i, c.kind, c.k, c.px, c.py);
            dg = std::max((dv.x*c.nx + dv.y*c.ny)*dt, -c.gN);
        }
        const StepDissipation e = openedStepDissipation(law, models, c.gT, c.fN, c.gN, dg);
        result.frictionDissipation += e.friction;
        result.dampingDissipation += e.damping;
    };

    // one contact point of a manifold: history, law, energy, new record
    auto add = [&](const CandidatePair& cp, const Manifold& m, const ManifoldPoint& mp,
                   double sizeRef)
    {
        const PolygonBody& P = polys[cp.i];
        Contact c;
        c.i = cp.i; c.kind = cp.kind; c.k = cp.k; c.wall = cp.wall; c.feature = mp.feature;
        while (o < old.size() && old[o] < c)
        {
            if (dt > 0.0) opened(old[o]);
            ++o;
        }
        const Contact* before = nullptr;
        if (o < old.size() && old[o].sameKey(c)) before = &old[o++];
        const double gTold = before ? before->gT : 0.0;

        const double nx = m.n.x, ny = m.n.y, tx = -ny, ty = nx;
        const double px = mp.p.x, py = mp.p.y;
        Point2 vi{0.0, 0.0}, vk;
        double mi = 0.0;   // 0 = immovable
        if (!P.fixed) { vi = pointVelocity(P.x, P.y, P.vx, P.vy, P.omega, px, py); mi = P.mass; }
        const double mk = bodyK(cp.kind, cp.k, px, py, vk);
        const double dvx = vk.x - vi.x, dvy = vk.y - vi.y;
        const double vn = dvx*nx + dvy*ny, vt = dvx*tx + dvy*ty;
        double mEff = 0.0;
        if (models.damping) mEff = (mi > 0.0 && mk > 0.0) ? mi*mk/(mi + mk) : std::max(mi, mk);

        const ContactLawResult r = evaluatePenaltyCoulomb(law, models, mp.gN, gTold, vt*dt, vn, mEff);
        if (dt > 0.0)
        {
            // a point that closed in this step: from its gap at x_n (> 0) on
            const double gNstart = before ? before->gN : std::max(0.0, mp.gN - vn*dt);
            const StepDissipation e = contactStepDissipation(
                law, models, dt, vt, gTold, before ? before->fT : 0.0, gNstart,
                before ? before->fN + law.kn*before->gN : 0.0, mp.gN, r);
            result.frictionDissipation += e.friction;
            result.dampingDissipation += e.damping;
        }
        c.gT = r.gT;
        c.gN = mp.gN; c.nx = nx; c.ny = ny; c.px = px; c.py = py;
        c.fN = r.fN; c.fT = r.fT; c.slipping = r.slipping;
        next.push_back(c);
        result.largestPolygonOverlapRatio = std::max(result.largestPolygonOverlapRatio,
                                                     -mp.gN/sizeRef);
    };

    for (const CandidatePair* pp = first; pp != last; ++pp)
    {
        const CandidatePair& cp = *pp;
        Manifold m = table[int(cp.kind)](input, cp.i, cp.k);
        if (m.ccdFailed) ++result.ccdFallbacks;
        if (m.count == 0) continue;
        // the size the overlap is measured against: the smaller body's (2 R or d)
        const double Ra = polys[cp.i].boundingRadius;
        const double sizeRef = cp.kind == ContactKind::polygonPolygon
                             ? 2.0*std::min(Ra, polys[cp.k].boundingRadius)
                             : cp.kind == ContactKind::polygonDisc
                             ? std::min(2.0*Ra, world.discs[cp.k].d) : 2.0*Ra;
        if (m.count == 2 && m.points[1].feature < m.points[0].feature)
            std::swap(m.points[0], m.points[1]);
        for (int q = 0; q < m.count; ++q) add(cp, m, m.points[q], sizeRef);
    }
    if (dt > 0.0)
        for (; o < old.size(); ++o) opened(old[o]);
    return result;
}
} // namespace

ContactPassResult updateDiscContacts(const World& world, const ContactList& previous, double dt,
                                     BroadPhase& broadPhase, std::vector<CandidatePair>& pairs,
                                     ContactList& next)
{
    broadPhase.findDiscPairs(world, pairs);
    next.contacts.clear();
    const std::size_t oldEnd = world.polygons.empty() ? previous.size() : previous.polygonBegin();
    return discPass(world, previous.contacts, oldEnd, dt, pairs.data(), pairs.data() + pairs.size(),
                    next.contacts);
}

ContactPassResult updatePolygonContacts(const World& world, const ContactList& previous, double dt,
                                        ContactList& next, long* ccdFallbacks)
{
    thread_local BroadPhase broadPhase;
    thread_local std::vector<CandidatePair> pairs;
    pairs.clear();
    next.contacts.clear();
    if (world.polygons.empty()) return {};
    broadPhase.appendPolygonPairs(world, pairs);
    const ContactPassResult r = polygonPass(world, previous.contacts, previous.polygonBegin(), dt,
                                            pairs.data(), pairs.data() + pairs.size(), next.contacts);
    if (ccdFallbacks) *ccdFallbacks += r.ccdFallbacks;
    return r;
}

ContactPassResult updateContacts(const World& world, const ContactList& previous, double dt,
                                 BroadPhase& broadPhase, std::vector<CandidatePair>& pairs,
                                 ContactList& next)
{
    // 1. candidates: the disc kinds, then those with a polygon
    broadPhase.findPairs(world, pairs);
    next.contacts.clear();
    const CandidatePair* c0 = pairs.data();
    const CandidatePair* c1 = c0 + pairs.size();
    if (world.polygons.empty())
        return discPass(world, previous.contacts, previous.size(), dt, c0, c1, next.contacts);
    const CandidatePair* split = std::partition_point(c0, c1,
        [](const CandidatePair& p) { return !polygonKind(p.kind); });
    ContactPassResult r = discPass(world, previous.contacts, previous.polygonBegin(), dt, c0, split,
                                   next.contacts);
    const ContactPassResult q = polygonPass(world, previous.contacts, previous.polygonBegin(), dt,
                                            split, c1, next.contacts);
    r.frictionDissipation += q.frictionDissipation;
    r.dampingDissipation += q.dampingDissipation;
    r.largestPolygonOverlapRatio = q.largestPolygonOverlapRatio;
    r.ccdFallbacks = q.ccdFallbacks;
    return r;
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
    world.diagnostics.largestPolygonOverlapRatio = r.largestPolygonOverlapRatio;
    world.diagnostics.ccdFallbacks += r.ccdFallbacks;
    world.updateEnergy();   // (dt = 0: no dissipation to add)
}

} // namespace dda
