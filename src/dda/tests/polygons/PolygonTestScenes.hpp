#pragma once
// Helpers shared by the polygon tests.

#include "dda/polygons/PolygonIntegrator.hpp"
#include "dda/polygons/PolygonScene.hpp"

#include <cmath>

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

inline void run(dda::PolygonScene& scene, dda::PolygonIntegrator& integrator, double dt, long n)
{
    for (long s = 0; s < n; ++s) integrator.step(scene, dt);
}

} // namespace ddaPolyTest
