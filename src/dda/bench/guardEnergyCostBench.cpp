// Benchmark: what the blow-up guard (StabilityGuard) and the energy row (EnergyLog) cost
// against an explicit step, on peerComparison.sh's resting heap, at the cadences ddaSolver
// can use (guard checkInterval, energyInterval).
//
//   guardEnergyCostBench [nBase=100] [steps=400] [reps=5]
//
// Times, CPU per call, best of reps (each rep: steps calls of each, on the same World):
//   step      ExplicitIntegrator::step
//   scan      StabilityGuard::observe with its complete scan and the copy of the last good
//             state (checkInterval 1, keepLastGood)
//   cheap     StabilityGuard::observe between scans (budget, overlap, growth)
//   row       EnergyLog::write of one row (to /dev/null: the formatting, which is the cost)
// and the share of a step each costs at checkInterval k and energyInterval m:
//   guard(k) = (cheap + (scan - cheap)/k)/step,   row(m) = row/(m step)
// A benchmark, not a test.

#include "BenchCommon.hpp"
#include "dda/ContactPass.hpp"
#include "dda/EnergyLog.hpp"
#include "dda/ExplicitIntegrator.hpp"
#include "dda/HexPile.hpp"
#include "dda/Integrator.hpp"
#include "dda/StabilityGuard.hpp"
#include "dda/World.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <map>
#include <string>

namespace {

using ddabench::processCpuSeconds;

template<class F>
double perCall(long n, F&& f)
{
    const double c0 = processCpuSeconds();
    for (long i = 0; i < n; ++i) f();
    return (processCpuSeconds() - c0)/double(n);
}

} // namespace

int main(int argc, char** argv)
{
    std::map<std::string, double> a{{"nBase", 100}, {"steps", 400}, {"reps", 5}};
    for (int i = 1; i < argc; ++i)
    {
        const char* eq = std::strchr(argv[i], '=');
        if (!eq || !a.count(std::string(argv[i], std::size_t(eq - argv[i]))))
        {
            std::fprintf(stderr, "guardEnergyCostBench: expected nBase=, steps= or reps=, got '%s'\n", argv[i]);
            return 2;
        }
        a[std::string(argv[i], std::size_t(eq - argv[i]))] = std::atof(eq + 1);
    }
    const int nBase = int(a["nBase"]);
    const long steps = long(a["steps"]);
    const int reps = int(a["reps"]);

    // peerComparison.sh's scene and step
    const double d = 0.01, rho = 2650.0;
    dda::SceneSettings s;
    s.shape = dda::ParticleShape::sphere;
    s.gy = -9.81;
    s.contact = {1e6, 1e6, 0.5, 0.3};
    dda::World world(s, dda::makeHexPile(nBase, nBase, d, rho));
    dda::evaluateContacts(world);
    dda::ExplicitIntegrator verlet;
    const double dt = 4.1373963532535205e-06;
    verlet.step(world, dt);   // pair list, buffers

    dda::GuardSettings every;
    every.checkInterval = 1;
    dda::GuardSettings rarely;
    rarely.checkInterval = 1000000;
    dda::StabilityGuard scanGuard(every), cheapGuard(rarely);
    scanGuard.reset(world);
    cheapGuard.reset(world);
    dda::EnergyLog log("/dev/null");
    const dda::StepReport report;

    double step = 1e30, scan = 1e30, cheap = 1e30, row = 1e30;
    bool ok = true;
    for (int r = 0; r < reps; ++r)
    {
        step = std::min(step, perCall(steps, [&] { verlet.step(world, dt); }));
        scan = std::min(scan, perCall(steps, [&] { ok &= scanGuard.observe(world).ok(); }));
        cheap = std::min(cheap, perCall(steps, [&] { ok &= cheapGuard.observe(world).ok(); }));
        row = std::min(row, perCall(steps, [&] { log.write(world, report); }));
    }
    if (!ok)
    {
        std::fprintf(stderr, "guardEnergyCostBench: the guard tripped on the resting heap\n");
        return 1;
    }
    const double n = double(world.discs.size());
    std::printf("discs %.0f contacts %zu steps %ld reps %d (CPU per call, best of reps)\n",
                n, world.contacts.size(), steps, reps);
    std::printf("step %.4g us (%.4g us per disc), guard scan+copy %.4g us, guard cheap %.4g us, "
                "energy row %.4g us\n", 1e6*step, 1e6*step/n, 1e6*scan, 1e6*cheap, 1e6*row);
    for (const int k : {1, 10, 100})
        std::printf("guard share of a step, checkInterval %3d: %.3f %%\n", k,
                    100.0*(cheap + (scan - cheap)/k)/step);
    for (const int m : {1, 10, 100})
        std::printf("energy row share of a step, energyInterval %3d: %.3f %%\n", m,
                    100.0*row/(m*step));
    return 0;
}
