#pragma once
// Blow-up guard: checked by the caller after each step,
// it says whether the World is still a trustworthy solution and, when not, what went wrong and
// what to change. It never modifies the World; it can keep a copy of the last state that
// passed (keepLastGood) for the caller to write out or restart from.
//
// Checks, in this order (the first that fails is reported):
//   1. finite    every state and load of every disc and polygon (x, y, theta, vx, vy, omega,
//                extFx, extFy, extTorque), every energy term of the budget, every contact's gN,
//                gT, fN, fT
//   2. overlap   world.diagnostics.largestOverlapRatio = max over contacts of -g_N/min(d_i, d_k)
//                (walls: -g_N/d_i), and largestPolygonOverlapRatio (the smaller size 2 R or d)
//                <= maxOverlap
//   3. energy    the budget's conserved total (EnergyBudget.hpp: kinetic + gravitational +
//                elastic + dissipated - external work) may not grow:
//                    total(now) - total(reference) <= maxEnergyGrowth * scale
//                Only growth is checked: every integrator here may lose energy numerically
//                (explicit: O(dt^2) at contact closing and opening), but energy created from
//                nothing is the signature of an unstable or inconsistent step.
//
// Energy scale. The total has an arbitrary zero (gravitational potential), so growth is measured
// against a scale of the scene's physically relevant energy:
//     scale = energyScale                                    when energyScale > 0, else
//     scale = K_0 + E_el,0 + sum over free bodies of |W_eff,i| d_i + |W_ext(t) - W_ext,0|
// (d_i of a polygon: 2 R_i, its bounding circle's diameter)
// (kinetic and elastic energy at the reference, the work needed to lift every grain by its own
// diameter against its effective weight - buoyancy included -, and the external work done
// since the reference), floored at 1/2 kn (1e-6 d_max)^2 so that a scene at rest without
// gravity still has a positive scale. For a resting bed, maxEnergyGrowth = 1e-3 means "as if
// the bed had been lifted by 1e-3 d out of nothing"; for a collision without gravity it is
// 1e-3 of the impact energy.
//
// Two ways to use it:
//     dda::StabilityGuard guard(settings);
//     guard.reset(world);                          // reference: the start (or a restart)
//     for (...) {
//         integrator.step(world, dt);              // throws dda::Error itself on its own checks
//         dda::GuardVerdict v = guard.observe(world);
//         if (!v) { /* write guard.lastGood(), stop with v.message */ }
//     }
// or, stateless, one step at a time (energy growth over that step only):
//     dda::GuardVerdict v = guard.check(before, after);
//
// Cost and cadence (checkInterval = k). Every call checks what costs nothing: the budget's terms
// and the time finite, the overlap ratio finite and below maxOverlap, the energy growth. Those
// carry every failure of the state within the step that makes it: a non-finite position,
// velocity, load or contact force enters the kinetic energy, the gravitational energy or the
// external work (F . v) of that step. The complete scan of check 1 (every disc and contact) and
// the copy of the last good state cost together 29 % (1,035 discs) to 43 % (5,050) of an
// explicit step (guardEnergyCostBench); they are made every k-th call that keeps, and whenever
// the caller asks (full = true, e.g. before it writes the state): with k = 100 they cost
// 0.3 - 0.4 % of a step, the per-call checks 0.02 %. The last good state is then the
// last state that passed a complete scan, at most k kept calls old. k = 1 (the default) scans
// and keeps at every call.
// For large scenes keepLastGood may be off (the caller's last written state is then its last
// good state): the copy doubles the World's memory. A caller that advances in sub-steps keeps
// once per outer step: observe(w, false) inside it; one whose sub-steps are taken elsewhere
// (a World shared out over ranks) calls observe(w, true, false, nSub) once after them.

#include "dda/World.hpp"

#include <optional>
#include <string>
#include <vector>

namespace dda {

struct GuardSettings
{
    //! Largest growth of the budget's total since the reference, as a fraction of the energy
    //! scale [-]; <= 0 disables the energy check. The default sits above what velocity Verlet
    //! does at the steps it accepts (safety factor 0.3): its energy error is bounded but not
    //! small inside a stiff contact, ~ (dt/dtCrit)^2 of the impact energy (measured on the
    //! binary impact of docs/accuracy.md: 8.2e-2 during the contact, 1.7e-2 after it, at
    //! 0.3 dtCrit); an instability passes it within a few steps of taking off. For
    //! energyConsistent (conserves the total to its Newton tolerance) 1e-6 is a sharp check.
    double maxEnergyGrowth = 0.1;
    //! Largest overlap -g_N / min(d_i, d_k) of any contact [-]; <= 0 disables the check.
    double maxOverlap = 0.1;
    //! Check for NaN / Inf (always recommended).
    bool checkFinite = true;
    //! Energy scale [J] (cylinder: [J/m]); <= 0: automatic (see the file comment).
    double energyScale = 0.0;
    //! Keep a copy of the last World that passed observe() (lastGood()).
    bool keepLastGood = true;
    //! Complete scans (check 1 over every disc and contact) and copies of the last good state
    //! happen at every checkInterval-th call of observe() that keeps (see the file comment);
    //! the other calls check the budget, the time and the overlap only. >= 1.
    int checkInterval = 1;
    //! Name of the integrator that advances the World ("explicit", "energyConsistent"), for
    //! the advice in the messages; empty: both kinds of advice.
    std::string integrator;
};

enum class GuardFailure { none, nonFinite, overlap, energyGrowth };

//! "none" / "nonFinite" / "overlap" / "energyGrowth"
const char* toString(GuardFailure failure);

struct GuardVerdict
{
    GuardFailure failure = GuardFailure::none;
    double value = 0.0;      //!< the checked quantity (overlap ratio, relative growth; NaN/Inf)
    double limit = 0.0;      //!< its limit
    double time = 0.0;       //!< world time of the failing state [s]
    std::string message;     //!< empty when ok; else what went wrong and what to change

    bool ok() const { return failure == GuardFailure::none; }
    explicit operator bool() const { return ok(); }
};

class StabilityGuard
{
public:
    //! Throws dda::Error for non-finite settings or checkInterval < 1.
    explicit StabilityGuard(GuardSettings settings = {});

    //! Takes world as the reference of the energy check (and as the last good state).
    void reset(const World& world);

    //! Checks world against the reference (reset() on the first call if never called).
    //! Passing: becomes the last good state (keepLastGood and keep). Failing: the reference and
    //! the last good state are left as they were, so the caller can stop and restore.
    //! keep = false checks without the copy: a caller that advances in sub-steps can keep the
    //! state at the end of its outer step only (the copy is a pass over all discs and contacts,
    //! about as dear as the check itself).
    //! full = true: the complete scan now, whatever checkInterval says (before the caller
    //! writes the state); a passing full call that keeps also becomes the last good state.
    //! steps: the steps this call looks back over (>= 1; a caller that advanced the World
    //! elsewhere by several steps and calls once for them), counted towards checkInterval as
    //! that many calls, so that the scans fall where one call per step puts them.
    GuardVerdict observe(const World& world, bool keep = true, bool full = false,
                         int steps = 1);

    //! Calls (steps, see observe) since the last complete scan (0 right after one).
    int callsSinceScan() const { return sinceScan_; }

    //! Stateless: checks after, with the energy growth measured from before (one step, or any
    //! two states of the same scene), the scale computed from before.
    GuardVerdict check(const World& before, const World& after) const;

    //! Energy scale [J] of world taken as a reference (see the file comment).
    double energyScale(const World& world) const;

    //! The last World that passed observe() (or the reference); nullopt before reset() or
    //! without keepLastGood.
    const std::optional<World>& lastGood() const { return lastGood_; }

    //! Time of the last good state [s] (reference time before any passing call).
    double lastGoodTime() const { return lastGoodTime_; }

    const GuardSettings& settings() const { return settings_; }

    //! Stops keeping copies and frees the one it holds: for a caller that keeps the last good
    //! state itself (a World shared out over processes, each keeping its own part of the
    //! state its guard passed). The reference and the cadence stay as they are.
    void dropLastGood();

    //! The numbers the messages give the World's discs: disc a is ids[a] (a World that is a
    //! part of a larger scene: the discs' numbers there); nullptr or empty: their index. Not
    //! owned: it must outlive the calls that use it.
    void nameDiscs(const std::vector<int>* ids) { discIds_ = ids; }

private:
    struct Reference
    {
        double total = 0.0;         //!< budget total [J]
        double scale = 0.0;         //!< energy scale without the external work [J]
        double externalWork = 0.0;  //!< budget external work [J]
        double time = 0.0;          //!< [s]
    };

    Reference referenceOf(const World& world) const;
    //! scan: the complete finite check over every disc and contact; else the budget only
    GuardVerdict evaluate(const Reference& ref, const World& world, double dt,
                          bool scan = true) const;

    GuardSettings settings_;
    bool started_ = false;
    Reference ref_;
    double lastTime_ = 0.0;
    double lastGoodTime_ = 0.0;
    int sinceScan_ = 0;
    std::optional<World> lastGood_;
    const std::vector<int>* discIds_ = nullptr;
};

} // namespace dda
