#pragma once
// The sliding scenes of docs/accuracy.md ("Sliding"), for the energy-consistent integrator with
// the settings given: SlideAccuracyTest asserts them at the default settings, and the bench
// stiffHeapNewtonBenchAccuracy measures them for each highFrequencyDissipation. No test
// framework here, so that a bench can include it.

#include "dda/ContactPass.hpp"
#include "dda/EnergyConsistentIntegrator.hpp"
#include "dda/World.hpp"

#include <cmath>

namespace ddaTest {

//! The slide-accuracy load: for T (round(T/dt) steps) the first body of the list bodies
//! (&dda::World::discs or ::polygons) is pushed along x by fx and pressed down by
//! fy0 sin(omega t), set at mid-step (a load is held constant over a step); the
//! energy-consistent integrator of the settings is, with a Newton tolerance of 1e-14, far
//! below the discretisation errors compared (1e-10 would leave 1e-8 m).
template<class Bodies>
void slideUnderOscillatingLoad(dda::World& w, Bodies dda::World::*bodies, double fx, double fy0,
                               double omega, double T, double dt, dda::ImplicitSettings is = {})
{
    is.tolerance = 1e-14;
    dda::EnergyConsistentIntegrator ec(is);
    const long n = std::lround(T/dt);
    for (long k = 0; k < n; ++k) {
        (w.*bodies)[0].extFx = fx;
        (w.*bodies)[0].extFy = -fy0*std::sin(omega*(k + 0.5)*dt);
        ec.step(w, dt);
    }
}

namespace slide {

constexpr double pi = 3.14159265358979323846, g = 9.81;

inline dda::Disc grain(double x, double y, double d)
{
    dda::Disc c;
    c.x = x; c.y = y; c.d = d; c.rho = 2650.0;
    return c;
}

inline dda::Wall segment(double x0, double y0, double x1, double y1)
{
    dda::Wall w;
    w.x0 = x0; w.y0 = y0; w.x1 = x1; w.y1 = y1;
    return w;
}

//! A grain of d = 1 cm put on a 20 degree slope at gap 0 (so its normal spring vibrates
//! undamped about the static overlap: the normal force oscillates between 0 and twice the
//! weight's normal part), kn = kt = 1e7, mu 0.05: it slides (mu < tan(a)/3), at
//! g (sin a - mu cos a). Relative error of the distance after T = 0.5 s.
inline double slopeError(dda::ParticleShape shape, double dt, const dda::ImplicitSettings& is = {})
{
    const double a = 20.0*pi/180.0, r = 0.005, mu = 0.05, T = 0.5;
    const double ca = std::cos(a), sa = std::sin(a);
    dda::SceneSettings s;
    s.shape = shape;
    s.gx = 0.0;
    s.gy = -g;
    s.contact = {1e7, 1e7, mu, 0.0};
    dda::World w(s, {grain(r*sa, r*ca, 2.0*r)},
                 {segment(-20.0*ca, 20.0*sa, 5.0*ca, -5.0*sa)});
    dda::evaluateContacts(w);
    dda::EnergyConsistentIntegrator ec(is);
    const double x0 = w.discs[0].x, y0 = w.discs[0].y;
    const long n = std::lround(T/dt);
    for (long k = 0; k < n; ++k) ec.step(w, dt);
    const double dist = std::hypot(w.discs[0].x - x0, w.discs[0].y - y0);
    return dist/(0.5*g*(sa - mu*ca)*T*T) - 1.0;
}

//! A cylinder (d = 1 cm) on a floor, launched sliding at 0.5 m/s, pushed along x by 1.5 m g
//! and pressed down by its weight plus an oscillating load F0 sin(omega t), F0 = m g/2, period
//! 0.05 s, kn = kt = 1e7, mu 0.2: it slides all the time (the contact point's slip speed only
//! grows, 1.5 > 3 mu 1.5). Position after T = 0.2 s.
inline double pushedX(double dt, const dda::ImplicitSettings& is = {})
{
    const double r = 0.005, T = 0.2, omega = 2.0*pi/0.05;
    dda::SceneSettings s;
    s.shape = dda::ParticleShape::cylinder;
    s.gx = 0.0;
    s.gy = -g;
    s.contact = {1e7, 1e7, 0.2, 0.0};
    const dda::World probe(s, {grain(0.0, r, 2.0*r)});
    const double m = probe.discs[0].mass;
    dda::Disc c = grain(0.0, r - m*g/1e7, 2.0*r);
    c.vx = 0.5;
    dda::World w(s, {c}, {segment(-1.0, 0.0, 1.0, 0.0)});
    dda::evaluateContacts(w);
    // already slipping: the spring at the Coulomb limit, against the motion
    dda::Contact& ct = w.contacts.contacts.at(0);
    ct.gT = (ct.fT > 0.0 ? 1.0 : -1.0)*0.2*ct.fN/1e7;
    slideUnderOscillatingLoad(w, &dda::World::discs, 1.5*m*g, 0.5*m*g, omega, T, dt, is);
    return w.discs[0].x;
}

} // namespace slide
} // namespace ddaTest
