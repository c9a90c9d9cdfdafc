// Benchmark: a prototype of a leaner explicit step, to measure what the proposals
// of docs/performance.md ("Where the time goes") would buy. NOT the library's integrator:
// the same scheme and law as dda::ExplicitIntegrator + dda::updateContacts on disc-disc
// contacts (velocity Verlet; contact pass at x_{n+1} with v_{n+1/2}; Hookean normal spring +
// c = 2 zeta sqrt(kn m_eff) damping, tangential spring with history and the Coulomb return
// mapping of PenaltyCoulombContact.cpp; lever arms r + g_N/2), restructured as
//   1. a Verlet pair list with skin = broadPhaseMargin d_max, rebuilt (cell grid, history
//      carried over by a merge on the pair key) only when a disc has moved more than half
//      the skin since the last build, instead of the broad phase every step;
//   2. one fused pass per step over the list: gap (sqrt, not hypot), law and the force sum
//      straight into the force arrays (no contact list written and read back);
//   3. structure-of-arrays disc state, inverse masses, weight precomputed;
//   4. no per-step energy budget or stable-step scan (the budget would be summed in the
//      same pass when asked for).
// Walls, buoyancy and external loads are left out (the heap has none).
//
//   leanExplicitBench nBase=44 steps=5000 dt=4e-6 d=0.01 rho=2650 kn=1e6 kt=1e6 mu=0.5
//                     zeta=0.3 out=FILE [rebuildEveryStep=1] [hypot=1]
// rebuildEveryStep=1 rebuilds the pair list every step (as the library's broad phase does)
// and hypot=1 takes the gap with std::hypot (as NarrowPhase.cpp): to price proposals 1 and 3
// one at a time. cap=abs caps the tangential force at mu |f_N| as LIGGGHTS and LAMMPS do
// (f_N with its damping part, so a separating contact keeps friction) instead of the
// library's mu max(f_N, 0): to measure what that difference does to the heap's motion
// (docs/performance.md, "Spurious motion").
// Prints "Loop time of X on 1 procs for N steps with M atoms" (clock around the step loop
// only) and the number of list builds; out= writes "id x y vx vy omega" like
// peerComparisonBench.

#include "BenchCommon.hpp"
#include "dda/HexPile.hpp"
#include "dda/World.hpp"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <map>
#include <string>
#include <vector>

namespace {

using ddabench::processCpuSeconds;
using ddabench::num;

struct Pair
{
    std::uint32_t i, k;
    double gT;      // tangential elongation [m], 0 when not in contact
    double c;       // damping coefficient of the pair [N s/m]
};

struct Lean
{
    // disc state and constants, structure of arrays
    std::vector<double> x, y, vx, vy, w, fx, fy, tq, invM, invI, r, wy;
    std::vector<char> fixed;
    std::vector<double> x0, y0;   // positions at the last list build
    std::vector<Pair> pairs, scratch;
    double kn, kt, mu, zeta, skin, dMax;
    long builds = 0;
    bool rebuildEveryStep = false, useHypot = false;
    bool capAbs = false;   // Coulomb cap mu |f_N| (LIGGGHTS, LAMMPS) instead of mu <f_N>

    // cell grid buffers
    std::vector<std::uint32_t> cellStart, sorted, cellOf;

    void buildList()
    {
        ++builds;
        const std::size_t n = x.size();
        const double cell = dMax + skin;
        double xmin = x[0], xmax = x[0], ymin = y[0], ymax = y[0];
        for (std::size_t a = 1; a < n; ++a)
        {
            xmin = std::min(xmin, x[a]); xmax = std::max(xmax, x[a]);
            ymin = std::min(ymin, y[a]); ymax = std::max(ymax, y[a]);
        }
        const long nx = long((xmax - xmin)/cell) + 1, ny = long((ymax - ymin)/cell) + 1;
        cellStart.assign(std::size_t(nx*ny) + 1, 0);
        cellOf.resize(n);
        sorted.resize(n);
        for (std::size_t a = 0; a < n; ++a)
        {
            const long cx = long((x[a] - xmin)/cell), cy = long((y[a] - ymin)/cell);
            cellOf[a] = std::uint32_t(cy*nx + cx);
            ++cellStart[cellOf[a] + 1];
        }
        for (std::size_t c = 1; c < cellStart.size(); ++c) cellStart[c] += cellStart[c - 1];
        {
            std::vector<std::uint32_t> cur(cellStart.begin(), cellStart.end() - 1);
            for (std::size_t a = 0; a < n; ++a) sorted[cur[cellOf[a]]++] = std::uint32_t(a);
        }
        scratch.clear();
        std::vector<std::uint32_t> nb;
        for (std::size_t a = 0; a < n; ++a)
        {
            const long cx = long((x[a] - xmin)/cell), cy = long((y[a] - ymin)/cell);
            nb.clear();
            for (long dy = -1; dy <= 1; ++dy)
            for (long dx = -1; dx <= 1; ++dx)
            {
                const long qx = cx + dx, qy = cy + dy;
                if (qx < 0 || qy < 0 || qx >= nx || qy >= ny) continue;
                const std::size_t c = std::size_t(qy*nx + qx);
                for (std::uint32_t s = cellStart[c]; s < cellStart[c + 1]; ++s)
                {
                    const std::uint32_t k = sorted[s];
                    if (k <= a || (fixed[a] && fixed[k])) continue;
                    const double reach = r[a] + r[k] + skin;   // box test, as the library's
                    if (std::abs(x[k] - x[a]) < reach && std::abs(y[k] - y[a]) < reach) nb.push_back(k);
                }
            }
            std::sort(nb.begin(), nb.end());
            for (std::uint32_t k : nb)
            {
                // m_eff: m/2 between free discs, the free one's mass against a fixed disc
                const double mi = fixed[a] ? 0.0 : 1.0/invM[a], mk = fixed[k] ? 0.0 : 1.0/invM[k];
                const double meff = (mi > 0 && mk > 0) ? mi*mk/(mi + mk) : mi + mk;
                scratch.push_back({std::uint32_t(a), k, 0.0, 2.0*zeta*std::sqrt(kn*meff)});
            }
        }
        // carry the history over: both lists sorted by (i, k)
        std::size_t o = 0;
        for (Pair& p : scratch)
        {
            while (o < pairs.size() && (pairs[o].i < p.i || (pairs[o].i == p.i && pairs[o].k < p.k))) ++o;
            if (o < pairs.size() && pairs[o].i == p.i && pairs[o].k == p.k) p.gT = pairs[o].gT;
        }
        pairs.swap(scratch);
        x0 = x; y0 = y;
    }

    bool listStale() const
    {
        const double h2 = 0.25*skin*skin;
        for (std::size_t a = 0; a < x.size(); ++a)
        {
            const double dx = x[a] - x0[a], dy = y[a] - y0[a];
            if (dx*dx + dy*dy > h2) return true;
        }
        return false;
    }

    // forces at the current state with the current velocities (v_{n+1/2}); dt for g_T
    void contactPass(double dt)
    {
        const std::size_t n = x.size();
        for (std::size_t a = 0; a < n; ++a) { fx[a] = 0.0; fy[a] = wy[a]; tq[a] = 0.0; }
        for (Pair& p : pairs)
        {
            const std::uint32_t i = p.i, k = p.k;
            const double dx = x[k] - x[i], dy = y[k] - y[i];
            const double rs = r[i] + r[k];
            const double d2 = dx*dx + dy*dy;
            if (d2 >= rs*rs) { p.gT = 0.0; continue; }   // open: history dropped
            const double dist = useHypot ? std::hypot(dx, dy) : std::sqrt(d2);
            const double inv = 1.0/dist;
            const double nx = dx*inv, ny = dy*inv;
            const double gN = dist - rs;
            const double li = r[i] + 0.5*gN, lk = r[k] + 0.5*gN;
            const double dvx = vx[k] - vx[i], dvy = vy[k] - vy[i];
            const double vn = dvx*nx + dvy*ny;
            const double vt = -dvx*ny + dvy*nx - (li*w[i] + lk*w[k]);
            const double fN = -kn*gN - p.c*vn;
            const double trial = p.gT + vt*dt;
            const double cap = capAbs ? mu*std::abs(fN) : mu*std::max(fN, 0.0);
            p.gT = (kt*std::abs(trial) > cap) ? std::copysign(cap/kt, trial) : trial;
            const double fT = kt*p.gT;
            const double fxi = -fN*nx - fT*ny, fyi = -fN*ny + fT*nx;
            fx[i] += fxi; fy[i] += fyi; tq[i] += li*fT;
            fx[k] -= fxi; fy[k] -= fyi; tq[k] += lk*fT;
        }
    }

    void step(double dt)
    {
        const double h = 0.5*dt;
        const std::size_t n = x.size();
        for (std::size_t a = 0; a < n; ++a)
        {
            // invM = invI = 0 for fixed discs: they never move
            vx[a] += h*fx[a]*invM[a];
            vy[a] += h*fy[a]*invM[a];
            w[a]  += h*tq[a]*invI[a];
            x[a]  += dt*vx[a];
            y[a]  += dt*vy[a];
        }
        if (rebuildEveryStep || listStale()) buildList();
        contactPass(dt);
        for (std::size_t a = 0; a < n; ++a)
        {
            vx[a] += h*fx[a]*invM[a];
            vy[a] += h*fy[a]*invM[a];
            w[a]  += h*tq[a]*invI[a];
        }
    }
};

} // namespace

int main(int argc, char** argv)
{
    const auto args = ddabench::parseArgs(argc, argv, "leanExplicitBench");
    const int nBase = int(num(args, "nBase", 44));
    const long steps = long(num(args, "steps", 5000));
    const double dt = num(args, "dt", 4e-6);
    const double d = num(args, "d", 0.01), rho = num(args, "rho", 2650);

    // set-up through the library: masses and inertias of its sphere shape
    dda::SceneSettings s;
    s.shape = dda::ParticleShape::sphere;
    s.gy = -9.81;
    s.contact = {num(args, "kn", 1e6), num(args, "kt", 1e6), num(args, "mu", 0.5), num(args, "zeta", 0.3)};
    const dda::World world(s, dda::makeHexPile(nBase, nBase, d, rho));

    Lean L;
    L.kn = s.contact.kn; L.kt = s.contact.kt; L.mu = s.contact.mu; L.zeta = s.contact.normalDamping;
    L.dMax = world.largestDiameter;
    L.rebuildEveryStep = num(args, "rebuildEveryStep", 0) != 0;
    L.useHypot = num(args, "hypot", 0) != 0;
    L.capAbs = args.count("cap") && args.at("cap") == "abs";
    L.skin = s.broadPhaseMargin*world.largestDiameter;
    const std::size_t n = world.discs.size();
    for (auto* v : {&L.x, &L.y, &L.vx, &L.vy, &L.w, &L.fx, &L.fy, &L.tq, &L.invM, &L.invI, &L.r, &L.wy})
        v->assign(n, 0.0);
    L.fixed.assign(n, 0);
    for (std::size_t a = 0; a < n; ++a)
    {
        const dda::Disc& q = world.discs[a];
        L.x[a] = q.x; L.y[a] = q.y; L.r[a] = q.radius();
        L.fixed[a] = q.fixed;
        L.invM[a] = q.fixed ? 0.0 : 1.0/q.mass;
        L.invI[a] = q.fixed ? 0.0 : 1.0/q.inertia;
        L.wy[a] = world.weightY(q);
    }
    // set-up, outside the clock (as the library's evaluateContacts): list and F_0
    L.buildList();
    L.contactPass(0.0);

    const double c0 = processCpuSeconds();
    const auto t0 = std::chrono::steady_clock::now();
    for (long k = 0; k < steps; ++k) L.step(dt);
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double cpuSecs = processCpuSeconds() - c0;

    std::printf("Loop time of %.6g on 1 procs for %ld steps with %zu atoms\n", secs, steps, n);
    std::printf("Loop CPU time %.6g s\n", cpuSecs);
    std::printf("list builds %ld (incl. set-up), pairs %zu\n", L.builds, L.pairs.size());
    if (args.count("out"))
    {
        std::FILE* f = std::fopen(args.at("out").c_str(), "w");
        if (!f) { std::perror(args.at("out").c_str()); return 1; }
        std::fprintf(f, "# id x y vx vy omega\n");
        for (std::size_t a = 0; a < n; ++a)
            std::fprintf(f, "%zu %.17g %.17g %.17g %.17g %.17g\n", a + 1, L.x[a], L.y[a], L.vx[a], L.vy[a], L.w[a]);
        std::fclose(f);
    }
    return 0;
}
