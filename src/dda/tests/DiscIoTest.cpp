// discs.csv and contacts.csv: exact round trips, errors that name line, column and value.
#include "TestScenes.hpp"
#include "dda/ContactIo.hpp"
#include "dda/DiscIo.hpp"
#include "dda/Error.hpp"
#include "dda/VtkWriter.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <unistd.h>

using namespace ddaTest;

namespace {

std::string tempPath(const std::string& name)
{
    return "/tmp/ddaTests_" + std::to_string(::getpid()) + "_" + name;
}

std::string writeFile(const std::string& name, const std::string& text)
{
    const std::string p = tempPath(name);
    std::ofstream(p) << text;
    return p;
}

std::string readFile(const std::string& p)
{
    std::ifstream in(p);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

//! The CsvError message of reading text, or "" when it reads.
std::string csvError(const std::string& text)
{
    const std::string p = writeFile("bad.csv", text);
    try { dda::readDiscsCsv(p); }
    catch (const dda::CsvError& e) { std::remove(p.c_str()); return e.what(); }
    std::remove(p.c_str());
    return "";
}

} // namespace

TEST(DiscCsv, RoundTripIsExact)
{
    std::vector<dda::Disc> discs;
    for (int a = 0; a < 20; ++a)
    {
        dda::Disc c = disc(0.1*a + 1.0/3.0, -std::sqrt(2.0 + a), 1e-3*(1 + a) + 1e-17, 2650.0 + a/7.0,
                           1.0/(a + 3.0), -1e-300*a);
        c.theta = 123.456789e10/(a + 1);
        c.omega = -std::exp(double(a));
        c.fixed = a % 3 == 0;
        discs.push_back(c);
    }
    const std::string p = tempPath("discs.csv");
    dda::writeDiscsCsv(p, discs);
    EXPECT_EQ(readFile(p).substr(0, 39), "id,x,y,theta,vx,vy,omega,d,fixed,rho\n0,");
    const std::vector<dda::Disc> back = dda::readDiscsCsv(p);
    std::remove(p.c_str());
    ASSERT_EQ(back.size(), discs.size());
    for (std::size_t a = 0; a < discs.size(); ++a)
    {
        expectSameBody(back[a], discs[a]);
        EXPECT_EQ(back[a].d, discs[a].d);
    }
}

TEST(DiscCsv, OptionalColumnsInAnyOrderTakeDefaults)
{
    const std::string p = writeFile("ok.csv", "# a comment\n d , y,x ,fixed\n0.01,2,1,1\n\n0.02,4,3,0\n");
    dda::DiscDefaults defaults;
    defaults.rho = 1500.0;
    const auto discs = dda::readDiscsCsv(p, defaults);
    std::remove(p.c_str());
    ASSERT_EQ(discs.size(), 2u);
    EXPECT_EQ(discs[1].x, 3.0);
    EXPECT_EQ(discs[1].y, 4.0);
    EXPECT_EQ(discs[1].d, 0.02);
    EXPECT_EQ(discs[0].rho, 1500.0);
    EXPECT_TRUE(discs[0].fixed);
    EXPECT_FALSE(discs[1].fixed);
    EXPECT_EQ(discs[1].vx, 0.0);
}

TEST(DiscCsv, BadFilesNameLineColumnAndValue)
{
    auto has = [](const std::string& msg, const std::string& part) {
        return msg.find(part) != std::string::npos;
    };
    std::string m = csvError("x,y,d\n0,0,0.01\n1,0,-0.5\n");
    EXPECT_TRUE(has(m, "line 3") && has(m, "column 'd'") && has(m, "'-0.5'") && has(m, "> 0")) << m;
    m = csvError("x,y,d,rho\n0,0,0.01,0\n");
    EXPECT_TRUE(has(m, "line 2") && has(m, "column 'rho'") && has(m, "'0'")) << m;
    m = csvError("x,y,d\n0,0,0.01\n0,1.2.3,0.01\n");
    EXPECT_TRUE(has(m, "line 3") && has(m, "column 'y'") && has(m, "'1.2.3'") && has(m, "number")) << m;
    m = csvError("x,y,d\n0,nan,0.01\n");
    EXPECT_TRUE(has(m, "line 2") && has(m, "column 'y'") && has(m, "'nan'") && has(m, "finite number")) << m;
    m = csvError("x,y,d\n1e999,0,0.01\n");
    EXPECT_TRUE(has(m, "line 2") && has(m, "column 'x'") && has(m, "'1e999'") && has(m, "finite number")) << m;
    m = csvError("x,y,d\n0,,0.01\n");
    EXPECT_TRUE(has(m, "line 2") && has(m, "column 'y'") && has(m, "missing")) << m;
    m = csvError("x,y,d\n0,0\n");
    EXPECT_TRUE(has(m, "line 2") && has(m, "expected 3 fields")) << m;
    m = csvError("x,y\n0,0\n");
    EXPECT_TRUE(has(m, "line 1") && has(m, "column 'd'") && has(m, "required")) << m;
    m = csvError("x,y,d,colour\n0,0,1,red\n");
    EXPECT_TRUE(has(m, "line 1") && has(m, "column 'colour'") && has(m, "unknown")
             && has(m, "x, y, d, rho")) << m;
    m = csvError("x,y,d,fixed\n0,0,1,2\n");
    EXPECT_TRUE(has(m, "line 2") && has(m, "column 'fixed'") && has(m, "0 or 1")) << m;
    m = csvError("\n\n");
    EXPECT_TRUE(has(m, "empty")) << m;
    m = csvError("x,y,d\n");
    EXPECT_TRUE(has(m, "no discs")) << m;
    try { dda::readDiscsCsv("/nonexistent/discs.csv"); FAIL(); }
    catch (const dda::CsvError& e) { EXPECT_TRUE(has(e.what(), "/nonexistent/discs.csv")); }
}

TEST(ContactCsv, RoundTripIsExactAndIndicesAreChecked)
{
    dda::SceneSettings s;
    s.gy = -9.81;
    dda::World world(s, {disc(0, 0.005, 0.01, 2650), disc(0.009999, 0.005, 0.01, 2650)},
                     {wall(-1, 0, 1, 0)});
    dda::ExplicitIntegrator verlet;
    world.discs[1].vx = 0.01;
    run(world, verlet, 1e-6, 10);
    ASSERT_EQ(world.contacts.size(), 3u);
    const std::string p = tempPath("contacts.csv");
    dda::writeContactsCsv(p, world.contacts);
    const dda::ContactList back = dda::readContactsCsv(p, world);
    ASSERT_EQ(back.size(), 3u);
    for (std::size_t c = 0; c < 3; ++c)
    {
        const dda::Contact &a = world.contacts.contacts[c], &b = back.contacts[c];
        EXPECT_EQ(a.key(), b.key());
        EXPECT_EQ(a.gT, b.gT); EXPECT_EQ(a.gN, b.gN); EXPECT_EQ(a.nx, b.nx); EXPECT_EQ(a.ny, b.ny);
        EXPECT_EQ(a.li, b.li); EXPECT_EQ(a.lk, b.lk); EXPECT_EQ(a.fN, b.fN); EXPECT_EQ(a.fT, b.fT);
        EXPECT_EQ(a.slipping, b.slipping);
    }
    dda::World small(s, {disc(0, 0.005, 0.01, 2650)});
    try { dda::readContactsCsv(p, small); FAIL(); }
    catch (const dda::CsvError& e) { EXPECT_NE(std::string(e.what()).find("no such"), std::string::npos) << e.what(); }
    std::remove(p.c_str());
}

TEST(VtkOutput, PolyDataAndSeriesFiles)
{
    dda::World world(frictionless(1e6), {disc(1, 2, 0.5, 2650, 3, 4), disc(5, 6, 1.0, 2650)});
    const std::string p = tempPath("discs.vtk"), q = tempPath("discs.vtk.series");
    dda::writeVtk(p, world);
    const std::string vtk = readFile(p);
    EXPECT_NE(vtk.find("DATASET POLYDATA"), std::string::npos);
    EXPECT_NE(vtk.find("POINTS 2 double\n1 2 0\n5 6 0\n"), std::string::npos);
    EXPECT_NE(vtk.find("SCALARS radius double 1\nLOOKUP_TABLE default\n0.25\n0.5\n"), std::string::npos);
    EXPECT_NE(vtk.find("VECTORS velocity double\n3 4 0\n0 0 0\n"), std::string::npos);
    dda::writeVtkSeries(q, {{"discs_0.vtk", 0.0}, {"discs_1.vtk", 0.5}});
    EXPECT_EQ(readFile(q),
        "{\n  \"file-series-version\" : \"1.0\",\n  \"files\" : [\n"
        "    { \"name\" : \"discs_0.vtk\", \"time\" : 0 },\n"
        "    { \"name\" : \"discs_1.vtk\", \"time\" : 0.5 }\n  ]\n}\n");
    std::remove(p.c_str());
    std::remove(q.c_str());
}
