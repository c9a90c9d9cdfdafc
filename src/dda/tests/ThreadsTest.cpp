// The explicit step on T threads gives the same numbers, to the bit, for every T: the pairs'
// forces are gathered per disc in the serial order and the step's sums are formed over blocks
// whose size does not depend on T (Threads.hpp, ExplicitIntegrator.hpp).
#include "TestScenes.hpp"
#include "dda/Error.hpp"
#include "dda/Exposure.hpp"
#include "dda/HexPile.hpp"
#include "dda/Threads.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <functional>
#include <initializer_list>
#include <string>

using namespace ddaTest;

namespace {

//! Sets the library's thread count for one scope and puts the old one back.
//! T threads, and a step on several of them from 512 discs a thread on (the 2016-disc heap
//! below would otherwise run on one: Threads.hpp, discsPerThread)
struct ThreadCount
{
    int old;
    std::size_t oldDiscs;
    explicit ThreadCount(int T) : old(dda::threadCount()), oldDiscs(dda::discsPerThread())
    {
        dda::setThreadCount(T);
        dda::setDiscsPerThread(512);
    }
    ~ThreadCount() { dda::setThreadCount(old); dda::setDiscsPerThread(oldDiscs); }
};

//! A heap of 2016 free discs (base 63) on a floor between two side walls, with friction
//! and damping, under tilted gravity, its discs started with a pattern of velocities: it
//! slides, rolls and settles; contacts open and close and the pair list is rebuilt.
dda::World settlingHeap(bool periodic)
{
    dda::SceneSettings s;
    s.shape = dda::ParticleShape::cylinder;
    s.gx = 2.0;
    s.gy = -9.81;
    s.contact = {1e5, 8e4, 0.5, 0.3};
    const double d = 0.01;
    std::vector<dda::Disc> discs = dda::makeHexPile(63, 63, d, 2650, false);
    for (std::size_t a = 0; a < discs.size(); ++a)
    {
        discs[a].vx = 0.02*double(int(a % 7) - 3);
        discs[a].vy = -0.03*double(a % 5);
        discs[a].omega = 0.5*double(int(a % 3) - 1);
    }
    std::vector<dda::Wall> walls = {wall(-0.2, 0.0, 0.9, 0.0)};
    if (periodic) s.period = dda::Period{-0.2, 1.1};
    else
    {
        walls.push_back(wall(-0.02, 0.0, -0.02, 0.7));
        walls.push_back(wall(0.65, 0.7, 0.65, 0.0));
    }
    return dda::World(s, discs, walls);
}

//! The settling heap after `steps` explicit steps on T threads.
dda::World runOnThreads(int T, bool periodic, long steps, long* builds)
{
    ThreadCount threads(T);
    dda::World world = settlingHeap(periodic);
    dda::ExplicitIntegrator verlet;
    const double dt = 0.9*verlet.stableStep(world);
    run(world, verlet, dt, steps);
    *builds = verlet.pairListBuilds();
    return world;
}

//! A triangular pile of base 120 (7,260 discs, its base row fixed) set down in touch, after
//! 300 explicit steps on T threads: it compresses under its weight on one pair list, the
//! touching pairs growing most in its lower rows, the first pairs of the list (the splits
//! of the pass between the threads redone on that list)
dda::World compressingPile(int T, long* builds, long* splits)
{
    ThreadCount threads(T);
    dda::SceneSettings s;
    s.shape = dda::ParticleShape::sphere;
    s.gy = -9.81;
    s.contact = {1e6, 1e6, 0.5, 0.3};
    dda::World world(s, dda::makeHexPile(120, 120, 0.01, 2650));
    dda::ExplicitIntegrator verlet;
    run(world, verlet, 0.8*verlet.stableStep(world), 300);
    *builds = verlet.pairListBuilds();
    *splits = verlet.passSplits();
    return world;
}

void expectBitIdentical(const dda::World& a, const dda::World& b, int T)
{
    ASSERT_EQ(a.discs.size(), b.discs.size());
    int differing = 0;
    for (std::size_t d = 0; d < a.discs.size(); ++d)
    {
        const dda::Disc &p = a.discs[d], &q = b.discs[d];
        differing += p.x != q.x || p.y != q.y || p.theta != q.theta || p.vx != q.vx
                  || p.vy != q.vy || p.omega != q.omega;
    }
    EXPECT_EQ(differing, 0) << "discs whose state differs on " << T << " threads";
    ASSERT_EQ(a.contacts.size(), b.contacts.size()) << T << " threads";
    int contactsDiffering = 0;
    for (std::size_t c = 0; c < a.contacts.size(); ++c)
    {
        const dda::Contact &p = a.contacts.contacts[c], &q = b.contacts.contacts[c];
        contactsDiffering += p.key() != q.key() || p.gN != q.gN || p.gT != q.gT
                          || p.fN != q.fN || p.fT != q.fT || p.nx != q.nx || p.ny != q.ny;
    }
    EXPECT_EQ(contactsDiffering, 0) << "contacts that differ on " << T << " threads";
    const dda::EnergyBudget &e = a.energy, &f = b.energy;
    EXPECT_EQ(e.kinetic, f.kinetic) << T << " threads";
    EXPECT_EQ(e.gravitational, f.gravitational) << T << " threads";
    EXPECT_EQ(e.elasticNormal, f.elasticNormal) << T << " threads";
    EXPECT_EQ(e.elasticTangential, f.elasticTangential) << T << " threads";
    EXPECT_EQ(e.dissipatedFriction, f.dissipatedFriction) << T << " threads";
    EXPECT_EQ(e.dissipatedDamping, f.dissipatedDamping) << T << " threads";
    EXPECT_EQ(e.externalWork, f.externalWork) << T << " threads";
    EXPECT_EQ(a.diagnostics.largestOverlapRatio, b.diagnostics.largestOverlapRatio);
}

void expectSameOnEveryThreadCount(bool periodic)
{
    const long steps = 400;
    long builds1 = 0;
    const dda::World one = runOnThreads(1, periodic, steps, &builds1);
    // the scene does what the test needs: motion, a pair list rebuilt, contacts, a budget
    EXPECT_GT(builds1, 2);
    EXPECT_GT(one.contacts.size(), 3000u);
    EXPECT_GT(one.energy.dissipatedFriction, 0.0);
    EXPECT_GT(one.energy.dissipatedDamping, 0.0);
    EXPECT_GT(one.energy.kinetic, 0.0);
    for (int T : {2, 3})
    {
        long builds = 0;
        const dda::World many = runOnThreads(T, periodic, steps, &builds);
        EXPECT_EQ(builds, builds1);
        expectBitIdentical(one, many, T);
    }
}


//! Each bad value of the environment variable is refused by read() with a dda::Error that
//! quotes it.
void expectRefusedNamingTheValue(const char* variable, std::initializer_list<const char*> bad,
                                 const std::function<void()>& read)
{
    for (const char* value : bad)
    {
        setenv(variable, value, 1);
        try
        {
            read();
            ADD_FAILURE() << variable << "=" << value << " accepted";
        }
        catch (const dda::Error& e)
        {
            EXPECT_NE(std::string(e.what()).find(std::string("'") + value + "'"),
                      std::string::npos) << e.what();
        }
    }
}

} // namespace

TEST(Threads, ExplicitHeapIsBitIdenticalOnOneTwoAndThreeThreads)
{
    expectSameOnEveryThreadCount(false);
}

TEST(Threads, PeriodicExplicitHeapIsBitIdenticalOnOneTwoAndThreeThreads)
{
    expectSameOnEveryThreadCount(true);
}

TEST(Threads, PassSplitAgainAsThePileCompressesIsBitIdentical)
{
    long builds1 = 0, splits1 = 0;
    const dda::World one = compressingPile(1, &builds1, &splits1);
    EXPECT_EQ(builds1, 1);   // (the first step's)
    EXPECT_EQ(splits1, 0);
    for (int T : {2, 3})
    {
        long builds = 0, splits = 0;
        const dda::World many = compressingPile(T, &builds, &splits);
        EXPECT_EQ(builds, 1);
        // the lower rows' new contacts made the first split uneven: the blocks of pairs were
        // given to the threads again, which changes no sum
        EXPECT_GT(splits, 0) << T << " threads";
        expectBitIdentical(one, many, T);
    }
}

TEST(Threads, CountComesFromOmpNumThreads)
{
    const char* old = std::getenv("OMP_NUM_THREADS");
    const std::string saved = old ? old : "";
    setenv("OMP_NUM_THREADS", "3", 1);
    EXPECT_EQ(dda::defaultThreadCount(), 3);
    setenv("OMP_NUM_THREADS", "2,1", 1);   // OpenMP's nested list: its first entry
    EXPECT_EQ(dda::defaultThreadCount(), 2);
    expectRefusedNamingTheValue("OMP_NUM_THREADS", {"0", "-2", "two", "2x"},
                                [] { dda::defaultThreadCount(); });
    unsetenv("OMP_NUM_THREADS");
    EXPECT_GE(dda::defaultThreadCount(), 1);
    if (old) setenv("OMP_NUM_THREADS", saved.c_str(), 1);
    EXPECT_THROW(dda::setThreadCount(0), dda::Error);
}

TEST(Threads, DiscsPerThreadComeFromTheMeasurementOrTheEnvironment)
{
    const char* old = std::getenv("DDA_DISCS_PER_THREAD");
    const std::string saved = old ? old : "";
    unsetenv("DDA_DISCS_PER_THREAD");
    EXPECT_EQ(dda::defaultDiscsPerThread(), dda::measuredDiscsPerThread);
    setenv("DDA_DISCS_PER_THREAD", "256", 1);
    EXPECT_EQ(dda::defaultDiscsPerThread(), 256u);
    expectRefusedNamingTheValue("DDA_DISCS_PER_THREAD", {"0", "-5", "many", "12k"},
                                [] { dda::defaultDiscsPerThread(); });
    if (old) setenv("DDA_DISCS_PER_THREAD", saved.c_str(), 1);
    else unsetenv("DDA_DISCS_PER_THREAD");
    EXPECT_THROW(dda::setDiscsPerThread(0), dda::Error);
}

TEST(Threads, EveryThreadRunsItsShareOnce)
{
    ThreadCount threads(3);
    std::vector<int> seen(3, 0);
    int reportedT = 0;
    dda::runOnThreads([&](int t, int T) { ++seen[t]; if (t == 0) reportedT = T; });
    EXPECT_EQ(reportedT, 3);
    EXPECT_EQ(seen, std::vector<int>({1, 1, 1}));
    // the shares of 10 blocks on 3 threads cover them once, in order
    EXPECT_EQ(dda::shareOf(10, 0, 3), std::make_pair(std::size_t(0), std::size_t(3)));
    EXPECT_EQ(dda::shareOf(10, 1, 3), std::make_pair(std::size_t(3), std::size_t(6)));
    EXPECT_EQ(dda::shareOf(10, 2, 3), std::make_pair(std::size_t(6), std::size_t(10)));
    // an exception in a worker's share reaches the caller
    EXPECT_THROW(dda::runOnThreads([](int t, int) { if (t == 2) throw dda::Error("share 2"); }),
                 dda::Error);
}

TEST(Threads, ExposureIsBitIdenticalOnOneTwoAndThreeThreads)
{
    // a bed of 10 layers of 800 discs with jittered heights (exposureBench's bed), so that
    // the envelope has crossings everywhere and most discs are buried
    std::vector<dda::Disc> discs;
    const double d = 1e-3;
    for (int l = 0; l < 10; ++l)
        for (int i = 0; i < 800; ++i)
            discs.push_back(disc((i + 0.5*(l % 2))*d,
                                 l*std::sqrt(3.0)/2*d + 1e-5*d*std::sin(7.0*i + l), d, 2650));
    auto envelope = [&](int T)
    {
        ThreadCount threads(T);
        dda::Exposure e(0, 1);
        e.update(discs);
        return e;
    };
    const dda::Exposure one = envelope(1);
    EXPECT_GT(one.nExposed(), 700);    // about the top layer
    EXPECT_LT(one.nExposed(), 1700);
    for (int T : {2, 3})
    {
        const dda::Exposure many = envelope(T);
        ASSERT_EQ(one.segments().size(), many.segments().size()) << T << " threads";
        int differing = 0;
        for (std::size_t k = 0; k < one.segments().size(); ++k)
        {
            const dda::EnvelopeSegment &a = one.segments()[k], &b = many.segments()[k];
            differing += a.s0 != b.s0 || a.s1 != b.s1 || a.disc != b.disc;
        }
        EXPECT_EQ(differing, 0) << "segments that differ on " << T << " threads";
        for (int i = 0; i < int(discs.size()); i += 97)
            EXPECT_EQ(one.exposedWidth()[i], many.exposedWidth()[i]) << "disc " << i << ", " << T << " threads";
    }
}
