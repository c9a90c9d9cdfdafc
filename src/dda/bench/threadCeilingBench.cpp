// Benchmark: what two threads can give on this machine, with the library's own pool
// (dda/Threads.hpp): the ceiling against which the explicit step's speed-up on T threads is
// read (docs/performance.md, "Threads").
//
// Three kernels, each run on 1 and on T threads (interleaved, reps times, the fastest wall
// time kept), each thread taking a contiguous run of fixed blocks as the step does:
//   compute  square roots and products on registers (no memory traffic): what the cores give
//   step     the explicit step's memory pattern at its size: records of 64 bytes (one cache
//            line, as the step's per-disc state) over `mib` MiB, per step three sweeps
//            separated by a ThreadBarrier inside one parallel region (the step's stages:
//            read 8 doubles, write 4 of them back), `steps` steps
//   memory   the same sweeps over `bigMib` MiB (far beyond the caches): the memory bandwidth
// Arguments (key=value): threads=2 steps=2000 mib=8 bigMib=1024 bigSteps=10 reps=3 pin=0
// (pin=1: the pool's threads pinned to cores, as with OMP_PROC_BIND=true)
// touch=threads (or serial: the arrays written by thread 0 alone before the runs, not each
// thread's share by that thread).
// Default mib = 8: the 20,100-disc heap's step arrays (world.discs 2.4 MB, the step's disc
// state 1.3 MB, the 49,000-odd pairs 2.0 MB, the per-disc constants, loads and forces 1.9 MB,
// on T > 1 the pairs' force slots 1.6 MB).

#include "BenchCommon.hpp"
#include "dda/Threads.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <string>
#include <vector>

namespace {

using ddabench::num;
using ddabench::parseArgs;
using ddabench::processCpuSeconds;

struct alignas(64) Record { double v[8]; };

struct Timing { double wall, cpu, check; };

double wallSeconds()
{
    using clock = std::chrono::steady_clock;
    return std::chrono::duration<double>(clock::now().time_since_epoch()).count();
}

constexpr std::size_t computeBlock = 4096, recordBlock = 512;

// compute: per item 8 dependent square roots; the items of a block are independent, so the
// square roots of neighbouring items overlap as the contact pass's do
Timing compute(std::size_t items)
{
    const std::size_t blocks = dda::blocksFor(items, computeBlock);
    std::vector<double> sums(blocks, 0.0);
    const double c0 = processCpuSeconds(), w0 = wallSeconds();
    dda::runOnThreads([&](int t, int T)
    {
        const auto share = dda::shareOf(blocks, t, T);
        for (std::size_t b = share.first; b < share.second; ++b)
        {
            double s = 0.0;
            const std::size_t i1 = std::min(items, (b + 1)*computeBlock);
            for (std::size_t i = b*computeBlock; i < i1; ++i)
            {
                double x = 1e-6*double(i);
                for (int r = 0; r < 8; ++r) x = std::sqrt(0.5*x*x + 1.0);
                s += x;
            }
            sums[b] = s;
        }
    });
    const double w1 = wallSeconds(), c1 = processCpuSeconds();
    double check = 0.0;
    for (double s : sums) check += s;
    return {w1 - w0, c1 - c0, check};
}

// the step's pattern: per step, three sweeps over every record, a barrier between them
Timing sweeps(std::vector<Record>& records, long steps)
{
    const std::size_t n = records.size();
    const std::size_t blocks = dda::blocksFor(n, recordBlock);
    dda::ThreadBarrier barrier;
    const double c0 = processCpuSeconds(), w0 = wallSeconds();
    for (long s = 0; s < steps; ++s)
    {
        dda::runOnThreads([&](int t, int T)
        {
            const auto share = dda::shareOf(blocks, t, T);
            const std::size_t a0 = share.first*recordBlock;
            const std::size_t a1 = std::min(n, share.second*recordBlock);
            Record* r = records.data();
            for (int stage = 0; stage < 3; ++stage)
            {
                for (std::size_t a = a0; a < a1; ++a)
                {
                    double* v = r[a].v;
                    // (a kick and a drift: v += h f, x += dt v, on the record's own doubles)
                    v[2] += 1e-9*v[6];
                    v[3] += 1e-9*v[7];
                    v[0] += 1e-9*v[2] + 1e-12*v[4];
                    v[1] += 1e-9*v[3] + 1e-12*v[5];
                }
                if (stage < 2) barrier.wait(T);
            }
        });
    }
    const double w1 = wallSeconds(), c1 = processCpuSeconds();
    double check = 0.0;
    for (std::size_t a = 0; a < n; a += 97) check += records[a].v[0];
    return {w1 - w0, c1 - c0, check};
}

void fill(std::vector<Record>& records, bool byThreads)
{
    const std::size_t n = records.size();
    const std::size_t blocks = dda::blocksFor(n, recordBlock);
    auto part = [&](int t, int T)
    {
        const auto share = dda::shareOf(blocks, t, T);
        const std::size_t a1 = std::min(n, share.second*recordBlock);
        for (std::size_t a = share.first*recordBlock; a < a1; ++a)
            for (int k = 0; k < 8; ++k) records[a].v[k] = 1e-3*double(k + 1) + 1e-9*double(a);
    };
    if (byThreads) dda::runOnThreads(part);
    else part(0, 1);
}

struct Best { Timing one{1e300, 0, 0}, many{1e300, 0, 0}; };

void keep(Timing& best, const Timing& t) { if (t.wall < best.wall) best = t; }

void report(const char* what, const Best& b, int T, double perStep, const char* unit)
{
    std::printf("%-8s T=1 wall %.4f s cpu %.4f s | T=%d wall %.4f s cpu %.4f s | speed-up %.3fx"
                " | %s T=1 %.3g, T=%d %.3g\n",
                what, b.one.wall, b.one.cpu, T, b.many.wall, b.many.cpu,
                b.one.wall/b.many.wall, unit, perStep/b.one.wall, T, perStep/b.many.wall);
    if (b.one.check != b.many.check)
        std::printf("%-8s results differ between T=1 and T=%d (%.17g, %.17g)\n", what, T,
                    b.one.check, b.many.check);
}

} // namespace

int main(int argc, char** argv)
{
    const auto args = parseArgs(argc, argv, "threadCeilingBench");
    const int T = int(num(args, "threads", 2));
    const long steps = long(num(args, "steps", 2000));
    const double mib = num(args, "mib", 8), bigMib = num(args, "bigMib", 1024);
    const long bigSteps = long(num(args, "bigSteps", 10));
    const int reps = int(num(args, "reps", 3));
    const bool pin = num(args, "pin", 0) != 0;
    const auto touchArg = args.find("touch");
    const bool byThreads = touchArg == args.end() || touchArg->second != "serial";
    dda::setThreadPinning(pin);

    const std::size_t items = std::size_t(1) << 23;
    std::vector<Record> small(std::size_t(mib*1048576.0/sizeof(Record)));
    std::vector<Record> big(std::size_t(bigMib*1048576.0/sizeof(Record)));
    Best c, s, m;
    for (int rep = 0; rep < reps; ++rep)
    {
        for (int threads : {1, T})
        {
            dda::setThreadCount(threads);
            fill(small, byThreads);
            fill(big, byThreads);
            const Timing tc = compute(items);
            const Timing ts = sweeps(small, steps);
            const Timing tm = sweeps(big, bigSteps);
            keep(threads == 1 ? c.one : c.many, tc);
            keep(threads == 1 ? s.one : s.many, ts);
            keep(threads == 1 ? m.one : m.many, tm);
        }
    }
    std::printf("threads %d, pinned %s (asked %s), first touch by %s, best of %d\n", T,
                dda::threadsPinned() ? "yes" : "no", pin ? "yes" : "no",
                byThreads ? "each thread" : "thread 0", reps);
    report("compute", c, T, 8.0*double(items), "square roots/s");
    const double bytesSmall = 3.0*double(small.size()*sizeof(Record))*double(steps);
    const double bytesBig = 3.0*double(big.size()*sizeof(Record))*double(bigSteps);
    std::printf("(step: %.1f MiB, %ld steps; memory: %.0f MiB, %ld steps; GB/s = record bytes"
                " swept)\n", mib, steps, bigMib, bigSteps);
    report("step", s, T, 1e-9*bytesSmall, "GB/s");
    report("memory", m, T, 1e-9*bytesBig, "GB/s");
    return 0;
}
