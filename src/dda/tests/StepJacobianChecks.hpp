#pragma once
// What the step-Jacobian tests of one contact (ContactStepJacobianTest) and of one contact
// point (PointStepTest) share: their contact law and the comparison of a closed-form
// Jacobian with central finite differences of the forces themselves.

#include "dda/DiscreteGradient.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace ddaTest {

//! The law of both tests: penalties and friction of a small stiff contact, step dt
namespace stepLaw {

constexpr double kn = 1e5, kt = 4e4, mu = 0.4, c = 50.0, dt = 1e-3;

//! That law with its normal damping, or without
inline dda::dg::ContactModel model(bool damped)
{
    dda::dg::ContactModel m;
    m.kn = kn; m.kt = kt; m.mu = mu; m.c = damped ? c : 0.0; m.friction = true;
    return m;
}

} // namespace stepLaw

//! Largest |dQ[r][col] - central difference| over the first cols rows and columns (err) and
//! the largest |central difference| (size). forces(z) is the step at z on the branch dQ was
//! taken on (its Q: the generalised forces), h(col) the increment of column col.
template<class Forces, class Increment>
void centralDifferences(const double (&dQ)[6][6], const double z[6], int cols, Forces forces,
                        Increment h, double& err, double& size)
{
    err = 0.0;
    size = 0.0;
    for (int col = 0; col < cols; ++col) {
        const double hc = h(col);
        double zp[6], zm[6];
        std::copy(z, z + 6, zp);
        std::copy(z, z + 6, zm);
        zp[col] += hc;
        zm[col] -= hc;
        const auto ep = forces(zp);
        const auto em = forces(zm);
        for (int r = 0; r < cols; ++r) {
            const double fd = (ep.Q[r] - em.Q[r])/(2.0*hc);
            err = std::max(err, std::abs(dQ[r][col] - fd));
            size = std::max(size, std::abs(fd));
        }
    }
}

//! The tangential branches the samples of a Jacobian test were taken on
struct BranchCounts
{
    int checked = 0, stick = 0, slip = 0, clamp = 0;

    void add(const dda::dg::TangentialBranch& b)
    {
        ++checked;
        if (b.slip == 0) ++stick; else ++slip;
        if (b.clamp != 0) ++clamp;
    }

    //! Each branch (stick, slip, clamped) taken more than atLeast times
    void expectEachMoreThan(int atLeast) const
    {
        EXPECT_GT(stick, atLeast);
        EXPECT_GT(slip, atLeast);
        EXPECT_GT(clamp, atLeast);
    }
};

} // namespace ddaTest
