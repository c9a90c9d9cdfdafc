// The single-grain experiment run with the DDA (SingleGrainThreshold.hpp; paper 7.1, Fig. 1;
// physics.md "Single grain on a bed"): the set-up starts at equilibrium, and the searched
// threshold brackets Ling's analytic rolling limit at the penalty's contact angle.
#include "dda/Error.hpp"
#include "dda/LingCriterion.hpp"
#include "dda/SingleGrainThreshold.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

using namespace dda;

namespace {

constexpr double pi = 3.14159265358979323846;

SingleGrainSettings quartzInWater(double mu = 0.5)
{
    SingleGrainSettings s;
    s.fluid = Fluid{1000.0, 1.0e-6};
    s.rhoS = 2650.0;
    s.g = 9.81;
    s.contact = {1e7, mu > 0 ? 1e7 : 0.0, mu, 0.0};
    s.knScaled = 1e4;
    return s;
}

CriticalShear ling(const SingleGrainSettings& s, double d)
{
    return lingCriticalShear(ThresholdLimit::rolling, d, s.rhoS, s.g, s.fluid, s.forces);
}

std::string message(const SingleGrainSettings& s, double d)
{
    try { SingleGrainThreshold t(s, d); }
    catch (const Error& e) { return e.what(); }
    return "";
}

} // namespace

TEST(SingleGrainThreshold, SeatedAtTheStaticOverlapOfItsSubmergedWeight)
{
    const double d = 1e-3;
    const SingleGrainThreshold t(quartzInWater(), d);
    // W = (rho_s - rho_f) g pi d^3/6, kn = 1e4 W/d; each contact carries W/(2 sin a)
    const double W = 1650.0*9.81*pi*d*d*d/6.0;
    EXPECT_NEAR(t.weight(), W, 1e-12*W);
    EXPECT_NEAR(t.kn(), 1e4*W/d, 1e-9*t.kn());
    EXPECT_NEAR(t.staticOverlap(), 1.0/(std::sqrt(3.0)*1e4), 1e-8);   // a ~ 60 deg
    const World& w = t.scene();
    ASSERT_EQ(w.contacts.size(), 2u);
    // equilibrium: the two contact forces carry W exactly; a is 60 deg less O(delta/d)
    const Disc& g3 = w.discs[2];
    const double sinA = (g3.y - w.discs[0].y)/std::hypot(g3.x - w.discs[0].x, g3.y - w.discs[0].y);
    for (const Contact& c : w.contacts.contacts)
    {
        EXPECT_NEAR(2.0*c.fN*sinA, W, 1e-9*W);
        EXPECT_NEAR(c.fN, W/std::sqrt(3.0), 1e-4*W);
    }
    // at rest with no flow: nothing moves over a full run
    const MotionResult r = t.isMoving(0.0);
    EXPECT_FALSE(r.moving);
    EXPECT_LT(r.displacement, 1e-9);
    EXPECT_EQ(r.steps, t.rampSteps() + t.windowSteps());
}

TEST(SingleGrainThreshold, TimeScalesComeFromTheContactAndTheGrain)
{
    const double d = 1e-4;
    const SingleGrainSettings s = quartzInWater();
    const SingleGrainThreshold t(s, d);
    const double m = t.mass();
    // tangential oscillation (m/(1 + m r^2/I) = 2m/7 for a sphere, kt = kn) is the faster one
    EXPECT_NEAR(t.contactTime(), pi*std::sqrt(2.0/7.0*m/t.kt()), 1e-12*t.contactTime());
    EXPECT_NEAR(t.deltaT(), t.contactTime()/20.0, 1e-15);
    EXPECT_NEAR(t.grainTime(), std::sqrt(d/(1650.0/2650.0*9.81)), 1e-12);
    // knScaled fixes the steps per run at every size
    const SingleGrainThreshold big(s, 1e-2);
    EXPECT_EQ(big.windowSteps(), t.windowSteps());
}

TEST(SingleGrainThreshold, PenaltyTiltsTheContactAngleAboveSixtyDegrees)
{
    const double d = 1e-3;
    const SingleGrainSettings s = quartzInWater();
    const SingleGrainThreshold t(s, d);
    const double a = t.penaltyContactAngle();
    // cos a = (1 - eps)/2, eps = N2/(kn d) with N2 <= W/sin 60: 60 deg < a < 60 deg + eps/sqrt 3
    EXPECT_GT(a, pi/3.0);
    EXPECT_LT(a - pi/3.0, 1.1547e-4/std::sqrt(3.0)*1.01);
    const double th = ling(s, d).theta;
    EXPECT_LT(t.penaltyRollingTheta(), th);
    EXPECT_GT(t.penaltyRollingTheta(), th*(1.0 - 3.08e-4));
}

TEST(SingleGrainThreshold, StillBelowAndMovingAboveTheThreshold)
{
    const double d = 1e-3;
    const SingleGrainSettings s = quartzInWater();
    const SingleGrainThreshold t(s, d);
    const double u = t.uStarOfTheta(t.penaltyRollingTheta());
    EXPECT_FALSE(t.isMoving(0.995*u).moving);
    const MotionResult r = t.isMoving(1.005*u);
    EXPECT_TRUE(r.moving);
    EXPECT_EQ(r.mode, MotionMode::rolling);
    EXPECT_GT(r.displacement, s.motionTolerance);
    EXPECT_LT(r.rotation, 0.0);   // rolls clockwise over the downstream grain
}

TEST(SingleGrainThreshold, BisectionBracketsTheAnalyticLimitInFewRuns)
{
    for (double d : {1e-5, 3e-3})   // laminar (Re* 0.03) and turbulent (Re* 120)
    {
        const SingleGrainSettings s = quartzInWater();
        const SingleGrainThreshold t(s, d);
        const CriticalShear c = ling(s, d);
        const ThresholdSearch b = t.bisection(0.002, c.uStar);
        EXPECT_LE(b.relativeWidth, 0.002);
        EXPECT_LE(b.thetaLo, t.penaltyRollingTheta()) << d;
        EXPECT_GE(b.thetaHi, t.penaltyRollingTheta()) << d;
        EXPECT_NEAR(b.theta/c.theta, 1.0, 0.002) << d;
        EXPECT_LE(b.runs, 14);        // ceil(log2(ln 10/ln 1.002)) + 2 = 13
        EXPECT_EQ(b.mode, MotionMode::rolling);
    }
}

TEST(SingleGrainThreshold, ABadEstimateOnlyCostsRuns)
{
    const double d = 1e-3;
    const SingleGrainSettings s = quartzInWater();
    const SingleGrainThreshold t(s, d);
    const double u = ling(s, d).uStar;
    const ThresholdSearch good = t.bisection(0.002, u);
    for (double wrong : {0.1, 10.0})
    {
        const ThresholdSearch b = t.bisection(0.002, wrong*u);
        EXPECT_GT(b.runs, good.runs);
        EXPECT_LE(b.thetaLo, t.penaltyRollingTheta());
        EXPECT_GE(b.thetaHi, t.penaltyRollingTheta());
    }
}

TEST(SingleGrainThreshold, FrictionlessGrainSlidesOverTheSameThreshold)
{
    const double d = 1e-3;
    const SingleGrainSettings s = quartzInWater(0.0);
    const SingleGrainThreshold t(s, d);
    const ThresholdSearch b = t.bisection(0.002, ling(s, d).uStar);
    EXPECT_EQ(b.mode, MotionMode::sliding);
    EXPECT_LE(b.thetaLo, t.penaltyRollingTheta());
    EXPECT_GE(b.thetaHi, t.penaltyRollingTheta());
}

TEST(SingleGrainThreshold, RampNeedsManyMoreRunsForTheSameBracket)
{
    const double d = 1e-3;
    const SingleGrainSettings s = quartzInWater();
    const SingleGrainThreshold t(s, d);
    const double u = ling(s, d).uStar;
    const ThresholdSearch r = t.ramp(0.95*u, 0.002*u);
    EXPECT_LE(r.thetaLo, t.penaltyRollingTheta());
    EXPECT_GE(r.thetaHi, t.penaltyRollingTheta());
    EXPECT_GT(r.runs, 20);
    EXPECT_LT(t.bisection(r.relativeWidth, u).runs, r.runs);
    EXPECT_THROW(t.ramp(2.0*u, 0.01*u), Error);   // moving at the start
}

TEST(SingleGrainThreshold, CylinderHasTheSpheresThreshold)
{
    // fluid force per unit volume as the sphere's (GrainFluidForces.hpp): same F/W, same theta
    const double d = 1e-3;
    SingleGrainSettings s = quartzInWater();
    s.shape = ParticleShape::cylinder;
    const SingleGrainThreshold t(s, d);
    const ThresholdSearch b = t.bisection(0.002, ling(s, d).uStar);
    EXPECT_LE(b.thetaLo, t.penaltyRollingTheta());
    EXPECT_GE(b.thetaHi, t.penaltyRollingTheta());
    EXPECT_NEAR(b.theta/ling(s, d).theta, 1.0, 0.002);
}

TEST(SingleGrainThreshold, BadSettingsNameTheSettingToChange)
{
    SingleGrainSettings soft = quartzInWater();
    soft.knScaled = 10.0;
    EXPECT_NE(message(soft, 1e-3).find("maxStaticOverlap"), std::string::npos);

    SingleGrainSettings givenKn = quartzInWater();
    givenKn.knScaled = 0.0;            // contact.kn = 1e7 N/m for a 10 um grain: too stiff
    const std::string m = message(givenKn, 1e-5);
    EXPECT_NE(m.find("maxStepsPerRun"), std::string::npos) << m;
    EXPECT_NE(m.find("knScaled"), std::string::npos) << m;

    SingleGrainSettings coarse = quartzInWater();
    coarse.stepsPerContactTime = 2.0;  // above the explicit stable step
    EXPECT_NE(message(coarse, 1e-3).find("stepsPerContactTime"), std::string::npos);

    SingleGrainSettings w = quartzInWater();
    w.window = 0.0;
    EXPECT_NE(message(w, 1e-3).find("window"), std::string::npos);

    SingleGrainSettings floating = quartzInWater();
    floating.rhoS = 900.0;
    EXPECT_NE(message(floating, 1e-3).find("floats"), std::string::npos);

    EXPECT_NE(message(quartzInWater(), -1e-3).find("grain diameter"), std::string::npos);
}
