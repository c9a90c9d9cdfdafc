#include "dda/ExplicitIntegrator.hpp"
#include "dda/ContactPass.hpp"
#include "dda/Error.hpp"
#include "dda/NarrowPhase.hpp"

#include <algorithm>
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

// --- cache ------------------------------------------------------------------------------

bool ExplicitIntegrator::SceneKey::matches(const World& w) const
{
    const SceneSettings& s = w.settings;
    const ContactSettings &c = s.contact, &c0 = settings.contact;
    const ActiveModels& m = w.models;
    if (world != &w || discs != w.discs.size() || walls.size() != 4*w.walls.size()
     || largestDiameter != w.largestDiameter
     || c.kn != c0.kn || c.kt != c0.kt || c.mu != c0.mu || c.normalDamping != c0.normalDamping
     || s.gx != settings.gx || s.gy != settings.gy || s.shape != settings.shape
     || s.fluid.has_value() != settings.fluid.has_value()
     || (s.fluid && s.fluid->rho != settings.fluid->rho)
     || s.broadPhaseMargin != settings.broadPhaseMargin
     || s.allPairsMaxDiscs != settings.allPairsMaxDiscs
     || m.walls != models.walls || m.friction != models.friction || m.damping != models.damping
     || m.buoyancy != models.buoyancy || m.broadPhase != models.broadPhase)
        return false;
    for (std::size_t a = 0; a < w.walls.size(); ++a)
    {
        const Wall& wall = w.walls[a];
        if (wall.x0 != walls[4*a] || wall.y0 != walls[4*a + 1]
         || wall.x1 != walls[4*a + 2] || wall.y1 != walls[4*a + 3]) return false;
    }
    return true;
}

void ExplicitIntegrator::setUpScene(const World& world)
{
    scene_.world = &world;
    scene_.discs = world.discs.size();
    scene_.walls.clear();
    for (const Wall& w : world.walls) scene_.walls.insert(scene_.walls.end(), {w.x0, w.y0, w.x1, w.y1});
    scene_.settings = world.settings;
    scene_.models = world.models;
    scene_.largestDiameter = world.largestDiameter;

    stableStep_ = stableStep(world);
    const std::size_t n = world.discs.size();
    for (auto* v : {&invM_, &invI_, &weightX_, &weightY_, &r_, &x_, &y_, &theta_, &vx_, &vy_, &w_,
                    &fcx_, &fcy_, &tc_, &loadX_, &loadY_, &loadT_, &xBuilt_, &yBuilt_})
        v->assign(n, 0.0);
    fixed_.assign(n, 0);
    for (std::size_t a = 0; a < n; ++a)
    {
        const Disc& d = world.discs[a];
        fixed_[a] = d.fixed;
        invM_[a] = d.fixed ? 0.0 : 1.0/d.mass;
        invI_[a] = d.fixed ? 0.0 : 1.0/d.inertia;
        weightX_[a] = world.weightX(d);
        weightY_[a] = world.weightY(d);
        r_[a] = d.radius();
    }
    sceneValid_ = true;
    continuing_ = false;   // damping coefficients of the pairs may have changed
}

bool ExplicitIntegrator::continuing(const World& world) const
{
    return continuing_ && lastWorld_ == &world && world.contactsCurrent
        && world.diagnostics.steps == lastSteps_ && world.time == lastTime_
        && world.contacts.contacts.data() == lastContacts_
        && world.contacts.size() == lastContactCount_;
}

void ExplicitIntegrator::sumContactForces(const World& world)
{
    // The same sums, in the same (key) order, as stage 6 forms them: a continued run
    // (restart) starts from exactly the forces the uninterrupted one carries over.
    std::fill(fcx_.begin(), fcx_.end(), 0.0);
    std::fill(fcy_.begin(), fcy_.end(), 0.0);
    std::fill(tc_.begin(), tc_.end(), 0.0);
    pairs_.clear();   // the history the next pair-list build carries over
    const ContactSettings& law = world.settings.contact;
    for (const Contact& c : world.contacts.contacts)
    {
        const double fx = -c.fN*c.nx - c.fT*c.ny;
        const double fy = -c.fN*c.ny + c.fT*c.nx;
        fcx_[c.i] += fx;
        fcy_[c.i] += fy;
        tc_[c.i] += c.li*c.fT;
        if (!c.wall)
        {
            fcx_[c.k] -= fx;
            fcy_[c.k] -= fy;
            tc_[c.k] += c.lk*c.fT;
        }
        Pair p;
        p.i = c.i; p.k = c.k; p.wall = c.wall;
        p.gT = c.gT; p.gN = c.gN; p.fD = c.fN + law.kn*c.gN;   // as stage 6 forms it
        pairs_.push_back(p);
    }
}

double ExplicitIntegrator::buildPairList(const World& world)
{
    ++builds_;
    const ContactSettings& law = world.settings.contact;
    broadPhase_.findPairs(world, x_, y_, candidates_);
    oldPairs_.swap(pairs_);
    pairs_.clear();
    pairs_.reserve(candidates_.size());
    auto key = [](const Pair& p) { return Contact::makeKey(p.i, p.k, p.wall); };
    double released = 0.0;   // spring energy of contacts no longer among the candidates
    std::size_t o = 0;
    for (const CandidatePair& cp : candidates_)
    {
        const std::uint64_t k = Contact::makeKey(cp.i, cp.k, cp.wall);
        while (o < oldPairs_.size() && key(oldPairs_[o]) < k)
        {
            released += 0.5*law.kt*oldPairs_[o].gT*oldPairs_[o].gT;
            ++o;
        }
        Pair p;
        if (o < oldPairs_.size() && key(oldPairs_[o]) == k) p = oldPairs_[o++];
        p.i = cp.i; p.k = cp.k; p.wall = cp.wall;
        const Disc& a = world.discs[cp.i];
        p.c = dampingCoefficient(law, world.models,
                                 contactEffectiveMass(a, cp.wall ? nullptr : &world.discs[cp.k]));
        pairs_.push_back(p);
    }
    for (; o < oldPairs_.size(); ++o) released += 0.5*law.kt*oldPairs_[o].gT*oldPairs_[o].gT;
    xBuilt_ = x_;
    yBuilt_ = y_;
    return released;
}

// --- the step ---------------------------------------------------------------------------

StepReport ExplicitIntegrator::step(World& world, double dt)
{
    // 1. stable step
    if (!sceneValid_ || !scene_.matches(world)) setUpScene(world);
    const double dtMax = stableStep_;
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

    // 2. F_n: the contact forces carried over from the last step, unless the world is not
    //    the one this integrator left (first step, restart, another integrator, ...)
    if (!world.contactsCurrent) evaluateContacts(world);
    const bool continued = continuing(world);
    if (!continued) sumContactForces(world);

    const std::vector<Disc>& discs = world.discs;
    const std::size_t n = discs.size();
    const double h = 0.5*dt;

    // 3.-4. half kick and drift, into the integrator's arrays (world.discs stays x_n, v_n
    //       until the commit); largest displacement since the pair list was built
    const double skinHalf = broadPhaseInflation(world);
    double externalWork = 0.0, moved2 = 0.0;
    {
        double *x = x_.data(), *y = y_.data(), *theta = theta_.data(),
               *vx = vx_.data(), *vy = vy_.data(), *w = w_.data(),
               *lx = loadX_.data(), *ly = loadY_.data(), *lt = loadT_.data();
        const double *fcx = fcx_.data(), *fcy = fcy_.data(), *tc = tc_.data(),
                     *invM = invM_.data(), *invI = invI_.data(),
                     *x0 = xBuilt_.data(), *y0 = yBuilt_.data();
        for (std::size_t a = 0; a < n; ++a)
        {
            const Disc& d = discs[a];
            if (fixed_[a])
            {
                // fixed discs never move; their velocity is ignored (taken as 0)
                x[a] = d.x; y[a] = d.y; theta[a] = d.theta;
                vx[a] = vy[a] = w[a] = 0.0;
                lx[a] = ly[a] = lt[a] = 0.0;
            }
            else
            {
                lx[a] = weightX_[a] + d.extFx;
                ly[a] = weightY_[a] + d.extFy;
                lt[a] = d.extTorque;
                vx[a] = d.vx + h*(lx[a] + fcx[a])*invM[a];
                vy[a] = d.vy + h*(ly[a] + fcy[a])*invM[a];
                w[a]  = d.omega + h*(lt[a] + tc[a])*invI[a];
                x[a] = d.x + dt*vx[a];
                y[a] = d.y + dt*vy[a];
                theta[a] = d.theta + dt*w[a];
                externalWork += dt*(d.extFx*vx[a] + d.extFy*vy[a] + d.extTorque*w[a]);
            }
            const double dx = x[a] - x0[a], dy = y[a] - y0[a];
            moved2 = std::max(moved2, dx*dx + dy*dy);
        }
    }

    // 5. pair list at x_{n+1}
    double frictionDissipation = 0.0, dampingDissipation = 0.0;
    if (!continued || !(moved2 <= skinHalf*skinHalf)) frictionDissipation += buildPairList(world);

    // 6. pass over the pairs: gap, law, budget, F_{n+1}, new contact list; in key order
    //    (local copies of the settings and raw pointers: the stores into the force arrays
    //    then cannot alias them, and the compiler keeps them in registers)
    const ContactSettings law = world.settings.contact;
    const ActiveModels models = world.models;
    const double kn = law.kn, kt = law.kt;
    std::fill(fcx_.begin(), fcx_.end(), 0.0);
    std::fill(fcy_.begin(), fcy_.end(), 0.0);
    std::fill(tc_.begin(), tc_.end(), 0.0);
    const double *x = x_.data(), *y = y_.data(), *vx = vx_.data(), *vy = vy_.data(),
                 *w = w_.data(), *rad = r_.data();
    double *fcx = fcx_.data(), *fcy = fcy_.data(), *tc = tc_.data();
    const Wall* walls = world.walls.data();
    std::vector<Contact>& next = next_.contacts;
    next.clear();
    double elasticN = 0.0, elasticT = 0.0, overlap = 0.0;
    // 6a. the gaps of all pairs first: a short loop whose square roots and divisions overlap
    //     from pair to pair (in one loop with the law, the long chain of dependent
    //     operations per pair would leave the processor waiting)
    const std::size_t nPairs = pairs_.size();
    geometry_.resize(nPairs);
    for (std::size_t q = 0; q < nPairs; ++q)
    {
        const Pair& p = pairs_[q];
        const int i = p.i, k = p.k;
        if (p.wall) geometry_[q] = discWallGeometry(x[i], y[i], rad[i], walls[k]);
        else
        {
            const double dx = x[k] - x[i], dy = y[k] - y[i];
            if (discsApart(dx, dy, rad[i], rad[k])) geometry_[q].gN = 1.0;   // open, no sqrt
            else geometry_[q] = discDiscGeometry(dx, dy, rad[i], rad[k]);
        }
    }
    // 6b. the law, budget and forces
    for (std::size_t q = 0; q < nPairs; ++q)
    {
        Pair& p = pairs_[q];
        const int i = p.i, k = p.k;
        const ContactGeometry& g = geometry_[q];
        if (g.gN >= 0.0)
        {
            // not in contact; a contact that opened gives its spring energy to friction
            // dissipation (the Coulomb cap takes g_T to 0 with f_N as the pair separates)
            // (0 when it was open already; no branch: whether a pair touches flickers)
            frictionDissipation += 0.5*kt*p.gT*p.gT;
            p.gT = p.gN = p.fD = 0.0;
            continue;
        }

        // relative velocity of the contact points at v_{n+1/2} (fixed discs: 0)
        const double tx = -g.ny, ty = g.nx;
        double dvx, dvy, spin;
        if (p.wall) { dvx = -vx[i]; dvy = -vy[i]; spin = g.li*w[i]; }
        else { dvx = vx[k] - vx[i]; dvy = vy[k] - vy[i]; spin = g.li*w[i] + g.lk*w[k]; }
        const double vn = dvx*g.nx + dvy*g.ny;
        const double vt = dvx*tx + dvy*ty - spin;

        // the law (PenaltyCoulombContact.hpp)
        const ContactLawResult r = penaltyCoulomb(law, models, g.gN, p.gT, vt*dt, vn, p.c);

        // work-consistent budget terms, as in ContactPass.cpp
        if (models.friction)
            frictionDissipation += 0.5*(kt*p.gT + r.fT)*vt*dt - 0.5*kt*(r.gT*r.gT - p.gT*p.gT);
        const double fD = r.fN + kn*g.gN;
        if (models.damping) dampingDissipation -= 0.5*(p.fD + fD)*(g.gN - p.gN);  // f_D,n = 0 if new

        // F_{n+1}: on i -fN n + fT t, torque l_i fT; on k the opposite, torque l_k fT
        const double fx = -r.fN*g.nx - r.fT*g.ny;
        const double fy = -r.fN*g.ny + r.fT*g.nx;
        fcx[i] += fx;
        fcy[i] += fy;
        tc[i] += g.li*r.fT;
        if (!p.wall)
        {
            fcx[k] -= fx;
            fcy[k] -= fy;
            tc[k] += g.lk*r.fT;
        }

        // history in place, and the contact for world.contacts
        p.gT = r.gT; p.gN = g.gN; p.fD = fD;
        Contact& c = next.emplace_back();   // (in place: no temporary to copy)
        c.i = i; c.k = k; c.wall = p.wall;
        c.gT = r.gT;
        c.gN = g.gN; c.nx = g.nx; c.ny = g.ny; c.li = g.li; c.lk = g.lk;
        c.fN = r.fN; c.fT = r.fT; c.slipping = r.slipping;

        elasticN += 0.5*kn*g.gN*g.gN;
        elasticT += 0.5*kt*r.gT*r.gT;
        // largest -g_N / min(d_i, d_k); divided only when it grows
        const double dRef = 2.0*(p.wall ? rad[i] : std::min(rad[i], rad[k]));
        if (-g.gN > overlap*dRef) overlap = std::max(overlap, -g.gN/dRef);
    }

    // 7. second half kick
    bool finite = true;
    {
        const double *x = x_.data(), *y = y_.data(), *theta = theta_.data(),
                     *lx = loadX_.data(), *ly = loadY_.data(), *lt = loadT_.data(),
                     *invM = invM_.data(), *invI = invI_.data();
        double *vx = vx_.data(), *vy = vy_.data(), *w = w_.data();
        // (fixed discs: invM = invI = 0 and zero loads, so their velocity stays 0; no branch)
        for (std::size_t a = 0; a < n; ++a)
        {
            vx[a] += h*(lx[a] + fcx[a])*invM[a];
            vy[a] += h*(ly[a] + fcy[a])*invM[a];
            w[a]  += h*(lt[a] + tc[a])*invI[a];
            finite &= std::isfinite(x[a] + y[a] + theta[a] + vx[a] + vy[a] + w[a]);
        }
    }

    // 8. commit, or throw with the world untouched (the pairs' history is then rebuilt from
    //    world.contacts at the next step)
    if (!finite)
    {
        continuing_ = false;
        std::ostringstream os;
        os << "dda::ExplicitIntegrator: non-finite state in the step from time " << world.time
           << " s with deltaT = " << dt << " s (step " << world.diagnostics.steps + 1
           << "); the state before the step is kept";
        throw Error(os.str());
    }
    // kinetic and gravitational energy as World::updateEnergy sums them
    double kinetic = 0.0, gravitational = 0.0;
    for (std::size_t a = 0; a < n; ++a)
    {
        if (fixed_[a]) continue;
        Disc& d = world.discs[a];
        d.x = x_[a]; d.y = y_[a]; d.theta = theta_[a];
        d.vx = vx_[a]; d.vy = vy_[a]; d.omega = w_[a];
        kinetic += 0.5*d.mass*(d.vx*d.vx + d.vy*d.vy) + 0.5*d.inertia*d.omega*d.omega;
        gravitational -= weightX_[a]*d.x + weightY_[a]*d.y;
    }
    world.contacts.contacts.swap(next);
    world.time += dt;
    world.energy.kinetic = kinetic;
    world.energy.gravitational = gravitational;
    world.energy.elasticNormal = elasticN;
    world.energy.elasticTangential = elasticT;
    world.energy.dissipatedFriction += frictionDissipation;
    world.energy.dissipatedDamping += dampingDissipation;
    world.energy.externalWork += externalWork;
    world.diagnostics.largestOverlapRatio = overlap;
    ++world.diagnostics.steps;

    continuing_ = true;
    lastWorld_ = &world;
    lastSteps_ = world.diagnostics.steps;
    lastTime_ = world.time;
    lastContacts_ = world.contacts.contacts.data();
    lastContactCount_ = world.contacts.size();
    return StepReport{};
}

} // namespace dda
