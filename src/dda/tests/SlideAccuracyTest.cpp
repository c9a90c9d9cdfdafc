// Sliding accuracy of the energy-consistent integrator (DiscreteGradient.hpp, the tangential
// law): while a contact slips, its force is the Coulomb force of the step's algorithmic normal
// force, mu fN_{n+1/2}, so a slide is second order in dt also when the normal force varies.
// Undamped contacts throughout (the normal spring's vibration is not damped away).
#include "TestScenes.hpp"

#include "dda/ContactPass.hpp"
#include "dda/EnergyConsistentIntegrator.hpp"
#include "dda/World.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

using ddaTest::slide::pushedX;
using ddaTest::slide::slopeError;

TEST(SlideAccuracy, DiscOnASlopeWithAVibratingContactSlidesAtTheCoulombAcceleration)
{
    // Measured (2026-12-17) at dt = 1e-4: 2.3e-10 (cylinder) and 6.8e-8 (sphere: Newton's stop
    // at a third of the round-off floor, EnergyConsistentIntegrator.cpp; 1.6e-10 when each step
    // took three iterations); a slipping force kt (gT0' + cap)/2, which lags the normal force
    // by half a step, gives 1.6 % and 1.1 %.
    for (dda::ParticleShape shape : {dda::ParticleShape::cylinder, dda::ParticleShape::sphere}) {
        const double e = slopeError(shape, 1e-4);
        std::printf("slope, dt 1e-4: relative error of the distance %.3e\n", e);
        EXPECT_LT(std::abs(e), 2e-3);
        EXPECT_LT(std::abs(e), 1e-7);
    }
}

TEST(SlideAccuracy, SlideUnderAnOscillatingNormalLoadIsSecondOrderInDeltaT)
{
    // Measured (2026-12-17): ratio 4.05, 4.08, 3.94, 3.79 at dt = 8e-4, 4e-4, 2e-4, 1e-4
    // (errors 6.6e-7 ... 1.1e-8 m); below, the solver's round-off floor (1e-9 m) shows.
    ddaTest::expectSecondOrder([](double dt) { return pushedX(dt); }, 2e-4, "oscillating load");
}
