// Fluid forces on exposed discs (GrainFluidForces.hpp): Ling's drag along the flow and lift along the bed normal, at the disc centre.
#include "dda/Error.hpp"
#include "dda/GrainFluidForces.hpp"
#include "dda/World.hpp"

#include "TestScenes.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace dda;

namespace {

const Fluid water{1000.0, 1.0e-6};

ExposedGrain grainAt(std::size_t disc, double uStar, double flowX = 1, double flowY = 0,
                     double normalX = 0, double normalY = 1)
{
    ExposedGrain g;
    g.disc = disc; g.uStar = uStar;
    g.flowX = flowX; g.flowY = flowY; g.normalX = normalX; g.normalY = normalY;
    return g;
}

} // namespace

TEST(GrainFluidForces, LaminarSphereGetsStokesDragAndSaffmanLiftInNewtons)
{
    // u* = 0.01 m/s, d = 0.1 mm: Re* = 1 (laminar). tau = 0.1 Pa.
    // F_d = (3/2) pi tau d^2 = 4.71239e-9 N, F_l = (1/2) Re* tau d^2 = 5e-10 N (physics.md).
    const GrainFluidForces model(water, FluidForceSettings{}, ParticleShape::sphere);
    const GrainLoad l = model.load(1e-4, grainAt(0, 0.01));
    EXPECT_NEAR(l.drag, 4.71238898e-9, 1e-17);
    EXPECT_NEAR(l.lift, 5.0e-10, 1e-18);
    EXPECT_DOUBLE_EQ(l.fx, l.drag);
    EXPECT_DOUBLE_EQ(l.fy, l.lift);
    EXPECT_TRUE(l.sphere.laminar);
    EXPECT_DOUBLE_EQ(model.shapeFactor(1e-4), 1.0);
}

TEST(GrainFluidForces, TurbulentSphereAtTheNewtonCap)
{
    // u* = 0.05 m/s, d = 1 cm: Re* = 500, V_f = 2.5 u* ln 15 = 0.3385063 m/s, Re_p = 3385 > 1000
    // so C_d = 0.44: F_d = (pi/8) 0.44 rho V_f^2 d^2 = 1.9799126e-3 N;
    // G = 5 u*/d = 25 1/s: F_l = rho nu^0.5 d^2 V_f G^0.5 = 1.6925314e-4 N.
    const GrainFluidForces model(water, FluidForceSettings{}, ParticleShape::sphere);
    const GrainLoad l = model.load(0.01, grainAt(0, 0.05));
    EXPECT_FALSE(l.sphere.laminar);
    EXPECT_NEAR(l.sphere.Vf, 0.338506275, 1e-9);
    EXPECT_NEAR(l.drag, 1.979912557e-3, 1e-12);
    EXPECT_NEAR(l.lift, 1.692531376e-4, 1e-13);
}

TEST(GrainFluidForces, DragAlongTheFlowLiftAlongTheNormalOnASlopingBed)
{
    // bed inclined at 20 degrees; directions given unnormalised (scaled by 3 and 0.5)
    const double a = 20.0*ddaTest::pi/180.0;
    const GrainFluidForces model(water, FluidForceSettings{}, ParticleShape::sphere);
    const GrainLoad flat = model.load(1e-3, grainAt(0, 0.02));
    const GrainLoad l = model.load(1e-3, grainAt(0, 0.02, 3*std::cos(a), 3*std::sin(a),
                                                 -0.5*std::sin(a), 0.5*std::cos(a)));
    EXPECT_NEAR(l.fx, flat.drag*std::cos(a) - flat.lift*std::sin(a), 1e-15);
    EXPECT_NEAR(l.fy, flat.drag*std::sin(a) + flat.lift*std::cos(a), 1e-15);
    EXPECT_NEAR(std::hypot(l.fx, l.fy), std::hypot(flat.drag, flat.lift), 1e-15);
}

TEST(GrainFluidForces, CylinderCarriesTheSpheresForcePerUnitVolume)
{
    // cylinder load [N/m] = sphere force x V_cyl/V_sph = x 3/(2 d): F/W is the sphere's
    const double d = 2e-3, rhoS = 2650, g = 9.81;
    const GrainFluidForces sph(water, FluidForceSettings{}, ParticleShape::sphere);
    const GrainFluidForces cyl(water, FluidForceSettings{}, ParticleShape::cylinder);
    const GrainLoad ls = sph.load(d, grainAt(0, 0.03));
    const GrainLoad lc = cyl.load(d, grainAt(0, 0.03));
    EXPECT_DOUBLE_EQ(cyl.shapeFactor(d), 750.0);
    EXPECT_NEAR(lc.drag, 750.0*ls.drag, 1e-12*lc.drag);
    EXPECT_NEAR(lc.lift, 750.0*ls.lift, 1e-12*lc.lift);
    const double Wsph = (rhoS - water.rho)*g*grainVolume(ParticleShape::sphere, d);
    const double Wcyl = (rhoS - water.rho)*g*grainVolume(ParticleShape::cylinder, d);
    EXPECT_NEAR(lc.drag/Wcyl, ls.drag/Wsph, 1e-12);
    EXPECT_NEAR(lc.lift/Wcyl, ls.lift/Wsph, 1e-12);
}

TEST(GrainFluidForces, SpaldingOptionPassesThrough)
{
    FluidForceSettings s;
    s.velocityModel = VelocityModel::spalding;
    const GrainFluidForces model(water, s, ParticleShape::sphere);
    const GrainLoad l = model.load(1e-3, grainAt(0, 0.02));
    const GrainFlowForces ref = spaldingForces(0.02, 1e-3, water, s);
    EXPECT_DOUBLE_EQ(l.drag, ref.drag);
    EXPECT_DOUBLE_EQ(l.lift, ref.lift);
}

TEST(GrainFluidForces, ApplySetsOnlyTheListedDiscsAndScalesByTheLoadFactor)
{
    SceneSettings s;
    s.fluid = water;
    World world(s, {ddaTest::disc(0, 0, 1e-3, 2650), ddaTest::disc(2e-3, 0, 1e-3, 2650),
                    ddaTest::disc(4e-3, 0, 1e-3, 2650)});
    world.discs[0].extTorque = 7.0;
    world.discs[2].extFx = -1.0;
    const GrainFluidForces model(water, FluidForceSettings{}, ParticleShape::sphere);
    const std::vector<GrainLoad> loads = model.apply(world, {grainAt(0, 0.02), grainAt(1, 0.01)}, 0.25);
    ASSERT_EQ(loads.size(), 2u);
    EXPECT_DOUBLE_EQ(world.discs[0].extFx, 0.25*loads[0].fx);
    EXPECT_DOUBLE_EQ(world.discs[0].extFy, 0.25*loads[0].fy);
    EXPECT_DOUBLE_EQ(world.discs[0].extTorque, 7.0);  // forces at the centre: torque untouched
    EXPECT_DOUBLE_EQ(world.discs[1].extFx, 0.25*loads[1].fx);
    EXPECT_DOUBLE_EQ(world.discs[2].extFx, -1.0);     // not listed: untouched
    EXPECT_GT(loads[0].drag, loads[1].drag);

    // a bad index changes nothing
    EXPECT_THROW(model.apply(world, {grainAt(0, 0.5), grainAt(3, 0.01)}), Error);
    EXPECT_DOUBLE_EQ(world.discs[0].extFx, 0.25*loads[0].fx);
}

TEST(GrainFluidForces, RejectsBadInput)
{
    const GrainFluidForces model(water, FluidForceSettings{}, ParticleShape::sphere);
    EXPECT_THROW(model.load(1e-3, grainAt(0, -0.01)), Error);
    EXPECT_THROW(model.load(1e-3, grainAt(0, std::nan(""))), Error);
    EXPECT_THROW(model.load(0.0, grainAt(0, 0.01)), Error);
    EXPECT_THROW(model.load(1e-3, grainAt(0, 0.01, 0, 0)), Error);           // no flow direction
    EXPECT_THROW(model.load(1e-3, grainAt(0, 0.01, 1, 0, 0, 0)), Error);     // no normal
    EXPECT_THROW(model.load(1e-3, grainAt(0, 0.01, 1, 0.1, 0, 1)), Error);   // flow not along bed
    EXPECT_THROW(GrainFluidForces(Fluid{0.0, 1e-6}, FluidForceSettings{}, ParticleShape::sphere),
                 Error);
}

TEST(GrainFluidForces, ASceneWithoutFluidForcesBuildsNone)
{
    SceneSettings scene;
    EXPECT_FALSE(makeGrainFluidForces(scene, std::nullopt).has_value());
    // forces asked for without a fluid: an error naming what is missing
    try { makeGrainFluidForces(scene, FluidForceSettings{}); FAIL() << "no error"; }
    catch (const Error& e) { EXPECT_NE(std::string(e.what()).find("fluid"), std::string::npos); }
    scene.fluid = water;
    scene.shape = ParticleShape::cylinder;
    const auto model = makeGrainFluidForces(scene, FluidForceSettings{});
    ASSERT_TRUE(model.has_value());
    EXPECT_EQ(model->shape(), ParticleShape::cylinder);
}
