// Drag and lift laws (physics.md, "Drag and lift laws"; paper eqs. 2-6; Ling 1995).
#include "TestScenes.hpp"
#include "dda/LingFluidForces.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

using namespace dda;

namespace {

constexpr double pi = 3.14159265358979323846;
const Fluid water{1000.0, 1.0e-6};

// u* [m/s] giving the particle Reynolds number Re* for a grain of diameter d [m] in water.
double uStarFor(double ReStar, double d) { return ReStar*water.nu/d; }

} // namespace

TEST(LingFluidForces, ZeroFrictionVelocityGivesZeroForces)
{
    FluidForceSettings ling;
    FluidForceSettings spalding;
    spalding.velocityModel = VelocityModel::spalding;
    for (const FluidForceSettings& s : {ling, spalding})
    {
        const GrainFlowForces f = lingForces(0.0, 1e-3, water, s);
        EXPECT_EQ(f.drag, 0.0);
        EXPECT_EQ(f.lift, 0.0);
        EXPECT_EQ(f.Vf, 0.0);
        EXPECT_EQ(f.shearRate, 0.0);
        EXPECT_EQ(f.Rep, 0.0);
        EXPECT_TRUE(std::isfinite(f.Cd));
    }
    const GrainFlowForces t = lingTurbulentForces(0.0, 1e-3, water, ling);
    EXPECT_EQ(t.drag, 0.0);
    EXPECT_EQ(t.lift, 0.0);
}

TEST(LingFluidForces, NegativeFrictionVelocityOrDiameterThrows)
{
    const FluidForceSettings s;
    EXPECT_THROW(lingForces(-1e-3, 1e-3, water, s), std::invalid_argument);
    EXPECT_THROW(lingForces(1e-3, 0.0, water, s), std::invalid_argument);
}

TEST(LingFluidForces, LaminarDragAndLiftFollowEquation2ForEveryDiameter)
{
    // paper eq. 2: F_d = (3/2) pi tau d^2, so F_d/(tau d^2) = 1.5 pi whatever d, and
    // F_l = (1/2) (u* d/nu) tau d^2 (Saffman form with C_L = 1).
    const FluidForceSettings s;
    for (double d : {1e-5, 1e-4, 1e-3})
        for (double ReStar : {0.01, 1.0, 29.0})
        {
            const double u = uStarFor(ReStar, d);
            const GrainFlowForces f = lingForces(u, d, water, s);
            ASSERT_TRUE(f.laminar);
            const double tauD2 = water.rho*u*u*d*d;
            EXPECT_NEAR(f.drag/tauD2, 1.5*pi, 1e-12) << "d = " << d << ", Re* = " << ReStar;
            EXPECT_NEAR(f.lift/tauD2, 0.5*ReStar, 1e-12*ReStar) << "d = " << d;
        }
}

TEST(LingFluidForces, LaminarVelocityIsLinearProfileAtHalfDiameter)
{
    const FluidForceSettings s;
    const double d = 1e-4, u = 0.05;  // Re* = 5
    const GrainFlowForces f = lingForces(u, d, water, s);
    EXPECT_NEAR(f.Vf, u*u*d/(2.0*water.nu), 1e-15);   // 0.125 m/s
    EXPECT_NEAR(f.shearRate, u*u/water.nu, 1e-9);      // 2500 1/s
    EXPECT_NEAR(f.Cd, 24.0/f.Rep, 1e-12);
}

TEST(LingFluidForces, SwitchesToTurbulentAtLaminarLimit)
{
    FluidForceSettings s;
    const double d = 1e-3;
    EXPECT_TRUE(lingForces(uStarFor(29.99, d), d, water, s).laminar);
    EXPECT_FALSE(lingForces(uStarFor(30.0, d), d, water, s).laminar);
    s.laminarLimit = 5.0;  // paper 7.1.2: "usually laminar for Re* < 5"
    EXPECT_TRUE(lingForces(uStarFor(4.99, d), d, water, s).laminar);
    EXPECT_FALSE(lingForces(uStarFor(5.0, d), d, water, s).laminar);
}

TEST(LingFluidForces, TurbulentVelocityIsRoughLogLawAtHalfDiameter)
{
    // V_f = 2.5 u* ln 15 = 6.770125502755525 u* (python3), G = 5 u*/d.
    const FluidForceSettings s;
    const double d = 2e-3, u = 0.03;  // Re* = 60
    const GrainFlowForces f = lingForces(u, d, water, s);
    ASSERT_FALSE(f.laminar);
    EXPECT_NEAR(f.Vf/u, 6.770125502755525, 1e-12);
    EXPECT_NEAR(f.shearRate, 5.0*u/d, 1e-9);
}

TEST(LingFluidForces, TurbulentDragUsesSchillerNaumannBelowRepThousand)
{
    // Re* = 40: Re_p = 40*2.5 ln 15 = 270.805, C_d = 24/Re_p (1 + 0.15 Re_p^0.687)
    // = 0.7121885288972215 (python3).
    const FluidForceSettings s;
    const double d = 1e-3, u = uStarFor(40.0, d);
    const GrainFlowForces f = lingForces(u, d, water, s);
    EXPECT_NEAR(f.Rep, 270.805020110221, 1e-9);
    EXPECT_NEAR(f.Cd, 0.7121885288972215, 1e-12);
    EXPECT_NEAR(f.drag, pi/8.0*f.Cd*water.rho*f.Vf*f.Vf*d*d, 1e-12*f.drag);
}

TEST(LingFluidForces, TurbulentDragUsesNewtonCdAboveRepThousand)
{
    const FluidForceSettings s;
    const double d = 5e-3, u = uStarFor(771.0, d);  // Re_p = 5220
    const GrainFlowForces f = lingForces(u, d, water, s);
    ASSERT_GT(f.Rep, 1000.0);
    EXPECT_DOUBLE_EQ(f.Cd, 0.44);
    EXPECT_NEAR(f.drag, pi/8.0*0.44*water.rho*f.Vf*f.Vf*d*d, 1e-12*f.drag);
    EXPECT_DOUBLE_EQ(schillerNaumannCd(1000.5, s), 0.44);
}

TEST(LingFluidForces, ForcesOverTauDSquaredDependOnlyOnReStar)
{
    // Dimensional analysis: at given Re*, F/(tau d^2) is the same for every d (both regimes,
    // both velocity models).
    FluidForceSettings ling;
    FluidForceSettings spalding;
    spalding.velocityModel = VelocityModel::spalding;
    for (const FluidForceSettings& s : {ling, spalding})
        for (double ReStar : {0.5, 10.0, 60.0, 800.0})
        {
            const double dRef = 1e-3, uRef = uStarFor(ReStar, dRef);
            const GrainFlowForces ref = lingForces(uRef, dRef, water, s);
            const double refD2 = water.rho*uRef*uRef*dRef*dRef;
            for (double d : {1e-5, 1e-2})
            {
                const double u = uStarFor(ReStar, d);
                const GrainFlowForces f = lingForces(u, d, water, s);
                const double tauD2 = water.rho*u*u*d*d;
                EXPECT_NEAR(f.drag/tauD2, ref.drag/refD2, 1e-10*ref.drag/refD2);
                EXPECT_NEAR(f.lift/tauD2, ref.lift/refD2, 1e-10*ref.lift/refD2);
            }
        }
}

TEST(LingFluidForces, LiftIsProportionalToLiftCoefficient)
{
    FluidForceSettings s;
    const double d = 1e-3, u = 0.01;
    const double l1 = lingForces(u, d, water, s).lift;
    s.liftCoefficient = 1.615;  // Saffman's constant
    EXPECT_NEAR(lingForces(u, d, water, s).lift, 1.615*l1, 1e-12*l1);
}

TEST(LingFluidForces, VelocityModelNamesRoundTrip)
{
    ddaTest::expectNamesRoundTrip<VelocityModel>(
        {{VelocityModel::lingSwitch, "ling"}, {VelocityModel::spalding, "spalding"}},
        [](const std::string& w, VelocityModel& m) { return parseVelocityModel(w, m); },
        "Spalding");
}

TEST(SpaldingFluidVelocity, ReducesToViscousSublayerForSmallYPlus)
{
    for (double yPlus : {1e-3, 0.1, 1.0, 3.0})
        EXPECT_NEAR(spaldingUPlus(yPlus), yPlus, 0.01*yPlus) << "y+ = " << yPlus;
    EXPECT_NEAR(spaldingSlope(0.1), 1.0, 1e-4);
}

TEST(SpaldingFluidVelocity, ReducesToLogLawForLargeYPlus)
{
    for (double yPlus : {300.0, 1e3, 1e4, 1e5})
    {
        const double logLaw = std::log(yPlus)/0.41 + 5.0;
        EXPECT_NEAR(spaldingUPlus(yPlus), logLaw, 0.01*logLaw) << "y+ = " << yPlus;
        // The slope converges more slowly (2% off at y+ = 300): checked from y+ = 1e3.
        if (yPlus >= 1e3)
            EXPECT_NEAR(spaldingSlope(yPlus), 1.0/(0.41*yPlus), 0.01/(0.41*yPlus));
    }
}

TEST(SpaldingFluidVelocity, UPlusInvertsYPlusAcrossBufferLayer)
{
    for (double uPlus : {0.0, 0.5, 5.0, 11.0, 15.0, 25.0, 40.0})
        EXPECT_NEAR(spaldingUPlus(spaldingYPlus(uPlus)), uPlus, 1e-12*std::max(1.0, uPlus));
}

TEST(SpaldingFluidVelocity, SlopeMatchesFiniteDifference)
{
    for (double yPlus : {2.0, 10.0, 30.0, 500.0})
    {
        const double h = 1e-5*yPlus;
        const double fd = (spaldingUPlus(yPlus + h) - spaldingUPlus(yPlus - h))/(2.0*h);
        EXPECT_NEAR(spaldingSlope(yPlus), fd, 1e-6*fd);
    }
}

TEST(SpaldingFluidVelocity, ForcesApproachPaperLaminarLawDeepInViscousSublayer)
{
    // z+ = Re*/2 = 0.005: linear profile, and Schiller-Naumann tends to Stokes drag.
    FluidForceSettings spalding;
    spalding.velocityModel = VelocityModel::spalding;
    const FluidForceSettings ling;
    const double d = 1e-5, u = uStarFor(0.01, d);
    const GrainFlowForces s = lingForces(u, d, water, spalding);
    const GrainFlowForces l = lingForces(u, d, water, ling);
    EXPECT_NEAR(s.Vf, l.Vf, 1e-6*l.Vf);
    EXPECT_NEAR(s.shearRate, l.shearRate, 1e-6*l.shearRate);
    EXPECT_NEAR(s.lift, l.lift, 1e-6*l.lift);
    EXPECT_NEAR(s.drag, l.drag, 1e-3*l.drag);
}
