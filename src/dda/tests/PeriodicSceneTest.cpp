// A scene periodic along x (World.hpp, Period): pairs across the seam are seen through their
// nearest image by the broad phase, the contact pass and both integrators; discs that leave
// the period re-enter it with their speed and contacts; the energy budget is unaffected.
#include "TestScenes.hpp"
#include "dda/BroadPhase.hpp"
#include "dda/ContactPass.hpp"
#include "dda/EnergyConsistentIntegrator.hpp"
#include "dda/Error.hpp"
#include "dda/Restart.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <memory>
#include <random>
#include <sys/stat.h>
#include <unistd.h>

using namespace ddaTest;

namespace {

dda::SceneSettings periodic(dda::SceneSettings s, double origin, double length)
{
    s.period = dda::Period{origin, length};
    return s;
}

dda::SceneSettings frictional()
{
    dda::SceneSettings s;
    s.shape = dda::ParticleShape::sphere;
    s.gx = 0.0;
    s.gy = 0.0;
    s.contact = {1e5, 1e5, 0.5, 0.0};
    return s;
}

// The nearest-image pairs of a scene by brute force, written out independently of the
// library: every disc pair (not both fixed) whose boxes, inflated by h, overlap through one
// of the images -L, 0, +L.
std::vector<std::pair<int, int>> imagePairs(const dda::World& w, double L, double h)
{
    std::vector<std::pair<int, int>> out;
    for (int i = 0; i < int(w.discs.size()); ++i)
        for (int k = i + 1; k < int(w.discs.size()); ++k)
        {
            const dda::Disc &a = w.discs[i], &b = w.discs[k];
            if (a.fixed && b.fixed) continue;
            const double reach = a.radius() + b.radius() + 2.0*h;
            bool meet = false;
            for (double s : {-L, 0.0, L})
                meet |= std::abs(b.x + s - a.x) < reach && std::abs(b.y - a.y) < reach;
            if (meet) out.emplace_back(i, k);
        }
    return out;
}

//! Two free discs pressed together and sheared by external loads that balance their contact
//! forces exactly: the pair translates at vx with a constant contact (g_N < 0, stuck
//! tangential spring g_T != 0). x0 = centre of the left disc.
dda::World shearedPair(const dda::SceneSettings& s, double x0, double vx)
{
    const double d = 0.01, overlap = 1e-5;
    std::vector<dda::Disc> discs = {disc(x0, 0.02, d, 2650, vx), disc(x0 + d - overlap, 0.02, d, 2650, vx)};
    dda::World w(s, discs);
    dda::evaluateContacts(w);
    // a tangential spring of 0.4 f_N: stuck (mu = 0.5)
    w.contacts.contacts.at(0).gT = 0.4*w.contacts.contacts[0].fN/s.contact.kt;
    dda::evaluateContacts(w);
    const dda::Contact& c = w.contacts.contacts.at(0);
    const double fx = -c.fN*c.nx - c.fT*c.ny, fy = -c.fN*c.ny + c.fT*c.nx;   // on i
    dda::Disc &a = w.discs[c.i], &b = w.discs[c.k];
    a.extFx = -fx; a.extFy = -fy; a.extTorque = -c.li*c.fT;
    b.extFx =  fx; b.extFy =  fy; b.extTorque = -c.lk*c.fT;
    return w;
}

} // namespace

TEST(PeriodicScene, ContactAcrossTheSeamHasExactlyTheForceOfTheSamePairAwayFromIt)
{
    // dyadic positions: the image shift (L = 1) and the differences are exact, so the two
    // pairs see the same dx to the bit
    const dda::SceneSettings s = periodic(frictional(), 0.0, 1.0);
    const double d = 0.125;
    dda::World seam(s, {disc(0.96875, 0.5, d, 2650, 0.25, -0.125), disc(0.0625, 0.515625, d, 2650)});
    dda::World middle(s, {disc(0.46875, 0.5, d, 2650, 0.25, -0.125), disc(0.5625, 0.515625, d, 2650)});
    for (dda::World* w : {&seam, &middle}) dda::evaluateContacts(*w);
    ASSERT_EQ(seam.contacts.size(), 1u);
    ASSERT_EQ(middle.contacts.size(), 1u);
    const dda::Contact &a = seam.contacts.contacts[0], &b = middle.contacts.contacts[0];
    EXPECT_LT(a.gN, -0.02);
    EXPECT_EQ(a.gN, b.gN);
    EXPECT_EQ(a.nx, b.nx);
    EXPECT_EQ(a.ny, b.ny);
    EXPECT_EQ(a.fN, b.fN);

    // one step of each integrator: the same forces and velocities (the positions differ by
    // a period, hence their round-off: to 1e-12)
    for (int which = 0; which < 2; ++which)
    {
        dda::World p = seam, q = middle;
        std::unique_ptr<dda::Integrator> ip, iq;
        if (which == 0) { ip.reset(new dda::ExplicitIntegrator); iq.reset(new dda::ExplicitIntegrator); }
        else { ip.reset(new dda::EnergyConsistentIntegrator); iq.reset(new dda::EnergyConsistentIntegrator); }
        const double dt = 0.2*dda::ExplicitIntegrator().stableStep(p);
        for (int n = 0; n < 20; ++n) { ip->step(p, dt); iq->step(q, dt); }
        ASSERT_EQ(p.contacts.size(), 1u) << ip->name();
        ASSERT_EQ(q.contacts.size(), 1u) << ip->name();
        EXPECT_NEAR(p.contacts.contacts[0].fN, q.contacts.contacts[0].fN,
                    1e-12*q.contacts.contacts[0].fN) << ip->name();
        EXPECT_NEAR(p.contacts.contacts[0].fT, q.contacts.contacts[0].fT,
                    1e-12*q.contacts.contacts[0].fN) << ip->name();
        for (int j = 0; j < 2; ++j)
        {
            EXPECT_NEAR(p.discs[j].vx, q.discs[j].vx, 1e-12) << ip->name();
            EXPECT_NEAR(p.discs[j].vy, q.discs[j].vy, 1e-12) << ip->name();
            EXPECT_NEAR(p.discs[j].omega, q.discs[j].omega, 1e-10) << ip->name();
        }
    }
}

TEST(PeriodicScene, CellGridFindsTheNearestImagePairs)
{
    std::mt19937 rng(7);
    const double L = 12.0;
    std::uniform_real_distribution<double> xs(0.0, L), ys(0.0, 4.0), dia(0.3, 1.5), coin(0.0, 1.0);
    std::vector<dda::Disc> discs;
    for (int a = 0; a < 150; ++a)
    {
        dda::Disc c = disc(xs(rng), ys(rng), dia(rng), 2650);
        c.fixed = coin(rng) < 0.2;
        discs.push_back(c);
    }
    dda::World w(periodic(frictionless(1e6), 0.0, L), discs);
    ASSERT_EQ(w.models.broadPhase, dda::BroadPhaseKind::cellGrid);
    std::vector<dda::CandidatePair> grid, all;
    dda::BroadPhase bp;
    bp.findPairs(w, grid);
    dda::allPairs(w, all);
    const std::vector<std::pair<int, int>> expected = imagePairs(w, L, dda::broadPhaseInflation(w));
    ASSERT_EQ(grid.size(), expected.size());
    ASSERT_EQ(all.size(), expected.size());
    int acrossSeam = 0;
    for (std::size_t p = 0; p < expected.size(); ++p)
    {
        EXPECT_EQ(grid[p].i, expected[p].first);
        EXPECT_EQ(grid[p].k, expected[p].second);
        EXPECT_EQ(all[p].i, expected[p].first);
        EXPECT_EQ(all[p].k, expected[p].second);
        acrossSeam += std::abs(w.discs[expected[p].second].x - w.discs[expected[p].first].x) > 0.5*L;
    }
    EXPECT_GT(acrossSeam, 3);   // the test does look at pairs across the seam
}

TEST(PeriodicScene, PairCrossingTheSeamKeepsItsSpeedAndContact)
{
    // a pressed, sheared pair at 0.1 m/s crosses the seam of a 0.1 m period (and, for the
    // reference, the same pair without a period): speed, gap and tangential history kept
    const double L = 0.1, U = 0.1;
    for (int which = 0; which < 2; ++which)
    {
        dda::World w = shearedPair(periodic(frictional(), 0.0, L), 0.08, U);
        std::unique_ptr<dda::Integrator> integrator;
        if (which == 0) integrator.reset(new dda::ExplicitIntegrator);
        else integrator.reset(new dda::EnergyConsistentIntegrator);
        const dda::Contact start = w.contacts.contacts.at(0);
        ASSERT_GT(std::abs(start.gT), 1e-7);
        const double dt = 0.5*dda::ExplicitIntegrator().stableStep(w);
        int wrapped = 0;
        double lastX = w.discs[0].x;
        long n = 0;
        // until both discs have crossed, and a little further
        while (w.time < 0.25)
        {
            integrator->step(w, dt);
            ++n;
            wrapped += w.discs[0].x < lastX;
            lastX = w.discs[0].x;
            ASSERT_EQ(w.contacts.size(), 1u) << integrator->name() << " step " << n;
            for (const dda::Disc& d : w.discs)
            {
                ASSERT_GE(d.x, 0.0);
                ASSERT_LT(d.x, L);
            }
        }
        EXPECT_EQ(wrapped, 1) << integrator->name();
        const dda::Contact& end = w.contacts.contacts[0];
        EXPECT_NEAR(end.gN, start.gN, 1e-6*std::abs(start.gN)) << integrator->name();
        EXPECT_NEAR(end.gT, start.gT, 1e-6*std::abs(start.gT)) << integrator->name();
        EXPECT_NEAR(end.fN, start.fN, 1e-6*start.fN) << integrator->name();
        for (const dda::Disc& d : w.discs)
        {
            EXPECT_NEAR(d.vx, U, 1e-6*U) << integrator->name();
            EXPECT_NEAR(d.vy, 0.0, 1e-6*U) << integrator->name();
        }
        // where it went: 0.08 + U t - L
        EXPECT_NEAR(w.discs[0].x, 0.08 + U*w.time - L, 1e-9) << integrator->name();
    }
}

TEST(PeriodicScene, RowOnAPeriodicFixedRowRestsAlikeAtTheSeamAndInTheMiddle)
{
    // n fixed discs tile the period; n free discs sit in their hollows, one of them on the
    // seam (its hollow is between the first and the last fixed disc). Settled under gravity
    // with damping: every free disc has its two contacts, and the seam disc carries the
    // load of the others
    const int n = 10;
    const double d = 0.01, L = n*d, dFree = 0.98*d;
    dda::SceneSettings s = periodic(frictional(), 0.0, L);
    s.gy = -9.81;
    s.contact.normalDamping = 0.5;
    std::vector<dda::Disc> discs;
    for (int j = 0; j < n; ++j)
    {
        dda::Disc f = disc((j + 0.5)*d, 0.0, d, 2650);
        f.fixed = true;
        discs.push_back(f);
    }
    const double yRest = std::sqrt(std::pow(0.5*(d + dFree), 2) - 0.25*d*d);
    for (int j = 0; j < n; ++j) discs.push_back(disc(j*d, yRest + 1e-5, dFree, 2650));
    dda::World w(s, discs);
    dda::ExplicitIntegrator verlet;
    run(w, verlet, 0.5*verlet.stableStep(w), 20000);
    ASSERT_EQ(w.contacts.size(), std::size_t(2*n));
    auto load = [&](int free)
    {
        double fy = 0.0;
        for (const dda::Contact& c : w.contacts.contacts)
            if (c.k == free) fy += c.fN*c.ny - c.fT*c.nx;   // on k: +f_N n - f_T t
        return fy;
    };
    const double weight = w.discs[n].mass*9.81;
    EXPECT_NEAR(load(n), weight, 1e-4*weight);          // the seam disc
    EXPECT_NEAR(load(n + n/2), weight, 1e-4*weight);    // one in the middle
    EXPECT_NEAR(dda::nearestImage(w.discs[n].x, L), 0.0, 1e-9);
    EXPECT_NEAR(w.discs[n].y, w.discs[n + n/2].y, 1e-12);
}

TEST(PeriodicScene, WrapKeepsTheEnergyBudgetOfATiltedChannel)
{
    // a disc slides and rolls down a frictional wall under gravity with an x component,
    // across the seam of a short period several times; the same run without a period (on a
    // long wall) is the reference: the budget's total is the same, and conserved, in both
    dda::SceneSettings s = frictional();
    s.gx = 2.0; s.gy = -9.81;
    s.contact.normalDamping = 0.2;
    const double L = 0.05, d = 0.01;
    const std::vector<dda::Wall> walls = {wall(-1.0, 0.0, 10.0, 0.0)};
    dda::World open(s, {disc(0.02, 0.005, d, 2650, 0.3)}, walls);
    dda::World ring(periodic(s, 0.0, L), {disc(0.02, 0.005, d, 2650, 0.3)}, walls);
    dda::ExplicitIntegrator a, b;
    const double dt = 0.5*a.stableStep(open);
    const double e0 = open.energy.total();
    run(open, a, dt, 20000);
    run(ring, b, dt, 20000);
    ASSERT_GT(open.discs[0].x, 0.02 + 3*L);   // it did cross the seam a few times
    EXPECT_NEAR(ring.discs[0].x, open.discs[0].x - L*std::floor(open.discs[0].x/L), 1e-9);
    EXPECT_NEAR(ring.discs[0].vx, open.discs[0].vx, 1e-9);
    const double scale = std::abs(open.energy.gravitational) + open.energy.kinetic;
    EXPECT_NEAR(ring.energy.total(), open.energy.total(), 1e-9*scale);
    EXPECT_NEAR(ring.energy.kinetic, open.energy.kinetic, 1e-9*scale);
    EXPECT_NEAR(open.energy.total(), e0, 1e-3*scale);   // (the scheme's own budget error)
    // the weight's work along x through the seam shows up as external work
    EXPECT_NEAR(ring.energy.externalWork - open.energy.externalWork,
                open.weightX(open.discs[0])*(open.discs[0].x - ring.discs[0].x), 1e-9*scale);
}

TEST(PeriodicScene, BadPeriodsAreRejected)
{
    const std::vector<dda::Disc> discs = {disc(0.005, 0.1, 0.01, 2650), disc(0.05, 0.1, 0.01, 2650)};
    EXPECT_THROW(dda::World(periodic(frictional(), 0.0, 0.0), discs), dda::Error);
    EXPECT_THROW(dda::World(periodic(frictional(), 0.0, 0.02), discs), dda::Error);   // < 2.2 d
    EXPECT_THROW(dda::World(periodic(frictional(), 0.01, 0.1), discs), dda::Error);   // disc outside
    EXPECT_NO_THROW(dda::World(periodic(frictional(), 0.0, 0.1), discs));
}

TEST(PeriodicScene, RestartKeepsThePeriod)
{
    const dda::SceneSettings s = periodic(frictional(), 0.0, 0.1);
    dda::World w = shearedPair(s, 0.085, 0.1);
    dda::ExplicitIntegrator verlet;
    run(w, verlet, 0.5*verlet.stableStep(w), 1000);
    const std::string dir = "/tmp/ddaTests_periodic_" + std::to_string(::getpid());
    ASSERT_EQ(::mkdir(dir.c_str(), 0755), 0);
    dda::writeRestart(dir, w);
    dda::World again = dda::readRestart(dir, s, {});
    EXPECT_EQ(again.discs[0].x, w.discs[0].x);
    EXPECT_EQ(again.contacts.contacts.at(0).gT, w.contacts.contacts.at(0).gT);
    EXPECT_THROW(dda::readRestart(dir, periodic(frictional(), 0.0, 0.2), {}), dda::Error);
    EXPECT_THROW(dda::readRestart(dir, frictional(), {}), dda::Error);
    for (const char* f : {"/discs.csv", "/contacts.csv", "/ddaState.csv"}) std::remove((dir + f).c_str());
    ::rmdir(dir.c_str());
}

TEST(PeriodicScene, PeriodSetBetweenStepsIsSeenByTheExplicitIntegrator)
{
    // two discs 0.0095 apart through the seam of a 0.1 m period, 0.0905 apart without it
    dda::World w(frictional(), {disc(0.0045, 0.02, 0.01, 2650), disc(0.095, 0.02, 0.01, 2650)});
    dda::ExplicitIntegrator verlet;
    const double dt = 0.5*verlet.stableStep(w);
    verlet.step(w, dt);
    EXPECT_EQ(w.contacts.size(), 0u);
    w.settings.period = dda::Period{0.0, 0.1};
    verlet.step(w, dt);
    ASSERT_EQ(w.contacts.size(), 1u);
    EXPECT_NEAR(w.contacts.contacts[0].gN, -0.0005, 1e-9);
}
