#pragma once
// Settling a disc scene under its weight (and buoyancy) before any flow, and measuring how
// still it is (the residual motion is reported).
//
// settle() takes `steps` steps of dt with the world's integrator. During the first
// dampedSteps of them every free disc also gets a viscous "background" load
//     F = -c m v,  T = -c I omega          (c = viscousRate [1/s], held constant over a step)
// through extFx/extFy/extTorque, which removes the slow, collective motion (the heap sagging
// and bouncing as a whole) that contact damping alone takes long to kill; the loads are set
// back to zero afterwards. It is a settling device only: no physics run uses it. (Stable for
// c dt << 1; c = 1/t_g is ~1e-3 per step at the explicit step.)
//
// The residual motion is measured over the last `windowSteps` steps (which should have no
// background damping, so that it measures what a later run starts from): the largest speed
// |v| (and |omega| r) of a free disc at the end, and the largest displacement of a free disc
// over the window, in diameters of that disc.

#include <functional>
#include <vector>

namespace dda {

class World;
class Integrator;

struct SettleSettings
{
    double dt = 0.0;          //!< [s], > 0
    long steps = 0;           //!< total steps, >= 0
    long dampedSteps = 0;     //!< leading steps with the background damping, in [0, steps]
    double viscousRate = 0.0; //!< c [1/s], >= 0
    long windowSteps = 0;     //!< trailing steps over which the displacement is measured
};

struct SettleReport
{
    long steps = 0;
    double time = 0.0;                 //!< simulated [s]
    double largestSpeed = 0.0;         //!< at the end: max over free discs of |v| [m/s]
    double largestSpin = 0.0;          //!< at the end: max over free discs of |omega| r [m/s]
    double largestDisplacement = 0.0;  //!< over the window: max |x_end - x_start|/d [-]
    double largestOverlap = 0.0;       //!< at the end: largest -g_N/d of a contact [-]
    double kineticEnergy = 0.0;        //!< at the end [J] (or J/m)
};

//! Called after every step with the number of steps done (1 .. steps), e.g. for progress
//! lines; it must not change the world.
using SettleProgress = std::function<void(long stepsDone)>;

//! See the file comment. Throws dda::Error (from the integrator, or on bad settings).
SettleReport settle(World& world, Integrator& integrator, const SettleSettings& settings,
                    const SettleProgress& progress = {});

//! Sets the contact damping ratio zeta in [0, 1) of a live world (settings.contact and
//! models.damping), keeping its contacts and their history: settling may use more damping
//! than the runs that follow. Throws dda::Error for zeta outside [0, 1).
void setContactDamping(World& world, double zeta);

} // namespace dda
