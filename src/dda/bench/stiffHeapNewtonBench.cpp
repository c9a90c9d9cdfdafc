// Benchmark: Newton iterations and cost of the energy-consistent integrator on a stiff
// frictional heap, against the explicit integrator's end state.
//
//   stiffHeapNewtonBench key=value ...
//     nBase=10       base row of the triangular pile (dda::makeHexPile, base fixed, gap 0)
//     kn=1e10 kt=kn mu=0.7 zeta=0   contact law (sphere d = 1 cm, 2650 kg/m^3, gravity -9.81)
//     factor=10      energyConsistent dt = factor * explicitCriticalStep
//     T=0            simulated time [s]; 0: 100 steps of the energyConsistent run
//     explicit=1     also run explicit at 0.3 dtCrit over the same time (the end-state reference)
//     tolerance=1e-10 maxIterations=25 maxStepCuts=6   ImplicitSettings
//     verbose=0      1: the iterations of every step
//
// Prints one line of key=value: dtCrit, steps, iterations per step (mean, mean over the
// second half of the steps, max; newtonAll: the mean with the iterations of the attempts that
// failed and were cut), the steps
// that were cut, CPU of the step loops (CLOCK_PROCESS_CPUTIME_ID, set-up excluded) and per
// simulated second, the largest displacement from the start over d (the heap "stays put")
// and the largest distance between the two integrators' end states over d.

#include "dda/ContactPass.hpp"
#include "dda/EnergyConsistentIntegrator.hpp"
#include "dda/ExplicitIntegrator.hpp"
#include "dda/HexPile.hpp"
#include "dda/World.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <exception>
#include <map>
#include <string>
#include <vector>

namespace {

double cpuSeconds()
{
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return double(t.tv_sec) + 1e-9*double(t.tv_nsec);
}

std::map<std::string, std::string> parseArgs(int argc, char** argv)
{
    std::map<std::string, std::string> a;
    for (int i = 1; i < argc; ++i) {
        const char* eq = std::strchr(argv[i], '=');
        if (!eq) {
            std::fprintf(stderr, "stiffHeapNewtonBench: expected key=value, got '%s'\n", argv[i]);
            std::exit(2);
        }
        a[std::string(argv[i], std::size_t(eq - argv[i]))] = eq + 1;
    }
    return a;
}

double num(const std::map<std::string, std::string>& a, const char* key, double def)
{
    const auto it = a.find(key);
    return it == a.end() ? def : std::stod(it->second);
}

double largestDistance(const dda::World& a, const dda::World& b)
{
    double m = 0.0;
    for (std::size_t i = 0; i < a.discs.size(); ++i)
        m = std::max(m, std::hypot(a.discs[i].x - b.discs[i].x, a.discs[i].y - b.discs[i].y));
    return m;
}

} // namespace

int main(int argc, char** argv)
{
    const auto args = parseArgs(argc, argv);
    const int nBase = int(num(args, "nBase", 10));
    const double d = 0.01, rho = 2650.0;
    const double kn = num(args, "kn", 1e10);
    dda::SceneSettings s;
    s.shape = dda::ParticleShape::sphere;
    s.gx = 0.0;
    s.gy = -9.81;
    s.contact = {kn, num(args, "kt", kn), num(args, "mu", 0.7), num(args, "zeta", 0.0)};
    const dda::World start(s, dda::makeHexPile(nBase, nBase, d, rho));

    const double dtCrit = dda::explicitCriticalStep(start);
    const double dt = num(args, "factor", 10.0)*dtCrit;
    double T = num(args, "T", 0.0);
    if (!(T > 0.0)) T = 100.0*dt;
    const long steps = std::max(1L, long(std::lround(T/dt)));
    T = steps*dt;

    dda::ImplicitSettings is;
    is.tolerance = num(args, "tolerance", is.tolerance);
    is.maxIterations = int(num(args, "maxIterations", is.maxIterations));
    dda::EnergyConsistentIntegrator ec(is, int(num(args, "maxStepCuts", 6)));
    dda::World w = start;
    dda::evaluateContacts(w);
    long iterations = 0, cuts = 0, done = 0, lateIterations = 0;
    int most = 0;
    std::string error;
    const double c0 = cpuSeconds();
    try {
        for (; done < steps; ++done) {
            const dda::StepReport r = ec.step(w, dt);
            iterations += r.newtonIterations;
            if (2*done >= steps) lateIterations += r.newtonIterations;
            most = std::max(most, r.newtonIterations);
            if (!r.message.empty()) ++cuts;
            if (num(args, "verbose", 0.0) != 0.0)
                std::printf("step %ld iterations %d%s\n", done + 1, r.newtonIterations,
                            r.message.empty() ? "" : " (cut)");
        }
    } catch (const std::exception& e) {
        error = e.what();
    }
    const double cpuEc = cpuSeconds() - c0;

    std::printf("discs=%zu dtCrit=%.4e factor=%g dt=%.4e T=%.4e steps=%ld done=%ld "
                "newtonMean=%.3f newtonMeanLate=%.3f newtonMax=%d newtonAll=%.3f cutSteps=%ld cpu=%.4g "
                "cpuPerSimSecond=%.4g "
                "stayPut=%.3e",
                start.discs.size(), dtCrit, dt/dtCrit, dt, T, steps, done,
                done ? double(iterations)/done : 0.0,
                done > steps/2 ? double(lateIterations)/(done - (steps + 1)/2) : 0.0,
                most, done ? double(ec.newtonIterationsTotal())/done : 0.0, cuts, cpuEc, cpuEc/T,
                largestDistance(w, start)/d);
    if (num(args, "explicit", 1.0) != 0.0 && error.empty()) {
        dda::ExplicitIntegrator ex;
        dda::World we = start;
        dda::evaluateContacts(we);
        const double h = 0.3*dtCrit;
        const long n = std::max(1L, long(std::ceil(T/h)));
        const double c1 = cpuSeconds();
        for (long k = 0; k < n; ++k) ex.step(we, T/n);
        const double cpuEx = cpuSeconds() - c1;
        std::printf(" explicitSteps=%ld explicitCpu=%.4g explicitCpuPerSimSecond=%.4g "
                    "endStateDiff=%.3e cpuRatio=%.3g",
                    n, cpuEx, cpuEx/T, largestDistance(w, we)/d, cpuEc/cpuEx);
    }
    std::printf("\n");
    if (!error.empty()) std::printf("ERROR after %ld steps: %s\n", done, error.c_str());
    return error.empty() ? 0 : 1;
}
