// The explicit integrator refuses unstable steps and never stores a non-finite state.
#include "TestScenes.hpp"
#include "dda/Error.hpp"
#include "dda/IntegratorFactory.hpp"

#include <gtest/gtest.h>

using namespace ddaTest;

TEST(ExplicitIntegrator, RefusesDeltaTAboveCriticalStepWithClearMessage)
{
    dda::SceneSettings s;
    s.contact = {1e7, 1e7, 0.5, 0.0};
    dda::World world(s, {disc(0, 0, 0.01, 2650), disc(0.02, 0, 0.01, 2650)});
    dda::ExplicitIntegrator verlet;
    const double dtMax = verlet.stableStep(world);
    // pair estimate: tangential m_eff = m/7 for spheres, 2 sqrt(m_eff/kt)
    const double m = world.discs[0].mass;
    EXPECT_NEAR(dda::explicitCriticalStep(world), 2.0*std::sqrt(m/7.0/1e7), 1e-12*dtMax);
    EXPECT_NO_THROW(verlet.step(world, dtMax));
    const double x0 = world.discs[0].x;
    try
    {
        verlet.step(world, 2.0*dtMax);
        FAIL() << "no error";
    }
    catch (const dda::Error& e)
    {
        const std::string m = e.what();
        EXPECT_NE(m.find("deltaT"), std::string::npos) << m;
        EXPECT_NE(m.find("critical step"), std::string::npos) << m;
        EXPECT_NE(m.find("kn = 1e+07"), std::string::npos) << m;
        EXPECT_NE(m.find("energyConsistent"), std::string::npos) << m;
    }
    EXPECT_EQ(world.discs[0].x, x0);
}

TEST(ExplicitIntegrator, CriticalStepFollowsDampingAndFrictionlessNormalSpring)
{
    dda::SceneSettings s = frictionless(1e6);
    s.contact.normalDamping = 0.5;
    dda::World pair(s, {disc(0, 0, 0.01, 2650), disc(1, 0, 0.01, 2650)});
    const double m = pair.discs[0].mass;
    EXPECT_NEAR(dda::explicitCriticalStep(pair),
                2.0*std::sqrt(0.5*m/1e6)*(std::sqrt(1.25) - 0.5), 1e-15);
    // one disc and a wall: the full mass; one disc alone: no contact, no limit
    dda::World onWall(s, {disc(0, 0, 0.01, 2650)}, {wall(-1, 0, 1, 0)});
    EXPECT_NEAR(dda::explicitCriticalStep(onWall),
                2.0*std::sqrt(m/1e6)*(std::sqrt(1.25) - 0.5), 1e-15);
    dda::World alone(s, {disc(0, 0, 0.01, 2650)});
    EXPECT_TRUE(std::isinf(dda::explicitCriticalStep(alone)));
}

TEST(ExplicitIntegrator, NonFiniteStepThrowsAndKeepsThePreviousState)
{
    dda::World world(frictionless(1e6, -9.81), {disc(0, 0.0049, 0.01, 2650, 1, 0)}, {wall(-1, 0, 1, 0)});
    dda::ExplicitIntegrator verlet;
    run(world, verlet, 1e-6, 10);
    const dda::Disc before = world.discs[0];
    const double t = world.time;
    const std::size_t contacts = world.contacts.size();
    world.discs[0].extFx = std::nan("");
    try { verlet.step(world, 1e-6); FAIL() << "no error"; }
    catch (const dda::Error& e) { EXPECT_NE(std::string(e.what()).find("non-finite"), std::string::npos); }
    EXPECT_EQ(world.discs[0].x, before.x);
    EXPECT_EQ(world.discs[0].vy, before.vy);
    EXPECT_EQ(world.time, t);
    EXPECT_EQ(world.contacts.size(), contacts);
}

TEST(World, RejectsBadSettingsNamingTheEntry)
{
    auto message = [](dda::SceneSettings s, std::vector<dda::Disc> d, std::vector<dda::Wall> w) {
        try { dda::World world(s, d, w); } catch (const dda::Error& e) { return std::string(e.what()); }
        return std::string();
    };
    dda::SceneSettings s;
    s.contact.kn = 0.0;
    EXPECT_NE(message(s, {}, {}).find("kn"), std::string::npos);
    s = {}; s.contact.mu = -1;
    EXPECT_NE(message(s, {}, {}).find("mu"), std::string::npos);
    s = {};
    EXPECT_NE(message(s, {disc(0, 0, -1, 2650)}, {}).find("disc 0: d"), std::string::npos);
    EXPECT_NE(message(s, {}, {wall(1, 1, 1, 1)}).find("zero length"), std::string::npos);
}

TEST(World, SelectsOnlyTheModelsTheSceneUses)
{
    dda::World bare(frictionless(1e6), {disc(0, 0, 1, 1)});
    EXPECT_FALSE(bare.models.walls);
    EXPECT_FALSE(bare.models.friction);
    EXPECT_FALSE(bare.models.damping);
    EXPECT_FALSE(bare.models.buoyancy);
    dda::SceneSettings s;
    s.contact = {1e6, 1e6, 0.0, 0.0};       // kt without mu: no tangential work
    s.fluid = dda::Fluid{};
    dda::World w(s, {disc(0, 0, 1, 1)}, {wall(0, 0, 1, 0)});
    EXPECT_TRUE(w.models.walls);
    EXPECT_FALSE(w.models.friction);
    EXPECT_TRUE(w.models.buoyancy);
}

TEST(IntegratorFactory, MakesByNameAndListsValidNamesForUnknown)
{
    EXPECT_STREQ(dda::makeIntegrator("explicit")->name(), "explicit");
    EXPECT_STREQ(dda::makeIntegrator("energyConsistent")->name(), "energyConsistent");
    try { dda::makeIntegrator("rk4"); FAIL() << "no error"; }
    catch (const dda::Error& e)
    {
        const std::string m = e.what();
        EXPECT_NE(m.find("'rk4'"), std::string::npos) << m;
        EXPECT_NE(m.find("explicit, energyConsistent"), std::string::npos) << m;
    }
}
