#pragma once
// The single-grain experiment of the paper (7.1, Fig. 1; physics.md "Single grain on a bed"),
// run with the DDA: the threshold friction velocity u* of a grain resting on two fixed grains,
// a disc or (dda/polygons/PolygonGrain.hpp, the set-up in libdda_polygons) a convex polygon,
// found by running the discs under Ling's fluid forces (GrainFluidForces.hpp), not from the
// analytic balance (LingCriterion.hpp gives that, for comparison and for the start bracket).
//
// Set-up, for one grain size d (flow along +x, bed normal +y, gravity along -y):
//   grain 1 (upstream)  fixed at (-d/2, 0)     grain 2 (downstream) fixed at (+d/2, 0)
//   grain 3 free at (0, h), seated at the static overlap delta of its submerged weight W:
//   each contact carries N = W/(2 sin a) with the centre distance d - delta = d - N/kn and
//   sin a = h/(d - delta), so the run starts at equilibrium (a = 60 deg as kn -> infinity).
//
// One run, isMoving(u*): the drag and lift for u* are ramped in smoothly over rampTime,
// F(t) = F (1 - cos(pi t/rampTime))/2, then held for the detection window. A step load would
// set the contact springs ringing with the full static change of their load, and the released
// elastic energy (~ W d delta/6) can carry the grain over the pocket's barrier (~ W d Delta^2/10
// at a relative distance Delta below the threshold), i.e. "motion" down to
// Delta ~ sqrt(delta/d): 1 % at knScaled = 1e4. The smooth ramp, many contact periods long,
// leaves the springs quasi-static. Motion: the centre of grain 3 has moved more than
// motionTolerance d from its start; the run stops there. The mode at that instant:
//   lifting  grain 3 touches neither grain
//   rolling  its rotation times r is more than half its displacement (rolling without slip
//            over grain 2 turns it by path/r)
//   sliding  otherwise (frictionless: no rotation at all)
//
// Time scales, per grain size, from the DDA's own needs:
//   contact time  t_c = pi sqrt(m_c/k), the shorter of the normal (m_c = m, k = kn, against
//                 a fixed grain) and tangential (m_c = m/(1 + m r^2/I), k = kt) oscillations;
//                 deltaT = t_c/stepsPerContactTime (accuracy; the explicit integrator's
//                 stability limit is 0.3 x 2 sqrt(m/(2 kn)) = 0.42 sqrt(m/kn) ~ t_c/7.4)
//   grain time    t_g = sqrt(d/g'), g' = W/m = (s - 1)/s g: the time scale of rolling out of
//                 the pocket; rampTime and window are in units of t_g. Above the threshold by
//                 a relative Delta the grain accelerates at ~Delta g' at least, so a window of
//                 N t_g detects Delta >~ 2 tol/N^2 (tol = motionTolerance): 1e-4 for the defaults.
//
// Stiffness: with one kn for all sizes the static overlap W/(kn d) ~ d^2 runs over 10 decades
// across 5 decades of d, and the steps per run (~ sqrt(kn d/W)) with it. knScaled = kn d/W
// fixes the overlap (delta/d ~ 1/(sqrt 3 knScaled)) and the steps per run at every d: the
// set-up is then the same dimensionless problem at every size, as the analytic one is. kt is
// scaled with kn (kt/kn as in the contact settings). knScaled <= 0: contact.kn as given.
//
// The penalty changes the contact angle: at the threshold grain 3 has left grain 1 and
// presses on grain 2 alone with N2 = sqrt(F_d^2 + (W - F_l)^2), so |x3 - x1| = d and
// |x3 - x2| = d - N2/kn, which gives exactly cos a = (1 - eps)/2, eps = N2/(kn d): a is
// above 60 degrees and the DDA threshold below Ling's by about (4/3) eps (F_d tan a/W)/p
// relative, p = dln(F_l + F_d tan a)/dln(theta) in [0.5, 1.5]. penaltyRollingThreshold()
// solves the Ling balance at that angle.
//
// Measured (d = 1 mm, s = 2.65, mu = 0.5, explicit; threshold bisected to 1e-5, deviation from
// penaltyRollingTheta; CPU of the 20 runs on one core of the CI machine):
//   window [t_g]          2: +1.8 %   5: +0.16 %   10: +0.004 %   20: -0.004 %   40: -0.004 %
//   knScaled            1e3: -0.055 % 1e4: -0.002 % 1e5: -0.001 %  (0.02 s, 0.07 s, 0.25 s)
//                       (at d = 10 um, Stokes drag: 1e3 gives -0.12 % beyond the static shift:
//                       the 1 t_g ramp is only ~19 contact periods there)
//   motionTolerance 0.005 .. 0.1 and stepsPerContactTime 8 .. 40: no change beyond 1e-5
// Defaults: window 20 (converged), knScaled 1e4 (penalty shift 2e-5, 25000 steps per run),
// motionTolerance 0.02, stepsPerContactTime 20 (accuracy margin: the runs are quasi-static).
//
// Searches (u* is what the runs vary; theta = rho_f u*^2/((rho_s - rho_f) g d)):
//   bisection  bracket [u_lo, u_hi] with isMoving(u_lo) false and isMoving(u_hi) true, from
//              theta 0.3x to 3x of an estimate (expanded by factors of 4 in theta when it does
//              not bracket), halved in log u* until (theta_hi - theta_lo)/theta <= relativeWidth,
//              theta = (theta_lo + theta_hi)/2. The estimate only places the start bracket.
//   ramp       the paper's procedure (7.1.2): u* = u_start, u_start + du, ... until the first
//              run that moves; bracket [last still, first moving].

#include "dda/ContactLaw.hpp"
#include "dda/ExplicitIntegrator.hpp"
#include "dda/Fluid.hpp"
#include "dda/GrainFluidForces.hpp"
#include "dda/Integrator.hpp"
#include "dda/LingFluidForces.hpp"
#include "dda/ParticleShape.hpp"
#include "dda/World.hpp"

#include <functional>
#include <memory>
#include <optional>
#include <string>

namespace dda {

struct PolygonGrainShape;   // dda/polygons/PolygonGrain.hpp

struct SingleGrainSettings
{
    // --- material and flow (constant/ddaProperties) -----------------------------------
    ParticleShape shape = ParticleShape::sphere;
    double g = 9.81;                //!< |gravity| [m/s^2], > 0
    Fluid fluid;                    //!< rho_f [kg/m^3], nu [m^2/s]
    double rhoS = 2650.0;           //!< grain density [kg/m^3], > rho_f
    ContactSettings contact;        //!< kn used as given only when knScaled <= 0
    FluidForceSettings forces;

    // --- DDA --------------------------------------------------------------------------
    std::string integrator = "explicit";  //!< explicit | energyConsistent (IntegratorFactory)
    ExplicitSettings explicitSettings;
    ImplicitSettings implicitSettings;
    //! When set, builds the integrator of every run (disc or polygon grain) in place of
    //! makeIntegrator(integrator, explicitSettings, implicitSettings) (integrator then names
    //! the scheme in messages)
    IntegratorMaker newIntegrator;
    //! kn d/W [-]; > 0: kn = knScaled W/d per size (and kt scaled with it); <= 0: contact.kn.
    double knScaled = 1.0e4;
    double stepsPerContactTime = 20.0;  //!< deltaT = t_c/stepsPerContactTime [-], > 0
    double rampTime = 1.0;              //!< load ramp [t_g], >= 0
    double window = 20.0;               //!< detection window at full load [t_g], > 0
    double motionTolerance = 0.02;      //!< motion: displacement > motionTolerance d [-], > 0
    //! A run longer than this many steps throws (names the settings to change).
    long maxStepsPerRun = 5000000;
    //! Static overlap delta/d above this throws (kn too low for this grain) [-].
    double maxStaticOverlap = 0.01;
};

enum class MotionMode { none, rolling, sliding, lifting };

//! "none" / "rolling" / "sliding" / "lifting"
const char* toString(MotionMode mode);

struct MotionResult
{
    bool moving = false;
    MotionMode mode = MotionMode::none;
    double uStar = 0.0;         //!< [m/s]
    double displacement = 0.0;  //!< of grain 3's centre at the end of the run [in d]
    double rotation = 0.0;      //!< of grain 3 at the end of the run [rad], ccw positive
    double time = 0.0;          //!< simulated time of the run [s]
    long steps = 0;
};

struct ThresholdSearch
{
    double uStarLo = 0.0, uStarHi = 0.0;  //!< bracket: still at lo, moving at hi [m/s]
    double thetaLo = 0.0, thetaHi = 0.0;  //!< the bracket in theta [-]
    double theta = 0.0;                   //!< (thetaLo + thetaHi)/2 [-]
    double uStar = 0.0;                   //!< u* of theta [m/s]
    double relativeWidth = 0.0;           //!< (thetaHi - thetaLo)/theta [-]
    MotionMode mode = MotionMode::none;   //!< how the grain moved at uStarHi
    int runs = 0;                         //!< DDA runs spent
    long steps = 0;                       //!< DDA steps spent, all runs
};

class SingleGrainThreshold
{
public:
    //! Builds the set-up for grain size d [m]. Throws dda::Error for bad settings (naming the
    //! setting), a static overlap above maxStaticOverlap or a run above maxStepsPerRun.
    SingleGrainThreshold(const SingleGrainSettings& settings, double d);

    //! The same with grain 3 the polygon of shape and equivalent diameter d [m], seated at
    //! the height where its contacts carry its weight (PolygonGrain.hpp). Defined in
    //! libdda_polygons (PolygonGrainSetUp.cpp).
    SingleGrainThreshold(const SingleGrainSettings& settings, const PolygonGrainShape& shape,
                         double d);

    //! One DDA run under the fluid forces of uStar [m/s] (see the file comment).
    MotionResult isMoving(double uStar) const;

    //! Bisection to relativeWidth (> 0) from the bracket theta 0.3x .. 3x of the estimate
    //! uStarEstimate [m/s]. Throws dda::Error if no bracket is found within maxRuns runs.
    ThresholdSearch bisection(double relativeWidth, double uStarEstimate, int maxRuns = 200) const;

    //! The paper's ramp: u* from uStarStart in steps of deltaUStar [m/s] (> 0). Throws
    //! dda::Error if the grain moves at uStarStart or not within maxRuns runs.
    ThresholdSearch ramp(double uStarStart, double deltaUStar, int maxRuns = 100000) const;

    //! theta = rho_f u*^2/((rho_s - rho_f) g d) [-]
    double theta(double uStar) const;
    //! u* of a Shields number [m/s]
    double uStarOfTheta(double theta) const;

    //! Ling's rolling threshold at the contact angle of the penalty model at its threshold
    //! (cos a = (1 - eps)/2, eps = N2/(kn d), see the file comment) [-].
    double penaltyRollingTheta() const;
    //! That contact angle [rad].
    double penaltyContactAngle() const { return penaltyAngle_; }

    //! Polygon grains (PolygonGrain.hpp; NaN for a disc): the angle beta [rad] of the line from
    //! the downstream contact point to the centroid, the statics estimate F_l + F_d tan(beta)
    //! = W [-], and the mu that estimate needs [-].
    double tippingAngle() const { return beta_; }
    double tippingTheta() const;
    double tippingFriction() const;

    double d() const { return d_; }
    double kn() const { return kn_; }                      //!< [N/m] (cylinder: per m)
    double kt() const { return kt_; }                      //!< [N/m]
    double weight() const { return W_; }                   //!< submerged weight W [N] (or N/m)
    double mass() const { return m_; }                     //!< [kg] (or kg/m)
    double staticOverlap() const { return overlap_; }      //!< largest -g_N/d at rest [-]
    double contactTime() const { return tc_; }             //!< t_c [s]
    double grainTime() const { return tg_; }               //!< t_g = sqrt(d/g') [s]
    double deltaT() const { return dt_; }                  //!< [s]
    long rampSteps() const { return nRamp_; }
    long windowSteps() const { return nWindow_; }

    const World& scene() const { return *scene_; }         //!< the set-up at rest

private:
    SingleGrainSettings settings_;
    double d_, kn_, kt_, W_, m_, overlap_, tc_, tg_, dt_;
    double penaltyAngle_;
    //! polygon grains: beta and the contact normal at the downstream contact, polygon -> disc
    double beta_, pivotNx_, pivotNy_;
    long nRamp_, nWindow_;
    std::optional<World> scene_;  //!< set in the constructor
    GrainFluidForces fluidForces_;
    IntegratorMaker newIntegrator_;   //!< of every run (and of the stable-step probe)

    //! The settings and d_ checked (dName: what d is called in the message)
    void checkSettings(const char* dName) const;
    //! deltaT = t_c/stepsPerContactTime checked against the integrator's stable step, the
    //! steps per run against maxStepsPerRun (tc_, tg_, kn_, W_ set)
    void setUpRuns();
    //! One run of the search, counted into s
    MotionResult run(double uStar, ThresholdSearch& s) const;
    void finish(ThresholdSearch& s, const MotionResult& atHi) const;
};

} // namespace dda
