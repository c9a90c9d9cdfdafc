// Benchmark: sweeps that push one parameter at a time to
// its extreme and report, for each point, the outcome:
//   accurate     stable, error within the stated tolerance
//   inaccurate   stable (finite, guard quiet) but the error is above the tolerance (given)
//   stopped      the library or the guard stopped the run with a message (quoted)
// Every run is watched by a dda::StabilityGuard with its defaults (it stops the run); the final
// state of every run that produced one is written to <outDir>/<sweep>-<n>.csv (writeDiscsCsv)
// so the script can check that no output holds NaN or Inf.
//
//   extremeCasesBench <sweep> <outDir>
//
// sweeps (one line per point: sweep param integrator dt outcome cpu errors... ; message lines
// start with "# "):
//   kn         two equal frictionless spheres (d = 1 cm, 2650 kg/m^3) at +-1 m/s, kn = 1e3 ...
//              1e14 N/m: post-impact velocity error (tolerance 1e-2 m/s), energy error,
//              peak overlap against the exact 2 v0/omega and against the energy-consistent
//              bound sqrt(2 E0/kn). explicit at its stable step and at 1e-5 s (refused from
//              kn = 1e6 on); energyConsistent at dt = dtCrit and at dt = 1e-5 s (far above dtCrit
//              for kn >= 1e6)
//   knHeap     resting heap of 15 discs (nBase 5, mu 0.5, zeta 0.3) at kn = kt = 1e12 N/m,
//              energyConsistent at dt = 10, 100, 1000 dtCrit for 200 steps: largest growth of
//              the budget's total (tolerance 1e-6 of the scale), largest overlap / d
//   density    single-grain threshold (d = 1 mm, knScaled 1e4) for s = 1.01 ... 20: relative
//              error against Ling's analytic rolling limit at the penalty angle (tolerance
//              1e-3) and at 60 degrees
//   diameter   the same for d = 1 um ... 1 m (s = 2.65), knScaled 1e4 and with one fixed
//              kn = 1e7 N/m for all sizes (knScaled 0)
//   count      resting heaps of 1 (a sphere on a floor) ... 20,000 discs, explicit at its
//              stable step for 0.005 s, energyConsistent at 3 dtCrit for 20 steps (up to 5,050
//              discs): growth of the total (tolerance 1e-6 of the scale), kinetic energy at
//              the end over the scale, largest overlap / d
//   nearThreshold  single grain (d = 10 um, 1 mm, 10 cm) at 0.99, 0.999, 1.001, 1.01 of the
//              penalty-angle threshold: does it move, as it should (above) or not (below)?

#include "BenchCommon.hpp"
#include "dda/DiscIo.hpp"
#include "dda/EnergyConsistentIntegrator.hpp"
#include "dda/Error.hpp"
#include "dda/ExplicitIntegrator.hpp"
#include "dda/HexPile.hpp"
#include "dda/IntegratorFactory.hpp"
#include "dda/LingCriterion.hpp"
#include "dda/SingleGrainThreshold.hpp"
#include "dda/StabilityGuard.hpp"
#include "dda/World.hpp"

#include <time.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace {

using ddabench::processCpuSeconds;

constexpr double pi = 3.14159265358979323846;

std::string outDir;
int fileCount = 0;

void writeState(const std::string& sweep, const dda::World& w)
{
    dda::writeDiscsCsv(outDir + "/" + sweep + "-" + std::to_string(fileCount++) + ".csv", w);
}

struct Outcome
{
    std::string outcome = "accurate";   //!< accurate / inaccurate / stopped
    std::vector<double> errors;
    std::string message;
    double dt = -1.0;                   //!< deltaT of the run when known only inside it [s]
};

void print(const std::string& sweep, const std::string& param, const std::string& integ, double dt,
           const Outcome& o, double cpu)
{
    std::printf("%-13s %-22s %-16s %11.3e %-10s %10.3e", sweep.c_str(), param.c_str(), integ.c_str(), dt,
                o.outcome.c_str(), cpu);
    for (double e : o.errors) std::printf(" %11.3e", e);
    std::printf("\n");
    if (!o.message.empty()) std::printf("# %s\n", o.message.c_str());
    std::fflush(stdout);
}

//! Runs f, catching dda::Error (stopped) and timing it.
void timed(const std::string& sweep, const std::string& param, const std::string& integ, double dt,
           const std::function<Outcome()>& f)
{
    const double t0 = processCpuSeconds();
    Outcome o;
    try { o = f(); }
    catch (const std::exception& e) { o.outcome = "stopped"; o.message = e.what(); o.errors.clear(); }
    print(sweep, param, integ, o.dt >= 0.0 ? o.dt : dt, o, processCpuSeconds() - t0);
}

//! n steps under the default guard; false (and o stopped with the message) when it trips.
bool guarded(dda::World& w, dda::Integrator& integ, double dt, long n, Outcome& o,
             const std::function<void(const dda::World&)>& onStep = {})
{
    dda::GuardSettings gs;
    gs.integrator = integ.name();
    dda::StabilityGuard guard(gs);
    guard.reset(w);
    for (long k = 0; k < n; ++k)
    {
        integ.step(w, dt);
        const dda::GuardVerdict v = guard.observe(w);
        if (!v)
        {
            o.outcome = "stopped";
            o.message = v.message;
            if (guard.lastGood()) w = *guard.lastGood();   // keep the last good state
            return false;
        }
        if (onStep) onStep(w);
    }
    return true;
}

std::string sci(double v)
{
    char b[32];
    std::snprintf(b, sizeof b, "%g", v);
    return b;
}

// --- kn -----------------------------------------------------------------------------------
void sweepKn()
{
    std::printf("# kn: sweep param integrator dt outcome cpu | velErr |dE|/E0 overlapErr(exact) overlap/bound\n");
    for (double kn = 1e3; kn <= 1.01e14; kn *= 10.0)
    {
        dda::SceneSettings s;
        s.gx = s.gy = 0.0;
        s.contact = {kn, 0.0, 0.0, 0.0};
        const double d = 0.01;
        auto make = [&] {
            dda::Disc a, b;
            a.d = b.d = d; a.rho = b.rho = 2650;
            a.x = -0.5*d - 1e-4; b.x = 0.5*d + 1e-4; a.vx = 1; b.vx = -1;
            return dda::World(s, {a, b});
        };
        const dda::World w0 = make();
        const double m = w0.discs[0].mass, omega = std::sqrt(2.0*kn/m);
        const double exactOverlap = 2.0/omega, e0 = w0.energy.total();
        const double bound = std::sqrt(2.0*e0/kn);
        const double crit = dda::explicitCriticalStep(w0);
        const double T = 1e-4 + 2.0*pi/omega;   // approach (2e-4 m at 2 m/s) + contact time, twice
        struct Run { std::string integ; double dt; };
        // explicit also at 1e-5 s: refused wherever that is above its stable step (kn >= 1e6)
        std::vector<Run> runs = {{"explicit", 0.3*crit}, {"explicit", 1e-5}, {"energyConsistent", crit},
                                 {"energyConsistent", 1e-5}};
        for (const Run& r : runs)
        {
            const long n = long(std::ceil(T/r.dt));
            if (n > 2000000) { print("kn", sci(kn), r.integ, r.dt, {"skipped", {}, "more than 2e6 steps"}, 0); continue; }
            timed("kn", sci(kn), r.integ, r.dt, [&] {
                Outcome o;
                dda::World w = make();
                auto integ = dda::makeIntegrator(r.integ);
                double overlap = 0.0;
                const bool ok = guarded(w, *integ, r.dt, n, o, [&](const dda::World& x) {
                    overlap = std::max(overlap, x.diagnostics.largestOverlapRatio*d);
                });
                writeState("kn", w);
                if (!ok) return o;
                const double velErr = std::max(std::abs(w.discs[0].vx + 1), std::abs(w.discs[1].vx - 1));
                o.errors = {velErr, std::abs(w.energy.total() - e0)/e0,
                            std::abs(overlap - exactOverlap)/exactOverlap, overlap/bound};
                if (velErr > 1e-2) o.outcome = "inaccurate";
                if (overlap > bound*(1 + 1e-6) && r.integ == "energyConsistent")
                    o.message = "overlap above sqrt(2 E0/kn)";
                return o;
            });
        }
    }
}

// --- stiff heap, energyConsistent far above the explicit step -------------------------------
void sweepKnHeap()
{
    std::printf("# knHeap: sweep param integrator dt outcome cpu | maxGrowth/scale maxOverlap/d KE_end/scale newtonIt/step\n");
    dda::SceneSettings s;
    s.contact = {1e12, 1e12, 0.5, 0.3};
    const double d = 0.01;
    const dda::World w0(s, dda::makeHexPile(5, 5, d, 2650));
    const double crit = dda::explicitCriticalStep(w0);
    for (double f : {10.0, 100.0, 1000.0})
    {
        const double dt = f*crit;
        timed("knHeap", "kn1e12," + sci(f) + "dtCrit", "energyConsistent", dt, [&] {
            Outcome o;
            dda::World w = w0;
            dda::EnergyConsistentIntegrator integ;
            const double scale = dda::StabilityGuard().energyScale(w), e0 = w.energy.total();
            double growth = -INFINITY, overlap = 0.0, iters = 0.0;
            long steps = 0;
            dda::GuardSettings gs; gs.integrator = "energyConsistent";
            dda::StabilityGuard guard(gs);
            guard.reset(w);
            for (long k = 0; k < 200; ++k)
            {
                const dda::StepReport rep = integ.step(w, dt);
                iters += rep.newtonIterations; ++steps;
                const dda::GuardVerdict v = guard.observe(w);
                if (!v) { o.outcome = "stopped"; o.message = v.message; break; }
                growth = std::max(growth, (w.energy.total() - e0)/scale);
                overlap = std::max(overlap, w.diagnostics.largestOverlapRatio);
            }
            writeState("knHeap", w);
            o.errors = {growth, overlap, w.energy.kinetic/scale, iters/double(steps)};
            if (o.outcome == "accurate" && growth > 1e-6) o.outcome = "inaccurate";
            return o;
        });
    }
}

// --- single grain -------------------------------------------------------------------------
dda::SingleGrainSettings quartzInWater(double s)
{
    dda::SingleGrainSettings g;
    g.fluid = dda::Fluid{1000.0, 1.0e-6};
    g.rhoS = 1000.0*s;
    g.g = 9.81;
    g.contact = {1e7, 1e7, 0.5, 0.0};
    g.knScaled = 1e4;
    return g;
}

void threshold(const std::string& sweep, const std::string& param, const dda::SingleGrainSettings& gs, double d)
{
    timed(sweep, param, gs.integrator, 0.0, [&] {
        Outcome o;
        const dda::SingleGrainThreshold t(gs, d);
        o.dt = t.deltaT();
        const dda::CriticalShear ling = dda::lingCriticalShear(dda::ThresholdLimit::rolling, d, gs.rhoS,
                                                              gs.g, gs.fluid, gs.forces);
        const dda::ThresholdSearch r = t.bisection(1e-5, ling.uStar);
        const double pen = t.penaltyRollingTheta();
        o.errors = {std::abs(r.theta - pen)/pen, std::abs(r.theta - ling.theta)/ling.theta, r.theta,
                    t.staticOverlap(), double(r.steps)};
        if (!std::isfinite(r.theta)) o.outcome = "inaccurate";
        else if (o.errors[0] > 1e-3) o.outcome = "inaccurate";
        return o;
    });
}

void sweepDensity()
{
    std::printf("# density: sweep param integrator dt outcome cpu | errPenalty errLing60 theta staticOverlap/d steps\n");
    for (double s : {1.01, 1.1, 1.5, 2.65, 5.0, 10.0, 20.0})
        threshold("density", "s=" + sci(s), quartzInWater(s), 1e-3);
}

void sweepDiameter()
{
    std::printf("# diameter: sweep param integrator dt outcome cpu | errPenalty errLing60 theta staticOverlap/d steps\n");
    for (double d : {1e-6, 1e-5, 1e-4, 1e-3, 1e-2, 1e-1, 1.0})
    {
        threshold("diameter", "d=" + sci(d) + ",knScaled1e4", quartzInWater(2.65), d);
        dda::SingleGrainSettings g = quartzInWater(2.65);
        g.knScaled = 0.0;   // kn = 1e7 N/m for every size
        threshold("diameter", "d=" + sci(d) + ",kn1e7", g, d);
    }
}

// --- disc count -----------------------------------------------------------------------------
void sweepCount()
{
    std::printf("# count: sweep param integrator dt outcome cpu | maxGrowth/scale KE_end/scale maxOverlap/d discs\n");
    dda::SceneSettings s;
    s.contact = {1e6, 1e6, 0.5, 0.3};
    const double d = 0.01;
    for (int target : {1, 3, 10, 100, 1000, 5000, 20000})
    {
        std::vector<dda::Disc> discs;
        std::vector<dda::Wall> walls;
        if (target == 1)
        {
            dda::Disc c; c.d = d; c.rho = 2650; c.y = 0.5*d;
            discs = {c};
            walls = {dda::hexPileFloor(1, d)};
        }
        else
        {
            const int nBase = dda::hexPileBaseFor(target);
            discs = dda::makeHexPile(nBase, nBase, d, 2650);
        }
        const dda::World w0(s, discs, walls);
        const double crit = dda::explicitCriticalStep(w0);
        const std::string param = "N=" + std::to_string(w0.discs.size());
        for (const std::string integName : {"explicit", "energyConsistent"})
        {
            if (integName == "energyConsistent" && w0.discs.size() > 6000)
            {
                print("count", param, integName, 3*crit, {"skipped", {}, "cost: ~0.5 s per step at 10,000 discs (docs/performance.md)"}, 0);
                continue;
            }
            const double dt = integName == "explicit" ? 0.3*crit : 3.0*crit;
            const long n = integName == "explicit" ? long(std::ceil(0.005/dt)) : 20;
            timed("count", param, integName, dt, [&] {
                Outcome o;
                dda::World w = w0;
                auto integ = dda::makeIntegrator(integName);
                const double scale = dda::StabilityGuard().energyScale(w), e0 = w.energy.total();
                double growth = -INFINITY, overlap = 0.0;
                guarded(w, *integ, dt, n, o, [&](const dda::World& x) {
                    growth = std::max(growth, (x.energy.total() - e0)/scale);
                    overlap = std::max(overlap, x.diagnostics.largestOverlapRatio);
                });
                writeState("count", w);
                if (o.outcome == "stopped") return o;
                o.errors = {growth, w.energy.kinetic/scale, overlap, double(w.discs.size())};
                if (growth > 1e-6) o.outcome = "inaccurate";
                return o;
            });
        }
    }
}

// --- near threshold ---------------------------------------------------------------------------
void sweepNearThreshold()
{
    std::printf("# nearThreshold: sweep param integrator dt outcome cpu | thetaOverThreshold moved(1/0) displacement/d\n");
    for (double d : {1e-5, 1e-3, 1e-1})
        for (const std::string integName : {"explicit", "energyConsistent"})
        {
            dda::SingleGrainSettings g = quartzInWater(2.65);
            g.integrator = integName;
            for (double f : {0.99, 0.999, 1.001, 1.01})
            {
                timed("nearThreshold", "d=" + sci(d) + ",x" + sci(f), integName, 0.0, [&] {
                    Outcome o;
                    const dda::SingleGrainThreshold t(g, d);
                    o.dt = t.deltaT();
                    const double theta = f*t.penaltyRollingTheta();
                    const dda::MotionResult m = t.isMoving(t.uStarOfTheta(theta));
                    o.errors = {f, m.moving ? 1.0 : 0.0, m.displacement};
                    const bool expected = f > 1.0;
                    if (m.moving != expected)
                    {
                        o.outcome = "inaccurate";
                        o.message = std::string("grain ") + (m.moving ? "moved" : "stayed") + " at "
                                  + sci(f) + " of the threshold";
                    }
                    else o.message = "";
                    return o;
                });
            }
        }
}

} // namespace

int main(int argc, char** argv)
{
    if (argc < 3)
    {
        std::fprintf(stderr, "usage: extremeCasesBench kn|knHeap|density|diameter|count|nearThreshold outDir\n");
        return 2;
    }
    const std::string sweep = argv[1];
    outDir = argv[2];
    if (sweep == "kn") sweepKn();
    else if (sweep == "knHeap") sweepKnHeap();
    else if (sweep == "density") sweepDensity();
    else if (sweep == "diameter") sweepDiameter();
    else if (sweep == "count") sweepCount();
    else if (sweep == "nearThreshold") sweepNearThreshold();
    else { std::fprintf(stderr, "unknown sweep %s\n", sweep.c_str()); return 2; }
    return 0;
}
