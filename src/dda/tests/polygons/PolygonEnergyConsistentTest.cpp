// energyConsistent with friction and damping in polygon scenes: the Coulomb block on
// a slope, a damped block coming to rest, the energy budget closed to the Newton tolerance,
// steps far above the explicit critical step.
//
// The budget's tolerance, derived. The step solves R(u) = M (u - dt v_n) - dt^2/2 F = 0 only to
// a relative residual tol (EnergyConsistentIntegrator.cpp: the largest entry of R, rotation rows
// in force units, over the largest of its terms); the bound below takes it as |R| <= tol * scale
// with 2-norms over the 3N unknowns, which the measured defects stay far below.
// With u = dt (v_n + v_{n+1})/2 the kinetic energy changes by
//     dK = u . F + 2 u . R/dt^2,
// and u . F is exactly minus the change of the potential, spring and gravitational energies
// minus the dissipation plus the external work (the discrete gradient and the spring and
// damping forces' exact work). So each step adds delta = 2 u . R/dt^2 to the budget's total:
//     |delta| <= |v_n + v_{n+1}| |R|/dt,
// and from the scale's terms (M (u - dt v_n) = dt M (v_{n+1} - v_n)/2, F = that * 2/dt^2
// - R 2/dt^2 - F_w, the effective weights and loads F_w):
//     scale <= dt (|M dv| + dt |F_w| + |M v_n|)/(1 - tol),
//     |delta| <= tol |v_n + v_{n+1}| (|M dv| + dt |F_w| + |M v_n|)/(1 - tol).
// budgetBound() sums this over the steps of a run, from the states before and after each step,
// plus the round-off of the energies (8 eps of the sum of their magnitudes per step).
#include "PolygonTestScenes.hpp"
#include "dda/EnergyConsistentIntegrator.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <limits>
#include <vector>

using namespace ddaPolyTest;

namespace {

constexpr double mu = 0.5;

//! Velocities, masses and effective weights + loads of the free bodies, 3 per body.
struct FreeState { std::vector<double> v, M, Fw; };

FreeState freeState(const dda::World& s)
{
    FreeState f;
    for (const dda::Disc& d : s.discs)
    {
        if (d.fixed) continue;
        f.v.insert(f.v.end(), {d.vx, d.vy, d.omega});
        f.M.insert(f.M.end(), {d.mass, d.mass, d.inertia});
        f.Fw.insert(f.Fw.end(), {s.weightX(d) + d.extFx, s.weightY(d) + d.extFy, d.extTorque});
    }
    for (const dda::PolygonBody& p : s.polygons)
    {
        if (p.fixed) continue;
        f.v.insert(f.v.end(), {p.vx, p.vy, p.omega});
        f.M.insert(f.M.end(), {p.mass, p.mass, p.inertia});
        f.Fw.insert(f.Fw.end(), {s.weightX(p) + p.extFx, s.weightY(p) + p.extFy, p.extTorque});
    }
    return f;
}

//! The bound on one step's budget defect (file comment), from the states before and after.
double stepBound(const FreeState& a, const FreeState& b, double dt, double tol)
{
    double vs = 0, mdv = 0, fw = 0, mv = 0;
    for (std::size_t j = 0; j < a.v.size(); ++j)
    {
        vs += (a.v[j] + b.v[j])*(a.v[j] + b.v[j]);
        mdv += std::pow(a.M[j]*(b.v[j] - a.v[j]), 2);
        fw += a.Fw[j]*a.Fw[j];
        mv += std::pow(a.M[j]*a.v[j], 2);
    }
    return tol*std::sqrt(vs)*(std::sqrt(mdv) + dt*std::sqrt(fw) + std::sqrt(mv))/(1.0 - tol);
}

double magnitudes(const dda::EnergyBudget& e)
{
    return std::abs(e.kinetic) + std::abs(e.gravitational) + std::abs(e.elastic())
         + std::abs(e.dissipatedFriction) + std::abs(e.dissipatedDamping) + std::abs(e.externalWork);
}

//! Runs n steps; the largest |total - total_0| against the accumulated bound of the file comment.
struct BudgetRun
{
    double worstError = 0.0;    //!< max over the run of |total(t) - total(0)| [J]
    double worstRatio = 0.0;    //!< max over the run of |total(t) - total(0)| / bound(t)
    double bound = 0.0;         //!< the accumulated bound at the end [J]
    double largestKinetic = 0.0;
    double largestOverlap = 0.0;
};

BudgetRun runBudget(dda::World& scene, dda::EnergyConsistentIntegrator& ec, double dt,
                    long n)
{
    const double tol = ec.settings().tolerance, eps = std::numeric_limits<double>::epsilon();
    const double e0 = scene.energy.total();
    BudgetRun r;
    for (long k = 0; k < n; ++k)
    {
        const FreeState a = freeState(scene);
        ec.step(scene, dt);
        const FreeState b = freeState(scene);
        const dda::EnergyBudget e = scene.energy;
        // round-off: of the energies' sums, and of the elastic energy through the gaps (a gap is
        // a difference of coordinates, its round-off eps (|p| + size); the integrator leaves a
        // pair's discrete-gradient mismatch below 4 times that uncorrected)
        double gapNoise = 0.0;
        const double kn = scene.settings.contact.kn;
        for (const dda::Contact& c : scene.contacts.contacts)
            if (dda::polygonKind(c.kind))
                gapNoise += kn*std::abs(c.gN)*(std::abs(c.px) + std::abs(c.py)
                                               + 2.0*scene.polygons[c.i].boundingRadius);
            else
                gapNoise += kn*std::abs(c.gN)*(std::abs(scene.discs[c.i].x)
                                               + std::abs(scene.discs[c.i].y) + scene.discs[c.i].d);
        r.bound += stepBound(a, b, dt, tol) + 8.0*eps*magnitudes(e) + 16.0*eps*gapNoise;
        const double err = std::abs(e.total() - e0);
        r.worstError = std::max(r.worstError, err);
        r.worstRatio = std::max(r.worstRatio, err/r.bound);
        r.largestKinetic = std::max(r.largestKinetic, e.kinetic);
        r.largestOverlap = std::max(r.largestOverlap, scene.diagnostics.largestPolygonOverlapRatio);
    }
    return r;
}

//! The scene of blockOnSlope with energyConsistent at ratio times the explicit critical step,
//! measured after 0.1 s. The start (tangential springs unloaded, the normal springs' vibration
//! excited) is a transient the explicit test lets decay for 0.01 s. At dt = 4 dt_crit there are
//! only 6 steps in 0.01 s, and the midpoint rule damps the normal mode (omega dt = 4.2, zeta 0.3)
//! by a factor 0.79 per step: 0.24 of it is left then (measured: the block at phi - 1 deg still
//! slips 1.2e-5 m in the window, the acceleration at phi + 1 deg is off by 1.3e-3); after 0.1 s
//! (65 steps) 2e-7 is.
SlideResult slideImplicit(double a, double ratio)
{
    dda::World scene = blockOnSlope(a, mu);
    dda::EnergyConsistentIntegrator ec;
    return measureSlide(scene, ec, ratio*dda::explicitCriticalStep(scene), 0.1);
}

//! A 1 cm x 0.6 cm block dropped turned by 20 deg from 1 cm above a floor (gravity -g), with
//! friction (kn = kt = 1e6, mu 0.5) and the damping ratio zeta.
dda::World droppedBlock(double zeta)
{
    dda::SceneSettings s = settings(1e6, 1e6, mu, zeta, 0.0, -g);
    dda::PolygonBody block = dda::rectanglePolygon(0.01, 0.006, 0.0, 0.015, 2650, false);
    block.theta = 20.0*pi/180.0;
    return dda::World(s, {}, {wall(-1, 0, 1, 0, "floor")}, {block});
}

} // namespace

TEST(PolygonEnergyConsistent, BlockStaysBelowTheFrictionAngle)
{
    const double phi = std::atan(mu);
    for (double ratio : {0.5, 4.0})
        for (double a : {20.0*pi/180.0, phi - 1.0*pi/180.0})
        {
            const SlideResult r = slideImplicit(a, ratio);
            std::printf("energyConsistent, dt/dt_crit %.1f, a = %.3f deg: displacement %.2e m, speed %.2e m/s\n",
                        ratio, a*180/pi, r.displacement, r.speed);
            // sliding at the lowest slope tested below would move it by 0.5*0.19*0.05^2 = 2.4e-4 m
            EXPECT_LT(std::abs(r.displacement), 1e-7) << "a = " << a*180/pi << ", ratio " << ratio;
            EXPECT_LT(std::abs(r.speed), 1e-5) << "a = " << a*180/pi << ", ratio " << ratio;
        }
}

TEST(PolygonEnergyConsistent, BlockSlidesWithCoulombAccelerationAbove)
{
    const double phi = std::atan(mu);
    for (double ratio : {0.5, 4.0})
        for (double a : {phi + 1.0*pi/180.0, 35.0*pi/180.0, 50.0*pi/180.0})
        {
            const double expected = g*(std::sin(a) - mu*std::cos(a));
            const SlideResult r = slideImplicit(a, ratio);
            std::printf("energyConsistent, dt/dt_crit %.1f, slide a = %.3f deg: acceleration %.6f m/s^2, "
                        "expected %.6f, relative error %.2e\n", ratio, a*180/pi, r.acceleration,
                        expected, r.acceleration/expected - 1.0);
            // Steady sliding is exact in the scheme (the slip branch's force is mu f_N, f_N =
            // m g cos a): what is left is the start's transient, ~2e-7 of it after 0.1 s
            // (slideImplicit). The explicit test allows 1e-3.
            EXPECT_NEAR(r.acceleration, expected, 1e-6*expected) << "a = " << a*180/pi << ", ratio " << ratio;
        }
}

TEST(PolygonEnergyConsistent, DiscRollsAndBlockSlidesInTheSameScene)
{
    // the disc contacts of a polygon scene take the same law: a disc (cylinder, I = m r^2/2) on
    // the floor at a = 20 deg rolls without slipping (tan a = 0.36 < 3 mu) at (2/3) g sin a,
    // next to the block (50 cm away) sliding at g (sin a - mu cos a) on the same floor, a = 35 deg
    for (double deg : {20.0, 35.0})
    {
        const double a = deg*pi/180.0;
        dda::World block = blockOnSlope(a, mu);
        dda::Disc disc;
        disc.d = 0.01; disc.rho = 2650; disc.x = -0.5;
        disc.y = 0.005 - 2650*pi*0.25e-4*g*std::cos(a)/1e6;   // at its static overlap
        dda::World scene(block.settings, {disc}, block.walls, block.polygons);
        dda::EnergyConsistentIntegrator ec;
        const double dt = 2.0*dda::explicitCriticalStep(scene);
        run(scene, ec, dt, long(0.1/dt));
        const long n = long(0.05/dt);
        double st = 0, sd = 0, sp = 0, stt = 0, std_ = 0, stp = 0;
        for (long k = 0; k < n; ++k)
        {
            ec.step(scene, dt);
            const double t = scene.time, vd = scene.discs[0].vx, vp = scene.polygons[0].vx;
            st += t; sd += vd; sp += vp; stt += t*t; std_ += t*vd; stp += t*vp;
        }
        const double aDisc = (n*std_ - st*sd)/(n*stt - st*st), aBlock = (n*stp - st*sp)/(n*stt - st*st);
        const double rolling = 2.0/3.0*g*std::sin(a);
        const double slipping = g*(std::sin(a) - mu*std::cos(a));
        const double expectedDisc = std::tan(a) < 3.0*mu ? rolling : slipping;
        const double expectedBlock = std::tan(a) < mu ? 0.0 : slipping;
        const dda::Disc& d = scene.discs[0];
        std::printf("a = %.0f deg: disc %.6f m/s^2 (expected %.6f, %.2e), rolls: v + omega r = %.2e m/s; "
                    "block %.6f m/s^2 (expected %.6f)\n", deg, aDisc, expectedDisc, aDisc/expectedDisc - 1.0,
                    d.vx + d.omega*0.005, aBlock, expectedBlock);
        // The disc rolls about the middle of its overlap, lever arm r - delta/2 with the static
        // overlap delta = m g cos a/kn (1.9e-6 m): a = g sin a/(1 + I/(m (r - delta/2)^2)) is
        // 1.3e-4 below (2/3) g sin a; the tangential spring's vibration (undamped: the damping
        // is normal only) rides on it. Measured -3.0e-4 and -2.7e-4: 1e-3 as the block's test.
        EXPECT_NEAR(aDisc, expectedDisc, 1e-3*expectedDisc);
        EXPECT_NEAR(aBlock, expectedBlock, 1e-3*std::max(expectedBlock, 1.0));
        // no slip: the contact sticks, and the contact point's speed is the spring's vibration
        // only (measured 2.2e-3 of v at 20 deg and at 35 deg); a slipping disc would move at
        // g (sin a - mu cos a) (-1.26 and 1.61 m/s^2), far from the rolling value
        ASSERT_EQ(scene.contacts.polygonBegin(), 1u);   // one disc contact
        EXPECT_FALSE(scene.contacts.contacts[0].slipping);
        EXPECT_LT(std::abs(d.vx + d.omega*0.005), 5e-3*std::abs(d.vx));
    }
}

TEST(PolygonEnergyConsistent, DampedFallingBlockComesToRest)
{
    // At 2 dt_crit the impacts take about 1.5 steps each: how the block bounces and turns on
    // its corners before it settles depends on the law's details (measured: with the slipping
    // force lagging the normal force by half a step, still 6.9e-5 m/s at 0.3 s; with the
    // Coulomb force of the step, at 0.3 s still rocking at 3.3e-2 m/s, at rest by 0.5 s; the
    // explicit integrator at 0.3 dt_crit is at rest by 0.1 s): hence 0.5 s.
    dda::World scene = droppedBlock(0.3);
    dda::EnergyConsistentIntegrator ec;
    const double dt = 2.0*dda::explicitCriticalStep(scene);
    run(scene, ec, dt, long(0.5/dt));
    const dda::PolygonBody& b = scene.polygons[0];
    const double m = b.mass;
    // at rest lying on its long face: centroid at h/2 less the static overlap of the two
    // corner springs m g/(2 kn); turned by a multiple of pi (long face down)
    const double yRest = 0.003 - 0.5*m*g/1e6;
    const double turns = b.theta/pi;
    std::printf("damped block after 0.5 s: y %.9f m (rest %.9f), theta/pi %.6f, speed %.2e m/s, "
                "omega %.2e 1/s, dissipated friction %.3e J, damping %.3e J\n", b.y, yRest, turns,
                std::hypot(b.vx, b.vy), b.omega, scene.energy.dissipatedFriction,
                scene.energy.dissipatedDamping);
    EXPECT_NEAR(b.y, yRest, 1e-3*0.5*m*g/1e6);   // 1e-3 of the static overlap
    EXPECT_NEAR(turns, std::round(turns), 1e-4);
    // the drop's potential energy m g 0.012 = 1.9e-2 J/m would give 0.49 m/s: all of it is gone
    EXPECT_LT(std::hypot(b.vx, b.vy), 1e-4);
    EXPECT_LT(std::abs(b.omega), 1e-2);
    EXPECT_GT(scene.energy.dissipatedDamping, 0.0);
    EXPECT_GT(scene.energy.dissipatedFriction, 0.0);
    EXPECT_EQ(scene.contacts.size(), 2u);
}

TEST(PolygonEnergyConsistent, EnergyBudgetClosesToTheNewtonTolerance)
{
    // friction without damping, friction with damping; and a hexagon, a square and a disc
    // thrown at each other with friction (three bodies, polygon-polygon and polygon-disc)
    for (double zeta : {0.0, 0.3})
    {
        dda::World scene = droppedBlock(zeta);
        dda::EnergyConsistentIntegrator ec;
        const double dt = 1.0*dda::explicitCriticalStep(scene);
        const BudgetRun r = runBudget(scene, ec, dt, long(0.15/dt));
        const dda::EnergyBudget e = scene.energy;
        std::printf("budget, dropped block zeta %.1f: worst |total - E0| %.2e J, bound %.2e J "
                    "(worst ratio %.2f); dissipated friction %.3e J, damping %.3e J\n", zeta,
                    r.worstError, r.bound, r.worstRatio, e.dissipatedFriction, e.dissipatedDamping);
        EXPECT_LT(r.worstRatio, 1.0);
        EXPECT_GT(e.dissipatedFriction, 1e-3);   // of the 1.9e-2 J/m the drop releases
        if (zeta > 0.0) EXPECT_GT(e.dissipatedDamping, 1e-3);
    }
    {
        dda::SceneSettings s = settings(1e6, 1e6, mu, 0.0, 0.0, 0.0);
        dda::PolygonBody hex = dda::regularPolygon(6, 0.006, -0.012, 0.003, 2650, false);
        hex.vx = 0.5; hex.omega = 20.0;
        dda::PolygonBody sq = dda::rectanglePolygon(0.01, 0.01, 0.0, 0.0, 2650, false);
        dda::Disc disc;
        disc.x = 0.012; disc.y = -0.002; disc.d = 0.008; disc.rho = 2650; disc.vx = -0.4;
        dda::World scene(s, {disc}, {}, {hex, sq});
        dda::EnergyConsistentIntegrator ec;
        const double dt = 2.0*dda::explicitCriticalStep(scene);
        auto momentum = [&]() {
            double px = 0, py = 0, L = 0;
            for (const dda::PolygonBody& p : scene.polygons)
            {
                px += p.mass*p.vx; py += p.mass*p.vy;
                L += p.mass*(p.x*p.vy - p.y*p.vx) + p.inertia*p.omega;
            }
            for (const dda::Disc& d : scene.discs)
            {
                px += d.mass*d.vx; py += d.mass*d.vy;
                L += d.mass*(d.x*d.vy - d.y*d.vx) + d.inertia*d.omega;
            }
            return std::array<double, 3>{px, py, L};
        };
        const std::array<double, 3> m0 = momentum();
        const BudgetRun r = runBudget(scene, ec, dt, long(0.03/dt));
        const std::array<double, 3> m1 = momentum();
        const double p0 = std::hypot(m0[0], m0[1]);
        std::printf("hexagon/square/disc with friction: momentum change %.1e, angular %.1e (relative)\n",
                    std::hypot(m1[0] - m0[0], m1[1] - m0[1])/p0, std::abs(m1[2] - m0[2])/std::abs(m0[2]));
        // friction acts at one point on both bodies, equal and opposite: momentum is kept to
        // round-off; angular momentum to the Newton tolerance as in the frictionless test
        // (PolygonEnergyTest: the pair corrections' fallback direction)
        EXPECT_NEAR(m1[0], m0[0], 1e-12*p0);
        EXPECT_NEAR(m1[1], m0[1], 1e-12*p0);
        EXPECT_NEAR(m1[2], m0[2], 1e-8*std::abs(m0[2]));
        const dda::EnergyBudget e = scene.energy;
        std::printf("budget, hexagon/square/disc with friction: worst |total - E0| %.2e J, bound %.2e J "
                    "(worst ratio %.2f); dissipated friction %.3e J\n", r.worstError, r.bound,
                    r.worstRatio, e.dissipatedFriction);
        EXPECT_LT(r.worstRatio, 1.0);
        EXPECT_GT(e.dissipatedFriction, 0.0);
        EXPECT_GT(std::hypot(scene.polygons[1].vx, scene.polygons[1].vy), 0.05);
    }
}

TEST(PolygonEnergyConsistent, StepsFarAboveTheExplicitCriticalStepStayBounded)
{
    // dt = 20 and 50 dt_crit (the fall of 1 cm takes 8 and 3 steps): the contact's period is not
    // resolved; the budget holds all the same, so the energy never exceeds E0 (+ its bound), the
    // overlap stays a small fraction of the size, and the block ends at rest on its long face.
    // The midpoint rule damps the normal vibration by only 0.95 (20 dt_crit) and 0.98 (50) per
    // step (omega = sqrt(2 kn/m), omega dt = 21 and 52, zeta 0.3), and the rocking on the
    // corners' tangential springs only when they slip: hence 4 s (measured at 50 dt_crit, the
    // end speed 1.0e-4, 1.4e-4, 7.5e-5, 3.2e-5 m/s after 2, 2.5, 3, 4 s).
    for (double ratio : {20.0, 50.0})
    {
        dda::World scene = droppedBlock(0.3);
        dda::EnergyConsistentIntegrator ec;
        const double dt = ratio*dda::explicitCriticalStep(scene);
        const double e0 = scene.energy.total();
        const BudgetRun r = runBudget(scene, ec, dt, long(4.0/dt));
        const dda::PolygonBody& b = scene.polygons[0];
        const dda::EnergyBudget e = scene.energy;
        const double state = e.kinetic + e.gravitational + e.elastic();
        std::printf("dt/dt_crit %.0f (%.2e s): largest kinetic %.2e J (E0 %.2e J), largest overlap %.2e of "
                    "the size, budget error %.2e J (bound %.2e J); end y %.6f m, speed %.2e m/s\n", ratio, dt,
                    r.largestKinetic, e0, r.largestOverlap, r.worstError, r.bound, b.y,
                    std::hypot(b.vx, b.vy));
        EXPECT_LT(r.worstRatio, 1.0);
        EXPECT_LE(state, e0 + r.bound);
        EXPECT_LT(r.largestKinetic, e0);
        EXPECT_LT(r.largestOverlap, 0.05);
        EXPECT_NEAR(b.y, 0.003, 0.01*0.003);
        EXPECT_LT(std::hypot(b.vx, b.vy), 1e-4);   // impact speed 0.49 m/s
    }
}
