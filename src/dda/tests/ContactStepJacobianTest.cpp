// The closed-form Jacobian of one contact over a step (DiscreteGradient.hpp, contactStep):
// normal penalty, damping and the tangential spring on each of its branches, checked
// against central finite differences of the forces themselves.
#include "StepJacobianChecks.hpp"

#include "dda/DiscreteGradient.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace dda::dg;
using namespace ddaTest::stepLaw;

namespace {

// Largest |analytic - central difference| over the pair's block, and the block's size; the
// differences on the branch the analytic block was taken on (the forced law extends it
// smoothly past its kinks).
void compare(const ContactGeometry& g, const ContactModel& m, double gT0, const double z[6],
             double& err, double& size, TangentialBranch& branch)
{
    const ContactStep e = contactStep(g, m, gT0, z, dt, nullptr, true);
    branch = e.tangential.branch;
    ddaTest::centralDifferences(
        e.dQ, z, g.wall ? 3 : 6,
        [&](const double* zc) { return contactStep(g, m, gT0, zc, dt, &branch, false); },
        [](int) { return 1e-7; }, err, size);
}

} // namespace

TEST(ContactStepJacobian, DiscDiscMatchesCentralDifferencesOnEveryBranch)
{
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    ddaTest::BranchCounts branches;
    for (int k = 0; k < 400; ++k) {
        ContactGeometry g;
        g.ri = 0.5;
        g.rk = 0.4 + 0.2*std::abs(u(rng));
        const double a = 3.14159*u(rng);
        const double r0 = (g.ri + g.rk)*(1.0 - 0.01 - 0.005*u(rng));   // overlapping at n
        g.x0 = {r0*std::cos(a), r0*std::sin(a)};
        const double z[6] = {1e-3*u(rng), 1e-3*u(rng), 1e-2*u(rng),
                             1e-3*u(rng), 1e-3*u(rng), 1e-2*u(rng)};
        const double gT0 = 2e-2*u(rng);
        const ContactModel m = model(k % 2 == 0);
        const ContactStep e = contactStep(g, m, gT0, z, dt, nullptr, false);
        if (!(e.normal.g1 < -1e-4)) continue;   // away from the opening kink
        double err = 0.0, size = 0.0;
        TangentialBranch b;
        compare(g, m, gT0, z, err, size, b);
        EXPECT_LT(err, 1e-6*size) << "sample " << k;
        branches.add(b);
    }
    EXPECT_GT(branches.checked, 300);
    branches.expectEachMoreThan(30);
}

TEST(ContactStepJacobian, DiscWallMatchesCentralDifferencesOnFaceAndEnd)
{
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    int checked = 0, ends = 0;
    for (int k = 0; k < 400; ++k) {
        ContactGeometry g;
        g.wall = true;
        g.ri = 0.5;
        g.a = {-1.0, 0.0};
        g.b = {1.0, 0.0};
        // the face, or past the right end (the disc-point formula), never changing feature
        const bool end = k % 3 == 0;
        const double d0 = g.ri*(1.0 - 0.02 - 0.01*u(rng));
        const double a = end ? 0.7*u(rng) : 0.0;
        g.x0 = end ? P2{1.0 + d0*std::sin(std::abs(a) + 0.2), d0*std::cos(std::abs(a) + 0.2)}
                   : P2{0.5*u(rng), d0};
        const double z[6] = {1e-3*u(rng), 1e-3*u(rng), 1e-2*u(rng), 0.0, 0.0, 0.0};
        const double gT0 = 8e-3*u(rng);
        const ContactModel m = model(k % 2 == 1);
        const ContactStep e = contactStep(g, m, gT0, z, dt, nullptr, false);
        if (!(e.normal.g1 < -1e-4) || (end && !(e.normal.w.x > 0.0))) continue;
        if (!end && !(e.normal.w.x == 0.0)) continue;
        double err = 0.0, size = 0.0;
        TangentialBranch b;
        compare(g, m, gT0, z, err, size, b);
        EXPECT_LT(err, 1e-6*size) << "sample " << k;
        ++checked;
        ends += end;
    }
    EXPECT_GT(checked, 200);
    EXPECT_GT(ends, 50);
}

TEST(ContactStepJacobian, OpeningContactMatchesCentralDifferences)
{
    // overlapping at n, open at n+1: the secant of the penalty across 0, damping off at n+1
    ContactGeometry g;
    g.ri = 0.5;
    g.rk = 0.5;
    g.x0 = {0.995, 0.01};
    const double z[6] = {-2e-3, 1e-3, 3e-3, 8e-3, -1e-3, -2e-3};
    const ContactModel m = model(true);
    const ContactStep e = contactStep(g, m, 1e-3, z, dt, nullptr, false);
    ASSERT_LT(e.normal.g0, 0.0);
    ASSERT_GT(e.normal.g1, 1e-3);
    double err = 0.0, size = 0.0;
    TangentialBranch b;
    compare(g, m, 1e-3, z, err, size, b);
    EXPECT_GT(size, 0.0);
    EXPECT_LT(err, 1e-6*size);
}

TEST(ContactStepJacobian, ForcesAreThoseOfThePiecesAndConserveMomentum)
{
    // the assembled forces: equal and opposite, angular momentum about the origin kept
    // (l_i + l_k = |x_{n+1/2}|), and the normal and tangential parts' exact work
    ContactGeometry g;
    g.ri = 0.5;
    g.rk = 0.6;
    g.x0 = {0.8, 0.6};
    const double z[6] = {1e-3, -2e-3, 1e-2, -1e-3, 5e-4, -3e-2};
    const ContactModel m = model(false);
    const ContactStep e = contactStep(g, m, 2e-3, z, dt, nullptr, false);
    EXPECT_NEAR(e.Q[0] + e.Q[3], 0.0, 1e-12*std::abs(e.Q[0]));
    EXPECT_NEAR(e.Q[1] + e.Q[4], 0.0, 1e-12*std::abs(e.Q[1]));
    // torque about the mid-step centre of i: r x F of k's force at x_{n+1/2} plus both torques
    const double xm = g.x0.x + 0.5*(z[3] - z[0]), ym = g.x0.y + 0.5*(z[4] - z[1]);
    EXPECT_NEAR(xm*e.Q[4] - ym*e.Q[3] + e.Q[2] + e.Q[5], 0.0,
                1e-10*(std::abs(e.Q[2]) + std::abs(e.Q[5])));
    // Q . z = -(dPi) - fT dgT
    double work = 0.0;
    for (int r = 0; r < 6; ++r) work += e.Q[r]*z[r];
    EXPECT_NEAR(work, -(e.normal.energy1 - e.normal.energy0)
                      - (e.tangential.energy1 - e.tangential.energy0) - e.tangential.dissipated,
                1e-9*(e.normal.energy0 + e.tangential.energy0));
}

TEST(ContactStepJacobian, HighFrequencyTermMatchesCentralDifferences)
{
    // the law with chi = 0.4 (DiscreteGradient.hpp, highFrequencyStep): on the normal force
    // like the damping, and in the Coulomb cap; disc-disc and disc-wall, every branch
    std::mt19937 rng(13);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    ddaTest::BranchCounts branches;
    int walls = 0;
    for (int k = 0; k < 400; ++k) {
        ContactGeometry g;
        g.ri = 0.5;
        g.wall = k % 4 == 3;
        double z[6] = {1e-3*u(rng), 1e-3*u(rng), 1e-2*u(rng), 1e-3*u(rng), 1e-3*u(rng),
                       1e-2*u(rng)};
        if (g.wall) {
            g.a = {-1.0, 0.0};
            g.b = {1.0, 0.0};
            g.x0 = {0.5*u(rng), g.ri*(1.0 - 0.02 - 0.01*u(rng))};
            z[3] = z[4] = z[5] = 0.0;
        } else {
            g.rk = 0.4 + 0.2*std::abs(u(rng));
            const double a = 3.14159*u(rng);
            const double r0 = (g.ri + g.rk)*(1.0 - 0.01 - 0.005*u(rng));
            g.x0 = {r0*std::cos(a), r0*std::sin(a)};
        }
        const double gT0 = 2e-2*u(rng);
        ContactModel m = model(k % 2 == 0);
        m.highFrequencyDissipation = 0.4;
        const ContactStep e = contactStep(g, m, gT0, z, dt, nullptr, false);
        if (!(e.normal.g1 < -1e-4)) continue;
        if (g.wall && !(e.normal.w.x == 0.0)) continue;
        ASSERT_GT(e.highFrequency.dfD_dg1, 0.0);
        double err = 0.0, size = 0.0;
        TangentialBranch b;
        compare(g, m, gT0, z, err, size, b);
        EXPECT_LT(err, 1e-6*size) << "sample " << k;
        branches.add(b);
        walls += g.wall;
    }
    EXPECT_GT(branches.checked, 250);
    EXPECT_GT(walls, 50);
    branches.expectEachMoreThan(20);
}
