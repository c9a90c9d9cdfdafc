// Benchmark: the library's half of the
// scene that tests/benchmarks/peerComparison.sh also builds for LAMMPS and LIGGGHTS.
//
//   peerComparisonBench key=value ...
//     integrator=explicit|energyConsistent   (explicit)
//     nBase=44       base row of the triangular pile (dda::makeHexPile, base row fixed)
//     steps=5000     timed steps
//     dt=4e-6        time step [s]
//     d=0.01 rho=2650 kn=1e6 kt=1e6 mu=0.5 zeta=0.3   (sphere shape, gravity -9.81 m/s^2)
//     out=FILE       final state, one line per disc: id x y vx vy omega (written after timing)
//     perturb=0 seed=1   free grains' start positions moved by uniform random amounts in
//                    [-perturb, perturb] d in x and y (peer/pile.py's generator, so LAMMPS and
//                    LIGGGHTS can be given the same start): an ensemble of round-off-sized
//                    perturbations measures how chaotic the final state is
//
// Prints, in LAMMPS's words so that one parser reads all three codes,
//     Loop time of X on 1 procs for N steps with M atoms
// where X is the wall-clock time of the step loop only: the World's set-up and the first
// contact evaluation (LAMMPS: "Setting up Verlet run") are outside the clock, like the output.
// Peak memory is left to /usr/bin/time -v (the script wraps every code the same way).

#include "BenchCommon.hpp"
#include "dda/ContactPass.hpp"
#include "dda/ExplicitIntegrator.hpp"
#include "dda/HexPile.hpp"
#include "dda/World.hpp"

#if __has_include("dda/EnergyConsistentIntegrator.hpp")
#include "dda/EnergyConsistentIntegrator.hpp"
#define DDA_HAVE_ENERGY_CONSISTENT 1
#endif

#include <chrono>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <cstdint>
#include <vector>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>

namespace {

using ddabench::processCpuSeconds;
using ddabench::num;
using ddabench::parseArgs;

} // namespace

int main(int argc, char** argv)
{
    const auto args = parseArgs(argc, argv, "peerComparisonBench");
    const std::string integratorName = args.count("integrator") ? args.at("integrator") : "explicit";
    const int nBase = int(num(args, "nBase", 44));
    const long steps = long(num(args, "steps", 5000));
    const double dt = num(args, "dt", 4e-6);
    const double d = num(args, "d", 0.01);
    const double rho = num(args, "rho", 2650);
    const std::string out = args.count("out") ? args.at("out") : "";

    dda::SceneSettings s;
    s.shape = dda::ParticleShape::sphere;
    s.gx = 0.0;
    s.gy = -9.81;
    s.contact = {num(args, "kn", 1e6), num(args, "kt", 1e6), num(args, "mu", 0.5),
                 num(args, "zeta", 0.3)};

    std::vector<dda::Disc> discs = dda::makeHexPile(nBase, nBase, d, rho);
    if (const double eps = num(args, "perturb", 0.0); eps > 0.0)
    {
        // the generator of peer/pile.py: 64-bit LCG (Knuth's MMIX constants), top 53 bits
        std::uint64_t state = std::uint64_t(num(args, "seed", 1));
        auto uniform = [&state]()   // in [-1, 1)
        {
            state = state*6364136223846793005ull + 1442695040888963407ull;
            return 2.0*double(state >> 11)*0x1.0p-53 - 1.0;
        };
        for (dda::Disc& q : discs)
        {
            if (q.fixed) continue;
            const double ux = uniform(), uy = uniform();
            q.x += eps*d*ux;
            q.y += eps*d*uy;
        }
    }
    dda::World world(s, std::move(discs));
    std::unique_ptr<dda::Integrator> integrator;
    const dda::ExplicitIntegrator* explicitOne = nullptr;   // for its pair-list count
    if (integratorName == "explicit")
    {
        auto e = std::make_unique<dda::ExplicitIntegrator>();
        explicitOne = e.get();
        integrator = std::move(e);
    }
#ifdef DDA_HAVE_ENERGY_CONSISTENT
    else if (integratorName == "energyConsistent")
        integrator = std::make_unique<dda::EnergyConsistentIntegrator>(dda::ImplicitSettings{});
#endif
    else
    {
        std::fprintf(stderr, "peerComparisonBench: unknown integrator '%s'\n", integratorName.c_str());
        return 2;
    }

    // set-up, outside the clock: contacts at t = 0 (the pile touches with gap 0)
    dda::evaluateContacts(world);
    const double e0 = world.energy.total();

    long done = 0, newton = 0;
    const double c0 = processCpuSeconds();
    const auto t0 = std::chrono::steady_clock::now();
    try
    {
        for (; done < steps; ++done) newton += integrator->step(world, dt).newtonIterations;
    }
    catch (const std::exception& e)
    {
        std::printf("ERROR after %ld steps: %s\n", done, e.what());
    }
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double cpuSecs = processCpuSeconds() - c0;

    std::printf("Loop time of %.6g on 1 procs for %ld steps with %zu atoms\n", secs, done,
                world.discs.size());
    std::printf("Loop CPU time %.6g s\n", cpuSecs);
    std::printf("integrator %s dt %.6e kn %.6e kt %.6e mu %g zeta %g contacts %zu\n",
                integratorName.c_str(), dt, s.contact.kn, s.contact.kt, s.contact.mu,
                s.contact.normalDamping, world.contacts.size());
    std::printf("newton iterations %ld (%.3g per step)\n", newton, done ? double(newton)/done : 0.0);
    if (explicitOne)
        std::printf("list builds %ld (pair list of the explicit integrator, first step included)\n",
                    explicitOne->pairListBuilds());
    std::printf("energy kinetic %.6e total %.6e initialTotal %.6e largestOverlapRatio %.6e\n",
                world.energy.kinetic, world.energy.total(), e0,
                world.diagnostics.largestOverlapRatio);

    if (!out.empty())
    {
        std::FILE* f = std::fopen(out.c_str(), "w");
        if (!f) { std::perror(out.c_str()); return 1; }
        std::fprintf(f, "# id x y vx vy omega\n");
        for (std::size_t i = 0; i < world.discs.size(); ++i)
        {
            const dda::Disc& q = world.discs[i];
            std::fprintf(f, "%zu %.17g %.17g %.17g %.17g %.17g\n", i + 1, q.x, q.y, q.vx, q.vy, q.omega);
        }
        std::fclose(f);
    }
    return done == steps ? 0 : 1;
}
