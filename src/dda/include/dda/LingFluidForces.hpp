#pragma once
// Drag and lift on one grain resting on a bed sheared at friction velocity u*
// (physics.md, "Drag and lift laws"; paper eqs. 2-6; Ling 1995).
//
// The velocity is sampled at the grain centre, z = d/2, and the shear rate G = du/dz there.
//  lingSwitch (the paper): laminar for Re* = u* d/nu < laminarLimit, turbulent (rough-bed
//      log law, k_s = d) above. The forces jump at the switch.
//  spalding (an option beyond the paper): Spalding's smooth-wall law of the wall, one law
//      across all Re*, so the forces are continuous in u*.
// All forces are those on a sphere of diameter d, in newtons.

#include "dda/Fluid.hpp"
#include "dda/ParticleShape.hpp"
#include "dda/VelocityLaw.hpp"

#include <memory>
#include <string>

namespace dda {

//! Which mean-velocity profile gives V_f and G at the grain centre.
enum class VelocityModel
{
    lingSwitch,  //!< paper: linear profile below Re* = laminarLimit, log law above ("ling")
    spalding     //!< Spalding's law of the wall, kappa = 0.41, B = 5.0 ("spalding")
};
// Note on spalding: it is the smooth-wall law. Over a bed of grains (rough, k_s = d) it gives a
// much larger V_f at large Re* (u+ = 19.5 at z+ = 385 against 2.5 ln 15 = 6.77 for the
// paper's rough law), so its thresholds lie well below the paper's curve above Re* ~ 5
// (theta_cr = 0.0045 against 0.037 at Re* = 771). It agrees with the paper in the Stokes limit.


//! "ling" / "spalding"
const char* toString(VelocityModel model);

//! Parses "ling" / "spalding"; returns false (and leaves model alone) for anything else.
bool parseVelocityModel(const std::string& word, VelocityModel& model);

struct FluidForceSettings
{
    //! Re_lam [-]: lingSwitch is laminar for Re* < laminarLimit (paper 2.1/2.2: 30;
    //! paper 7.1.2 also mentions 5). Not used by the physics of spalding (only reported).
    double laminarLimit = 30.0;
    //! C_L [-] in F_l = C_L rho_f nu^0.5 d^2 V_f G^0.5 (physics.md: 1; Saffman's is 1.615).
    double liftCoefficient = 1.0;
    //! Velocity profile at the grain centre.
    VelocityModel velocityModel = VelocityModel::lingSwitch;
    //! A law of the user's (VelocityLaw.hpp); when set it replaces velocityModel.
    std::shared_ptr<const VelocityLaw> velocityLaw;
    //! C_d [-] used above Re_p = newtonReynolds (Newton regime of a sphere).
    double newtonDragCd = 0.44;
    //! Re_p [-] above which C_d = newtonDragCd instead of Schiller-Naumann.
    double newtonReynolds = 1000.0;
};

struct GrainFlowForces
{
    double drag;       //!< F_d [N], along the flow
    double lift;       //!< F_l [N], away from the bed
    double Vf;         //!< V_f [m/s], fluid velocity at the grain centre z = d/2
    double shearRate;  //!< G = du/dz [1/s] at z = d/2
    double Cd;         //!< drag coefficient [-] with F_d = (pi/8) C_d rho_f V_f^2 d^2
                       //!< (24/Re_p in the Stokes regime; reported as 0 when V_f = 0)
    double Rep;        //!< Re_p = V_f d/nu [-], grain Reynolds number of the sampled flow
    bool laminar;      //!< lingSwitch: the laminar law was used (Re* < laminarLimit);
                       //!< spalding: Re* < laminarLimit, for information only
};

//! Forces on a sphere of diameter d [m] on a bed at friction velocity uStar [m/s, >= 0],
//! with the law of velocityLawOf(settings). uStar = 0 gives all-zero forces for the library's laws.
//! Throws std::invalid_argument for uStar < 0, d <= 0 or nu <= 0.
GrainFlowForces lingForces(double uStar, double d, const Fluid& fluid,
                           const FluidForceSettings& settings);

//! The paper's laminar law whatever Re* (physics.md, Drag and lift laws; paper eq. 2):
//! V_f = u*^2 d/(2 nu), G = u*^2/nu, Stokes drag F_d = 3 pi rho_f nu d V_f.
GrainFlowForces lingLaminarForces(double uStar, double d, const Fluid& fluid,
                                  const FluidForceSettings& settings);

//! The paper's turbulent law whatever Re* (physics.md, Drag and lift laws; paper eqs. 4-5):
//! V_f = 2.5 u* ln 15, G = 5 u*/d, F_d = (pi/8) C_d rho_f V_f^2 d^2 with Schiller-Naumann C_d.
GrainFlowForces lingTurbulentForces(double uStar, double d, const Fluid& fluid,
                                    const FluidForceSettings& settings);

//! Spalding's law at z = d/2 (option beyond the paper), Schiller-Naumann drag at every Re_p
//! (it tends to Stokes drag as Re_p -> 0).
GrainFlowForces spaldingForces(double uStar, double d, const Fluid& fluid,
                               const FluidForceSettings& settings);

//! Factor from the force on a sphere [N] to the load of a grain of the scene: 1 for a sphere; for
//! a cylinder (loads per metre of depth) the volume ratio V_cyl/V_sph = (pi d^2/4)/(pi d^3/6)
//! = 3/(2 d) [1/m] (GrainFluidForces.hpp says why).
double sphereForceFactor(ParticleShape shape, double d);

//! Schiller-Naumann drag coefficient 24/Re_p (1 + 0.15 Re_p^0.687), and
//! settings.newtonDragCd above Re_p = settings.newtonReynolds. Re_p > 0.
double schillerNaumannCd(double Rep, const FluidForceSettings& settings);

//! Spalding (1961) law of the wall, smooth wall, kappa = 0.41, B = 5.0:
//! y+ = u+ + exp(-kappa B) [exp(kappa u+) - 1 - kappa u+ - (kappa u+)^2/2 - (kappa u+)^3/6].
double spaldingYPlus(double uPlus);

//! Inverse of spaldingYPlus: u+ for y+ >= 0 (Newton, safeguarded by bisection).
double spaldingUPlus(double yPlus);

//! du+/dy+ at y+ >= 0 (1 at the wall, 1/(kappa y+) in the log layer).
double spaldingSlope(double yPlus);

} // namespace dda
