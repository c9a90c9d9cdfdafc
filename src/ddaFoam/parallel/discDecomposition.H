/*---------------------------------------------------------------------------*\
  ddaFoam: the OpenFOAM adapter of the DDA library (src/dda)
-------------------------------------------------------------------------------
Class
    Foam::ddaFoam::discDecomposition

Description
    The discs of ddaPisoFoam -parallel shared out over the ranks
    (coupling { discDecomposition shared; }, docs/coupling.md "Parallel
    runs").

    Strips along x, one per rank, their edges set so that each strip holds
    N/P of the discs (by their centres; a periodic scene's strips tile its
    period, the first and last ranks are then neighbours): at the start,
    and again at a split when a strip's count departs from N/P by more than
    coupling { maxImbalance 0.1; } of it (checked at every new split and at
    the start of every fluid step from each rank's count of its owned discs
    per strip, summed over the ranks). The first split is made before the
    first fluid step (start), from the scene as read.
    At a split a rank owns the discs whose centre is in its strip and holds,
    besides, a HALO: every disc of another strip whose centre is within
        W = (1 + broadPhaseMargin) d_max + d_max + 2 X,
        X = haloReach d_max (coupling { haloReach 1; }),
    of its strip (dda::Disc::halo). The rank's own dda::World holds these
    discs in increasing global id, so its contact keys, pair order and the
    order of every force sum are the ones of the whole scene: an owned
    disc's forces are the serial ones to the bit. The World and its
    integrator are kept from one fluid step to the next.

    Every sub-step, before the step, each owner sends the discs that
    another rank holds as halo (its send list, the same on both sides:
    every rank derives every rank's lists from the same scene):
    x, y, theta, vx, vy, omega and its whole load F_n (weight + external
    loads + the contact forces the integrator summed at its last step,
    dda::Integrator::lastContactLoad; before a new World's first step, its
    contacts' summed in key order, as the integrator sums them). The explicit integrator kicks a halo disc with
    that load only (Disc.hpp), so its half-step state x_{n+1}, v_{n+1/2},
    which the contact pass reads, is the owner's to the bit; a halo disc's
    end-of-step velocity is not and is replaced by the next exchange.
    Contact history: a contact of an owned disc has its partner within
    d_max, hence in the halo, from its first overlap on: both ranks that
    hold it evaluate it from the same states.

    A sub-step that fails on a rank (dda::Error: a non-finite state, say)
    leaves that rank's World at its state before the step and its reason
    kept on that rank; the rank goes on to the next synchronisation (the
    next sub-step's halo exchange, or the merge after the last), where its
    verdict reaches every rank, and every rank stops there together
    (bodyScene::stepFailedOnSomeRank): the guard's last good state restored
    and completed with its contacts, written by the master, every rank
    waiting for the write, the failing ranks' reasons in the stop's message.

    New split (the hand-over): when a disc has moved further than its
    reach since the split,
        r_i = d_max/2 + X + max(0, e_i - W),
    e_i the distance along x of its centre at the split from the nearest
    strip edge (checked by its owner before every sub-step, each rank's
    verdict first in its halo message to every other rank). Why that is
    enough: for a disc i owned by rank p and a disc j that p does not hold,
    their centres were at least e_i + g_j apart at the split, g_j > W the
    gap of j to p's strip, and e_j <= g_j (the nearest edge of p's strip
    is an edge); so while both stay within their reach they are more than
    e_i + g_j - r_i - r_j >= W - d_max - 2 X = (1 + broadPhaseMargin) d_max
    apart, out of contact. A disc deep in a strip may move W-wide distances
    without a split, a disc near an edge d_max/2 + X: a wider halo (a few
    more discs exchanged every sub-step) for fewer splits. At a new split
    the owned discs' centres are gathered on every rank (one double per
    disc; every rank derives the new owners and lists from them), each rank
    sends the contacts of which it owns the first disc to the ranks that
    will hold both discs and the discs it owned to the other ranks that
    hold them now, and builds its new World from its old one and the discs
    received, in increasing global id: a disc that crossed a strip edge
    changes owner with its contacts, and the loads of the grains in flight
    are set again on their new owners.

    Exposure (envelope): each rank computes the bed's envelope over its
    strip from the discs its World holds, owned and halo, clipped to the
    strip, and the pieces (the exposed grains' segments, a few per exposed
    grain) are gathered on every rank and joined (dda::Exposure::piece,
    assemble): the envelope of the whole scene to the bit. Why the halo
    covers it: H(s) over the strip is decided by the discs whose span
    reaches the strip, centres within d_max/2 of it; a disc that p does
    not hold had a gap g_j > W to p's strip at the split and has moved at
    most r_j since, so its gap is still at least
        g_j - r_j >= W - d_max/2 - X > d_max/2
    (g_j >= e_j): the reach rule that keeps the contacts keeps the
    envelope too, and no wider halo is needed. The halo discs' positions
    are their owners' to the bit (the kick above). This needs the bed
    tangent along +-x (s = +-x exactly); another bed normal takes the
    envelope of the whole scene.

    Flight rule: each rank applies the rule (dda::BedMembership) to the
    discs its World holds, from their entries of the scene's membership,
    and keeps the verdicts of its owned discs: an owned disc's clearance
    reads the bed discs whose span along s overlaps its own (within d_max,
    held by the argument above) and its touches the contacts of the disc,
    all in the rank's World. The owned discs whose state is not the
    resting one (in the bed, no time above), before or after, are gathered
    on every rank into the scene's membership with their clearance (the
    grains in flight and those lifting off: few). The bed tangent must be
    along +-x (the clearance looks along -n); else the rule runs over the
    whole scene with the merge's touching discs (touching()).

    After the sub-steps of a fluid step each rank sends every rank its
    share of the energy (no disc): between writes a rank holds its own
    World, and of the whole scene (bodyScene::world()) the per-disc values
    the coupling sets on its owned discs (loads) or reads (diameters).
    With a bed tangent not along +-x the coupling reads the whole scene's
    discs, and every merge sends besides the owned discs' states and, for
    the flight rule, the owned discs that touch neither a wall nor a disc
    of the bed (its World holds every contact of its owned discs; the
    others, most of the scene, touch: touching() gives them as wall
    contacts). The scene keeps no contacts. completeScene gathers the owned
    discs' states and the contacts to the master before it writes, in key
    order: the files are those of a serial or replicated run. Each rank's guard looks at the rank's own World
    (owned and halo discs, their contacts) with the scene's budget, time and
    overlap in it (guardView), the verdicts reduced over the ranks
    (bodyScene::look); the last good state is each rank's copy of that
    World (guardLooked), and when the guard stops the run the owned discs
    and the contacts of which a rank owns the first disc are gathered to
    the master into the scene (restoreLastGood), so that it writes the
    last good state a replicated run writes.

    Energy budget of the whole scene: kinetic, gravitational and elastic
    terms summed per rank over its owned discs and the contacts of which it
    owns the first disc (World::updateEnergy's sums), then over the ranks in
    rank order; the external work and the dissipation likewise, each rank's
    since the gather before: the explicit integrator leaves out a halo
    disc's work (the wrap through the period included) and the dissipation
    of the contacts whose first disc is a halo copy (their owners count
    them).

    Only the explicit integrator on a disc scene (no polygons) can be
    shared: the implicit step couples every contact of the scene in one
    Newton solve.

SourceFiles
    discDecomposition.C

\*---------------------------------------------------------------------------*/

#ifndef ddaFoam_discDecomposition_H
#define ddaFoam_discDecomposition_H

#include "dictionary.H"
#include "Enum.H"

#include "bodyScene.H"
#include "integratorModel.H"

#include "dda/World.hpp"
#include "dda/Integrator.hpp"
#include "dda/Exposure.hpp"
#include "dda/BedMembership.hpp"

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace ddaFoam
{

class discDecomposition
:
    public sharedGuard
{
public:

    //- coupling { discDecomposition <mode>; }
    enum class mode
    {
        replicated,     //!< every rank holds and advances every disc
        shared          //!< every rank advances its strip (above)
    };

    static const Enum<mode>& modeNames();

    //- The entry of the coupling dictionary (default replicated); shared
    //  with an integrator or scene that cannot be shared is a
    //  FatalIOError naming the entry
    static mode read
    (
        const dictionary& ddaProperties,
        const dictionary& couplingDict
    );

    //- coupling { maxImbalance <f>; } (default 0.1, > 0: FatalIOError)
    static scalar readMaxImbalance(const dictionary& couplingDict);

    //- coupling { haloReach <f>; } (default 1, >= 0: FatalIOError)
    static scalar readHaloReach(const dictionary& couplingDict);


private:

    // Private data

        //- Builds the integrator of each rank's World
        autoPtr<integratorModel> model_;

        label nProcs_, myProc_;

        //- Inner strip edges along x, nProcs - 1 of them, increasing
        std::vector<double> edges_;

        //- Halo width W [m] and the displacement allowed between splits
        double width_, allowed_;

        //- New strip edges at a split when a strip's disc count departs
        //  from N/P by more than this fraction
        double maxImbalance_;

        //- Per disc of the scene: its owner at the last split, and whether
        //  it is fixed
        std::vector<int> owner_;
        std::vector<char> fixed_;

        //- This rank's discs (global ids, increasing), and per global id
        //  its index here (-1: not held)
        std::vector<int> local_;
        std::vector<int> localIndex_;

        //- Per rank: the free discs of this rank that rank holds as halo,
        //  and the free halo discs of this rank that rank owns (global ids,
        //  increasing)
        std::vector<std::vector<int>> sendTo_, recvFrom_;

        //- Per disc here: some rank holds it as halo; their loads [N, N m]
        std::vector<char> sent_;
        std::vector<double> fx_, fy_, ft_;

        //- Positions of this rank's discs at the split [m]
        std::vector<double> x0_, y0_;

        //- Per disc here: how far it may move from its position at the
        //  split before a new split is needed [m] (owned discs; the halo's
        //  are their owners' to check)
        std::vector<double> reach_;

        std::unique_ptr<dda::World> world_;
        std::unique_ptr<dda::Integrator> integrator_;

        //- The envelope of world_'s discs (the bed's frame of the caller's)
        std::unique_ptr<dda::Exposure> exposure_;

        //- Statistics: the envelopes made per strip, and the discs world_
        //  held at the last one
        label exposures_, exposureHeld_;

        //- The flight rule over world_'s discs
        std::unique_ptr<dda::BedMembership> membership_;

        //- Statistics: the flight rule's applications per strip, and the
        //  most owned discs of one of them sent to the other ranks
        label rules_, maxRuleSent_;

        //- CPU seconds of the envelopes of the strip and of their pieces'
        //  gathers and joins (the waits for the other ranks included), and
        //  likewise of the flight rules
        scalar cpuExposure_, cpuExposureJoin_, cpuRule_, cpuRuleJoin_;

        //- Cumulative energy terms of world_ at the split [J] (the
        //  integrator leaves out the halo discs' work and the dissipation
        //  of the contacts whose first disc is halo: their owners count them)
        double work0_, friction0_, damping0_;

        //- The flight rule's discs that touch, at the last merge, as wall
        //  contacts (i, -1)
        std::vector<std::pair<int, int>> touching_;

        //- This rank's World at the last good state (the scene's budget,
        //  time and diagnostics in it) and its discs' global ids; kept
        //  when keepGood_
        std::optional<dda::World> good_;
        std::vector<int> goodLocal_;
        bool keepGood_;

        //- world_'s own budget, time and diagnostics while the guard looks
        //  at it (guardView to guardLooked)
        dda::EnergyBudget ownEnergy_;
        double ownTime_;
        dda::StepDiagnostics ownDiagnostics_;
        bool viewing_;

        //- No sub-step since the last split
        bool fresh_;

        //- Statistics: splits, discs handed over to this rank, splits with
        //  new edges, the largest count held and owned
        label splits_, handedOver_, rebalances_, maxHeld_, maxOwned_;

        //- Statistics: the new splits that more than one rank found due
        label splitsDueOnSeveral_;

        //- CPU seconds of this rank's sub-steps, exchanges (with the
        //  loads and the split check), of these the waits for the other
        //  ranks' halo messages, splits and merges
        scalar cpuStep_, cpuExchange_, cpuWait_, cpuSplit_, cpuMerge_;

        //- CPU seconds of the guard's looks at the scene after the merges,
        //  and of the splits' parts: the contacts handed over, the new
        //  Worlds and integrators
        scalar cpuGuard_, cpuHandOver_, cpuNewWorld_;

        //- CPU seconds in dda::World's constructor of every split
        scalar cpuWorldBuild_;

        //- The flight rule's mask of the discs of the bed (per disc of the
        //  scene; none: every disc) for the fluid step being advanced
        const std::vector<char>* inBed_;

        //- The coupling reads the whole scene's discs between writes (a bed
        //  tangent not along +-x): every merge gathers them on every rank
        bool wholeScene_;


    // Private Member Functions

        //- The rank whose strip holds x
        int ownerOf(double x) const;

        //- Strip edges at equal counts of the discs' centres xs
        void setEdges(std::vector<double> xs);

        //- Some strip's count of the discs' centres departs from N/P by
        //  more than maxImbalance_ of it: each rank counts its owned discs
        //  (collective)
        bool imbalanced() const;

        //- Every disc's centre x [m] in the scene's order, on every rank,
        //  from its owner's World (collective)
        std::vector<double> gatherCentres() const;

        //- A new split from the ranks' Worlds (the discs' states current
        //  there), with new edges when imbalanced (collective)
        void resplit(const dda::World& scene);

        //- Distance [m] from x to strip p (0 inside; through the period
        //  when there is one)
        double gapTo(const dda::World& scene, double x, int p) const;

        //- Distance [m] along x from x to the nearest strip edge (through
        //  the period when there is one, whose ends are an edge then)
        double edgeDistance(const dda::World& scene, double x) const;

        //- Whether rank p holds a disc centred at x (owned or halo) when
        //  split now (scene: the settings, the period)
        bool heldBy(const dda::World& scene, double x, int p) const;

        //- The first split, of the whole scene: owners, lists, this rank's
        //  World and integrator; contacts: those of the discs held here,
        //  global ids, key order (more may be given)
        void split
        (
            const dda::World& scene,
            const std::vector<dda::Contact>& contacts
        );

        //- The owners and the lists of a split of the discs centred at xs
        void assign(const dda::World& scene, const std::vector<double>& xs);

        //- The discs this rank holds after assign, in its lists' order:
        //  its own from its World, the others from their owners before
        //  (before, beforeLocal, beforeIndex: owner_, local_, localIndex_
        //  of the split before; collective)
        std::vector<dda::Disc> handOverDiscs
        (
            const dda::World& scene,
            const std::vector<double>& xs,
            const std::vector<int>& before,
            const std::vector<int>& beforeLocal,
            const std::vector<int>& beforeIndex
        ) const;

        //- This rank's new World of discs (the lists' order, halo flags
        //  set) with the contacts between them, and its integrator (scene:
        //  the settings, walls, time)
        void build
        (
            const dda::World& scene,
            std::vector<dda::Disc> discs,
            const std::vector<dda::Contact>& contacts
        );

        //- The hand-over: the contacts this rank will hold at a split of
        //  the discs centred at xs, from the ranks that own their first
        //  discs (collective)
        std::vector<dda::Contact> handOverContacts
        (
            const dda::World& scene,
            const std::vector<double>& xs
        ) const;

        //- The loads the coupling set on the whole scene's discs into this
        //  rank's owned discs, and the scene's time and step count
        void takeLoads(const dda::World& whole);

        //- The contact forces of the discs sent, summed per disc from the
        //  World's contacts in key order (the integrator's sums), into
        //  fx_, fy_, ft_
        void sumContactLoads();

        //- Any rank's verdicts, carried by the halo messages
        struct verdicts
        {
            bool far;       //!< a disc moved too far: a new split
            bool failed;    //!< a sub-step failed: every rank stops
            int nFar;       //!< the ranks that found a disc too far
        };

        //- Halo exchange before a sub-step, with every rank's verdicts of
        //  the split check and of its last sub-step (far, failed: this
        //  rank's); any rank's (collective)
        verdicts exchange(bool far, bool failed = false);

        //- Per disc here: owned and touching neither a wall nor a disc of
        //  the bed (*inBed_) in a contact with gN < 0
        std::vector<char> untouched() const;

        //- The energy budget of every rank into scene, and with
        //  wholeScene_ every rank's owned discs and the flight rule's
        //  touching discs (collective); the scene's contacts are dropped.
        //  failed: this rank's last sub-step failed; whether any rank's did
        bool merge(dda::World& scene, label nSub, bool failed = false);

        //- One sub-step of w by h; empty, or why it failed (this rank, the
        //  step, the time; w is then at its state before the step)
        std::string stepOnce(dda::World& w, scalar h);

        //- Why the loads of the sub-step of w by h failed (this rank, the
        //  step, the time), for the verdict of the next exchange
        std::string loadsFailed
        (
            const dda::World& w,
            scalar h,
            const char* why
        ) const;

        //- A disc owned here moved further than its reach since the split
        bool movedTooFar() const;

        //- The states of the owned discs of every rank's w (ids: their
        //  global ids by index in w) into target on the master (collective)
        void gatherStates
        (
            const dda::World& w,
            const std::vector<int>& ids,
            dda::World& target
        ) const;

        //- The states of this rank's owned discs into the whole scene's
        //  (the caller's loads read them there)
        void ownedIntoScene(dda::World& whole) const;

        //- The contacts of which every rank's w owns the first disc (ids:
        //  their global ids by index in w) into target on the master, in
        //  key order (collective), in rounds of a bounded number a rank;
        //  a rank that does not write packs them into its message straight
        //  from w, with no copy besides
        void gatherContacts
        (
            const dda::World& w,
            const std::vector<int>& ids,
            dda::World& target
        ) const;


public:

    //- Strips of the scene at the start over the ranks of this run
    //  (couplingDict: maxImbalance)
    discDecomposition(const bodyScene& scene, const dictionary& couplingDict);


    // Member Functions

        //- The first split, of the whole scene as read (its contacts
        //  included), each rank's World the guard's last good state until
        //  the guard keeps one; before the first fluid step, after
        //  keepLastGood (collective). The whole scene's contacts are
        //  released then (each rank's World holds its discs' ones; the
        //  master gathers them all before it writes). wholeScene: the
        //  coupling reads the whole scene's discs between writes (a bed
        //  tangent not along +-x), so every merge gathers them on every
        //  rank; else the master gathers them before it writes
        //  (completeScene)
        void start(dda::World& whole, bool wholeScene);

        //- Advances scene.world() by dt in nSub sub-steps, every rank its
        //  strip; the energy budget (and with a bed tangent not along +-x
        //  the whole scene's discs) gathered at the end (collective).
        //  beforeStep(h) sets before each sub-step the loads of the discs
        //  this rank owns (owns(i)) in scene.world() from their state, which
        //  is current there for them (the other discs' are stale: their
        //  owners set their loads). inBed: the flight rule's
        //  mask of the bed's discs (BedMembership::inBed), for touching().
        //  afterSplit: after a new split, before beforeStep, sets the loads
        //  of the discs this rank owns now in scene.world() (the caller's
        //  loads of the discs another rank owned are not kept here)
        void advance
        (
            bodyScene& scene,
            scalar dt,
            label nSub,
            const std::function<void(scalar)>& beforeStep,
            const std::vector<char>& inBed,
            const std::function<void()>& afterSplit = {}
        );

        //- Whether this rank owns disc i of the scene (since the last
        //  split; false before the first)
        bool owns(std::size_t i) const
        {
            return i < owner_.size() && owner_[i] == myProc_;
        }

        //- The rank that owns disc i of the scene since the last split
        //  (-1 before the first)
        int owner(std::size_t i) const
        {
            return i < owner_.size() ? owner_[i] : -1;
        }

        //- This rank's World (owned and halo discs, global ids discIds()),
        //  at the scene's time after advance; null before the first split
        const dda::World* heldWorld() const { return world_.get(); }

        //- The bed's envelope of the whole scene into exposure, every rank
        //  its strip's from the discs it holds, the pieces gathered on every
        //  rank (collective). inBed: the mask of the scene's discs (empty:
        //  every disc). False, exposure untouched, before the first split
        //  or for a bed tangent not along +-x (then the caller updates it
        //  from the whole scene); the same answer on every rank. heights:
        //  with the owners' circles, so that exposure.height() is the
        //  whole scene's too (moveBed)
        bool exposure
        (
            dda::Exposure& exposure,
            const std::vector<char>& inBed,
            bool heights = false
        );

        //- The flight rule after dt [s] applied to the scene's membership,
        //  every rank to its owned discs, from the discs and contacts its
        //  World holds; their new states gathered on every rank
        //  (collective). False, membership untouched, before the first
        //  split or for a bed tangent not along +-x (then the caller
        //  applies it over the whole scene with touching())
        bool flightRule(dda::BedMembership& membership, double dt);

        //- The discs' states (unless every merge gathers them) and the
        //  contacts of the scene on the master, before it writes
        //  (collective)
        void completeScene(bodyScene& scene) const;

        //- Whether the last good state is to be kept
        //  (bodyScene::shareGuard)
        void keepLastGood(bool keep) { keepGood_ = keep; }

        //- This rank's World with scene's budget, time and diagnostics
        //  (scene itself before the first split)
        virtual const dda::World& guardView(const dda::World& scene);

        //- world_'s own budget, time and diagnostics back; the view copied
        //  as the last good state when kept
        virtual void guardLooked(bool kept);

        //- The last good state's owned discs and contacts gathered to the
        //  master into scene, its budget, time and diagnostics on every
        //  rank (collective; the same answer on every rank)
        virtual bool restoreLastGood(dda::World& scene);

        //- The global ids of world_'s discs (empty before the first split)
        virtual const std::vector<int>& discIds() const { return local_; }

        //- For the flight rule (BedMembership::update): the discs that, at
        //  the last merge, touch a wall or a disc of the bed (as the rule
        //  marks them from the scene's contacts), as pairs (i, -1)
        const std::vector<std::pair<int, int>>& touching() const
        {
            return touching_;
        }

        //- The per-rank lines of the end of the run
        void summary() const;
};

} // End namespace ddaFoam
} // End namespace Foam

#endif

// ************************************************************************* //
