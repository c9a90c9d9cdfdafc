#pragma once
// Drag on a grain in flight: a point particle in the flow, with the Schiller-Naumann law of
// physics.md ("Drag and lift laws"; Schiller & Naumann 1933) on its velocity relative to the
// fluid velocity at its centre:
//     F = (pi/8) C_d rho_f |u - v| (u - v) d^2,   Re_p = |u - v| d/nu,
//     C_d = 24/Re_p (1 + 0.15 Re_p^0.687),  settings.newtonDragCd (0.44) above
//     Re_p = settings.newtonReynolds (1000),
// written as 3 pi rho_f nu d (u - v) (1 + 0.15 Re_p^0.687) below the cap, so that a grain at
// rest in the fluid gets exactly zero force. No lift, no added mass, no history force: the
// grain is far from the bed, where the shear-lift of LingFluidForces.hpp does not apply.
// Buoyancy is the World's (weight (m - rho_f V) g, World.hpp), not added here.
//
// Units follow GrainFluidForces.hpp: sphere, the force in N; cylinder (a disc of unit depth),
// the sphere force times V_cylinder/V_sphere = 3/(2 d), in N/m, so that the disc carries the
// sphere's force per unit volume: a cylinder and a sphere of the same d and densities have
// the same relaxation time and the same terminal speed.

#include "dda/Fluid.hpp"
#include "dda/GrainForceModel.hpp"
#include "dda/LingFluidForces.hpp"
#include "dda/ParticleShape.hpp"

namespace dda {

//! The drag on one grain in flight and the flow sample behind it.
struct FlightLoad
{
    double fx = 0.0;    //!< [N] (sphere) or [N/m] (cylinder), on the grain
    double fy = 0.0;
    double slip = 0.0;  //!< |u - v| [m/s], the speed of the fluid relative to the grain
    double Rep = 0.0;   //!< |u - v| d/nu [-]
    double Cd = 0.0;    //!< [-], reported as 0 when the slip is 0
};

class FlightDrag : public GrainForceModel
{
public:
    //! Throws dda::Error for fluid.rho <= 0 or fluid.nu <= 0 (or non-finite).
    FlightDrag(const Fluid& fluid, const FluidForceSettings& settings, ParticleShape shape)
    :
        GrainForceModel(fluid, settings, shape, "dda::FlightDrag")
    {}

    //! Drag on a grain of diameter d [m] with velocity (vx, vy) [m/s] in a fluid moving at
    //! (ux, uy) [m/s] at its centre. Throws dda::Error for d <= 0 or a non-finite velocity.
    FlightLoad load(double d, double ux, double uy, double vx, double vy) const;

    //! Force per unit slip speed at slip speed w [m/s], |F|/w [N s/m] (or per metre): the
    //! inverse relaxation time times the mass; for step-size checks.
    double dragRate(double d, double w) const;
};

//! Terminal settling speed [m/s] of a grain of diameter d [m] and density rhoS [kg/m^3]
//! under gravity g [m/s^2] (> 0) in the still fluid: the root w of
//!     (rhoS - rho_f) g V = shapeFactor(d) (pi/8) C_d(w d/nu) rho_f w^2 d^2
//! (the same for both shapes, see above), by bisection to 1e-14 relative. Throws dda::Error
//! unless rhoS > rho_f, d > 0 and g > 0.
double terminalSettlingSpeed(ParticleShape shape, double d, double rhoS, double g,
                             const Fluid& fluid, const FluidForceSettings& settings);

} // namespace dda
