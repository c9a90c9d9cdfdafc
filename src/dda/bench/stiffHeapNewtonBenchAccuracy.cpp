// Benchmark: what the energy-consistent integrator's high-frequency dissipation
// (ImplicitSettings::highFrequencyDissipation = chi) costs in accuracy, on the scenes of
// docs/accuracy.md ("Sliding") and a resolved impact. One line per scene and chi.
//
//   stiffHeapNewtonBenchAccuracy [chi ...]        (default: 0 0.05 0.1 0.2 0.5)
//
//   slope      a cylinder / sphere of d = 1 cm put at gap 0 on a 20 degree slope, mu 0.05,
//              kn = kt = 1e7, dt = 1e-4 s (omega dt = 0.69 / 0.60), 0.5 s: relative error of
//              the distance slid against g (sin a - mu cos a) T^2/2 (SlideAccuracyTest)
//   pushed     a cylinder sliding on a floor under an oscillating normal load (SlideAccuracyTest,
//              second order at chi = 0): x(0.2 s) at dt = 2e-4 and 1e-4 against dt/16, and the
//              ratio of the two errors (4: second order, 2: first)
//   impact     two equal frictionless unit discs, +-1 m/s, kn = 1e6 (the physics.md regression
//              set-up) at dt = dtCrit/10, dtCrit and 10 dtCrit: restitution (exact: 1)

#include "dda/ContactPass.hpp"
#include "dda/EnergyConsistentIntegrator.hpp"
#include "dda/ExplicitIntegrator.hpp"
#include "dda/World.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace {

constexpr double pi = 3.14159265358979323846, g = 9.81;

dda::Disc grain(double x, double y, double d, double rho = 2650.0)
{
    dda::Disc c;
    c.x = x; c.y = y; c.d = d; c.rho = rho;
    return c;
}

dda::Wall segment(double x0, double y0, double x1, double y1)
{
    dda::Wall w;
    w.x0 = x0; w.y0 = y0; w.x1 = x1; w.y1 = y1;
    return w;
}

dda::ImplicitSettings settings(double chi, double tolerance = 1e-10)
{
    dda::ImplicitSettings is;
    is.tolerance = tolerance;
    is.highFrequencyDissipation = chi;
    return is;
}

double slopeError(dda::ParticleShape shape, double chi)
{
    const double a = 20.0*pi/180.0, r = 0.005, mu = 0.05, T = 0.5, dt = 1e-4;
    const double ca = std::cos(a), sa = std::sin(a);
    dda::SceneSettings s;
    s.shape = shape;
    s.gx = 0.0;
    s.gy = -g;
    s.contact = {1e7, 1e7, mu, 0.0};
    dda::World w(s, {grain(r*sa, r*ca, 2.0*r)}, {segment(-20.0*ca, 20.0*sa, 5.0*ca, -5.0*sa)});
    dda::evaluateContacts(w);
    dda::EnergyConsistentIntegrator ec(settings(chi));
    const double x0 = w.discs[0].x, y0 = w.discs[0].y;
    const long n = std::lround(T/dt);
    for (long k = 0; k < n; ++k) ec.step(w, dt);
    const double dist = std::hypot(w.discs[0].x - x0, w.discs[0].y - y0);
    return dist/(0.5*g*(sa - mu*ca)*T*T) - 1.0;
}

double pushedX(double dt, double chi)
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
    dda::Contact& ct = w.contacts.contacts.at(0);
    ct.gT = (ct.fT > 0.0 ? 1.0 : -1.0)*0.2*ct.fN/1e7;
    dda::EnergyConsistentIntegrator ec(settings(chi, 1e-14));
    const long n = std::lround(T/dt);
    for (long k = 0; k < n; ++k) {
        w.discs[0].extFx = 1.5*m*g;
        w.discs[0].extFy = -0.5*m*g*std::sin(omega*(k + 0.5)*dt);
        ec.step(w, dt);
    }
    return w.discs[0].x;
}

double restitution(double stepsPerCrit, double chi)
{
    dda::SceneSettings s;
    s.shape = dda::ParticleShape::cylinder;
    s.gx = 0.0;
    s.gy = 0.0;
    s.contact = {1e6, 0.0, 0.0, 0.0};
    const double rho = 4.0/pi;   // m = 1
    dda::World w(s, {grain(-0.51, 0.0, 1.0, rho), grain(0.51, 0.0, 1.0, rho)});
    w.discs[0].vx = 1.0;
    w.discs[1].vx = -1.0;
    dda::evaluateContacts(w);
    // the critical step of the pair in contact (before it touches nothing limits it)
    dda::World touching(s, {grain(-0.4999, 0.0, 1.0, rho), grain(0.4999, 0.0, 1.0, rho)});
    dda::evaluateContacts(touching);
    const double dt = dda::explicitCriticalStep(touching)/stepsPerCrit;
    dda::EnergyConsistentIntegrator ec(settings(chi));
    bool touched = false;
    for (long n = 0; n < 10000000; ++n) {
        ec.step(w, dt);
        const double gap = w.discs[1].x - w.discs[0].x - 1.0;
        touched = touched || gap < 0.0;
        if (touched && gap > 0.0) break;
    }
    return (w.discs[1].vx - w.discs[0].vx)/2.0;
}

} // namespace

int main(int argc, char** argv)
{
    std::vector<double> chis;
    for (int i = 1; i < argc; ++i) chis.push_back(std::atof(argv[i]));
    if (chis.empty()) chis = {0.0, 0.05, 0.1, 0.2, 0.5};
    for (double chi : chis) {
        const double ec = slopeError(dda::ParticleShape::cylinder, chi);
        const double es = slopeError(dda::ParticleShape::sphere, chi);
        const double ref = pushedX(2e-4/16.0, chi);
        const double e1 = std::abs(pushedX(2e-4, chi) - ref);
        const double e2 = std::abs(pushedX(1e-4, chi) - ref);
        std::printf("chi=%g slopeCylinder=%.3e slopeSphere=%.3e pushedError2e-4=%.3e "
                    "pushedError1e-4=%.3e pushedRatio=%.3f restitution(dtCrit/10)=%.6f "
                    "restitution(dtCrit)=%.6f restitution(10dtCrit)=%.6f\n",
                    chi, ec, es, e1, e2, e1/e2, restitution(10.0, chi), restitution(1.0, chi),
                    restitution(0.1, chi));
        std::fflush(stdout);
    }
    return 0;
}
