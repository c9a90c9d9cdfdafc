// Newton on a stiff frictional heap (EnergyConsistentIntegrator.hpp, stage 4): the hexagonal
// heap of 55 spheres (d = 1 cm, 2650 kg/m^3, base fixed, built at gap 0, kn = kt = 1e10 N/m,
// mu 0.7, undamped) under gravity, at 10 and 100 times the explicit critical step. Counts of
// Newton iterations (never times), the step cuts, the energy budget, and the end state against
// the explicit integrator's over the same simulated time. Measured (2026-12-17): 4.46
// iterations per step at 10x, 3.08 at 100x, no step cut; the heap within 3e-9 d of its start
// and 1e-9 d of the explicit end state, the budget's total constant to 4e-15 of sum W d. The bounds: 1e-6 d (a heap that slides or sinks is far beyond it), 1e-12
// (energy created at a rate the guard would never see in 100 steps).
// The heap of 78 (base row 12) at 100x stalls on whole steps: there the count is of every
// iteration, those of the attempts that were given up included (newtonIterationsTotal). Without
// the restart of a stalled whole step from its pieces (EnergyConsistentIntegrator.hpp, stage 5)
// two steps are cut, 3.98 iterations per step (4.07 without the rescaled start of a cut
// step's pieces, stage 2; 4.48 without that and the stagnation rule); with it (the default)
// both restarts converge and no step is cut, 4.34 per step.
#include "dda/ContactPass.hpp"
#include "dda/EnergyConsistentIntegrator.hpp"
#include "dda/ExplicitIntegrator.hpp"
#include "dda/HexPile.hpp"
#include "dda/World.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace {

constexpr double d = 0.01;

dda::World stiffHeap(int nBase = 10)
{
    dda::SceneSettings s;
    s.shape = dda::ParticleShape::sphere;
    s.gx = 0.0;
    s.gy = -9.81;
    s.contact = {1e10, 1e10, 0.7, 0.0};
    dda::World w(s, dda::makeHexPile(nBase, nBase, d, 2650.0));
    dda::evaluateContacts(w);
    return w;
}

double largestDistance(const dda::World& a, const dda::World& b)
{
    double m = 0.0;
    for (std::size_t i = 0; i < a.discs.size(); ++i)
        m = std::max(m, std::hypot(a.discs[i].x - b.discs[i].x, a.discs[i].y - b.discs[i].y));
    return m;
}

struct HeapRun
{
    double meanIterations = 0.0;
    double meanAllIterations = 0.0;   // with the iterations of the attempts that were cut
    int cutSteps = 0;
    long restartsConverged = 0, restarts = 0;   // whole steps solved again from their pieces
    int cutAfterRestart = 0;       // cut steps whose message says the restart failed
    double stayPut = 0.0;          // largest displacement from the start / d
    double fromExplicit = 0.0;     // largest distance to the explicit end state / d
    double energyGrowth = 0.0;     // largest growth of the budget's total / sum W d
};

HeapRun run(double factor, int steps, int nBase = 10, double chi = 0.0, bool restart = true)
{
    const dda::World start = stiffHeap(nBase);
    const double dt = factor*dda::explicitCriticalStep(start);
    double weightScale = 0.0;   // sum W d of the free grains: the guard's energy scale
    for (const dda::Disc& q : start.discs)
        if (!q.fixed) weightScale += q.mass*9.81*d;
    dda::World w = start;
    dda::ImplicitSettings is;
    is.highFrequencyDissipation = chi;
    dda::EnergyConsistentIntegrator ec(is);
    ec.restartFromPieces(restart);
    HeapRun r;
    long iterations = 0;
    const double e0 = w.energy.total();
    for (int n = 0; n < steps; ++n) {
        const dda::StepReport rep = ec.step(w, dt);
        iterations += rep.newtonIterations;
        r.cutSteps += !rep.message.empty();
        r.cutAfterRestart += rep.message.find("again from the pieces") != std::string::npos;
        r.energyGrowth = std::max(r.energyGrowth, (w.energy.total() - e0)/weightScale);
    }
    r.meanIterations = double(iterations)/steps;
    r.meanAllIterations = double(ec.newtonIterationsTotal())/steps;
    r.restartsConverged = ec.restartsConverged();
    r.restarts = ec.restartsConverged() + ec.restartsFailed();
    r.stayPut = largestDistance(w, start)/d;
    dda::World we = start;
    dda::ExplicitIntegrator ex;
    const long n = long(std::ceil(steps*factor/0.3));
    for (long k = 0; k < n; ++k) ex.step(we, steps*dt/n);
    r.fromExplicit = largestDistance(w, we)/d;
    return r;
}

// Every step converged uncut in at most maxMeanIterations on average, the heap where it was
// and where the explicit integrator leaves it (to 1e-6 d), and no energy made
void expectConvergedAtRest(const HeapRun& r, double maxMeanIterations)
{
    EXPECT_EQ(r.cutSteps, 0);
    EXPECT_LE(r.meanIterations, maxMeanIterations);
    EXPECT_LT(r.stayPut, 1e-6);
    EXPECT_LT(r.fromExplicit, 1e-6);
    EXPECT_LT(r.energyGrowth, 1e-12);
}

} // namespace

TEST(StiffHeapNewton, TenTimesTheCriticalStepConvergesEveryStepInAtMostFiveIterations)
{
    const HeapRun r = run(10.0, 100);
    expectConvergedAtRest(r, 5.0);
}

TEST(StiffHeapNewton, HundredTimesTheCriticalStepConvergesEveryStepInAtMostFiveIterations)
{
    const HeapRun r = run(100.0, 100);
    expectConvergedAtRest(r, 5.0);
}

// The 78-disc heap at 100x: without the restart from the pieces two steps are cut (an attempt
// that stagnates is given up at once); with it those two whole steps converge from their
// pieces' increments and none is cut. Every iteration counted; the heap at rest and where the
// explicit integrator leaves it
TEST(StiffHeapNewton, SeventyEightDiscsAtHundredTimesTheCriticalStepGiveUpStagnatingAttempts)
{
    const HeapRun cut = run(100.0, 100, 12, 0.0, false);
    EXPECT_LE(cut.cutSteps, 2);
    EXPECT_EQ(cut.restarts, 0);
    EXPECT_LE(cut.meanAllIterations, 4.3);
    const HeapRun r = run(100.0, 100, 12);
    EXPECT_EQ(r.cutSteps, 0);
    EXPECT_EQ(r.restartsConverged, cut.cutSteps);
    EXPECT_EQ(r.restarts, r.restartsConverged);
    // the restarts' iterations are on top of the pieces': 3.98 -> 4.34 per step
    EXPECT_LE(r.meanAllIterations, 4.5);
    for (const HeapRun* h : {&cut, &r}) {
        EXPECT_LT(h->stayPut, 1e-6);
        EXPECT_LT(h->fromExplicit, 1e-6);
        EXPECT_LT(h->energyGrowth, 1e-12);
    }
}

// The 325-disc heap (base row 25) at 10x with chi = 0.5, where the whole steps stall at a
// stick/slip kink from free fall in steps 1 - 20 (docs/accuracy.md, "The start of the 325-disc
// heap"): measured (2026-12-17) 7.58 iterations per step with 9 steps cut without the restart
// from the pieces, 6.91 with 2 cut (4 of 6 restarts converged) with it
TEST(StiffHeapNewton, ThreeHundredDiscsRestartedFromTheirPiecesCutFewerSteps)
{
    const HeapRun cut = run(10.0, 100, 25, 0.5, false);
    const HeapRun r = run(10.0, 100, 25, 0.5);
    EXPECT_GE(cut.cutSteps, 8);
    EXPECT_LE(r.cutSteps, 2);
    EXPECT_GE(r.restartsConverged, 4);
    EXPECT_EQ(r.cutSteps, r.restarts - r.restartsConverged);
    EXPECT_EQ(r.cutAfterRestart, r.cutSteps);
    EXPECT_EQ(cut.cutAfterRestart, 0);
    EXPECT_LE(r.meanAllIterations, 7.0);
    EXPECT_LT(r.meanAllIterations, cut.meanAllIterations);
    for (const HeapRun* h : {&cut, &r}) {
        EXPECT_LT(h->stayPut, 1e-6);
        EXPECT_LT(h->fromExplicit, 1e-6);
        EXPECT_LT(h->energyGrowth, 1e-12);
    }
}

// The 78-disc heap with the high-frequency dissipation chi = 0.5 (EnergyConsistentIntegrator.hpp):
// measured (2026-12-17) 2.08 iterations per step at 10x and 1.64 at 100x, every iteration
// counted, no step cut (at chi = 0: 8.08 with a cut step, and 3.98 with two); the heap at rest,
// where the explicit integrator leaves it, and the budget's total never above its start
TEST(StiffHeapNewton, SeventyEightDiscsWithHighFrequencyDissipationConvergeEveryStep)
{
    for (double factor : {10.0, 100.0}) {
        const HeapRun r = run(factor, 100, 12, 0.5);
        EXPECT_EQ(r.cutSteps, 0) << factor;
        EXPECT_LE(r.meanAllIterations, factor < 50.0 ? 2.5 : 2.0) << factor;
        EXPECT_LT(r.stayPut, 1e-6) << factor;
        EXPECT_LT(r.fromExplicit, 1e-6) << factor;
        EXPECT_LT(r.energyGrowth, 1e-12) << factor;
    }
}

// The iterate trace (EnergyConsistentIntegrator::IterateTrace) of the 55-disc heap at 10x from
// gap 0, first 5 steps (none is cut): one row for the start and one per iteration of each step,
// the last row's residual the step's, its closed pairs the contacts the step commits; a flip
// count at least the change of the closed count and of its parity, back flips among the flips,
// lambda in (0, 1]. Tracing does not change the steps: the same positions, bit for bit.
TEST(StiffHeapNewton, IterateTraceCountsTheFlipsOfTheIteratesAndLeavesTheStepsAlone)
{
    const dda::World start = stiffHeap();
    const double dt = 10.0*dda::explicitCriticalStep(start);
    dda::World traced = start, plain = start;
    dda::EnergyConsistentIntegrator ecTraced, ecPlain;
    ecTraced.traceIterates(true);
    std::size_t seen = 0;
    for (int n = 0; n < 5; ++n) {
        const dda::StepReport rep = ecTraced.step(traced, dt);
        ecPlain.step(plain, dt);
        ASSERT_TRUE(rep.message.empty());
        const auto& trace = ecTraced.iterateTrace();
        ASSERT_EQ(trace.size() - seen, std::size_t(rep.newtonIterations) + 1) << n;
        for (std::size_t r = seen; r < trace.size(); ++r) {
            const auto& t = trace[r];
            EXPECT_EQ(t.step, n + 1);
            EXPECT_EQ(t.iteration, int(r - seen));
            if (t.iteration == 0) continue;
            const auto& before = trace[r - 1];
            const int change = std::abs(t.closed - before.closed);
            EXPECT_GE(t.openClose, change);
            EXPECT_EQ((t.openClose - change) % 2, 0);
            EXPECT_LE(t.openCloseBack, t.openClose);
            EXPECT_LE(t.stickSlipBack, t.stickSlip);
            EXPECT_LE(t.stickSlip, t.branch);
            EXPECT_GT(t.lambda, 0.0);
            EXPECT_LE(t.lambda, 1.0);
        }
        EXPECT_EQ(trace.back().residual, rep.residual);
        EXPECT_EQ(std::size_t(trace.back().closed), traced.contacts.size());
        seen = trace.size();
    }
    EXPECT_GT(ecTraced.iterateTrace().front().pairs, 0);
    EXPECT_TRUE(ecPlain.iterateTrace().empty());
    for (std::size_t i = 0; i < start.discs.size(); ++i) {
        EXPECT_EQ(traced.discs[i].x, plain.discs[i].x);
        EXPECT_EQ(traced.discs[i].y, plain.discs[i].y);
        EXPECT_EQ(traced.discs[i].theta, plain.discs[i].theta);
    }
}
