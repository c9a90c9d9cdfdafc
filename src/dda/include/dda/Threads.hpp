#pragma once
// The library's threads: one pool of std::thread workers, created at the first parallel
// loop and kept, that runs a body on T threads (the caller is thread 0) and returns when all
// are done.
//
// Why std::thread and not OpenMP: libdda.a is linked into every OpenFOAM library and
// application of the project; OpenMP would need -fopenmp (libgomp) on every one of those
// links, std::thread needs nothing beyond the C library (glibc >= 2.34 has pthreads in it).
//
// Determinism: a body gets (t, T) and picks its own share. The callers split their work into
// fixed-size blocks whose size does not depend on T (blocksFor/blockRange below), give each
// thread a contiguous run of whole blocks, and sum each block on its own and then the blocks
// in order on one thread: every sum is then the same for every T, to the bit. No atomics on
// doubles anywhere.
//
// T: setThreadCount(T); at start-up T = defaultThreadCount(), which is OMP_NUM_THREADS when
// set (its first entry, like OpenMP), else the cores available (the process's affinity mask,
// sched_getaffinity: `taskset -c 1` gives 1). A parallel run of the OpenFOAM adapter sets 1
// per rank. A body that itself calls runOnThreads (nested), or a call made while another
// thread runs the pool, runs on the calling thread alone (T = 1): same results, no
// dead-lock.
//
// Pinning (asked for with OMP_PROC_BIND, as OpenMP's; off by default, as libgomp's): on
// T > 1 threads the pool binds thread t (the caller is 0) to the t-th core of the process's
// affinity mask (as it was at the first parallel loop), so that the threads neither share a
// core nor migrate between the stages of a step. Only when the mask has at least T cores
// (`taskset -c 1` with T = 2: no pinning); a parallel run of the OpenFOAM adapter never pins
// (its ranks share the cores, and their masks are the MPI launcher's business). Off by
// default because on a machine that other processes load a pinned thread waits for its own
// core while the other is free: the 20,100-disc bench on 2 threads at load 2 took 4.2 - 5.9 s
// pinned against 2.3 - 3.4 s not (docs/performance.md, "Threads").
// A loop that runs on one thread changes no pin (a small loop of a pinned run must not
// cost two system calls); a loop on several threads with pinning off, or on more threads
// than the mask has cores, gives every thread the whole mask back.

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <mutex>
#include <cstddef>
#include <type_traits>
#include <utility>

namespace dda {

//! Threads the parallel loops use (>= 1).
int threadCount();

//! Sets it; T must be >= 1 (throws dda::Error). The pool grows on its next use.
void setThreadCount(int T);

//! OMP_NUM_THREADS's first entry when set (throws dda::Error naming the variable and its
//! value when that is not a positive integer), else the cores of the process's affinity
//! mask (std::thread::hardware_concurrency when it cannot be read, 1 when unknown).
int defaultThreadCount();

//! Whether the pool pins its threads (above): OMP_PROC_BIND unset or false -> false; true,
//! close, spread, master, primary -> true (throws dda::Error naming the variable and its
//! value otherwise).
bool defaultThreadPinning();

//! Turns pinning on or off for the following parallel loops (at start-up
//! defaultThreadPinning()).
void setThreadPinning(bool pin);

//! Whether the last parallel loop on more than one thread ran with its threads pinned.
bool threadsPinned();

namespace detail {
void runOnThreads(void (*body)(void* context, int t, int T), void* context, int T);
}

//! The fewest discs per thread of an explicit disc step (ExplicitIntegrator) and of the broad
//! phase's disc queries: a step of n discs runs on at most n/N threads (at least 1). Below
//! it a second thread loses: a step of 1,035 discs takes ~45 us on one thread, not much more
//! than the three hand-overs per step cost when a waiting thread has to be woken. Measured
//! on a quiet 2-vCPU VM (docs/performance.md, "Threads that never lose"): 2 threads were
//! 0.71x one at 1,035 discs, 1.11x at 5,050, 1.52x at 20,100; the crossover, ~3,300 discs,
//! is below 2 x 2,048, so a scene of up to 4,095 discs runs on one thread whatever
//! OMP_NUM_THREADS says (the result is the same for every T anyway).
constexpr std::size_t measuredDiscsPerThread = 2048;

//! N for the following steps (at start-up defaultDiscsPerThread()).
std::size_t discsPerThread();

//! DDA_DISCS_PER_THREAD when set (throws dda::Error naming the variable and its value when
//! that is not a positive integer), else measuredDiscsPerThread. (To measure the crossover,
//! or to run a small scene on several threads, as the tests of the threads do.)
std::size_t defaultDiscsPerThread();

//! Sets N (>= 1; throws dda::Error otherwise).
void setDiscsPerThread(std::size_t n);

//! Runs body(t, T) for t = 0 .. T-1 on T = threadCount() threads (body(0, 1) alone when
//! T = 1); returns when all have returned. An exception in any body is rethrown here (the
//! first one, by t). With items and grain: at most items/grain threads (at least 1), so that
//! a small loop does not pay for the hand-over (a few microseconds) more than it gains.
template<class Body>
void runOnThreads(Body&& body, std::size_t items = 0, std::size_t grain = 0)
{
    int T = threadCount();
    if (grain > 0 && items/grain < std::size_t(T)) T = std::max<int>(1, int(items/grain));
    using B = std::remove_reference_t<Body>;
    auto call = [](void* context, int t, int T) { (*static_cast<B*>(context))(t, T); };
    detail::runOnThreads(call, const_cast<void*>(static_cast<const void*>(&body)), T);
}

//! The stages of one parallel region: inside a runOnThreads body, wait(T) returns on each of
//! the T threads once all T have called it (what each wrote before is then visible to all).
//! Waiting spins briefly, then sleeps. Every thread of the body must reach every wait:
//! nothing between two waits may throw.
class ThreadBarrier
{
public:
    void wait(int T);
private:
    std::atomic<int> arrived_{0};
    std::atomic<unsigned> generation_{0};
    std::mutex mutex_;
    std::condition_variable wake_;
};

//! Number of blocks of `block` items covering n items.
inline std::size_t blocksFor(std::size_t n, std::size_t block) { return (n + block - 1)/block; }

//! Thread t's contiguous share [first, last) of `count` items (blocks), of T threads.
inline std::pair<std::size_t, std::size_t> shareOf(std::size_t count, int t, int T)
{
    return {count*std::size_t(t)/std::size_t(T), count*std::size_t(t + 1)/std::size_t(T)};
}

} // namespace dda
