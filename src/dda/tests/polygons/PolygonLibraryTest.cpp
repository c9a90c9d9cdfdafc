// The polygon module's contract with the disc library: discs-only scenes never
// reach libccd; the integrators by name; mass properties;
// polygons.csv, polygonContacts.csv, restarts and VTK.
#include "PolygonTestScenes.hpp"
#include "TestScenes.hpp"
#include "dda/ContactPass.hpp"
#include "dda/EnergyConsistentIntegrator.hpp"
#include "dda/Error.hpp"
#include "dda/IntegratorFactory.hpp"
#include "dda/ExplicitIntegrator.hpp"
#include "dda/polygons/PolygonCollision.hpp"
#include "dda/polygons/PolygonIo.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

using namespace ddaPolyTest;

namespace {

dda::Disc disc(double x, double y, double d)
{
    dda::Disc c;
    c.x = x; c.y = y; c.d = d;
    return c;
}

std::string tempPath(const std::string& name)
{
    return (std::filesystem::temp_directory_path()
            / ("ddaPolygonTest_" + std::to_string(::getpid()) + "_" + name)).string();
}

} // namespace

TEST(PolygonLibrary, DiscsOnlySceneNeverCallsLibccd)
{
    const long before = dda::poly::libccdCalls();
    // a small pile on a floor, both integrators
    dda::SceneSettings s = settings(1e6, 1e6, 0.5, 0.3, 0.0, -g);
    std::vector<dda::Disc> discs = {disc(0, 0.005, 0.01), disc(0.0101, 0.005, 0.01),
                                    disc(0.005, 0.0137, 0.01)};
    {
        dda::World world(s, discs, {wall(-1, 0, 1, 0)});
        dda::ExplicitIntegrator verlet;
        for (int n = 0; n < 200; ++n) verlet.step(world, 0.5*verlet.stableStep(world));
        dda::EnergyConsistentIntegrator implicit;
        for (int n = 0; n < 20; ++n) implicit.step(world, 1e-4);
        EXPECT_FALSE(world.contacts.empty());
    }
    {
        // and a World without polygons: disc contacts only
        dda::World scene(s, discs, {wall(-1, 0, 1, 0)}, {});
        dda::ExplicitIntegrator verlet;
        for (int n = 0; n < 200; ++n) verlet.step(scene, 0.5*verlet.stableStep(scene));
        EXPECT_FALSE(scene.contacts.empty());
    }
    EXPECT_EQ(dda::poly::libccdCalls(), before);

    // a polygon in the scene does reach it
    dda::World scene(s, discs, {wall(-1, 0, 1, 0)},
                            {dda::rectanglePolygon(0.01, 0.01, 0.03, 0.005, 2650, false)});
    dda::ExplicitIntegrator verlet;
    for (int n = 0; n < 10; ++n) verlet.step(scene, 0.5*verlet.stableStep(scene));
    EXPECT_GT(dda::poly::libccdCalls(), before);
}

TEST(PolygonLibrary, IntegratorsByName)
{
    EXPECT_STREQ(dda::makeIntegrator("explicit")->name(), "explicit");
    EXPECT_STREQ(dda::makeIntegrator("energyConsistent")->name(), "energyConsistent");
    try
    {
        dda::makeIntegrator("verlet");
        FAIL() << "an unknown integrator name was accepted";
    }
    catch (const dda::Error& e)
    {
        const std::string m = e.what();
        EXPECT_NE(m.find("verlet"), std::string::npos) << m;
        EXPECT_NE(m.find("explicit, energyConsistent"), std::string::npos) << m;
    }
}

TEST(PolygonBodyGeometry, MassPropertiesFromTheGeometry)
{
    const double a = 0.01, rho = 2650;
    // square, cylinder: m = rho a^2, I = m a^2/6
    dda::PolygonBody sq = dda::makePolygon({{0, 0}, {a, 0}, {a, a}, {0, a}}, rho, false);
    EXPECT_NEAR(sq.x, 0.5*a, 1e-18);
    EXPECT_NEAR(sq.y, 0.5*a, 1e-18);
    dda::computeMassProperties(sq, dda::ParticleShape::cylinder);
    EXPECT_NEAR(sq.mass, rho*a*a, 1e-12*rho*a*a);
    EXPECT_NEAR(sq.inertia, sq.mass*a*a/6.0, 1e-12*sq.mass*a*a);
    EXPECT_NEAR(sq.boundingRadius, a*std::sqrt(0.5), 1e-15);
    // sphere: V = (2/3) d_eq A with d_eq = sqrt(4A/pi); I = 4/5 of the prism's per unit mass
    dda::computeMassProperties(sq, dda::ParticleShape::sphere);
    const double dEq = std::sqrt(4.0*a*a/pi);
    EXPECT_NEAR(sq.volume, pi*dEq*dEq*dEq/6.0, 1e-12*sq.volume);
    EXPECT_NEAR(sq.inertia, 0.8*sq.mass*a*a/6.0, 1e-12*sq.inertia);
    // right triangle (0,0),(3,0),(0,3) [cm]: centroid (1,1), J = A (b^2 + h^2)/18
    const double c = 0.01;
    dda::PolygonBody tri = dda::makePolygon({{0, 0}, {3*c, 0}, {0, 3*c}}, rho, false);
    EXPECT_NEAR(tri.x, c, 1e-15);
    EXPECT_NEAR(tri.y, c, 1e-15);
    EXPECT_NEAR(tri.inertia, rho*4.5*c*c*(18*c*c)/18.0, 1e-12*tri.inertia);
    // a regular n-gon tends to the disc: I -> m R^2/2
    dda::PolygonBody ngon = dda::regularPolygon(256, a, 0, 0, rho, false);
    EXPECT_NEAR(ngon.inertia/(ngon.mass*a*a), 0.5, 1e-3);
}

TEST(PolygonBodyGeometry, RejectsClockwiseNonConvexAndDegeneratePolygons)
{
    EXPECT_THROW(dda::makePolygon({{0, 0}, {0, 1}, {1, 1}, {1, 0}}, 2650, false), dda::Error);  // cw
    EXPECT_THROW(dda::makePolygon({{0, 0}, {2, 0}, {1, 0.2}, {2, 2}, {0, 2}}, 2650, false), dda::Error);
    EXPECT_THROW(dda::makePolygon({{0, 0}, {1, 0}}, 2650, false), dda::Error);
    EXPECT_THROW(dda::makePolygon({{0, 0}, {1, 0}, {2, 0}}, 2650, false), dda::Error);  // collinear
    EXPECT_THROW(dda::makePolygon({{0, 0}, {1, 0}, {0, 1}}, -1.0, false), dda::Error);
}

TEST(PolygonIo, CsvRoundTripIsExact)
{
    std::vector<dda::PolygonBody> polys = {
        dda::rectanglePolygon(0.01, 0.005, 0.1, 0.2, 2650, false),
        dda::regularPolygon(5, 0.004, -0.3, 0.1, 2500, true, 0.3),
        dda::makePolygon({{0, 0}, {0.01, 0}, {0.003, 0.007}}, 2700, false)};
    polys[0].theta = 0.7; polys[0].vx = 0.1; polys[0].vy = -0.2; polys[0].omega = 3.0;
    const std::string path = tempPath("polygons.csv");
    dda::writePolygonsCsv(path, polys);
    {
        std::ifstream in(path);
        std::string header;
        std::getline(in, header);
        EXPECT_EQ(header, "id,x,y,theta,vx,vy,omega,fixed,rho,nVertices,vertices");
    }
    const std::vector<dda::PolygonBody> back = dda::readPolygonsCsv(path);
    ASSERT_EQ(back.size(), polys.size());
    for (std::size_t a = 0; a < polys.size(); ++a)
    {
        ddaTest::expectSameBody(back[a], polys[a]);
        ASSERT_EQ(back[a].local.size(), polys[a].local.size());
        for (std::size_t j = 0; j < polys[a].local.size(); ++j)
        {
            EXPECT_EQ(back[a].local[j].x, polys[a].local[j].x);
            EXPECT_EQ(back[a].local[j].y, polys[a].local[j].y);
        }
    }
    std::remove(path.c_str());
}

TEST(PolygonIo, MalformedCsvNamesLineAndColumn)
{
    const std::string path = tempPath("bad.csv");
    {
        std::ofstream out(path);
        out << "id,x,y,theta,vx,vy,omega,fixed,rho,nVertices,vertices\n"
            << "0,0,0,0,0,0,0,0,2650,3,0 0 1 0 0\n";
    }
    try { dda::readPolygonsCsv(path); FAIL(); }
    catch (const dda::CsvError& e) { EXPECT_EQ(e.line, 2); EXPECT_EQ(e.column, "vertices"); }
    {
        std::ofstream out(path);
        out << "id,x,y,theta,vx,vy,omega,fixed,rho,nVertices,vertices\n"
            << "0,0,0,0,0,0,0,0,2650,3,0 0 0 1 1 0\n";   // clockwise
    }
    try { dda::readPolygonsCsv(path); FAIL(); }
    catch (const dda::CsvError& e) { EXPECT_EQ(e.line, 2); EXPECT_EQ(e.column, "vertices"); }
    std::remove(path.c_str());
}

TEST(PolygonIo, VtkWritesOnePolygonCellPerBody)
{
    dda::SceneSettings s = settings(1e6, 0, 0, 0);
    dda::World scene(s, {}, {}, {dda::rectanglePolygon(0.01, 0.01, 0, 0, 2650, false),
                                        dda::regularPolygon(6, 0.005, 0.02, 0, 2650, false)});
    const std::string path = tempPath("polygons.vtk");
    dda::writePolygonsVtk(path, scene);
    std::ifstream in(path);
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string t = ss.str();
    EXPECT_NE(t.find("POINTS 10 double"), std::string::npos);
    EXPECT_NE(t.find("POLYGONS 2 12"), std::string::npos);
    EXPECT_NE(t.find("4 0 1 2 3"), std::string::npos);
    EXPECT_NE(t.find("6 4 5 6 7 8 9"), std::string::npos);
    EXPECT_NE(t.find("CELL_DATA 2"), std::string::npos);
    std::remove(path.c_str());
}

TEST(PolygonIo, RestartContinuesExactlyAsTheUninterruptedRun)
{
    // a block sliding on a slope against a disc: polygon-wall and polygon-disc history
    dda::SceneSettings s = settings(1e6, 1e6, 0.5, 0.3, 0.6*g, -0.8*g);
    dda::Disc d = disc(0.0101, 0.005, 0.01);   // 1e-4 from the block's right face
    d.fixed = true;
    const std::vector<dda::Wall> walls = {wall(-1, 0, 1, 0)};
    dda::World a(s, {d}, walls, {dda::rectanglePolygon(0.01, 0.01, 0.0, 0.005, 2650, false)});
    dda::ExplicitIntegrator verlet;
    const double dt = 0.5*verlet.stableStep(a);
    run(a, verlet, dt, 300);
    const std::string dir = tempPath("restart");
    std::filesystem::create_directories(dir);
    dda::writePolygonRestart(dir, a);
    dda::World b = dda::readPolygonRestart(dir, s, walls);
    int withDisc = 0;
    for (const dda::Contact& c : a.contacts.contacts)
        withDisc += c.kind == dda::ContactKind::polygonDisc ? 1 : 0;
    EXPECT_EQ(withDisc, 1);
    ASSERT_EQ(b.contacts.size(), a.contacts.size());
    dda::ExplicitIntegrator verlet2;
    run(a, verlet, dt, 300);
    run(b, verlet2, dt, 300);
    EXPECT_EQ(b.polygons[0].x, a.polygons[0].x);
    EXPECT_EQ(b.polygons[0].y, a.polygons[0].y);
    EXPECT_EQ(b.polygons[0].theta, a.polygons[0].theta);
    EXPECT_EQ(b.polygons[0].vx, a.polygons[0].vx);
    EXPECT_EQ(b.energy.total(), a.energy.total());
    EXPECT_EQ(b.time, a.time);
    std::filesystem::remove_all(dir);
}
