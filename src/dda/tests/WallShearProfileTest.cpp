// The coupled-CFD bed shear profile (WallShearProfile.hpp) and its use by the landform
// threshold search (LandformThreshold.hpp, ShearProfile::wallShear).
#include "TestScenes.hpp"
#include "dda/Error.hpp"
#include "dda/LandformThreshold.hpp"
#include "dda/WallShearProfile.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

namespace {

const double deg = M_PI/180.0;

// A bed of faces of width h from x0 to x1 with tau(x) given (kinematic, along x, the wall's
// stress on the fluid: negative for a flow along +x)
template<class F>
std::vector<dda::BedShearFace> bed(double x0, double x1, double h, F tauX)
{
    std::vector<dda::BedShearFace> faces;
    for (double x = x0 + 0.5*h; x < x1; x += h)
    {
        dda::BedShearFace f;
        f.x = x;
        f.y = 0.0;
        f.tauX = tauX(x);
        f.area = h*1e-3;
        faces.push_back(f);
    }
    return faces;
}

} // namespace

TEST(WallShearProfile, FactorIsSignedFrictionVelocityOverTheApproachFlows)
{
    const double d = 1e-3;
    // approach flow u* = 0.02 m/s upstream of x = -0.05; u* = 0.03 over the heap; the flow
    // runs upstream (tau > 0) with u* = 0.01 behind the crest
    auto tau = [](double x) {
        if (x < -0.05) return -0.02*0.02;
        if (x < 0.0) return -0.03*0.03;
        return 0.01*0.01;
    };
    const std::vector<dda::BedShearFace> faces = bed(-0.1, 0.05, 1e-3, tau);
    // faces in reverse order: the profile sorts them
    const std::vector<dda::BedShearFace> reversed(faces.rbegin(), faces.rend());
    const dda::WallShearProfile p = dda::makeWallShearProfile(reversed, d, 0.0, -90, -60);
    EXPECT_NEAR(p.uStarRef, 0.02, 1e-15);
    ASSERT_EQ(p.xi.size(), faces.size());
    for (std::size_t k = 1; k < p.xi.size(); ++k) EXPECT_LT(p.xi[k - 1], p.xi[k]);
    EXPECT_NEAR(p.at(-80.0), 1.0, 1e-12);
    EXPECT_NEAR(p.at(-20.0), 1.5, 1e-12);
    EXPECT_NEAR(p.at(20.0), -0.5, 1e-12);
    // linear between face centres (-0.5 and +0.5 d: factors 1.5 and -0.5), end values outside
    EXPECT_NEAR(p.at(0.0), 0.5, 1e-12);
    EXPECT_NEAR(p.at(-1e3), 1.0, 1e-12);
    EXPECT_NEAR(p.at(1e3), -0.5, 1e-12);
    EXPECT_NEAR(p.largest(1.0), 1.5, 1e-12);
    // crest elsewhere and in grain diameters: x = xCrest + xi d
    const dda::WallShearProfile q = dda::makeWallShearProfile(faces, 2*d, -0.01, -40, -30);
    EXPECT_NEAR(q.at((-0.03 + 0.01)/(2*d)), 1.5, 1e-12);
}

TEST(WallShearProfile, ReferenceIsTheAreaWeightedMeanShear)
{
    // two faces in the window: |tau| 1e-4 on area 1, 4e-4 on area 3 -> mean 3.25e-4
    std::vector<dda::BedShearFace> faces(2);
    faces[0].x = -0.01; faces[0].tauX = -1e-4; faces[0].area = 1;
    faces[1].x = -0.009; faces[1].tauX = 0; faces[1].tauY = -4e-4; faces[1].area = 3;
    const dda::WallShearProfile p = dda::makeWallShearProfile(faces, 1e-3, 0.0, -20, 0);
    EXPECT_NEAR(p.uStarRef, std::sqrt(3.25e-4), 1e-15);
    EXPECT_NEAR(p.factor[1], std::sqrt(4e-4/3.25e-4), 1e-12);
}

TEST(WallShearProfile, RefusesWhatCannotDefineAProfile)
{
    const std::vector<dda::BedShearFace> faces =
        bed(-0.1, 0.05, 1e-3, [](double) { return -1e-4; });
    EXPECT_THROW(dda::makeWallShearProfile(faces, 0.0, 0.0, -90, -60), dda::Error);
    EXPECT_THROW(dda::makeWallShearProfile(faces, 1e-3, 0.0, -60, -90), dda::Error);
    EXPECT_THROW(dda::makeWallShearProfile(faces, 1e-3, 0.0, -500, -400), dda::Error);
    const std::vector<dda::BedShearFace> still = bed(-0.1, 0.05, 1e-3, [](double) { return 0.0; });
    EXPECT_THROW(dda::makeWallShearProfile(still, 1e-3, 0.0, -90, -60), dda::Error);
}

TEST(WallShearProfile, ReadsTheSolversTableAndNamesBadLines)
{
    const std::string path = testing::TempDir() + "bedShear_test.csv";
    {
        std::ofstream os(path);
        os << "x,y,z,tauX,tauY,tauZ,area\n"
           << "-0.002,0.001,0.0005,-4e-4,1e-5,0,1e-6\n"
           << "0.001,0.002,0.0005,2e-4,0,0,2e-6\n";
    }
    const std::vector<dda::BedShearFace> faces = dda::readBedShearCsv(path);
    ASSERT_EQ(faces.size(), 2u);
    EXPECT_DOUBLE_EQ(faces[0].x, -0.002);
    EXPECT_DOUBLE_EQ(faces[0].tauY, 1e-5);
    EXPECT_DOUBLE_EQ(faces[1].area, 2e-6);
    {
        std::ofstream os(path);
        os << "x,y,z,tauX,tauY,tauZ,area\n" << "0,0,0,1e-4,0,0,0\n";
    }
    try { dda::readBedShearCsv(path); FAIL() << "no throw"; }
    catch (const dda::Error& e)
    {
        EXPECT_NE(std::string(e.what()).find("line 2"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("area"), std::string::npos) << e.what();
    }
    std::remove(path.c_str());
    EXPECT_THROW(dda::readBedShearCsv(path), dda::Error);
}

namespace {

dda::LandformThresholdSettings smallHeap() { return ddaTest::smallHeapSettings(1.0); }

// The profile of a uniform bed, every factor then set to value
dda::WallShearProfile constantProfile(double d, double value)
{
    dda::WallShearProfile p = dda::makeWallShearProfile(
        bed(-0.1, 0.05, 5e-4, [](double) { return -4e-4; }), d, 0.0, -90, -60);
    p.factor.assign(p.factor.size(), value);
    return p;
}

// The small 20-degree heap of 1 mm grains twice: under the uniform shear, and under a
// wall-shear profile whose every factor is value
struct UniformAndProfiled
{
    static dda::LandformThresholdSettings profiled(double value)
    {
        dda::LandformThresholdSettings s = smallHeap();
        s.shear.profile = dda::ShearProfile::wallShear;
        s.shear.wall = constantProfile(1e-3, value);
        return s;
    }
    explicit UniformAndProfiled(double value)
    :
        uniform(smallHeap(), {20*deg, 1e-3, 21, 0.0, true, 2650}),
        wall(profiled(value), {20*deg, 1e-3, 21, 0.0, true, 2650})
    {}
    const dda::LandformThreshold uniform;
    const dda::LandformThreshold wall;
};

} // namespace

TEST(LandformWallShear, ConstantProfileIsTheUniformShearScaled)
{
    // A profile f = 2 everywhere: every run at u*_0 is the uniform run at 2 u*_0, step for step
    const UniformAndProfiled heaps(2.0);
    const dda::LandformThreshold& uniform = heaps.uniform;
    const dda::LandformThreshold& wall = heaps.wall;
    EXPECT_DOUBLE_EQ(wall.largestShearFactor(), 2.0);
    for (const double u : {0.01, 0.016})
    {
        const dda::LandformRun a = uniform.run(2*u, {}, 0, false);
        const dda::LandformRun b = wall.run(u, {}, 0, false);
        EXPECT_EQ(a.left, b.left) << "u* " << u;
        EXPECT_EQ(a.largestDisplacement, b.largestDisplacement) << "u* " << u;
        EXPECT_EQ(a.steps, b.steps);
    }
}

TEST(LandformWallShear, ReversedFlowPushesGrainsUpstream)
{
    // f = -1 everywhere: the mirror image of the uniform run (the heap is symmetric about
    // the crest): the same number of grains leave, the departures mirrored in x
    const UniformAndProfiled heaps(-1.0);
    const dda::LandformThreshold& uniform = heaps.uniform;
    const dda::LandformThreshold& reversed = heaps.wall;
    const double u = 0.03;   // well above the threshold: grains leave
    const dda::LandformRun a = uniform.run(u, {}, 0, false);
    const dda::LandformRun b = reversed.run(u, {}, 0, false);
    ASSERT_GT(a.left, 0);
    EXPECT_EQ(a.left, b.left);
    double sumA = 0, sumB = 0;
    for (const dda::Departure& dep : a.departures) sumA += dep.dx;
    for (const dda::Departure& dep : b.departures) sumB += dep.dx;
    EXPECT_GT(sumA, 0.0);
    EXPECT_LT(sumB, 0.0);
    // the settled heap is symmetric to round-off, so the mirror image holds to a small
    // fraction of the displacement
    EXPECT_NEAR(sumA, -sumB, 1e-3*std::abs(sumA));
}

TEST(LandformWallShear, RefusedWithoutAProfile)
{
    dda::LandformThresholdSettings s = smallHeap();
    s.shear.profile = dda::ShearProfile::wallShear;
    EXPECT_THROW(dda::LandformThreshold(s, {20*deg, 1e-3, 21, 0.0, true, 2650}), dda::Error);
}
