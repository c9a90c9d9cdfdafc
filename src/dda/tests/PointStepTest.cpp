// One contact point over a step (DiscreteGradient.hpp, pointStep): the law at a point with
// lever arm vectors that the energy-consistent integrator uses for the contact points of the
// pairs with a polygon. Its closed-form Jacobian against central finite differences on every
// branch, its work against the law's energies, its momentum balance, and the disc pair as
// the case of lever arms along the normal.
#include "StepJacobianChecks.hpp"

#include "dda/DiscreteGradient.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

using namespace dda::dg;
using namespace ddaTest::stepLaw;

namespace {

// A point with an elastic force that follows its normal displacement, fE = fE0 - kn/2 dgN
// (the midpoint gap of an overlapping point), as the integrator's Jacobian assumes
PointStep at(const PointGeometry& g, const ContactModel& m, double fE0, double gT0,
             const double z[6], const TangentialBranch* forced, bool withJacobian)
{
    const PointStep probe = pointStep(g, m, fE0, -0.5*kn, gT0, z, dt, forced, false);
    return pointStep(g, m, fE0 - 0.5*kn*probe.dgN, -0.5*kn, gT0, z, dt, forced, withJacobian);
}

PointGeometry randomGeometry(std::mt19937& rng, bool cut, bool wall)
{
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const double a = 3.2*u(rng);
    PointGeometry g;
    g.n = {std::cos(a), std::sin(a)};
    g.w = g.n;
    if (cut) {
        // along the incident edge's normal, tilted by up to 30 degrees: w = -n_inc/(n_inc . n)
        const double b = a + 0.5*u(rng);
        const P2 ni{-std::cos(b), -std::sin(b)};
        const double s = -1.0/(ni.x*g.n.x + ni.y*g.n.y);
        g.w = {s*ni.x, s*ni.y};
    }
    g.ri = {1e-3*u(rng), 1e-3*u(rng)};
    g.rk = {1e-3*u(rng), 1e-3*u(rng)};
    g.wall = wall;
    return g;
}

} // namespace

TEST(PointStep, JacobianMatchesCentralDifferencesOnEveryBranch)
{
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    ddaTest::BranchCounts branches;
    for (int k = 0; k < 600; ++k) {
        const bool damped = k % 2 == 1, wall = k % 5 == 0;
        const PointGeometry g = randomGeometry(rng, k % 3 == 0, wall);
        const ContactModel m = model(damped);
        const double fE0 = 5.0 + 5.0*u(rng);          // [N], overlap ~ 1e-4 m
        const double gT0 = 1e-4*u(rng);
        double z[6];
        for (double& v : z) v = 2e-5*u(rng);
        z[2] *= 1e3; z[5] *= 1e3;                     // rotations [rad] ~ 2e-2
        if (wall) z[3] = z[4] = z[5] = 0.0;
        const PointStep e = at(g, m, fE0, gT0, z, nullptr, true);
        const TangentialBranch b = e.tangential.branch;
        if (!(e.fE > 0.0) || !(e.fE - e.fD > 0.0)) continue;
        double err = 0.0, size = 0.0;
        ddaTest::centralDifferences(
            e.dQ, z, wall ? 3 : 6,
            [&](const double* zc) { return at(g, m, fE0, gT0, zc, &b, false); },
            [](int col) { return 1e-9*(col % 3 == 2 ? 1e3 : 1.0); }, err, size);
        branches.add(b);
        // the law is piecewise quadratic in z on a branch: central differences are exact up
        // to round-off, ~1e-16 |Q|/h
        EXPECT_LT(err, 1e-6*size) << "case " << k << ", branch " << b.clamp << "/" << b.slip;
    }
    std::printf("pointStep Jacobian: %d cases (stick %d, slip %d, clamped %d)\n",
                branches.checked, branches.stick, branches.slip, branches.clamp);
    branches.expectEachMoreThan(20);
}

TEST(PointStep, WorkIsTheLawsEnergyAndDissipationAndMomentumIsKept)
{
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int k = 0; k < 300; ++k) {
        const PointGeometry g = randomGeometry(rng, k % 2 == 0, false);
        const ContactModel m = model(k % 3 != 0);
        const double fE = 5.0 + 5.0*u(rng), gT0 = 1e-4*u(rng);
        double z[6];
        for (double& v : z) v = 2e-5*u(rng);
        z[2] *= 1e3; z[5] *= 1e3;
        const PointStep e = pointStep(g, m, fE, -0.5*kn, gT0, z, dt, nullptr, false);
        // Q . z = (fE - fD) dgN - fT dgT, and fT dgT = (kt/2)(gT1^2 - gT0^2) + dissipated
        double work = 0.0;
        for (int c = 0; c < 6; ++c) work += e.Q[c]*z[c];
        const TangentialStep& t = e.tangential;
        const double expected = (fE - e.fD)*e.dgN - (t.energy1 - t.energy0 + t.dissipated);
        const double size = std::abs(fE*e.dgN) + std::abs(t.fT*e.dgT) + std::abs(e.fD*e.dgN);
        EXPECT_NEAR(work, expected, 1e-12*size) << "case " << k;
        EXPECT_GE(t.dissipated, -1e-12*size);
        EXPECT_GE(e.dampingDissipated, 0.0);
        EXPECT_LE(std::abs(t.fT), mu*std::max(0.0, fE - e.fD)*(1.0 + 1e-12) + 1e-15);
        // equal and opposite forces at one point: no net force, no net torque about any
        // origin (the centres at p - r)
        const double fx = e.Q[0] + e.Q[3], fy = e.Q[1] + e.Q[4];
        const P2 p{0.3*u(rng), 0.3*u(rng)};
        const P2 ci{p.x - g.ri.x, p.y - g.ri.y}, ck{p.x - g.rk.x, p.y - g.rk.y};
        const double L = e.Q[2] + e.Q[5] + ci.x*e.Q[1] - ci.y*e.Q[0] + ck.x*e.Q[4] - ck.y*e.Q[3];
        const double F = std::hypot(e.Q[0], e.Q[1]);
        EXPECT_NEAR(fx, 0.0, 1e-15*F);
        EXPECT_NEAR(fy, 0.0, 1e-15*F);
        EXPECT_NEAR(L, 0.0, 1e-14*F);
    }
}

TEST(PointStep, DiscPairIsTheCaseOfLeverArmsAlongTheNormal)
{
    // r_i = l_i n, r_k = -l_k n: dgT is tangentialIncrement's and the generalised tangential
    // forces are contactStep's, Q_i = (-A n + fT t, fT l_i), Q_k = (A n - fT t, fT l_k)
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int k = 0; k < 100; ++k) {
        const double a = 3.2*u(rng), li = 1e-3*(1.5 + u(rng)), lk = 1e-3*(1.5 + u(rng));
        PointGeometry g;
        g.n = {std::cos(a), std::sin(a)};
        g.w = g.n;
        g.ri = {li*g.n.x, li*g.n.y};
        g.rk = {-lk*g.n.x, -lk*g.n.y};
        double z[6];
        for (double& v : z) v = 2e-5*u(rng);
        z[2] *= 1e3; z[5] *= 1e3;
        const double fE = 6.0, gT0 = 5e-5*u(rng);
        const PointStep e = pointStep(g, model(false), fE, -0.5*kn, gT0, z, dt, nullptr, false);
        const P2 t{-g.n.y, g.n.x};
        const double dgT = tangentialIncrement(t, {z[0], z[1]}, z[2], li, {z[3], z[4]}, z[5], lk);
        EXPECT_NEAR(e.dgT, dgT, 1e-15*(std::abs(dgT) + 1e-5));
        const double fT = e.tangential.fT;
        EXPECT_NEAR(e.Q[0], -fE*g.n.x + fT*t.x, 1e-14*fE);
        EXPECT_NEAR(e.Q[1], -fE*g.n.y + fT*t.y, 1e-14*fE);
        EXPECT_NEAR(e.Q[2], fT*li, 1e-14*fE*li);
        EXPECT_NEAR(e.Q[3], fE*g.n.x - fT*t.x, 1e-14*fE);
        EXPECT_NEAR(e.Q[4], fE*g.n.y - fT*t.y, 1e-14*fE);
        EXPECT_NEAR(e.Q[5], fT*lk, 1e-14*fE*lk);
    }
}
