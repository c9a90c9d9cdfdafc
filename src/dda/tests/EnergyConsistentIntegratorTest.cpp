// The energy-consistent implicit integrator (physics.md, "Time integration (paper 3.2.2)" and
// its regression numbers).
#include "dda/EnergyConsistentIntegrator.hpp"
#include "dda/ContactPass.hpp"
#include "dda/Error.hpp"
#include "dda/ExplicitIntegrator.hpp"
#include "dda/HexPile.hpp"
#include "dda/World.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

namespace {

constexpr double pi = 3.14159265358979323846;
constexpr double unitRho = 4.0/pi;  // cylinder of d = 1 has m = 1

dda::SceneSettings scene(double kn, double kt, double mu, double gy = 0.0, double zeta = 0.0)
{
    dda::SceneSettings s;
    s.shape = dda::ParticleShape::cylinder;
    s.gx = 0.0;
    s.gy = gy;
    s.contact.kn = kn;
    s.contact.kt = kt;
    s.contact.mu = mu;
    s.contact.normalDamping = zeta;
    return s;
}

dda::Disc disc(double x, double y, double d, double rho, double vx = 0.0, double vy = 0.0,
               double omega = 0.0)
{
    dda::Disc c;
    c.x = x; c.y = y; c.d = d; c.rho = rho; c.vx = vx; c.vy = vy; c.omega = omega;
    return c;
}

dda::Wall floorWall(double x0, double x1, double y = 0.0)
{
    dda::Wall w;
    w.x0 = x0; w.y0 = y; w.x1 = x1; w.y1 = y;
    w.name = "floor";
    return w;
}

double gapOf(const dda::World& w)
{
    return std::hypot(w.discs[1].x - w.discs[0].x, w.discs[1].y - w.discs[0].y)
         - w.discs[0].radius() - w.discs[1].radius();
}

// A stiff closing contact: two unit discs at a gap of 3e-3 closing at 2 m/s, kn = 1e8 (the
// step-cut tests: a step of 1e-3 is 4.5 contact times)
dda::World stiffClosingPair()
{
    return dda::World(scene(1e8, 0.0, 0.0), {disc(-0.5015, 0.0, 1.0, unitRho, 1.0),
                                             disc(0.5015, 0.0, 1.0, unitRho, -1.0)});
}

// Newton capped at two iterations: the stiff closing pair's step cannot be solved whole
dda::ImplicitSettings twoIterations()
{
    dda::ImplicitSettings is;
    is.maxIterations = 2;
    return is;
}

struct ImpactResult
{
    double restitution = 0.0;      // -(relative normal velocity out)/(in)
    double deflectionDeg = 0.0;    // angle between relative velocities in and out
    double worstEnergyError = 0.0; // max |E - E0|/E0 over the steps
    double worstMomentum = 0.0;    // max |p_x| + |p_y| over the steps (starts at 0)
    double worstAngular = 0.0;     // max |L - L0|, L about the origin incl. spins
    double peakOverlap = 0.0;      // max -g [m]
    int maxIterations = 0;
    long steps = 0;
};

// Two unit discs (m = 1, r = 0.5), speeds +-1 along x, impact parameter b.
ImpactResult impact(double kn, double dt, double b, double kt = 0.0, double mu = 0.0)
{
    const double x0 = 0.5*std::sqrt(std::pow(1.02, 2) - b*b);  // start at a gap of 0.02
    dda::World world(scene(kn, kt, mu),
                     {disc(-x0, -0.5*b, 1.0, unitRho, 1.0), disc(x0, 0.5*b, 1.0, unitRho, -1.0)});
    dda::EnergyConsistentIntegrator ec;
    const double e0 = world.energy.total();
    const double vin[2] = {world.discs[1].vx - world.discs[0].vx,
                           world.discs[1].vy - world.discs[0].vy};
    ImpactResult r;
    auto angular = [&world]() {
        double l = 0.0;
        for (const dda::Disc& d : world.discs)
            l += d.mass*(d.x*d.vy - d.y*d.vx) + d.inertia*d.omega;
        return l;
    };
    const double L0 = angular();
    bool touched = false;
    for (long n = 0; n < 1000000; ++n) {
        const dda::StepReport rep = ec.step(world, dt);
        r.maxIterations = std::max(r.maxIterations, rep.newtonIterations);
        r.worstEnergyError = std::max(r.worstEnergyError, std::abs(world.energy.total() - e0)/e0);
        const double px = world.discs[0].mass*world.discs[0].vx + world.discs[1].mass*world.discs[1].vx;
        const double py = world.discs[0].mass*world.discs[0].vy + world.discs[1].mass*world.discs[1].vy;
        r.worstMomentum = std::max(r.worstMomentum, std::abs(px) + std::abs(py));
        r.worstAngular = std::max(r.worstAngular, std::abs(angular() - L0));
        const double g = gapOf(world);
        r.peakOverlap = std::max(r.peakOverlap, -g);
        touched = touched || g < 0.0;
        r.steps = n + 1;
        if (touched && g > 0.0) break;
    }
    EXPECT_TRUE(touched);
    const double vout[2] = {world.discs[1].vx - world.discs[0].vx,
                            world.discs[1].vy - world.discs[0].vy};
    const double nin = std::hypot(vin[0], vin[1]), nout = std::hypot(vout[0], vout[1]);
    r.restitution = nout/nin;
    const double c = (vin[0]*vout[0] + vin[1]*vout[1])/(nin*nout);
    r.deflectionDeg = std::acos(std::max(-1.0, std::min(1.0, c)))*180.0/pi;
    return r;
}

} // namespace

// ---------------------------------------------------------------------------------------------

TEST(EnergyConsistentHeadOn, RestitutionIsOneAtEveryStepSize)
{
    const double kn = 1e4;
    const double contactTime = pi/std::sqrt(2.0*kn/1.0);
    for (double frac : {0.01, 0.1, 0.5}) {
        const ImpactResult r = impact(kn, frac*contactTime, 0.0);
        EXPECT_NEAR(r.restitution, 1.0, 1e-8) << "dt = " << frac << " contact time";
        EXPECT_LT(r.worstEnergyError, 1e-9) << "dt = " << frac << " contact time";
        EXPECT_LT(r.worstMomentum, 1e-13);
        // penetration bound of the discrete gradient (physics.md): |g| <= sqrt(2 E0/kn), E0 = 1
        EXPECT_LE(r.peakOverlap, std::sqrt(2.0/kn)*(1.0 + 1e-8));
        if (frac == 0.01)  // and at a small step, the peak itself, 2 v0/omega = sqrt(2/kn)
            EXPECT_NEAR(r.peakOverlap, std::sqrt(2.0/kn), 2e-3*std::sqrt(2.0/kn));
    }
}

TEST(EnergyConsistentHeadOn, StiffContactAtLargeStepStaysBoundedWhereVerletRefuses)
{
    const double kn = 1e8, dt = 1e-3;   // dt ~ 4.5 contact times
    const ImpactResult r = impact(kn, dt, 0.0);
    EXPECT_NEAR(r.restitution, 1.0, 1e-8);
    EXPECT_LT(r.worstEnergyError, 1e-9);
    EXPECT_LE(r.peakOverlap, std::sqrt(2.0/kn)*(1.0 + 1e-8));

    dda::World world(scene(kn, 0.0, 0.0),
                     {disc(-0.51, 0.0, 1.0, unitRho, 1.0), disc(0.51, 0.0, 1.0, unitRho, -1.0)});
    dda::ExplicitIntegrator verlet;
    EXPECT_THROW(verlet.step(world, dt), dda::Error);
}

TEST(EnergyConsistentObliqueImpact, DeflectionMatchesTheOrbitIntegral)
{
    // physics.md: exact 104.717 deg (kn = 1e4) and 106.107 (kn = 1e6); the discrete gradient
    // at dt = 2e-4 gives 104.717 and 106.106. Hard discs: 180 - 2 asin(0.6) = 106.26.
    const ImpactResult a = impact(1e4, 2e-4, 0.6);
    EXPECT_NEAR(a.deflectionDeg, 104.717, 0.005);
    EXPECT_NEAR(a.restitution, 1.0, 1e-8);
    EXPECT_LT(a.worstEnergyError, 1e-9);
    EXPECT_LT(a.worstAngular, 1e-8);
    const ImpactResult b = impact(1e6, 2e-4, 0.6);
    EXPECT_NEAR(b.deflectionDeg, 106.107, 0.005);
    EXPECT_NEAR(b.restitution, 1.0, 1e-8);
    EXPECT_LT(b.worstEnergyError, 1e-9);
    // and at a tenth of the step it meets the exact orbit value closely
    const ImpactResult c = impact(1e6, 2e-5, 0.6);
    EXPECT_NEAR(c.deflectionDeg, 106.107, 0.001);
}

TEST(EnergyConsistentObliqueImpact, FrictionDissipatesAndTheBudgetBalances)
{
    const ImpactResult r = impact(1e5, 1e-4, 0.6, 1e5, 0.3);
    // the budget (dissipation included) is conserved; the motion lost energy to friction
    EXPECT_LT(r.worstEnergyError, 1e-9);
    EXPECT_LT(r.restitution, 1.0 - 1e-3);
    EXPECT_LT(r.worstMomentum, 1e-12);
    // the lever arms add up to the mid-step distance of the centres: the tangential forces
    // conserve angular momentum (L0 = 0.6 here), to the Newton tolerance
    EXPECT_LT(r.worstAngular, 1e-8);
}

TEST(EnergyConsistentWallBounce, FastDiscMovingPastTheBroadPhaseMarginStillBounces)
{
    // The disc moves 0.3 d per step, three times the broad phase's margin: the candidate
    // pairs must cover the step's motion. kn = 1e8: dt is ~8 contact times.
    dda::World world(scene(1e8, 0.0, 0.0), {disc(0.0, 0.5 + 0.31, 1.0, unitRho, 0.0, -300.0)},
                     {floorWall(-2.0, 2.0)});
    dda::EnergyConsistentIntegrator ec;
    const double e0 = world.energy.total();
    bool touched = false;
    for (int n = 0; n < 20; ++n) {
        ec.step(world, 1e-3);
        EXPECT_NEAR(world.energy.total(), e0, 1e-9*e0);
        EXPECT_GT(world.discs[0].y, 0.5 - std::sqrt(2.0*e0/1e8)*(1.0 + 1e-8));
        touched = touched || !world.contacts.empty() || world.discs[0].vy > 0.0;
    }
    EXPECT_TRUE(touched);
    EXPECT_NEAR(world.discs[0].vy, 300.0, 1e-6);
}

TEST(EnergyConsistentFreeFall, ExactForConstantForce)
{
    dda::World world(scene(1e6, 0.0, 0.0, -9.81), {disc(0.0, 10.0, 0.1, 2650.0, 0.3, 2.0, 1.5)});
    world.discs[0].extFx = 0.2*world.discs[0].mass;  // a constant external load as well
    dda::EnergyConsistentIntegrator ec;
    const double dt = 0.01;
    const double e0 = world.energy.total();
    for (int n = 1; n <= 100; ++n) {
        ec.step(world, dt);
        const double t = n*dt;
        EXPECT_NEAR(world.discs[0].x, 0.3*t + 0.5*0.2*t*t, 1e-12);
        EXPECT_NEAR(world.discs[0].y, 10.0 + 2.0*t - 0.5*9.81*t*t, 1e-12);
        // v_{n+1} = 2 (q_{n+1} - q_n)/dt - v_n carries a round-off ~ eps |q|/dt per step
        EXPECT_NEAR(world.discs[0].vy, 2.0 - 9.81*t, 1e-10);
        EXPECT_NEAR(world.discs[0].theta, 1.5*t, 1e-12);
    }
    EXPECT_NEAR(world.time, 1.0, 1e-12);
    EXPECT_NEAR(world.energy.total(), e0, 1e-12*std::abs(world.energy.gravitational) + 1e-12);
}

TEST(EnergyConsistentRolling, SlidingDiscEndsRollingAtTwoThirds)
{
    // Cylinder: I/(m r^2) = 1/2, so v_final = v0/(1 + 1/2) = 2/3 v0 whatever mu.
    for (double mu : {0.2, 0.6}) {
        const double kn = 1e6, r = 0.5, g = 9.81;
        const double y0 = r - 9.81/kn;   // resting overlap m g/kn
        dda::World world(scene(kn, kn, mu, -g), {disc(0.0, y0, 1.0, unitRho, 1.0)},
                         {floorWall(-5.0, 10.0)});
        dda::evaluateContacts(world);   // the resting overlap's energy belongs to E0
        dda::EnergyConsistentIntegrator ec;
        const double dt = 1e-3;
        const double e0 = world.energy.total();
        double eprev = e0, mechPrev = e0;
        const double tRoll = 1.0/(3.0*mu*g);
        const long nSteps = long((tRoll + 0.2)/dt);
        double vSum = 0.0, wSum = 0.0;
        long nAvg = 0;
        for (long n = 0; n < nSteps; ++n) {
            ec.step(world, dt);
            const double e = world.energy.total();
            ASSERT_LE(e, eprev + 1e-10) << "step " << n;   // never grows
            eprev = e;
            // the mechanical part (kinetic + potential + elastic) never grows either
            const double mech = e - world.energy.dissipatedFriction;
            ASSERT_LE(mech, mechPrev + 1e-10) << "step " << n;
            mechPrev = mech;
            if (world.time > tRoll + 0.05) {
                vSum += world.discs[0].vx; wSum += world.discs[0].omega; ++nAvg;
            }
        }
        ASSERT_GT(nAvg, 50);
        // time means over the stuck spring's small oscillation
        EXPECT_NEAR(vSum/nAvg, 2.0/3.0, 1e-3) << "mu " << mu;
        EXPECT_NEAR(-wSum/nAvg*r, 2.0/3.0, 2e-3) << "mu " << mu;
        EXPECT_GT(world.energy.dissipatedFriction, 0.0);
        // the kinetic energy lost, 1/2 - 1/2 (1 + 1/2)(2/3)^2 = 1/6, went into friction
        EXPECT_NEAR(world.energy.dissipatedFriction, 1.0/6.0, 2e-3) << "mu " << mu;
        EXPECT_NEAR(world.energy.total(), e0, 1e-8) << "mu " << mu;
    }
}

TEST(EnergyConsistentRolling, SphereEndsRollingAtFiveSevenths)
{
    // Sphere: I/(m r^2) = 2/5, v_final = 5/7 v0; the kinetic energy lost, 1/7, is friction's.
    const double kn = 1e6, r = 0.5, g = 9.81, mu = 0.4;
    dda::SceneSettings s = scene(kn, kn, mu, -g);
    s.shape = dda::ParticleShape::sphere;
    dda::World world(s, {disc(0.0, r - g/kn, 1.0, 6.0/pi, 1.0)}, {floorWall(-5.0, 10.0)});
    ASSERT_NEAR(world.discs[0].mass, 1.0, 1e-14);
    dda::evaluateContacts(world);
    dda::EnergyConsistentIntegrator ec;
    const double e0 = world.energy.total(), dt = 1e-3;
    const double tRoll = 2.0/(7.0*mu*g);   // (v0 - 5/7 v0)/(mu g)
    double vSum = 0.0;
    long nAvg = 0;
    while (world.time < tRoll + 0.2) {
        ec.step(world, dt);
        if (world.time > tRoll + 0.05) { vSum += world.discs[0].vx; ++nAvg; }
    }
    EXPECT_NEAR(vSum/nAvg, 5.0/7.0, 1e-3);
    EXPECT_NEAR(world.energy.dissipatedFriction, 1.0/7.0, 2e-3);
    EXPECT_NEAR(world.energy.total(), e0, 1e-8);
}

TEST(EnergyConsistentSlope, RollsOrSlidesDownAtTheTextbookAcceleration)
{
    // Cylinder on a 20 degree slope: rolls at g sin a/(1 + 1/2) when mu >= tan(a)/3, else
    // slides at g (sin a - mu cos a).
    const double a = 20.0*pi/180.0, g = 9.81, kn = 1e6, r = 0.5;
    const double ca = std::cos(a), sa = std::sin(a);
    for (double mu : {0.5, 0.05}) {
        dda::Wall slope;
        slope.x0 = -20.0*ca; slope.y0 = 20.0*sa; slope.x1 = 5.0*ca; slope.y1 = -5.0*sa;
        const double off = r - g*ca/kn;   // resting overlap along the normal (-sin a... up)
        dda::World world(scene(kn, kn, mu, -g), {disc(off*sa, off*ca, 1.0, unitRho)}, {slope});
        dda::evaluateContacts(world);
        dda::EnergyConsistentIntegrator ec;
        const double e0 = world.energy.total();
        double mech = e0;
        const double T = 0.5, dt = 1e-3;
        const double x0 = world.discs[0].x, y0 = world.discs[0].y;
        while (world.time < T - 1e-12) {
            ec.step(world, dt);
            const double m = world.energy.total() - world.energy.dissipatedFriction;
            ASSERT_LE(m, mech + 1e-10);   // the mechanical energy never grows
            mech = m;
        }
        const double dist = std::hypot(world.discs[0].x - x0, world.discs[0].y - y0);
        const double expected = mu >= std::tan(a)/3.0 ? g*sa/1.5 : g*(sa - mu*ca);
        EXPECT_NEAR(2.0*dist/(T*T), expected, 2e-3*expected) << "mu " << mu;
        EXPECT_NEAR(world.energy.total(), e0, 1e-8);
        if (mu >= std::tan(a)/3.0) EXPECT_LT(world.energy.dissipatedFriction, 1e-4*e0 + 1e-6);
    }
}

TEST(EnergyConsistentPile, FrictionalPileStaysAtRestAndEnergyNeverGrows)
{
    // 15 grains of d = 1 cm (5 + 4 + 3 + 2 + 1), hexagonal packing, the base row fixed, every
    // contact frictional. (With a free base on a floor the pile spreads: rolling without
    // rolling resistance lets the corner grains roll out, under either integrator.)
    const double d = 0.01;
    dda::SceneSettings s = scene(1e5, 1e5, 0.5, -9.81);
    s.shape = dda::ParticleShape::sphere;
    std::vector<dda::Disc> discs = dda::makeHexPile(5, 5, d, 2650.0, true);
    dda::World world(s, discs);
    dda::evaluateContacts(world);
    dda::EnergyConsistentIntegrator ec;
    const double m = world.discs[0].mass;
    const double contactTime = pi*std::sqrt(m/s.contact.kn);
    const double dt = 2.0*contactTime;   // a step no explicit scheme takes
    double eprev = world.energy.total();
    for (int n = 0; n < 300; ++n) {
        ec.step(world, dt);
        const double e = world.energy.total();
        ASSERT_LE(e, eprev + 1e-9*std::abs(eprev) + 1e-15) << "step " << n;
        eprev = e;
    }
    double largest = 0.0;
    for (std::size_t j = 0; j < discs.size(); ++j)
        largest = std::max(largest, std::hypot(world.discs[j].x - discs[j].x,
                                                world.discs[j].y - discs[j].y));
    // the settling under gravity: a few times the sum of the overlaps down the pile, each of
    // order m g/kn ~ 1.4e-7 m (undamped, so the pile oscillates about its settled state)
    const double overlap = m*9.81/s.contact.kn;
    EXPECT_LT(largest, 40.0*overlap);
    EXPECT_LT(largest, 1e-3*d);
    EXPECT_LT(world.diagnostics.largestOverlapRatio, 1e-4);
}

TEST(EnergyConsistentPile, LargePileOnTheIterativeSolverConservesEnergy)
{
    // 253 grains, 231 free: 693 unknowns, above the size where BiCGSTAB (Jacobi) replaces the
    // sparse LU. Frictional and undamped: the budget must hold to the tolerance.
    const double d = 0.01;
    dda::SceneSettings s = scene(1e5, 1e5, 0.5, -9.81);
    s.shape = dda::ParticleShape::sphere;
    dda::World world(s, dda::makeHexPile(22, 22, d, 2650.0, true));
    dda::evaluateContacts(world);
    dda::EnergyConsistentIntegrator ec;
    const double e0 = world.energy.total();
    const double dt = 0.1*pi*std::sqrt(world.discs[0].mass/s.contact.kn);
    for (int n = 0; n < 8; ++n) {
        ec.step(world, dt);
        EXPECT_NEAR(world.energy.total(), e0, 1e-9*std::abs(e0));
    }
    EXPECT_LT(world.diagnostics.largestOverlapRatio, 1e-3);
}

TEST(EnergyConsistentNewton, ConvergesQuadraticallyWithTheClosedFormFrictionJacobian)
{
    // A frictional oblique impact at a large step: the Jacobian's normal, tangential and
    // damping blocks in closed form (DiscreteGradient.hpp contactStep); the residual must fall
    // quadratically (each iterate's exponent about doubles) until it meets the tolerance.
    dda::World world(scene(1e6, 1e6, 0.3),
                     {disc(-0.45, -0.3, 1.0, unitRho, 1.0, 0.0, 2.0),
                      disc(0.45, 0.3, 1.0, unitRho, -1.0, 0.0)});
    dda::ImplicitSettings is;
    is.tolerance = 1e-13;
    dda::EnergyConsistentIntegrator ec(is);
    int checked = 0;
    for (int n = 0; n < 100; ++n) {
        const dda::StepReport rep = ec.step(world, 1e-3);
        const std::vector<double>& h = ec.residualHistory();
        if (rep.newtonIterations < 2) continue;
        // r_{k+1} <= C r_k^2 with C of order 1 (relative residuals), down to round-off
        for (std::size_t k = 0; k + 1 < h.size(); ++k)
            if (h[k] < 1e-2) EXPECT_LT(h[k + 1], 100.0*h[k]*h[k] + 1e-13) << "step " << n << " it " << k;
        EXPECT_LE(rep.newtonIterations, 6);
        ++checked;
    }
    EXPECT_GE(checked, 2);
}

TEST(EnergyConsistentNewton, FailureThrowsAndLeavesTheWorldUnchanged)
{
    dda::World world(scene(1e8, 0.0, 0.0),
                     {disc(-0.5005, 0.0, 1.0, unitRho, 1.0), disc(0.5005, 0.0, 1.0, unitRho, -1.0)});
    dda::ImplicitSettings is;
    is.maxIterations = 1;
    dda::EnergyConsistentIntegrator ec(is);
    ec.step(world, 1e-5);    // evaluates the start contacts
    const dda::World before = world;
    try {
        ec.step(world, 1e-3);
        FAIL() << "expected dda::Error";
    } catch (const dda::Error& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("did not converge"), std::string::npos) << what;
        EXPECT_NE(what.find("step 2"), std::string::npos) << what;
        EXPECT_NE(what.find("residual"), std::string::npos) << what;
    }
    EXPECT_EQ(world.time, before.time);
    EXPECT_EQ(world.diagnostics.steps, before.diagnostics.steps);
    for (int j = 0; j < 2; ++j) {
        EXPECT_EQ(world.discs[j].x, before.discs[j].x);
        EXPECT_EQ(world.discs[j].vx, before.discs[j].vx);
    }
    EXPECT_EQ(world.contacts.size(), before.contacts.size());
    EXPECT_EQ(world.energy.total(), before.energy.total());
    EXPECT_EQ(world.settings.broadPhaseMargin, before.settings.broadPhaseMargin);
}

TEST(EnergyConsistentNewton, StepCutWhenNewtonStallsKeepsTheEnergy)
{
    // With an iteration cap of 2 a stiff closing contact cannot be solved in one step of
    // 4.5 contact times; the integrator halves the step (DDA's practice) and still conserves
    // the energy and gives restitution 1.
    dda::World world = stiffClosingPair();
    const dda::ImplicitSettings is = twoIterations();
    dda::EnergyConsistentIntegrator ec(is);
    const double e0 = world.energy.total();
    int cut = 0;
    bool touched = false;
    for (int n = 0; n < 20; ++n) {
        const dda::StepReport r = ec.step(world, 1e-3);
        if (!r.message.empty()) ++cut;
        EXPECT_NEAR(world.energy.total(), e0, 1e-9*e0);
        EXPECT_NEAR(world.time, (n + 1)*1e-3, 1e-15);
        EXPECT_EQ(world.diagnostics.steps, n + 1);
        touched = touched || gapOf(world) < 0.0;
        if (touched && gapOf(world) > 0.0) break;
    }
    EXPECT_GT(cut, 0);
    EXPECT_NEAR(world.discs[1].vx - world.discs[0].vx, 2.0, 2e-8);
}

TEST(EnergyConsistentDamping, RestitutionOfTheDampingRatioAndBalancedBudget)
{
    const double kn = 1e6, zeta = 0.1;
    dda::World world(scene(kn, 0.0, 0.0, 0.0, zeta),
                     {disc(-0.51, 0.0, 1.0, unitRho, 1.0), disc(0.51, 0.0, 1.0, unitRho, -1.0)});
    dda::EnergyConsistentIntegrator ec;
    const double e0 = world.energy.total();
    const double contactTime = pi/std::sqrt(2.0*kn);
    bool touched = false;
    for (int n = 0; n < 100000; ++n) {
        ec.step(world, contactTime/400.0);
        EXPECT_NEAR(world.energy.total(), e0, 1e-9*e0);
        const double g = gapOf(world);
        touched = touched || g < 0.0;
        if (touched && g > 0.0) break;
    }
    const double e = (world.discs[1].vx - world.discs[0].vx)/2.0;
    EXPECT_NEAR(e, dda::restitutionFromDamping(zeta), 5e-3);
    EXPECT_GT(world.energy.dissipatedDamping, 0.0);
}

// A step Newton cannot converge within maxIterations is done as halves (StepHalving.hpp): a
// cut step ends where its pieces taken as steps of their own end (bit for bit), counts as one
// step at t0 + dt; without cuts the step throws with the world as it was.
TEST(EnergyConsistentStepCut, CutStepEqualsItsPiecesAndNoCutsKeepsTheWorld)
{
    // the scene of StepCutWhenNewtonStallsKeepsTheEnergy: a stiff closing contact, cap 2
    dda::World world = stiffClosingPair();
    const dda::ImplicitSettings is = twoIterations();
    dda::EnergyConsistentIntegrator ec(is);
    const double dt = 1e-3;
    int compared = 0, refused = 0;
    for (int n = 0; n < 20; ++n) {
        const dda::World before = world;
        const dda::StepReport r = ec.step(world, dt);
        if (r.message.empty()) continue;
        EXPECT_EQ(world.diagnostics.steps, n + 1);
        EXPECT_NEAR(world.time, before.time + dt, 1e-18);
        // the same step without cuts: refused, the world as it was
        dda::World once = before;
        dda::EnergyConsistentIntegrator noCuts(is, 0);
        EXPECT_THROW(noCuts.step(once, dt), dda::Error);
        EXPECT_EQ(once.discs[0].x, before.discs[0].x);
        EXPECT_EQ(once.discs[1].vx, before.discs[1].vx);
        EXPECT_EQ(once.time, before.time);
        ++refused;
        // the same halving done by hand: a piece that fails is done as two halves
        dda::World steps = before;
        std::function<void(double)> piece = [&](double h) {
            try { noCuts.step(steps, h); }
            catch (const dda::Error&) { piece(0.5*h); piece(0.5*h); }
        };
        piece(dt);
        for (std::size_t a = 0; a < 2; ++a) {
            EXPECT_EQ(world.discs[a].x, steps.discs[a].x) << "step " << n << ", disc " << a;
            EXPECT_EQ(world.discs[a].vx, steps.discs[a].vx) << "step " << n << ", disc " << a;
        }
        ++compared;
    }
    EXPECT_GT(refused, 0);
    EXPECT_GT(compared, 0);
}
