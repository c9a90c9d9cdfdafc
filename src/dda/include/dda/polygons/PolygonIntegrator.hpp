#pragma once
// Time integration of a PolygonScene.
//
// explicit: velocity Verlet over discs and polygons together, the stages of
// ExplicitIntegrator.hpp in the same order:
//   1. check dt against the stable step (throws dda::Error when above)
//   2. F_n: disc contacts + polygon contacts (forces of their last evaluation) + weight +
//      external loads
//   3. half kick, 4. drift (external work += F_ext . dx)
//   5. contact passes at x_{n+1} with v_{n+1/2}: disc-disc / disc-wall (ContactPass.hpp, the
//      disc code) and polygon-polygon / -disc / -wall (PolygonScene.hpp)
//   6. half kick with F_{n+1}
//   7. non-finite state -> restore and throw; else commit contacts, time, energy, diagnostics
// Stable step: as ExplicitIntegrator, body by body; a polygon's contact point can be at its
// bounding radius R from the centroid, so its effective mass for the normal and the
// tangential spring is 1/(1/m + R^2/I) (m/4 for a square), halved when there is any other
// body. Frictionless polygon impacts conserve energy to O((dt/t_c)^2) (no drift): measured in
// PolygonEnergyTest.
//
// energyConsistent: PolygonEnergyConsistentIntegrator.hpp (the same contact law: friction,
// damping; energy budget closed to the Newton tolerance at any step).

#include "dda/BroadPhase.hpp"
#include "dda/ExplicitIntegrator.hpp"
#include "dda/Integrator.hpp"
#include "dda/PenaltyCoulombContact.hpp"
#include "dda/polygons/PolygonScene.hpp"

#include <memory>
#include <string>
#include <vector>

namespace dda {

//! Critical step [s] of the stiffest contact of the scene (see above), without safety factor;
//! +infinity when nothing can touch.
double polygonSceneCriticalStep(const PolygonScene& scene);

class PolygonIntegrator
{
public:
    virtual ~PolygonIntegrator() = default;
    //! Advances scene by dt [s]; throws dda::Error, leaving the scene as it was, when it cannot.
    virtual StepReport step(PolygonScene& scene, double dt) = 0;
    virtual const char* name() const = 0;
    //! Largest dt [s] step() accepts for scene (+infinity: any), as Integrator::stableStep.
    virtual double stableStep(const PolygonScene& scene) const = 0;
    //! What sets stableStep(scene), for messages ("" when nothing does).
    virtual std::string stableStepBasis(const PolygonScene& scene) const = 0;
};

class PolygonExplicitIntegrator : public PolygonIntegrator
{
public:
    explicit PolygonExplicitIntegrator(ExplicitSettings settings = {});

    StepReport step(PolygonScene& scene, double dt) override;
    const char* name() const override { return "explicit"; }

    //! safetyFactor * polygonSceneCriticalStep(scene) [s]
    double stableStep(const PolygonScene& scene) const override;
    std::string stableStepBasis(const PolygonScene& scene) const override;

private:
    struct Kinematics { double x, y, theta, vx, vy, omega; };

    void checkStep(const PolygonScene& scene, double dt) const;
    void backUp(const PolygonScene& scene);
    [[noreturn]] void restoreAndThrow(PolygonScene& scene, double dt);

    ExplicitSettings           settings_;
    BroadPhase                 broadPhase_;
    std::vector<CandidatePair> pairs_;
    ContactList                next_;
    PolygonContactList         polygonNext_;
    DiscForces                 discForces_;
    DiscForces                 polygonForces_;
    std::vector<Kinematics>    discBackup_, polygonBackup_;
};

//! Net force and torque on every disc and polygon: disc contacts (accumulateForces) and
//! polygon contacts of scene.contacts, weights and external loads.
void accumulateForces(const PolygonScene& scene, DiscForces& discForces, DiscForces& polygonForces);

//! "explicit" -> PolygonExplicitIntegrator, "energyConsistent" ->
//! PolygonEnergyConsistentIntegrator; any other name
//! throws dda::Error listing the valid ones.
std::unique_ptr<PolygonIntegrator> makePolygonIntegrator(const std::string& name,
                                                         const ExplicitSettings& settings = {},
                                                         const ImplicitSettings& implicitSettings = {});

} // namespace dda
