#include "dda/polygons/PolygonScene.hpp"
#include "dda/ContactPass.hpp"
#include "dda/Error.hpp"
#include "dda/PenaltyCoulombContact.hpp"
#include "dda/polygons/PolygonBroadPhase.hpp"
#include "dda/polygons/PolygonCollision.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace dda {

PolygonScene::PolygonScene(const SceneSettings& settings, std::vector<Disc> discs,
                           std::vector<Wall> walls, std::vector<PolygonBody> polys)
:
    world(settings, std::move(discs), std::move(walls)),
    polygons(std::move(polys))
{
    // the polygon passes take no periodic images: a period would wrap the discs only
    if (settings.period)
        throw Error("dda::PolygonScene: a periodic scene (SceneSettings::period) takes discs only");
    for (std::size_t a = 0; a < polygons.size(); ++a)
    {
        PolygonBody& p = polygons[a];
        const std::string who = "dda::PolygonScene: polygon " + std::to_string(a);
        if (!(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.theta)
           && std::isfinite(p.vx) && std::isfinite(p.vy) && std::isfinite(p.omega)))
            throw Error(who + ": position and velocity must be finite");
        computeMassProperties(p, settings.shape, who.c_str());
        if (!p.fixed && (smallestFreePolygonMass == 0.0 || p.mass < smallestFreePolygonMass))
            smallestFreePolygonMass = p.mass;
    }
    polygonBroadPhase = int(world.discs.size() + polygons.size()) <= settings.allPairsMaxDiscs
                      ? BroadPhaseKind::allPairs : BroadPhaseKind::cellGrid;
    updateEnergy();
}

double PolygonScene::weightX(const PolygonBody& p) const
{
    if (p.fixed) return 0.0;
    const double m = world.models.buoyancy ? p.mass - world.settings.fluid->rho*p.volume : p.mass;
    return m*world.settings.gx;
}

double PolygonScene::weightY(const PolygonBody& p) const
{
    if (p.fixed) return 0.0;
    const double m = world.models.buoyancy ? p.mass - world.settings.fluid->rho*p.volume : p.mass;
    return m*world.settings.gy;
}

EnergyBudget PolygonScene::energy() const
{
    EnergyBudget e = world.energy;
    const EnergyBudget& p = polygonEnergy;
    e.kinetic += p.kinetic;
    e.gravitational += p.gravitational;
    e.elasticNormal += p.elasticNormal;
    e.elasticTangential += p.elasticTangential;
    e.dissipatedFriction += p.dissipatedFriction;
    e.dissipatedDamping += p.dissipatedDamping;
    e.externalWork += p.externalWork;
    return e;
}

void PolygonScene::updateEnergy()
{
    world.updateEnergy();
    double kin = 0.0, grav = 0.0, en = 0.0, et = 0.0;
    for (const PolygonBody& p : polygons)
    {
        if (p.fixed) continue;
        kin += 0.5*p.mass*(p.vx*p.vx + p.vy*p.vy) + 0.5*p.inertia*p.omega*p.omega;
        grav -= weightX(p)*p.x + weightY(p)*p.y;
    }
    const double kn = world.settings.contact.kn, kt = world.settings.contact.kt;
    for (const PolygonContact& c : contacts.contacts)
    {
        en += 0.5*kn*c.gN*c.gN;
        et += 0.5*kt*c.gT*c.gT;
    }
    polygonEnergy.kinetic = kin;
    polygonEnergy.gravitational = grav;
    polygonEnergy.elasticNormal = en;
    polygonEnergy.elasticTangential = et;
}

namespace {

//! Velocity of the material point at (px, py) of a body with centre (x, y).
inline Point2 pointVelocity(double x, double y, double vx, double vy, double omega,
                            double px, double py)
{
    return {vx - omega*(py - y), vy + omega*(px - x)};
}

} // namespace

PolygonContactPassResult updatePolygonContacts(const PolygonScene& scene,
                                               const PolygonContactList& previous, double dt,
                                               PolygonContactList& next, long* ccdFallbacks)
{
    PolygonContactPassResult result;
    const World& world = scene.world;
    const ContactSettings& law = world.settings.contact;
    const ActiveModels& models = world.models;
    const std::vector<PolygonContact>& old = previous.contacts;
    std::size_t o = 0;
    next.contacts.clear();

    const std::vector<PolygonBody>& polys = scene.polygons;
    const std::size_t np = polys.size();
    thread_local std::vector<std::vector<Point2>> verts;
    verts.resize(np);
    double largest = world.largestDiameter;
    for (std::size_t a = 0; a < np; ++a)
    {
        polys[a].worldVertices(verts[a]);
        largest = std::max(largest, 2.0*polys[a].boundingRadius);
    }
    const double margin = world.settings.broadPhaseMargin*largest;

    // velocity of body k of a contact of polygon i relative to i at the point (px, py)
    auto relativeVelocity = [&](int i, PolygonContactKind kind, int k, double px, double py)
    {
        const PolygonBody& P = polys[i];
        Point2 vi{0.0, 0.0}, vk{0.0, 0.0};
        if (!P.fixed) vi = pointVelocity(P.x, P.y, P.vx, P.vy, P.omega, px, py);
        if (kind == PolygonContactKind::polygonPolygon)
        {
            const PolygonBody& Q = polys[k];
            if (!Q.fixed) vk = pointVelocity(Q.x, Q.y, Q.vx, Q.vy, Q.omega, px, py);
        }
        else if (kind == PolygonContactKind::polygonDisc)
        {
            const Disc& D = world.discs[k];
            if (!D.fixed) vk = pointVelocity(D.x, D.y, D.vx, D.vy, D.omega, px, py);
        }
        return Point2{vk.x - vi.x, vk.y - vi.y};
    };
    // The part-steps in which a contact point opens or closes (openedStepDissipation,
    // contactStepDissipation in ContactPass.hpp) need the gap on the open side: from the gap
    // on the other and the normal speed at v_{n+1/2} (the scene holds x_{n+1}, v_{n+1/2}; the
    // gap's change over the step is vn dt to O(dt^2)). Only with damping.
    const bool countParts = dt > 0.0 && models.damping;
    // an old contact point that is no longer one (the gap rises from g_N,n to >= 0)
    auto opened = [&](const PolygonContact& c)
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
    auto add = [&](int i, PolygonContactKind kind, int k, const poly::Manifold& m,
                   const poly::ManifoldPoint& mp, double sizeRef)
    {
        const PolygonBody& P = polys[i];
        PolygonContact c;
        c.i = i; c.kind = kind; c.k = k; c.feature = mp.feature;
        while (o < old.size() && old[o] < c)
        {
            if (dt > 0.0) opened(old[o]);
            ++o;
        }
        const PolygonContact* before = nullptr;
        if (o < old.size() && old[o].sameKey(c)) before = &old[o++];
        const double gTold = before ? before->gT : 0.0;

        const double nx = m.n.x, ny = m.n.y, tx = -ny, ty = nx;
        const double px = mp.p.x, py = mp.p.y;
        Point2 vi{0.0, 0.0}, vk{0.0, 0.0};
        double mi = 0.0, mk = 0.0;   // 0 = immovable
        if (!P.fixed) { vi = pointVelocity(P.x, P.y, P.vx, P.vy, P.omega, px, py); mi = P.mass; }
        if (kind == PolygonContactKind::polygonPolygon)
        {
            const PolygonBody& Q = polys[k];
            if (!Q.fixed) { vk = pointVelocity(Q.x, Q.y, Q.vx, Q.vy, Q.omega, px, py); mk = Q.mass; }
        }
        else if (kind == PolygonContactKind::polygonDisc)
        {
            const Disc& D = world.discs[k];
            if (!D.fixed) { vk = pointVelocity(D.x, D.y, D.vx, D.vy, D.omega, px, py); mk = D.mass; }
        }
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
        next.contacts.push_back(c);
        result.largestOverlapRatio = std::max(result.largestOverlapRatio, -mp.gN/sizeRef);
    };
    auto addAll = [&](int i, PolygonContactKind kind, int k, poly::Manifold& m, double sizeRef)
    {
        if (m.count == 2 && m.points[1].feature < m.points[0].feature)
            std::swap(m.points[0], m.points[1]);
        for (int q = 0; q < m.count; ++q) add(i, kind, k, m, m.points[q], sizeRef);
        if (m.ccdFailed && ccdFallbacks) ++*ccdFallbacks;
    };

    // candidates: bounding circles within reach (PolygonBroadPhase.hpp), sorted by key
    thread_local PolygonBroadPhase broadPhase;
    thread_local std::vector<PolygonCandidate> candidates;
    if (scene.polygonBroadPhase == BroadPhaseKind::allPairs)
        allPolygonPairs(polys, world.discs, margin, candidates);
    else
        broadPhase.findPairs(polys, world.discs, margin, candidates);
    std::size_t cand = 0;

    std::vector<Point2> wallSeg(2);
    for (std::size_t a = 0; a < np; ++a)
    {
        const PolygonBody& P = polys[a];
        const double Ra = P.boundingRadius;
        for (; cand < candidates.size() && candidates[cand].i == int(a); ++cand)
        {
            const PolygonCandidate& pc = candidates[cand];
            if (pc.kind == PolygonContactKind::polygonPolygon)
            {
                const std::size_t b = std::size_t(pc.k);
                const PolygonBody& Q = polys[b];
                poly::Manifold m = poly::polygonManifold(verts[a], verts[b],
                                                         std::min(Ra, Q.boundingRadius));
                addAll(int(a), PolygonContactKind::polygonPolygon, int(b), m,
                       2.0*std::min(Ra, Q.boundingRadius));
                continue;
            }
            const std::size_t d = std::size_t(pc.k);
            const Disc& D = world.discs[d];
            const poly::ConvexShape sp{verts[a].data(), int(verts[a].size()), {}, 0.0};
            const poly::ConvexShape sd{nullptr, 0, {D.x, D.y}, D.radius()};
            // The exact closest feature decides, not libccd's GJK: on the disc's round support
            // GJK misses shallow overlaps (a square seated on two discs at -g_N = 1e-4 d: GJK
            // said "apart" for one of the two mirror-image contacts, which then carried no
            // force; PolygonGrainThresholdTest). A GJK answer that disagrees is counted as a
            // fallback (ccdFallbacks).
            const bool ccdHit = poly::ccdIntersect(sp, sd);
            poly::Manifold m = poly::polygonDiscManifold(verts[a], {D.x, D.y}, D.radius());
            if (m.count == 0) continue;
            if (!ccdHit) m.ccdFailed = true;
            addAll(int(a), PolygonContactKind::polygonDisc, int(d), m, std::min(2.0*Ra, D.d));
        }
        // polygon-wall: the part of the wall within 2 R of the centroid, a 2-vertex polygon
        if (P.fixed) continue;
        for (std::size_t w = 0; w < world.walls.size(); ++w)
        {
            const Wall& W = world.walls[w];
            const WallClosestPoint cp = closestPoint(W, P.x, P.y);
            if (cp.distance > Ra + margin) continue;
            const double L = W.length();
            const double ex = W.x1 - W.x0, ey = W.y1 - W.y0;
            const double sc = ((P.x - W.x0)*ex + (P.y - W.y0)*ey)/(L*L);
            const double s0 = std::max(0.0, sc - 2.0*Ra/L), s1 = std::min(1.0, sc + 2.0*Ra/L);
            if (!(s1 > s0)) continue;
            wallSeg[0] = {W.x0 + s0*ex, W.y0 + s0*ey};
            wallSeg[1] = {W.x0 + s1*ex, W.y0 + s1*ey};
            poly::Manifold m = poly::polygonManifold(verts[a], wallSeg, Ra, true);
            addAll(int(a), PolygonContactKind::polygonWall, int(w), m, 2.0*Ra);
        }
    }
    if (dt > 0.0)
        for (; o < old.size(); ++o) opened(old[o]);
    return result;
}

void evaluateContacts(PolygonScene& scene)
{
    evaluateContacts(scene.world);
    PolygonContactList next;
    const PolygonContactPassResult r = updatePolygonContacts(scene, scene.contacts, 0.0, next,
                                                             &scene.ccdFallbacks);
    scene.contacts = std::move(next);
    scene.contactsCurrent = true;
    scene.largestPolygonOverlapRatio = r.largestOverlapRatio;
    scene.updateEnergy();
}

} // namespace dda
