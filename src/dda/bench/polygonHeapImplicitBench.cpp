// Cost of the energy-consistent step on a small polygon heap: Newton iterations per step and
// CPU time per step.
//
// Scene: 30 regular polygons (4 to 6 vertices, circumradius R = 1 mm, random orientation, rho
// 2650, cylinder) on a 6 x 5 lattice of spacing 2.1 R (apart at the start) in a box (floor and
// two side walls), gravity -g, kn = kt = 1e6, mu 0.5, damping 0.3, settled into a heap by the
// explicit integrator (0.15 s at half its stable step, the same for every run). Then
// energyConsistent at ratio times the explicit critical step, `steps` steps (default 40).
// Output per ratio: steps, Newton iterations per step, cut steps, contact points at the end,
// the heap's mean height change [m], process CPU s per step (the machine is shared: CPU time);
// a run that stops (Newton fails also on the cut steps) says where and why.
//
//     polygonHeapImplicitBench [steps] [ratio ... (default 2 10)]
//
// Built against dda_polygons (the CMakeLists links it to this bench only).

#include "dda/EnergyConsistentIntegrator.hpp"
#include "dda/Error.hpp"
#include "dda/ExplicitIntegrator.hpp"
#include "dda/PolygonBody.hpp"
#include "dda/World.hpp"
#include "dda/polygons/PolygonCollision.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <random>
#include <string>
#include <vector>

namespace {

constexpr double pi = 3.14159265358979323846;

dda::World heap()
{
    const double R = 0.001, spacing = 2.1*R;
    const int columns = 6, rows = 5;
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<dda::PolygonBody> polys;
    for (int a = 0; a < columns*rows; ++a)
    {
        const int ix = a % columns, iy = a / columns;
        const int vertices = 4 + int(3.0*u(rng));
        polys.push_back(dda::regularPolygon(vertices, R, spacing*(ix + 0.5) + 0.1*R*iy,
                                            1.05*R + spacing*iy, 2650, false, 2.0*pi*u(rng)));
    }
    dda::SceneSettings s;
    s.shape = dda::ParticleShape::cylinder;
    s.gx = 0.0; s.gy = -9.81;
    s.contact.kn = 1e6; s.contact.kt = 1e6; s.contact.mu = 0.5; s.contact.normalDamping = 0.3;
    const double width = spacing*columns;
    auto wall = [](double x0, double y0, double x1, double y1, const char* name) {
        dda::Wall w;
        w.x0 = x0; w.y0 = y0; w.x1 = x1; w.y1 = y1; w.name = name;
        return w;
    };
    return dda::World(s, {}, {wall(0, 0, width, 0, "floor"), wall(0, 0, 0, 0.02, "left"),
                              wall(width, 0, width, 0.02, "right")}, std::move(polys));
}

} // namespace

int main(int argc, char** argv)
{
    dda::registerPolygonContacts();
    const long steps = argc > 1 ? std::atol(argv[1]) : 40;
    std::vector<double> ratios;
    for (int a = 2; a < argc; ++a) ratios.push_back(std::atof(argv[a]));
    if (ratios.empty()) ratios = {2.0, 10.0};
    dda::World settled = heap();
    {
        dda::ExplicitIntegrator verlet;
        const double h = 0.5*verlet.stableStep(settled);
        for (long k = 0; k < std::lround(0.15/h); ++k) verlet.step(settled, h);
    }
    auto meanY = [](const dda::World& w) {
        double y = 0.0;
        for (const dda::PolygonBody& p : w.polygons) y += p.y;
        return y/double(w.polygons.size());
    };
    std::printf("# polygonHeapImplicitBench: a heap of 30 polygons in a box, energyConsistent\n");
    std::printf("# %8s %7s %10s %6s %9s %12s %12s\n", "dt/dtCrit", "steps", "it/step", "cuts",
                "contacts", "dy mean [m]", "CPU s/step");
    for (double ratio : ratios)
    {
        dda::World scene = settled;
        const double dt = ratio*dda::explicitCriticalStep(scene);
        dda::EnergyConsistentIntegrator ec;
        long iterations = 0, cuts = 0, done = 0;
        std::string failure;
        const std::clock_t c0 = std::clock();
        try
        {
            for (; done < steps; ++done)
            {
                const dda::StepReport r = ec.step(scene, dt);
                iterations += r.newtonIterations;
                if (!r.message.empty()) ++cuts;
            }
        }
        catch (const dda::Error& e) { failure = e.what(); }
        const double cpu = double(std::clock() - c0)/CLOCKS_PER_SEC;
        const long n = std::max(done, 1L);
        std::printf("  %8.1f %7ld %10.2f %6ld %9zu %12.3e %12.4e\n", ratio, done,
                    double(iterations)/n, cuts, scene.contacts.size(),
                    meanY(scene) - meanY(settled), cpu/n);
        if (!failure.empty())
            std::printf("# dt/dtCrit %.1f: stopped in step %ld of %ld: %s\n", ratio, done + 1, steps,
                        failure.c_str());
        std::fflush(stdout);
    }
    return 0;
}
