// Frictionless polygon impacts with the explicit scheme conserve energy to second order in the
// step, with no drift. The bound, measured on the cases below:
//     max over the run of |E(t) - E_0| / E_0  <=  (dt / dt_crit)^2   (measured: 0.1 to 0.55)
// with dt_crit = explicitCriticalStep (the pair's stable step). energyConsistent
// (frictionless) conserves it to the Newton tolerance at any step.
#include "PolygonTestScenes.hpp"
#include "dda/EnergyConsistentIntegrator.hpp"

#include <gtest/gtest.h>

#include <cstdio>

using namespace ddaPolyTest;

namespace {

constexpr double side = 0.01;

struct RunResult { double worstEnergyError = 0.0, finalEnergyError = 0.0; };

RunResult runScene(dda::World& scene, double ratio, double duration)
{
    dda::ExplicitIntegrator verlet(dda::ExplicitSettings{1.0});
    const double dt = ratio*verlet.stableStep(scene);
    const double e0 = scene.energy.total();
    RunResult r;
    for (long n = 0; n < long(duration/dt); ++n)
    {
        verlet.step(scene, dt);
        r.worstEnergyError = std::max(r.worstEnergyError, std::abs(scene.energy.total() - e0)/e0);
    }
    r.finalEnergyError = std::abs(scene.energy.total() - e0)/e0;
    return r;
}

struct Momentum { double px = 0, py = 0, L = 0; };

Momentum momentum(const dda::World& s)
{
    Momentum m;
    for (const dda::PolygonBody& p : s.polygons)
    {
        if (p.fixed) continue;
        m.px += p.mass*p.vx; m.py += p.mass*p.vy;
        m.L += p.mass*(p.x*p.vy - p.y*p.vx) + p.inertia*p.omega;
    }
    for (const dda::Disc& d : s.discs)
    {
        if (d.fixed) continue;
        m.px += d.mass*d.vx; m.py += d.mass*d.vy;
        m.L += d.mass*(d.x*d.vy - d.y*d.vx) + d.inertia*d.omega;
    }
    return m;
}

//! Frictionless, no gravity: a spinning hexagon hits a square off-centre, and a disc hits the
//! square's other side
dda::World hexagonSquareDisc()
{
    const dda::SceneSettings s = settings(1e6, 0.0, 0.0, 0.0, 0.0, 0.0);
    dda::PolygonBody hex = dda::regularPolygon(6, 0.6*side, -1.2*side, 0.3*side, 2650, false);
    hex.vx = 0.5; hex.omega = 20.0;
    const dda::PolygonBody sq = dda::rectanglePolygon(side, side, 0.0, 0.0, 2650, false);
    dda::Disc disc;
    disc.x = 1.2*side; disc.y = -0.2*side; disc.d = 0.8*side; disc.rho = 2650; disc.vx = -0.4;
    return dda::World(s, {disc}, {}, {hex, sq});
}

} // namespace

TEST(PolygonEnergy, FrictionlessBlockBouncingOnAFloorConservesEnergyToSecondOrder)
{
    for (double tilt : {0.0, 5.0, 30.0})
        for (double ratio : {0.2, 0.1, 0.05})
        {
            dda::SceneSettings s = settings(1e6, 0.0, 0.0, 0.0, 0.0, -g);
            dda::PolygonBody block = dda::rectanglePolygon(side, 0.6*side, 0.0, side, 2650, false);
            block.theta = tilt*pi/180.0;
            dda::World scene(s, {}, {wall(-1, 0, 1, 0, "floor")}, {block});
            const RunResult r = runScene(scene, ratio, 0.1);   // several bounces
            std::printf("block tilt %4.1f deg, dt/dt_crit %.2f: worst |dE|/E0 %.2e (bound %.2e)\n",
                        tilt, ratio, r.worstEnergyError, ratio*ratio);
            EXPECT_LT(r.worstEnergyError, ratio*ratio) << "tilt " << tilt << " ratio " << ratio;
        }
}

TEST(PolygonEnergy, FrictionlessPolygonImpactsConserveEnergyAndMomentum)
{
    for (double ratio : {0.2, 0.05})
    {
        // a spinning hexagon hits a square off-centre, and a disc hits the square's other side
        dda::World scene = hexagonSquareDisc();
        const Momentum m0 = momentum(scene);
        const RunResult r = runScene(scene, ratio, 0.03);
        const Momentum m1 = momentum(scene);
        const double p0 = std::hypot(m0.px, m0.py) + 1e-30;
        std::printf("hexagon/square/disc, dt/dt_crit %.2f: worst |dE|/E0 %.2e, after %.2e (bound %.2e), "
                    "momentum change %.1e, angular %.1e\n", ratio, r.worstEnergyError,
                    r.finalEnergyError, ratio*ratio, std::hypot(m1.px - m0.px, m1.py - m0.py)/p0,
                    std::abs(m1.L - m0.L)/std::abs(m0.L));
        EXPECT_LT(r.worstEnergyError, ratio*ratio);
        EXPECT_NEAR(m1.px, m0.px, 1e-12*p0);
        EXPECT_NEAR(m1.py, m0.py, 1e-12*p0);
        EXPECT_NEAR(m1.L, m0.L, 1e-10*std::abs(m0.L));
        // the impacts happened: the square moves
        EXPECT_GT(std::hypot(scene.polygons[1].vx, scene.polygons[1].vy), 0.05);
    }
}

TEST(PolygonEnergy, FrictionBudgetClosesToSecondOrder)
{
    // a block dropped turned by 20 deg, friction without damping: what the state loses is in
    // dissipatedFriction (the explicit scheme's work-consistent estimate, ContactPass.hpp)
    for (double ratio : {0.1, 0.05})
    {
        dda::SceneSettings s = settings(1e6, 1e6, 0.5, 0.0, 0.0, -g);
        dda::PolygonBody block = dda::rectanglePolygon(side, 0.6*side, 0.0, 2.0*side, 2650, false);
        block.theta = 20.0*pi/180.0;
        dda::World scene(s, {}, {wall(-1, 0, 1, 0, "floor")}, {block});
        const RunResult r = runScene(scene, ratio, 0.3);
        std::printf("friction budget, dt/dt_crit %.2f: |total - E0|/E0 %.2e, friction %.3e J\n",
                    ratio, r.finalEnergyError, scene.energy.dissipatedFriction);
        EXPECT_GT(scene.energy.dissipatedFriction, 0.5*scene.energy.total());
        EXPECT_LT(r.finalEnergyError, ratio*ratio);
    }
}

TEST(PolygonEnergy, EnergyConsistentConservesEnergyToNewtonToleranceInFrictionlessImpacts)
{
    // the same impacts as above, at steps up to twice the explicit scheme's critical step
    for (double ratio : {0.5, 2.0})
    {
        {
            dda::SceneSettings s = settings(1e6, 0.0, 0.0, 0.0, 0.0, -g);
            dda::PolygonBody block = dda::rectanglePolygon(side, 0.6*side, 0.0, side, 2650, false);
            block.theta = 30.0*pi/180.0;
            dda::World scene(s, {}, {wall(-1, 0, 1, 0, "floor")}, {block});
            dda::EnergyConsistentIntegrator implicit;
            const double dt = ratio*explicitCriticalStep(scene);
            const double e0 = scene.energy.total();
            double worst = 0.0;
            long contactSteps = 0;
            for (long n = 0; n < long(0.06/dt); ++n)
            {
                implicit.step(scene, dt);
                worst = std::max(worst, std::abs(scene.energy.total() - e0)/e0);
                contactSteps += scene.contacts.empty() ? 0 : 1;
            }
            std::printf("energyConsistent block, dt/dt_crit %.1f: worst |dE|/E0 %.2e (%ld steps in contact)\n",
                        ratio, worst, contactSteps);
            EXPECT_GT(contactSteps, 0);
            EXPECT_LT(worst, 1e-8);
        }
        {
            dda::World scene = hexagonSquareDisc();
            dda::EnergyConsistentIntegrator implicit;
            const double dt = ratio*explicitCriticalStep(scene);
            const Momentum m0 = momentum(scene);
            const double e0 = scene.energy.total();
            double worst = 0.0;
            for (long n = 0; n < long(0.03/dt); ++n)
            {
                implicit.step(scene, dt);
                worst = std::max(worst, std::abs(scene.energy.total() - e0)/e0);
            }
            const Momentum m1 = momentum(scene);
            const double p0 = std::hypot(m0.px, m0.py);
            std::printf("energyConsistent hexagon/square/disc, dt/dt_crit %.1f: worst |dE|/E0 %.2e, "
                        "momentum change %.1e, angular %.1e\n", ratio, worst,
                        std::hypot(m1.px - m0.px, m1.py - m0.py)/p0, std::abs(m1.L - m0.L)/std::abs(m0.L));
            EXPECT_LT(worst, 1e-8);
            EXPECT_GT(std::hypot(scene.polygons[1].vx, scene.polygons[1].vy), 0.05);
            // the pairwise central correction keeps momentum (to round-off and Newton tolerance)
            EXPECT_NEAR(m1.px, m0.px, 1e-12*p0);
            EXPECT_NEAR(m1.py, m0.py, 1e-12*p0);
            EXPECT_NEAR(m1.L, m0.L, 1e-8*std::abs(m0.L));
        }
    }
}

namespace {

// A damped bounce (zeta 0.2, no gravity), at dt = t_c/stepsPerContact for 4 t_c; the start
// gap (1.23e-5 m) is not a multiple of the step's travel, so the contacts close and open
// inside a step. Returns |budget total - E_0|/E_0 at the end.
double bounceBudgetError(dda::World scene, double contactTime, double stepsPerContact)
{
    dda::ExplicitIntegrator verlet(dda::ExplicitSettings{1.0});
    const double dt = contactTime/stepsPerContact;
    const double e0 = scene.energy.total();
    run(scene, verlet, dt, long(4.0*stepsPerContact));
    EXPECT_TRUE(scene.contacts.empty());
    EXPECT_GT(scene.energy.dissipatedDamping, 0.3*e0);
    return std::abs(scene.energy.total() - e0)/e0;
}

// 8x smaller dt: >= 20x smaller error (64x for exactly second order; the phase of opening and
// closing within a step scatters it), first order would give 8x
void expectSecondOrder(const char* what, double coarse, double fine)
{
    std::printf("    %s: budget error %.2e at t_c/200, %.2e at t_c/1600\n", what, coarse, fine);
    EXPECT_LT(coarse, 1e-4) << what;
    EXPECT_LT(fine, 2e-6) << what;
    EXPECT_GT(coarse/fine, 20.0) << what;
}

// A disc (d 0.01 m) falling at 1 m/s onto a wall (onDisc false) or a fixed disc, in a polygon
// scene: its contacts go through ContactPass.cpp, not the disc integrator's own pass.
double discBounceBudgetError(bool onDisc, double stepsPerContact)
{
    auto disc = [](double y, double vy, bool fixed) {
        dda::Disc d;
        d.y = y; d.d = 0.01; d.rho = 2650; d.vy = vy; d.fixed = fixed;
        return d;
    };
    dda::SceneSettings s = settings(1e5, 0.0, 0.0, 0.2);
    s.shape = dda::ParticleShape::sphere;
    dda::World scene = onDisc
        ? dda::World(s, {disc(0, 0, true), disc(0.0100123, -1, false)}, {}, {})
        : dda::World(s, {disc(0.0050123, -1, false)}, {wall(-1, 0, 1, 0)}, {});
    const double m = scene.discs.back().mass;
    return bounceBudgetError(scene, pi*std::sqrt(m/s.contact.kn), stepsPerContact);
}

// A square (side 0.01 m) falling flat onto a floor at 1 m/s: both corner points close and
// open inside a step; t_c = pi sqrt(m/(2 kn)) (two corner springs).
double squareBounceBudgetError(double stepsPerContact)
{
    dda::SceneSettings s = settings(1e5, 0.0, 0.0, 0.2);
    dda::PolygonBody block = dda::rectanglePolygon(side, side, 0.0, 0.5*side + 1.23e-5, 2650, false);
    block.vy = -1.0;
    dda::World scene(s, {}, {wall(-1, 0, 1, 0, "floor")}, {block});
    const double m = scene.polygons[0].mass;
    return bounceBudgetError(scene, pi*std::sqrt(m/(2.0*s.contact.kn)), stepsPerContact);
}

} // namespace

TEST(PolygonSceneDiscContacts, DampingBudgetIsSecondOrderInDeltaT)
{
    // ContactPass.cpp counts the damping work of the part-steps in which a contact closes or
    // opens, as the disc integrator does: the budget closes to O(dt^2), not O(dt). Measured
    // 3.9e-5 at t_c/200 and 4.5e-7 at t_c/1600 (both cases); without the part-steps 5.9e-3
    // and 3.6e-4
    for (bool onDisc : {false, true})
        expectSecondOrder(onDisc ? "disc" : "wall", discBounceBudgetError(onDisc, 200.0),
                          discBounceBudgetError(onDisc, 1600.0));
}

TEST(PolygonContacts, DampingBudgetIsSecondOrderInDeltaT)
{
    // World.cpp counts the damping work of the part-steps in which a contact point
    // closes or opens: the budget closes to O(dt^2). Measured 4.7e-5 at t_c/200 and 8.8e-7
    // at t_c/1600; without the part-steps 7.5e-3 and 6.7e-4
    expectSecondOrder("square", squareBounceBudgetError(200.0), squareBounceBudgetError(1600.0));
}
