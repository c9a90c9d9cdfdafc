// Unit tests of the discrete-gradient pieces (physics.md, "The discrete-gradient contact force").
#include "dda/DiscreteGradient.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>

using namespace dda::dg;

namespace {

P2 sub(P2 a, P2 b) { return {a.x - b.x, a.y - b.y}; }
double dotp(P2 a, P2 b) { return a.x*b.x + a.y*b.y; }

// Central finite-difference derivative of a P2-valued function of a P2.
M22 fdJacobian(const std::function<P2(P2)>& f, P2 x, double h)
{
    const P2 fxp = f({x.x + h, x.y}), fxm = f({x.x - h, x.y});
    const P2 fyp = f({x.x, x.y + h}), fym = f({x.x, x.y - h});
    const double k = 0.5/h;
    return {k*(fxp.x - fxm.x), k*(fyp.x - fym.x), k*(fxp.y - fxm.y), k*(fyp.y - fym.y)};
}

double maxAbsDiff(M22 a, M22 b)
{
    return std::max({std::abs(a.xx - b.xx), std::abs(a.xy - b.xy),
                     std::abs(a.yx - b.yx), std::abs(a.yy - b.yy)});
}

double maxAbs(M22 a)
{
    return std::max({std::abs(a.xx), std::abs(a.xy), std::abs(a.yx), std::abs(a.yy)});
}

} // namespace

TEST(DiscreteGradientPenalty, IsTheSecantOfThePotential)
{
    const double kn = 1e5;
    const double gs[][2] = {{-1e-3, -2e-3}, {-1e-3, 5e-4}, {2e-4, -3e-3}, {1e-3, 2e-3}};
    for (const auto& g : gs) {
        const double secant = (penaltyEnergy(kn, g[1]) - penaltyEnergy(kn, g[0]))/(g[1] - g[0]);
        EXPECT_NEAR(penaltyDiscreteDerivative(kn, g[0], g[1]), secant, 1e-12*kn*1e-3);
    }
}

TEST(DiscreteGradientPenalty, LimitIsTheDerivativeWhenGapsCoincide)
{
    const double kn = 1e6;
    for (double g : {-1e-3, -1e-9, 0.0, 1e-9, 1e-3}) {
        EXPECT_DOUBLE_EQ(penaltyDiscreteDerivative(kn, g, g), penaltyDerivative(kn, g));
        // and continuous as g1 -> g0
        EXPECT_NEAR(penaltyDiscreteDerivative(kn, g, g + 1e-12), penaltyDerivative(kn, g),
                    kn*1e-12);
    }
}

TEST(DiscreteGradientPenalty, DerivativeMatchesFiniteDifferencesAcrossOpening)
{
    const double kn = 1e4;
    for (double g0 : {-2e-3, -1e-4, 3e-4}) {
        for (double g1 : {-3e-3, -5e-4, 1e-4, 2e-3}) {
            const double h = 1e-9;
            const double fd = (penaltyDiscreteDerivative(kn, g0, g1 + h)
                             - penaltyDiscreteDerivative(kn, g0, g1 - h))/(2*h);
            EXPECT_NEAR(penaltyDiscreteDerivativeDg1(kn, g0, g1), fd, 1e-5*kn) << g0 << " " << g1;
        }
    }
}

TEST(DiscreteGradientDiscDisc, WorkEqualsMinusPotentialChangeExactly)
{
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const double kn = 1e6, R = 1.0;
    for (int k = 0; k < 200; ++k) {
        const double a0 = 3.14159*u(rng), a1 = a0 + 0.3*u(rng);
        const P2 x0{(R + 0.01*u(rng))*std::cos(a0), (R + 0.01*u(rng))*std::sin(a0)};
        const P2 x1{(R + 0.01*u(rng))*std::cos(a1), (R + 0.01*u(rng))*std::sin(a1)};
        const NormalStep s = discDiscNormal(kn, R, x0, x1);
        // Force on B, -force on A: work = forceB . (x1 - x0).
        const double work = dotp(s.forceB, sub(x1, x0));
        EXPECT_NEAR(work, -(s.energy1 - s.energy0), 1e-12*std::max(1.0, s.energy0 + s.energy1));
        EXPECT_GE(s.fN, 0.0);
    }
}

TEST(DiscreteGradientDiscDisc, ForceIsCentralAndRepulsive)
{
    const NormalStep s = discDiscNormal(1e4, 1.0, {0.99, 0.0}, {0.98, 0.01});
    // along the mid-step line of centres
    const P2 xm{0.985, 0.005};
    EXPECT_NEAR(s.forceB.x*xm.y - s.forceB.y*xm.x, 0.0, 1e-12);
    EXPECT_GT(dotp(s.forceB, xm), 0.0);
    // midpoint rule would give kn*0.015...; the secant of Pi between g0=-0.01 and g1
    const double g1 = std::hypot(0.98, 0.01) - 1.0;
    EXPECT_NEAR(s.fN, -0.5*1e4*(-0.01 + g1), 1e-9);
}

TEST(DiscreteGradientDiscDisc, JacobianMatchesCentralDifferences)
{
    const double kn = 1e5, R = 1.0;
    const P2 x0{0.995, 0.02};
    // overlapping at both ends, opening, closing, open
    for (P2 x1 : {P2{0.99, 0.05}, P2{1.003, -0.01}, P2{0.7, 0.7}, P2{1.1, 0.2}}) {
        const NormalStep s = discDiscNormal(kn, R, x0, x1);
        const M22 fd = fdJacobian([&](P2 x) { return discDiscNormal(kn, R, x0, x).forceB; },
                                  x1, 1e-7);
        EXPECT_LT(maxAbsDiff(s.dForceB, fd), 1e-6*std::max(1.0, maxAbs(fd)))
            << x1.x << " " << x1.y;
    }
    // an open start, closing contact
    const P2 x0o{1.01, 0.0};
    const P2 x1c{0.99, 0.01};
    const NormalStep s = discDiscNormal(kn, R, x0o, x1c);
    const M22 fd = fdJacobian([&](P2 x) { return discDiscNormal(kn, R, x0o, x).forceB; },
                              x1c, 1e-7);
    EXPECT_LT(maxAbsDiff(s.dForceB, fd), 1e-6*maxAbs(fd));
}

TEST(DiscreteGradientDiscSegment, GapAndDirectionOnFaceAndEnds)
{
    const P2 a{-1.0, 0.0}, b{1.0, 0.0};
    int reg = -1;
    EXPECT_NEAR(segmentDistance(a, b, {0.3, 0.4}, nullptr, &reg), 0.4, 1e-15);
    EXPECT_EQ(reg, 1);
    EXPECT_NEAR(segmentDistance(a, b, {1.3, 0.4}, nullptr, &reg), 0.5, 1e-15);
    EXPECT_EQ(reg, 2);
    EXPECT_NEAR(segmentDistance(a, b, {-1.3, -0.4}, nullptr, &reg), 0.5, 1e-15);
    EXPECT_EQ(reg, 0);
    // two-sided: a disc below the segment is pushed down
    const NormalStep s = discSegmentNormal(1e4, 0.5, a, b, {0.0, -0.49}, {0.1, -0.48});
    EXPECT_NEAR(s.w.x, 0.0, 1e-15);
    EXPECT_NEAR(s.w.y, -1.0, 1e-15);
    EXPECT_LT(s.forceB.y, 0.0);
}

TEST(DiscreteGradientDiscSegment, WorkEqualsMinusPotentialChangeForEveryFeatureChange)
{
    const double kn = 1e6, r = 0.5;
    const P2 a{-1.0, 0.0}, b{1.0, 0.0};
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int k = 0; k < 400; ++k) {
        // centres near the segment's right end, crossing between face and end regions
        const P2 c0{1.0 + 0.3*u(rng), 0.5 + 0.02*u(rng)};
        const P2 c1{c0.x + 0.2*u(rng), c0.y + 0.02*u(rng)};
        const NormalStep s = discSegmentNormal(kn, r, a, b, c0, c1);
        const double work = dotp(s.forceB, sub(c1, c0));
        EXPECT_NEAR(work, -(s.energy1 - s.energy0), 1e-10*std::max(1.0, s.energy0 + s.energy1));
        EXPECT_NEAR(dotp(s.w, sub(c1, c0)), s.g1 - s.g0, 1e-13);
    }
}

TEST(DiscreteGradientDiscSegment, JacobianMatchesCentralDifferences)
{
    const double kn = 1e5, r = 0.5;
    const P2 a{-1.0, 0.0}, b{1.0, 0.0};
    struct Case { P2 c0, c1; };
    const Case cases[] = {
        {{0.2, 0.49}, {0.25, 0.48}},    // face, overlapping
        {{0.2, 0.49}, {0.25, 0.505}},   // face, opening
        {{1.2, 0.4}, {1.25, 0.41}},     // right end
        {{0.9, 0.49}, {1.1, 0.47}},     // face -> end
        {{-1.1, 0.45}, {-0.9, 0.48}},   // end -> face
    };
    for (const Case& c : cases) {
        const NormalStep s = discSegmentNormal(kn, r, a, b, c.c0, c.c1);
        const M22 fd = fdJacobian(
            [&](P2 x) { return discSegmentNormal(kn, r, a, b, c.c0, x).forceB; }, c.c1, 1e-6);
        EXPECT_LT(maxAbsDiff(s.dForceB, fd), 1e-4*std::max(1.0, maxAbs(fd)))
            << c.c1.x << " " << c.c1.y;
    }
}

TEST(DiscreteGradientTangential, StickIsTheDiscreteGradientOfTheSpring)
{
    const double kt = 2e5;
    const TangentialStep s = tangentialStep(kt, 0.5, 1000.0, 1e-4, 2e-4);
    EXPECT_FALSE(s.slipping);
    EXPECT_DOUBLE_EQ(s.gT1, 3e-4);
    EXPECT_NEAR(s.fT*2e-4, s.energy1 - s.energy0, 1e-15);
    EXPECT_NEAR(s.dissipated, 0.0, 1e-15);
}

TEST(DiscreteGradientTangential, SlipReturnsToTheCoulombLimitAndDissipates)
{
    const double kt = 1e5, mu = 0.4, fN = 10.0;   // cap = 4e-5 m
    const TangentialStep s = tangentialStep(kt, mu, fN, 3e-5, 5e-5);
    EXPECT_TRUE(s.slipping);
    EXPECT_NEAR(s.gT1, 4e-5, 1e-18);
    EXPECT_LE(std::abs(s.fT), mu*fN*(1 + 1e-12));
    EXPECT_GT(s.dissipated, 0.0);
    EXPECT_NEAR(s.dissipated, s.fT*5e-5 - (s.energy1 - s.energy0), 1e-15);
    // steady sliding: the force is the Coulomb force
    const TangentialStep t = tangentialStep(kt, mu, fN, -4e-5, -1e-3);
    EXPECT_NEAR(t.fT, -mu*fN, 1e-12);
}

TEST(DiscreteGradientTangential, SlipForceIsTheCoulombForceOfTheStepWhateverTheSpringHeld)
{
    // a sliding contact whose normal force grows or falls: the force is mu fN of the step,
    // not the mean of the old and the new cap
    const double kt = 1e5, mu = 0.4;
    for (double fN : {5.0, 10.0, 20.0})
        for (double gT0 : {-4e-5, 0.0, 2e-5, 4e-5}) {
            const TangentialStep s = tangentialStep(kt, mu, fN, gT0, 1e-3);
            EXPECT_EQ(s.branch.slip, 2);
            EXPECT_NEAR(s.fT, mu*fN, 1e-12*mu*fN) << fN << " " << gT0;
            EXPECT_NEAR(s.gT1, mu*fN/kt, 1e-18);
            EXPECT_GE(s.dissipated, 0.0);
            EXPECT_NEAR(s.dissipated, s.fT*1e-3 - (s.energy1 - s.energy0), 1e-12);
        }
}

TEST(DiscreteGradientTangential, ForceIsContinuousAcrossStickPartialSlipAndSlip)
{
    // fT(dgT) through the kinks |trial| = cap and |m| = cap: no jump, and the slope is the
    // stick spring's kt/2 up to the second kink, 0 beyond
    const double kt = 1e5, mu = 0.4, fN = 10.0, gT0 = 1e-5, cap = mu*fN/kt;   // cap 4e-5
    const double kinks[2] = {cap - gT0, 2.0*(cap - gT0)};   // trial = cap, m = cap
    for (double k : kinks) {
        const TangentialStep a = tangentialStep(kt, mu, fN, gT0, k*(1.0 - 1e-9));
        const TangentialStep b = tangentialStep(kt, mu, fN, gT0, k*(1.0 + 1e-9));
        EXPECT_NE(a.branch.slip, b.branch.slip);
        EXPECT_NEAR(a.fT, b.fT, 1e-8*mu*fN);
    }
    const TangentialStep p = tangentialStep(kt, mu, fN, gT0, 0.5*(kinks[0] + kinks[1]));
    EXPECT_EQ(p.branch.slip, 1);
    EXPECT_NEAR(p.gT1, cap, 1e-18);
    EXPECT_NEAR(p.dissipated, 0.5*kt*(p.trial*p.trial - cap*cap), 1e-15);
}

TEST(DiscreteGradientTangential, WorkIsNeverPositiveOnRandomSteps)
{
    // -fT dgT is the work done on the bodies; the spring's energy change plus it must be <= 0,
    // also when fN drops (the spring holds more than the new limit) or reverses.
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const double kt = 1e6, mu = 0.5;
    for (int k = 0; k < 2000; ++k) {
        const double fN = 100.0*std::max(0.0, u(rng) + 0.3);
        const double gT0 = 1e-4*u(rng);
        const double dgT = 2e-4*u(rng);
        const TangentialStep s = tangentialStep(kt, mu, fN, gT0, dgT);
        const double workOnBodies = -s.fT*dgT;
        EXPECT_LE(workOnBodies + (s.energy1 - s.energy0), 1e-14);
        EXPECT_GE(s.dissipated, 0.0);
        EXPECT_NEAR(s.dissipated, -(workOnBodies + s.energy1 - s.energy0), 1e-13);
        EXPECT_LE(std::abs(s.fT), mu*fN + 1e-12);
        EXPECT_LE(std::abs(s.gT1), mu*fN/kt + 1e-18);
    }
}

TEST(DiscreteGradientTangential, ForcedBranchesAgreeWithTheFreeLawAndReportConsistency)
{
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const double kt = 1e6, mu = 0.5;
    for (int k = 0; k < 500; ++k) {
        const double fN = 100.0*(u(rng) + 1.1), gT0 = 1e-4*u(rng), dgT = 2e-4*u(rng);
        const TangentialStep f = tangentialStep(kt, mu, fN, gT0, dgT);
        const TangentialStep g = tangentialStep(kt, mu, fN, gT0, dgT, f.branch);
        EXPECT_TRUE(g.consistent);
        EXPECT_EQ(g.fT, f.fT);
        EXPECT_EQ(g.gT1, f.gT1);
        // the other branches are inconsistent, or give the same force (on a kink)
        for (int c = -1; c <= 1; ++c)
            for (int sl = -1; sl <= 1; ++sl) {
                const TangentialBranch b{c, sl};
                if (b == f.branch) continue;
                const TangentialStep h = tangentialStep(kt, mu, fN, gT0, dgT, b);
                if (h.consistent) EXPECT_NEAR(h.fT, f.fT, 2e-6*mu*fN + 1e-12);
            }
    }
}

TEST(DiscreteGradientTangentialIncrement, RollingWithoutSlipHasNoTangentialDisplacement)
{
    // Disc B of radius r on a fixed body A (the floor), normal (0,1): t = (-1, 0).
    const P2 t = unitTangent({0.0, 1.0});
    const double r = 0.5, dx = 1e-3;
    // rolling to the right: dtheta = -dx/r (clockwise)
    EXPECT_NEAR(tangentialIncrement(t, {}, 0.0, 0.0, {dx, 0.0}, -dx/r, r), 0.0, 1e-18);
    // sliding to the right without spin: the contact point moves by dx along -t
    EXPECT_NEAR(tangentialIncrement(t, {}, 0.0, 0.0, {dx, 0.0}, 0.0, r), -dx, 1e-18);
}

TEST(DiscreteGradientNormalDamping, DissipatesExactlyItsWorkAndIsContinuousWhenOpening)
{
    const DampingStep s = normalDampingStep(3.0, -1e-3, -2e-3, 1e-4);
    // force on B = -fD w, work = -fD (g1 - g0)
    EXPECT_NEAR(s.fD, 3.0*(-1e-3)/1e-4, 1e-12);
    EXPECT_NEAR(-s.fD*(-1e-3), -s.dissipated, 1e-15);
    EXPECT_GT(s.dissipated, 0.0);
    EXPECT_EQ(normalDampingStep(3.0, 1e-3, 2e-3, 1e-4).fD, 0.0);
    // opening within the step: only the overlap part counts, continuous across g1 = 0
    const double a = normalDampingStep(3.0, -1e-3, -1e-12, 1e-4).fD;
    const double b = normalDampingStep(3.0, -1e-3, 1e-12, 1e-4).fD;
    EXPECT_NEAR(a, b, 1e-7);
    EXPECT_GE(normalDampingStep(3.0, -1e-3, 5e-4, 1e-4).dissipated, 0.0);
    EXPECT_GE(normalDampingStep(3.0, 5e-4, -1e-3, 1e-4).dissipated, 0.0);
}
