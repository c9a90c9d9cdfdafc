// The triangular bedform of Landform.hpp: packing, count, slope, symmetry; settling
// (Settling.hpp); the prescribed-shear threshold of LandformThreshold.hpp on a small heap.
#include "TestScenes.hpp"
#include "dda/Error.hpp"
#include "dda/ExplicitIntegrator.hpp"
#include "dda/HexPile.hpp"
#include "dda/Landform.hpp"
#include "dda/LandformThreshold.hpp"
#include "dda/LingCriterion.hpp"
#include "dda/Settling.hpp"
#include "dda/World.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

namespace {

constexpr double pi = 3.14159265358979323846;
constexpr double deg = pi/180.0;

// Count of the heap from the lattice directly: every lattice point of rows 0.. inside the
// centres' triangle, by brute force over a wide range of j (independent of the closed form).
int bruteForceCount(int nBase, double alpha)
{
    const double w0 = 0.5*(nBase - 1);
    int count = 0;
    for (int r = 0; r < 10000; ++r)
    {
        const double w = w0 - r*0.5*std::sqrt(3.0)/std::tan(alpha);
        if (w < -1e-9) break;
        for (int j = -2*nBase; j <= 2*nBase; ++j)
        {
            const double x = j - w0 + 0.5*r;
            if (std::abs(x) <= w + 1e-9) ++count;
        }
    }
    return count;
}

double smallestGap(const std::vector<dda::Disc>& discs)
{
    double g = 1e300;
    for (std::size_t a = 0; a < discs.size(); ++a)
        for (std::size_t b = a + 1; b < discs.size(); ++b)
            g = std::min(g, std::hypot(discs[a].x - discs[b].x, discs[a].y - discs[b].y)
                              - 0.5*(discs[a].d + discs[b].d));
    return g;
}

} // namespace

TEST(Landform, CountAsPredictedForEverySlope)
{
    for (double a : {10.0, 15.0, 20.0, 25.0, 30.0, 45.0})
        for (int nBase : {2, 7, 20, 41, 100})
        {
            const dda::Landform heap = dda::makeLandform({a*deg, 1e-3, nBase, 0.0, true, 2650});
            int rows = 0, closedForm = 0;
            while (dda::landformRowCount(nBase, a*deg, rows) > 0)
                closedForm += dda::landformRowCount(nBase, a*deg, rows++);
            EXPECT_EQ(int(heap.discs.size()), bruteForceCount(nBase, a*deg))
                << "alpha " << a << " nBase " << nBase;
            EXPECT_EQ(int(heap.discs.size()), closedForm);
            EXPECT_EQ(heap.rows, rows);
            EXPECT_EQ(heap.nBase, nBase);
        }
}

TEST(Landform, SixtyDegreesIsTheFullHexPile)
{
    const dda::Landform heap = dda::makeLandform({60.0*deg, 0.01, 22, 0.0, true, 2650});
    EXPECT_EQ(heap.discs.size(), dda::makeHexPile(22, 22, 0.01, 2650).size());
    EXPECT_EQ(heap.rows, 22);
}

TEST(Landform, NoOverlapAndEveryUpperDiscRestsOnTwo)
{
    const double d = 2e-3;
    const dda::Landform heap = dda::makeLandform({20.0*deg, d, 41, 0.0, true, 2650});
    // lattice spacing is exactly d: no overlap beyond round-off
    EXPECT_GT(smallestGap(heap.discs), -1e-12*d);
    // every disc above the base touches two discs of the row below
    for (std::size_t a = 0; a < heap.discs.size(); ++a)
    {
        if (heap.row[a] == 0) { EXPECT_TRUE(heap.discs[a].fixed); continue; }
        EXPECT_FALSE(heap.discs[a].fixed);
        int supports = 0;
        for (std::size_t b = 0; b < heap.discs.size(); ++b)
            if (heap.row[b] == heap.row[a] - 1
                && std::abs(std::hypot(heap.discs[a].x - heap.discs[b].x,
                                       heap.discs[a].y - heap.discs[b].y) - d) < 1e-12*d)
                ++supports;
        EXPECT_EQ(supports, 2) << "disc " << a;
    }
}

TEST(Landform, FacesFitAlphaWithinAGrain)
{
    const double d = 1e-3;
    for (double a : {10.0, 15.0, 20.0, 25.0})
    {
        const dda::Landform heap = dda::makeLandform({a*deg, d, 101, 0.0, true, 2650});
        for (int side : {-1, 1})
        {
            const dda::FaceFit fit = dda::fitFace(heap.discs, d, a*deg, heap.halfWidth, side);
            ASSERT_GE(fit.points, 3);
            // outermost centres within one grain of the ideal side line
            EXPECT_LT(fit.largestOffset, d) << "alpha " << a;
            // the fitted slope: within one grain over the face's length
            const double faceLength = heap.halfWidth/std::cos(a*deg);
            EXPECT_NEAR(fit.angle, a*deg, std::atan(d/faceLength)) << "alpha " << a;
        }
    }
}

TEST(Landform, SymmetricAboutTheCrest)
{
    const dda::Landform heap = dda::makeLandform({25.0*deg, 1e-3, 60, 0.0, false, 2650});
    for (const dda::Disc& a : heap.discs)
    {
        const auto mirror = std::find_if(heap.discs.begin(), heap.discs.end(),
            [&](const dda::Disc& b) {
                return std::abs(b.x + a.x) < 1e-12 && std::abs(b.y - a.y) < 1e-12;
            });
        EXPECT_NE(mirror, heap.discs.end()) << "(" << a.x << ", " << a.y << ")";
        EXPECT_FALSE(a.fixed);
    }
}

TEST(Landform, HeightGivesTheLargestHeapBelowIt)
{
    const double d = 1e-3, a = 20.0*deg, h = 0.01;
    const dda::Landform heap = dda::makeLandform({a, d, 0, h, true, 2650});
    EXPECT_LE(d + heap.halfWidth*std::tan(a), h*(1 + 1e-12));
    EXPECT_GT(d + (heap.halfWidth + 0.5*d)*std::tan(a), h);
    EXPECT_LE(heap.topY, h*(1 + 1e-12));
}

TEST(Landform, RejectsBadGeometry)
{
    EXPECT_THROW(dda::makeLandform({61.0*deg, 1e-3, 10, 0.0, true, 2650}), dda::Error);
    EXPECT_THROW(dda::makeLandform({0.0, 1e-3, 10, 0.0, true, 2650}), dda::Error);
    EXPECT_THROW(dda::makeLandform({20*deg, -1e-3, 10, 0.0, true, 2650}), dda::Error);
    EXPECT_THROW(dda::makeLandform({20*deg, 1e-3, 1, 0.0, true, 2650}), dda::Error);
    EXPECT_THROW(dda::makeLandform({20*deg, 1e-3, 0, 1e-3, true, 2650}), dda::Error);
}

namespace {

dda::LandformThresholdSettings smallHeapSettings() { return ddaTest::smallHeapSettings(0.0); }

} // namespace

TEST(LandformThreshold, SettledHeapStaysAtRestWithoutFlow)
{
    const dda::LandformThreshold lt(smallHeapSettings(), {20*deg, 1e-3, 31, 0.0, true, 2650});
    // after settling, over the rest window (2 t_g, contact damping only)
    EXPECT_LT(lt.restReport().largestDisplacement, 1e-4);
    EXPECT_LT(lt.restReport().largestSpeed, 1e-4*std::sqrt(9.81*1e-3));
    // static overlaps of kn d/W = 1e4 under a few rows: well below 1 %
    EXPECT_LT(lt.restReport().largestOverlap, 1e-3);
    // zero flow: nothing leaves its place, over a whole run
    const dda::LandformRun still = lt.run(0.0, {}, 0, false);
    EXPECT_EQ(still.left, 0);
    EXPECT_LT(still.largestDisplacement, 1e-4);
}

TEST(LandformThreshold, RejectsSlopesAboveTheFrictionAngle)
{
    dda::LandformThresholdSettings s = smallHeapSettings();
    s.contact.mu = 0.3;   // atan 0.3 = 16.7 degrees
    EXPECT_THROW(dda::LandformThreshold(s, {20*deg, 1e-3, 21, 0.0, true, 2650}), dda::Error);
}

TEST(LandformThreshold, BracketIsReproducibleAndBracketsTheOnset)
{
    const double d = 1e-3;
    const dda::LandformThreshold lt(smallHeapSettings(), {20*deg, d, 31, 0.0, true, 2650});
    const dda::CriticalShear flat = dda::lingCriticalShear(dda::ThresholdLimit::rolling, d,
        2650, 9.81, dda::Fluid{}, dda::FluidForceSettings{});
    const dda::LandformSearch a = lt.bisection(0.1, flat.uStar);
    const dda::LandformSearch b = lt.bisection(0.1, flat.uStar);
    EXPECT_EQ(a.uStarLo, b.uStarLo);
    EXPECT_EQ(a.uStarHi, b.uStarHi);
    EXPECT_LE(a.relativeWidth, 0.1);
    EXPECT_FALSE(lt.run(a.uStarLo).moving);
    EXPECT_TRUE(lt.run(a.uStarHi).moving);
    EXPECT_GE(a.atHi.left, lt.thresholdCount());
}

TEST(LandformThreshold, FluxCountAndShearProfileAsDocumented)
{
    dda::LandformThresholdSettings s = smallHeapSettings();
    s.shear.profile = dda::ShearProfile::crestSpeedUp;
    s.shear.speedUp = 0.5;
    s.shear.leeFactor = 0.2;
    s.fluxThreshold = 2e-2;   // large, so that the count is above 1
    const double d = 1e-3;
    const dda::LandformThreshold lt(s, {20*deg, d, 21, 0.0, true, 2650});
    // q* = N d^2/(T L sqrt((s-1) g d)) >= q*_c  <=>  N >= q*_c T L sqrt((s-1) g d)/d^2
    const double T = std::ceil(s.window*lt.grainTime()/lt.deltaT())*lt.deltaT();
    const double nc = s.fluxThreshold*T*lt.bedLength()*std::sqrt(1.65*9.81*d)/(d*d);
    EXPECT_EQ(lt.thresholdCount(), int(std::ceil(nc)));
    EXPECT_GT(lt.thresholdCount(), 1);
    EXPECT_DOUBLE_EQ(lt.bedLength(), 21*d);
    // u*/u*_0 = (1 + k zeta) upstream, times leeFactor on the lee face, zeta clipped to [0, 1]
    EXPECT_DOUBLE_EQ(lt.shearFactor(0.0, false), 1.0);
    EXPECT_DOUBLE_EQ(lt.shearFactor(0.5, false), 1.25);
    EXPECT_DOUBLE_EQ(lt.shearFactor(2.0, false), 1.5);
    EXPECT_DOUBLE_EQ(lt.shearFactor(1.0, true), 0.3);
    EXPECT_DOUBLE_EQ(lt.largestShearFactor(), 1.5);
    // theta and u* are inverse
    EXPECT_NEAR(lt.theta(lt.uStarOfTheta(0.05)), 0.05, 1e-15);
    EXPECT_NEAR(lt.theta(0.02), 1000*0.02*0.02/(1650*9.81*d), 1e-15);
}

TEST(Settling, ProgressSeesEveryStepInOrderAndChangesNothing)
{
    dda::SceneSettings s;
    s.shape = dda::ParticleShape::cylinder;
    s.contact = {1e5, 1e5, 0.5, 0.3};
    const std::vector<dda::Disc> discs = dda::makeHexPile(6, 4, 0.01, 2650);
    dda::World quiet(s, discs), watched(s, discs);
    dda::ExplicitIntegrator a, b;
    dda::SettleSettings st;
    st.dt = 0.5*a.stableStep(quiet);
    st.steps = 300;
    st.dampedSteps = 200;
    st.viscousRate = 5.0;
    st.windowSteps = 100;
    const dda::SettleReport r0 = dda::settle(quiet, a, st);
    std::vector<long> seen;
    const dda::SettleReport r1 = dda::settle(watched, b, st, [&](long n) { seen.push_back(n); });
    ASSERT_EQ(seen.size(), 300u);
    for (std::size_t k = 0; k < seen.size(); ++k) EXPECT_EQ(seen[k], long(k + 1));
    // the callback only watches: the same state to the bit
    for (std::size_t i = 0; i < discs.size(); ++i)
    {
        EXPECT_EQ(quiet.discs[i].x, watched.discs[i].x);
        EXPECT_EQ(quiet.discs[i].vy, watched.discs[i].vy);
    }
    EXPECT_EQ(r0.largestDisplacement, r1.largestDisplacement);
}
