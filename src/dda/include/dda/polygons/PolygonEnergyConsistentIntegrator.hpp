#pragma once
// The energy-consistent (implicit, discrete-gradient) step for scenes with polygon bodies,
// frictionless and undamped contacts only (issue 8; physics.md "Time integration (paper 3.2.2)").
//
// Unknowns q_{n+1} = (x, y, theta) of every free disc and polygon; implicit midpoint structure
// as EnergyConsistentIntegrator.hpp,
//     R(q_{n+1}) = M (q_{n+1} - q_n - dt v_n) - dt^2/2 (F_alg + F_w) = 0,
//     v_{n+1} = 2 (q_{n+1} - q_n)/dt - v_n,
// F_w the effective weights and external loads (constant over the step: their work is exact).
// The contact part is a discrete gradient (Gonzalez 1996) of the penalty energy
// V(q) = sum over pairs p of V_p, V_p = sum over the pair's contact points of kn/2 g^2
// (disc-disc, disc-wall through the disc library's narrow phase; polygon contacts through
// PolygonCollision), pair by pair:
//     F_alg = sum_p [ F_p(q_mid) + C_p ],  C_p . dq = -(V_p(q_{n+1}) - V_p(q_n) + F_p(q_mid) . dq)
// with F_p(q) the pair's contact forces at configuration q (minus the gradient of V_p wherever
// the contact points are vertices) and dq = q_{n+1} - q_n. C_p is a central force pair along the
// mid-step line of centres when both bodies move (linear and angular momentum are kept), else
// along the mass-weighted increment of the moving body (also when the centres hardly approach,
// |d . (dx_k - dx_i)| < 0.1 |dx_k - dx_i|: then momentum is kept only up to C_p). Then
// F_alg . dq = -(V_{n+1} - V_n) exactly, whatever V's kinks (contacts closing or opening,
// points appearing, reference faces changing within the step): kinetic + gravitational +
// penalty energy is conserved to the Newton tolerance at any step.
//
// Newton on q_{n+1} with a finite-difference Jacobian (dense, 3 unknowns per free body: for
// scenes of tens of bodies), backtracking on |R|; a step that does not converge is cut in
// halves, recursively, down to maxStepCuts; beyond, dda::Error with the scene unchanged.
// Friction (kt > 0 and mu > 0) or normal damping throw dda::Error at the first step: use
// integrator explicit for those.

#include "dda/BroadPhase.hpp"
#include "dda/Integrator.hpp"
#include "dda/polygons/PolygonIntegrator.hpp"

#include <vector>

namespace dda {

class PolygonEnergyConsistentIntegrator : public PolygonIntegrator
{
public:
    explicit PolygonEnergyConsistentIntegrator(ImplicitSettings settings = {}, int maxStepCuts = 6);

    StepReport step(PolygonScene& scene, double dt) override;
    const char* name() const override { return "energyConsistent"; }

    const ImplicitSettings& settings() const { return settings_; }

private:
    bool attempt(PolygonScene& scene, double dt, StepReport& report);

    ImplicitSettings settings_;
    int maxStepCuts_ = 6;
    BroadPhase broadPhase_;
    std::vector<CandidatePair> pairs_;
};

} // namespace dda
