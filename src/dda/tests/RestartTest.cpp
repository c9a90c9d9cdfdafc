// A run continued from written discs.csv + contacts.csv ends where the uninterrupted run ends.
#include "TestScenes.hpp"
#include "dda/ContactIo.hpp"
#include "dda/DiscIo.hpp"
#include "dda/HexPile.hpp"
#include "dda/Restart.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <sys/stat.h>
#include <unistd.h>

using namespace ddaTest;


TEST(Restart, ContinuedRunEqualsUninterruptedRun)
{
    const double d = 0.01;
    std::vector<dda::Disc> discs = dda::makeHexPile(8, 6, d, 2650, false);
    for (std::size_t a = 0; a < discs.size(); ++a) discs[a].vy = -0.05*double(a % 3);
    const std::vector<dda::Wall> w = {wall(-0.1, 0.0, 0.15, 0.0), wall(0.15, 0.0, 0.15, 0.2)};

    dda::World full(slidingPile(), discs, w);
    dda::ExplicitIntegrator verlet;
    const double dt = 0.5*verlet.stableStep(full);
    const long half = 1500;
    run(full, verlet, dt, 2*half);

    dda::World first(slidingPile(), discs, w);
    dda::ExplicitIntegrator verlet1;
    run(first, verlet1, dt, half);
    ASSERT_GT(first.contacts.size(), 10u);
    const std::string dir = "/tmp/ddaTests_restart_" + std::to_string(::getpid());
    ASSERT_EQ(::mkdir(dir.c_str(), 0755), 0);
    dda::writeRestart(dir, first);    // discs.csv, contacts.csv, ddaState.csv

    dda::World second = dda::readRestart(dir, slidingPile(), w);
    for (const char* f : {"/discs.csv", "/contacts.csv", "/ddaState.csv"}) std::remove((dir + f).c_str());
    ::rmdir(dir.c_str());
    EXPECT_EQ(second.time, first.time);
    EXPECT_EQ(second.energy.total(), first.energy.total());
    dda::ExplicitIntegrator verlet2;
    run(second, verlet2, dt, half);

    double largestSpeed = 0.0;
    for (const auto& c : full.discs) largestSpeed = std::max(largestSpeed, std::hypot(c.vx, c.vy));
    ASSERT_GT(largestSpeed, 1e-3);   // the scene moves
    auto rel = [](double a, double b) { return std::abs(a - b) <= 1e-12*std::max(1.0, std::abs(a)); };
    for (std::size_t a = 0; a < discs.size(); ++a)
    {
        const dda::Disc &p = full.discs[a], &q = second.discs[a];
        EXPECT_TRUE(rel(p.x, q.x) && rel(p.y, q.y) && rel(p.theta, q.theta)) << "disc " << a;
        EXPECT_TRUE(rel(p.vx, q.vx) && rel(p.vy, q.vy) && rel(p.omega, q.omega)) << "disc " << a;
    }
    EXPECT_TRUE(rel(full.time, second.time));
    EXPECT_TRUE(rel(full.energy.total(), second.energy.total()));
    EXPECT_TRUE(rel(full.energy.dissipatedFriction, second.energy.dissipatedFriction));
    ASSERT_EQ(full.contacts.size(), second.contacts.size());
    for (std::size_t c = 0; c < full.contacts.size(); ++c)
        EXPECT_TRUE(rel(full.contacts.contacts[c].gT, second.contacts.contacts[c].gT));
}
