// Cost of a polygon step against the number of polygons: the bounding-circle cell grid of the
// broad phase (BroadPhase.hpp) against the all-pairs check it replaced.
//
// Scene: N regular polygons (4 to 6 vertices, circumradius R = 1 mm, random orientation, rho
// 2650, cylinder) on a square lattice of spacing 2 R over a floor, gravity -g, kn = kt = 1e6,
// mu 0.5, damping 0.3; every polygon has its 4 lattice neighbours within reach of the bounding
// circles (plus the diagonal ones within the margin), so the narrow phase (libccd) is asked
// about ~4 pairs per polygon, whatever N. The explicit integrator at half its stable step: 5
// steps to warm up, then `steps` steps timed (process CPU time: the machine is shared).
// Output, one line per N and broad phase: N, candidate pairs per polygon, contact points,
// CPU s per step, CPU us per polygon-step; then the least-squares exponent b of
// time per step ~ N^b for each broad phase.
//
//     polygonScalingBench [maxN (default 10000)] [steps (default 10)] [cellGrid|allPairs|both]
//
// Built against dda_polygons (the CMakeLists links it to this bench only).

#include "dda/PolygonBody.hpp"
#include "dda/BroadPhase.hpp"
#include "dda/ExplicitIntegrator.hpp"
#include "dda/EnergyConsistentIntegrator.hpp"
#include "dda/ContactPass.hpp"
#include "dda/World.hpp"
#include "dda/polygons/PolygonCollision.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <random>
#include <string>
#include <vector>


namespace {

constexpr double pi = 3.14159265358979323846;

dda::World lattice(int n, unsigned seed)
{
    const double R = 0.001;
    const int side = int(std::ceil(std::sqrt(double(n))));
    const double spacing = 1.8*R;   // neighbours overlap where their corners meet
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<dda::PolygonBody> polys;
    polys.reserve(std::size_t(n));
    for (int a = 0; a < n; ++a)
    {
        const int ix = a % side, iy = a / side;
        const int vertices = 4 + int(3.0*u(rng));
        polys.push_back(dda::regularPolygon(vertices, R, spacing*ix, R + spacing*iy, 2650, false,
                                            2.0*pi*u(rng)));
    }
    dda::SceneSettings s;
    s.shape = dda::ParticleShape::cylinder;
    s.gx = 0.0; s.gy = -9.81;
    s.contact.kn = 1e6; s.contact.kt = 1e6; s.contact.mu = 0.5; s.contact.normalDamping = 0.3;
    dda::Wall floor;
    floor.x0 = -R; floor.y0 = 0.0; floor.x1 = spacing*side + R; floor.y1 = 0.0; floor.name = "floor";
    return dda::World(s, {}, {floor}, std::move(polys));
}

struct Sample { int n; double perStep, candidatesPerPolygon; std::size_t contacts; };

Sample measure(int n, int steps, bool allPairs)
{
    dda::World scene = lattice(n, 1);
    scene.models.broadPhase = allPairs ? dda::BroadPhaseKind::allPairs : dda::BroadPhaseKind::cellGrid;
    dda::ExplicitIntegrator verlet;
    const double dt = 0.5*verlet.stableStep(scene);
    for (int k = 0; k < 5; ++k) verlet.step(scene, dt);
    const std::clock_t c0 = std::clock();
    for (int k = 0; k < steps; ++k) verlet.step(scene, dt);
    const double cpu = double(std::clock() - c0)/CLOCKS_PER_SEC;
    std::vector<dda::CandidatePair> pairs;
    dda::BroadPhase bp;
    bp.polygonGridPairs(scene.polygons, scene.discs, dda::polygonBroadPhaseMargin(scene), pairs);
    return {n, cpu/steps, double(pairs.size())/n, scene.contacts.size()};
}

double exponent(const std::vector<Sample>& s)
{
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (const Sample& a : s)
    {
        const double x = std::log(double(a.n)), y = std::log(a.perStep);
        sx += x; sy += y; sxx += x*x; sxy += x*y;
    }
    const double m = double(s.size());
    return (m*sxy - sx*sy)/(m*sxx - sx*sx);
}

} // namespace

int main(int argc, char** argv)
{
    dda::registerPolygonContacts();
    const int maxN = argc > 1 ? std::atoi(argv[1]) : 10000;
    const int steps = argc > 2 ? std::atoi(argv[2]) : 10;
    const std::string which = argc > 3 ? argv[3] : "both";
    std::printf("# polygonScalingBench: explicit steps of N polygons on a lattice, %d timed steps each\n", steps);
    std::printf("# %-9s %7s %12s %9s %14s %16s\n", "broad", "N", "pairs/poly", "contacts", "CPU s/step",
                "CPU us/poly-step");
    for (bool allPairs : {false, true})
    {
        if (which != "both" && which != (allPairs ? "allPairs" : "cellGrid")) continue;
        std::vector<Sample> samples;
        for (int n : {100, 300, 1000, 3000, 10000})
        {
            if (n > maxN) break;
            const Sample s = measure(n, steps, allPairs);
            samples.push_back(s);
            std::printf("  %-9s %7d %12.2f %9zu %14.4e %16.2f\n", allPairs ? "allPairs" : "cellGrid", n,
                        s.candidatesPerPolygon, s.contacts, s.perStep, 1e6*s.perStep/n);
            std::fflush(stdout);
        }
        if (samples.size() >= 2)
            std::printf("# %s: time per step ~ N^%.3f (least squares over N = %d ... %d)\n",
                        allPairs ? "allPairs" : "cellGrid", exponent(samples), samples.front().n,
                        samples.back().n);
    }
    return 0;
}
