#pragma once
// Helpers shared by the polygon tests.

#include "dda/ExplicitIntegrator.hpp"
#include "dda/EnergyConsistentIntegrator.hpp"
#include "dda/ContactPass.hpp"
#include "dda/World.hpp"
#include "dda/polygons/PolygonCollision.hpp"

#include "TestScenes.hpp"

#include <cmath>
#include <utility>

namespace ddaPolyTest {

constexpr double pi = 3.14159265358979323846;
constexpr double g = 9.81;

inline dda::SceneSettings settings(double kn, double kt, double mu, double zeta,
                                   double gx = 0.0, double gy = 0.0)
{
    dda::SceneSettings s;
    s.shape = dda::ParticleShape::cylinder;
    s.gx = gx; s.gy = gy;
    s.contact.kn = kn;
    s.contact.kt = kt;
    s.contact.mu = mu;
    s.contact.normalDamping = zeta;
    return s;
}

inline dda::Wall wall(double x0, double y0, double x1, double y1, const char* name = "")
{
    dda::Wall w;
    w.x0 = x0; w.y0 = y0; w.x1 = x1; w.y1 = y1; w.name = name;
    return w;
}

inline void run(dda::World& scene, dda::Integrator& integrator, double dt, long n)
{
    for (long s = 0; s < n; ++s) integrator.step(scene, dt);
}

// --- a block on a floor under tilted gravity (PolygonFrictionTest, PolygonEnergyConsistentTest)

//! Square block of side 0.01 m (rho 2650, cylinder) on the floor y = 0 under gravity tilted by a
//! [rad]: g (sin a, -cos a), kn = kt = 1e6, the given mu, damping ratio 0.3; placed at the
//! static overlap of its two corner springs, m g cos a/(2 kn).
inline dda::World blockOnSlope(double a, double mu, double side = 0.01)
{
    dda::SceneSettings s = settings(1e6, 1e6, mu, 0.3, g*std::sin(a), -g*std::cos(a));
    dda::PolygonBody block = dda::rectanglePolygon(side, side, 0.0, 0.5*side, 2650, false);
    const double m = 2650*side*side;
    block.y -= 0.5*m*g*std::cos(a)/s.contact.kn;
    return dda::World(s, {}, {wall(-1, 0, 1, 0, "floor")}, {block});
}

struct SlideResult { double acceleration, displacement, speed; };

//! Runs the scene for settle [s] (the start's transient), then 0.05 s measuring the
//! least-squares slope of vx(t) of polygon 0 (its acceleration), its displacement and its final
//! speed.
inline SlideResult measureSlide(dda::World& scene, dda::Integrator& integrator, double dt,
                                double settle = 0.01)
{
    run(scene, integrator, dt, long(settle/dt));
    const double x0 = scene.polygons[0].x;
    const double a = ddaTest::leastSquaresSlope(long(0.05/dt), [&] {
        integrator.step(scene, dt);
        return std::pair<double, double>{scene.time, scene.polygons[0].vx};
    });
    return {a, scene.polygons[0].x - x0, scene.polygons[0].vx};
}

} // namespace ddaPolyTest
