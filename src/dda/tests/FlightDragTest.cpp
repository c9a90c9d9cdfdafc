// Schiller-Naumann drag on grains in flight (FlightDrag.hpp), against the formula of
// physics.md written in its C_d form, F = (pi/8) C_d rho_f w^2 d^2.
#include "dda/Error.hpp"
#include "dda/FlightDrag.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace dda;

namespace {

const Fluid water{1000.0, 1.0e-6};
constexpr double pi = 3.14159265358979323846;

double cdForm(double d, double w)
{
    const double Re = w*d/water.nu;
    const double Cd = Re > 1000.0 ? 0.44 : 24.0/Re*(1.0 + 0.15*std::pow(Re, 0.687));
    return pi/8.0*Cd*water.rho*w*w*d*d;
}

} // namespace

TEST(FlightDrag, SphereAtReynolds100MatchesTheSchillerNaumannFormula)
{
    // d = 1 mm, slip 0.1 m/s along +x: Re_p = 100, C_d = 1.0917311, F = 4.2872180e-6 N
    const FlightDrag drag(water, FluidForceSettings{}, ParticleShape::sphere);
    const FlightLoad l = drag.load(1e-3, 0.3, 0.0, 0.2, 0.0);
    EXPECT_NEAR(l.Rep, 100.0, 1e-9);
    EXPECT_NEAR(l.Cd, 1.0917310910948732, 1e-12);
    EXPECT_NEAR(l.fx, 4.287217969349029e-6, 1e-18);
    EXPECT_NEAR(l.fx, cdForm(1e-3, 0.1), 1e-15*l.fx);
    EXPECT_EQ(l.fy, 0.0);
}

TEST(FlightDrag, NewtonCapAboveReynolds1000)
{
    // d = 1 cm, slip 0.5 m/s: Re_p = 5000, C_d = 0.44, F = 4.3196899e-3 N
    const FlightDrag drag(water, FluidForceSettings{}, ParticleShape::sphere);
    const FlightLoad l = drag.load(0.01, 0.0, 0.0, 0.0, -0.5);   // falling grain: drag up
    EXPECT_DOUBLE_EQ(l.Cd, 0.44);
    EXPECT_NEAR(l.fy, 4.319689898685965e-3, 1e-15);
    EXPECT_EQ(l.fx, 0.0);
}

TEST(FlightDrag, ForceOpposesTheSlipInAnyDirectionAndVanishesWithIt)
{
    const FlightDrag drag(water, FluidForceSettings{}, ParticleShape::sphere);
    // slip (u - v) = (0.03, -0.04): |w| = 0.05
    const FlightLoad l = drag.load(5e-4, 0.1, 0.0, 0.07, 0.04);
    EXPECT_NEAR(l.slip, 0.05, 1e-15);
    const double F = cdForm(5e-4, 0.05);
    EXPECT_NEAR(l.fx, 0.6*F, 1e-13*F);
    EXPECT_NEAR(l.fy, -0.8*F, 1e-13*F);
    const FlightLoad still = drag.load(5e-4, 0.2, -0.1, 0.2, -0.1);
    EXPECT_EQ(still.fx, 0.0);
    EXPECT_EQ(still.fy, 0.0);
    EXPECT_EQ(still.Cd, 0.0);
    // the Stokes limit: 3 pi rho nu d per unit slip
    EXPECT_NEAR(drag.dragRate(5e-4, 0.0), 3.0*pi*1000.0*1e-6*5e-4, 1e-20);
}

TEST(FlightDrag, CylinderCarriesTheSphereForcePerUnitVolume)
{
    // V_cyl/V_sph = (pi d^2/4)/(pi d^3/6) = 3/(2 d)
    const FlightDrag sphere(water, FluidForceSettings{}, ParticleShape::sphere);
    const FlightDrag cylinder(water, FluidForceSettings{}, ParticleShape::cylinder);
    const double d = 2e-4;
    const FlightLoad s = sphere.load(d, 0.01, 0.0, 0.0, 0.0);
    const FlightLoad c = cylinder.load(d, 0.01, 0.0, 0.0, 0.0);
    EXPECT_NEAR(c.fx, s.fx*1.5/d, 1e-14*c.fx);
    EXPECT_NEAR(c.fx/grainVolume(ParticleShape::cylinder, d),
                s.fx/grainVolume(ParticleShape::sphere, d), 1e-12*c.fx/(d*d));
}

TEST(FlightDrag, TerminalSpeedBalancesTheSubmergedWeight)
{
    const FluidForceSettings settings;
    for (ParticleShape shape : {ParticleShape::sphere, ParticleShape::cylinder})
    {
        // d = 1 mm quartz: w = 0.15510134 m/s (Re_p 155), the same for both shapes
        const double w = terminalSettlingSpeed(shape, 1e-3, 2650.0, 9.81, water, settings);
        EXPECT_NEAR(w, 0.15510134231318196, 1e-12);
        const FlightDrag drag(water, settings, shape);
        const double W = 1650.0*9.81*grainVolume(shape, 1e-3);
        EXPECT_NEAR(drag.load(1e-3, 0.0, 0.0, 0.0, -w).fy, W, 1e-12*W);
    }
    // Stokes limit: d = 10 um, w_St = (s - 1) g d^2/(18 nu) = 8.9925e-5 m/s, Re_p 9e-4; the
    // Schiller-Naumann correction slows it by 0.15 Re_p^0.687 = 1.2e-3
    const double wSt = 1.65*9.81*1e-10/(18.0*1e-6);
    const double w = terminalSettlingSpeed(ParticleShape::sphere, 1e-5, 2650.0, 9.81, water, settings);
    const double Re = w*1e-5/water.nu;
    EXPECT_NEAR(w, wSt/(1.0 + 0.15*std::pow(Re, 0.687)), 1e-13*wSt);
    EXPECT_LT(w, wSt);
    EXPECT_GT(w, 0.998*wSt);
    // Newton regime: d = 2 cm, w = sqrt(4 (s - 1) g d/(3 C_d)) = 0.98858 m/s (Re_p 2e4)
    const double wN = terminalSettlingSpeed(ParticleShape::sphere, 0.02, 2650.0, 9.81, water, settings);
    EXPECT_NEAR(wN, std::sqrt(4.0*1.65*9.81*0.02/(3.0*0.44)), 1e-12);
}

TEST(FlightDrag, RejectsBadInput)
{
    EXPECT_THROW(FlightDrag(Fluid{0.0, 1e-6}, FluidForceSettings{}, ParticleShape::sphere), Error);
    const FlightDrag drag(water, FluidForceSettings{}, ParticleShape::sphere);
    EXPECT_THROW(drag.load(0.0, 0, 0, 0, 0), Error);
    EXPECT_THROW(drag.load(1e-3, NAN, 0, 0, 0), Error);
    EXPECT_THROW(terminalSettlingSpeed(ParticleShape::sphere, 1e-3, 1000.0, 9.81, water,
                                       FluidForceSettings{}), Error);
}
