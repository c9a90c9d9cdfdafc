// Gate crossings and the domain test of the sediment flux (FluxGates.hpp): signs, the net
// count of a back-and-forth step, exact totals over trajectories (telescoping), periodic
// wrapping, bad gates.
#include "dda/Error.hpp"
#include "dda/FluxGates.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace {

//! Crossings of the gates g by the straight path a -> b, counted point by point (the
//! reference: every gate image strictly between, or at b, is passed).
long pathCrossings(double g, double a, double b, double period)
{
    if (period <= 0.0)
    {
        return long(b >= g) - long(a >= g);
    }
    // images g + k L with a < g + kL <= b (downstream) or b < g + kL <= a (upstream)
    long n = 0;
    for (long k = -20; k <= 20; ++k)
    {
        const double gk = g + double(k)*period;
        if (a < gk && gk <= b) ++n;
        if (b < gk && gk <= a) --n;
    }
    return n;
}

double wrap(double s, double origin, double period)
{
    double w = std::fmod(s - origin, period);
    if (w < 0.0) w += period;
    return origin + w;
}

} // namespace

TEST(FluxGates, CrossingDownstreamCountsPlusOneUpstreamMinusOne)
{
    const dda::FluxGates gates({1.0, 2.0});
    EXPECT_EQ(gates.crossings(0, 0.9, 1.1), 1);
    EXPECT_EQ(gates.crossings(0, 1.1, 0.9), -1);
    EXPECT_EQ(gates.crossings(1, 0.9, 1.1), 0);
    EXPECT_EQ(gates.crossings(0, 0.5, 2.5), 1);   // both gates in one step
    EXPECT_EQ(gates.crossings(1, 0.5, 2.5), 1);
    EXPECT_EQ(gates.crossings(0, 1.2, 1.8), 0);
}

TEST(FluxGates, CentreOnTheGateCountsAsDownstream)
{
    const dda::FluxGates gates({1.0});
    EXPECT_EQ(gates.crossings(0, 0.9, 1.0), 1);
    EXPECT_EQ(gates.crossings(0, 1.0, 1.1), 0);
    EXPECT_EQ(gates.crossings(0, 1.0, 0.99), -1);
    EXPECT_EQ(gates.crossings(0, 1.0, 1.0), 0);
}

TEST(FluxGates, BackAndForthWithinAStepCountsTheNetSign)
{
    // the path 0.9 -> 1.2 -> 0.95 crosses the gate twice in one step: start and end upstream
    const dda::FluxGates gates({1.0});
    EXPECT_EQ(gates.crossings(0, 0.9, 0.95), 0);
    // 0.9 -> 1.2 -> 0.95 -> 1.05: three crossings, net one downstream
    EXPECT_EQ(gates.crossings(0, 0.9, 1.05), 1);
}

TEST(FluxGates, TotalOverATrajectoryIsIndependentOfTheSteps)
{
    // s(t) = 0.5 + 1.3 sin(3 t) + 0.2 t oscillates across three gates; coarse and fine steps,
    // and the end points alone, give the same totals
    const dda::FluxGates gates({0.0, 0.7, 1.4});
    auto s = [](double t) { return 0.5 + 1.3*std::sin(3.0*t) + 0.2*t; };
    const double T = 7.3;
    for (const int n : {7, 113, 20000})
    {
        std::vector<double> amount(3, 0.0);
        std::vector<long> count(3, 0);
        for (int i = 0; i < n; ++i)
        {
            gates.add(s(T*i/n), s(T*(i + 1)/n), 0.25, amount, count);
        }
        for (std::size_t k = 0; k < 3; ++k)
        {
            const long expected = pathCrossings(gates.gate(k), s(0.0), s(T), 0.0);
            EXPECT_EQ(count[k], expected) << "n = " << n << ", gate " << k;
            EXPECT_EQ(amount[k], 0.25*double(expected)) << "n = " << n << ", gate " << k;
        }
    }
    // the path ends at s(7.3) = 2.19..: downstream of all three gates, it started at 0.5
    EXPECT_EQ(pathCrossings(0.0, s(0.0), s(T), 0.0), 0);
    EXPECT_EQ(pathCrossings(0.7, s(0.0), s(T), 0.0), 1);
    EXPECT_EQ(pathCrossings(1.4, s(0.0), s(T), 0.0), 1);
}

TEST(FluxGates, PeriodicDiscCountsEveryPassOfItsUnwrappedPath)
{
    // L = 1 from origin 0; gates on the seam (0 and 1) and inside (0.3); a disc moving at
    // 0.37 per step downstream, then 0.29 per step upstream, its centre wrapped every step
    const double L = 1.0;
    const dda::FluxGates gates({0.0, 0.3, 1.0}, L);
    double s = 0.55, unwrapped = 0.55;
    std::vector<double> amount(3, 0.0);
    std::vector<long> count(3, 0);
    for (int i = 0; i < 40; ++i)
    {
        const double v = i < 25 ? 0.37 : -0.29;
        const double next = wrap(s + v, 0.0, L);
        for (std::size_t k = 0; k < 3; ++k)
        {
            EXPECT_EQ(gates.crossings(k, s, next), pathCrossings(gates.gate(k), unwrapped, unwrapped + v, L))
                << "step " << i << ", gate " << k;
        }
        gates.add(s, next, 1.0, amount, count);
        s = next;
        unwrapped += v;
    }
    // 0.55 -> 0.55 + 25 0.37 - 15 0.29 = 5.45: passes of 0 (= 1), 0.3: 5 each
    EXPECT_NEAR(unwrapped, 5.45, 1e-12);
    EXPECT_EQ(count[0], 5);
    EXPECT_EQ(count[1], 5);
    EXPECT_EQ(count[2], 5);
}

TEST(FluxGates, PeriodicSeamCrossingIsNoCrossingOfAnInnerGate)
{
    const dda::FluxGates gates({0.0, 0.5, 1.0}, 1.0);
    // 0.98 -> 1.03, wrapped to 0.03: across the seam downstream
    EXPECT_EQ(gates.crossings(0, 0.98, 0.03), 1);
    EXPECT_EQ(gates.crossings(1, 0.98, 0.03), 0);
    EXPECT_EQ(gates.crossings(2, 0.98, 0.03), 1);
    // and back
    EXPECT_EQ(gates.crossings(0, 0.03, 0.98), -1);
    EXPECT_EQ(gates.crossings(1, 0.03, 0.98), 0);
    EXPECT_EQ(gates.crossings(2, 0.03, 0.98), -1);
}

TEST(FluxGates, WeightsAddTheSignedAreas)
{
    const double pi = 3.14159265358979323846;
    const double a1 = pi*1e-6/4, a2 = pi*0.25e-6/4;   // discs of 1 mm and 0.5 mm
    const dda::FluxGates gates({0.005});
    std::vector<double> amount(1, 0.0);
    std::vector<long> count(1, 0);
    gates.add(0.004, 0.006, a1, amount, count);    // downstream
    gates.add(0.0055, 0.0045, a2, amount, count);  // upstream
    gates.add(0.001, 0.002, a1, amount, count);    // no crossing
    EXPECT_EQ(count[0], 0);
    EXPECT_EQ(amount[0], a1 - a2);
}

TEST(FluxGates, BadGatesThrowNamingTheGate)
{
    auto message = [](std::vector<double> g, double period)
    {
        try { dda::FluxGates gates(g, period); }
        catch (const dda::Error& e) { return std::string(e.what()); }
        return std::string();
    };
    EXPECT_NE(message({0.1, 0.1}, 0).find("gate 1 (0.1 m) follows 0.1 m"), std::string::npos);
    EXPECT_NE(message({0.2, 0.1}, 0).find("gate 1 (0.1 m) follows 0.2 m"), std::string::npos);
    EXPECT_NE(message({0.0, NAN}, 0).find("gate 1 is not finite"), std::string::npos);
    EXPECT_NE(message({0.0, 1.5}, 1.0).find("more than one period"), std::string::npos);
    EXPECT_NE(message({0.0}, -1.0).find("period must be finite and >= 0"), std::string::npos);
    EXPECT_EQ(message({0.0, 1.0}, 1.0), "");   // both ends of one period: allowed
    EXPECT_EQ(message({0.0, 1.0 + 1e-15}, 1.0), "");   // ... to round-off
    EXPECT_EQ(message({}, 0), "");
}

TEST(FluxDomain, ExitsBelowTheFloorAndBeyondTheEndsOfANonPeriodicBed)
{
    dda::FluxDomain d;
    d.sMin = 0.0; d.sMax = 0.04; d.hFloor = -0.002;
    using Exit = dda::FluxDomain::Exit;
    EXPECT_EQ(d.exit(0.02, 0.001), Exit::none);
    EXPECT_EQ(d.exit(0.0, -0.002), Exit::none);      // on the end and on the floor: in
    EXPECT_EQ(d.exit(0.04, 0.0), Exit::none);
    EXPECT_EQ(d.exit(0.02, -0.0021), Exit::belowFloor);
    EXPECT_EQ(d.exit(-1e-9, 0.0), Exit::upstreamEnd);
    EXPECT_EQ(d.exit(0.0400001, 0.0), Exit::downstreamEnd);
    EXPECT_EQ(d.exit(0.05, -0.01), Exit::belowFloor);   // both: the floor first
    d.period = 0.04;
    EXPECT_EQ(d.exit(0.0400001, 0.0), Exit::none);
    EXPECT_EQ(d.exit(0.02, -0.0021), Exit::belowFloor);
    EXPECT_STREQ(dda::toString(Exit::downstreamEnd), "beyond the downstream end of the bed");
}
