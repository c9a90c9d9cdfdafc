#pragma once
// Small helpers shared by the tests.

#include "dda/ExplicitIntegrator.hpp"
#include "dda/World.hpp"

#include <cmath>

namespace ddaTest {

inline dda::SceneSettings frictionless(double kn, double gy = 0.0)
{
    dda::SceneSettings s;
    s.gx = 0.0;
    s.gy = gy;
    s.contact.kn = kn;
    s.contact.kt = 0.0;
    s.contact.mu = 0.0;
    s.contact.normalDamping = 0.0;
    return s;
}

inline dda::Disc disc(double x, double y, double d, double rho, double vx = 0, double vy = 0)
{
    dda::Disc c;
    c.x = x; c.y = y; c.d = d; c.rho = rho; c.vx = vx; c.vy = vy;
    return c;
}

inline dda::Wall wall(double x0, double y0, double x1, double y1)
{
    dda::Wall w;
    w.x0 = x0; w.y0 = y0; w.x1 = x1; w.y1 = y1;
    return w;
}

//! Runs n explicit steps of dt.
inline void run(dda::World& world, dda::Integrator& integrator, double dt, long n)
{
    for (long s = 0; s < n; ++s) integrator.step(world, dt);
}

constexpr double pi = 3.14159265358979323846;

} // namespace ddaTest
