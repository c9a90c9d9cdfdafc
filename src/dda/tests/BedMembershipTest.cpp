// The flight rule (BedMembership.hpp): the clearance above the bed, lift-off after
// liftOffTime, landing; a grain hopping over its neighbours stays in the bed; the bed
// envelope without the grains in flight (Exposure::update with the mask).
#include "dda/BedMembership.hpp"
#include "dda/ContactPass.hpp"
#include "dda/Error.hpp"
#include "dda/Exposure.hpp"

#include "TestScenes.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace ddaTest;

namespace {

constexpr double d = 1e-3, r = 0.5e-3;
const double root3 = std::sqrt(3.0);

//! Two touching fixed grains at (-r, 0), (r, 0) and a free one above the pocket at height y,
//! all rotated by angle a about the origin (the bed normal is then (-sin a, cos a)).
dda::World grainAbovePocket(double y, double a = 0.0, double gy = 0.0)
{
    auto rot = [&](double x, double yy, bool fixed)
    {
        dda::Disc c = disc(x*std::cos(a) - yy*std::sin(a), x*std::sin(a) + yy*std::cos(a), d, 2650);
        c.fixed = fixed;
        return c;
    };
    return dda::World(frictionless(1e5, gy), {rot(-r, 0, true), rot(r, 0, true), rot(0, y, false)});
}

} // namespace

TEST(BedMembership, ClearanceIsTheDropOntoTheDilatedBed)
{
    // drop of the grain onto the two below: y - sqrt((2r)^2 - r^2) = y - sqrt(3) r
    for (double a : {0.0, 0.4})
    {
        for (double lift : {0.0, 0.3*d, 0.7*d})
        {
            const dda::World w = grainAbovePocket(root3*r + lift, a);
            dda::BedMembership m(-std::sin(a), std::cos(a), dda::FlightSettings{});
            m.initialise(w);
            EXPECT_NEAR(m.clearance(2), lift, 1e-15) << a << ' ' << lift;
            EXPECT_EQ(m.inFlight(2), lift > 0.5*d) << a << ' ' << lift;
            EXPECT_FALSE(m.inFlight(0));
            EXPECT_EQ(m.nInFlight(), lift > 0.5*d ? 1 : 0);
        }
    }
    // over the crest of one grain (rolling over it): its centre on the dilated arc, clearance 0
    const dda::World crest(frictionless(1e5), {disc(0, 0, d, 2650), disc(0.3*d, std::sqrt(d*d - 0.09*d*d), d, 2650)});
    dda::BedMembership m(0, 1, dda::FlightSettings{});
    m.initialise(crest);
    EXPECT_NEAR(m.clearance(1), 0.0, 1e-15);
    // nothing below: +infinity, in flight
    EXPECT_TRUE(std::isinf(m.clearance(0)) || m.clearance(0) < 0.0);
}

TEST(BedMembership, LiftsOffAfterLiftOffTimeAndLandsAtOnce)
{
    dda::FlightSettings s;
    s.liftOffHeight = 0.5;
    s.liftOffTime = 1e-3;
    dda::World w = grainAbovePocket(root3*r);   // resting
    dda::BedMembership m(0, 1, s);
    m.initialise(w);
    ASSERT_FALSE(m.inFlight(2));

    w.discs[2].y = root3*r + 0.6*d;            // clear of the bed
    m.update(w, 0.4e-3);
    EXPECT_FALSE(m.inFlight(2));
    EXPECT_NEAR(m.timeAbove(2), 0.4e-3, 1e-18);
    w.discs[2].y = root3*r + 0.4*d;            // dips below the threshold: the time restarts
    m.update(w, 0.4e-3);
    EXPECT_EQ(m.timeAbove(2), 0.0);
    w.discs[2].y = root3*r + 0.6*d;
    m.update(w, 0.4e-3);
    m.update(w, 0.4e-3);
    EXPECT_FALSE(m.inFlight(2));                // 0.8 ms above
    m.update(w, 0.4e-3);
    EXPECT_TRUE(m.inFlight(2));                 // 1.2 ms above
    m.update(w, 0.4e-3);
    EXPECT_TRUE(m.inFlight(2));
    w.discs[2].y = root3*r + 0.5*d;             // at the threshold: lands
    m.update(w, 0.4e-3);
    EXPECT_FALSE(m.inFlight(2));
    EXPECT_EQ(m.timeAbove(2), 0.0);
}

TEST(BedMembership, LandsWhenTouchingAWallAndNotWhenTouchingAnotherGrainInFlight)
{
    // two free grains in flight high above a floor, touching each other
    const dda::SceneSettings st = frictionless(1e5);
    const std::vector<dda::Disc> pair{disc(0, 5*d, d, 2650), disc(0.999*d, 5*d, d, 2650)};
    dda::World w(st, pair, {wall(-0.1, 0, 0.1, 0)});
    dda::evaluateContacts(w);
    ASSERT_EQ(w.contacts.size(), 1u);
    dda::BedMembership m(0, 1, dda::FlightSettings{});
    m.initialise(w);
    m.setState(0, true, 0.0);
    m.setState(1, true, 0.0);
    m.update(w, 1e-3);
    EXPECT_TRUE(m.inFlight(0));
    EXPECT_TRUE(m.inFlight(1));
    EXPECT_NEAR(m.clearance(0), 4.5*d, 1e-15);   // its gap to the floor
    // a side wall cuts grain 0: it lands, grain 1 stays in flight
    dda::World w2(st, pair, {wall(-0.1, 0, 0.1, 0), wall(-0.0004, -0.1, -0.0004, 0.1)});
    dda::evaluateContacts(w2);
    m.update(w2, 1e-3);
    EXPECT_FALSE(m.inFlight(0));
    EXPECT_TRUE(m.inFlight(1));
    // grain 0 now in the bed: grain 1 touches it and lands too
    m.update(w2, 1e-3);
    EXPECT_FALSE(m.inFlight(1));
}

TEST(BedMembership, TouchingPairsGiveTheRuleOfTheContacts)
{
    // the scene of the test above, the contacts handed over as (i, k) pairs (k = -1: a wall)
    // instead of read from world.contacts: the same decisions, call by call
    const dda::SceneSettings st = frictionless(1e5);
    const std::vector<dda::Disc> pair{disc(0, 5*d, d, 2650), disc(0.999*d, 5*d, d, 2650)};
    dda::World w(st, pair, {wall(-0.1, 0, 0.1, 0), wall(-0.0004, -0.1, -0.0004, 0.1)});
    dda::evaluateContacts(w);
    std::vector<std::pair<int, int>> touching;
    for (const dda::Contact& c : w.contacts.contacts)
    {
        if (c.gN < 0.0) touching.emplace_back(c.i, c.wall ? -1 : c.k);
    }
    ASSERT_EQ(touching.size(), 2u);   // the pair and grain 0 against the side wall
    dda::BedMembership a(0, 1, dda::FlightSettings{}), b(0, 1, dda::FlightSettings{});
    for (dda::BedMembership* m : {&a, &b})
    {
        m->initialise(w);
        m->setState(0, true, 0.0);
        m->setState(1, true, 0.0);
    }
    const int expected[2][2] = {{0, 1}, {0, 0}};   // in flight after calls 1 and 2
    for (int call = 0; call < 2; ++call)
    {
        a.update(w, 1e-3);
        b.update(w, touching, 1e-3);
        for (std::size_t i = 0; i < 2; ++i)
        {
            EXPECT_EQ(int(a.inFlight(i)), expected[call][i]) << "call " << call << " disc " << i;
            EXPECT_EQ(b.inFlight(i), a.inFlight(i)) << "call " << call << " disc " << i;
            EXPECT_EQ(b.clearance(i), a.clearance(i));
            EXPECT_EQ(b.timeAbove(i), a.timeAbove(i));
        }
    }
    EXPECT_THROW(b.update(w, {{0, 2}}, 1e-3), dda::Error);
    EXPECT_THROW(b.update(w, {{-1, 0}}, 1e-3), dda::Error);
}

TEST(BedMembership, GrainHoppingOverItsNeighboursStaysInTheBed)
{
    // A grain pushed along a row of fixed grains (a push of up to its weight that fades as
    // it approaches 0.04 m/s, as a drag would) rolls and hops over one neighbour after the
    // other, touching nothing for thousands of steps at a time (9256 steps, 7.8 ms, measured).
    // Its clearance stays below 0.08 d: it never takes off, where a rule on contacts alone
    // would have it in flight most of the way.
    dda::SceneSettings s;
    s.gy = -9.81;
    s.contact.kn = 1e5; s.contact.kt = 1e5; s.contact.mu = 0.5; s.contact.normalDamping = 0.1;
    std::vector<dda::Disc> discs;
    for (int k = 0; k < 40; ++k)
    {
        dda::Disc c = disc((k + 0.5)*d, 0.0, d, 2650);
        c.fixed = true;
        discs.push_back(c);
    }
    discs.push_back(disc(2*d, root3*r, d, 2650));
    dda::World w(s, discs);
    const std::size_t g = discs.size() - 1;
    dda::evaluateContacts(w);
    dda::ExplicitIntegrator integrator;
    const double dt = integrator.stableStep(w);
    dda::BedMembership m(0, 1, dda::FlightSettings{});
    m.initialise(w);
    ASSERT_FALSE(m.inFlight(g));
    const double W = -w.weightY(w.discs[g]);
    int stepsOff = 0, longestOff = 0, run = 0;
    double maxClearance = -INFINITY;
    long steps = 0;
    while (w.discs[g].x < 15*d && steps < 2000000)
    {
        w.discs[g].extFx = W*std::max(0.0, 1.0 - w.discs[g].vx/0.04);
        integrator.step(w, dt);
        ++steps;
        m.update(w, dt);
        bool touching = false;
        for (const dda::Contact& c : w.contacts.contacts)
        {
            touching = touching || ((c.i == int(g) || c.k == int(g)) && c.gN < 0.0);
        }
        run = touching ? 0 : run + 1;
        stepsOff += touching ? 0 : 1;
        longestOff = std::max(longestOff, run);
        maxClearance = std::max(maxClearance, m.clearance(g));
        ASSERT_FALSE(m.inFlight(g)) << "at x = " << w.discs[g].x/d << " d, step " << steps;
    }
    EXPECT_GT(w.discs[g].x, 15*d);
    EXPECT_GT(longestOff, 1000) << "the grain never left the row for long";
    EXPECT_LT(maxClearance, 0.2*d);   // 0.077 d measured
    std::printf("hopping grain: %ld steps of %.3g s, %d without contact (longest run %d),"
                " largest clearance %.3g d\n", steps, dt, stepsOff, longestOff, maxClearance/d);
}

TEST(BedMembership, ExposureWithoutTheGrainsInFlight)
{
    // the grain 0.7 d above the pocket hides the middle of the row; masked, the row is as alone
    const dda::World w = grainAbovePocket(root3*r + 0.7*d);
    dda::BedMembership m(0, 1, dda::FlightSettings{});
    m.initialise(w);
    ASSERT_TRUE(m.inFlight(2));
    dda::Exposure all(0, 1), bed(0, 1);
    all.update(w.discs);
    bed.update(w.discs, m.inBed());
    EXPECT_NEAR(all.exposedWidth()[2], d, 1e-15);
    EXPECT_EQ(bed.exposedWidth()[2], 0.0);
    EXPECT_NEAR(bed.exposedWidth()[0], d, 1e-15);
    EXPECT_NEAR(bed.exposedWidth()[1], d, 1e-15);
    EXPECT_NEAR(bed.height(0.0), 0.0, 1e-15);               // the cusp between the two
    EXPECT_NEAR(all.height(0.0), root3*r + 0.7*d + r, 1e-15);
    EXPECT_THROW(bed.update(w.discs, std::vector<char>(2, 1)), dda::Error);
}

TEST(BedMembership, GrainFarFromTheBedIsInFlightAndCostsNoBuckets)
{
    // a grain that left the domain 1e6 m away along the bed, another 1e300 m away
    std::vector<dda::Disc> discs{disc(-r, 0, d, 2650), disc(r, 0, d, 2650), disc(1e6, 0, d, 2650),
                                 disc(1e300, 1.0, d, 2650)};
    discs[0].fixed = discs[1].fixed = true;
    const dda::World w(frictionless(1e5), discs);
    dda::BedMembership m(0, 1, dda::FlightSettings{});
    m.initialise(w);
    EXPECT_TRUE(m.inFlight(2));
    EXPECT_TRUE(m.inFlight(3));
    EXPECT_TRUE(std::isinf(m.clearance(2)));
    m.update(w, 1e-3);
    EXPECT_TRUE(m.inFlight(2));
    EXPECT_EQ(m.nInFlight(), 2);
}

TEST(BedMembership, RejectsBadSettings)
{
    dda::FlightSettings s;
    s.liftOffHeight = 0.0;
    EXPECT_THROW(dda::BedMembership(0, 1, s), dda::Error);
    s.liftOffHeight = 0.5;
    s.liftOffTime = -1e-3;
    EXPECT_THROW(dda::BedMembership(0, 1, s), dda::Error);
    s.liftOffTime = NAN;
    EXPECT_THROW(dda::checkFlightSettings(s), dda::Error);
    EXPECT_THROW(dda::BedMembership(0, 0, dda::FlightSettings{}), dda::Error);
}

TEST(BedMembership, StripsWithTheirNeighboursDecideAsTheWholeScene)
{
    // A row of 40 fixed grains (uneven) and 40 free ones above its pockets at heights from
    // touching to about 1.4 d clear, some starting in flight; the scene cut at x = 17.1 d into two
    // strips, each applying the rule (assign, update) to its discs plus those within d_max of
    // it, with their own contacts: the verdicts and clearances of each strip's own discs are
    // the whole scene's to the bit, call by call (lift-off after two calls, landing at once).
    const dda::SceneSettings st = frictionless(1e5);
    std::vector<dda::Disc> discs;
    for (int k = 0; k < 40; ++k)
    {
        dda::Disc c = disc((k + 0.5)*d, 0.1*d*(k % 3), d, 2650);   // uneven: no pocket symmetric
        c.fixed = true;
        discs.push_back(c);
    }
    for (int k = 0; k < 40; ++k)
    {
        const double lift = (k % 5 == 0 ? -0.01 : 0.35*(k % 5))*d;   // -0.01 d: overlapping
        discs.push_back(disc((k + 1)*d, 0.2*d + root3*r + lift, d, 2650));
    }
    const dda::World whole(st, discs);
    dda::World wholeWithContacts = whole;
    dda::evaluateContacts(wholeWithContacts);
    dda::FlightSettings fs;
    fs.liftOffTime = 1.5e-3;
    dda::BedMembership all(0, 1, fs);
    all.initialise(wholeWithContacts);
    for (std::size_t i = 40; i < discs.size(); i += 3) all.setState(i, true, 0.0);
    const int nInFlight0 = all.nInFlight();

    const double cut = 17.1*d;
    std::vector<std::vector<int>> ids(2);
    std::vector<dda::World> strips;
    for (int p = 0; p < 2; ++p)
    {
        std::vector<dda::Disc> held;
        for (std::size_t i = 0; i < discs.size(); ++i)
        {
            const double gap = p == 0 ? discs[i].x - cut : cut - discs[i].x;
            if (gap > d) continue;
            held.push_back(discs[i]);
            ids[p].push_back(int(i));
        }
        strips.emplace_back(st, held);
        dda::evaluateContacts(strips.back());
    }
    std::vector<dda::BedMembership> shares(2, dda::BedMembership(0, 1, fs));
    int changes = 0;
    for (int call = 0; call < 3; ++call)
    {
        std::vector<std::vector<char>> inBed(2);
        std::vector<std::vector<double>> above(2);
        for (int p = 0; p < 2; ++p)
        {
            for (const int i : ids[p])
            {
                inBed[p].push_back(all.inBed()[i]);
                above[p].push_back(all.timeAbove(i));
            }
            shares[p].assign(inBed[p], above[p]);
            shares[p].update(strips[p], 1e-3);
        }
        const std::vector<char> before = all.inBed();
        all.update(wholeWithContacts, 1e-3);
        for (std::size_t i = 0; i < discs.size(); ++i) changes += before[i] != all.inBed()[i];
        for (int p = 0; p < 2; ++p)
        {
            for (std::size_t a = 0; a < ids[p].size(); ++a)
            {
                const int i = ids[p][a];
                if ((p == 0) != (discs[i].x < cut)) continue;   // the other strip's disc
                EXPECT_EQ(shares[p].inFlight(a), all.inFlight(i)) << "call " << call << " disc " << i;
                EXPECT_EQ(shares[p].timeAbove(a), all.timeAbove(i)) << "call " << call << " disc " << i;
                EXPECT_EQ(shares[p].clearance(a), all.clearance(i)) << "call " << call << " disc " << i;
            }
        }
    }
    EXPECT_GT(nInFlight0, 5);
    EXPECT_GT(changes, 5);   // landings and lift-offs both (9)
    EXPECT_THROW(shares[0].assign(std::vector<char>(3, 1), std::vector<double>(2, 0.0)), dda::Error);
}
