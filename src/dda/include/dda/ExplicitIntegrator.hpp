#pragma once
// Velocity Verlet (kick-drift-kick), symplectic, second order, over the bodies of a World and
// their contact points.
//
// A scene of discs only takes the specialised path below (its pair list, the SSE2 disc-disc
// narrow phase); a scene with polygons the general one over every body and the contact pass
// (ContactPass.hpp, the narrow phase by shape pair), in the same stage order:
//   1. dt checked against the stable step (below)
//   2. F_n: the contact forces of world.contacts + weights + external loads
//   3. half kick, 4. drift (external work += F_ext . dx)
//   5.-6. contact pass at x_{n+1} with v_{n+1/2} (updateContacts)
//   7. half kick with F_{n+1}
//   8. non-finite state -> restore and throw; else commit contacts, time, energy, diagnostics
// Its stable step takes each free body's stiffest spring: a polygon's contact point can be at
// its bounding radius R from the centroid, so its effective mass for the normal and the
// tangential spring is 1/(1/m + R^2/I) (m/4 for a square), halved when there is any other
// body; a disc's as below. Frictionless polygon impacts conserve energy to O((dt/t_c)^2) (no
// drift): measured in PolygonEnergyTest.
//
// The disc path, one step, in this order:
//   1. stable step: dt checked against it (throws dda::Error when above); the set-up below
//      is redone when the scene changed
//   2. F_n: contact forces of the last step's pass (or of world.contacts, see "Cache")
//      + effective weight + external loads
//   3. half kick  v_{n+1/2} = v_n + dt/2 M^-1 F_n
//   4. drift      x_{n+1}   = x_n + dt v_{n+1/2}      (external work += F_ext . dx)
//   5. pair list: rebuilt (BroadPhase at x_{n+1}, history carried over by key) when some disc
//      has moved more than half the skin since the last build
//   6. the pass over the pairs at x_{n+1} with v_{n+1/2}, in key order, block by block of
//      pairBlock pairs:
//      6a. gaps and normals of the block's pairs (NarrowPhase.hpp; two pairs per SSE2
//          instruction), those of the pairs that touch or touched into a scratch of one
//          block (it stays in cache)
//      6b. over the scratch, in pair order; two contacts per SSE2 instruction where both are
//          disc pairs that touched already (the scalar law lane by lane: bit-identical), the
//          others one by one:
//          the law (penaltyCoulomb, PenaltyCoulombContact.hpp) with g_T += v_t,{n+1/2} dt and
//          the damping with v_n,{n+1/2} as in ContactPass.hpp, energy-budget terms, F_{n+1}
//          summed, the history (g_T, g_N, f_N, slipping) updated in place. The damping
//          work counts the part-steps in which a contact closes (from its gap at x_n) or
//          opens (to its gap at x_{n+1}): the budget is second order in dt
//   7. half kick  v_{n+1}   = v_{n+1/2} + dt/2 M^-1 F_{n+1} (on one thread each disc's
//      right after the block of 6 that completes its pairs, while its state is in cache)
//   8. non-finite state -> throw, the world still in its state before the step (stages 3 - 7
//      work on the integrator's own arrays; a non-finite half step stops after 4, before
//      the pairs' history changes); else commit: time, energy budget, diagnostics, the
//      discs' state and world.contacts, both deferred to the integrator (DiscVector::defer,
//      DiscVector.hpp; ContactVector::defer, Contact.hpp). The discs' state stays in the
//      integrator's arrays (two of them: the state at the step's start and the one the step
//      writes, swapped at the next step) and is written into world.discs when someone reads
//      it; the next step starts from those arrays and from the loads it read last, unless
//      world.discs has a new version (a non-const access: loads written, a disc moved, the
//      vector assigned), when it reads the records again, loads included. (A periodic
//      scene writes the discs at the commit: the wrap into the period moves them.)
//      The contacts:
//      the records are written from the pair list, the touching flags and the positions of
//      the step's end when someone reads them (an output, the guard's scan, another
//      integrator, a copy of the World), bit for bit those the pass evaluated, and never
//      while nobody does. The integrator fills them before it steps another World, sets
//      up again, or is destroyed.
//
// Threads (dda/Threads.hpp): stages 3 - 8 run in one parallel region on T threads, the
// stages separated by a ThreadBarrier (when the pair list is rebuilt, the region ends after
// 4 and a second one runs 6 - 8), each thread taking whole fixed-size blocks of discs or
// pairs. In 6 each pair writes its forces into its own slot; at stage 7 each disc sums its
// pairs' slots in increasing pair index, the order in which the one-thread pass adds them
// (there: per disc as it goes, no slots). The step's sums are formed per block and then over
// the blocks in order, so nothing depends on T: the output is bit-identical for every T, and
// so is the trajectory to the serial step's. At a pair-list build the broad phase's disc
// queries run on the threads too (BroadPhase.cpp), and so do the carrying over of the
// history and the ownership (below).
//
// Cache (what does not change from step to step, computed once per scene): the stable step,
// inverse masses, effective weights, damping coefficients of the pairs, and the pair list, a
// Verlet list of the broad phase's candidates (boxes inflated by h = broadPhaseMargin d_max/2,
// BroadPhase.hpp), each pair (its two disc indices: all that 6a streams) with its history
// (g_T and its last g_N, f_N, f_T, and c) in an array of its own, updated in place and read
// by 6b only for the pairs that touch or touched. The list is complete while no disc has moved more than h since it was built: checked
// every step (discs moved between steps by the caller included). Pairs are kept sorted by key,
// so forces sum in the same order however old the list is: a run continued from a restart
// (which rebuilds the list from world.contacts) repeats the uninterrupted one to round-off.
// world.discs and world.contacts (filled when read) stay the complete state; the cache is
// used only while the world is the one this integrator left at its last step (same World
// object, step count and contact list version, same settings, models, walls and number of
// discs) and rebuilt otherwise. world.time is not part of it (no stage reads it): a caller may set it between
// steps, as ddaPisoFoam does to put the sum of its sub-steps on the fluid's time. Changing
// a disc's d, rho, fixed, halo, mass, inertia or volume in place between steps is not seen: call
// sceneChanged() after doing so.
//
// Stable step: for a linear spring k between effective mass m_eff (with damping ratio zeta)
// central differences are stable for dt < 2/omega (sqrt(1 + zeta^2) - zeta),
// omega = sqrt(k/m_eff). The stiffest contact is taken as
//   normal:     kn with m_eff = m_min/2 (two free discs of the smallest mass)
//   tangential: kt with m_eff = 1/(2 (1/m + r^2/I)) (contact points of two discs, which
//               also spin: m/7 for spheres, m/6 for cylinders)
//   with a single disc (walls only) m_eff is not halved; without walls it is +infinity
// A disc in a packing has up to 6 contacts, which raises the highest frequency over the pair
// value: hence the safety factor (default 0.3). Measured on the 253-disc resting pile of
// RestingPileTest (kn = kt = 1e6): frictionless and undamped it turns unstable between 0.4 and
// 0.5 of the pair critical step, with friction and damping (zeta = 0.3) between 0.5 and 0.7.

#include "dda/BroadPhase.hpp"
#include "dda/Integrator.hpp"
#include "dda/NarrowPhase.hpp"
#include "dda/PenaltyCoulombContact.hpp"
#include "dda/Threads.hpp"

#include <algorithm>
#include <cstddef>
#include <vector>

namespace dda {

struct ExplicitSettings
{
    double safetyFactor = 0.3;  //!< allowed dt = safetyFactor * critical step [-], in (0, 1]
};

//! Critical step [s] of the stiffest contact of world (see above), without safety factor;
//! +infinity when no body is free.
double explicitCriticalStep(const World& world);

class ExplicitIntegrator : public Integrator, private ContactSource, private DiscSource
{
public:
    explicit ExplicitIntegrator(ExplicitSettings settings = {});
    //! Fills the discs' state and the contacts of the world it left, if still owed.
    ~ExplicitIntegrator() override;
    ExplicitIntegrator(const ExplicitIntegrator&) = delete;
    ExplicitIntegrator& operator=(const ExplicitIntegrator&) = delete;

    StepReport step(World& world, double dt) override;
    const char* name() const override { return "explicit"; }

    //! Largest dt [s] step() accepts for world: safetyFactor * explicitCriticalStep(world).
    double stableStep(const World& world) const override;
    std::string stableStepBasis(const World& world) const override;

    const ExplicitSettings& settings() const { return settings_; }

    //! Drops the cache (see above): the next step sets up again from world.discs and
    //! world.contacts.
    void sceneChanged() { sceneValid_ = false; continuing_ = false; }

    //! Pair-list builds since construction (diagnostics, benchmarks).
    long pairListBuilds() const { return builds_; }

    //! Splits of the pass between the threads redone on one pair list since construction,
    //! because its contacts changed (diagnostics, tests)
    long passSplits() const { return passSplits_; }

    //! The contact forces the second half kick of the last step added to disc a (Integrator.hpp)
    bool lastContactLoad(const World& world, std::size_t a, double& fx, double& fy,
                         double& torque) const override;

    //! The instructions the disc path's contact pass (6a gaps, 6b law) takes its common
    //! pairs with: "avx2" (four per instruction), "sse2" (two) or "scalar" (a build with
    //! -DDDA_EXPLICIT_SCALAR, or not for x86-64), every one bit-identical to the scalar
    //! operations. Chosen at construction: the environment variable DDA_SIMD (sse2 or avx2)
    //! if set, else avx2 when the CPU has it (a build for x86-64 runs on any such CPU).
    const char* lawLanes() const;

private:
    //! A candidate pair of the Verlet list: what stage 6a streams over every pair (8 bytes;
    //! the wall flag is the sign of k). Its history is a record of its own (History, at the
    //! same index), read only by pairs that touch or touched at the last evaluation.
    struct Pair
    {
        int i = 0;   //!< disc index
        int k = 0;   //!< disc index (> i), or ~(wall index) < 0 for a wall
        bool wall() const { return k < 0; }
        int other() const { return k < 0 ? ~k : k; }   //!< disc or wall index
        std::uint64_t key() const { return Contact::makeKey(i, other(), wall()); }
    };
    //! A pair's values of its last evaluation, all 0 but c while the pair is not in contact
    //! (32 bytes). With the pair, touching_ and the discs' positions it is the contact
    //! record of world.contacts (fillContacts): n, l_i, l_k from the positions, f_T = kt g_T.
    struct History
    {
        double c  = 0.0;   //!< damping coefficient [N s/m]
        double gT = 0.0;   //!< tangential elongation [m] (the force is kt g_T)
        double gN = 0.0;   //!< gap [m]
        double fN = 0.0;   //!< normal force [N] (its damping part is f_N + kn g_N)
    };

    //! What the scene's cache depends on, besides the per-disc properties.
    struct SceneKey
    {
        const World* world = nullptr;
        std::size_t discs = 0;
        std::vector<double> walls;   // x0 y0 x1 y1 per wall
        SceneSettings settings;      // (fluid and contact law included)
        ActiveModels models;
        double largestDiameter = 0.0;
        bool matches(const World& w) const;
    };

    void setUpScene(const World& world);
    void sumContactForces(const World& world);
    double buildPairList(const World& world);
    //! The geometry at x_{n+1} of a pair 6b evaluates (it touches now or did at its last
    //! evaluation), from stage 6a to 6b (NarrowPhase.hpp), with the pair's index q and
    //! whether it is the common case (a disc-disc pair that touches now and did at its last
    //! evaluation: 6b's two-lane law takes it; a new contact's damping work needs its gap
    //! at x_n, gapAtStart), as tag = 2 q + common. li, lk: set for a wall pair only (a disc
    //! pair's lever arms r + g_N/2 are formed in 6b from the radii)
    struct Gap
    {
        double gN, nx, ny, li, lk;
        std::size_t tag;
        std::size_t q() const { return tag >> 1; }
        static std::size_t tagOf(std::size_t q, bool common) { return 2*q + common; }
    };
    //! Stage 6a: gap and normal of the pairs [q0, q1) (at most pairBlock) at the bodies'
    //! positions, written into the slots from slot on (kept, the count returned, for the
    //! pairs that touch or touched: those 6b evaluates, in pair order; touching_ per pair);
    //! periodic: disc pairs through their nearest image.
    template<bool periodic>
    std::size_t gapPass(const World& world, std::size_t q0, std::size_t q1, Gap* slot);
    bool continuing(const World& world) const;
    //! Before anything of the last step's state is overwritten: the world it left gets its
    //! contacts unless this step continues it.
    void settleDeferred(const World& world);
    // ContactSource: world.contacts from the pair list, touching_ and the positions
    void fillContacts(std::vector<Contact>& out) override;
    void contactsReleased(const ContactVector* list) override;
    // DiscSource: the discs' state from the arrays of the last commit
    void fillDiscs(std::vector<Disc>& out) override;
    void discsReleased(const DiscVector* list) override;
    //! Before stage 3: whether the step starts from the integrator's arrays (fromBodies_)
    //! or from world.discs (filled first), and the arrays swapped accordingly
    void chooseStart(const World& world);

    //! What a step sums, committed at stage 8 [J]
    struct StepSums
    {
        double externalWork = 0.0, frictionDissipation = 0.0, dampingDissipation = 0.0;
        double elasticN = 0.0, elasticT = 0.0, kinetic = 0.0, gravitational = 0.0;
        double overlap = 0.0;   //!< largest -g_N/min(d_i, d_k) [-]
    };
    struct Body;
    // the stages of a step, in the order above (ExplicitIntegrator.cpp)
    void checkStep(const World& world, double dt);
    //! Throws the message that refuses dt (not > 0, or above dtMax)
    [[noreturn]] void refuseStep(const World& world, double dt, double dtMax) const;
    bool startForces(World& world);
    void prepareRegion(const World& world);
    static bool allOf(const std::vector<char>& flags, int T);
    static double sumBlocks(const std::vector<double>& sums, std::size_t stride, std::size_t offset);
    void kickDriftPart(const World& world, double dt, int t, int T);
    //! (from the arrays or from the records; with the external loads or without: all +0,
    //! the load then the weight alone, taken from constants_ instead of load_)
    //! (inlined into each caller, so that the AVX2 twin compiles it for AVX2)
    template<bool fromBodies, bool ext>
    [[gnu::always_inline]] void kickDrift(const World& world, double dt, int t, int T);
    //! kickDrift compiled for AVX2 (taken when simd_ is avx2)
    template<bool fromBodies, bool ext>
    void kickDriftAvx2(const World& world, double dt, int t, int T);
    void passKickCommitPart(World& world, double dt, int t, int T);
    //! What 6a reads, as local pointers (the slot stores cannot alias them)
    struct GapPass
    {
        const char* touching;
        const Pair* pairs;
        const Body* b;
        const Wall* walls;
        double periodL;   //!< [m], 0 without a period
    };
    GapPass gapArrays(const World& world) const;
    template<bool periodic>
    static std::size_t gapOne(const GapPass& a, std::size_t q, Gap* slot, std::size_t m);
    //! gapPass without a period in AVX2 registers, four disc-disc pairs at a time
    std::size_t gapPassAvx2(const World& world, std::size_t q0, std::size_t q1, Gap* slot);
    static std::size_t gapTwo(std::size_t q, const Pair* pairs, const Body* b, Gap* slot,
                              std::size_t m, const char* touching);
    static std::size_t gapFour(std::size_t q, const Pair* pairs, const Body* b, Gap* slot,
                               std::size_t m, const char* touching);
    void contactPassPart(const World& world, double dt, int t, int T);
    void passSums(StepSums& sums) const;
    //! How the law pass hands each pair's forces to its discs: into the pair's slot (summed
    //! per disc at stage 7), straight into the discs' sums (one thread), or straight into the
    //! sums of the discs the thread owns and into the slot for the others (several threads,
    //! ownership built for their number: buildOwnership)
    enum class ForceSum { slots, direct, owned };
    //! (the slots [slot, slot + m) of stage 6a)
    template<bool damping, bool friction, ForceSum sum, bool halos>
    void lawPairs(const World& world, double dt, std::size_t blk, const Gap* slot,
                  std::size_t m);
    template<ForceSum sum, bool halos>
    void lawModels(const World& world, double dt, std::size_t blk, const Gap* slot,
                   std::size_t m);
    template<ForceSum sum>
    void lawBlock(const World& world, double dt, std::size_t blk, const Gap* slot,
                  std::size_t m);
    void buildGatherLists();
    void buildOwnership(int T);
    struct Load;
    struct PairForce;
    //! What the law pass reads: copies of the settings, the step, the arrays
    struct LawPass
    {
        ContactSettings law;
        ActiveModels active;
        double kn, kt, dt;   //!< [N/m], [N/m], [s]
        const Body* b;
        PairForce* f;   //!< per pair (the pass on several threads), and/or
        Load* fc;       //!< per disc, summed in the pass (on one thread; owned discs)
        const char* own;   //!< per pair: ownI, ownK, needsSlot (ForceSum::owned)
        char* touching;    //!< per pair: the flags the pass writes
        const Pair* pairs;
        History* history;
    };
    //! What it sums [J], and the largest overlap ratio [-]
    struct LawSums { double friction, damping, elasticN, elasticT, overlap; };
    template<bool damping, bool friction>
    LawPass lawPass(const World& world, double dt);
    //! (one slot through the scalar law, among the slots taken in lanes)
    template<bool damping, bool friction, ForceSum sum, bool halos>
    void lawOne(const World& world, const Gap& c, const LawPass& k, LawSums& s,
                LawSums& owners) const;
    template<bool halos>
    void lawBlockSums(std::size_t blk, LawSums s, const LawSums& owners);
    template<bool damping>
    void pairOpened(const World& world, const Pair& p, History& h, const LawPass& k,
                    LawSums& s) const;
    //! (returns the pair's touching_ flag: touchingFlag, plus slippingFlag when capped)
    template<bool damping, bool friction, ForceSum sum>
    char contactLaw(const World& world, const Pair& p, History& h, const Gap& c,
                    std::size_t q, const LawPass& k, LawSums& s) const;
    //! Two touching disc-disc pairs that touched already (slots c0, c1 in this order), one
    //! SSE2 instruction for both: contactLaw's operations lane by lane, bit-identical
    //! (the law's constants in both lanes, ExplicitIntegrator.cpp)
    struct LawLanes;
    template<bool damping, bool friction, ForceSum sum>
    void contactLawTwo(const Gap& c0, const Gap& c1, const LawPass& k, const LawLanes& c,
                       LawSums& s);
    //! The contact pass's instructions (lawLanes)
    enum class LawSimd { scalar, sse2, avx2 };
    //! DDA_SIMD, else the widest the CPU runs (throws dda::Error for a value not known or
    //! not run by this CPU)
    static LawSimd chosenLawSimd();
    LawSimd simd_ = chosenLawSimd();
    //! lawPairs on the AVX2 path: four common slots in a row through contactLawFour
    template<bool damping, bool friction, ForceSum sum, bool halos>
    void lawPairsAvx2(const World& world, double dt, std::size_t blk, const Gap* slot,
                      std::size_t m);
    //! contactLawTwo for four such pairs (slots c[0] - c[3]) in AVX2 registers: compiled for
    //! AVX2 alone (the library stays generic x86-64), run only on a CPU that has it
    struct LawLanes4;
    template<bool damping, bool friction, ForceSum sum>
    void contactLawFour(const Gap* c, const LawPass& k, const LawLanes4& l, const Pair* pairs,
                        History* history, char* touching, LawSums& s);
    //! F_{n+1} of pair q (on i: fx, fy, ti; on k: -fx, -fy, tk) handed to its discs
    template<ForceSum sum>
    static void addPairForce(const LawPass& k, std::size_t q, int i, int o, bool wall,
                             double fx, double fy, double ti, double tk);
    //! The overlap ratio -g_N/dRef into s.overlap (divided only when it grows)
    static void addOverlap(double gN, double dRef, LawSums& s)
    {
        if (-gN > s.overlap*dRef) s.overlap = std::max(s.overlap, -gN/dRef);
    }
    //! touching_ per pair: g_N < 0 at the last evaluation (touchingFlag; at a pair-list
    //! build: the history's g_N is not 0, the pair came so from world.contacts), with it
    //! capped (slippingFlag). 6a gives a slot to the pairs whose flags are not 0 as well as to
    //! those that touch now, so that 6b reads the history of no other pair.
    static constexpr char touchingFlag = 1, slippingFlag = 2;
    double gapAtEnd(const World& world, int i, int k, bool wall) const;
    double gapAtStart(const World& world, int i, int k, bool wall) const;
    void gatherKickPart(double dt, int t, int T);
    //! (weightOnly: the load is the weight alone, kd's, not load_'s: see kickDrift)
    template<bool weightOnly>
    [[gnu::always_inline]] void gatherKick(double dt, int t, int T);
    //! gatherKick compiled for AVX2 (taken when simd_ is avx2)
    template<bool weightOnly>
    void gatherKickAvx2(double dt, int t, int T);
    //! Where stage 7 on one thread stands, run block by block with the pass: the next disc,
    //! its block's sums so far [J], whether all kicked discs are finite
    struct KickCursor
    {
        std::size_t next = 0;
        double kinetic = 0.0, gravitational = 0.0;
        bool ok = true;
    };
    template<bool weightOnly>
    void kickSummed(double dt, std::size_t a1, KickCursor& cursor);
    //! kickSummed's loop, and the loop compiled for AVX2 (taken when simd_ is avx2)
    template<bool weightOnly>
    [[gnu::always_inline]] void kickSummedLoop(double dt, std::size_t a1, KickCursor& cursor);
    template<bool weightOnly>
    void kickSummedAvx2(double dt, std::size_t a1, KickCursor& cursor);
    template<bool weightOnly>
    bool kickDisc(std::size_t a, const Load& f, double h, double& kinetic,
                  double& gravitational);
    void commitDiscsPart(World& world, int t, int T) const;
    void commit(World& world, double dt, const StepSums& sums);
    [[noreturn]] void throwNonFinite(const World& world, double dt);

    //! The general path (scenes with polygons, ExplicitBodiesStep.cpp)
    StepReport stepBodies(World& world, double dt);
    struct Kinematics { double x, y, theta, vx, vy, omega; };
    void backUpBodies(const World& world);
    [[noreturn]] void restoreBodiesAndThrow(World& world, double dt);
    DiscForces discForces_, polygonForces_;
    std::vector<Kinematics> discBackup_, polygonBackup_;

    ExplicitSettings settings_;

    // scene (stage 1)
    SceneKey            scene_;
    bool                sceneValid_ = false;
    double              stableStep_ = 0.0;
    //! Per disc, read together by the kick loops (one stream, not four); the masses, read by
    //! the second kick's energy sums only, in an array of their own, and 1/m in Body's line
    //! (so the first kick reads 24 bytes a disc here). Fixed discs: all 0 (they neither move
    //! nor add kinetic or gravitational energy).
    struct DiscConstants
    {
        double invI = 0.0;                    //!< [1/(kg m^2)]
        double weightX = 0.0, weightY = 0.0;  //!< effective weight [N]
    };
    struct Masses { double mass = 0.0, inertia = 0.0; };   //!< [kg], [kg m^2]
    struct Load { double x = 0.0, y = 0.0, t = 0.0; };   //!< force [N] and torque [N m]
    struct Point { double x = 0.0, y = 0.0; };          //!< [m]
    //! State of a disc inside a step (stages 3 - 7) with its radius: one cache line, so that
    //! the pair loops' gathers of i and k and the disc loops each touch one line per disc.
    //! r and invM are constants of the scene, set in bodies_ and start_ alike and never
    //! written by a step; invM fills the line's last 8 bytes, which the kicks load anyway.
    struct alignas(64) Body
    {
        double x = 0.0, y = 0.0, vx = 0.0, vy = 0.0, w = 0.0;   //!< [m], [m/s], [rad/s]
        double r = 0.0;                                          //!< radius [m]
        double theta = 0.0;                                      //!< [rad]
        double invM = 0.0;                                       //!< [1/kg], 0 when fixed
    };
    std::vector<DiscConstants> constants_;
    std::vector<Masses> masses_;
    std::vector<char>   fixed_;
    //! Disc::halo per disc, filled only when the scene has halo discs (anyHalo_)
    std::vector<char>   halo_;
    bool anyHalo_ = false;

    // state inside a step (stages 3 - 7) and the forces and loads per disc
    std::vector<Body>   bodies_;
    //! the state at the step's start x_n, v_n when the step starts from the arrays (the last
    //! step's bodies_, swapped in); radii in both
    std::vector<Body>   start_;
    //! the external loads extFx, extFy, extTorque of world.discs as last read; anyExt_:
    //! some is not 0 (else the external work is 0 and the kick leaves it out)
    std::vector<Load>   ext_;
    bool                anyExt_ = true;
    std::vector<char>   extSeen_;   // per thread: a load not 0 among its discs
    std::vector<double> x_, y_;          // centres for the broad phase (pair-list builds)
    std::vector<Load>   contactForce_;   // contact forces and torques of the pass
    std::vector<Load>   load_;           // weight + external loads of the step

    // Threads (Threads.hpp): the pair loops write each pair's forces into its own slot of
    // pairForce_; each disc then sums its pairs' slots in the order of gather_ (its pairs in
    // increasing pair index, as the serial sum over the pairs adds them); the step's sums
    // are formed per fixed block of pairs or discs, then over the blocks in order.
    static constexpr std::size_t pairBlock = 1024, discBlock = 512;
    //! force [N] on i, torques [N m] on i and on k of one touching pair (on k: -x, -y)
    struct PairForce { double x = 0.0, y = 0.0, ti = 0.0, tk = 0.0; };
    std::vector<PairForce>     pairForce_;
    std::vector<std::uint32_t> gatherStart_;   // per disc, into gather_ (n + 1)
    std::vector<std::uint32_t> gather_;        // 2 q + 1 when the disc is the pair's k
    bool gatherBuilt_ = false;                 // gather lists of the current pair list
    //! Ownership (ForceSum::owned): a disc all of whose pairs lie in one thread's share of
    //! the pass is that thread's, which sums its forces in the pass in increasing pair index
    //! (the serial order) instead of through the slots; only the other discs (those whose
    //! pairs straddle two shares, and those without pairs) are gathered from the slots.
    static constexpr char ownI = 1, ownK = 2, needsSlot = 4;
    std::vector<int>           owner_;         // per disc: its thread, or -1
    std::vector<char>          pairOwned_;     // per pair: ownI | ownK | needsSlot
    std::vector<char>          blockOwned_;    // per block of pairs: no pair needs a slot
    std::vector<std::size_t>   ownedFirst_, ownedLast_;   // per thread: its discs within
    int                        ownedThreads_ = 0;         // T of owner_ (0: not built)
    //! The pass's split (ForceSum::owned): thread t takes the blocks of pairs
    //! [passFirst_[t], passFirst_[t + 1]), chosen so that their estimated cost (passCost)
    //! is even. Which thread takes a block changes no sum (every block sums on its own).
    std::vector<std::size_t>   passFirst_;
    //! per block of pairs: the slots of its last 6a (the pairs 6b evaluated), the estimate
    //! of its 6b's cost in the next step
    std::vector<std::uint32_t> blockSlots_;
    long                       passesSinceSplit_ = 0;     // passes on the current split
    long                       passSplits_ = 0;
    //! Thread t's blocks of pairs in the pass on T threads
    std::pair<std::size_t, std::size_t> passShare(int t, int T) const;
    //! The estimated cost of the pass's block blk [instructions] (ExplicitIntegrator.cpp)
    double passCost(std::size_t blk) const;
    //! A split of the pass's blocks for T threads (T + 1 firsts) whose shares' passCost is as
    //! even as whole blocks allow, and the largest share's cost of a split
    std::vector<std::size_t> evenSplit(int T) const;
    double largestShare(const std::vector<std::size_t>& split) const;
    //! Whether the last pass's slots make an even split cheaper than the current one by
    //! enough to pay for a new ownership (buildOwnership)
    bool splitWorthRedoing(int T) const;
    std::vector<LawSums>       lawSums_;       // per block of pairs
    std::vector<double>        workSums_;      // per block of discs: external work
    std::vector<double>        energySums_;    // per block of discs: kinetic, gravitational
    std::vector<double>        moved_;         // per thread: largest displacement^2 [m^2]
    std::vector<char>          kickFinite_, gatherFinite_;   // per thread
    int                        regionThreads_ = 1;           // T of the last region
    ThreadBarrier              barrier_;
    //! per thread: the geometry of one block's touching pairs (6a -> 6b, in cache)
    std::vector<std::vector<Gap>> gapScratch_;
    bool                       summedInPass_ = false;    // 6b on one thread summed F_{n+1}
    bool                       ownedInPass_ = false;     // 6b summed the owned discs' F_{n+1}

    // pair list (stage 5) and where the discs were when it was built
    std::vector<Pair>          pairs_, oldPairs_;
    std::vector<History>       history_, oldHistory_;   // of pairs_, oldPairs_
    std::vector<CandidatePair> candidates_;
    std::vector<char>          touching_;   // of the pairs: the flags above
    std::vector<Point>         built_;   // x, y of the discs at the last build
    BroadPhase                 broadPhase_;
    long                       builds_ = 0;

    // the world as this integrator left it: cache and contact forces valid for it
    bool               continuing_ = false;
    const World*       lastWorld_ = nullptr;
    long               lastSteps_ = 0;
    std::uint64_t      lastContactsVersion_ = 0;
    //! its world.contacts while they are owed (filled from the pairs when read)
    ContactVector*     deferred_ = nullptr;
    //! bodies_ holds the positions of the deferred contacts (else world.discs does: a step
    //! that failed after its drift)
    bool               bodiesAtEnd_ = false;
    //! its world.discs while their state is owed (filled from the arrays when read)
    DiscVector*        deferredDiscs_ = nullptr;
    //! the last commit left the state in the arrays (else in world.discs: periodic scenes)
    bool               stateInBodies_ = false;
    //! the state of the last commit is in start_ (swapped there by a step that then failed,
    //! or that runs now), else in bodies_
    bool               committedInStart_ = false;
    //! this step's kick reads start_ and ext_ (else world.discs)
    bool               fromBodies_ = false;
    std::uint64_t      lastDiscsVersion_ = 0;
    //! where a periodic scene's stage 8 writes the discs (world.discs, nullptr otherwise)
    Disc*              commitTo_ = nullptr;

    ContactList next_;   // the general path's new contacts (ExplicitBodiesStep.cpp)
};

} // namespace dda
