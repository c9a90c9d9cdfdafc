// Benchmark: a resting hexagonal pile of about 1,000 / 5,000 / 20,000
// discs on a fixed base row. Prints disc-steps per second, cost per step against N and the
// peak resident memory.
//
//   restingPileBench [explicit|energyConsistent] [steps] [dtScale] [N ...]
//
// dt = dtScale x the explicit integrator's stable step (default 0.5; the implicit scheme may
// take dtScale > 1). A step that throws (unstable, Newton not converged) is reported and the
// size skipped.
// The integrator is chosen by name through dda::makeIntegrator (IntegratorFactory.hpp).

#include "dda/ExplicitIntegrator.hpp"
#include "dda/HexPile.hpp"
#include "dda/IntegratorFactory.hpp"
#include "dda/World.hpp"

#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

namespace {

double peakRssMiB()
{
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return u.ru_maxrss/1024.0;   // Linux: kilobytes
}

} // namespace

int main(int argc, char** argv)
{
    const std::string integratorName = argc > 1 ? argv[1] : "explicit";
    const long steps = argc > 2 ? std::atol(argv[2]) : 2000;
    const double dtScale = argc > 3 ? std::atof(argv[3]) : 0.5;
    std::vector<int> sizes;
    for (int a = 4; a < argc; ++a) sizes.push_back(std::atoi(argv[a]));
    if (sizes.empty()) sizes = {1000, 5000, 20000};

    try { dda::makeIntegrator(integratorName); }
    catch (const std::exception& e) { std::fprintf(stderr, "%s\n", e.what()); return 1; }

    const double d = 0.01;
    dda::SceneSettings s;
    s.shape = dda::ParticleShape::sphere;
    s.gy = -9.81;
    s.contact = {1e6, 1e6, 0.5, 0.3};

    std::printf("# resting hexagonal pile, d = %g m, kn = kt = %g N/m, mu = %g, zeta = %g, integrator %s\n",
                d, s.contact.kn, s.contact.mu, s.contact.normalDamping, integratorName.c_str());
    std::printf("# %8s %8s %10s %12s %14s %14s %10s %12s\n", "N", "steps", "dt[s]", "contacts",
                "s/step", "us/(disc step)", "disc-steps/s", "peakRSS[MiB]");
    for (int target : sizes)
    {
        const int nBase = dda::hexPileBaseFor(target);
        dda::World world(s, dda::makeHexPile(nBase, nBase, d, 2650));
        std::unique_ptr<dda::Integrator> integrator = dda::makeIntegrator(integratorName);
        dda::ExplicitIntegrator reference;
        const double dt = dtScale*reference.stableStep(world);

        double secs = 0.0;
        try
        {
            // warm-up: contacts form, buffers reach their size
            for (int k = 0; k < 50; ++k) integrator->step(world, dt);
            const auto t0 = std::chrono::steady_clock::now();
            for (long k = 0; k < steps; ++k) integrator->step(world, dt);
            secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        }
        catch (const std::exception& e)
        {
            std::printf("  %8zu failed: %s\n", world.discs.size(), e.what());
            continue;
        }
                const double n = double(world.discs.size());
        std::printf("  %8zu %8ld %10.3e %12zu %14.4e %14.4f %10.3e %12.1f\n", world.discs.size(), steps,
                    dt, world.contacts.size(), secs/steps, 1e6*secs/(steps*n), steps*n/secs, peakRssMiB());
        std::fflush(stdout);
    }
    return 0;
}
