#pragma once
// Small helpers shared by the tests.

#include "dda/EnergyConsistentIntegrator.hpp"
#include "dda/ExplicitIntegrator.hpp"
#include "dda/LandformThreshold.hpp"
#include "dda/World.hpp"
#include "SlideScenes.hpp"

#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <utility>

#include <gtest/gtest.h>

namespace ddaTest {

inline dda::SceneSettings frictionless(double kn, double gy = 0.0)
{
    dda::SceneSettings s;
    s.gx = 0.0;
    s.gy = gy;
    s.contact.kn = kn;
    s.contact.kt = 0.0;
    s.contact.mu = 0.0;
    s.contact.normalDamping = 0.0;
    return s;
}

//! The landform tests' small stiff heap: kn = kt = 1e7, mu 0.7, damping 0.3, the given lee
//! factor of the crest speed-up profile.
inline dda::LandformThresholdSettings smallHeapSettings(double leeFactor)
{
    dda::LandformThresholdSettings s;
    s.contact = {1e7, 1e7, 0.7, 0.3};
    s.shear.leeFactor = leeFactor;
    return s;
}

//! Each word of a closed list parses to its value and the value prints as the word again
//! (toString, found by argument-dependent lookup); a word off the list is refused and leaves
//! the value alone.
template<class E, class Parse>
void expectNamesRoundTrip(std::initializer_list<std::pair<E, const char*>> names, Parse parse,
                          const char* offTheList)
{
    E v = names.begin()->first;
    for (const auto& [value, word] : names)
    {
        ASSERT_TRUE(parse(word, v)) << word;
        EXPECT_EQ(v, value) << word;
        EXPECT_STREQ(toString(v), word);
    }
    const E before = v;
    EXPECT_FALSE(parse(offTheList, v)) << offTheList;
    EXPECT_EQ(v, before);
}

inline dda::Disc disc(double x, double y, double d, double rho, double vx = 0, double vy = 0)
{
    dda::Disc c;
    c.x = x; c.y = y; c.d = d; c.rho = rho; c.vx = vx; c.vy = vy;
    return c;
}

inline dda::Wall wall(double x0, double y0, double x1, double y1)
{
    dda::Wall w;
    w.x0 = x0; w.y0 = y0; w.x1 = x1; w.y1 = y1;
    return w;
}

//! Runs n explicit steps of dt.
inline void run(dda::World& world, dda::Integrator& integrator, double dt, long n)
{
    for (long s = 0; s < n; ++s) integrator.step(world, dt);
}

constexpr double pi = 3.14159265358979323846;

//! Cylinders under gravity tilted along +x, friction and damping: a pile on it slides, rolls
//! and collides (the pair-list and restart tests)
inline dda::SceneSettings slidingPile()
{
    dda::SceneSettings s;
    s.shape = dda::ParticleShape::cylinder;
    s.gx = 3.0;
    s.gy = -9.81;
    s.contact = {1e5, 8e4, 0.3, 0.1};
    return s;
}

//! Least-squares slope of v(t) over n samples; next() advances and returns {t, v}
template<class Next>
double leastSquaresSlope(long n, Next&& next)
{
    double st = 0, sv = 0, stt = 0, stv = 0;
    for (long k = 0; k < n; ++k)
    {
        const auto [t, v] = next();
        st += t; sv += v; stt += t*t; stv += t*v;
    }
    return (n*stv - st*sv)/(n*stt - st*st);
}

//! The state and the properties a body file (discs.csv, polygons.csv) keeps are the same
template<class Body>
void expectSameBody(const Body& back, const Body& body)
{
    EXPECT_EQ(back.x, body.x);
    EXPECT_EQ(back.y, body.y);
    EXPECT_EQ(back.theta, body.theta);
    EXPECT_EQ(back.vx, body.vx);
    EXPECT_EQ(back.vy, body.vy);
    EXPECT_EQ(back.omega, body.omega);
    EXPECT_EQ(back.rho, body.rho);
    EXPECT_EQ(back.fixed, body.fixed);
}

//! x(dt) is second order in dt: its errors against x(dt/16) at dt and dt/2 have the ratio 4
//! (2 for first order), within 3.5 to 4.5; what names the run in the line printed.
template<class X>
void expectSecondOrder(X x, double dt, const char* what)
{
    const double ref = x(dt/16.0);
    const double e1 = std::abs(x(dt) - ref), e2 = std::abs(x(dt/2.0) - ref);
    std::printf("%s: |x(dt) - x_ref| %.3e m, |x(dt/2) - x_ref| %.3e m, ratio %.3f\n", what, e1,
                e2, e1/e2);
    EXPECT_GT(e1/e2, 3.5);
    EXPECT_LT(e1/e2, 4.5);
}

} // namespace ddaTest
