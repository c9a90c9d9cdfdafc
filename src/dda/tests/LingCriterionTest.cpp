// Single grain on a bed (physics.md, "Single grain on a bed" and "Drag and lift laws").
#include "TestScenes.hpp"
#include "dda/LingCriterion.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace dda;

namespace {

// physics.md regression set: s = 2.65, nu = 1e-6, g = 9.81, rho_f = 1000, sphere.
const Fluid water{1000.0, 1.0e-6};
constexpr double rhoS = 2650.0, g = 9.81;

CriticalShear solve(ThresholdLimit limit, double d, const FluidForceSettings& f = {})
{
    return lingCriticalShear(limit, d, rhoS, g, water, f);
}

//! The default (Ling's switch) and the Spalding velocity model.
std::vector<FluidForceSettings> bothVelocityModels()
{
    FluidForceSettings spalding;
    spalding.velocityModel = VelocityModel::spalding;
    return {FluidForceSettings{}, spalding};
}

// Grain diameter whose rolling threshold has the given Re* (Re* increases with d), by
// bisection on log d: independent of lingThetaAtReStar.
double diameterForReStar(double ReStar, const FluidForceSettings& f = {})
{
    double lo = std::log(1e-7), hi = std::log(1.0);
    for (int it = 0; it < 200 && hi - lo > 1e-13; ++it)
    {
        const double mid = 0.5*(lo + hi);
        if (solve(ThresholdLimit::rolling, std::exp(mid), f).ReStar < ReStar) lo = mid;
        else hi = mid;
    }
    return std::exp(0.5*(lo + hi));
}

std::vector<double> logSpaced(double a, double b, int n)
{
    std::vector<double> v;
    for (int i = 0; i < n; ++i) v.push_back(a*std::pow(b/a, double(i)/(n - 1)));
    return v;
}

} // namespace

TEST(LingCriterion, StokesLimitIsOneOverNineRootThree)
{
    const double stokes = 1.0/(9.0*std::sqrt(3.0));  // 0.06415002990995843
    EXPECT_NEAR(lingLaminarRollingTheta(0.0), stokes, 1e-15);
    // Root solve for a 1 micron grain: Re* ~ 1e-3, theta within 1e-5 of the limit.
    const CriticalShear c = solve(ThresholdLimit::rolling, 1e-6);
    EXPECT_LT(c.ReStar, 2e-3);
    EXPECT_NEAR(c.theta, stokes, 1e-5);
    EXPECT_LT(c.theta, stokes);
    // Approaches the limit from below as the grain shrinks.
    EXPECT_LT(solve(ThresholdLimit::rolling, 2e-5).theta, c.theta);
}

TEST(LingCriterion, RollingThresholdMatchesPhysicsMdRegressionValues)
{
    struct Point { double ReStar, theta; };
    // physics.md, Drag and lift laws (rounded to the printed digits).
    const Point printed[] = {{0.032, 0.064}, {0.99, 0.060}, {4.7, 0.050},
                             {21.0, 0.028}, {119.0, 0.032}, {771.0, 0.037}};
    for (const Point& p : printed)
    {
        const double d = diameterForReStar(p.ReStar);
        const CriticalShear c = solve(ThresholdLimit::rolling, d);
        EXPECT_NEAR(c.ReStar, p.ReStar, 1e-6*p.ReStar);
        EXPECT_NEAR(c.theta, p.theta, 0.0005) << "Re* = " << p.ReStar << ", d = " << d;
        EXPECT_FALSE(c.atRegimeSwitch);
        EXPECT_EQ(c.laminar, p.ReStar < 30.0);
    }
}

TEST(LingCriterion, LaminarClosedFormEqualsRootSolve)
{
    for (double d : logSpaced(2e-6, 1e-3, 25))
    {
        const CriticalShear c = solve(ThresholdLimit::rolling, d);
        if (!c.laminar) continue;
        EXPECT_NEAR(c.theta, lingLaminarRollingTheta(c.ReStar), 1e-11*c.theta) << "d = " << d;
    }
    // Some of those grains really are laminar (Re* < 30 up to d ~ 1.2 mm).
    EXPECT_TRUE(solve(ThresholdLimit::rolling, 1e-3).laminar);
}

TEST(LingCriterion, ThetaAtReStarEqualsRootSolveAwayFromTheSwitch)
{
    for (const FluidForceSettings& f : bothVelocityModels())
        for (ThresholdLimit limit : {ThresholdLimit::rolling, ThresholdLimit::lifting})
            for (double d : logSpaced(1e-6, 5e-2, 20))
            {
                const CriticalShear c = lingCriticalShear(limit, d, rhoS, g, water, f);
                if (c.atRegimeSwitch) continue;
                EXPECT_NEAR(c.theta, lingThetaAtReStar(limit, c.ReStar, f), 1e-9*c.theta)
                    << toString(limit) << ", " << toString(f.velocityModel) << ", d = " << d;
            }
}

TEST(LingCriterion, ForceBalanceHoldsAtTheThreshold)
{
    const FluidForceSettings f;
    const double tanC = std::sqrt(3.0);
    for (double d : {1e-5, 3e-4, 5e-3})
    {
        const double W = submergedWeight(ParticleShape::sphere, d, rhoS, g, water);
        const CriticalShear r = solve(ThresholdLimit::rolling, d);
        const GrainFlowForces fr = lingForces(r.uStar, d, water, f);
        EXPECT_NEAR(fr.lift + fr.drag*tanC, W, 1e-10*W);
        const CriticalShear l = solve(ThresholdLimit::lifting, d);
        EXPECT_NEAR(lingForces(l.uStar, d, water, f).lift, W, 1e-10*W);
    }
}

TEST(LingCriterion, RollingThresholdSitsAtRegimeSwitchForIntermediateGrains)
{
    // Just below Re* = 30 the laminar balance gives theta = 0.02261, just above the turbulent
    // one 0.01889: grains with Re_p^2 = Re*^2/theta between 900/0.02261 and 900/0.01889
    // (d between 1.36 and 1.44 mm here) hold until the switch and move at it.
    const CriticalShear c = solve(ThresholdLimit::rolling, 1.4e-3);
    EXPECT_TRUE(c.atRegimeSwitch);
    EXPECT_FALSE(c.laminar);
    EXPECT_NEAR(c.ReStar, 30.0, 1e-12);
    EXPECT_GT(c.theta, lingThetaAtReStar(ThresholdLimit::rolling, 30.0, {}));
    EXPECT_LT(c.theta, lingLaminarRollingTheta(30.0));
    // Either side of that band the solution is a true root.
    EXPECT_FALSE(solve(ThresholdLimit::rolling, 1.3e-3).atRegimeSwitch);
    EXPECT_FALSE(solve(ThresholdLimit::rolling, 1.5e-3).atRegimeSwitch);
}

TEST(LingCriterion, LiftingLimitLiesAboveRollingLimit)
{
    for (const FluidForceSettings& f : bothVelocityModels())
        for (double d : logSpaced(1e-6, 1e-1, 40))
        {
            const CriticalShear r = lingCriticalShear(ThresholdLimit::rolling, d, rhoS, g, water, f);
            const CriticalShear l = lingCriticalShear(ThresholdLimit::lifting, d, rhoS, g, water, f);
            EXPECT_GT(l.theta, r.theta) << toString(f.velocityModel) << ", d = " << d;
            EXPECT_GT(l.uStar, r.uStar);
        }
}

TEST(LingCriterion, LaminarLimitSettingMovesTheSwitch)
{
    // With Re_lam = 5 (paper 7.1.2) a grain at Re* ~ 20 is judged with the turbulent law.
    FluidForceSettings f;
    f.laminarLimit = 5.0;
    const CriticalShear c = solve(ThresholdLimit::rolling, 8e-4, f);
    EXPECT_FALSE(c.laminar);
    EXPECT_GT(c.ReStar, 5.0);
    EXPECT_NEAR(c.theta, lingThetaAtReStar(ThresholdLimit::rolling, c.ReStar, f), 1e-9);
    EXPECT_TRUE(solve(ThresholdLimit::rolling, 8e-4).laminar);
}

TEST(LingCriterion, SpaldingCurveIsContinuousAndSharesTheStokesLimit)
{
    FluidForceSettings f;
    f.velocityModel = VelocityModel::spalding;
    double previous = -1.0;
    for (double d : logSpaced(2e-4, 5e-3, 200))  // Re* from ~1 to ~400, through 30
    {
        const CriticalShear c = solve(ThresholdLimit::rolling, d, f);
        EXPECT_FALSE(c.atRegimeSwitch);
        if (previous > 0.0) EXPECT_NEAR(c.theta, previous, 0.02*previous) << "d = " << d;
        previous = c.theta;
    }
    EXPECT_NEAR(solve(ThresholdLimit::rolling, 2e-6, f).theta, 1.0/(9.0*std::sqrt(3.0)), 1e-4);
}

TEST(LingCriterion, ThresholdLimitNamesRoundTrip)
{
    ddaTest::expectNamesRoundTrip<ThresholdLimit>(
        {{ThresholdLimit::lifting, "lifting"}, {ThresholdLimit::rolling, "rolling"}},
        [](const std::string& w, ThresholdLimit& l) { return parseThresholdLimit(w, l); },
        "sliding");
}
