#include "dda/ExplicitIntegrator.hpp"
#include "dda/ContactPass.hpp"
#include "dda/Error.hpp"
#include "dda/NarrowPhase.hpp"
#include "dda/Threads.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#ifdef __SSE2__
#include <emmintrin.h>
#endif
#if defined(__SSE2__) && defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#endif
#include <limits>
#include <sstream>
#include <type_traits>

// The four-lane contact pass (6a, 6b): AVX2 instructions in the functions that carry the
// target attribute alone (the rest of the library stays generic x86-64), run when
// chosenLawSimd says so. No FMA among them: a fused a*b + c rounds once, the scalar law twice.
#if defined(__SSE2__) && !defined(DDA_EXPLICIT_SCALAR) && defined(__x86_64__) \
 && defined(__GNUC__)
#define DDA_LAW_AVX2 1
#define DDA_AVX2 __attribute__((target("avx2")))
#endif

namespace dda {

namespace {

//! The general path's critical step (ExplicitIntegrator.hpp): body by body.
double bodiesCriticalStep(const World& world)
{
    const std::size_t bodies = world.discs.size() + world.polygons.size();
    if (bodies == 0 || (bodies == 1 && !world.models.walls))
        return std::numeric_limits<double>::infinity();
    const double share = bodies > 1 ? 2.0 : 1.0;
    const ContactSettings& law = world.settings.contact;
    const double zeta = world.models.damping ? law.normalDamping : 0.0;
    const double dampingFactor = std::sqrt(1.0 + zeta*zeta) - zeta;

    double dtCrit = std::numeric_limits<double>::infinity();
    auto body = [&](double mNormal, double mTangential) {
        dtCrit = std::min(dtCrit, 2.0*std::sqrt(mNormal/share/law.kn)*dampingFactor);
        if (world.models.friction)
            dtCrit = std::min(dtCrit, 2.0*std::sqrt(mTangential/share/law.kt));
    };
    for (const Disc& d : world.discs)
    {
        if (d.fixed) continue;
        const double r = d.radius();
        body(d.mass, 1.0/(1.0/d.mass + r*r/d.inertia));
    }
    for (const PolygonBody& p : world.polygons)
    {
        if (p.fixed) continue;
        const double R = p.boundingRadius;
        const double m = 1.0/(1.0/p.mass + R*R/p.inertia);
        body(m, m);
    }
    return dtCrit;
}

} // namespace

double explicitCriticalStep(const World& world)
{
    if (!world.polygons.empty()) return bodiesCriticalStep(world);
    // stiffest contact: smallest free disc (its r^2/I sets the tangential effective mass);
    // properties only, never owed (DiscVector::records)
    const Disc* lightest = nullptr;
    for (const Disc& d : world.discs.records())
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

ExplicitIntegrator::~ExplicitIntegrator()
{
    if (deferredDiscs_) deferredDiscs_->materialise();
    if (deferred_) deferred_->materialise();
}

double ExplicitIntegrator::stableStep(const World& world) const
{
    return settings_.safetyFactor*explicitCriticalStep(world);
}

std::string ExplicitIntegrator::stableStepBasis(const World& world) const
{
    std::ostringstream os;
    os << "safety factor " << settings_.safetyFactor << " times the critical step "
       << explicitCriticalStep(world) << " of the stiffest contact, kn "
       << world.settings.contact.kn;
    return os.str();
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
     || s.period.has_value() != settings.period.has_value()
     || (s.period && (s.period->origin != settings.period->origin
                   || s.period->length != settings.period->length))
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
    // the arrays are about to be replaced: what the world is owed is written first
    world.discs.materialise();
    stateInBodies_ = committedInStart_ = false;
    scene_.world = &world;
    scene_.discs = world.discs.size();
    scene_.walls.clear();
    for (const Wall& w : world.walls) scene_.walls.insert(scene_.walls.end(), {w.x0, w.y0, w.x1, w.y1});
    scene_.settings = world.settings;
    scene_.models = world.models;
    scene_.largestDiameter = world.largestDiameter;

    stableStep_ = stableStep(world);
    const std::size_t n = world.discs.size();
    bodies_.assign(n, Body{});
    for (auto* v : {&x_, &y_}) v->assign(n, 0.0);
    ext_.assign(n, Load{});
    anyExt_ = true;
    constants_.assign(n, DiscConstants{});
    masses_.assign(n, Masses{});
    contactForce_.assign(n, Load{});
    load_.assign(n, Load{});
    built_.assign(n, Point{});
    fixed_.assign(n, 0);
    anyHalo_ = std::any_of(world.discs.begin(), world.discs.end(),
                           [](const Disc& d) { return d.halo; });
    halo_.assign(anyHalo_ ? n : 0, 0);
    for (std::size_t a = 0; a < n; ++a)
    {
        const Disc& d = world.discs[a];
        fixed_[a] = d.fixed;
        if (anyHalo_) halo_[a] = d.halo;
        DiscConstants& k = constants_[a];
        bodies_[a].invM = d.fixed ? 0.0 : 1.0/d.mass;
        k.invI = d.fixed ? 0.0 : 1.0/d.inertia;
        // (for the kinetic energy of stage 7; a halo disc's is its owner's)
        const bool counted = !d.fixed && !d.halo;
        masses_[a].mass = counted ? d.mass : 0.0;
        masses_[a].inertia = counted ? d.inertia : 0.0;
        // (fixed discs have no load; a halo disc's weight is in its extFx, extFy)
        k.weightX = counted ? world.weightX(d) : 0.0;
        k.weightY = counted ? world.weightY(d) : 0.0;
        bodies_[a].r = d.radius();
    }
    start_ = bodies_;
    sceneValid_ = true;
    continuing_ = false;   // damping coefficients of the pairs may have changed
}

bool ExplicitIntegrator::continuing(const World& world) const
{
    const ContactVector& contacts = world.contacts.contacts;
    return continuing_ && lastWorld_ == &world && world.contactsCurrent
        && world.diagnostics.steps == lastSteps_
        && contacts.version() == lastContactsVersion_
        && (contacts.deferredTo() == nullptr || deferred_ == &contacts);
}

bool ExplicitIntegrator::lastContactLoad(const World& world, std::size_t a, double& fx,
                                         double& fy, double& torque) const
{
    // contactForce_ holds F_{n+1} of every disc after a step (stage 7), which the next step
    // takes as its F_n while it continues this world
    if (!continuing(world) || a >= contactForce_.size()) return false;
    const Load& f = contactForce_[a];
    fx = f.x;
    fy = f.y;
    torque = f.t;
    return true;
}

void ExplicitIntegrator::settleDeferred(const World& world)
{
    if (deferredDiscs_ && !(deferredDiscs_ == &world.discs && sceneValid_ && scene_.matches(world)))
        deferredDiscs_->materialise();
    if (!deferred_) return;
    const bool continues = deferred_ == &world.contacts.contacts && sceneValid_
                        && scene_.matches(world) && continuing(world);
    if (!continues) deferred_->materialise();
}

// world.contacts as the one-pass step would have written them: the touching pairs in key
// order, their geometry from the positions of the step's end (the same functions and
// operands as stage 6a: the same bits), their forces and history from the pair.
void ExplicitIntegrator::fillContacts(std::vector<Contact>& out)
{
    deferred_ = nullptr;
    const World& world = *lastWorld_;
    const double kt = world.settings.contact.kt;
    const bool friction = world.models.friction;
    const double periodL = world.settings.period ? world.settings.period->length : 0.0;
    std::size_t m = 0;
    for (char t : touching_) m += (t & touchingFlag) != 0;
    out.clear();
    out.reserve(m);
    auto position = [&](int a) -> Point
    {
        if (bodiesAtEnd_) return Point{bodies_[a].x, bodies_[a].y};
        return Point{world.discs[a].x, world.discs[a].y};
    };
    for (std::size_t q = 0; q < pairs_.size(); ++q)
    {
        if (!(touching_[q] & touchingFlag)) continue;
        const Pair& p = pairs_[q];
        const int i = p.i, k = p.other();
        const Point xi = position(i);
        ContactGeometry g;
        if (p.wall()) g = discWallGeometry(xi.x, xi.y, bodies_[i].r, world.walls[k]);
        else
        {
            const Point xk = position(k);
            double dx = xk.x - xi.x;
            if (periodL > 0.0) dx = nearestImage(dx, periodL);
            g = discDiscGeometry(dx, xk.y - xi.y, bodies_[i].r, bodies_[k].r);
        }
        Contact c;
        c.i = i; c.k = k; c.wall = p.wall();
        c.kind = p.wall() ? ContactKind::discWall : ContactKind::discDisc;
        c.slipping = (touching_[q] & slippingFlag) != 0;
        const History& h = history_[q];
        c.gT = h.gT;
        c.gN = g.gN; c.nx = g.nx; c.ny = g.ny; c.li = g.li; c.lk = g.lk;
        c.px = c.py = 0.0;
        c.fN = h.fN;
        c.fT = friction ? kt*h.gT : 0.0;
        out.push_back(c);
    }
}

void ExplicitIntegrator::contactsReleased(const ContactVector* list)
{
    if (deferred_ == list) deferred_ = nullptr;
}

// world.discs' state as the commit would have written it: the free discs' from the arrays of
// the last commit (fixed discs keep theirs: the step never writes them)
void ExplicitIntegrator::fillDiscs(std::vector<Disc>& out)
{
    deferredDiscs_ = nullptr;
    const std::vector<Body>& state = committedInStart_ ? start_ : bodies_;
    const std::size_t n = std::min(out.size(), state.size());
    for (std::size_t a = 0; a < n; ++a)
    {
        if (fixed_[a]) continue;
        Disc& d = out[a];
        const Body& q = state[a];
        d.x = q.x; d.y = q.y; d.theta = q.theta;
        d.vx = q.vx; d.vy = q.vy; d.omega = q.w;
    }
}

void ExplicitIntegrator::discsReleased(const DiscVector* list)
{
    if (deferredDiscs_ == list) deferredDiscs_ = nullptr;
}

// The step starts from the arrays when world.discs is the vector of the last commit, unchanged
// since (its version: no non-const access); then the state of the last commit goes to start_
// (the kick reads it there and writes bodies_). Otherwise from the records, filled first.
void ExplicitIntegrator::chooseStart(const World& world)
{
    fromBodies_ = stateInBodies_ && lastWorld_ == &world && world.discs.version() == lastDiscsVersion_;
    if (fromBodies_)
    {
        if (!committedInStart_) bodies_.swap(start_);
        committedInStart_ = true;
        // (the deferred contacts' positions are now world.discs', filled from start_)
        bodiesAtEnd_ = false;
    }
    else
    {
        world.discs.materialise();
        stateInBodies_ = committedInStart_ = false;
    }
}

void ExplicitIntegrator::sumContactForces(const World& world)
{
    // The same sums, in the same (key) order, as stage 6 forms them: a continued run
    // (restart) starts from exactly the forces the uninterrupted one carries over.
    std::fill(contactForce_.begin(), contactForce_.end(), Load{});
    pairs_.clear();   // the history the next pair-list build carries over
    history_.clear();
    for (const Contact& c : world.contacts.contacts)
    {
        const double fx = -c.fN*c.nx - c.fT*c.ny;
        const double fy = -c.fN*c.ny + c.fT*c.nx;
        Load& fi = contactForce_[c.i];
        fi.x += fx;
        fi.y += fy;
        fi.t += c.li*c.fT;
        if (!c.wall)
        {
            Load& fk = contactForce_[c.k];
            fk.x -= fx;
            fk.y -= fy;
            fk.t += c.lk*c.fT;
        }
        Pair p;
        p.i = c.i; p.k = c.wall ? ~c.k : c.k;
        pairs_.push_back(p);
        History h;
        h.gT = c.gT; h.gN = c.gN; h.fN = c.fN;
        history_.push_back(h);
    }
    gatherBuilt_ = false;
}

double ExplicitIntegrator::buildPairList(const World& world)
{
    ++builds_;
    const ContactSettings& law = world.settings.contact;
    for (std::size_t a = 0; a < bodies_.size(); ++a)
    {
        x_[a] = bodies_[a].x;
        y_[a] = bodies_[a].y;
        built_[a] = Point{x_[a], y_[a]};
    }
    broadPhase_.findPairs(world, x_, y_, candidates_);
    oldPairs_.swap(pairs_);
    oldHistory_.swap(history_);
    const std::size_t nCandidates = candidates_.size(), nOld = oldPairs_.size();
    pairs_.resize(nCandidates);
    history_.resize(nCandidates);
    touching_.resize(nCandidates);
    std::vector<char> kept(nOld, 0);   // per old pair: carried over to a candidate
    // The history carried over by key, on the step's threads: each a contiguous run of the
    // candidates (sorted by key, as the old pairs are), merged with the old pairs from the
    // first whose key is not below its run's first; every candidate written by one thread
    // alone, so the list is the same for every T.
    runOnThreads([&](int t, int T)
    {
        const auto share = shareOf(nCandidates, t, T);
        if (share.first == share.second) return;
        const auto keyOf = [](const CandidatePair& cp) { return Contact::makeKey(cp.i, cp.k, cp.wall); };
        const std::uint64_t first = keyOf(candidates_[share.first]);
        std::size_t o = std::size_t(std::partition_point(oldPairs_.begin(), oldPairs_.end(),
            [first](const Pair& p) { return p.key() < first; }) - oldPairs_.begin());
        const std::vector<Disc>& d = world.discs.records();   // (masses: never owed)
        for (std::size_t c = share.first; c < share.second; ++c)
        {
            const CandidatePair& cp = candidates_[c];
            const std::uint64_t k = keyOf(cp);
            while (o < nOld && oldPairs_[o].key() < k) ++o;
            History h;
            if (o < nOld && oldPairs_[o].key() == k)
            {
                h = oldHistory_[o];
                kept[o++] = 1;
            }
            Pair& p = pairs_[c];
            p.i = cp.i;
            p.k = cp.wall ? ~cp.k : cp.k;
            h.c = dampingCoefficient(law, world.models,
                                     contactEffectiveMass(d[cp.i], cp.wall ? nullptr : &d[cp.k]));
            history_[c] = h;
            // (6a gives a slot to the pairs with flags: those whose history 6b reads)
            touching_[c] = h.gN != 0.0 ? touchingFlag : 0;
        }
    }, bodies_.size(), discsPerThread());
    // spring energy of the contacts no longer among the candidates, summed in the old list's
    // order (one thread's: the same bits for every T)
    double released = 0.0;
    for (std::size_t o = 0; o < nOld; ++o)
        if (!kept[o]) released += 0.5*law.kt*oldHistory_[o].gT*oldHistory_[o].gT;
    // the old list and the candidates are not kept between builds (a few per run): 60 bytes
    // a pair less memory for the run
    std::vector<Pair>().swap(oldPairs_);
    std::vector<History>().swap(oldHistory_);
    std::vector<CandidatePair>().swap(candidates_);
    gatherBuilt_ = false;   // built by the first pass that runs on several threads
    return released;
}

// Per disc, its pairs in increasing pair index: the order in which the serial loop over the
// pairs adds their forces to it (its pairs (i, k) with i < k by i, then its own by k, then
// its walls), so that the gathered sum is the serial one to the bit.
void ExplicitIntegrator::buildGatherLists()
{
    const std::size_t n = bodies_.size(), nPairs = pairs_.size();
    if (2*nPairs >= std::size_t(std::numeric_limits<std::uint32_t>::max()))
        throw Error("dda::ExplicitIntegrator: more than 2^31 candidate pairs");
    // A counting sort on the step's threads, each a contiguous run of the pairs: the thread
    // counts its run's pairs per disc, a disc's entries from run s go after those of the runs
    // before it, and each thread then fills its own entries in pair order: every list in
    // increasing pair index, as one thread's loop fills it.
    const int threads = threadCount();
    std::vector<std::uint32_t> count(std::size_t(threads)*n);   // per run, per disc
    int parts = 1;
    runOnThreads([&](int t, int T)
    {
        if (t == 0) parts = T;
        std::uint32_t* c = &count[std::size_t(t)*n];
        const auto share = shareOf(nPairs, t, T);
        for (std::size_t q = share.first; q < share.second; ++q)
        {
            const Pair& p = pairs_[q];
            ++c[p.i];
            if (!p.wall()) ++c[p.k];
        }
    }, n, discsPerThread());
    // each run's first entry per disc, in place of its count
    gatherStart_.resize(n + 1);
    std::uint32_t next = 0;
    for (std::size_t a = 0; a < n; ++a)
    {
        gatherStart_[a] = next;
        for (int t = 0; t < parts; ++t)
        {
            std::uint32_t& c = count[std::size_t(t)*n + a];
            const std::uint32_t entries = c;
            c = next;
            next += entries;
        }
    }
    gatherStart_[n] = next;
    gather_.resize(next);
    // (the runs of the count, shared out again: this region may get another T)
    runOnThreads([&](int t, int T)
    {
        for (int run = t; run < parts; run += T)
        {
            std::uint32_t* fill = &count[std::size_t(run)*n];
            const auto share = shareOf(nPairs, run, parts);
            for (std::size_t q = share.first; q < share.second; ++q)
            {
                const Pair& p = pairs_[q];
                gather_[fill[p.i]++] = std::uint32_t(2*q);
                if (!p.wall()) gather_[fill[p.k]++] = std::uint32_t(2*q + 1);
            }
        }
    }, n, discsPerThread());
}

namespace {

// The pass's cost [instructions] per pair of 6a and per slot of 6b (a pair that touches or
// touched), to split its blocks evenly between the threads: callgrind of the 20,100-disc heap
// on one thread (peerComparisonBench nBase=200, steps 100 - 300: 2.89 M instructions a step
// in 6a over 59,501 pairs, 4.66 M in 6b over 33,000 - 36,700 slots).
constexpr double gapCostPerPair = 49.0, lawCostPerSlot = 135.0;
// A heap's contacts change between two pair-list builds (the 20,100-disc heap goes from 21,900
// to 49,100 touching pairs in 2,000 steps on one list, most of them in its lower rows): the
// split is looked at again every splitInterval passes and redone when an even one takes
// unevenShare of a share off its largest. A new split builds the ownership again (on the
// threads), about a tenth of a step's instructions at 20k discs: at most 0.2 % of the steps'.
constexpr long splitInterval = 50;
constexpr double unevenShare = 0.02;

} // namespace

double ExplicitIntegrator::passCost(std::size_t blk) const
{
    const std::size_t q0 = blk*pairBlock, q1 = std::min(pairs_.size(), q0 + pairBlock);
    return gapCostPerPair*double(q1 - q0) + lawCostPerSlot*double(blockSlots_[blk]);
}

std::vector<std::size_t> ExplicitIntegrator::evenSplit(int T) const
{
    const std::size_t nBlocks = blocksFor(pairs_.size(), pairBlock);
    std::vector<double> before(nBlocks + 1, 0.0);   // cost of the blocks before blk
    for (std::size_t blk = 0; blk < nBlocks; ++blk) before[blk + 1] = before[blk] + passCost(blk);
    std::vector<std::size_t> split(T + 1, nBlocks);
    split[0] = 0;
    std::size_t blk = 0;
    for (int t = 1; t < T; ++t)
    {
        // the boundary nearest to t/T of the whole cost
        const double target = before[nBlocks]*double(t)/double(T);
        while (blk < nBlocks && before[blk + 1] <= target) ++blk;
        if (blk < nBlocks && before[blk + 1] - target < target - before[blk]) ++blk;
        split[t] = blk;
    }
    return split;
}

double ExplicitIntegrator::largestShare(const std::vector<std::size_t>& split) const
{
    double largest = 0.0;
    for (std::size_t t = 0; t + 1 < split.size(); ++t)
    {
        double cost = 0.0;
        for (std::size_t blk = split[t]; blk < split[t + 1]; ++blk) cost += passCost(blk);
        largest = std::max(largest, cost);
    }
    return largest;
}

bool ExplicitIntegrator::splitWorthRedoing(int T) const
{
    if (passesSinceSplit_ < splitInterval) return false;
    const double now = largestShare(passFirst_);
    return now - largestShare(evenSplit(T)) > unevenShare*now;
}

std::pair<std::size_t, std::size_t> ExplicitIntegrator::passShare(int t, int T) const
{
    if (T > 1 && ownedThreads_ == T) return {passFirst_[t], passFirst_[t + 1]};
    return shareOf(blocksFor(pairs_.size(), pairBlock), t, T);
}

// Which discs each of T threads owns in the pass (ForceSum::owned): those whose pairs (in
// increasing index: the gather list's first and last) all fall into the thread's share of
// the pass's blocks. In a heap numbered row by row a disc's pairs are a few rows of indices
// apart, so all but the discs near the shares' ends are owned.
void ExplicitIntegrator::buildOwnership(int T)
{
    const std::size_t n = bodies_.size(), nPairs = pairs_.size();
    const std::size_t nBlocks = blocksFor(nPairs, pairBlock);
    passFirst_ = evenSplit(T);
    passesSinceSplit_ = 0;
    const std::vector<std::size_t>& firstBlock = passFirst_;
    const auto threadOf = [&](std::size_t q)
    {
        const std::size_t blk = q/pairBlock;
        int t = 0;
        while (t + 1 < T && firstBlock[t + 1] <= blk) ++t;
        return t;
    };
    // (on the step's threads: the discs, then the blocks of pairs, each in contiguous runs;
    // every entry written by one thread)
    owner_.resize(n);
    pairOwned_.resize(nPairs);
    blockOwned_.resize(nBlocks);
    const int threads = threadCount();
    std::vector<std::size_t> first(std::size_t(threads)*T, n), last(std::size_t(threads)*T, 0);
    int parts = 1;
    runOnThreads([&](int s, int S)
    {
        if (s == 0) parts = S;
        std::size_t* f = &first[std::size_t(s)*T];
        std::size_t* l = &last[std::size_t(s)*T];
        const auto share = shareOf(n, s, S);
        for (std::size_t a = share.first; a < share.second; ++a)
        {
            owner_[a] = -1;
            const std::uint32_t e0 = gatherStart_[a], e1 = gatherStart_[a + 1];
            if (e0 == e1) continue;   // no pairs: its sum, 0, comes from the (empty) gather
            const int t = threadOf(gather_[e0] >> 1);
            if (threadOf(gather_[e1 - 1] >> 1) != t) continue;
            owner_[a] = t;
            f[t] = std::min(f[t], a);
            l[t] = a + 1;
        }
    }, n, discsPerThread());
    ownedFirst_.assign(T, n);
    ownedLast_.assign(T, 0);
    for (int s = 0; s < parts; ++s)
        for (int t = 0; t < T; ++t)
        {
            ownedFirst_[t] = std::min(ownedFirst_[t], first[std::size_t(s)*T + t]);
            ownedLast_[t] = std::max(ownedLast_[t], last[std::size_t(s)*T + t]);
        }
    runOnThreads([&](int s, int S)
    {
        const auto share = shareOf(nBlocks, s, S);
        for (std::size_t blk = share.first; blk < share.second; ++blk)
        {
            char blockOwned = 1;
            const std::size_t q1 = std::min(nPairs, (blk + 1)*pairBlock);
            for (std::size_t q = blk*pairBlock; q < q1; ++q)
            {
                const Pair& p = pairs_[q];
                const int t = threadOf(q);
                char own = owner_[p.i] == t ? ownI : 0;
                if (!p.wall() && owner_[p.k] == t) own |= ownK;
                const char all = p.wall() ? ownI : char(ownI | ownK);
                if (own != all)
                {
                    own |= needsSlot;
                    blockOwned = 0;
                }
                pairOwned_[q] = own;
            }
            blockOwned_[blk] = blockOwned;
        }
    }, n, discsPerThread());
    ownedThreads_ = T;
}

// --- the step ---------------------------------------------------------------------------

StepReport ExplicitIntegrator::step(World& world, double dt)
{
    settleDeferred(world);
    if (!world.polygons.empty()) return stepBodies(world, dt);
    checkStep(world, dt);                                   // 1
    const bool continued = startForces(world);              // 2
    chooseStart(world);
    // (a periodic scene writes its discs at the commit: the wrap moves them)
    commitTo_ = world.settings.period ? world.discs.data() : nullptr;
    prepareRegion(world);
    // One parallel region runs stages 3 - 8 (the discs' commit), the stages separated by a
    // barrier. When the pair list must be rebuilt (5), the region ends after 4; the build
    // runs (its disc queries on the threads), and a second region runs 6 - 8.
    const double skinHalf = broadPhaseInflation(world);
    bool rest = false;   // 6 - 8 ran in the first region
    runOnThreads([&](int t, int T)
    {
        if (t == 0) regionThreads_ = T;
        kickDriftPart(world, dt, t, T);                     // 3, 4
        barrier_.wait(T);
        if (!allOf(kickFinite_, T)) return;
        const double moved2 = *std::max_element(moved_.begin(), moved_.begin() + T);
        if (!continued || !(moved2 <= skinHalf*skinHalf)) return;   // 5
        if (t == 0) rest = true;
        passKickCommitPart(world, dt, t, T);                // 6 - 8
    }, world.discs.size(), discsPerThread());
    // a non-finite half step stops here, before the pass changes the pairs' history (the
    // state of world.contacts until the commit)
    if (!fromBodies_)
        anyExt_ = std::find(extSeen_.begin(), extSeen_.begin() + regionThreads_, 1)
               != extSeen_.begin() + regionThreads_;
    if (!allOf(kickFinite_, regionThreads_)) throwNonFinite(world, dt);
    StepSums sums;
    sums.externalWork = sumBlocks(workSums_, 1, 0);
    if (!rest)
    {
        sums.frictionDissipation += buildPairList(world);  // 5
        prepareRegion(world);
        runOnThreads([&](int t, int T) { passKickCommitPart(world, dt, t, T); },
                     world.discs.size(), discsPerThread());
    }
    if (!allOf(gatherFinite_, regionThreads_)) throwNonFinite(world, dt);
    passSums(sums);
    sums.kinetic = sumBlocks(energySums_, 2, 0);
    sums.gravitational = sumBlocks(energySums_, 2, 1);
    commit(world, dt, sums);                                // 8
    return StepReport{};
}

// 6 - 8 on thread t of T: the pass, the second half kick, the discs' commit (only when every
// disc's state is finite: a thread that finds its share finite cannot know the others')
void ExplicitIntegrator::passKickCommitPart(World& world, double dt, int t, int T)
{
    if (t == 0) regionThreads_ = T;
    contactPassPart(world, dt, t, T);                       // 6a, 6b (7 on one thread)
    barrier_.wait(T);
    if (T > 1) gatherKickPart(dt, t, T);                    // 7
    barrier_.wait(T);
    if (allOf(gatherFinite_, T)) commitDiscsPart(world, t, T);   // 8: discs
}

// The step's arrays sized before a region (nothing inside one may throw: every thread must
// reach every barrier), per thread for threadCount() threads, per block.
void ExplicitIntegrator::prepareRegion(const World& world)
{
    const int threads = threadCount();
    const std::size_t n = world.discs.size(), nPairs = pairs_.size();
    workSums_.resize(blocksFor(n, discBlock));
    energySums_.resize(2*blocksFor(n, discBlock));
    moved_.assign(threads, 0.0);
    kickFinite_.assign(threads, 1);
    gatherFinite_.assign(threads, 1);
    extSeen_.assign(threads, 0);
    regionThreads_ = 1;
    touching_.resize(nPairs);
    lawSums_.resize(blocksFor(nPairs, pairBlock));
    blockSlots_.resize(blocksFor(nPairs, pairBlock));
    if (gapScratch_.size() < std::size_t(threads)) gapScratch_.resize(threads);
    for (std::vector<Gap>& g : gapScratch_)
        if (g.size() < pairBlock + 2) g.resize(pairBlock + 2);
    // the threads the region will run on (runOnThreads with the discs and the fewest discs
    // per thread of a step, Threads.hpp)
    int T = threads;
    const std::size_t grain = discsPerThread();
    if (n/grain < std::size_t(T)) T = std::max<int>(1, int(n/grain));
    // the per-pair force slots and the gather lists serve a pass on several threads only: on
    // one, the forces are summed per disc in the pass (40 bytes a pair not spent)
    if (T > 1)
    {
        if (!gatherBuilt_)
        {
            buildGatherLists();
            ownedThreads_ = 0;
            // a new list: its pairs with flags are those its first 6b evaluates, bar the
            // pairs that close in that step
            for (std::size_t blk = 0; blk < blockSlots_.size(); ++blk)
            {
                const std::size_t q0 = blk*pairBlock, q1 = std::min(nPairs, q0 + pairBlock);
                blockSlots_[blk] = std::uint32_t(std::count_if(touching_.begin() + q0,
                    touching_.begin() + q1, [](char f) { return f != 0; }));
            }
        }
        gatherBuilt_ = true;
        pairForce_.resize(nPairs);
        if (ownedThreads_ != T) buildOwnership(T);
        else if (splitWorthRedoing(T))
        {
            ++passSplits_;
            buildOwnership(T);
        }
    }
}

bool ExplicitIntegrator::allOf(const std::vector<char>& flags, int T)
{
    return std::find(flags.begin(), flags.begin() + T, 0) == flags.begin() + T;
}

double ExplicitIntegrator::sumBlocks(const std::vector<double>& sums, std::size_t stride,
                                     std::size_t offset)
{
    double total = 0.0;
    for (std::size_t b = offset; b < sums.size(); b += stride) total += sums[b];
    return total;
}

// 1. stable step: the scene's set-up when it changed, dt checked against its stable step
void ExplicitIntegrator::checkStep(const World& world, double dt)
{
    if (!sceneValid_ || !scene_.matches(world)) setUpScene(world);
    if (!(dt > 0.0) || dt > stableStep_) refuseStep(world, dt, stableStep_);
}

void ExplicitIntegrator::refuseStep(const World& world, double dt, double dtMax) const
{
    std::ostringstream os;
    os.precision(6);
    os << "dda::ExplicitIntegrator: deltaT = " << dt << " s ";
    if (!(dt > 0.0)) os << "must be > 0";
    else
    {
        os << "exceeds the stable step " << dtMax << " s (critical step "
           << explicitCriticalStep(world) << " s of the stiffest contact, kn = "
           << world.settings.contact.kn << " N/m, kt = " << world.settings.contact.kt
           << " N/m, smallest free mass " << world.smallestFreeMass << " kg";
        if (!world.polygons.empty())
            os << ", smallest free polygon mass " << world.smallestFreePolygonMass << " kg";
        os << ", safety factor " << settings_.safetyFactor
           << "); lower deltaT or use integrator energyConsistent";
    }
    throw Error(os.str());
}

// 2. F_n: the contact forces carried over from the last step, unless the world is not the
//    one this integrator left (first step, restart, another integrator, ...). True when it is.
bool ExplicitIntegrator::startForces(World& world)
{
    if (!world.contactsCurrent) evaluateContacts(world);
    const bool continued = continuing(world);
    if (!continued) sumContactForces(world);
    return continued;
}

// From the records (fromBodies false): x_n, v_n and the loads of world.discs, the loads kept
// (load_, ext_) for the steps that start from the arrays. From the arrays: x_n, v_n of
// start_, the loads as kept. The same operations on the same operands either way. Without
// external loads (ext false: every one +0, anyExt_) the external work is +0 either way and is
// left out, and the load is the weight + 0 (load_ holds weight + (+0): the same bits), formed
// from constants_ instead of read from load_ (24 bytes a disc less to read).
template<bool fromBodies, bool ext>
[[gnu::always_inline]] inline void ExplicitIntegrator::kickDrift(const World& world, double dt,
                                                                 int t, int T)
{
    const Disc* discs = world.discs.records().data();   // (filled by chooseStart when read)
    const std::size_t n = world.discs.size();
    const std::size_t nBlocks = blocksFor(n, discBlock);
    const double h = 0.5*dt;
    Body* b = bodies_.data();
    const Body* s = start_.data();
    Load* load = load_.data();
    Load* extLoad = ext_.data();
    const Load* fc = contactForce_.data();
    const DiscConstants* kd = constants_.data();
    const Point* built = built_.data();
    const char* halo = anyHalo_ ? halo_.data() : nullptr;
    const char* fixed = fixed_.data();
    double moved2 = 0.0;
    bool ok = true, extSeen = false;
    const auto share = shareOf(nBlocks, t, T);
    for (std::size_t blk = share.first; blk < share.second; ++blk)
    {
        double externalWork = 0.0;
        const std::size_t a1 = std::min(n, (blk + 1)*discBlock);
        for (std::size_t a = blk*discBlock; a < a1; ++a)
        {
            Body& q = b[a];
            if (fixed[a])
            {
                // fixed discs never move; their velocity is ignored (taken as 0)
                if constexpr (fromBodies) q = s[a];
                else
                {
                    const Disc& d = discs[a];
                    q.x = d.x; q.y = d.y; q.theta = d.theta;
                    q.vx = q.vy = q.w = 0.0;
                    load[a] = Load{};
                    extLoad[a] = Load{};
                }
            }
#if defined(__SSE2__) && !defined(DDA_EXPLICIT_SCALAR)
            else if constexpr (fromBodies && !ext)
            {
                // the common step (from the arrays, weight only): x and y in the two lanes
                // of one register, the scalar operations lane by lane
                const Body& p = s[a];
                const Load c = halo && halo[a] ? Load{} : fc[a];
                const __m128d load = _mm_add_pd(_mm_loadu_pd(&kd[a].weightX), _mm_setzero_pd());
                const __m128d v = _mm_add_pd(_mm_load_pd(&p.vx), _mm_mul_pd(_mm_mul_pd(
                    _mm_set1_pd(h), _mm_add_pd(load, _mm_set_pd(c.y, c.x))),
                    _mm_set1_pd(p.invM)));
                _mm_store_pd(&q.vx, v);
                const double w = p.w + h*(0.0 + c.t)*kd[a].invI;
                q.w = w;
                const __m128d xy = _mm_add_pd(_mm_load_pd(&p.x), _mm_mul_pd(_mm_set1_pd(dt), v));
                _mm_store_pd(&q.x, xy);
                const double theta = p.theta + dt*w;
                q.theta = theta;
                // the loop's tail (below) on the values in the registers, the same operations
                // (the load's torque, +0, changes no sum's finiteness and is left out)
                const __m128d d = _mm_sub_pd(xy, _mm_loadu_pd(&built[a].x));
                const __m128d d2 = _mm_mul_pd(d, d);
                moved2 = std::max(moved2, _mm_cvtsd_f64(d2)
                                          + _mm_cvtsd_f64(_mm_unpackhi_pd(d2, d2)));
                const double sum = _mm_cvtsd_f64(xy) + _mm_cvtsd_f64(_mm_unpackhi_pd(xy, xy))
                                 + theta + _mm_cvtsd_f64(v) + _mm_cvtsd_f64(_mm_unpackhi_pd(v, v))
                                 + w + _mm_cvtsd_f64(load)
                                 + _mm_cvtsd_f64(_mm_unpackhi_pd(load, load));
                ok &= std::isfinite(sum);
                continue;
            }
#endif
            else
            {
                double x, y, theta, vx, vy, w;
                Load e;
                bool isHalo;
                if constexpr (fromBodies)
                {
                    const Body& p = s[a];
                    x = p.x; y = p.y; theta = p.theta; vx = p.vx; vy = p.vy; w = p.w;
                    if constexpr (ext) e = extLoad[a];
                    isHalo = halo && halo[a];
                }
                else
                {
                    const Disc& d = discs[a];
                    x = d.x; y = d.y; theta = d.theta; vx = d.vx; vy = d.vy; w = d.omega;
                    e = Load{d.extFx, d.extFy, d.extTorque};
                    extLoad[a] = e;
                    // (-0 counts: weight + (-0) is not weight + 0 for a weight of -0)
                    extSeen |= e.x != 0.0 || e.y != 0.0 || e.t != 0.0 || std::signbit(e.x)
                             || std::signbit(e.y) || std::signbit(e.t);
                    Load& l = load[a];
                    l.x = kd[a].weightX + e.x;
                    l.y = kd[a].weightY + e.y;
                    l.t = e.t;
                    isHalo = d.halo;
                }
                const Load l = ext ? load[a] : Load{kd[a].weightX + 0.0, kd[a].weightY + 0.0, 0.0};
                // a halo disc: extFx.. is its owner's whole F_n (Disc.hpp)
                const Load c = isHalo ? Load{} : fc[a];
                q.vx = vx + h*(l.x + c.x)*q.invM;
                q.vy = vy + h*(l.y + c.y)*q.invM;
                q.w  = w + h*(l.t + c.t)*kd[a].invI;
                q.x = x + dt*q.vx;
                q.y = y + dt*q.vy;
                q.theta = theta + dt*q.w;
                if constexpr (ext)
                    if (!isHalo) externalWork += dt*(e.x*q.vx + e.y*q.vy + e.t*q.w);
            }
            const double dx = q.x - built[a].x, dy = q.y - built[a].y;
            moved2 = std::max(moved2, dx*dx + dy*dy);
            const Load l = ext || fixed[a] ? load[a]
                         : Load{kd[a].weightX + 0.0, kd[a].weightY + 0.0, 0.0};
            ok &= std::isfinite(q.x + q.y + q.theta + q.vx + q.vy + q.w + l.x + l.y + l.t);
        }
        workSums_[blk] = externalWork;
    }
    moved_[t] = moved2;
    kickFinite_[t] = ok;
    extSeen_[t] = extSeen;
}

#ifdef DDA_LAW_AVX2
// kickDrift compiled for AVX2: the same IEEE operations in the same order (no FMA), in VEX's
// three-operand forms, which need no register copies. (The twins are defined before the
// functions that call them: met first at the call, GCC instantiates them for the generic
// target and ignores the attributes given later.)
template<bool fromBodies, bool ext>
DDA_AVX2 void ExplicitIntegrator::kickDriftAvx2(const World& world, double dt, int t, int T)
{
    kickDrift<fromBodies, ext>(world, dt, t, T);
}
#endif

// 3.-4. half kick and drift of thread t's share, into the integrator's arrays (world.discs
//       stays x_n, v_n until the commit); per thread the square of the largest displacement
//       since the pair list was built and whether the state is finite, per block the
//       external work
void ExplicitIntegrator::kickDriftPart(const World& world, double dt, int t, int T)
{
    if (t == 0) bodiesAtEnd_ = false;   // (the deferred contacts' positions: world.discs')
#ifdef DDA_LAW_AVX2
    if (simd_ == LawSimd::avx2)
    {
        if (!fromBodies_) kickDriftAvx2<false, true>(world, dt, t, T);
        else if (anyExt_) kickDriftAvx2<true, true>(world, dt, t, T);
        else kickDriftAvx2<true, false>(world, dt, t, T);
        return;
    }
#endif
    if (!fromBodies_) kickDrift<false, true>(world, dt, t, T);
    else if (anyExt_) kickDrift<true, true>(world, dt, t, T);
    else kickDrift<true, false>(world, dt, t, T);
}

// 6a. the gaps and normals of a block's pairs at x_{n+1}, first: a short loop whose square
//     roots and divisions overlap from pair to pair (in one loop with the law, the long chain
//     of dependent operations per pair would leave the processor waiting). A pair's geometry
//     goes into the next free slot of the thread's scratch, which it keeps only when 6b has
//     to evaluate the pair: it touches now (g_N < 0 in the slot) or did at its last
//     evaluation (its touching_ flags are not 0). 6b reads it back from there and writes the
//     pair's flags; a pair without a slot keeps its flags, 0. The scratch holds one block
//     (pairBlock + 2 slots, ~48 KB), so it stays in the cache between the two loops: nothing
//     of a contact is written to memory but its pair's history. In a periodic scene a disc
//     pair's x distance is to its nearest image (World.hpp, Period): its own instance, so
//     that the scene without a period runs the loop it always ran. Returns the slots filled.
template<bool periodic>
std::size_t ExplicitIntegrator::gapPass(const World& world, std::size_t q0, std::size_t q1,
                                        Gap* slot)
{
#ifdef DDA_LAW_AVX2
    if constexpr (!periodic)
        if (simd_ == LawSimd::avx2) return gapPassAvx2(world, q0, q1, slot);
#endif
    const GapPass a = gapArrays(world);
    std::size_t m = 0;   // slots filled
    std::size_t q = q0;
#if defined(__SSE2__) && !defined(DDA_EXPLICIT_SCALAR)
    if constexpr (!periodic)
    {
        for (; q + 1 < q1; )
        {
            if (a.pairs[q].wall() || a.pairs[q + 1].wall())
            {
                m = gapOne<false>(a, q, slot, m);
                ++q;
                continue;
            }
            m = gapTwo(q, a.pairs, a.b, slot, m, a.touching);
            q += 2;
        }
    }
#endif
    for (; q < q1; ++q) m = gapOne<periodic>(a, q, slot, m);
    return m;
}

ExplicitIntegrator::GapPass ExplicitIntegrator::gapArrays(const World& world) const
{
    return GapPass{touching_.data(), pairs_.data(), bodies_.data(), world.walls.data(),
                   world.settings.period ? world.settings.period->length : 0.0};
}

// one pair q of 6a into slot m; returns the slots filled after it
template<bool periodic>
inline std::size_t ExplicitIntegrator::gapOne(const GapPass& a, std::size_t q, Gap* slot,
                                              std::size_t m)
{
    const Body* b = a.b;
    const Pair& p = a.pairs[q];
    const int i = p.i, k = p.other();
    Gap& c = slot[m];
    ContactGeometry g;
    if (p.wall()) g = discWallGeometry(b[i].x, b[i].y, b[i].r, a.walls[k]);
    else
    {
        double dx = b[k].x - b[i].x;
        if constexpr (periodic) dx = nearestImage(dx, a.periodL);
        const double dy = b[k].y - b[i].y;
        if (discsApart(dx, dy, b[i].r, b[k].r)) g.gN = 1.0;   // open, no sqrt
        else g = discDiscGeometry(dx, dy, b[i].r, b[k].r);
    }
    c.gN = g.gN; c.nx = g.nx; c.ny = g.ny; c.li = g.li; c.lk = g.lk;
    const bool touches = g.gN < 0.0, was = a.touching[q] != 0;
    c.tag = Gap::tagOf(q, touches && was && !p.wall());
    return m + (touches | was);   // (no branch: whether a pair touches flickers)
}

#if defined(__SSE2__) && !defined(DDA_EXPLICIT_SCALAR)
// Two disc-disc pairs q, q + 1 at a time: their square roots and divisions in one
// instruction each (the processor's divider is the narrowest part of 6a). The same
// operations as discDiscGeometry in each lane, IEEE-rounded alike: bit-identical to the
// scalar loop. A pair found apart gets g_N >= 0 here as there (no early exit, the lanes are
// computed anyway). (-DDDA_EXPLICIT_SCALAR builds the scalar loop only: to check that the
// two agree.) Slots m and m + 1 must be writable; returns the slots filled after the two.
inline std::size_t ExplicitIntegrator::gapTwo(std::size_t q, const Pair* pairs, const Body* b,
                                              Gap* slot, std::size_t m, const char* touching)
{
    const Pair& p0 = pairs[q];
    const Pair& p1 = pairs[q + 1];
    const int i0 = p0.i, k0 = p0.k, i1 = p1.i, k1 = p1.k;
    // x_k - x_i and y_k - y_i of each pair in one subtraction (x, y: one aligned pair of
    // doubles in a Body), then dx of both pairs in one register and dy in another
    const __m128d d0 = _mm_sub_pd(_mm_load_pd(&b[k0].x), _mm_load_pd(&b[i0].x));
    const __m128d d1 = _mm_sub_pd(_mm_load_pd(&b[k1].x), _mm_load_pd(&b[i1].x));
    const __m128d dx = _mm_unpacklo_pd(d0, d1), dy = _mm_unpackhi_pd(d0, d1);
    // (_mm_set_pd takes lane 1, then lane 0)
    const __m128d ri = _mm_set_pd(b[i1].r, b[i0].r), rk = _mm_set_pd(b[k1].r, b[k0].r);
    const __m128d dist = _mm_sqrt_pd(_mm_add_pd(_mm_mul_pd(dx, dx), _mm_mul_pd(dy, dy)));
    const __m128d inv = _mm_div_pd(_mm_set1_pd(1.0), dist);
    const __m128d apart = _mm_cmpgt_pd(dist, _mm_setzero_pd());   // else n = (0, 1)
    const __m128d nx = _mm_and_pd(apart, _mm_mul_pd(dx, inv));
    const __m128d ny = _mm_or_pd(_mm_and_pd(apart, _mm_mul_pd(dy, inv)),
                                 _mm_andnot_pd(apart, _mm_set1_pd(1.0)));
    const __m128d gN = _mm_sub_pd(dist, _mm_add_pd(ri, rk));
    // (the lever arms r + g_N/2 are formed by 6b from the radii)
    const int t = _mm_movemask_pd(_mm_cmplt_pd(gN, _mm_setzero_pd()));   // touching lanes
    const bool w0 = touching[q] != 0, w1 = touching[q + 1] != 0;
    Gap& c0 = slot[m];
    _mm_storel_pd(&c0.gN, gN); _mm_storel_pd(&c0.nx, nx); _mm_storel_pd(&c0.ny, ny);
    c0.tag = Gap::tagOf(q, (t & 1) && w0);
    m += (t & 1) | w0;
    Gap& c1 = slot[m];
    _mm_storeh_pd(&c1.gN, gN); _mm_storeh_pd(&c1.nx, nx); _mm_storeh_pd(&c1.ny, ny);
    c1.tag = Gap::tagOf(q + 1, (t >> 1) && w1);
    m += (t >> 1) | w1;
    return m;
}
#endif

#ifdef DDA_LAW_AVX2
namespace {

// [a[0], a[1], b[0], b[1]]: two adjacent doubles of one record in the low half, of another
// in the high half (then unpacklo/unpackhi of two such registers gives four lanes)
DDA_AVX2 [[gnu::always_inline]] inline __m256d halves(const double* a, const double* b)
{
    return _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(a)), _mm_loadu_pd(b), 1);
}

// lanes 0, 2 in one register's halves and 1, 3 in another's, unpacked into lane order
DDA_AVX2 [[gnu::always_inline]] inline void lanes(__m256d a02, __m256d a13, __m256d& lo,
                                                  __m256d& hi)
{
    lo = _mm256_unpacklo_pd(a02, a13);
    hi = _mm256_unpackhi_pd(a02, a13);
}

} // namespace
#endif

#ifdef DDA_LAW_AVX2
// 6a without a period, four disc-disc pairs in a row at a time (gapFour), else two (gapTwo),
// else one (a wall among them: gapOne), in pair order
DDA_AVX2 std::size_t ExplicitIntegrator::gapPassAvx2(const World& world, std::size_t q0,
                                                     std::size_t q1, Gap* slot)
{
    const GapPass a = gapArrays(world);
    std::size_t m = 0;
    std::size_t q = q0;
    while (q + 1 < q1)
    {
        // (a wall pair has k < 0: four pairs without one have no sign bit among their k)
        if (q + 3 < q1 && (a.pairs[q].k | a.pairs[q + 1].k | a.pairs[q + 2].k
                           | a.pairs[q + 3].k) >= 0)
        {
            m = gapFour(q, a.pairs, a.b, slot, m, a.touching);
            q += 4;
        }
        else if (!a.pairs[q].wall() && !a.pairs[q + 1].wall())
        {
            m = gapTwo(q, a.pairs, a.b, slot, m, a.touching);
            q += 2;
        }
        else m = gapOne<false>(a, q++, slot, m);
    }
    for (; q < q1; ++q) m = gapOne<false>(a, q, slot, m);
    return m;
}

// gapTwo in four lanes, pairs q to q + 3: the same operations lane by lane (slots m to
// m + 3 must be writable)
DDA_AVX2 [[gnu::always_inline]] inline std::size_t
ExplicitIntegrator::gapFour(std::size_t q, const Pair* pairs, const Body* b, Gap* slot,
                            std::size_t m, const char* touching)
{
    const Pair* p = pairs + q;
    const Body &i0 = b[p[0].i], &i1 = b[p[1].i], &i2 = b[p[2].i], &i3 = b[p[3].i];
    const Body &k0 = b[p[0].k], &k1 = b[p[1].k], &k2 = b[p[2].k], &k3 = b[p[3].k];
    // x_k - x_i, y_k - y_i of each pair in one subtraction, pairs 0 and 2 in one register's
    // halves, 1 and 3 in another's; unpacked: dx and dy in lane order
    const __m256d d02 = _mm256_sub_pd(halves(&k0.x, &k2.x), halves(&i0.x, &i2.x));
    const __m256d d13 = _mm256_sub_pd(halves(&k1.x, &k3.x), halves(&i1.x, &i3.x));
    __m256d dx, dy;
    lanes(d02, d13, dx, dy);
    // (the radii from the (w, r) halves of each Body)
    __m256d wi, ri, wk, rk;
    lanes(halves(&i0.w, &i2.w), halves(&i1.w, &i3.w), wi, ri);
    lanes(halves(&k0.w, &k2.w), halves(&k1.w, &k3.w), wk, rk);
    const __m256d one = _mm256_set1_pd(1.0), zero = _mm256_setzero_pd();
    const __m256d dist = _mm256_sqrt_pd(_mm256_add_pd(_mm256_mul_pd(dx, dx),
                                                      _mm256_mul_pd(dy, dy)));
    const __m256d inv = _mm256_div_pd(one, dist);
    const __m256d apart = _mm256_cmp_pd(dist, zero, _CMP_GT_OQ);   // else n = (0, 1)
    const __m256d nx = _mm256_and_pd(apart, _mm256_mul_pd(dx, inv));
    const __m256d ny = _mm256_or_pd(_mm256_and_pd(apart, _mm256_mul_pd(dy, inv)),
                                    _mm256_andnot_pd(apart, one));
    const __m256d gN = _mm256_sub_pd(dist, _mm256_add_pd(ri, rk));
    const int t = _mm256_movemask_pd(_mm256_cmp_pd(gN, zero, _CMP_LT_OQ));   // touching
    // g_N, n_x of a pair in one store: lanes 0, 2 in gx02's halves, 1, 3 in gx13's
    const __m256d gx02 = _mm256_unpacklo_pd(gN, nx), gx13 = _mm256_unpackhi_pd(gN, nx);
    const __m128d gx[4] = {_mm256_castpd256_pd128(gx02), _mm256_castpd256_pd128(gx13),
                           _mm256_extractf128_pd(gx02, 1), _mm256_extractf128_pd(gx13, 1)};
    const __m128d ny01 = _mm256_castpd256_pd128(ny), ny23 = _mm256_extractf128_pd(ny, 1);
    const __m128d nyL[4] = {ny01, _mm_unpackhi_pd(ny01, ny01), ny23,
                            _mm_unpackhi_pd(ny23, ny23)};
    // the four pairs' flags not 0 (touched at their last evaluation) as four bits
    std::int32_t flags;
    std::memcpy(&flags, touching + q, 4);
    const int was = ~_mm_movemask_epi8(_mm_cmpeq_epi8(_mm_cvtsi32_si128(flags),
                                                      _mm_setzero_si128())) & 0xF;
    const int keep = t | was, common = t & was;
    for (int j = 0; j < 4; ++j)
    {
        Gap& c = slot[m];
        _mm_storeu_pd(&c.gN, gx[j]);
        _mm_storel_pd(&c.ny, nyL[j]);
        c.tag = Gap::tagOf(q + j, (common >> j) & 1);
        m += (keep >> j) & 1;
    }
    return m;
}
#endif

// 6. the pass over the pairs, thread t of T: a contiguous run of whole blocks of pairs,
//    block by block their gaps (6a) into the thread's scratch and then their law (6b); each
//    pair's forces go to its own slot of pairForce_ (on one thread: straight into the discs'
//    sums), each block's budget terms to its own LawSums, summed over the blocks in order
//    (passSums): the same numbers for every T.
void ExplicitIntegrator::contactPassPart(const World& world, double dt, int t, int T)
{
    const std::size_t nPairs = pairs_.size();
    const bool periodic = world.settings.period.has_value();
    // on one thread the forces are summed per disc as the pairs go (the same order as the
    // gather, without the per-pair slots' memory traffic); on several, so are those of the
    // discs the thread owns (buildOwnership), when it was built for this T
    const bool owned = T > 1 && ownedThreads_ == T;
    if (t == 0)
    {
        summedInPass_ = T == 1;
        ownedInPass_ = owned;
        ++passesSinceSplit_;
    }
    Gap* scratch = gapScratch_[t].data();
    if (T == 1) std::fill(contactForce_.begin(), contactForce_.end(), Load{});
    if (owned)
    {
        Load* fc = contactForce_.data();
        const int* owner = owner_.data();
        for (std::size_t a = ownedFirst_[t]; a < ownedLast_[t]; ++a)
            if (owner[a] == t) fc[a] = Load{};
    }
    // On one thread stage 7 follows the pass block by block: a disc's pairs all have i <= its
    // index (sorted by (i, wall, k), k > i), so once the pairs up to the next block's first i
    // are done, the discs before that i have their F_{n+1} and get their second kick while
    // their state and forces are still in the cache (a separate loop over the discs read
    // them from memory again).
    KickCursor kick;
    const bool weightOnly = fromBodies_ && !anyExt_;
    const std::size_t n = bodies_.size();
    const auto share = passShare(t, T);
    std::uint32_t* blockSlots = blockSlots_.data();
    for (std::size_t blk = share.first; blk < share.second; ++blk)
    {
        const std::size_t q0 = blk*pairBlock, q1 = std::min(nPairs, q0 + pairBlock);
        const std::size_t m = periodic ? gapPass<true>(world, q0, q1, scratch)
                                       : gapPass<false>(world, q0, q1, scratch);
        blockSlots[blk] = std::uint32_t(m);
        // (a block whose pairs' discs are all the thread's: the one-thread loop, no test per
        // pair; most blocks are, all but those at a share's ends)
        if (T == 1 || (owned && blockOwned_[blk]))
            lawBlock<ForceSum::direct>(world, dt, blk, scratch, m);
        else if (owned) lawBlock<ForceSum::owned>(world, dt, blk, scratch, m);
        else lawBlock<ForceSum::slots>(world, dt, blk, scratch, m);
        if (T == 1)
        {
            const std::size_t done = q1 < nPairs ? std::size_t(pairs_[q1].i) : n;
            if (weightOnly) kickSummed<true>(dt, done, kick);
            else kickSummed<false>(dt, done, kick);
        }
    }
    if (T == 1)
    {
        if (weightOnly) kickSummed<true>(dt, n, kick);
        else kickSummed<false>(dt, n, kick);
        gatherFinite_[0] = kick.ok;
    }
}

// Stage 7 on one thread, the discs from cursor.next to a1 (their forces summed in the
// pass): per block of discs the sums of gatherKick, in the same order from the same 0.
template<bool weightOnly>
void ExplicitIntegrator::kickSummed(double dt, std::size_t a1, KickCursor& cursor)
{
#ifdef DDA_LAW_AVX2
    if (simd_ == LawSimd::avx2)
    {
        kickSummedAvx2<weightOnly>(dt, a1, cursor);
        return;
    }
#endif
    kickSummedLoop<weightOnly>(dt, a1, cursor);
}

#ifdef DDA_LAW_AVX2
// kickSummed compiled for AVX2 (the same operations in the same order, no FMA)
template<bool weightOnly>
DDA_AVX2 void ExplicitIntegrator::kickSummedAvx2(double dt, std::size_t a1, KickCursor& cursor)
{
    kickSummedLoop<weightOnly>(dt, a1, cursor);
}
#endif

template<bool weightOnly>
[[gnu::always_inline]] inline void ExplicitIntegrator::kickSummedLoop(double dt, std::size_t a1,
                                                                      KickCursor& cursor)
{
    const double h = 0.5*dt;
    const std::size_t n = bodies_.size();
    // (the sums in locals: through the cursor, every store of the kick could change them, and
    // they would be stored and read again for each disc)
    double kinetic = cursor.kinetic, gravitational = cursor.gravitational;
    bool ok = cursor.ok;
    std::size_t a = cursor.next;
    while (a < a1)
    {
        if (a % discBlock == 0) kinetic = gravitational = 0.0;
        const std::size_t blockEnd = std::min(n, (a/discBlock + 1)*discBlock);
        for (const std::size_t end = std::min(a1, blockEnd); a < end; ++a)
            ok &= kickDisc<weightOnly>(a, contactForce_[a], h, kinetic, gravitational);
        if (a == blockEnd)
        {
            energySums_[2*((a - 1)/discBlock)] = kinetic;
            energySums_[2*((a - 1)/discBlock) + 1] = gravitational;
        }
    }
    cursor.kinetic = kinetic;
    cursor.gravitational = gravitational;
    cursor.ok = ok;
    cursor.next = std::max(cursor.next, a1);
}

// Disc a's second half kick with its contact forces f (stage 7), its kinetic and
// gravitational energy added to the sums; false when its state is not finite
template<bool weightOnly>
[[gnu::always_inline]] inline bool ExplicitIntegrator::kickDisc(std::size_t a, const Load& f,
                                                                 double h, double& kinetic,
                                                                 double& gravitational)
{
    // (fixed discs: invM = invI = 0 and zero loads, so their velocity stays 0)
    const DiscConstants& k = constants_[a];
    // (weight + 0 and 0: the bits of load_, kickDrift; fixed discs' are 0 + 0)
    const Load l = weightOnly ? Load{k.weightX + 0.0, k.weightY + 0.0, 0.0} : load_[a];
    Body& q = bodies_[a];
    q.vx += h*(l.x + f.x)*q.invM;
    q.vy += h*(l.y + f.y)*q.invM;
    q.w  += h*(l.t + f.t)*k.invI;
    const Masses& mi = masses_[a];
    kinetic += 0.5*mi.mass*(q.vx*q.vx + q.vy*q.vy) + 0.5*mi.inertia*q.w*q.w;
    gravitational -= k.weightX*q.x + k.weightY*q.y;
    return std::isfinite(q.x + q.y + q.theta + q.vx + q.vy + q.w);
}

void ExplicitIntegrator::passSums(StepSums& sums) const
{
    LawSums s{0.0, 0.0, 0.0, 0.0, 0.0};
    for (const LawSums& block : lawSums_)
    {
        s.friction += block.friction;
        s.damping += block.damping;
        s.elasticN += block.elasticN;
        s.elasticT += block.elasticT;
        s.overlap = std::max(s.overlap, block.overlap);
    }
    sums.frictionDissipation += s.friction;
    sums.dampingDissipation += s.damping;
    sums.elasticN = s.elasticN;
    sums.elasticT = s.elasticT;
    sums.overlap = s.overlap;
}

ExplicitIntegrator::LawSimd ExplicitIntegrator::chosenLawSimd()
{
    bool avx2 = false;
#ifdef DDA_LAW_AVX2
    __builtin_cpu_init();
    avx2 = __builtin_cpu_supports("avx2");
#endif
#if defined(__SSE2__) && !defined(DDA_EXPLICIT_SCALAR)
    const LawSimd widest = avx2 ? LawSimd::avx2 : LawSimd::sse2;
#else
    const LawSimd widest = LawSimd::scalar;
#endif
    const char* env = std::getenv("DDA_SIMD");
    if (!env || !*env) return widest;
    const std::string value(env);
    if (value == "sse2") return widest == LawSimd::scalar ? widest : LawSimd::sse2;
    if (value == "avx2")
    {
        if (avx2 || widest == LawSimd::scalar) return widest;
        throw Error("dda explicit integrator: environment variable DDA_SIMD = 'avx2', but "
                    "this CPU has no AVX2 (set sse2, or leave DDA_SIMD unset)");
    }
    throw Error("dda explicit integrator: environment variable DDA_SIMD = '" + value
                + "' is not one of sse2, avx2 (the instructions of the law pass)");
}

const char* ExplicitIntegrator::lawLanes() const
{
    switch (simd_)
    {
        case LawSimd::avx2: return "avx2";
        case LawSimd::sse2: return "sse2";
        default: return "scalar";
    }
}

#if defined(__SSE2__) && !defined(DDA_EXPLICIT_SCALAR)
namespace {

// two doubles as one SSE2 register: a in lane 0, b in lane 1 (_mm_set_pd takes lane 1 first)
inline __m128d lanes2(double a, double b) { return _mm_set_pd(b, a); }
inline double lane0(__m128d v) { return _mm_cvtsd_f64(v); }
inline double lane1(__m128d v) { return _mm_cvtsd_f64(_mm_unpackhi_pd(v, v)); }

} // namespace

// formed once per block (kept in memory, read as operands: not re-formed per call)
struct ExplicitIntegrator::LawLanes
{
    __m128d kn, kt, dt, mu, half, halfKn, halfKt, two, sign;
    explicit LawLanes(const LawPass& k)
    :
        kn(_mm_set1_pd(k.kn)), kt(_mm_set1_pd(k.kt)), dt(_mm_set1_pd(k.dt)),
        mu(_mm_set1_pd(k.law.mu)), half(_mm_set1_pd(0.5)), halfKn(_mm_set1_pd(0.5*k.kn)),
        halfKt(_mm_set1_pd(0.5*k.kt)), two(_mm_set1_pd(2.0)), sign(_mm_set1_pd(-0.0))
    {}
};
#endif

// 6b for the block blk, over the slots 6a kept (the pairs that touch or touched, in pair
// order): one instance per combination of the models (the flags are then constants: no
// tests in the loop, fewer registers taken).
template<ExplicitIntegrator::ForceSum sum>
void ExplicitIntegrator::lawBlock(const World& world, double dt, std::size_t blk,
                                  const Gap* slot, std::size_t m)
{
    if (anyHalo_) lawModels<sum, true>(world, dt, blk, slot, m);
    else lawModels<sum, false>(world, dt, blk, slot, m);
}

template<ExplicitIntegrator::ForceSum sum, bool halos>
void ExplicitIntegrator::lawModels(const World& world, double dt, std::size_t blk,
                                   const Gap* slot, std::size_t m)
{
    const ActiveModels& models = world.models;
    if (models.damping)
    {
        if (models.friction) lawPairs<true, true, sum, halos>(world, dt, blk, slot, m);
        else lawPairs<true, false, sum, halos>(world, dt, blk, slot, m);
    }
    else
    {
        if (models.friction) lawPairs<false, true, sum, halos>(world, dt, blk, slot, m);
        else lawPairs<false, false, sum, halos>(world, dt, blk, slot, m);
    }
}

// The law pass's copies of the settings and raw pointers: the stores into the force
// arrays then cannot alias them, and the compiler keeps them in registers
template<bool damping, bool friction>
ExplicitIntegrator::LawPass ExplicitIntegrator::lawPass(const World& world, double dt)
{
    LawPass k{world.settings.contact, world.models, world.settings.contact.kn,
              world.settings.contact.kt, dt, bodies_.data(), pairForce_.data(),
              contactForce_.data(), pairOwned_.data(), touching_.data(), pairs_.data(),
              history_.data()};
    k.active.damping = damping;
    k.active.friction = friction;
    return k;
}

// One slot through the scalar law, in its place among the slots taken in lanes (a new
// contact, a wall pair, an opening pair, a halo pair, an odd slot). A pair whose first disc
// is a halo copy (Disc.hpp) adds to `owners`: the process that owns that disc counts the
// pair's dissipation.
template<bool damping, bool friction, ExplicitIntegrator::ForceSum sum, bool halos>
[[gnu::always_inline]] inline void
ExplicitIntegrator::lawOne(const World& world, const Gap& c, const LawPass& k, LawSums& s,
                           LawSums& owners) const
{
    const std::size_t q = c.q();
    const Pair& p = k.pairs[q];
    LawSums& sums = halos && halo_[p.i] ? owners : s;
    if (c.gN < 0.0)
        k.touching[q] = contactLaw<damping, friction, sum>(world, p, k.history[q], c, q, k, sums);
    else
    {
        pairOpened<damping>(world, p, k.history[q], k, sums);
        k.touching[q] = 0;
    }
}

// The block's sums stored; the halo pairs' elastic energy and overlap are state, the same
// on every process, and join the block's
template<bool halos>
void ExplicitIntegrator::lawBlockSums(std::size_t blk, LawSums s, const LawSums& owners)
{
    if constexpr (halos)
    {
        s.elasticN += owners.elasticN;
        s.elasticT += owners.elasticT;
        s.overlap = std::max(s.overlap, owners.overlap);
    }
    lawSums_[blk] = s;
}

template<bool damping, bool friction, ExplicitIntegrator::ForceSum sum, bool halos>
void ExplicitIntegrator::lawPairs(const World& world, double dt, std::size_t blk,
                                  const Gap* slot, std::size_t m)
{
    const LawPass k = lawPass<damping, friction>(world, dt);
    const Pair* pairs = k.pairs;
    // the block's sums in locals (kept in registers: the force stores cannot alias them)
    LawSums s{0.0, 0.0, 0.0, 0.0, 0.0};
    LawSums owners{0.0, 0.0, 0.0, 0.0, 0.0};   // the halo pairs' (lawOne)
    // A pair open already (no slot: g_N = 0 stored, all its history 0 but c) is left as it
    // is, its history not even read: about half the pairs of a heap stay open, and reading
    // or rewriting their records every step would only cost traffic.
    const auto one = [&](const Gap& c)
    { lawOne<damping, friction, sum, halos>(world, c, k, s, owners); };
    std::size_t j = 0;
#if defined(__SSE2__) && !defined(DDA_EXPLICIT_SCALAR)
#ifdef DDA_LAW_AVX2
    if (simd_ == LawSimd::avx2)
    {
        lawPairsAvx2<damping, friction, sum, halos>(world, dt, blk, slot, m);
        return;
    }
#endif
    // Two slots at a time when both are the common case (Gap::common) and, in a scene with
    // halo discs, of discs this process owns. Any other slot goes alone through the scalar
    // law, in order.
    const auto own = [&](const Gap& c) { return !(halos && halo_[pairs[c.q()].i]); };
    const LawLanes lanes(k);
    while (j + 1 < m)
    {
        if ((slot[j].tag & slot[j + 1].tag & 1) && own(slot[j]) && own(slot[j + 1]))
        {
            contactLawTwo<damping, friction, sum>(slot[j], slot[j + 1], k, lanes, s);
            j += 2;
        }
        else one(slot[j++]);
    }
#endif
    for (; j < m; ++j) one(slot[j]);
    lawBlockSums<halos>(blk, s, owners);
}
// gap of a pair at x_{n+1} (the integrator's arrays) and at x_n (world.discs, not yet
// committed), for the damping work of contacts that open or close (NarrowPhase.hpp)
double ExplicitIntegrator::gapAtEnd(const World& world, int i, int k, bool wall) const
{
    const Body* b = bodies_.data();
    if (wall) return discWallGeometry(b[i].x, b[i].y, b[i].r, world.walls[k]).gN;
    return discDiscGeometry(world.imageDx(b[k].x - b[i].x), b[k].y - b[i].y, b[i].r, b[k].r).gN;
}

double ExplicitIntegrator::gapAtStart(const World& world, int i, int k, bool wall) const
{
    const Body* b = bodies_.data();
    // x_n: in start_ when the step started from the arrays, else in the records
    const std::vector<Disc>& d = world.discs.records();
    const Point a = fromBodies_ ? Point{start_[i].x, start_[i].y} : Point{d[i].x, d[i].y};
    if (wall) return discWallGeometry(a.x, a.y, b[i].r, world.walls[k]).gN;
    const Point c = fromBodies_ ? Point{start_[k].x, start_[k].y} : Point{d[k].x, d[k].y};
    return discDiscGeometry(world.imageDx(c.x - a.x), c.y - a.y, b[i].r, b[k].r).gN;
}

// A contact that opened in this step gives its spring energy to friction dissipation (the
// Coulomb cap takes g_T to 0 with f_N as the pair separates); its history is cleared.
template<bool damping>
inline void ExplicitIntegrator::pairOpened(const World& world, const Pair& p, History& h,
                                           const LawPass& k, LawSums& s) const
{
    s.friction += 0.5*k.kt*h.gT*h.gT;
    // the damping force's work over the step in which the contact opened, as for a contact
    // (f_D,n+1 = 0 since open): -(f_D,n + 0)/2 (g_N,n+1 - g_N,n), with the gap it has at
    // x_{n+1} (> 0). Leaving it out made the damping budget first order in dt (a part-step
    // at every opening); rare, so not in 6a.
    if constexpr (damping)
    {
        const double fD = h.fN + k.kn*h.gN;   // its damping part, as the law formed it
        s.damping -= 0.5*fD*(gapAtEnd(world, p.i, p.other(), p.wall()) - h.gN);
    }
    h.gT = h.gN = h.fN = 0.0;
}

// The law of a touching pair p whose geometry 6a wrote into its slot c: the forces F_{n+1}
// on both discs, the budget terms and the history in place.
template<bool damping, bool friction, ExplicitIntegrator::ForceSum sum>
inline char ExplicitIntegrator::contactLaw(const World& world, const Pair& p, History& h,
                                           const Gap& c, std::size_t q, const LawPass& k,
                                           LawSums& s) const
{
    const Body* b = k.b;
    const int i = p.i, o = p.other();
    const bool wall = p.wall();
    const double gN = c.gN, nx = c.nx, ny = c.ny;
    // lever arms: a disc pair's r + g_N/2 (discDiscGeometry's operations), a wall pair's
    // from its slot
    const double li = wall ? c.li : b[i].r + 0.5*gN, lk = wall ? c.lk : b[o].r + 0.5*gN;
    const double gTold = h.gT, fDold = h.fN + k.kn*h.gN;   // (0 for a new contact)
    // a contact that closed in this step: its damping work from the gap at x_n (> 0) on, as
    // for one that opens (F_n = 0 then): -(0 + f_D,n+1)/2 (g_N,n+1 - g_N,n) with the real
    // g_N,n, not 0 (gapAtStart: x_n is still at hand). Rare, hence the branch.
    const double gNold = damping && h.gN == 0.0 ? gapAtStart(world, i, o, wall) : h.gN;

    // relative velocity of the contact points at v_{n+1/2} (fixed discs: 0)
    const double tx = -ny, ty = nx;
    double dvx, dvy, spin;
    if (wall) { dvx = -b[i].vx; dvy = -b[i].vy; spin = li*b[i].w; }
    else { dvx = b[o].vx - b[i].vx; dvy = b[o].vy - b[i].vy; spin = li*b[i].w + lk*b[o].w; }
    const double vn = dvx*nx + dvy*ny;
    const double vt = dvx*tx + dvy*ty - spin;

    // the law (PenaltyCoulombContact.hpp)
    const ContactLawResult r = penaltyCoulomb(k.law, k.active, gN, gTold, vt*k.dt, vn, h.c);

    // work-consistent budget terms, as in ContactPass.cpp
    if constexpr (friction)
        s.friction += 0.5*(k.kt*gTold + r.fT)*vt*k.dt - 0.5*k.kt*(r.gT*r.gT - gTold*gTold);
    const double fD = r.fN + k.kn*gN;
    if constexpr (damping) s.damping -= 0.5*(fDold + fD)*(gN - gNold);  // f_D,n = 0 if new

    // F_{n+1}: on i -fN n + fT t, torque l_i fT; on k the opposite, torque l_k fT (on
    // several threads into the pair's slot, summed per disc at stage 7)
    const double fx = -r.fN*nx - r.fT*ny;
    const double fy = -r.fN*ny + r.fT*nx;
    addPairForce<sum>(k, q, i, o, wall, fx, fy, li*r.fT, lk*r.fT);

    // history in place: with the geometry, the record of world.contacts (fillContacts)
    h.gT = r.gT; h.gN = gN; h.fN = r.fN;

    s.elasticN += 0.5*k.kn*gN*gN;
    s.elasticT += 0.5*k.kt*r.gT*r.gT;
    // largest -g_N / min(d_i, d_k)
    addOverlap(gN, 2.0*(wall ? b[i].r : std::min(b[i].r, b[o].r)), s);
    return r.slipping ? char(touchingFlag | slippingFlag) : touchingFlag;
}

template<ExplicitIntegrator::ForceSum sum>
inline void ExplicitIntegrator::addPairForce(const LawPass& k, std::size_t q, int i, int o,
                                             bool wall, double fx, double fy, double ti,
                                             double tk)
{
    // (the same operations on every path: a disc's sum gets the same bits)
    const char own = sum == ForceSum::owned ? k.own[q]
                   : sum == ForceSum::direct ? char(ownI | ownK) : needsSlot;
    if (own & ownI)
    {
        Load& fi = k.fc[i];
        fi.x += fx;
        fi.y += fy;
        fi.t += ti;
    }
    if (!wall && (own & ownK))
    {
        Load& fk = k.fc[o];
        fk.x -= fx;
        fk.y -= fy;
        fk.t += tk;
    }
    if (own & needsSlot)
    {
        PairForce& f = k.f[q];
        f.x = fx;
        f.y = fy;
        f.ti = ti;
        f.tk = tk;
    }
}

#if defined(__SSE2__) && !defined(DDA_EXPLICIT_SCALAR)
// contactLaw and penaltyCoulomb for two pairs at once: each lane does exactly the scalar
// IEEE operations, in the scalar association (a*b*c is (a*b)*c, -a*b is (-a)*b), so every
// result has the scalar bits; the sums, forces and history are then written lane 0 first,
// as the scalar loop writes pair after pair. std::max(f, 0.0) is maxpd(0, f) (f unless
// 0 > f), std::min(r_i, r_k) minpd(r_k, r_i), copysign and the slip select are masks.
template<bool damping, bool friction, ExplicitIntegrator::ForceSum sum>
// (inlined into the loop of lawPairs, which GCC does not do by itself: the block's sums
// then stay in registers, 13 instructions fewer per disc-step at 20,100 discs)
[[gnu::always_inline]] inline void
ExplicitIntegrator::contactLawTwo(const Gap& c0, const Gap& c1, const LawPass& k,
                                  const LawLanes& c, LawSums& s)
{
    const std::size_t q0 = c0.q(), q1 = c1.q();
    const Pair &p0 = pairs_[q0], &p1 = pairs_[q1];
    History &h0 = history_[q0], &h1 = history_[q1];
    const Body* b = k.b;
    const Body &i0 = b[p0.i], &i1 = b[p1.i], &k0 = b[p0.k], &k1 = b[p1.k];
    const __m128d gN = lanes2(c0.gN, c1.gN), nx = lanes2(c0.nx, c1.nx);
    const __m128d ny = lanes2(c0.ny, c1.ny);
    const __m128d ri = lanes2(i0.r, i1.r), rk = lanes2(k0.r, k1.r);
    const __m128d halfGN = _mm_mul_pd(c.half, gN);
    const __m128d li = _mm_add_pd(ri, halfGN), lk = _mm_add_pd(rk, halfGN);
    const __m128d zero = _mm_setzero_pd(), sign = c.sign;
    const __m128d kn = c.kn, kt = c.kt;

    // relative velocity of the contact points at v_{n+1/2}
    const __m128d tx = _mm_xor_pd(ny, sign), ty = nx;
    const __m128d dvx = _mm_sub_pd(lanes2(k0.vx, k1.vx), lanes2(i0.vx, i1.vx));
    const __m128d dvy = _mm_sub_pd(lanes2(k0.vy, k1.vy), lanes2(i0.vy, i1.vy));
    const __m128d spin = _mm_add_pd(_mm_mul_pd(li, lanes2(i0.w, i1.w)),
                                    _mm_mul_pd(lk, lanes2(k0.w, k1.w)));
    const __m128d vn = _mm_add_pd(_mm_mul_pd(dvx, nx), _mm_mul_pd(dvy, ny));
    const __m128d vt = _mm_sub_pd(_mm_add_pd(_mm_mul_pd(dvx, tx), _mm_mul_pd(dvy, ty)), spin);

    // the law (penaltyCoulomb)
    __m128d fN = _mm_mul_pd(_mm_xor_pd(kn, sign), gN);
    if constexpr (damping) fN = _mm_sub_pd(fN, _mm_mul_pd(lanes2(h0.c, h1.c), vn));
    const __m128d gTold = lanes2(h0.gT, h1.gT);
    __m128d gT = zero, fT = zero;
    int slipping = 0;
    if constexpr (friction)
    {
        const __m128d trial = _mm_add_pd(gTold, _mm_mul_pd(vt, c.dt));
        const __m128d cap = _mm_mul_pd(c.mu, _mm_max_pd(zero, fN));
        const __m128d slip = _mm_cmpgt_pd(_mm_mul_pd(kt, _mm_andnot_pd(sign, trial)), cap);
        const __m128d onCone = _mm_or_pd(_mm_andnot_pd(sign, _mm_div_pd(cap, kt)),
                                         _mm_and_pd(sign, trial));
        gT = _mm_or_pd(_mm_and_pd(slip, onCone), _mm_andnot_pd(slip, trial));
        fT = _mm_mul_pd(kt, gT);
        slipping = _mm_movemask_pd(slip);

        // work-consistent friction term
        const __m128d work = _mm_mul_pd(_mm_mul_pd(_mm_mul_pd(c.half, _mm_add_pd(
                                 _mm_mul_pd(kt, gTold), fT)), vt), c.dt);
        const __m128d spring = _mm_mul_pd(c.halfKt, _mm_sub_pd(
                                 _mm_mul_pd(gT, gT), _mm_mul_pd(gTold, gTold)));
        const __m128d term = _mm_sub_pd(work, spring);
        s.friction += lane0(term);
        s.friction += lane1(term);
    }
    if constexpr (damping)
    {
        const __m128d gNold = lanes2(h0.gN, h1.gN);
        const __m128d fDold = _mm_add_pd(lanes2(h0.fN, h1.fN), _mm_mul_pd(kn, gNold));
        const __m128d fD = _mm_add_pd(fN, _mm_mul_pd(kn, gN));
        const __m128d term = _mm_mul_pd(_mm_mul_pd(c.half, _mm_add_pd(fDold, fD)),
                                        _mm_sub_pd(gN, gNold));
        s.damping -= lane0(term);
        s.damping -= lane1(term);
    }

    // F_{n+1}: on i -fN n + fT t, torque l_i fT; on k the opposite, torque l_k fT
    const __m128d minusFN = _mm_xor_pd(fN, sign);
    const __m128d fx = _mm_sub_pd(_mm_mul_pd(minusFN, nx), _mm_mul_pd(fT, ny));
    const __m128d fy = _mm_add_pd(_mm_mul_pd(minusFN, ny), _mm_mul_pd(fT, nx));
    const __m128d ti = _mm_mul_pd(li, fT), tk = _mm_mul_pd(lk, fT);
    addPairForce<sum>(k, q0, p0.i, p0.k, false, lane0(fx), lane0(fy), lane0(ti), lane0(tk));
    addPairForce<sum>(k, q1, p1.i, p1.k, false, lane1(fx), lane1(fy), lane1(ti), lane1(tk));

    // history in place (g_T, g_N adjacent in a History: one store for both)
    _mm_storeu_pd(&h0.gT, _mm_unpacklo_pd(gT, gN));
    _mm_storeu_pd(&h1.gT, _mm_unpackhi_pd(gT, gN));
    _mm_storel_pd(&h0.fN, fN);
    _mm_storeh_pd(&h1.fN, fN);

    const __m128d eN = _mm_mul_pd(_mm_mul_pd(c.halfKn, gN), gN);
    s.elasticN += lane0(eN);
    s.elasticN += lane1(eN);
    const __m128d eT = _mm_mul_pd(_mm_mul_pd(c.halfKt, gT), gT);
    s.elasticT += lane0(eT);
    s.elasticT += lane1(eT);
    const __m128d dRef = _mm_mul_pd(c.two, _mm_min_pd(rk, ri));
    // (neither lane grows the overlap when neither does against the overlap so far: the
    // second lane's test is against a value at least as large)
    if (_mm_movemask_pd(_mm_cmpgt_pd(_mm_xor_pd(gN, sign),
                                     _mm_mul_pd(_mm_set1_pd(s.overlap), dRef))))
    {
        addOverlap(c0.gN, lane0(dRef), s);
        addOverlap(c1.gN, lane1(dRef), s);
    }
    touching_[q0] = char(touchingFlag | (slipping & 1 ? slippingFlag : 0));
    touching_[q1] = char(touchingFlag | (slipping & 2 ? slippingFlag : 0));
}
#ifdef DDA_LAW_AVX2

// the law's constants in four lanes, formed once per block
struct ExplicitIntegrator::LawLanes4
{
    __m256d kn, kt, dt, mu, half, halfKn, halfKt, two, sign;
};

// lawPairs with four common slots in a row through contactLawFour (else two through
// contactLawTwo, else one through the scalar law, in order): the whole loop compiled for
// AVX2 (the scalar law inlined into it too, in VEX encoding: the same IEEE operations)
template<bool damping, bool friction, ExplicitIntegrator::ForceSum sum, bool halos>
DDA_AVX2 void ExplicitIntegrator::lawPairsAvx2(const World& world, double dt, std::size_t blk,
                                               const Gap* slot, std::size_t m)
{
    const LawPass k = lawPass<damping, friction>(world, dt);
    char* touching = k.touching;
    const Pair* pairs = k.pairs;
    History* history = k.history;
    LawSums s{0.0, 0.0, 0.0, 0.0, 0.0};
    LawSums owners{0.0, 0.0, 0.0, 0.0, 0.0};   // the halo pairs' (lawOne)
    const auto one = [&](const Gap& c)
    { lawOne<damping, friction, sum, halos>(world, c, k, s, owners); };
    // (the common bits of slots in one test: whether a slot is common varies from slot to
    // slot, a branch per slot would be mispredicted)
    const auto own = [&](const Gap& c) { return !(halos && halo_[pairs[c.q()].i]); };
    const auto common = [&](const Gap& c) { return (c.tag & 1) && own(c); };
    const auto common4 = [&](const Gap* c)
    {
        return (c[0].tag & c[1].tag & c[2].tag & c[3].tag & 1)
            && own(c[0]) && own(c[1]) && own(c[2]) && own(c[3]);
    };
    const LawLanes lanes(k);
    LawLanes4 l;
    l.kn = _mm256_set1_pd(k.kn);
    l.kt = _mm256_set1_pd(k.kt);
    l.dt = _mm256_set1_pd(k.dt);
    l.mu = _mm256_set1_pd(k.law.mu);
    l.half = _mm256_set1_pd(0.5);
    l.halfKn = _mm256_set1_pd(0.5*k.kn);
    l.halfKt = _mm256_set1_pd(0.5*k.kt);
    l.two = _mm256_set1_pd(2.0);
    l.sign = _mm256_set1_pd(-0.0);
    std::size_t j = 0;
    while (j + 1 < m)
    {
        if (j + 3 < m && common4(slot + j))
        {
            contactLawFour<damping, friction, sum>(slot + j, k, l, pairs, history, touching, s);
            j += 4;
        }
        else if (common(slot[j]) && common(slot[j + 1]))
        {
            contactLawTwo<damping, friction, sum>(slot[j], slot[j + 1], k, lanes, s);
            j += 2;
        }
        else one(slot[j++]);
    }
    for (; j < m; ++j) one(slot[j]);
    lawBlockSums<halos>(blk, s, owners);
}

// contactLawTwo in four lanes (slots c[0] - c[3]): the same operations in the same
// association lane by lane, so the same bits as the scalar law. Each record's fields are
// read two at a time (halves) and sorted into lanes by unpacking; the four budget terms of
// a lane go into one register (a 4 x 4 transpose) added to the four sums at once, lane 0
// first: each sum gets the additions of the scalar loop in its order (a damping term is
// added negated: x - y is x + (-y) in IEEE arithmetic; a model that is off adds -0, which
// leaves every sum as it is).
template<bool damping, bool friction, ExplicitIntegrator::ForceSum sum>
DDA_AVX2 [[gnu::always_inline]] inline void
ExplicitIntegrator::contactLawFour(const Gap* c, const LawPass& k, const LawLanes4& l,
                                   const Pair* pairs, History* history, char* touching,
                                   LawSums& s)
{
    static_assert(offsetof(LawSums, damping) == offsetof(LawSums, friction) + 8
               && offsetof(LawSums, elasticN) == offsetof(LawSums, friction) + 16
               && offsetof(LawSums, elasticT) == offsetof(LawSums, friction) + 24,
                  "the four sums adjacent, in this order");
    static_assert(offsetof(History, gT) == offsetof(History, c) + 8
               && offsetof(History, fN) == offsetof(History, gN) + 8,
                  "History: c, g_T and g_N, f_N adjacent");
    static_assert(offsetof(Body, vy) == offsetof(Body, vx) + 8
               && offsetof(Body, r) == offsetof(Body, w) + 8, "Body: vx, vy and w, r adjacent");
    static_assert(offsetof(Gap, nx) == offsetof(Gap, gN) + 8, "Gap: g_N, n_x adjacent");
    static_assert(offsetof(Load, y) == offsetof(Load, x) + 8, "Load: x, y adjacent");
    std::size_t q[4];
    int ii[4], kk[4];
    const Body* bi[4];
    const Body* bk[4];
    History* h[4];
    for (int j = 0; j < 4; ++j)
    {
        q[j] = c[j].q();
        const Pair& p = pairs[q[j]];
        ii[j] = p.i;
        kk[j] = p.k;
        bi[j] = k.b + p.i;
        bk[j] = k.b + p.k;
        h[j] = history + q[j];
    }
    __m256d gN, nx, ny, unused, vxi, vyi, vxk, vyk, wi, ri, wk, rk;
    lanes(halves(&c[0].gN, &c[2].gN), halves(&c[1].gN, &c[3].gN), gN, nx);
    lanes(halves(&c[0].ny, &c[2].ny), halves(&c[1].ny, &c[3].ny), ny, unused);
    lanes(halves(&bi[0]->vx, &bi[2]->vx), halves(&bi[1]->vx, &bi[3]->vx), vxi, vyi);
    lanes(halves(&bk[0]->vx, &bk[2]->vx), halves(&bk[1]->vx, &bk[3]->vx), vxk, vyk);
    lanes(halves(&bi[0]->w, &bi[2]->w), halves(&bi[1]->w, &bi[3]->w), wi, ri);
    lanes(halves(&bk[0]->w, &bk[2]->w), halves(&bk[1]->w, &bk[3]->w), wk, rk);
    __m256d cd, gTold, gNold, fNold;
    lanes(halves(&h[0]->c, &h[2]->c), halves(&h[1]->c, &h[3]->c), cd, gTold);
    if constexpr (damping)
        lanes(halves(&h[0]->gN, &h[2]->gN), halves(&h[1]->gN, &h[3]->gN), gNold, fNold);
    const __m256d zero = _mm256_setzero_pd(), sign = l.sign;
    const __m256d kn = l.kn, kt = l.kt;
    const __m256d halfGN = _mm256_mul_pd(l.half, gN);
    const __m256d li = _mm256_add_pd(ri, halfGN), lk = _mm256_add_pd(rk, halfGN);

    // relative velocity of the contact points at v_{n+1/2}
    const __m256d tx = _mm256_xor_pd(ny, sign), ty = nx;
    const __m256d dvx = _mm256_sub_pd(vxk, vxi), dvy = _mm256_sub_pd(vyk, vyi);
    const __m256d spin = _mm256_add_pd(_mm256_mul_pd(li, wi), _mm256_mul_pd(lk, wk));
    const __m256d vn = _mm256_add_pd(_mm256_mul_pd(dvx, nx), _mm256_mul_pd(dvy, ny));
    const __m256d vt = _mm256_sub_pd(_mm256_add_pd(_mm256_mul_pd(dvx, tx),
                                                   _mm256_mul_pd(dvy, ty)), spin);

    // the law (penaltyCoulomb)
    __m256d fN = _mm256_mul_pd(_mm256_xor_pd(kn, sign), gN);
    if constexpr (damping) fN = _mm256_sub_pd(fN, _mm256_mul_pd(cd, vn));
    __m256d gT = zero, fT = zero, frictionTerm = sign, dampingTerm = sign;
    int slipping = 0;
    if constexpr (friction)
    {
        const __m256d trial = _mm256_add_pd(gTold, _mm256_mul_pd(vt, l.dt));
        const __m256d cap = _mm256_mul_pd(l.mu, _mm256_max_pd(zero, fN));
        const __m256d slip = _mm256_cmp_pd(_mm256_mul_pd(kt, _mm256_andnot_pd(sign, trial)),
                                           cap, _CMP_GT_OQ);
        const __m256d onCone = _mm256_or_pd(_mm256_andnot_pd(sign, _mm256_div_pd(cap, kt)),
                                            _mm256_and_pd(sign, trial));
        gT = _mm256_blendv_pd(trial, onCone, slip);
        fT = _mm256_mul_pd(kt, gT);
        slipping = _mm256_movemask_pd(slip);
        const __m256d work = _mm256_mul_pd(_mm256_mul_pd(_mm256_mul_pd(l.half, _mm256_add_pd(
                                 _mm256_mul_pd(kt, gTold), fT)), vt), l.dt);
        const __m256d spring = _mm256_mul_pd(l.halfKt, _mm256_sub_pd(
                                 _mm256_mul_pd(gT, gT), _mm256_mul_pd(gTold, gTold)));
        frictionTerm = _mm256_sub_pd(work, spring);
    }
    if constexpr (damping)
    {
        const __m256d fDold = _mm256_add_pd(fNold, _mm256_mul_pd(kn, gNold));
        const __m256d fD = _mm256_add_pd(fN, _mm256_mul_pd(kn, gN));
        dampingTerm = _mm256_xor_pd(sign, _mm256_mul_pd(
            _mm256_mul_pd(l.half, _mm256_add_pd(fDold, fD)), _mm256_sub_pd(gN, gNold)));
    }
    const __m256d eN = _mm256_mul_pd(_mm256_mul_pd(l.halfKn, gN), gN);
    const __m256d eT = _mm256_mul_pd(_mm256_mul_pd(l.halfKt, gT), gT);
    {
        const __m256d fd02 = _mm256_unpacklo_pd(frictionTerm, dampingTerm);
        const __m256d fd13 = _mm256_unpackhi_pd(frictionTerm, dampingTerm);
        const __m256d ee02 = _mm256_unpacklo_pd(eN, eT);
        const __m256d ee13 = _mm256_unpackhi_pd(eN, eT);
        __m256d sums = _mm256_loadu_pd(&s.friction);
        sums = _mm256_add_pd(sums, _mm256_permute2f128_pd(fd02, ee02, 0x20));
        sums = _mm256_add_pd(sums, _mm256_permute2f128_pd(fd13, ee13, 0x20));
        sums = _mm256_add_pd(sums, _mm256_permute2f128_pd(fd02, ee02, 0x31));
        sums = _mm256_add_pd(sums, _mm256_permute2f128_pd(fd13, ee13, 0x31));
        _mm256_storeu_pd(&s.friction, sums);
    }

    // F_{n+1}: on i -fN n + fT t, torque l_i fT; on k the opposite, torque l_k fT
    const __m256d minusFN = _mm256_xor_pd(fN, sign);
    const __m256d fx = _mm256_sub_pd(_mm256_mul_pd(minusFN, nx), _mm256_mul_pd(fT, ny));
    const __m256d fy = _mm256_add_pd(_mm256_mul_pd(minusFN, ny), _mm256_mul_pd(fT, nx));
    const __m256d ti = _mm256_mul_pd(li, fT), tk = _mm256_mul_pd(lk, fT);
    alignas(32) double tiL[4], tkL[4];
    _mm256_store_pd(tiL, ti);
    _mm256_store_pd(tkL, tk);
    const __m256d xy02 = _mm256_unpacklo_pd(fx, fy), xy13 = _mm256_unpackhi_pd(fx, fy);
    const __m128d xy[4] = {_mm256_castpd256_pd128(xy02), _mm256_castpd256_pd128(xy13),
                           _mm256_extractf128_pd(xy02, 1), _mm256_extractf128_pd(xy13, 1)};
    for (int j = 0; j < 4; ++j)
    {
        if constexpr (sum == ForceSum::direct)
        {
            // (x and y in one addition: each lane is the scalar addition)
            Load& fi = k.fc[ii[j]];
            _mm_storeu_pd(&fi.x, _mm_add_pd(_mm_loadu_pd(&fi.x), xy[j]));
            fi.t += tiL[j];
            Load& fk = k.fc[kk[j]];
            _mm_storeu_pd(&fk.x, _mm_sub_pd(_mm_loadu_pd(&fk.x), xy[j]));
            fk.t += tkL[j];
        }
        else
            addPairForce<sum>(k, q[j], ii[j], kk[j], false, _mm_cvtsd_f64(xy[j]),
                              _mm_cvtsd_f64(_mm_unpackhi_pd(xy[j], xy[j])), tiL[j], tkL[j]);
    }

    // history in place (g_T, g_N adjacent: one store for both)
    const __m256d tn02 = _mm256_unpacklo_pd(gT, gN), tn13 = _mm256_unpackhi_pd(gT, gN);
    _mm_storeu_pd(&h[0]->gT, _mm256_castpd256_pd128(tn02));
    _mm_storeu_pd(&h[1]->gT, _mm256_castpd256_pd128(tn13));
    _mm_storeu_pd(&h[2]->gT, _mm256_extractf128_pd(tn02, 1));
    _mm_storeu_pd(&h[3]->gT, _mm256_extractf128_pd(tn13, 1));
    const __m128d fN01 = _mm256_castpd256_pd128(fN), fN23 = _mm256_extractf128_pd(fN, 1);
    _mm_storel_pd(&h[0]->fN, fN01);
    _mm_storeh_pd(&h[1]->fN, fN01);
    _mm_storel_pd(&h[2]->fN, fN23);
    _mm_storeh_pd(&h[3]->fN, fN23);

    // largest overlap: lane by lane only when some lane may grow it (contactLawTwo)
    const __m256d dRef = _mm256_mul_pd(l.two, _mm256_min_pd(rk, ri));
    if (_mm256_movemask_pd(_mm256_cmp_pd(_mm256_xor_pd(gN, sign),
                                         _mm256_mul_pd(_mm256_set1_pd(s.overlap), dRef),
                                         _CMP_GT_OQ)))
    {
        alignas(32) double d[4];
        _mm256_store_pd(d, dRef);
        for (int j = 0; j < 4; ++j) addOverlap(c[j].gN, d[j], s);
    }
    // the four flags, byte j lane j's (touchingFlag, with slippingFlag when capped)
    static constexpr std::uint32_t flagsOf[16] =
    {
        0x01010101, 0x01010103, 0x01010301, 0x01010303, 0x01030101, 0x01030103, 0x01030301,
        0x01030303, 0x03010101, 0x03010103, 0x03010301, 0x03010303, 0x03030101, 0x03030103,
        0x03030301, 0x03030303
    };
    static_assert(touchingFlag == 1 && slippingFlag == 2, "flagsOf: 1 touching, 3 slipping");
    const std::uint32_t flags = flagsOf[slipping];
    for (int j = 0; j < 4; ++j) touching[q[j]] = char(flags >> (8*j));
}
#endif
#endif

// the loop of 7 (gatherKickPart, below)
template<bool weightOnly>
[[gnu::always_inline]] inline void ExplicitIntegrator::gatherKick(double dt, int t, int T)
{
    const double h = 0.5*dt;
    const std::size_t n = bodies_.size();
    const std::size_t nBlocks = blocksFor(n, discBlock);
    {
        Load* fc = contactForce_.data();
        const PairForce* pf = pairForce_.data();
        const char* touching = touching_.data();
        const std::uint32_t* start = gatherStart_.data();
        const std::uint32_t* gather = gather_.data();
        const bool summed = summedInPass_;
        const int* owner = ownedInPass_ ? owner_.data() : nullptr;
        bool ok = true;
        const auto share = shareOf(nBlocks, t, T);
        for (std::size_t blk = share.first; blk < share.second; ++blk)
        {
            double kinetic = 0.0, gravitational = 0.0;
            const std::size_t a1 = std::min(n, (blk + 1)*discBlock);
            for (std::size_t a = blk*discBlock; a < a1; ++a)
            {
                Load f;
                if (summed || (owner && owner[a] >= 0)) f = fc[a];
                else
                {
                    for (std::uint32_t e = start[a]; e < start[a + 1]; ++e)
                    {
                        const std::uint32_t q = gather[e] >> 1;
                        if (!touching[q]) continue;
                        const PairForce& p = pf[q];
                        if (gather[e] & 1u) { f.x -= p.x; f.y -= p.y; f.t += p.tk; }
                        else { f.x += p.x; f.y += p.y; f.t += p.ti; }
                    }
                    fc[a] = f;
                }
                ok &= kickDisc<weightOnly>(a, f, h, kinetic, gravitational);
            }
            energySums_[2*blk] = kinetic;
            energySums_[2*blk + 1] = gravitational;
        }
        gatherFinite_[t] = ok;
    }
}

#ifdef DDA_LAW_AVX2
// gatherKick compiled for AVX2 (the same operations in the same order, no FMA)
template<bool weightOnly>
DDA_AVX2 void ExplicitIntegrator::gatherKickAvx2(double dt, int t, int T)
{
    gatherKick<weightOnly>(dt, t, T);
}
#endif

// 7. each disc's contact forces F_{n+1}, summed from its pairs' slots in the order of its
//    gather list (the serial order), the second half kick, and the kinetic and gravitational
//    energy as World::updateEnergy sums them (fixed discs add exactly 0: zero mass, inertia
//    and weight in these arrays), per block of discs; false when the state is not finite
void ExplicitIntegrator::gatherKickPart(double dt, int t, int T)
{
#ifdef DDA_LAW_AVX2
    if (simd_ == LawSimd::avx2)
    {
        if (fromBodies_ && !anyExt_) gatherKickAvx2<true>(dt, t, T);
        else gatherKickAvx2<false>(dt, t, T);
        return;
    }
#endif
    if (fromBodies_ && !anyExt_) gatherKick<true>(dt, t, T);
    else gatherKick<false>(dt, t, T);
}

void ExplicitIntegrator::throwNonFinite(const World& world, double dt)
{
    continuing_ = false;
    std::ostringstream os;
    os << "dda::ExplicitIntegrator: non-finite state in the step from time " << world.time
       << " s with deltaT = " << dt << " s (step " << world.diagnostics.steps + 1
       << "); the state before the step is kept";
    throw Error(os.str());
}

// 8. commit, or throw with the world untouched (the pairs' history is then rebuilt from
//    world.contacts at the next step)
void ExplicitIntegrator::commitDiscsPart(World& world, int t, int T) const
{
    // (only a periodic scene's discs are written here; the others' state stays owed)
    if (!commitTo_) return;
    const std::size_t n = world.discs.size();
    const auto share = shareOf(n, t, T);
    for (std::size_t a = share.first; a < share.second; ++a)
    {
        if (fixed_[a]) continue;
        Disc& d = commitTo_[a];
        const Body& q = bodies_[a];
        d.x = q.x; d.y = q.y; d.theta = q.theta;
        d.vx = q.vx; d.vy = q.vy; d.omega = q.w;
    }
}

void ExplicitIntegrator::commit(World& world, double dt, const StepSums& sums)
{
    world.time += dt;
    world.energy.kinetic = sums.kinetic;
    world.energy.gravitational = sums.gravitational;
    world.energy.elasticNormal = sums.elasticN;
    world.energy.elasticTangential = sums.elasticT;
    world.energy.dissipatedFriction += sums.frictionDissipation;
    world.energy.dissipatedDamping += sums.dampingDissipation;
    world.energy.externalWork += sums.externalWork;
    world.diagnostics.largestOverlapRatio = sums.overlap;
    ++world.diagnostics.steps;
    // discs that crossed an end of the period re-enter at the other (their pairs are then
    // rebuilt at the next step: they moved by a period since the list was built)
    world.wrapIntoPeriod();

    // world.contacts: the touching pairs, written when read (fillContacts)
    world.contacts.contacts.defer(this);
    deferred_ = &world.contacts.contacts;
    bodiesAtEnd_ = true;
    // world.discs: the state in bodies_, written when read (fillDiscs)
    committedInStart_ = false;
    stateInBodies_ = !commitTo_;
    if (stateInBodies_)
    {
        world.discs.defer(this);
        deferredDiscs_ = &world.discs;
    }
    lastDiscsVersion_ = world.discs.version();

    continuing_ = true;
    lastWorld_ = &world;
    lastSteps_ = world.diagnostics.steps;
    lastContactsVersion_ = world.contacts.contacts.version();
}

} // namespace dda
