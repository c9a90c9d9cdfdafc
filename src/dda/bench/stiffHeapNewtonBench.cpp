// Benchmark: Newton iterations and cost of the energy-consistent integrator on a stiff
// frictional heap, against the explicit integrator's end state.
//
//   stiffHeapNewtonBench key=value ...
//     nBase=10       base row of the triangular pile (dda::makeHexPile, base fixed, gap 0)
//     kn=1e10 kt=kn mu=0.7 zeta=0   contact law (sphere d = 1 cm, 2650 kg/m^3, gravity -9.81)
//     factor=10      energyConsistent dt = factor * explicitCriticalStep
//     T=0            simulated time [s]; 0: `steps` steps of the energyConsistent run
//     steps=100      (with T=0)
//     explicit=1     also run explicit at 0.3 dtCrit over the same time (the end-state reference)
//     tolerance=1e-10 maxIterations=25 maxStepCuts=6   ImplicitSettings
//     chi=0          ImplicitSettings::highFrequencyDissipation
//     perturb=0 seed=1   the free discs' start positions moved by uniform random amounts in
//                    [-perturb, perturb] d in x and y (peerComparisonBench's generator): an
//                    ensemble of starts for counts that swing with the chaotic rattle
//     verbose=0      1: the iterations of every step
//     rattle=0       1: per step, the kinetic and elastic energy, the pairs whose overlap
//                    alternates (its change reverses sign from one step to the next), the
//                    pairs that open or close and the stick/slip changes; and the kinetic
//                    energy of the explicit run at the same instants
//     trace=0        N > 0: every Newton iterate of the attempts of steps 1 - N
//                    (EnergyConsistentIntegrator::IterateTrace: residual, lambda, the pairs
//                    that flip open <-> closed and stick <-> slip, of them back flips to the
//                    state of two iterates ago), and their sums over those steps
//
// Prints one line of key=value: dtCrit, steps, iterations per step (mean, mean over the
// second half of the steps, max; newtonAll: the mean with the iterations of the attempts that
// failed and were cut), the steps
// that were cut, CPU of the step loops (CLOCK_PROCESS_CPUTIME_ID, set-up excluded) and per
// simulated second, the largest displacement from the start over d (the heap "stays put")
// and the largest distance between the two integrators' end states over d.

#include "BenchCommon.hpp"
#include "dda/ContactPass.hpp"
#include "dda/EnergyConsistentIntegrator.hpp"
#include "dda/ExplicitIntegrator.hpp"
#include "dda/HexPile.hpp"
#include "dda/World.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <exception>
#include <map>
#include <string>
#include <vector>

namespace {

using ddabench::num;
using ddabench::parseArgs;
using ddabench::processCpuSeconds;

double largestDistance(const dda::World& a, const dda::World& b)
{
    double m = 0.0;
    for (std::size_t i = 0; i < a.discs.size(); ++i)
        m = std::max(m, std::hypot(a.discs[i].x - b.discs[i].x, a.discs[i].y - b.discs[i].y));
    return m;
}

//! The state of the contact list a step leaves, for the rattle's per-step counts.
struct RattleState
{
    std::map<std::uint64_t, double> gN;       //!< overlap of every active pair
    std::map<std::uint64_t, double> dgN;      //!< its change over the last step
    std::map<std::uint64_t, bool>   slipping;
};

double kineticEnergy(const dda::World& w)
{
    double e = 0.0;
    for (const dda::Disc& c : w.discs)
        if (!c.fixed) e += 0.5*c.mass*(c.vx*c.vx + c.vy*c.vy) + 0.5*c.inertia*c.omega*c.omega;
    return e;
}

//! Counts of one step against the state of the one before; updates the state.
void rattleLine(const dda::World& w, RattleState& st, long step, int iterations, double g0)
{
    RattleState nx;
    int alternating = 0, opened = 0, closed = 0, slipChanges = 0;
    for (const dda::Contact& c : w.contacts.contacts) {
        const std::uint64_t key = c.key();
        nx.gN[key] = c.gN;
        nx.slipping[key] = c.slipping;
        const auto g = st.gN.find(key);
        const double before = g == st.gN.end() ? 0.0 : g->second;
        const double change = c.gN - before;
        nx.dgN[key] = change;
        const auto d = st.dgN.find(key);
        if (d != st.dgN.end() && change*d->second < 0.0) ++alternating;
        if (g == st.gN.end()) ++closed;
        const auto sl = st.slipping.find(key);
        if (sl != st.slipping.end() && sl->second != c.slipping) ++slipChanges;
    }
    for (const auto& kv : st.gN)
        if (!nx.gN.count(kv.first)) ++opened;
    const double kinetic = kineticEnergy(w);
    std::printf("rattle step=%ld it=%d pairs=%zu kinetic=%.4e elastic=%.4e gravitational=%.4e "
                "friction=%.4e alternating=%d closed=%d opened=%d slipChanges=%d\n",
                step, iterations, w.contacts.size(), kinetic, w.energy.elastic(),
                w.energy.gravitational - g0, w.energy.dissipatedFriction, alternating, closed,
                opened,
                slipChanges);
    st = std::move(nx);
}

//! The iterates of one step's attempts, one line each, then the step's sums.
void printTrace(const std::vector<dda::EnergyConsistentIntegrator::IterateTrace>& trace)
{
    long it = 0, oc = 0, ocBack = 0, ss = 0, ssBack = 0, br = 0, brBack = 0, small = 0, back = 0;
    for (const auto& t : trace) {
        std::printf("iterate step=%ld dt=%.4e it=%d res=%.3e lambda=%.3g%s closed=%d/%d "
                    "slipping=%d openClose=%d back=%d stickSlip=%d back=%d branch=%d back=%d\n",
                    t.step, t.dt, t.iteration, t.residual, t.lambda,
                    t.backtracked ? " (|R|)" : "", t.closed, t.pairs, t.slipping, t.openClose,
                    t.openCloseBack, t.stickSlip, t.stickSlipBack, t.branch, t.branchBack);
        if (t.iteration == 0) continue;
        ++it; oc += t.openClose; ocBack += t.openCloseBack; ss += t.stickSlip;
        ssBack += t.stickSlipBack; br += t.branch; brBack += t.branchBack;
        small += t.lambda < 0.05; back += t.backtracked;
    }
    if (!trace.empty())
        std::printf("traceStep step=%ld iterations=%ld openClose=%ld back=%ld stickSlip=%ld "
                    "back=%ld branch=%ld back=%ld lambdaBelow0.05=%ld backtracked=%ld\n",
                    trace.front().step, it, oc, ocBack, ss, ssBack, br, brBack, small, back);
}

} // namespace

int main(int argc, char** argv)
{
    const auto args = parseArgs(argc, argv, "stiffHeapNewtonBench");
    const int nBase = int(num(args, "nBase", 10));
    const double d = 0.01, rho = 2650.0;
    const double kn = num(args, "kn", 1e10);
    dda::SceneSettings s;
    s.shape = dda::ParticleShape::sphere;
    s.gx = 0.0;
    s.gy = -9.81;
    s.contact = {kn, num(args, "kt", kn), num(args, "mu", 0.7), num(args, "zeta", 0.0)};
    std::vector<dda::Disc> discs = dda::makeHexPile(nBase, nBase, d, rho);
    if (const double eps = num(args, "perturb", 0.0); eps > 0.0) {
        // 64-bit LCG (Knuth's MMIX constants), top 53 bits: peerComparisonBench's
        std::uint64_t state = std::uint64_t(num(args, "seed", 1));
        auto uniform = [&state]() {   // in [-1, 1)
            state = state*6364136223846793005ull + 1442695040888963407ull;
            return 2.0*double(state >> 11)*0x1.0p-53 - 1.0;
        };
        for (dda::Disc& q : discs) {
            if (q.fixed) continue;
            const double ux = uniform(), uy = uniform();
            q.x += eps*d*ux;
            q.y += eps*d*uy;
        }
    }
    const dda::World start(s, std::move(discs));

    const double dtCrit = dda::explicitCriticalStep(start);
    const double dt = num(args, "factor", 10.0)*dtCrit;
    double T = num(args, "T", 0.0);
    if (!(T > 0.0)) T = num(args, "steps", 100.0)*dt;
    const long steps = std::max(1L, long(std::lround(T/dt)));
    T = steps*dt;

    dda::ImplicitSettings is;
    is.tolerance = num(args, "tolerance", is.tolerance);
    is.maxIterations = int(num(args, "maxIterations", is.maxIterations));
    is.highFrequencyDissipation = num(args, "chi", 0.0);
    dda::EnergyConsistentIntegrator ec(is, int(num(args, "maxStepCuts", 6)));
    ec.restartFromPieces(num(args, "restart", ec.restartFromPieces()) != 0.0);
    dda::World w = start;
    dda::evaluateContacts(w);
    long iterations = 0, cuts = 0, done = 0, lateIterations = 0;
    int most = 0;
    std::string error;
    const bool rattle = num(args, "rattle", 0.0) != 0.0;
    RattleState rs;
    const double g0 = w.energy.gravitational;
    if (rattle) {
        // The potential energy of the heap at rest (gravity + springs), from the explicit
        // integrator with damped contacts run until the heap is still: the rattle's energy is
        // kinetic + elastic + gravitational minus it.
        dda::SceneSettings damped = s;
        damped.contact.normalDamping = 0.5;
        dda::World rest(damped, dda::makeHexPile(nBase, nBase, d, rho));
        dda::evaluateContacts(rest);
        dda::ExplicitIntegrator ex;
        const double h = 0.2*dda::explicitCriticalStep(rest);
        for (long k = 0; k < long(num(args, "restSteps", 40000)); ++k) ex.step(rest, h);
        std::printf("rest kinetic=%.3e potential=%.6e (elastic %.6e, gravitational %.6e)\n",
                    kineticEnergy(rest), rest.energy.elastic() + rest.energy.gravitational - g0,
                    rest.energy.elastic(), rest.energy.gravitational - g0);
        rattleLine(w, rs, 0, 0, g0);
    }
    const long traceSteps = long(num(args, "trace", 0.0));
    if (traceSteps > 0) ec.traceIterates(true);
    const double c0 = processCpuSeconds();
    try {
        for (; done < steps; ++done) {
            const long restarted = ec.restartsConverged();
            const dda::StepReport r = ec.step(w, dt);
            iterations += r.newtonIterations;
            if (2*done >= steps) lateIterations += r.newtonIterations;
            most = std::max(most, r.newtonIterations);
            if (!r.message.empty()) ++cuts;
            if (done < traceSteps) {
                printTrace(ec.iterateTrace());
                ec.traceIterates(done + 1 < traceSteps);
            }
            if (rattle) rattleLine(w, rs, done + 1, r.newtonIterations, g0);
            if (num(args, "verbose", 0.0) != 0.0)
                std::printf("step %ld iterations %d%s\n", done + 1, r.newtonIterations,
                            !r.message.empty() ? " (cut)"
                            : ec.restartsConverged() > restarted ? " (restarted from its pieces)"
                            : "");
        }
    } catch (const std::exception& e) {
        error = e.what();
    }
    const double cpuEc = processCpuSeconds() - c0;

    std::printf("discs=%zu dtCrit=%.4e factor=%g dt=%.4e T=%.4e steps=%ld done=%ld "
                "newtonMean=%.3f newtonMeanLate=%.3f newtonMax=%d newtonAll=%.3f cutSteps=%ld cpu=%.4g "
                "cpuPerSimSecond=%.4g "
                "stayPut=%.3e chi=%g highFrequencyDissipated=%.4e restarts=%ld/%ld",
                start.discs.size(), dtCrit, dt/dtCrit, dt, T, steps, done,
                done ? double(iterations)/done : 0.0,
                done > steps/2 ? double(lateIterations)/(done - (steps + 1)/2) : 0.0,
                most, done ? double(ec.newtonIterationsTotal())/done : 0.0, cuts, cpuEc, cpuEc/T,
                largestDistance(w, start)/d, is.highFrequencyDissipation,
                w.energy.dissipatedHighFrequency, ec.restartsConverged(),
                ec.restartsConverged() + ec.restartsFailed());
    if (num(args, "explicit", 1.0) != 0.0 && error.empty()) {
        dda::ExplicitIntegrator ex;
        dda::World we = start;
        dda::evaluateContacts(we);
        const double h = 0.3*dtCrit;
        const long n = std::max(1L, long(std::ceil(T/h)));
        const double c1 = processCpuSeconds();
        const long every = std::max(1L, n/steps);
        for (long k = 0; k < n; ++k) {
            ex.step(we, T/n);
            if (rattle && (k + 1) % every == 0)
                std::printf("explicit t=%.4e kinetic=%.4e elastic=%.4e gravitational=%.4e\n",
                            we.time, kineticEnergy(we), we.energy.elastic(),
                            we.energy.gravitational - g0);
        }
        const double cpuEx = processCpuSeconds() - c1;
        std::printf(" explicitSteps=%ld explicitCpu=%.4g explicitCpuPerSimSecond=%.4g "
                    "endStateDiff=%.3e cpuRatio=%.3g",
                    n, cpuEx, cpuEx/T, largestDistance(w, we)/d, cpuEc/cpuEx);
    }
    std::printf("\n");
    if (!error.empty()) std::printf("ERROR after %ld steps: %s\n", done, error.c_str());
    return error.empty() ? 0 : 1;
}
