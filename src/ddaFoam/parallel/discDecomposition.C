/*---------------------------------------------------------------------------*\
  ddaFoam: the OpenFOAM adapter of the DDA library (src/dda)
\*---------------------------------------------------------------------------*/

#include "discDecomposition.H"
#include "Pstream.H"
#include "UIPstream.H"
#include "UOPstream.H"
#include "DynamicList.H"
#include "PstreamBuffers.H"
#include "ddaDictionaries.H"
#include "ddaFormat.H"

#include "dda/Error.hpp"
#include "dda/NarrowPhase.hpp"

#include <algorithm>
#include <cmath>
#include <ctime>
#include <limits>
#include <sstream>
#include <string>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * //

namespace
{

//- Doubles per disc of the halo exchange: x y theta vx vy omega Fx Fy T
constexpr int haloValues = 9;

//- Doubles per owned disc of the merge: id x y theta vx vy omega
constexpr int discValues = 7;

//- Doubles per contact of the merge (Contact.hpp, disc kinds)
constexpr int contactValues = 15;

//- Doubles per disc handed over at a split: x y theta vx vy omega d rho
//  fixed Fx Fy T (the World computes mass, inertia, volume from d, rho)
constexpr int handOverValues = 12;

//- Contacts a rank sends the master in one round of the gather before a
//  write (contactValues doubles each: 1.9 MiB a message, as much again in
//  the Pstream buffer that sends it): what a rank's message and the
//  master's received buffers hold at a time, whatever the scene's size
constexpr std::size_t contactChunk = 16384;

double cpuNow()
{
    return double(std::clock())/CLOCKS_PER_SEC;
}

void packContact(const dda::Contact& c, int i, int k, Foam::scalarList& buf, Foam::label& n)
{
    const double v[contactValues] =
    {
        double(i), double(k), c.wall ? 1.0 : 0.0, c.slipping ? 1.0 : 0.0,
        double(c.feature), c.gT, c.gN, c.nx, c.ny, c.li, c.lk, c.px, c.py,
        c.fN, c.fT
    };
    for (int j = 0; j < contactValues; ++j) buf[n++] = v[j];
}

//- An owned disc's state for the merge and the last good state's gather
void packState(const dda::Disc& d, Foam::label id, Foam::scalarList& buf, Foam::label& n)
{
    const double v[discValues] = {double(id), d.x, d.y, d.theta, d.vx, d.vy, d.omega};
    for (int j = 0; j < discValues; ++j) buf[n++] = v[j];
}

//- The state packState sent, into the scene's disc of that id
void unpackState(const Foam::scalar* v, dda::World& scene)
{
    dda::Disc& d = scene.discs[std::size_t(v[0])];
    d.x = v[1]; d.y = v[2]; d.theta = v[3];
    d.vx = v[4]; d.vy = v[5]; d.omega = v[6];
}

//- The number of contacts of a strip's World whose first disc it owns
std::size_t countOwnedContacts(const dda::World& w)
{
    std::size_t n = 0;
    for (const dda::Contact& c : w.contacts.contacts) n += w.discs[c.i].halo ? 0 : 1;
    return n;
}

//- The contacts of a strip's World whose first disc it owns, their discs
//  numbered as in the scene (ids: a disc's id in the scene by its index),
//  appended to mine
void appendContactsOfOwned
(
    const dda::World& w,
    const std::vector<int>& ids,
    std::vector<dda::Contact>& mine
)
{
    for (const dda::Contact& c : w.contacts.contacts)
    {
        if (w.discs[c.i].halo) continue;
        dda::Contact g = c;
        g.i = ids[c.i];
        g.k = c.wall ? c.k : ids[c.k];
        mine.push_back(g);
    }
}

//- The next at most contactChunk contacts appendContactsOfOwned gives, from
//  index from of the World's list on, packed straight into buf (the message
//  of one round of the gather: no copy of the rank's contacts besides);
//  returns the index where the next round starts
std::size_t packContactsOfOwned
(
    const dda::World& w,
    const std::vector<int>& ids,
    const std::size_t from,
    Foam::scalarList& buf
)
{
    const std::vector<dda::Contact>& all = w.contacts.contacts;
    std::size_t to = from, m = 0;
    for (; to < all.size() && m < contactChunk; ++to) m += w.discs[all[to].i].halo ? 0 : 1;
    buf.setSize(contactValues*Foam::label(m));
    Foam::label n = 0;
    for (std::size_t j = from; j < to; ++j)
    {
        const dda::Contact& c = all[j];
        if (w.discs[c.i].halo) continue;
        packContact(c, ids[c.i], c.wall ? c.k : ids[c.k], buf, n);
    }
    return to;
}

dda::Contact unpackContact(const Foam::scalar* v)
{
    dda::Contact c;
    c.i = int(v[0]);
    c.k = int(v[1]);
    c.wall = v[2] != 0;
    c.kind = c.wall ? dda::ContactKind::discWall : dda::ContactKind::discDisc;
    c.slipping = v[3] != 0;
    c.feature = std::uint32_t(v[4]);
    c.gT = v[5]; c.gN = v[6]; c.nx = v[7]; c.ny = v[8];
    c.li = v[9]; c.lk = v[10]; c.px = v[11]; c.py = v[12];
    c.fN = v[13]; c.fT = v[14];
    return c;
}

} // End anonymous namespace


// * * * * * * * * * * * * * Static Member Functions * * * * * * * * * * * //

const Foam::Enum<Foam::ddaFoam::discDecomposition::mode>&
Foam::ddaFoam::discDecomposition::modeNames()
{
    static const Enum<mode> names
    ({
        {mode::replicated, "replicated"},
        {mode::shared, "shared"},
    });
    return names;
}


Foam::ddaFoam::discDecomposition::mode
Foam::ddaFoam::discDecomposition::read
(
    const dictionary& ddaProperties,
    const dictionary& couplingDict
)
{
    const word name = couplingDict.getOrDefault<word>
    (
        "discDecomposition", modeNames()[mode::replicated]
    );
    if (!modeNames().found(name))
    {
        FatalIOErrorInFunction(couplingDict)
            << "Entry 'discDecomposition' in " << couplingDict.name()
            << ": unknown value " << name << "; expected one of "
            << modeNames() << exit(FatalIOError);
    }
    const mode m = modeNames()[name];
    if (m != mode::shared) return m;
    const word integrator = ddaProperties.getOrDefault<word>("integrator", "");
    if (integrator != "explicit")
    {
        FatalIOErrorInFunction(couplingDict)
            << "Entry 'discDecomposition shared' in " << couplingDict.name()
            << " needs 'integrator explicit', not '" << integrator
            << "' (the implicit step solves every contact of the scene at"
            << " once); use 'discDecomposition replicated'"
            << exit(FatalIOError);
    }
    if (ddaProperties.found("polygons"))
    {
        FatalIOErrorInFunction(couplingDict)
            << "Entry 'discDecomposition shared' in " << couplingDict.name()
            << ": a scene with 'polygons' cannot be shared (only discs);"
            << " use 'discDecomposition replicated'" << exit(FatalIOError);
    }
    readMaxImbalance(couplingDict);
    readHaloReach(couplingDict);
    return m;
}


Foam::scalar Foam::ddaFoam::discDecomposition::readHaloReach
(
    const dictionary& couplingDict
)
{
    return getNonNegativeOrDefault
    (
        couplingDict, "haloReach", 1.0,
        "how much further than d_max/2 a disc near a strip edge may move"
        " before a new split, in d_max [-]"
    );
}


Foam::scalar Foam::ddaFoam::discDecomposition::readMaxImbalance
(
    const dictionary& couplingDict
)
{
    return getPositiveOrDefault
    (
        couplingDict, "maxImbalance", 0.1,
        "largest departure of a strip's disc count from N/P, a fraction [-]"
    );
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * //

Foam::ddaFoam::discDecomposition::discDecomposition
(
    const bodyScene& scene,
    const dictionary& couplingDict
)
:
    model_(integratorModel::New(scene.dict())),
    nProcs_(Pstream::nProcs()),
    myProc_(Pstream::myProcNo()),
    width_(0),
    allowed_(0),
    maxImbalance_(readMaxImbalance(couplingDict)),
    exposures_(0),
    exposureHeld_(0),
    rules_(0),
    maxRuleSent_(0),
    cpuExposure_(0), cpuExposureJoin_(0), cpuRule_(0), cpuRuleJoin_(0),
    work0_(0), friction0_(0), damping0_(0),
    keepGood_(false),
    ownTime_(0),
    viewing_(false),
    fresh_(false),
    splits_(0), handedOver_(0), rebalances_(0), maxHeld_(0), maxOwned_(0),
    splitsDueOnSeveral_(0),
    cpuStep_(0), cpuExchange_(0), cpuWait_(0), cpuSplit_(0), cpuMerge_(0),
    cpuGuard_(0),
    cpuHandOver_(0),
    cpuNewWorld_(0),
    cpuWorldBuild_(0),
    inBed_(nullptr),
    wholeScene_(true)
{
    const dda::World& w = scene.world();
    const double dMax = w.largestDiameter;
    const double reach = readHaloReach(couplingDict)*dMax;
    width_ = (1 + w.settings.broadPhaseMargin)*dMax + dMax + 2*reach;
    allowed_ = 0.5*dMax + reach;
    {
        std::vector<double> xs;
        xs.reserve(w.discs.size());
        for (const dda::Disc& d : w.discs) xs.push_back(d.x);
        setEdges(std::move(xs));
    }
    Info<< "ddaPisoFoam: discDecomposition shared: " << nProcs_
        << " strips along x, edges (";
    for (std::size_t e = 0; e < edges_.size(); ++e)
    {
        Info<< (e ? " " : "") << edges_[e];
    }
    Info<< "), halo width " << width_ << " m ("
        << width_/max(dMax, VSMALL) << " d_max), new edges above "
        << 100*maxImbalance_ << " % imbalance" << endl;
}


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

int Foam::ddaFoam::discDecomposition::ownerOf(double x) const
{
    return int(std::upper_bound(edges_.begin(), edges_.end(), x) - edges_.begin());
}


double Foam::ddaFoam::discDecomposition::gapTo
(
    const dda::World& scene,
    double x,
    int p
) const
{
    const double inf = std::numeric_limits<double>::infinity();
    double lo = p > 0 ? edges_[p - 1] : -inf;
    double hi = p < nProcs_ - 1 ? edges_[p] : inf;
    auto gap = [&](double y) { return y < lo ? lo - y : (y >= hi ? y - hi : 0.0); };
    if (!scene.settings.period) return gap(x);
    // the strips tile the period: the outer ones end at its ends
    const double x0 = scene.settings.period->origin, L = scene.settings.period->length;
    if (p == 0) lo = x0;
    if (p == nProcs_ - 1) hi = x0 + L;
    return std::min(gap(x), std::min(gap(x - L), gap(x + L)));
}


double Foam::ddaFoam::discDecomposition::edgeDistance
(
    const dda::World& scene,
    double x
) const
{
    double best = std::numeric_limits<double>::infinity();
    for (const double e : edges_)
    {
        best = std::min(best, std::abs(scene.imageDx(x - e)));
    }
    if (scene.settings.period && nProcs_ > 1)
    {
        // the strips tile the period: its ends are the last strip's edge
        best = std::min
        (
            best, std::abs(scene.imageDx(x - scene.settings.period->origin))
        );
    }
    return best;
}


void Foam::ddaFoam::discDecomposition::setEdges(std::vector<double> xs)
{
    // edges at equal disc counts of the centres
    std::sort(xs.begin(), xs.end());
    const std::size_t n = xs.size();
    edges_.clear();
    for (label p = 1; p < nProcs_; ++p)
    {
        const std::size_t k = std::min(n - 1, std::size_t(p)*n/std::size_t(nProcs_));
        const double edge = (k == 0) ? xs[0] : 0.5*(xs[k - 1] + xs[k]);
        edges_.push_back(edge);
    }
}


bool Foam::ddaFoam::discDecomposition::imbalanced() const
{
    // each rank counts its owned discs per strip, the counts summed (exact
    // in any order): the decision of a count over the whole scene
    List<label> count(nProcs_, 0);
    for (const dda::Disc& d : world_->discs)
    {
        if (!d.halo) ++count[ownerOf(d.x)];
    }
    Pstream::listCombineGather(count, plusEqOp<label>());
    Pstream::listCombineScatter(count);
    const double share = double(owner_.size())/nProcs_;
    for (const label c : count)
    {
        if (std::abs(c - share) > maxImbalance_*share) return true;
    }
    return false;
}


std::vector<double> Foam::ddaFoam::discDecomposition::gatherCentres() const
{
    // one double per disc from its owner, in the owner's increasing global
    // ids: every rank knows every rank's list from owner_
    List<scalarList> all(nProcs_);
    {
        DynamicList<scalar> mine;
        for (const dda::Disc& d : world_->discs)
        {
            if (!d.halo) mine.append(d.x);
        }
        all[myProc_].transfer(mine);
    }
    Pstream::gatherList(all);
    Pstream::scatterList(all);
    std::vector<label> next(nProcs_, 0);
    std::vector<double> xs(owner_.size());
    for (std::size_t i = 0; i < xs.size(); ++i)
    {
        const int p = owner_[i];
        xs[i] = all[p][next[p]++];
    }
    return xs;
}


void Foam::ddaFoam::discDecomposition::resplit(const dda::World& scene)
{
    const double c0 = cpuNow();
    // every rank decides from the same centres: the same edges everywhere
    const std::vector<double> xs = gatherCentres();
    if (imbalanced())
    {
        setEdges(xs);
        ++rebalances_;
    }
    const std::vector<dda::Contact> contacts = handOverContacts(scene, xs);
    const double c1 = cpuNow();
    const std::vector<int> before(owner_), beforeLocal(local_);
    const std::vector<int> beforeIndex(localIndex_);
    assign(scene, xs);
    std::vector<dda::Disc> discs =
        handOverDiscs(scene, xs, before, beforeLocal, beforeIndex);
    build(scene, std::move(discs), contacts);
    cpuHandOver_ += c1 - c0;
    cpuNewWorld_ += cpuNow() - c1;
}


bool Foam::ddaFoam::discDecomposition::heldBy
(
    const dda::World& scene,
    double x,
    int p
) const
{
    return ownerOf(x) == p || gapTo(scene, x, p) <= width_;
}


void Foam::ddaFoam::discDecomposition::assign
(
    const dda::World& scene,
    const std::vector<double>& xs
)
{
    const std::size_t n = xs.size();
    // the discs this rank now owns that another rank owned at the split
    // before: handed over here with their contacts
    const std::vector<int> before(owner_);
    owner_.assign(n, 0);
    localIndex_.assign(n, -1);
    local_.clear();
    sendTo_.assign(nProcs_, std::vector<int>());
    recvFrom_.assign(nProcs_, std::vector<int>());
    for (std::size_t i = 0; i < n; ++i)
    {
        owner_[i] = ownerOf(xs[i]);
        if (before.size() == n && owner_[i] == myProc_ && before[i] != myProc_)
        {
            ++handedOver_;
        }
    }
    for (std::size_t i = 0; i < n; ++i)
    {
        const bool fixed = fixed_[i] != 0;
        const int o = owner_[i];
        if (heldBy(scene, xs[i], myProc_))
        {
            localIndex_[i] = int(local_.size());
            local_.push_back(int(i));
            if (o != myProc_ && !fixed) recvFrom_[o].push_back(int(i));
        }
        if (o != myProc_ || fixed) continue;
        for (int p = 0; p < nProcs_; ++p)
        {
            if (p != myProc_ && gapTo(scene, xs[i], p) <= width_)
            {
                sendTo_[p].push_back(int(i));
            }
        }
    }

    sent_.assign(local_.size(), 0);
    for (const std::vector<int>& list : sendTo_)
    {
        for (const int i : list) sent_[localIndex_[i]] = 1;
    }
}


std::vector<dda::Disc> Foam::ddaFoam::discDecomposition::handOverDiscs
(
    const dda::World& scene,
    const std::vector<double>& xs,
    const std::vector<int>& before,
    const std::vector<int>& beforeLocal,
    const std::vector<int>& beforeIndex
) const
{
    // the discs this rank holds now that another rank owned: from their
    // owners at the split before, each owner's list in increasing global id
    // (both sides derive it from the owners and the new lists); the discs
    // this rank owned from its own World, in which they are current
    const dda::World& old = *world_;
    PstreamBuffers buffers(Pstream::commsTypes::nonBlocking);
    {
        std::vector<DynamicList<scalar>> out(nProcs_);
        for (std::size_t a = 0; a < old.discs.size(); ++a)
        {
            const dda::Disc& d = old.discs[a];
            if (d.halo) continue;
            const double x = xs[std::size_t(beforeLocal[a])];
            for (int p = 0; p < nProcs_; ++p)
            {
                if (p == myProc_ || !heldBy(scene, x, p)) continue;
                const scalar v[handOverValues] =
                {
                    d.x, d.y, d.theta, d.vx, d.vy, d.omega, d.d, d.rho,
                    d.fixed ? 1.0 : 0.0, d.extFx, d.extFy, d.extTorque
                };
                for (const scalar x : v) out[p].append(x);
            }
        }
        for (int p = 0; p < nProcs_; ++p)
        {
            if (p == myProc_) continue;
            UOPstream os(p, buffers);
            os << scalarList(std::move(out[p]));
        }
    }
    buffers.finishedSends();
    List<scalarList> in(nProcs_);
    for (int p = 0; p < nProcs_; ++p)
    {
        if (p == myProc_) continue;
        UIPstream is(p, buffers);
        is >> in[p];
    }
    std::vector<label> next(nProcs_, 0);
    std::vector<dda::Disc> discs;
    discs.reserve(local_.size());
    for (const int i : local_)
    {
        const int q = before[i];
        if (q == myProc_)
        {
            discs.push_back(old.discs[beforeIndex[i]]);
        }
        else
        {
            const scalar* v = in[q].cdata() + next[q];
            next[q] += handOverValues;
            dda::Disc d;
            d.x = v[0]; d.y = v[1]; d.theta = v[2];
            d.vx = v[3]; d.vy = v[4]; d.omega = v[5];
            d.d = v[6]; d.rho = v[7]; d.fixed = v[8] != 0;
            d.extFx = v[9]; d.extFy = v[10]; d.extTorque = v[11];
            discs.push_back(d);
        }
        discs.back().halo = owner_[i] != myProc_;
    }
    return discs;
}


void Foam::ddaFoam::discDecomposition::split
(
    const dda::World& scene,
    const std::vector<dda::Contact>& contacts
)
{
    std::vector<double> xs;
    xs.reserve(scene.discs.size());
    fixed_.assign(scene.discs.size(), 0);
    for (std::size_t i = 0; i < scene.discs.size(); ++i)
    {
        xs.push_back(scene.discs[i].x);
        fixed_[i] = scene.discs[i].fixed ? 1 : 0;
    }
    assign(scene, xs);
    std::vector<dda::Disc> discs;
    discs.reserve(local_.size());
    for (const int i : local_)
    {
        discs.push_back(scene.discs[i]);
        discs.back().halo = owner_[i] != myProc_;
    }
    build(scene, std::move(discs), contacts);
}


void Foam::ddaFoam::discDecomposition::build
(
    const dda::World& scene,
    std::vector<dda::Disc> discs,
    const std::vector<dda::Contact>& contacts
)
{
    label owned = 0;
    for (const dda::Disc& d : discs) owned += d.halo ? 0 : 1;
    const std::size_t nHeld = discs.size();
    world_.reset();
    try
    {
        const double c0 = cpuNow();
        world_.reset
        (
            new dda::World(scene.settings, std::move(discs), scene.walls)
        );
        cpuWorldBuild_ += cpuNow() - c0;
    }
    catch (const dda::Error& e)
    {
        FatalErrorInFunction
            << "discDecomposition: the discs of rank " << myProc_ << ": "
            << e.what() << exit(FatalError);
    }
    // the contacts between discs held here, renumbered: the map is
    // increasing, so the list stays in key order
    dda::World& w = *world_;
    for (const dda::Contact& c : contacts)
    {
        const int i = localIndex_[c.i];
        const int k = c.wall ? c.k : localIndex_[c.k];
        if (i < 0 || k < 0) continue;
        dda::Contact local = c;
        local.i = i;
        local.k = k;
        w.contacts.contacts.push_back(local);
    }
    w.contactsCurrent = true;
    w.time = scene.time;
    w.diagnostics.steps = scene.diagnostics.steps;
    work0_ = w.energy.externalWork;
    friction0_ = w.energy.dissipatedFriction;
    damping0_ = w.energy.dissipatedDamping;
    x0_.resize(nHeld);
    y0_.resize(nHeld);
    reach_.resize(nHeld);
    for (std::size_t a = 0; a < nHeld; ++a)
    {
        x0_[a] = w.discs[a].x;
        y0_[a] = w.discs[a].y;
        reach_[a] = w.discs[a].halo ? 0.0
          : allowed_ + std::max(0.0, edgeDistance(w, x0_[a]) - width_);
    }
    // a new World: a new integrator, with no cache of an earlier one
    integrator_ = model_->newIntegrator();
    fresh_ = true;
    ++splits_;
    maxHeld_ = max(maxHeld_, label(local_.size()));
    maxOwned_ = max(maxOwned_, owned);
    if (splits_ == 1)
    {
        Pout<< "discDecomposition: rank " << myProc_ << " holds "
            << local_.size() << " of " << owner_.size() << " discs: " << owned
            << " owned + " << label(local_.size()) - owned << " halo" << endl;
    }
}


void Foam::ddaFoam::discDecomposition::sumContactLoads()
{
    const dda::World& w = *world_;
    std::fill(fx_.begin(), fx_.end(), 0.0);
    std::fill(fy_.begin(), fy_.end(), 0.0);
    std::fill(ft_.begin(), ft_.end(), 0.0);
    for (const dda::Contact& c : w.contacts.contacts)
    {
        const bool k = !c.wall && sent_[c.k];
        if (!sent_[c.i] && !k) continue;
        const double cx = -c.fN*c.nx - c.fT*c.ny;
        const double cy = -c.fN*c.ny + c.fT*c.nx;
        if (sent_[c.i])
        {
            fx_[c.i] += cx;
            fy_[c.i] += cy;
            ft_[c.i] += c.li*c.fT;
        }
        if (k)
        {
            fx_[c.k] -= cx;
            fy_[c.k] -= cy;
            ft_[c.k] += c.lk*c.fT;
        }
    }
}


Foam::ddaFoam::discDecomposition::verdicts
Foam::ddaFoam::discDecomposition::exchange(bool far, bool failed)
{
    dda::World& w = *world_;
    const std::size_t n = w.discs.size();

    // F_n of the discs sent: weight + loads + the contact forces, those the
    // integrator summed at its last step of this World, or, before its first
    // (a new split), the contacts' summed per disc in key order as it sums
    // them (reading world.contacts makes it write out its contact records)
    fx_.resize(n);
    fy_.resize(n);
    ft_.resize(n);
    bool summed = true;
    for (std::size_t a = 0; a < n && summed; ++a)
    {
        summed = !sent_[a]
         || integrator_->lastContactLoad(w, a, fx_[a], fy_[a], ft_[a]);
    }
    if (!summed) sumContactLoads();

    std::vector<scalarList> sendBuf(nProcs_), recvBuf(nProcs_);
    const label start = UPstream::nRequests();
    // a message to and from every other rank, its first values the
    // sender's verdicts of the split check and of its last sub-step: every
    // rank learns every verdict with the halo, without a reduction of its own
    const label head = 2;
    for (int p = 0; p < nProcs_; ++p)
    {
        if (p == myProc_) continue;
        recvBuf[p].setSize(head + haloValues*recvFrom_[p].size());
        UIPstream::read
        (
            Pstream::commsTypes::nonBlocking, p,
            reinterpret_cast<char*>(recvBuf[p].data()),
            recvBuf[p].byteSize()
        );
    }
    for (int p = 0; p < nProcs_; ++p)
    {
        if (p == myProc_) continue;
        scalarList& buf = sendBuf[p];
        buf.setSize(head + haloValues*sendTo_[p].size());
        label m = 0;
        buf[m++] = far ? 1 : 0;
        buf[m++] = failed ? 1 : 0;
        for (const int i : sendTo_[p])
        {
            const int a = localIndex_[i];
            const dda::Disc& d = w.discs[a];
            buf[m++] = d.x; buf[m++] = d.y; buf[m++] = d.theta;
            buf[m++] = d.vx; buf[m++] = d.vy; buf[m++] = d.omega;
            buf[m++] = (w.weightX(d) + d.extFx) + fx_[a];
            buf[m++] = (w.weightY(d) + d.extFy) + fy_[a];
            buf[m++] = d.extTorque + ft_[a];
        }
        UOPstream::write
        (
            Pstream::commsTypes::nonBlocking, p,
            reinterpret_cast<const char*>(buf.cdata()), buf.byteSize()
        );
    }
    const double w0 = cpuNow();
    UPstream::waitRequests(start);
    cpuWait_ += cpuNow() - w0;
    verdicts any{far, failed, far ? 1 : 0};
    for (int p = 0; p < nProcs_; ++p)
    {
        if (p == myProc_) continue;
        label m = 0;
        const scalarList& buf = recvBuf[p];
        // both values read whatever this rank's verdicts: the discs follow
        const bool farThere = buf[m++] != 0;
        const bool failedThere = buf[m++] != 0;
        any.far = any.far || farThere;
        any.nFar += farThere ? 1 : 0;
        any.failed = any.failed || failedThere;
        for (const int i : recvFrom_[p])
        {
            dda::Disc& d = w.discs[localIndex_[i]];
            d.x = buf[m++]; d.y = buf[m++]; d.theta = buf[m++];
            d.vx = buf[m++]; d.vy = buf[m++]; d.omega = buf[m++];
            d.extFx = buf[m++]; d.extFy = buf[m++]; d.extTorque = buf[m++];
        }
    }
    return any;
}


bool Foam::ddaFoam::discDecomposition::movedTooFar() const
{
    const dda::World& w = *world_;
    bool far = false;
    for (std::size_t a = 0; a < w.discs.size() && !far; ++a)
    {
        if (w.discs[a].halo) continue;
        const double dx = w.imageDx(w.discs[a].x - x0_[a]);
        const double dy = w.discs[a].y - y0_[a];
        far = dx*dx + dy*dy > reach_[a]*reach_[a];
    }
    return far;
}


std::vector<char> Foam::ddaFoam::discDecomposition::untouched() const
{
    // BedMembership's rule: a touching contact (gN < 0) marks its first disc
    // when it is a wall contact or its second disc is of the bed, and its
    // second disc when its first is of the bed
    const dda::World& w = *world_;
    auto bed = [this](int a)
    {
        const std::size_t i = std::size_t(local_[a]);
        return !inBed_ || i >= inBed_->size() || (*inBed_)[i] != 0;
    };
    std::vector<char> touches(w.discs.size(), 0);
    for (const dda::Contact& c : w.contacts.contacts)
    {
        if (!(c.gN < 0)) continue;
        if (c.wall || bed(c.k)) touches[c.i] = 1;
        if (!c.wall && bed(c.i)) touches[c.k] = 1;
    }
    std::vector<char> loose(w.discs.size(), 0);
    for (std::size_t a = 0; a < w.discs.size(); ++a)
    {
        loose[a] = !w.discs[a].halo && !touches[a];
    }
    return loose;
}


bool Foam::ddaFoam::discDecomposition::merge
(
    dda::World& scene,
    label nSub,
    bool failed
)
{
    const dda::World& w = *world_;

    // the state terms of the energy over this rank's owned discs and over
    // the contacts of which it owns the first disc (the sums of
    // World::updateEnergy); when the coupling reads the whole scene between
    // writes (wholeScene_), the owned discs too and, for the flight rule,
    // those that touch neither a wall nor a disc of the bed (few: the
    // others touch): this rank's World holds every contact of its owned
    // discs
    const std::vector<char> loose =
        wholeScene_ ? untouched() : std::vector<char>(w.discs.size(), 0);
    label nOwned = 0, nTouching = 0;
    double kinetic = 0, gravitational = 0, elasticN = 0, elasticT = 0;
    for (const dda::Disc& d : w.discs)
    {
        if (d.halo) continue;
        ++nOwned;
        if (d.fixed) continue;
        kinetic +=
            0.5*d.mass*(d.vx*d.vx + d.vy*d.vy) + 0.5*d.inertia*d.omega*d.omega;
        gravitational -= w.weightX(d)*d.x + w.weightY(d)*d.y;
    }
    const double kn = w.settings.contact.kn, kt = w.settings.contact.kt;
    for (const dda::Contact& c : w.contacts.contacts)
    {
        if (w.discs[c.i].halo) continue;
        elasticN += 0.5*kn*c.gN*c.gN;
        elasticT += 0.5*kt*c.gT*c.gT;
    }
    for (std::size_t a = 0; a < w.discs.size(); ++a)
    {
        nTouching += loose[a] ? 1 : 0;
    }
    const label nSent = wholeScene_ ? nOwned : 0;
    const label head = 11;
    List<scalarList> all(nProcs_);
    scalarList& mine = all[myProc_];
    mine.setSize(head + discValues*nSent + nTouching);
    label m = 0;
    mine[m++] = nSent;
    mine[m++] = nTouching;
    mine[m++] = w.energy.externalWork - work0_;
    mine[m++] = w.energy.dissipatedFriction - friction0_;
    mine[m++] = w.energy.dissipatedDamping - damping0_;
    mine[m++] = w.diagnostics.largestOverlapRatio;
    mine[m++] = kinetic;
    mine[m++] = gravitational;
    mine[m++] = elasticN;
    mine[m++] = elasticT;
    mine[m++] = failed ? 1 : 0;
    for (std::size_t a = 0; a < w.discs.size() && nSent > 0; ++a)
    {
        const dda::Disc& d = w.discs[a];
        if (d.halo) continue;
        packState(d, local_[a], mine, m);
    }
    for (std::size_t a = 0; a < w.discs.size(); ++a)
    {
        if (loose[a]) mine[m++] = local_[a];
    }
    Pstream::gatherList(all);
    Pstream::scatterList(all);

    // the sums in rank order, and (wholeScene_) the discs of the whole
    // scene on every rank. The scene keeps no contacts between writes, nor
    // (!wholeScene_) the current states of the discs of other ranks
    // (completeScene)
    double work = 0, friction = 0, damping = 0, overlap = 0;
    bool anyFailed = false;
    dda::EnergyBudget& e = scene.energy;
    e.kinetic = e.gravitational = e.elasticNormal = e.elasticTangential = 0;
    std::vector<char> touches(wholeScene_ ? scene.discs.size() : 0, 1);
    for (int p = 0; p < nProcs_; ++p)
    {
        const scalarList& buf = all[p];
        const label np = label(buf[0]), nt = label(buf[1]);
        work += buf[2];
        friction += buf[3];
        damping += buf[4];
        overlap = std::max(overlap, double(buf[5]));
        e.kinetic += buf[6];
        e.gravitational += buf[7];
        e.elasticNormal += buf[8];
        e.elasticTangential += buf[9];
        anyFailed = anyFailed || buf[10] != 0;
        const scalar* v = buf.cdata() + head;
        for (label j = 0; j < np; ++j, v += discValues) unpackState(v, scene);
        for (label j = 0; j < nt; ++j, ++v)
        {
            touches[std::size_t(v[0])] = 0;
        }
    }
    // the rule marks a disc that touches as a wall contact would
    touching_.clear();
    for (std::size_t i = 0; i < touches.size() && wholeScene_; ++i)
    {
        if (touches[i]) touching_.emplace_back(int(i), -1);
    }
    {
        std::vector<dda::Contact> none;
        scene.contacts.contacts.swap(none);
    }
    scene.contactsCurrent = false;
    scene.time = w.time;
    scene.diagnostics.steps += nSub;
    scene.diagnostics.largestOverlapRatio = overlap;
    e.externalWork += work;
    e.dissipatedFriction += friction;
    e.dissipatedDamping += damping;
    // the next merge adds what the rank's World counts from here on
    work0_ = w.energy.externalWork;
    friction0_ = w.energy.dissipatedFriction;
    damping0_ = w.energy.dissipatedDamping;
    return anyFailed;
}


std::vector<dda::Contact>
Foam::ddaFoam::discDecomposition::handOverContacts
(
    const dda::World& scene,
    const std::vector<double>& xs
) const
{
    // every contact of which this rank owns the first disc, to every rank
    // that will hold both its discs (xs: the discs' centres now)
    const dda::World& w = *world_;
    std::vector<dda::Contact> mine;
    std::vector<DynamicList<scalar>> out(nProcs_);
    for (const dda::Contact& c : w.contacts.contacts)
    {
        if (w.discs[c.i].halo) continue;
        dda::Contact g = c;
        g.i = local_[c.i];
        g.k = c.wall ? c.k : local_[c.k];
        for (int p = 0; p < nProcs_; ++p)
        {
            if
            (
                !heldBy(scene, xs[g.i], p)
             || (!g.wall && !heldBy(scene, xs[g.k], p))
            )
            {
                continue;
            }
            if (p == myProc_)
            {
                mine.push_back(g);
                continue;
            }
            scalarList one(contactValues);
            label m = 0;
            packContact(g, g.i, g.k, one, m);
            out[p].append(one);
        }
    }
    PstreamBuffers buffers(Pstream::commsTypes::nonBlocking);
    for (int p = 0; p < nProcs_; ++p)
    {
        if (p == myProc_) continue;
        UOPstream os(p, buffers);
        os << scalarList(std::move(out[p]));
    }
    buffers.finishedSends();
    for (int p = 0; p < nProcs_; ++p)
    {
        if (p == myProc_) continue;
        UIPstream is(p, buffers);
        scalarList in;
        is >> in;
        for (label j = 0; j + contactValues <= in.size(); j += contactValues)
        {
            mine.push_back(unpackContact(in.cdata() + j));
        }
    }
    std::sort(mine.begin(), mine.end());
    return mine;
}


void Foam::ddaFoam::discDecomposition::gatherContacts
(
    const dda::World& w,
    const std::vector<int>& ids,
    dda::World& target
) const
{
    // the other ranks' contacts to the master in rounds of at most
    // contactChunk a rank, into the whole list's room reserved at once; the
    // master adds its own
    const std::size_t own = countOwnedContacts(w);
    const label total = returnReduce(label(own), sumOp<label>());
    const label most =
        returnReduce(Pstream::master() ? 0 : label(own), maxOp<label>());
    const label rounds = (most + label(contactChunk) - 1)/label(contactChunk);
    std::vector<dda::Contact> mine;
    if (Pstream::master())
    {
        mine.reserve(std::size_t(total));
        appendContactsOfOwned(w, ids, mine);
    }
    std::size_t next = 0;
    for (label round = 0; round < rounds; ++round)
    {
        List<scalarList> all(nProcs_);
        if (!Pstream::master())
        {
            next = packContactsOfOwned(w, ids, next, all[myProc_]);
        }
        Pstream::gatherList(all);
        if (!Pstream::master()) continue;
        for (const scalarList& buf : all)
        {
            for (label j = 0; j + contactValues <= buf.size(); j += contactValues)
            {
                mine.push_back(unpackContact(buf.cdata() + j));
            }
        }
    }
    if (!Pstream::master()) return;
    std::sort(mine.begin(), mine.end());
    target.contacts.contacts.swap(mine);
    target.contactsCurrent = true;
}


bool Foam::ddaFoam::discDecomposition::exposure
(
    dda::Exposure& whole,
    const std::vector<char>& inBed,
    const bool heights
)
{
    // s = tx x + ty y is +-x to the bit when ty is a zero: a strip of x is
    // an interval of s (the same decision on every rank)
    const bool alongX = whole.ty() == 0 && std::abs(whole.tx()) == 1;
    if (!world_ || !alongX) return false;

    if (!exposure_)
    {
        exposure_.reset(new dda::Exposure(whole.nx(), whole.ny()));
        if (whole.periodic())
        {
            exposure_->setPeriod(whole.periodOrigin(), whole.periodLength());
        }
    }
    const dda::World& w = *world_;
    std::vector<char> mask;
    if (!inBed.empty())
    {
        mask.resize(local_.size());
        for (std::size_t a = 0; a < local_.size(); ++a)
        {
            mask[a] = inBed[std::size_t(local_[a])];
        }
    }
    const double c0 = cpuNow();
    const std::vector<dda::Disc>& discs = w.discs;
    exposure_->update(discs, mask);
    exposureHeld_ = label(discs.size());
    ++exposures_;
    const double c1 = cpuNow();
    cpuExposure_ += c1 - c0;

    // this rank's strip along s (the outer strips open: a periodic
    // envelope is kept within the period already)
    const double inf = std::numeric_limits<double>::infinity();
    const double xLo = myProc_ > 0 ? edges_[myProc_ - 1] : -inf;
    const double xHi = myProc_ < nProcs_ - 1 ? edges_[myProc_] : inf;
    const bool forward = whole.tx() > 0;
    const std::vector<dda::EnvelopeSegment> mine = exposure_->piece
    (
        forward ? xLo : -xHi, forward ? xHi : -xLo, local_
    );

    // the segments, then (heights) the circles of their owners
    List<scalarList> all(nProcs_);
    scalarList& buf = all[myProc_];
    label nOwners = 0;
    for (const dda::EnvelopeSegment& seg : mine) nOwners += seg.disc >= 0 ? 1 : 0;
    buf.setSize(1 + 3*label(mine.size()) + (heights ? 4*nOwners : 0));
    buf[0] = mine.size();
    label m = 1;
    for (const dda::EnvelopeSegment& seg : mine)
    {
        buf[m++] = seg.s0;
        buf[m++] = seg.s1;
        buf[m++] = seg.disc;
    }
    for (const dda::EnvelopeSegment& seg : mine)
    {
        if (!heights || seg.disc < 0) continue;
        const dda::EnvelopeCircle c =
            exposure_->circle(localIndex_[seg.disc], seg.disc);
        buf[m++] = c.disc;
        buf[m++] = c.s;
        buf[m++] = c.h;
        buf[m++] = c.r;
    }
    Pstream::gatherList(all);
    Pstream::scatterList(all);

    std::vector<dda::EnvelopeSegment> pieces;
    std::vector<dda::EnvelopeCircle> circles;
    for (const scalarList& in : all)
    {
        const label n = label(in[0]);
        for (label j = 1; j < 1 + 3*n; j += 3)
        {
            pieces.push_back({in[j], in[j + 1], int(in[j + 2])});
        }
        for (label j = 1 + 3*n; j + 4 <= in.size(); j += 4)
        {
            circles.push_back({int(in[j]), in[j + 1], in[j + 2], in[j + 3]});
        }
    }
    if (heights)
    {
        whole.assemble(std::move(pieces), owner_.size(), std::move(circles));
    }
    else
    {
        whole.assemble(std::move(pieces), owner_.size());
    }
    cpuExposureJoin_ += cpuNow() - c1;
    return true;
}


bool Foam::ddaFoam::discDecomposition::flightRule
(
    dda::BedMembership& whole,
    double dt
)
{
    // the clearance looks along -n: down a column of x when n = (0, +-1)
    const bool alongX = whole.nx() == 0 && std::abs(whole.ny()) == 1;
    if (!world_ || !alongX) return false;

    if (!membership_)
    {
        membership_.reset
        (
            new dda::BedMembership(whole.nx(), whole.ny(), whole.settings())
        );
    }
    const std::size_t n = local_.size();
    {
        std::vector<char> inBed(n);
        std::vector<double> above(n);
        for (std::size_t a = 0; a < n; ++a)
        {
            const std::size_t i = std::size_t(local_[a]);
            inBed[a] = whole.inBed()[i];
            above[a] = whole.timeAbove(i);
        }
        membership_->assign(std::move(inBed), std::move(above));
    }
    const double c0 = cpuNow();
    const dda::World& w = *world_;
    membership_->update(w, dt);
    const double c1 = cpuNow();
    cpuRule_ += c1 - c0;

    // the owned discs not at rest in the bed, before or now: (id, in
    // flight, time above, clearance)
    List<scalarList> all(nProcs_);
    DynamicList<scalar> mine;
    const std::vector<dda::Disc>& discs = w.discs;
    for (std::size_t a = 0; a < n; ++a)
    {
        if (discs[a].halo || discs[a].fixed) continue;
        const std::size_t i = std::size_t(local_[a]);
        const bool was = whole.inFlight(i) || whole.timeAbove(i) > 0;
        const bool is = membership_->inFlight(a) || membership_->timeAbove(a) > 0;
        if (!was && !is) continue;
        mine.append(scalar(i));
        mine.append(membership_->inFlight(a) ? 1 : 0);
        mine.append(membership_->timeAbove(a));
        mine.append(membership_->clearance(a));
    }
    maxRuleSent_ = max(maxRuleSent_, mine.size()/4);
    ++rules_;
    all[myProc_].transfer(mine);
    Pstream::gatherList(all);
    Pstream::scatterList(all);
    for (const scalarList& in : all)
    {
        for (label j = 0; j + 4 <= in.size(); j += 4)
        {
            whole.setState
            (
                std::size_t(in[j]), in[j + 1] != 0, in[j + 2], in[j + 3]
            );
        }
    }
    cpuRuleJoin_ += cpuNow() - c1;
    return true;
}


void Foam::ddaFoam::discDecomposition::completeScene(bodyScene& scene) const
{
    if (!wholeScene_) gatherStates(*world_, local_, scene.world());
    gatherContacts(*world_, local_, scene.world());
}


void Foam::ddaFoam::discDecomposition::gatherStates
(
    const dda::World& w,
    const std::vector<int>& ids,
    dda::World& target
) const
{
    List<scalarList> all(nProcs_);
    scalarList& mine = all[myProc_];
    label nOwned = 0;
    for (const dda::Disc& d : w.discs) nOwned += d.halo ? 0 : 1;
    mine.setSize(discValues*nOwned);
    label m = 0;
    for (std::size_t a = 0; a < w.discs.size(); ++a)
    {
        const dda::Disc& d = w.discs[a];
        if (d.halo) continue;
        packState(d, ids[a], mine, m);
    }
    Pstream::gatherList(all);
    if (!Pstream::master()) return;
    for (const scalarList& buf : all)
    {
        for (label j = 0; j + discValues <= buf.size(); j += discValues)
        {
            unpackState(buf.cdata() + j, target);
        }
    }
}


void Foam::ddaFoam::discDecomposition::ownedIntoScene(dda::World& whole) const
{
    const dda::World& w = *world_;
    for (std::size_t a = 0; a < w.discs.size(); ++a)
    {
        if (w.discs[a].halo) continue;
        dda::Disc& d = whole.discs[local_[a]];
        const dda::Disc& s = w.discs[a];
        d.x = s.x; d.y = s.y; d.theta = s.theta;
        d.vx = s.vx; d.vy = s.vy; d.omega = s.omega;
    }
}


const dda::World& Foam::ddaFoam::discDecomposition::guardView
(
    const dda::World& scene
)
{
    if (!world_) return scene;
    dda::World& w = *world_;
    ownEnergy_ = w.energy;
    ownTime_ = w.time;
    ownDiagnostics_ = w.diagnostics;
    w.energy = scene.energy;
    w.time = scene.time;
    w.diagnostics = scene.diagnostics;
    viewing_ = true;
    return w;
}


void Foam::ddaFoam::discDecomposition::guardLooked(const bool kept)
{
    if (!viewing_) return;
    dda::World& w = *world_;
    if (kept && keepGood_)
    {
        // the old copy released before the new one is made: a copy
        // assignment whose contacts outgrew the old list's room would
        // hold both (a rank's largest transient at a look)
        good_.reset();
        good_ = w;
        goodLocal_ = local_;
    }
    w.energy = ownEnergy_;
    w.time = ownTime_;
    w.diagnostics = ownDiagnostics_;
    viewing_ = false;
}


bool Foam::ddaFoam::discDecomposition::restoreLastGood(dda::World& scene)
{
    // every rank keeps at the same looks (the verdicts are reduced), so
    // every rank gives the same answer
    if (!good_) return false;
    const dda::World& g = *good_;
    label nOwned = 0;
    for (const dda::Disc& d : g.discs) nOwned += d.halo ? 0 : 1;
    Pout<< "discDecomposition: rank " << myProc_ << " restores its part of"
        << " the last good state at time " << g.time << ": "
        << label(g.discs.size()) << " discs held, " << nOwned << " owned, "
        << label(countOwnedContacts(g)) << " contacts" << endl;
    gatherStates(g, goodLocal_, scene);
    scene.energy = g.energy;
    scene.time = g.time;
    scene.diagnostics = g.diagnostics;
    gatherContacts(g, goodLocal_, scene);
    return true;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * //

void Foam::ddaFoam::discDecomposition::start
(
    dda::World& whole,
    const bool wholeScene
)
{
    wholeScene_ = wholeScene;
    const double c0 = cpuNow();
    split(whole, whole.contacts.contacts);
    cpuSplit_ += cpuNow() - c0;
    // the state as read, with its contacts, is the guard's reference: the
    // last good state until the guard keeps one
    guardView(whole);
    guardLooked(true);
    // no reader of the whole scene's contacts is left (the rank's World
    // and its last good state hold those of its discs, a write gathers
    // them): through the first fluid step they would be a rank's largest
    // holder, 96 bytes a contact of the whole scene, and its peak
    // (docs/coupling.md)
    std::vector<dda::Contact>().swap(whole.contacts.contacts);
    whole.contactsCurrent = false;
}


void Foam::ddaFoam::discDecomposition::advance
(
    bodyScene& scene,
    scalar dt,
    label nSub,
    const std::function<void(scalar)>& beforeStep,
    const std::vector<char>& inBed,
    const std::function<void()>& afterSplit
)
{
    inBed_ = &inBed;
    const double c0 = cpuNow();
    dda::World& whole = scene.world();
    // the caller's clock steps by dt (the fluid's: its time plus deltaT)
    const double end = whole.time + dt;
    double splitCpu = 0;
    if (!world_)
    {
        FatalErrorInFunction
            << "discDecomposition: advance before start (the first split)"
            << exit(FatalError);
    }
    if (imbalanced())
    {
        // the scene's discs are current between fluid steps, the loads of
        // the discs owned here now set by the caller
        resplit(whole);
        if (afterSplit)
        {
            afterSplit();
            takeLoads(whole);
        }
        splitCpu += cpuNow() - c0;
    }
    else
    {
        takeLoads(whole);
    }
    const scalar h = dt/max(nSub, label(1));
    label sinceMerge = 0;
    double stepCpu = 0, exchangeCpu = 0;
    // this rank's reason when its last sub-step failed (it then takes part
    // in the loads and the exchange of the next sub-step, which tell every
    // rank, or in the merge after the last)
    std::string failure;
    bool anyFailed = false;
    // the caller's loads of this rank's owned discs (the drag of its grains
    // in flight); their failure is this rank's verdict, as a failed step's
    const auto loads = [&](const dda::World& w)
    {
        try
        {
            beforeStep(h);
        }
        catch (const dda::Error& e)
        {
            failure = loadsFailed(w, h, e.what());
        }
    };
    for (label k = 0; k < max(nSub, label(1)); ++k)
    {
        const double t0 = cpuNow();
        double thisSplit = 0;
        dda::World* w = world_.get();
        if (beforeStep)
        {
            // the loads of this rank's owned discs from their state (the
            // loads of the others are their owners' to set); taken into its
            // World
            ownedIntoScene(whole);
            if (failure.empty()) loads(*w);
            takeLoads(whole);
        }
        const verdicts any =
            exchange(!fresh_ && failure.empty() && movedTooFar(), !failure.empty());
        if (any.failed)
        {
            anyFailed = true;
            break;
        }
        if (any.far)
        {
            // the hand-over: the discs' states are current in the whole
            // scene (their loads too), the contacts come from the owners of
            // their first discs; then the halo of the new split
            const double s0 = cpuNow();
            splitsDueOnSeveral_ += any.nFar > 1 ? 1 : 0;
            if (sinceMerge > 0) merge(whole, sinceMerge);
            sinceMerge = 0;
            resplit(whole);
            w = world_.get();
            if (afterSplit)
            {
                afterSplit();
                takeLoads(whole);
            }
            if (beforeStep)
            {
                // a disc handed over here has its loads from its former
                // owner: set them here, from the same state (handed over
                // with it); a failure goes with the next exchange (this
                // rank skips the step, every rank stops at the next
                // sub-step)
                ownedIntoScene(whole);
                loads(*w);
                takeLoads(whole);
            }
            thisSplit = cpuNow() - s0;
            exchange(false);
        }
        fresh_ = false;
        const double t2 = cpuNow();
        if (failure.empty()) failure = stepOnce(*w, h);
        ++sinceMerge;
        const double t3 = cpuNow();
        // the loads and the exchanges (the split check with them), less a
        // new split
        splitCpu += thisSplit;
        exchangeCpu += t2 - t0 - thisSplit;
        stepCpu += t3 - t2;
    }
    const double t4 = cpuNow();
    if (!anyFailed) anyFailed = merge(whole, sinceMerge, !failure.empty());
    if (anyFailed)
    {
        // every rank is here at the same sub-step
        if (!failure.empty()) Pout<< failure.c_str() << endl;
        scene.stepFailedOnSomeRank(failure);
    }
    cpuStep_ += stepCpu;
    cpuExchange_ += exchangeCpu;
    cpuSplit_ += splitCpu;
    cpuMerge_ += cpuNow() - t4;
    label held = label(world_->discs.size()), owned = 0;
    for (const dda::Disc& d : world_->discs) owned += d.halo ? 0 : 1;
    Pout<< "discDecomposition: rank " << myProc_ << " at time " << whole.time
        << ": " << held << " discs held, " << owned << " owned" << endl;
    // the sum of the sub-steps differs from the caller's clock in the last
    // bits: the state the guard keeps has the caller's time, as in a
    // replicated run (bodyScene::advance)
    whole.time = end;
    const double g0 = cpuNow();
    scene.advancedOutside(dt, nSub, g0 - c0);
    cpuGuard_ += cpuNow() - g0;
}


std::string Foam::ddaFoam::discDecomposition::stepOnce
(
    dda::World& w,
    scalar h
)
{
    const label step = label(w.diagnostics.steps) + 1;
    const double t = w.time;
    try
    {
        if (bodyScene::testStepFails(step, true))
        {
            throw dda::Error("DDAFOAM_TEST_FAIL_STEP: a failure for the tests");
        }
        integrator_->step(w, h);
    }
    catch (const dda::Error& e)
    {
        std::ostringstream os;
        os.precision(12);
        os  << "The DDA sub-step from time " << t << " s (step " << step
            << ", deltaT " << h << " s) of rank " << myProc_ << " failed: "
            << e.what();
        return os.str();
    }
    return std::string();
}


std::string Foam::ddaFoam::discDecomposition::loadsFailed
(
    const dda::World& w,
    scalar h,
    const char* why
) const
{
    std::ostringstream os;
    os.precision(12);
    os  << "The loads of the DDA sub-step from time " << w.time << " s (step "
        << label(w.diagnostics.steps) + 1 << ", deltaT " << h
        << " s) on rank " << myProc_ << " failed: " << why;
    return os.str();
}


void Foam::ddaFoam::discDecomposition::takeLoads(const dda::World& whole)
{
    dda::World& w = *world_;
    for (std::size_t a = 0; a < w.discs.size(); ++a)
    {
        if (w.discs[a].halo) continue;
        const dda::Disc& d = whole.discs[local_[a]];
        w.discs[a].extFx = d.extFx;
        w.discs[a].extFy = d.extFy;
        w.discs[a].extTorque = d.extTorque;
    }
    // the rank's World runs on the scene's clock, as a serial run's
    w.time = whole.time;
    w.diagnostics.steps = whole.diagnostics.steps;
}


void Foam::ddaFoam::discDecomposition::summary() const
{
    Pout<< "discDecomposition: rank " << myProc_ << ": at most " << maxHeld_
        << " discs held, " << maxOwned_ << " owned; " << splits_
        << " splits (" << rebalances_ << " with new strip edges), "
        << handedOver_ << " discs handed over to this rank; "
        << splitsDueOnSeveral_ << " splits due on more than one rank at once;"
        << ' ' << exposures_ << " envelopes of its strip, the last from "
        << exposureHeld_ << " discs held (of " << label(owner_.size()) << ");"
        << ' ' << rules_ << " flight rules of its discs, at most "
        << maxRuleSent_ << " discs' states sent;"
        << ddaFoam::format
           (
               " CPU s: sub-steps %.3f, exchanges and loads %.3f (of which"
               " waits %.3f), splits %.3f (contacts handed over %.3f, new"
               " Worlds %.3f, of which dda::World's constructor %.3f), merges"
               " %.3f, guard %.3f, envelopes of the strip %.3f and their"
               " gathers %.3f, flight rules of the strip %.3f and their"
               " gathers %.3f",
               cpuStep_, cpuExchange_, cpuWait_, cpuSplit_, cpuHandOver_,
               cpuNewWorld_, cpuWorldBuild_, cpuMerge_, cpuGuard_,
               cpuExposure_, cpuExposureJoin_, cpuRule_, cpuRuleJoin_
           ).c_str()
        << endl;
}


// ************************************************************************* //
