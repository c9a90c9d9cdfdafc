#pragma once
// Time integrators advance a World by one step.
//   ExplicitIntegrator (ExplicitIntegrator.hpp): velocity Verlet, critical-step check
//   EnergyConsistentIntegrator (EnergyConsistentIntegrator.hpp): implicit, discrete gradient
//
// Contract of step(world, dt):
//   - advances world.discs, world.contacts (history and forces), world.time by dt;
//   - updates world.energy (state terms and the cumulative dissipation / external work) and
//     world.diagnostics;
//   - external loads Disc::extFx/extFy/extTorque are held constant over the step;
//   - on failure throws dda::Error and leaves the world in its state before the step.

#include <cstddef>
#include <functional>
#include <memory>
#include <string>

namespace dda {

class World;

struct StepReport
{
    int         newtonIterations = 0;     //!< 0 for explicit schemes
    double      residual = 0.0;           //!< final relative residual (0 for explicit)
    bool        converged = true;
    std::string message;                  //!< empty when all is well
};

//! Settings of the implicit (energyConsistent) integrator.
struct ImplicitSettings
{
    double tolerance = 1.0e-10;  //!< relative residual at which Newton stops [-]
    int    maxIterations = 25;   //!< Newton iteration cap per step
    //! chi in [0, 1): numerical dissipation of the stiff contact modes
    //! (EnergyConsistentIntegrator.hpp); 0 conserves energy (the discrete gradient alone)
    double highFrequencyDissipation = 0.0;
};

class Integrator
{
public:
    virtual ~Integrator() = default;

    //! Advances world by dt [s]. Throws dda::Error, leaving the world as it was, when it cannot.
    virtual StepReport step(World& world, double dt) = 0;

    //! "explicit" / "energyConsistent"
    virtual const char* name() const = 0;

    //! Largest dt [s] step() accepts for world: +infinity for a scheme without a stability
    //! limit (the implicit one), and for an explicit one when nothing can touch.
    virtual double stableStep(const World& world) const = 0;

    //! What sets stableStep(world), for the messages that refuse a step ("" when nothing
    //! does); numbers in the stream's default format.
    virtual std::string stableStepBasis(const World& world) const = 0;

    //! The contact force [N] and torque [N m] on disc a that the last step of world summed (its
    //! F_{n+1}, the contact part of the next step's F_n), in the integrator's own order; false,
    //! with nothing written, when it keeps no such sums or world is not the World it stepped
    //! last, unchanged since (the caller then sums world.contacts).
    virtual bool lastContactLoad(const World& world, std::size_t a, double& fx, double& fy,
                                 double& torque) const
    {
        (void)world; (void)a; (void)fx; (void)fy; (void)torque;
        return false;
    }
};

//! Builds a new integrator: how a caller that chooses it (the OpenFOAM adapter's run-time
//! selection) hands the threshold searches, which need one per run, its choice.
using IntegratorMaker = std::function<std::unique_ptr<Integrator>()>;

} // namespace dda
