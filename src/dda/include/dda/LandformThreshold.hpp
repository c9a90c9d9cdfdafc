#pragma once
// Incipient transport of a triangular bedform (paper 7.2; physics.md "Bedforms") under a
// PRESCRIBED bed shear (no CFD): the heap of Landform.hpp, settled, then loaded on its exposed
// grains with Ling's drag and lift (GrainFluidForces.hpp) for a friction velocity u*_0, and
// the threshold u*_0 found by bisection on a sediment-flux criterion.
//
// Set-up, for one geometry (alpha, d, nBase) and material:
//   stiffness  kn = knScaled W/d (kt scaled with it), as in SingleGrainThreshold.hpp, so the
//              problem is the same dimensionless one at every d; knScaled <= 0: kn as given
//   step       dt = the explicit integrator's stable step of the heap (ExplicitIntegrator.hpp)
//   settling   Settling.hpp: settleTime t_g with contact damping max(normalDamping,
//              settleDamping) and the background damping c = settleViscousRate/t_g, then
//              restTime t_g with the run's own contact damping and no background damping:
//              its residual motion is restReport(). Every run starts from this state.
//   time scale t_g = sqrt(d/g'), g' = (s - 1)/s g, as in SingleGrainThreshold.hpp.
//
// The prescribed shear (flow along +x, from left to right; the heap's crest at x = 0):
//   exposed grains  discs owning at least minExposedWidth d of the upper envelope seen from
//                   above (Exposure.hpp, normal +y), recomputed every exposureInterval steps;
//                   fixed discs take part in the envelope but get no load
//   local frame     tangent t from the exposed neighbours tangentNeighbours places before and
//                   after the grain along the envelope (the chord between them), oriented
//                   downstream (t_x > 0); normal n = t rotated +90 degrees (into the fluid)
//   u* of a grain   uniform:      u* = u*_0
//                   crestSpeedUp: u* = u*_0 (1 + k zeta), zeta = (y - y_toe)/(y_crest - y_toe)
//                                 clipped to [0, 1], the grain's height on the heap (y of the
//                                 centres: toe = base row, crest = apex of the settled heap)
//                   wallShear:    u* = u*_0 |f(x/d)|, f the signed u*/u*_ref of the coupled
//                                 solver's bed shear over a heap of the same shape
//                                 (WallShearProfile.hpp); where f < 0 the drag points
//                                 upstream (-t)
//                   on the lee face (x > 0) u* is further multiplied by leeFactor.
//   The crest speed-up is a simple assumption, not a model from the paper: the paper's FEM
//   flow is not available, and it only says (7.2.2) that the velocity gradient is high on
//   the top of the landform. Its form follows the linear theory of flow over low hills
//   (Jackson & Hunt 1975, Q. J. R. Meteorol. Soc. 101:929), where the fractional speed-up
//   grows toward the crest and scales with the hill's slope; k is the crest value, a setting.
//   leeFactor < 1 stands for the sheltering by flow separation in the lee of a bedform
//   (separation for lee slopes steeper than about 10-20 degrees); 1 = no sheltering.
//   Loads: drag along t (downstream), lift along n, at the centre (GrainFluidForces.hpp, both
//   shapes); an exposed grain that is not on the bed (touches no wall and no disc that is
//   still in its place: in flight after it left) gets the drag alone, along +x (Ling's lift
//   is that of a grain at the bed); ramped in smoothly over rampTime t_g ((1 - cos)/2, as SingleGrainThreshold.hpp,
//   so that the contact springs stay quasi-static), then held for window t_g.
//
// The flux criterion (paper 7.2.2: motion "when the particles flux is greater than a given
// quantity, see [8] (Wiberg & Smith 1985), that is equal to an equivalent number of
// particles"): a free grain "leaves its place" when its centre has moved more than
// leaveFraction d from where the run started. With N the grains that left during a run of
// full-load duration T = window t_g over the bed length L = the heap's base length, the
// entrainment flux per unit bed length and its dimensionless form (Einstein's normalisation,
// grain volume counted as d^3, i.e. q = N d^3/(T L) [m^2/s] per unit width of bed):
//     q* = q / (sqrt((s - 1) g d) d) = N d^2 / (T L sqrt((s - 1) g d))
// The bed is in motion when q* >= fluxThreshold. The paper gives no number for the threshold
// (it refers to [8] for the idea); fluxThreshold is a setting. Its default, 1e-3, is of the
// order of the "reference transport" rates used to define a threshold from transport data
// (e.g. Parker et al.'s W* = 0.002) and is a choice of this code, not a value of [8]. With the
// default window and heaps of ~100 base grains it amounts to about one grain leaving: so
// "threshold" here is the u* at which the first grains leave within the window. The count is
// monotone in time, so a run stops as soon as N reaches the count that makes q* the threshold.
//
// Bisection on u*_0 (theta = rho_f u*_0^2/((rho_s - rho_f) g d), u*_0 the upstream value):
// bracket from theta 0.3x .. 3x of an estimate, expanded by 4x in theta until it brackets,
// then halved in log u* until (theta_hi - theta_lo)/theta <= relativeWidth, as
// SingleGrainThreshold::bisection. Every run starts from the same settled state: runs and
// searches are deterministic.

#include "dda/ContactLaw.hpp"
#include "dda/ExplicitIntegrator.hpp"
#include "dda/Fluid.hpp"
#include "dda/GrainFluidForces.hpp"
#include "dda/Integrator.hpp"
#include "dda/Landform.hpp"
#include "dda/LingFluidForces.hpp"
#include "dda/ParticleShape.hpp"
#include "dda/Settling.hpp"
#include "dda/ShearProfileLaw.hpp"
#include "dda/WallShearProfile.hpp"
#include "dda/World.hpp"

#include <algorithm>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace dda {

enum class ShearProfile
{
    uniform,       //!< u* = u*_0 on every exposed grain ("uniform")
    crestSpeedUp,  //!< u* = u*_0 (1 + k zeta) ("crestSpeedUp")
    wallShear      //!< u* = u*_0 |f(x/d)| from the coupled solver ("wallShear")
};

//! "uniform" / "crestSpeedUp" / "wallShear"
const char* toString(ShearProfile profile);
//! Parses the names of toString; false for anything else.
bool parseShearProfile(const std::string& word, ShearProfile& profile);

struct PrescribedShear
{
    ShearProfile profile = ShearProfile::uniform;
    double speedUp = 0.5;           //!< k [-], crestSpeedUp only, >= 0
    double leeFactor = 1.0;         //!< u* multiplier on the lee face (x > 0) [-], >= 0
    int tangentNeighbours = 2;      //!< exposed neighbours each side for the tangent, >= 1
    double minExposedWidth = 0.25;  //!< exposed if owning >= this d of the envelope [-]
    int exposureInterval = 10;      //!< steps between exposure updates, >= 1
    WallShearProfile wall;          //!< wallShear only: the profile, not empty
    //! A profile of the user's (ShearProfileLaw.hpp); when set it replaces profile.
    std::shared_ptr<const ShearProfileLaw> law;
};

struct LandformThresholdSettings
{
    // --- material and flow -------------------------------------------------------------
    ParticleShape shape = ParticleShape::sphere;
    double g = 9.81;                //!< |gravity| [m/s^2], > 0, along -y
    Fluid fluid;
    double rhoS = 2650.0;           //!< [kg/m^3], > rho_f
    ContactSettings contact;        //!< mu, kt/kn, normalDamping; kn only if knScaled <= 0
    FluidForceSettings forces;

    // --- DDA ------------------------------------------------------------------------------
    std::string integrator = "explicit";  //!< IntegratorFactory name; dt is the explicit step
    ExplicitSettings explicitSettings;
    ImplicitSettings implicitSettings;
    //! When set, builds the integrator of the settling and of every run in place of
    //! makeIntegrator(integrator, explicitSettings, implicitSettings)
    IntegratorMaker newIntegrator;
    double knScaled = 1.0e4;        //!< kn d/W [-]; <= 0: contact.kn as given

    // --- settling ---------------------------------------------------------------------------
    double settleTime = 10.0;       //!< [t_g], >= 0
    double settleDamping = 0.3;     //!< contact damping ratio while settling if larger [-]
    double settleViscousRate = 2.0; //!< background damping while settling [1/t_g], >= 0
    double restTime = 2.0;          //!< [t_g], > 0: the no-flow window after settling

    // --- runs -------------------------------------------------------------------------------
    PrescribedShear shear;
    double rampTime = 1.0;          //!< [t_g], >= 0
    double window = 5.0;            //!< [t_g], > 0
    double leaveFraction = 0.5;     //!< a grain left its place: moved > leaveFraction d [-]
    double fluxThreshold = 1.0e-3;  //!< q*_c [-], > 0 (see the file comment)
    long maxStepsPerRun = 20000000; //!< a run longer than this throws
};

//! A grain that left its place during a run.
struct Departure
{
    int disc = 0;
    double time = 0.0;           //!< since the run's start [s]
    double x0 = 0.0, y0 = 0.0;   //!< where it was [m]
    double dx = 0.0, dy = 0.0;   //!< its displacement when it crossed leaveFraction d [m]
    double rotation = 0.0;       //!< its rotation then [rad], ccw positive
    double zeta = 0.0;           //!< its height on the heap, 0 toe .. 1 crest [-]
    bool lifted = false;         //!< it touched nothing then
    bool upstreamFace() const { return x0 < 0.0; }
    bool upwards() const { return dy > 0.0; }   //!< it climbed
    //! rolling: |rotation| r above half the displacement (as SingleGrainThreshold.hpp)
    bool rolling(double d) const;
};

struct LandformRun
{
    bool moving = false;
    double uStar = 0.0;        //!< u*_0 [m/s]
    double qStar = 0.0;        //!< N d^2/(T L sqrt((s-1) g d)), N at the run's end [-]
    int left = 0;              //!< grains that left their place
    int exposed = 0;           //!< exposed free grains at the start
    double time = 0.0;         //!< simulated [s]
    long steps = 0;
    double largestDisplacement = 0.0;  //!< of a free grain at the end [d]
    std::vector<Departure> departures; //!< in the order they left
};

struct LandformSearch
{
    double uStarLo = 0.0, uStarHi = 0.0;  //!< still at lo, moving at hi [m/s]
    double thetaLo = 0.0, thetaHi = 0.0;
    double theta = 0.0;                   //!< (thetaLo + thetaHi)/2
    double uStar = 0.0;                   //!< of theta [m/s]
    double relativeWidth = 0.0;
    int runs = 0;
    long steps = 0;
    LandformRun atHi;                     //!< the run at uStarHi (where motion starts)
};

//! Called every `interval` steps of a run (and at its start and end): the world, the time
//! since the run's start [s], each disc's displacement from the run's start [m].
using RunObserver = std::function<void(const World&, double, const std::vector<double>&)>;

class LandformThreshold
{
public:
    //! Builds, checks and settles the heap. Throws dda::Error naming the bad setting, and for
    //! alpha >= atan(mu): the heap would collapse (paper 7.2.1; also refused when mu = 0).
    LandformThreshold(const LandformThresholdSettings& settings, const LandformGeometry& geometry);

    //! One run at u*_0 [m/s]; observer (optional) every observeInterval steps.
    //! stopEarly false: run the whole window even when the threshold count is reached.
    LandformRun run(double uStar, const RunObserver& observer = {}, long observeInterval = 0,
                    bool stopEarly = true) const;

    //! See the file comment. uStarEstimate [m/s] places the start bracket.
    LandformSearch bisection(double relativeWidth, double uStarEstimate, int maxRuns = 60) const;

    double theta(double uStar) const;
    double uStarOfTheta(double theta) const;
    double ReStar(double uStar) const { return uStar*geometry_.d/settings_.fluid.nu; }

    const Landform& heap() const { return heap_; }       //!< as generated
    const World& settled() const { return *settled_; }   //!< the start of every run
    const SettleReport& settleReport() const { return settleReport_; }
    const SettleReport& restReport() const { return restReport_; }
    double kn() const { return kn_; }
    double deltaT() const { return dt_; }
    double grainTime() const { return tg_; }
    double bedLength() const { return heap_.baseLength(); }
    //! Grains that must leave in a run for q* >= fluxThreshold (>= 1)
    int thresholdCount() const { return nThreshold_; }
    long stepsPerRun() const { return nRamp_ + nWindow_; }
    //! The local u*/u*_0 of a grain at height zeta on the given face (x < 0: upstream)
    double shearFactor(double zeta, bool leeFace) const;
    //! The u*/u*_0 of a grain at x [m] (wallShear; signed: < 0 for a flow upstream)
    double wallShearFactor(double x) const;
    //! The largest u*/u*_0 on the heap: 1 + speedUp (crestSpeedUp), 1 (uniform), the largest
    //! |f| of the table (wallShear), the law's (a user's)
    double largestShearFactor() const;
    //! The profile of the runs: shear.law, or the library's of shear.profile
    const ShearProfileLaw& shearLaw() const { return *shearLaw_; }

private:
    LandformThresholdSettings settings_;
    LandformGeometry geometry_;
    Landform heap_;
    std::optional<World> settled_;
    SettleReport settleReport_, restReport_;
    double kn_ = 0, dt_ = 0, tg_ = 0, yToe_ = 0, yCrest_ = 0;
    long nRamp_ = 0, nWindow_ = 0;
    int nThreshold_ = 1;
    GrainFluidForces forces_;
    std::shared_ptr<const ShearProfileLaw> shearLaw_;
};

} // namespace dda
