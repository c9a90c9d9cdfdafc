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

#include "SlideScenes.hpp"   // src/dda/tests: the scenes of SlideAccuracyTest

#include "dda/ContactPass.hpp"
#include "dda/EnergyConsistentIntegrator.hpp"
#include "dda/ExplicitIntegrator.hpp"
#include "dda/World.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace {

using ddaTest::slide::pi;

dda::Disc grain(double x, double y, double d, double rho = 2650.0)
{
    dda::Disc c;
    c.x = x; c.y = y; c.d = d; c.rho = rho;
    return c;
}

dda::ImplicitSettings settings(double chi)
{
    dda::ImplicitSettings is;
    is.highFrequencyDissipation = chi;
    return is;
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
        using ddaTest::slide::pushedX;
        using ddaTest::slide::slopeError;
        const double ec = slopeError(dda::ParticleShape::cylinder, 1e-4, settings(chi));
        const double es = slopeError(dda::ParticleShape::sphere, 1e-4, settings(chi));
        const double ref = pushedX(2e-4/16.0, settings(chi));
        const double e1 = std::abs(pushedX(2e-4, settings(chi)) - ref);
        const double e2 = std::abs(pushedX(1e-4, settings(chi)) - ref);
        std::printf("chi=%g slopeCylinder=%.3e slopeSphere=%.3e pushedError2e-4=%.3e "
                    "pushedError1e-4=%.3e pushedRatio=%.3f restitution(dtCrit/10)=%.6f "
                    "restitution(dtCrit)=%.6f restitution(10dtCrit)=%.6f\n",
                    chi, ec, es, e1, e2, e1/e2, restitution(10.0, chi), restitution(1.0, chi),
                    restitution(0.1, chi));
        std::fflush(stdout);
    }
    return 0;
}
