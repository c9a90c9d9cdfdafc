// Experimental Shields fits (physics.md, "Experimental Shields curve").
// The expected numbers below were computed by hand from the formulas in physics.md with
// python3 -c (independently of this code) and pasted as literals.
#include "dda/ShieldsCurves.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

using namespace dda;

namespace {
constexpr double s = 2.65, g = 9.81, nu = 1e-6;
}

TEST(ShieldsCurves, PaphitisMatchesHandComputedValues)
{
    EXPECT_NEAR(paphitisTheta(0.1), 0.1852563573249478, 1e-14);
    EXPECT_NEAR(paphitisTheta(1.0), 0.10879182082532932, 1e-14);
    EXPECT_NEAR(paphitisTheta(10.0), 0.03601325250365611, 1e-14);
    EXPECT_NEAR(paphitisTheta(100.0), 0.04195290699628562, 1e-14);
    EXPECT_NEAR(paphitisTheta(1000.0), 0.04768780203109039, 1e-14);
}

TEST(ShieldsCurves, PaphitisTendsToItsSmallAndLargeReStarLimits)
{
    EXPECT_NEAR(paphitisTheta(1e-9), 0.188 + 0.0475*0.301, 1e-8);  // 0.2022975
    EXPECT_NEAR(paphitisTheta(1e7), 0.0475, 1e-7);
}

TEST(ShieldsCurves, SoulsbyWhitehouseMatchesHandComputedValues)
{
    EXPECT_NEAR(soulsbyWhitehouseTheta(1.0), 0.13745270933176482, 1e-14);
    EXPECT_NEAR(soulsbyWhitehouseTheta(10.0), 0.033046731657634075, 1e-14);
    EXPECT_NEAR(soulsbyWhitehouseTheta(100.0), 0.050035898264961506, 1e-14);
}

TEST(ShieldsCurves, BrownlieMatchesHandComputedValues)
{
    EXPECT_NEAR(brownlieTheta(1.0), 0.2200000011971574, 1e-14);
    EXPECT_NEAR(brownlieTheta(10.0), 0.05595973180420918, 1e-14);
    EXPECT_NEAR(brownlieTheta(100.0), 0.03348368040532862, 1e-14);
    EXPECT_NEAR(brownlieTheta(1000.0), 0.04878846239792667, 1e-14);
}

TEST(ShieldsCurves, GrainSizeNumbersOfMillimetreQuartzSand)
{
    EXPECT_NEAR(dimensionlessGrainSize(1e-3, s, g, nu), 25.295949400213466, 1e-10);
    EXPECT_NEAR(grainReynolds(1e-3, s, g, nu), 127.22617655184015, 1e-10);
}

TEST(ShieldsCurves, FitPointsOfMillimetreQuartzSandMatchHandComputedValues)
{
    // Paphitis by fixed-point iteration of Re* = Re_p sqrt(theta(Re*)) in python3.
    const ShieldsPoint p = shieldsFitPoint(ShieldsFit::paphitis2001, 1e-3, s, g, nu);
    EXPECT_NEAR(p.ReStar, 22.691810918449352, 1e-9);
    EXPECT_NEAR(p.theta, 0.03181158883999982, 1e-12);
    const ShieldsPoint w = shieldsFitPoint(ShieldsFit::soulsbyWhitehouse1997, 1e-3, s, g, nu);
    EXPECT_NEAR(w.ReStar, 22.546507639421286, 1e-9);
    EXPECT_NEAR(w.theta, 0.0314054926472358, 1e-12);
    const ShieldsPoint b = shieldsFitPoint(ShieldsFit::brownlie1981, 1e-3, s, g, nu);
    EXPECT_NEAR(b.ReStar, 23.733698518293387, 1e-9);
    EXPECT_NEAR(b.theta, 0.03479989159838394, 1e-12);
}

TEST(ShieldsCurves, FitPointsAreOnTheirOwnCurveAndConsistentInUStar)
{
    for (ShieldsFit fit : {ShieldsFit::paphitis2001, ShieldsFit::soulsbyWhitehouse1997,
                           ShieldsFit::brownlie1981})
        for (double d : {1e-6, 1e-5, 1e-4, 1e-3, 1e-2, 1e-1})
        {
            const ShieldsPoint p = shieldsFitPoint(fit, d, s, g, nu);
            EXPECT_NEAR(p.theta, p.uStar*p.uStar/((s - 1.0)*g*d), 1e-10*p.theta);
            EXPECT_NEAR(p.ReStar, p.uStar*d/nu, 1e-10*p.ReStar);
            if (fit == ShieldsFit::paphitis2001)
                EXPECT_NEAR(p.theta, paphitisTheta(p.ReStar), 1e-12);
        }
}

TEST(ShieldsCurves, SourcesNameAuthorsAndYear)
{
    EXPECT_EQ(std::string(shieldsFitSource(ShieldsFit::paphitis2001)), "Paphitis (2001)");
    EXPECT_EQ(std::string(shieldsFitSource(ShieldsFit::soulsbyWhitehouse1997)),
              "Soulsby & Whitehouse (1997)");
    EXPECT_EQ(std::string(shieldsFitSource(ShieldsFit::brownlie1981)), "Brownlie (1981)");
}
