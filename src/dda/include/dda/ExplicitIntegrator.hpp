#pragma once
// Velocity Verlet (kick-drift-kick), symplectic, second order; issue 3 "Integrators".
//
// One step, in this order:
//   1. check dt against the stable step (throws dda::Error when above)
//   2. F_n from the contact list (forces of its last evaluation) + weight + external loads
//   3. half kick  v_{n+1/2} = v_n + dt/2 M^-1 F_n
//   4. drift      x_{n+1}   = x_n + dt v_{n+1/2}      (external work += F_ext . dx)
//   5. contact pass at x_{n+1} with v_{n+1/2} (ContactPass.hpp): new contacts, history
//      g_T += v_t,{n+1/2} dt, damping with v_n,{n+1/2}
//   6. half kick  v_{n+1}   = v_{n+1/2} + dt/2 M^-1 F_{n+1}
//   7. non-finite state -> restore the state before the step and throw; else commit:
//      contacts, time, energy budget, diagnostics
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
#include "dda/PenaltyCoulombContact.hpp"

#include <vector>

namespace dda {

struct ExplicitSettings
{
    double safetyFactor = 0.3;  //!< allowed dt = safetyFactor * critical step [-], in (0, 1]
};

//! Critical step [s] of the stiffest contact of world (see above), without safety factor;
//! +infinity when no disc is free.
double explicitCriticalStep(const World& world);

class ExplicitIntegrator : public Integrator
{
public:
    explicit ExplicitIntegrator(ExplicitSettings settings = {});

    StepReport step(World& world, double dt) override;
    const char* name() const override { return "explicit"; }

    //! Largest dt [s] step() accepts for world: safetyFactor * explicitCriticalStep(world).
    double stableStep(const World& world) const;

    const ExplicitSettings& settings() const { return settings_; }

private:
    struct Kinematics { double x, y, theta, vx, vy, omega; };

    ExplicitSettings           settings_;
    BroadPhase                 broadPhase_;
    std::vector<CandidatePair> pairs_;
    ContactList                next_;
    DiscForces                 forces_;
    std::vector<Kinematics>    backup_;
};

} // namespace dda
