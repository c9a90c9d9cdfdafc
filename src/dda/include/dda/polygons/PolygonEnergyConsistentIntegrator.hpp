#pragma once
// The energy-consistent (implicit, discrete-gradient) step for scenes with polygon bodies
// (physics.md "Time integration (paper 3.2.2)"), with the contact law of the discs:
// penalty normal spring, tangential spring with history and Coulomb cap, normal damping.
//
// Unknowns q_{n+1} = (x, y, theta) of every free disc and polygon; implicit midpoint structure
// as EnergyConsistentIntegrator.hpp,
//     R(q_{n+1}) = M (q_{n+1} - q_n - dt v_n) - dt^2/2 (F_alg + F_w) = 0,
//     v_{n+1} = 2 (q_{n+1} - q_n)/dt - v_n,
// F_w the effective weights and external loads (constant over the step: their work is exact).
// The normal part is a discrete gradient (Gonzalez 1996) of the penalty energy
// V(q) = sum over pairs p of V_p, V_p = sum over the pair's contact points of kn/2 g^2
// (disc-disc, disc-wall through the disc library's narrow phase; polygon contacts through
// PolygonCollision), pair by pair:
//     F_N = sum_p [ F_p(q_mid) + C_p ],  C_p . dq = -(V_p(q_{n+1}) - V_p(q_n) + F_p(q_mid) . dq)
// with F_p(q) the pair's elastic contact forces at configuration q (minus the gradient of V_p
// wherever the contact points are vertices) and dq = q_{n+1} - q_n. C_p is a central force pair
// along the mid-step line of centres when both bodies move (linear and angular momentum are
// kept), else along the mass-weighted increment of the moving body (also when the centres
// hardly approach, |d . (dx_k - dx_i)| < 0.1 |dx_k - dx_i|: then momentum is kept only up to
// C_p). Then F_N . dq = -(V_{n+1} - V_n) exactly, whatever V's kinks (contacts closing or
// opening, points appearing, reference faces changing within the step).
//
// Friction and damping act at the contact points of the mid-step configuration q_mid (a polygon
// contact's points move with its manifold; Shi's vertex-to-edge springs), each under its key
// (Contact.hpp; a disc contact's key is its pair). d = the displacement over the step of
// the material point of k at p minus that of i (lever arms from the mid-step centres),
// dgT = t . d, dgN = n . d (t, n of the mid-step point):
//   - tangential: the disc scheme's law (DiscreteGradient.hpp dg::tangentialStep, the same
//     stick / return-mapped slip with the clamp of an old spring, and Coulomb cap
//     mu (kn <-g_mid> - fD)), history g_T0 of the point's key at n, force fT on i along t at p;
//     its work is exactly -fT dgT = -(kt/2 (gT1^2 - gT0^2) + dissipated), dissipated >= 0;
//     stick/slip branches frozen after 4 Newton iterations and switched until consistent
//     (DDA's open-close iteration);
//   - damping: fD = c dgN/dt (c = 2 zeta sqrt(kn m_eff), m_eff as the explicit pass) limited to
//     |fD| <= kn <-g_mid> (continuous as a point appears or leaves; no tension), on k -fD n;
//     its work is exactly -fD dgN <= 0.
// The springs at n+1 are the gT1 of the mid-step points whose key is among the contacts of
// q_{n+1}; a spring no mid-step point carries on, or no end contact takes over, is released
// by slip into dissipatedFriction (as the explicit pass does when a contact ends). Hence, with
// R = 0, kinetic + gravitational + elastic (normal, tangential) + dissipated (friction,
// damping) - external work is conserved to the Newton tolerance at any step; frictionless and
// undamped, kinetic + gravitational + penalty energy is.
//
// Newton on q_{n+1} with a finite-difference Jacobian (dense, 3 unknowns per free body: for
// scenes of tens of bodies), backtracking on |R|; a step that does not converge is cut in
// halves, recursively, down to maxStepCuts; beyond, dda::Error with the scene unchanged. A
// cut step counts as one step.

#include "dda/BroadPhase.hpp"
#include "dda/ExplicitIntegrator.hpp"
#include "dda/Integrator.hpp"
#include "dda/World.hpp"

#include <memory>
#include <string>
#include <vector>

namespace dda {

class PolygonEnergyConsistentIntegrator : public Integrator
{
public:
    explicit PolygonEnergyConsistentIntegrator(ImplicitSettings settings = {}, int maxStepCuts = 6);

    StepReport step(World& scene, double dt) override;
    const char* name() const override { return "energyConsistent"; }

    //! +infinity: any dt is stable (the step is cut only when Newton does not converge).
    double stableStep(const World& scene) const override;
    std::string stableStepBasis(const World&) const override { return ""; }

    const ImplicitSettings& settings() const { return settings_; }

private:
    bool attempt(World& scene, double dt, StepReport& report);

    //! One attempt's unknowns, contact evaluations and Newton iterate, with the stages as its
    //! functions (PolygonEnergyConsistentIntegrator.cpp).
    struct Step;

    ImplicitSettings settings_;
    int maxStepCuts_ = 6;
    BroadPhase broadPhase_;
    std::vector<CandidatePair> pairs_;
};

//! The integrators of scenes with polygons by name: "explicit" -> ExplicitIntegrator,
//! "energyConsistent" -> PolygonEnergyConsistentIntegrator; any other name throws dda::Error
//! listing the valid ones.
std::unique_ptr<Integrator> makePolygonIntegrator(const std::string& name,
                                                  const ExplicitSettings& settings = {},
                                                  const ImplicitSettings& implicitSettings = {});

} // namespace dda
