#pragma once
// The implicit energy-consistent integrator of the paper's section 3.2.2 (reference [1]:
// Bravo, Perez-Aparicio & Laursen 2010) as physics.md fixes it ("Time integration",
// "The discrete-gradient contact force", "Friction and DDA's own practice").
//
// One integrator for scenes of discs, of convex polygons and of both. Unknowns: q_{n+1} =
// (x, y, theta) of every free disc, then of every free polygon (fixed bodies and walls do not
// move). Implicit midpoint structure
//     q_{n+1} - q_n = dt v_{n+1/2},   v_{n+1/2} = (v_n + v_{n+1})/2,
//     M (v_{n+1} - v_n) = dt F_alg(q_n, q_{n+1}),
// eliminated to the residual  R(q_{n+1}) = M (q_{n+1} - q_n - dt v_n) - dt^2/2 F_alg = 0.
// F_alg (DiscreteGradient.hpp) = discrete-gradient normal penalty forces + effective weight +
// external loads (constant over the step) + tangential spring (stick: discrete gradient of
// kt/2 gT^2; slip: return mapped, work <= 0) + optional normal damping (at the step's mean
// normal velocity). With R = 0, F_alg . (q_{n+1} - q_n) is exactly minus the change of the
// penalty, spring and gravity energies minus the dissipation, plus the external work: the
// World's EnergyBudget total is conserved to the Newton tolerance at any dt (frictionless,
// undamped) and never grows otherwise.
//
// High-frequency dissipation (ImplicitSettings::highFrequencyDissipation = chi, default 0):
// the step is the implicit midpoint rule, A-stable but not L-stable: a contact mode of
// omega dt >> 1 is multiplied by -1 every step, so that on an undamped bed at a long step the
// energy a heap releases when it settles stays in its stiff contact modes as a step-to-step
// alternation of the overlaps (and every Newton solve has the same hundreds of open/close and
// stick/slip changes to find). chi > 0 adds to the normal force of every disc pair the
// Armero-Romero term (chi/2)(fN(g_{n+1}) - fN(g_n)) (DiscreteGradient.hpp, highFrequencyStep):
// such a mode is multiplied by -(1 - chi)/(1 + chi) instead, the energy identity still holds
// exactly with the dissipated amount chi/2 kn (o_{n+1} - o_n)(g_{n+1} - g_n) >= 0 booked in
// the EnergyBudget's dissipatedDamping (and apart in dissipatedHighFrequency), and the
// resolved motion (omega dt << 1) loses a fraction of order chi (omega dt)^2 per step. For
// chi = 0 every result is that of the discrete gradient alone, bit for bit. Disc contacts
// only: a scene with polygons and chi > 0 is refused (dda::Error).
//
// The contacts are contact points. A disc pair (disc-disc, disc-wall) is one point whose lever
// arms lie along the normal, with its geometry in closed form over the step (dg::contactStep).
// A pair with a polygon (polygon-polygon, polygon-disc, polygon-wall) has the points of the
// narrow phase's manifold (NarrowPhase.hpp, the table's polygon entries in libdda_polygons),
// found afresh at mid-step and at n+1 for every iterate; each is a point with a normal, a gap,
// the gap's gradient and lever arm vectors to the two centres (dg::pointStep: the same
// tangential law, damping and elastic force, and its Jacobian block in closed form), and the
// pair's normal force is made an exact discrete gradient of its penalty energy by a central
// correction (EnergyConsistentIntegrator.cpp, "The pairs with a polygon"). Both kinds share
// the unknowns, the candidates of the one broad phase (every kind of pair), the sparse
// Jacobian, the Newton iteration and the commit (every contact point overlapping at n+1).
//
// One step, in this order:
//   1. contacts evaluated at the start (evaluateContacts) if the World has not done it
//   2. predictor q = q_n + dt v_n + dt^2/2 M^-1 (weight + external loads); Newton starts
//      from it, from dt v_n or from the increments of the last two steps (kept while the
//      World is the one the last step left, at the same dt; at another dt, a cut step's
//      first piece, the last increments scaled by dt/dt_last), whichever has the smallest |R|
//   3. candidate pairs from the broad phase at q_n with its margin widened to cover the step's
//      motion (a pair that can close during the step is a candidate)
//   4. Newton on the increments u = q_{n+1} - q_n (free of the round-off of |q|): assemble R
//      and the sparse Jacobian J = M - dt^2/2 dF/du (every pair's block in closed form,
//      DiscreteGradient.hpp contactStep, pointStep), solve with SparseLU (J is not symmetric with
//      friction; the symbolic analysis is reused while the pairs do not change, also from
//      step to step), or from 600 unknowns with BiCGSTAB + Jacobi (SparseLU if it fails, and
//      then for the next 20 steps); re-detect the pairs if a disc
//      moved further than the margin. Friction is piecewise smooth (stick/slip, clamp): a
//      semi-smooth Newton, each pair on the branch its law picks at the iterate, with two
//      safeguards against cycling between branches (a slipping pair has no tangential
//      stiffness, and on a stiff bed at a long step the rotations then only their small
//      inertia): the Jacobian of a pair whose branch changed at the last iterate is taken on
//      stick (at the start and after its first change in the step; a pair that goes on
//      switching gets its exact one), a pair whose branch at the start is the one it ended with in the step the
//      start came from counts as unchanged, and the line search goes to the minimum of the
//      step's incremental potential along the Newton direction (regula falsi on delta . R;
//      |R| backtracking when delta is no descent direction for it). At least one iteration;
//      converged when the relative residual |R|/(size of its terms) is below the tolerance,
//      or below a third of the round-off floor eps (r_i + r_k + |x|)(kn + kt) of the
//      contacts when that is larger.
//   5. not converged within the cap, or stagnating while a cut is left (the best residual of
//      the last 8 iterates not below half the best before them) -> the step is cut in two
//      halves, recursively (DDA's practice), down to maxStepCuts halvings; beyond, throw
//      dda::Error (step, time, residual, iterations) with the World left at the start of the
//      step. Once the pieces are done, Newton on the whole step again, from the sum of the
//      pieces' increments (restartFromPieces): the whole step from free fall can stall at a
//      local minimum of |R| at a stick/slip kink (the return-mapped slip law's R is no
//      gradient) while it has a root next to the pieces' answer. If that converges (same cap
//      and stagnation rule), the step is the whole step's own solution, not cut; else the
//      pieces stand (a cut step)
//   6. commit: positions, v_{n+1} = 2 (q_{n+1} - q_n)/dt - v_n, new contact list (pairs that
//      overlap at n+1, with their new g_T), energy accumulators, time, diagnostics

#include "dda/BroadPhase.hpp"
#include "dda/Integrator.hpp"

#include <memory>
#include <string>
#include <vector>

namespace dda {

class EnergyConsistentIntegrator : public Integrator
{
public:
    //! maxStepCuts: when Newton does not converge on a step, the step is done as two halves,
    //! recursively, down to deltaT/2^maxStepCuts (0: never cut, throw at once).
    explicit EnergyConsistentIntegrator(ImplicitSettings settings = {}, int maxStepCuts = 6);
    ~EnergyConsistentIntegrator() override;
    EnergyConsistentIntegrator(EnergyConsistentIntegrator&&) noexcept;
    EnergyConsistentIntegrator& operator=(EnergyConsistentIntegrator&&) noexcept;

    //! Advances world by dt [s]. Throws dda::Error, leaving the world as it was, when Newton fails, also
    //! on the cut steps. report.message says when the step was cut.
    StepReport step(World& world, double dt) override;
    const char* name() const override { return "energyConsistent"; }

    //! +infinity: any dt is stable (the step is cut only when Newton does not converge).
    double stableStep(const World& world) const override;
    std::string stableStepBasis(const World&) const override { return ""; }

    const ImplicitSettings& settings() const { return settings_; }

    //! Relative residual after each Newton iteration of the last step (index 0: predictor).
    const std::vector<double>& residualHistory() const { return history_; }

    //! Newton iterations of every step since construction, those of the attempts that failed
    //! and were cut included (StepReport counts the pieces that converged only).
    long newtonIterationsTotal() const;

    //! Number of candidate pairs of the last step (after any re-detection).
    std::size_t candidatePairs() const { return pairs_.size(); }

    int maxStepCuts() const { return maxStepCuts_; }

    //! One Newton iterate of an attempt (diagnostics for the benchmarks): the pairs' states at
    //! the iterate against the last two iterates (a back flip returns to the state of two
    //! iterates ago: a 2-cycle), the line search's step length and the relative residual.
    struct IterateTrace
    {
        long step = 0;             //!< the World's step number being made (1 = the first)
        double dt = 0.0;           //!< the attempt's step length [s] (< the step's: a piece)
        int iteration = 0;         //!< 0: the start (no direction, lambda 0)
        double residual = 0.0;     //!< relative residual at the iterate
        double lambda = 0.0;       //!< step length along the Newton direction
        bool backtracked = false;  //!< |R| backtracking instead of the potential line search
        int pairs = 0, closed = 0, slipping = 0;
        int openClose = 0, openCloseBack = 0;   //!< flips open <-> closed, of them back flips
        int stickSlip = 0, stickSlipBack = 0;   //!< stick <-> slip flips (slip != 0 or not)
        int branch = 0, branchBack = 0;         //!< any change of the tangential branch
    };
    //! Records every iterate of every attempt from now on (off by default: nothing kept).
    void traceIterates(bool on) { tracing_ = on; trace_.clear(); }
    const std::vector<IterateTrace>& iterateTrace() const { return trace_; }

    //! When the whole step fails and has been done by pieces: Newton on the whole step again,
    //! started from the sum of the pieces' increments, with the same iteration cap and
    //! stagnation rule. If it converges, the whole step's own solution is the step (no cut;
    //! the pieces' iterations and the restart's are the step's count), else the pieces are
    //! (a cut). On by default.
    void restartFromPieces(bool on) { restart_ = on; }
    bool restartFromPieces() const { return restart_; }
    //! Restarts since construction that converged (the step taken whole) / did not.
    long restartsConverged() const { return restartsConverged_; }
    long restartsFailed() const { return restartsFailed_; }

private:
    //! One Newton solve over dt; on failure sets failure (world untouched) and returns.
    StepReport attempt(World& world, double dt, std::string& failure);
    //! The restart of restartFromPieces over dt from start; on success world is its end
    //! and true returned, else world (the pieces' end) is untouched.
    bool restartWhole(const World& start, World& world, double dt, StepReport& report);

    //! The sparse solver and its buffers, kept from step to step (Eigen stays out of this
    //! header; a fresh SparseLU per step returned its workspace to the OS and page-faulted
    //! it back every step, which cost more than the factorisation itself on small scenes).
    struct Workspace;

    //! One attempt's unknowns, pairs and Newton iterate, with the stages as its functions.
    struct Step;

    ImplicitSettings           settings_;
    int                        maxStepCuts_ = 6;
    std::unique_ptr<Workspace> ws_;
    BroadPhase                 broadPhase_;
    std::vector<CandidatePair> pairs_;
    std::vector<double>        history_;
    bool                       tracing_ = false;
    std::vector<IterateTrace>  trace_;
    bool                       restart_ = true;
    long                       restartsConverged_ = 0, restartsFailed_ = 0;
};

} // namespace dda
