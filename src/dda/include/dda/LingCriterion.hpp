#pragma once
// Analytic threshold of motion of a single grain on a bed of two fixed grains
// (physics.md, "Single grain on a bed"; paper 2 and 7.1): grain 3 rests on grains 1 and 2 of
// the same diameter, the downstream contact at the compacity angle theta_c = 60 degrees.
//  rolling limit:  F_l + F_d tan(theta_c) = W    (paper eq. 1)
//  lifting limit:  F_l = W
// with F_d, F_l from LingFluidForces and W = (rho_s - rho_f) g V the submerged weight.

#include "dda/Fluid.hpp"
#include "dda/LingFluidForces.hpp"
#include "dda/ParticleShape.hpp"

#include <string>

namespace dda {

enum class ThresholdLimit
{
    rolling,  //!< F_l + F_d tan(theta_c) = W ("rolling")
    lifting   //!< F_l = W ("lifting")
};

//! "rolling" / "lifting"
const char* toString(ThresholdLimit limit);

//! Parses "rolling" / "lifting"; returns false for anything else.
bool parseThresholdLimit(const std::string& word, ThresholdLimit& limit);

struct LingCriterionSettings
{
    //! theta_c [rad], angle of the line of centres to the downstream grain from the horizontal
    //! (physics.md: 60 degrees, tan theta_c = sqrt 3).
    double compacityAngle = 3.14159265358979323846/3.0;
    //! Shape giving V in W. sphere is the analytic curve of physics.md. cylinder gives W per
    //! metre of depth [N/m] while the Ling forces are those on a sphere [N]: only use it if
    //! that mismatch is what you want.
    ParticleShape shape = ParticleShape::sphere;
    //! Relative tolerance [-] on u* of the bracketed root solve.
    double relativeTolerance = 1e-13;
};

struct CriticalShear
{
    ThresholdLimit limit;  //!< which limit this threshold is
    double uStar;          //!< critical friction velocity u*_cr [m/s]
    double ReStar;         //!< Re* = u*_cr d/nu [-]
    double theta;          //!< Shields parameter rho_f u*^2/((rho_s - rho_f) g d) [-]
    double tau;            //!< critical bed shear stress rho_f u*^2 [Pa]
    //! Regime of the law that sets the grain in motion (lingSwitch). At a regime switch
    //! threshold this is false: the grain holds under the laminar law and moves under the
    //! turbulent one. For spalding: Re* < laminarLimit, for information only.
    bool laminar;
    //! true when the balance has no root: the residual jumps across zero at
    //! Re* = laminarLimit, and u* is the switch point u* = laminarLimit nu/d (lingSwitch only).
    bool atRegimeSwitch;
};

//! Shields number theta = rho_f u*^2/((rho_s - rho_f) g d) of the friction velocity u* [m/s].
double shieldsNumber(double uStar, double d, double rhoS, double g, const Fluid& fluid);
//! The friction velocity [m/s] of the Shields number theta (the inverse of shieldsNumber).
double uStarOfShieldsNumber(double theta, double d, double rhoS, double g, const Fluid& fluid);

//! Submerged weight W = (rho_s - rho_f) g V(shape, d) [N] (sphere) or [N/m] (cylinder).
double submergedWeight(ParticleShape shape, double d, double rhoS, double g, const Fluid& fluid);

//! Critical friction velocity of a grain of diameter d [m], density rhoS [kg/m^3] under
//! gravity g [m/s^2]: the smallest u* at which the chosen limit is reached. Bisection on u*
//! over each branch of the force law (each monotone in u*), laminar branch first. Throws
//! std::invalid_argument for d <= 0, rhoS <= rho_f, g <= 0, and std::runtime_error if no
//! bracket is found.
CriticalShear lingCriticalShear(ThresholdLimit limit, double d, double rhoS, double g,
                                const Fluid& fluid, const FluidForceSettings& forces,
                                const LingCriterionSettings& settings = {});

//! The same threshold written in Re* alone, for a sphere: F_d, F_l and W all scale with
//! tau d^2 at given Re*, so theta_cr = (pi/6)/(F_l/(tau d^2) + F_d/(tau d^2) tan theta_c)
//! (rolling) or (pi/6)/(F_l/(tau d^2)) (lifting), with the regime chosen by Re*. On Re* axes
//! this is the analytic curve; the points where lingCriticalShear reports atRegimeSwitch lie
//! on the vertical segment at Re* = laminarLimit between the two branches.
double lingThetaAtReStar(ThresholdLimit limit, double ReStar, const FluidForceSettings& forces,
                         double compacityAngle = 3.14159265358979323846/3.0);

//! Closed-form rolling limit in the laminar regime (paper eq. 3, corrected as in physics.md:
//! (3/2) pi tan theta_c, not 3 pi tan theta_c):
//! theta_cr = (pi/6)/((3/2) pi tan(theta_c) + Re*/2). Its Stokes limit is 1/(9 sqrt 3).
double lingLaminarRollingTheta(double ReStar,
                               double compacityAngle = 3.14159265358979323846/3.0);

} // namespace dda
