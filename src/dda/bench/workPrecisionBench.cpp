// Benchmark: error against CPU time of the two integrators
// for step sizes from well below to well above the explicit critical step
// (explicitCriticalStep), on five scenes with known answers:
//
//   impact     two equal frictionless discs (m = 1, r = 0.5, +-1 m/s, kn = 1e6; physics.md
//              regression set-up): energy error at the end and its largest excursion, the
//              post-impact velocities against the exact exchange (-1, +1), the peak overlap
//              against 2 v0/omega, omega = sqrt(2 kn/m)
//   slideRoll  a sphere (d = 1 cm, 2650 kg/m^3, kn = kt = 1e6, mu = 0.5, zeta 0.3) launched
//              sliding at 1 m/s on a floor: rolling velocity 5/7 m/s (mean over the last
//              0.01 s of 0.1 s) and x(0.1 s) against the analytic slide-then-roll motion
//   slope      the same sphere from rest on a 30 degree slope (tilted gravity): acceleration
//              (least squares over 0.005 - 0.055 s) against g sin a/(1 + 2/5), and
//              x(0.055 s) - x(0.005 s) against the analytic distance
//   threshold  the single-grain threshold (SingleGrainThreshold: d = 1 mm quartz in water,
//              knScaled 1e4, mu 0.5) bisected to 1e-6 with deltaT scaled: Shields number
//              against Ling's analytic rolling limit (lingCriticalShear) and against its
//              penalty-angle value (penaltyRollingTheta)
//   heapRest   a resting hexagonal heap of 55 discs (nBase 10, base fixed, kn = kt = 1e6,
//              mu 0.5, zeta 0.3), first settled (explicit, 0.05 s, velocities then zeroed),
//              then run for 0.01 s: largest displacement / d, final kinetic energy and largest
//              growth of the budget's total, both over the StabilityGuard energy scale (sum W d)
//   heapSettle the same heap from gap 0 (as built) settling for 0.005 s: largest distance of a
//              grain from a fine explicit reference (dt = 0.01 dtCrit) over the reference's
//              largest settlement, largest energy growth and final kinetic energy over the scale
//
//   workPrecisionBench <case> <integrator> <dt/dtCrit> [reps] [maxRepSeconds]
//
// integrator: explicit (safety factor 0.3, as shipped), explicitSF1 (explicit with safety
// factor 1: up to the pair critical step itself), energyConsistent. Prints one line:
//   case integrator dtOverCrit dt status guard cpu reps e1 e2 e3 e4
// status: ok | refused (the integrator refused dt) | failed (it threw) | guard:<failure> (a
// blow-up guard, maxEnergyGrowth 1, maxOverlap 0.5, stopped the run); a "# message" line
// follows any status but ok. guard: the first failure of a dda::StabilityGuard with its default
// settings, which watches without stopping ("-": never; "energyGrowth@0.55": at 0.55 of the
// run). cpu: CPU seconds of the run (CLOCK_PROCESS_CPUTIME_ID, set-up excluded), best of reps
// (repetition stops early once a run took more than maxRepSeconds, default 20).

#include "BenchCommon.hpp"
#include "dda/ContactPass.hpp"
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
#include <cstdlib>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace {

using ddabench::processCpuSeconds;

constexpr double pi = 3.14159265358979323846;

std::unique_ptr<dda::Integrator> integratorFor(const std::string& name)
{
    if (name == "explicitSF1") return dda::makeIntegrator("explicit", dda::ExplicitSettings{1.0});
    return dda::makeIntegrator(name);
}

//! Thrown by the runs when the blow-up guard stops them.
struct GuardStop { dda::GuardVerdict verdict; };

//! First failure of a StabilityGuard with its default settings (it does not stop the run):
//! "-" when it never tripped, else "<failure>@<t/T>".
std::string defaultGuardVerdict = "n/a";  // n/a: the run is not watched (threshold)

//! Steps world to time T with dt (last step may end past T); onStep(world) after each step.
//! Two guards watch: one with the defaults, which only records its first failure
//! (defaultGuardVerdict), and a blow-up guard (maxEnergyGrowth 1, maxOverlap 0.5, finite)
//! that stops the run (GuardStop).
void runTo(dda::World& world, dda::Integrator& integ, double dt, double T,
           const std::string& name, const std::function<void(const dda::World&)>& onStep = {})
{
    dda::GuardSettings gs;
    gs.integrator = name == "explicitSF1" ? "explicit" : name;
    gs.keepLastGood = false;
    dda::StabilityGuard guard(gs);
    gs.maxEnergyGrowth = 1.0;
    gs.maxOverlap = 0.5;
    dda::StabilityGuard blowUp(gs);
    guard.reset(world);
    blowUp.reset(world);
    defaultGuardVerdict = "-";
    const long n = long(std::ceil(T/dt - 1e-9));
    for (long k = 0; k < n; ++k)
    {
        integ.step(world, dt);
        const dda::GuardVerdict b = blowUp.observe(world);
        if (!b) throw GuardStop{b};
        if (defaultGuardVerdict == "-")
        {
            const dda::GuardVerdict v = guard.observe(world);
            if (!v)
            {
                char buf[64];
                std::snprintf(buf, sizeof buf, "%s@%.2g", dda::toString(v.failure), world.time/T);
                defaultGuardVerdict = buf;
            }
        }
        if (onStep) onStep(world);
    }
}

//! runTo with the integrator of name; the largest energy growth over the run in units of
//! scale, set to the StabilityGuard's energy scale of w at the start
double runWithEnergyGrowth(dda::World& w, const std::string& name, double dt, double T,
                           double& scale)
{
    auto integ = integratorFor(name);
    scale = dda::StabilityGuard().energyScale(w);
    const double e0 = w.energy.total();
    double growth = 0.0;
    runTo(w, *integ, dt, T, name, [&](const dda::World& x) {
        growth = std::max(growth, (x.energy.total() - e0)/scale);
    });
    return growth;
}

dda::Disc disc(double x, double y, double d, double rho, double vx = 0, double vy = 0)
{
    dda::Disc c;
    c.x = x; c.y = y; c.d = d; c.rho = rho; c.vx = vx; c.vy = vy;
    return c;
}

dda::Wall floorWall()
{
    dda::Wall w;
    w.x0 = -100; w.y0 = 0; w.x1 = 100; w.y1 = 0; w.name = "floor";
    return w;
}

// --- scenes ----------------------------------------------------------------------------

struct Case
{
    double dtCrit = 0.0;                                             //!< explicit critical step [s]
    std::function<std::vector<double>(const std::string&, double)> run;  //!< (integrator, dt) -> errors
};

Case impact()
{
    dda::SceneSettings s;
    s.shape = dda::ParticleShape::cylinder;
    s.gx = s.gy = 0.0;
    s.contact = {1e6, 0.0, 0.0, 0.0};
    const double rho = 4.0/pi;  // m = 1
    auto make = [=] { return dda::World(s, {disc(-0.51, 0, 1, rho, 1, 0), disc(0.51, 0, 1, rho, -1, 0)}); };
    Case c;
    c.dtCrit = dda::explicitCriticalStep(make());
    c.run = [=](const std::string& name, double dt) {
        dda::World w = make();
        auto integ = integratorFor(name);
        const double e0 = w.energy.total();
        double eMax = 0.0, overlap = 0.0;
        runTo(w, *integ, dt, 0.02, name, [&](const dda::World& x) {
            eMax = std::max(eMax, std::abs(x.energy.total() - e0)/e0);
            overlap = std::max(overlap, x.diagnostics.largestOverlapRatio);
        });
        const double exactOverlap = 2.0/std::sqrt(2.0*s.contact.kn);
        return std::vector<double>{std::abs(w.energy.total() - e0)/e0, eMax,
            std::max(std::abs(w.discs[0].vx + 1.0), std::abs(w.discs[1].vx - 1.0)),
            std::abs(overlap - exactOverlap)/exactOverlap};
    };
    return c;
}

dda::World sphereOnFloor(double gx, double gy, double vx)
{
    dda::SceneSettings s;
    s.shape = dda::ParticleShape::sphere;
    s.gx = gx; s.gy = gy;
    s.contact = {1e6, 1e6, 0.5, 0.3};
    const double d = 0.01;
    dda::Disc c = disc(0.0, 0.5*d, d, 2650, vx, 0.0);
    dda::World probe(s, {c});
    c.y -= probe.discs[0].mass*std::abs(gy)/s.contact.kn;
    return dda::World(s, {c}, {floorWall()});
}

Case slideRoll()
{
    const double g = 9.81, v0 = 1.0, mu = 0.5, kappa = 0.4, d = 0.01, T = 0.1;
    Case c;
    c.dtCrit = dda::explicitCriticalStep(sphereOnFloor(0, -g, v0));
    c.run = [=](const std::string& name, double dt) {
        dda::World w = sphereOnFloor(0, -g, v0);
        auto integ = integratorFor(name);
        double vSum = 0.0; long nWin = 0;
        runTo(w, *integ, dt, T, name, [&](const dda::World& x) {
            if (x.time > T - 0.01) { vSum += x.discs[0].vx; ++nWin; }
        });
        const double vf = v0/(1 + kappa), ts = (v0 - vf)/(mu*g);
        const double xs = v0*ts - 0.5*mu*g*ts*ts;
        const double t = w.time;
        const double xExact = t < ts ? v0*t - 0.5*mu*g*t*t : xs + vf*(t - ts);
        const double v = nWin ? vSum/nWin : w.discs[0].vx;
        return std::vector<double>{std::abs(v - vf)/vf, std::abs(w.discs[0].x - xExact)/d};
    };
    return c;
}

Case slope()
{
    const double g = 9.81, a = 30.0*pi/180.0, kappa = 0.4, d = 0.01;
    Case c;
    c.dtCrit = dda::explicitCriticalStep(sphereOnFloor(g*std::sin(a), -g*std::cos(a), 0));
    c.run = [=](const std::string& name, double dt) {
        dda::World w = sphereOnFloor(g*std::sin(a), -g*std::cos(a), 0);
        auto integ = integratorFor(name);
        const double acc = g*std::sin(a)/(1 + kappa);
        double st = 0, sv = 0, stt = 0, stv = 0, n = 0, t0 = -1, x0 = 0, t1 = 0, x1 = 0;
        runTo(w, *integ, dt, 0.055, name, [&](const dda::World& x) {
            if (x.time < 0.005 - 1e-12) return;
            if (t0 < 0) { t0 = x.time; x0 = x.discs[0].x; }
            const double t = x.time, v = x.discs[0].vx;
            st += t; sv += v; stt += t*t; stv += t*v; n += 1;
            t1 = t; x1 = x.discs[0].x;
        });
        const double fit = n > 1 ? (n*stv - st*sv)/(n*stt - st*st) : 0.0;
        const double dxExact = 0.5*acc*(t1*t1 - t0*t0);
        return std::vector<double>{std::abs(fit - acc)/acc, std::abs((x1 - x0) - dxExact)/d};
    };
    return c;
}

dda::SingleGrainSettings quartzInWater()
{
    dda::SingleGrainSettings s;
    s.fluid = dda::Fluid{1000.0, 1.0e-6};
    s.rhoS = 2650.0;
    s.g = 9.81;
    s.contact = {1e7, 1e7, 0.5, 0.0};
    s.knScaled = 1e4;
    return s;
}

Case threshold()
{
    const double d = 1e-3;
    const dda::SingleGrainSettings base = quartzInWater();
    const dda::SingleGrainThreshold probe(base, d);
    Case c;
    c.dtCrit = dda::explicitCriticalStep(probe.scene());
    const double tc = probe.contactTime(), crit = c.dtCrit;
    c.run = [=](const std::string& name, double dt) {
        dda::SingleGrainSettings s = base;
        s.integrator = name == "explicitSF1" ? "explicit" : name;
        if (name == "explicitSF1") s.explicitSettings.safetyFactor = 1.0;
        s.stepsPerContactTime = tc/dt;
        const dda::SingleGrainThreshold t(s, d);
        const dda::CriticalShear ling = dda::lingCriticalShear(dda::ThresholdLimit::rolling, d,
                                             s.rhoS, s.g, s.fluid, s.forces);
        const dda::ThresholdSearch r = t.bisection(1e-6, ling.uStar);
        const double pen = t.penaltyRollingTheta();
        (void)crit;
        return std::vector<double>{std::abs(r.theta - ling.theta)/ling.theta,
                                   std::abs(r.theta - pen)/pen, r.theta, double(r.runs)};
    };
    return c;
}

dda::SceneSettings heapSettings()
{
    dda::SceneSettings s;
    s.shape = dda::ParticleShape::sphere;
    s.contact = {1e6, 1e6, 0.5, 0.3};
    return s;
}

//! The heap at rest: settled, velocities zeroed; should stay put.
Case heapRest()
{
    const double d = 0.01;
    auto settled = std::make_shared<dda::World>(heapSettings(), dda::makeHexPile(10, 10, d, 2650));
    {
        dda::ExplicitIntegrator verlet;
        const double dt = verlet.stableStep(*settled);
        for (long k = 0; k < long(0.05/dt); ++k) verlet.step(*settled, dt);
        for (dda::Disc& x : settled->discs) x.vx = x.vy = x.omega = 0.0;
        settled->time = 0.0;
        settled->resetEnergyAccumulators();
        settled->updateEnergy();
    }
    Case c;
    c.dtCrit = dda::explicitCriticalStep(*settled);
    c.run = [=](const std::string& name, double dt) {
        dda::World w = *settled;
        double scale = 0.0;
        const double growth = runWithEnergyGrowth(w, name, dt, 0.01, scale);
        double disp = 0.0;
        for (std::size_t a = 0; a < w.discs.size(); ++a)
            disp = std::max(disp, std::hypot(w.discs[a].x - settled->discs[a].x,
                                             w.discs[a].y - settled->discs[a].y)/d);
        return std::vector<double>{disp, w.energy.kinetic/scale, growth};
    };
    return c;
}

//! The heap from gap 0 (as built) settling under gravity for 0.005 s, against a fine explicit
//! reference (dt = 0.01 dtCrit): largest distance from the reference over the reference's
//! largest settlement, largest energy growth over the scale, final kinetic energy over the scale.
Case heapSettle()
{
    const double d = 0.01, T = 0.005;
    auto start = std::make_shared<dda::World>(heapSettings(), dda::makeHexPile(10, 10, d, 2650));
    auto ref = std::make_shared<dda::World>(*start);
    const double crit = dda::explicitCriticalStep(*start);
    {
        dda::ExplicitIntegrator verlet;
        const double dt = 0.01*crit;
        for (long k = 0; k < long(std::ceil(T/dt - 1e-9)); ++k) verlet.step(*ref, dt);
    }
    double settle = 0.0;
    for (std::size_t a = 0; a < ref->discs.size(); ++a)
        settle = std::max(settle, std::hypot(ref->discs[a].x - start->discs[a].x,
                                             ref->discs[a].y - start->discs[a].y));
    Case c;
    c.dtCrit = crit;
    c.run = [=](const std::string& name, double dt) {
        dda::World w = *start;
        double scale = 0.0;
        const double growth = runWithEnergyGrowth(w, name, dt, T, scale);
        double err = 0.0;
        for (std::size_t a = 0; a < w.discs.size(); ++a)
            err = std::max(err, std::hypot(w.discs[a].x - ref->discs[a].x, w.discs[a].y - ref->discs[a].y));
        return std::vector<double>{err/settle, growth, w.energy.kinetic/scale, settle/d};
    };
    return c;
}

} // namespace

int main(int argc, char** argv)
{
    if (argc < 4)
    {
        std::fprintf(stderr, "usage: workPrecisionBench impact|slideRoll|slope|threshold|heapRest|heapSettle "
                             "explicit|explicitSF1|energyConsistent dtOverCrit [reps] [maxRepSeconds]\n");
        return 2;
    }
    const std::string which = argv[1], name = argv[2];
    const double factor = std::atof(argv[3]);
    const int reps = argc > 4 ? std::atoi(argv[4]) : 3;
    const double maxRep = argc > 5 ? std::atof(argv[5]) : 20.0;

    Case c;
    try
    {
        if (which == "impact") c = impact();
        else if (which == "slideRoll") c = slideRoll();
        else if (which == "slope") c = slope();
        else if (which == "threshold") c = threshold();
        else if (which == "heapRest") c = heapRest();
        else if (which == "heapSettle") c = heapSettle();
        else { std::fprintf(stderr, "unknown case %s\n", which.c_str()); return 2; }
        integratorFor(name);
    }
    catch (const std::exception& e) { std::fprintf(stderr, "%s\n", e.what()); return 2; }

    const double dt = factor*c.dtCrit;
    std::string status = "ok", message;
    std::vector<double> errors;
    double best = INFINITY;
    int done = 0;
    for (int r = 0; r < reps; ++r)
    {
        const double t0 = processCpuSeconds();
        try { errors = c.run(name, dt); }
        catch (const GuardStop& g)
        {
            status = std::string("guard:") + dda::toString(g.verdict.failure);
            message = g.verdict.message;
        }
        catch (const std::exception& e)
        {
            message = e.what();
            status = message.find("exceeds the stable step") != std::string::npos
                  || message.find("above the explicit integrator's stable step") != std::string::npos
                     ? "refused" : "failed";
        }
        const double t = processCpuSeconds() - t0;
        best = std::min(best, t);
        ++done;
        if (status != "ok" || t > maxRep) break;
    }
    std::printf("%-10s %-16s %10.4g %12.5e %-20s %-22s %10.4e %2d", which.c_str(), name.c_str(), factor,
                dt, status.c_str(), status == "refused" ? "-" : defaultGuardVerdict.c_str(), best, done);
    for (double e : errors) std::printf(" %12.5e", e);
    std::printf("\n");
    if (!message.empty()) std::printf("# %s\n", message.c_str());
    return 0;
}
