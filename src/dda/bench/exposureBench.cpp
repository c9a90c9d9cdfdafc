// Benchmark: cost of the coupling's geometry per fluid step, for the plan of
// README "Parallel runs" (when the disc side needs decomposing): Exposure::update on a bed
// of N discs (a hexagonal heap, L layers) and addBedFace for F bed faces over it.
//
//   exposureBench [nPerLayer=1000] [layers=10] [facesPerDisc=4] [repeats=20]
// Prints discs, faces, exposed discs, and microseconds per update / per face pass.

#include "dda/Exposure.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

int main(int argc, char** argv)
{
    const int nPer = argc > 1 ? std::atoi(argv[1]) : 1000;
    const int layers = argc > 2 ? std::atoi(argv[2]) : 10;
    const int fpd = argc > 3 ? std::atoi(argv[3]) : 4;
    const int repeats = argc > 4 ? std::atoi(argv[4]) : 20;
    const double d = 1e-3;

    std::vector<dda::Disc> discs;
    for (int l = 0; l < layers; ++l)
    {
        for (int i = 0; i < nPer; ++i)
        {
            dda::Disc c;
            // slight jitter in height so that the envelope is not degenerate
            c.x = (i + 0.5*(l % 2))*d;
            c.y = l*std::sqrt(3.0)/2*d + 1e-5*d*std::sin(7.0*i + l);
            c.d = d;
            discs.push_back(c);
        }
    }
    dda::Exposure e(0, 1);
    using clock = std::chrono::steady_clock;

    auto t0 = clock::now();
    for (int r = 0; r < repeats; ++r) e.update(discs);
    const double tUpdate = std::chrono::duration<double>(clock::now() - t0).count()/repeats;

    const int nFaces = fpd*nPer;
    const double h = d/fpd;
    std::vector<double> sums(4*discs.size());
    t0 = clock::now();
    for (int r = 0; r < repeats; ++r)
    {
        std::fill(sums.begin(), sums.end(), 0.0);
        for (int f = 0; f < nFaces; ++f)
        {
            dda::addBedFace(e, f*h, (f + 1)*h, h*1e-3, -1e-4, 0, 0, sums);
        }
    }
    const double tFaces = std::chrono::duration<double>(clock::now() - t0).count()/repeats;

    std::printf("discs %zu faces %d exposed %d  update %.1f us  faces %.1f us\n",
                discs.size(), nFaces, e.nExposed(), 1e6*tUpdate, 1e6*tFaces);
    return 0;
}
