// The single-grain threshold of an angular grain: a square, a face down,
// on two fixed discs tips over the downstream disc at the shear statics predict
// (PolygonGrain.hpp): its corners rest on the discs, so the line from the pivot to
// the centroid is at beta = 45 degrees (the disc's 60 degrees replaced) and F_l + F_d = W.
#include "dda/polygons/PolygonGrain.hpp"
#include "dda/LingCriterion.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace {

constexpr double pi = 3.14159265358979323846;

dda::SingleGrainSettings settings(double mu)
{
    dda::SingleGrainSettings s;
    s.shape = dda::ParticleShape::sphere;
    s.fluid = {1000.0, 1e-6};
    s.rhoS = 2650.0;
    s.contact = {1e7, 1e7, mu, 0.0};
    s.window = 10.0;
    return s;
}

} // namespace

TEST(PolygonGrain, SquareRestsOnItsCornersAtFortyFiveDegrees)
{
    const double d = 1e-3;
    dda::PolygonGrainShape square;
    square.sides = 4;
    const dda::SingleGrainThreshold t(settings(1.0), square, d);
    // corner (s/2, y_c) on the disc (d/2, 0): the pivot-centroid line is at 45 degrees, less
    // the penalty's shift (overlap ~ 1/knScaled of d)
    EXPECT_NEAR(t.tippingAngle(), pi/4, 1e-3);
    EXPECT_LT(t.staticOverlap(), 1e-3);
    // the seat carries W: at rest for u* = 0
    EXPECT_FALSE(t.isMoving(0.0).moving);
    // tipping about a corner needs mu = tan(45 deg - 6.5 deg): the corner's normal leans
    // upstream by asin((d - s)/d) = 6.5 deg, s = d sqrt(pi)/2
    const double s = 0.5*d*std::sqrt(pi);
    const double lean = std::asin((d - s)/d);
    EXPECT_NEAR(t.tippingFriction(), std::tan(pi/4 - lean), 0.02);
}

TEST(PolygonGrain, SquareTipsAtTheStaticsEstimate)
{
    // mu 1 > 0.8 needed at the pivot: tipping, not sliding
    for (double d : {1e-4, 1e-3})
    {
        dda::PolygonGrainShape square;
        square.sides = 4;
        const dda::SingleGrainThreshold t(settings(1.0), square, d);
        const double estimate = t.tippingTheta();
        const dda::ThresholdSearch r = t.bisection(0.002, t.uStarOfTheta(estimate));
        std::printf("square d = %g m: theta %.5f [%.5f, %.5f], statics (beta %.3f deg) %.5f, "
                    "relative deviation %.2e, mode %s, %d runs\n", d, r.theta, r.thetaLo,
                    r.thetaHi, t.tippingAngle()*180/pi, estimate, r.theta/estimate - 1,
                    dda::toString(r.mode), r.runs);
        // the bracket is 0.2 % wide; the penalty moves the pivot by the overlap (< 1e-3 d):
        // 0.5 % covers both
        EXPECT_NEAR(r.theta, estimate, 5e-3*estimate);
        EXPECT_EQ(r.mode, dda::MotionMode::rolling);
        // the angular grain holds more than the disc: tan 45 < tan 60 on the drag
        const double disc = dda::lingCriticalShear(dda::ThresholdLimit::rolling, d, 2650, 9.81,
                                                   {1000, 1e-6}, {}).theta;
        EXPECT_GT(r.theta, disc);
    }
}

TEST(PolygonGrain, LowFrictionSquareSlidesBelowTheTippingEstimate)
{
    dda::PolygonGrainShape square;
    square.sides = 4;
    const dda::SingleGrainThreshold t(settings(0.5), square, 1e-3);
    ASSERT_GT(t.tippingFriction(), 0.5);
    const dda::ThresholdSearch r = t.bisection(0.01, t.uStarOfTheta(t.tippingTheta()));
    EXPECT_LT(r.thetaHi, t.tippingTheta());
}

TEST(PolygonGrain, SeatedSquareTouchesBothDiscsSymmetrically)
{
    // regression: libccd's GJK missed one of the two mirror-image shallow contacts
    dda::PolygonGrainShape square;
    square.sides = 4;
    const dda::SingleGrainThreshold t(settings(1.0), square, 1e-3);
    const dda::World& s = t.scene();
    ASSERT_EQ(s.contacts.size(), 2u);
    const dda::Contact& a = s.contacts.contacts[0];
    const dda::Contact& b = s.contacts.contacts[1];
    EXPECT_NEAR(a.fN, b.fN, 1e-9*a.fN);
    EXPECT_NEAR(a.px, -b.px, 1e-12);
    // the two carry W: 2 fN n_y = W
    EXPECT_NEAR(-(a.fN*a.ny + b.fN*b.ny), t.weight(), 1e-9*t.weight());
}
