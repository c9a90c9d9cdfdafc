// The pool's pinning (Threads.hpp): thread t on the t-th core of the process's mask when
// the mask has T cores and pinning is on; every thread on the whole mask otherwise.
#include "dda/Error.hpp"
#include "dda/Threads.hpp"

#include <gtest/gtest.h>

#include <pthread.h>
#include <sched.h>

#include <cstdlib>
#include <string>
#include <vector>

namespace {

std::vector<int> coresOf(const cpu_set_t& mask)
{
    std::vector<int> cores;
    for (int c = 0; c < CPU_SETSIZE; ++c)
        if (CPU_ISSET(c, &mask)) cores.push_back(c);
    return cores;
}

//! the cores each thread of a T-thread loop may run on
std::vector<std::vector<int>> masksOnThreads(int T, int* ran)
{
    std::vector<std::vector<int>> masks(T);
    *ran = 0;
    dda::runOnThreads([&](int t, int Tr)
    {
        cpu_set_t mask;
        CPU_ZERO(&mask);
        pthread_getaffinity_np(pthread_self(), sizeof(cpu_set_t), &mask);
        masks[t] = coresOf(mask);
        if (t == 0) *ran = Tr;
    });
    return masks;
}

struct Settings
{
    int threads = dda::threadCount();
    ~Settings()
    {
        dda::setThreadCount(threads);
        dda::setThreadPinning(dda::defaultThreadPinning());
    }
};

std::vector<int> processCores()
{
    cpu_set_t mask;
    CPU_ZERO(&mask);
    sched_getaffinity(0, sizeof(cpu_set_t), &mask);
    return coresOf(mask);
}

} // namespace

TEST(ThreadPinning, EachThreadOnItsOwnCoreOfTheMask)
{
    Settings restore;
    const std::vector<int> cores = processCores();
    if (cores.size() < 2) GTEST_SKIP() << "the process may run on one core only";
    dda::setThreadPinning(true);
    dda::setThreadCount(2);
    int ran = 0;
    const auto masks = masksOnThreads(2, &ran);
    if (ran != 2) GTEST_SKIP() << "the pool was busy: the loop ran on one thread";
    EXPECT_TRUE(dda::threadsPinned());
    for (int t = 0; t < 2; ++t)
        EXPECT_EQ(masks[t], std::vector<int>{cores[t]}) << "thread " << t;

    // pinning off: every thread back on the whole mask
    dda::setThreadPinning(false);
    const auto free = masksOnThreads(2, &ran);
    EXPECT_FALSE(dda::threadsPinned());
    for (int t = 0; t < ran; ++t) EXPECT_EQ(free[t], cores) << "thread " << t;
}

TEST(ThreadPinning, NotWhenTheMaskHasFewerCoresThanThreads)
{
    Settings restore;
    const std::vector<int> cores = processCores();
    const int T = int(cores.size()) + 1;
    dda::setThreadPinning(true);
    dda::setThreadCount(T);
    int ran = 0;
    const auto masks = masksOnThreads(T, &ran);
    if (ran != T) GTEST_SKIP() << "the pool was busy: the loop ran on one thread";
    EXPECT_FALSE(dda::threadsPinned());
    for (int t = 0; t < T; ++t) EXPECT_EQ(masks[t], cores) << "thread " << t;
}

TEST(ThreadPinning, OmpProcBindReadAsOpenMpDoes)
{
    const char* old = std::getenv("OMP_PROC_BIND");
    const std::string saved = old ? old : "";
    unsetenv("OMP_PROC_BIND");
    EXPECT_FALSE(dda::defaultThreadPinning());
    for (const char* on :
         {"true", "TRUE", "close", "spread", "master", "primary", "spread,close"})
    {
        setenv("OMP_PROC_BIND", on, 1);
        EXPECT_TRUE(dda::defaultThreadPinning()) << on;
    }
    for (const char* off : {"false", "False"})
    {
        setenv("OMP_PROC_BIND", off, 1);
        EXPECT_FALSE(dda::defaultThreadPinning()) << off;
    }
    setenv("OMP_PROC_BIND", "sometimes", 1);
    try
    {
        dda::defaultThreadPinning();
        ADD_FAILURE() << "OMP_PROC_BIND=sometimes accepted";
    }
    catch (const dda::Error& e)
    {
        const std::string what = e.what();
        EXPECT_NE(what.find("OMP_PROC_BIND"), std::string::npos) << what;
        EXPECT_NE(what.find("'sometimes'"), std::string::npos) << what;
    }
    if (old) setenv("OMP_PROC_BIND", saved.c_str(), 1);
    else unsetenv("OMP_PROC_BIND");
}

TEST(ThreadPinning, DefaultCountIsTheCoresOfTheMask)
{
    const char* old = std::getenv("OMP_NUM_THREADS");
    const std::string saved = old ? old : "";
    unsetenv("OMP_NUM_THREADS");
    EXPECT_EQ(dda::defaultThreadCount(), int(processCores().size()));
    if (old) setenv("OMP_NUM_THREADS", saved.c_str(), 1);
}
