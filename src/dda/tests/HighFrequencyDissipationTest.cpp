// The high-frequency dissipation of the energy-consistent integrator
// (ImplicitSettings::highFrequencyDissipation = chi; DiscreteGradient.hpp, highFrequencyStep,
// after Armero & Romero 2001): the amplification of a stiff contact mode, the term's sign and
// size, the energy budget that still closes, and the setting's range.
#include "dda/ContactPass.hpp"
#include "dda/DiscreteGradient.hpp"
#include "dda/EnergyConsistentIntegrator.hpp"
#include "dda/Error.hpp"
#include "dda/ExplicitIntegrator.hpp"
#include "dda/HexPile.hpp"
#include "dda/World.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace {

constexpr double pi = 3.14159265358979323846;

// A cylinder of d = 1 and m = 1 resting on a floor at y = 0 under a constant load F down, no
// gravity, no friction: a linear spring kn about the overlap F/kn while the contact stays
// closed. omega = sqrt(kn/m) = 1e5 1/s, and dt = 1e-3 s: omega dt = 100.
constexpr double kn = 1e10, load = 1e3, dt = 1e-3;

dda::World discOnSpring(double offset)
{
    dda::SceneSettings s;
    s.shape = dda::ParticleShape::cylinder;
    s.gx = 0.0;
    s.gy = 0.0;
    s.contact.kn = kn;
    s.contact.kt = 0.0;
    s.contact.mu = 0.0;
    dda::Disc c;
    c.d = 1.0;
    c.rho = 4.0/pi;
    c.y = 0.5 - (load/kn + offset);
    c.extFy = -load;
    dda::Wall floor;
    floor.x0 = -1.0; floor.x1 = 1.0;
    floor.name = "floor";
    dda::World w(s, {c}, {floor});
    dda::evaluateContacts(w);
    return w;
}

double offsetOf(const dda::World& w) { return 0.5 - w.discs[0].y - load/kn; }

dda::ImplicitSettings withChi(double chi)
{
    dda::ImplicitSettings is;
    is.highFrequencyDissipation = chi;
    return is;
}

} // namespace

// The step of the linear spring from rest at an offset d0 from equilibrium, Omega = omega dt,
// a = (1 - chi)/2, b = (1 + chi)/2: d1 - d0 = dt (v0 + v1)/2, v1 - v0 = -dt omega^2 (a d0 +
// b d1), so d1/d0 = (2 - Omega^2 a)/(2 + Omega^2 b) -> -(1 - chi)/(1 + chi) as Omega grows
// (the difference is 2/(b (2 + Omega^2 b)): 6.6e-4 at chi 0.1, Omega 100). chi = 0 keeps the
// amplitude (-0.9992, the rest of the energy in the velocity); chi > 0 takes a fraction
// 1 - ((1 - chi)/(1 + chi))^2 of the mode's energy per step, booked as dissipated.
TEST(HighFrequencyDissipation, StiffSpringModeIsMultipliedByMinusOneMinusChiOverOnePlusChi)
{
    const double omegaDt = std::sqrt(kn/1.0)*dt;
    ASSERT_NEAR(omegaDt, 100.0, 1e-9);
    const double d0 = 0.5*load/kn;   // stays closed: |d| < load/kn
    for (double chi : {0.0, 0.05, 0.1, 0.2, 0.5, 0.9}) {
        dda::World w = discOnSpring(d0);
        ASSERT_NEAR(offsetOf(w), d0, 1e-9*d0);
        dda::EnergyConsistentIntegrator ec(withChi(chi));
        const double e0 = w.energy.total();
        ec.step(w, dt);
        const double a = 0.5*(1.0 - chi), b = 0.5*(1.0 + chi);
        const double W2 = omegaDt*omegaDt;
        const double exact = (2.0 - W2*a)/(2.0 + W2*b);
        const double ratio = offsetOf(w)/d0;
        EXPECT_NEAR(ratio, exact, 1e-6) << "chi " << chi;
        EXPECT_NEAR(ratio, -(1.0 - chi)/(1.0 + chi), 2.0/(b*(2.0 + W2*b)) + 1e-6)
            << "chi " << chi;
        // the energy identity: what the mode lost is in the dissipation, to the Newton
        // tolerance, and it is exactly chi/2 kn (d1 - d0)^2 (the gap's change)
        const double d1 = offsetOf(w);
        EXPECT_NEAR(w.energy.total(), e0, 1e-9*e0) << "chi " << chi;
        EXPECT_NEAR(w.energy.dissipatedHighFrequency, 0.5*chi*kn*(d1 - d0)*(d1 - d0),
                    1e-6*0.5*kn*d0*d0) << "chi " << chi;
        EXPECT_EQ(w.energy.dissipatedDamping, w.energy.dissipatedHighFrequency);
    }
}

// Ten steps: the offsets are those of the scheme's recurrence (the step above with
// p = v dt: d1 = ((2 - Omega^2 a) d0 + 2 p0)/(2 + Omega^2 b), p1 = 2 (d1 - d0) - p0), which has
// the eigenvalues -0.6695 (the displacement mode, -(1 - chi)/(1 + chi) = -0.6667 in the limit)
// and -0.9960 (a velocity mode whose energy is a fraction O(1/Omega^2) of the mode's) at chi
// 0.2; chi = 0 keeps |d| near d0 (the eigenvalues' modulus is 1)
TEST(HighFrequencyDissipation, StiffSpringModeFollowsTheSchemesRecurrenceAndTheBudgetCloses)
{
    const double d0 = 0.5*load/kn, W2 = 1e4;
    for (double chi : {0.0, 0.2}) {
        dda::World w = discOnSpring(d0);
        dda::EnergyConsistentIntegrator ec(withChi(chi));
        const double e0 = w.energy.total();
        const double a = 0.5*(1.0 - chi), b = 0.5*(1.0 + chi);
        double d = d0, p = 0.0;
        for (int n = 0; n < 10; ++n) {
            ec.step(w, dt);
            const double d1 = ((2.0 - W2*a)*d + 2.0*p)/(2.0 + W2*b);
            p = 2.0*(d1 - d) - p;
            d = d1;
            EXPECT_NEAR(offsetOf(w), d, 1e-6*d0) << "chi " << chi << " step " << n;
            EXPECT_NEAR(w.energy.total(), e0, 1e-9*e0) << "chi " << chi << " step " << n;
        }
        if (chi > 0.0) EXPECT_LT(std::abs(offsetOf(w)), 0.2*d0);
        else EXPECT_GT(std::abs(offsetOf(w)), 0.8*d0);
    }
}

// The term's dissipation fH (g1 - g0) = chi/2 kn (o1 - o0)(g1 - g0) is never negative and is
// -(chi/2)(fN(g1) - fN(g0))(g1 - g0), fN(g) = kn <-g>, for gaps on either side of 0
TEST(HighFrequencyDissipation, TermIsTheJumpOfThePenaltyForceAndNeverNegative)
{
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const double k = 3e7, chi = 0.3;
    auto fN = [k](double g) { return g < 0.0 ? -k*g : 0.0; };
    for (int s = 0; s < 1000; ++s) {
        const double g0 = 1e-3*u(rng), g1 = 1e-3*u(rng);
        const dda::dg::DampingStep h = dda::dg::highFrequencyStep(chi, k, g0, g1);
        EXPECT_NEAR(h.fD, -0.5*chi*(fN(g1) - fN(g0)), 1e-12*k*1e-3);
        EXPECT_GE(h.dissipated, 0.0);
        EXPECT_NEAR(h.dissipated, -0.5*chi*(fN(g1) - fN(g0))*(g1 - g0), 1e-12*k*1e-6);
        EXPECT_EQ(h.dfD_dg1, g1 < 0.0 ? 0.5*chi*k : 0.0);
    }
    const dda::dg::DampingStep none = dda::dg::highFrequencyStep(0.0, k, -1e-4, -3e-4);
    EXPECT_EQ(none.fD, 0.0);
    EXPECT_EQ(none.dfD_dg1, 0.0);
    EXPECT_EQ(none.dissipated, 0.0);
}

// The 55-disc heap of StiffHeapNewtonTest (kn = kt = 1e10, mu 0.7, undamped, from gap 0) at 10
// dtCrit with chi = 0.2: the budget's total constant to 1e-12 of sum W d every step, the
// high-frequency part of the dissipation growing every step and a sizeable part of what the
// heap released (with friction the rest)
TEST(HighFrequencyDissipation, HeapBudgetClosesWithTheTermBookedAndNonNegative)
{
    const double d = 0.01;
    dda::SceneSettings s;
    s.shape = dda::ParticleShape::sphere;
    s.gx = 0.0;
    s.gy = -9.81;
    s.contact = {1e10, 1e10, 0.7, 0.0};
    dda::World w(s, dda::makeHexPile(10, 10, d, 2650.0));
    dda::evaluateContacts(w);
    double weightScale = 0.0;
    for (const dda::Disc& q : w.discs)
        if (!q.fixed) weightScale += q.mass*9.81*d;
    dda::EnergyConsistentIntegrator ec(withChi(0.2));
    const double dt = 10.0*dda::explicitCriticalStep(w);
    const double e0 = w.energy.total();
    double before = 0.0, worst = 0.0;
    for (int n = 0; n < 40; ++n) {
        ec.step(w, dt);
        worst = std::max(worst, std::abs(w.energy.total() - e0)/weightScale);
        EXPECT_GE(w.energy.dissipatedHighFrequency, before) << "step " << n;
        before = w.energy.dissipatedHighFrequency;
    }
    EXPECT_LT(worst, 1e-12);
    EXPECT_GT(w.energy.dissipatedHighFrequency, 0.0);
    EXPECT_EQ(w.energy.dissipatedDamping, w.energy.dissipatedHighFrequency);   // undamped law
    EXPECT_GT(w.energy.dissipatedHighFrequency,
              0.05*(w.energy.dissipatedHighFrequency + w.energy.dissipatedFriction));
}

TEST(HighFrequencyDissipation, SettingOutsideZeroToOneIsRefused)
{
    for (double chi : {-0.1, 1.0, 1.5, std::numeric_limits<double>::quiet_NaN()})
        EXPECT_THROW(dda::EnergyConsistentIntegrator(withChi(chi)), dda::Error) << chi;
    EXPECT_NO_THROW(dda::EnergyConsistentIntegrator(withChi(0.0)));
    EXPECT_NO_THROW(dda::EnergyConsistentIntegrator(withChi(0.99)));
}
