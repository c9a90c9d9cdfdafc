// discs.csv and contacts.csv: exact round trips, errors that name line, column and value.
#include "TestScenes.hpp"
#include "dda/ContactIo.hpp"
#include "dda/DiscIo.hpp"
#include "dda/Error.hpp"
#include "dda/VtkWriter.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <random>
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

namespace {

//! The bits of v (so that -0 and 0 differ)
std::uint64_t bitsOf(double v)
{
    std::uint64_t u;
    std::memcpy(&u, &v, sizeof u);
    return u;
}

//! printf's "%.17g" of v
std::string g17(double v)
{
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}

//! Doubles across the whole range, by their bits (finite only), and the awkward ones
std::vector<double> testDoubles()
{
    std::vector<double> v = {0.0, -0.0, 1.0, -1.0, 0.1, 1.0/3.0, 5e-324, -4.9406564584124654e-324,
        2.2250738585072009e-308, 2.2250738585072014e-308, 1.7976931348623157e308, 1e16, 1e17,
        9007199254740993.0, 0.0050000000000000001, 123456789012345678.0, 1e-5, 1e-4, 1e21,
        // ties at the 17th digit (to even), roundings up to a power of ten, the ends of the
        // writer's exact range (1e-11 .. 1e17)
        1234567890123456.25, 1234567890123456.75, 9.9999999999999998e16, 99999999999999999.0,
        9.9999999999999995e-5, 1e-11, 9.9999999999999994e-12, 1e17, 0.5, 0.25, 2.5};
    std::mt19937_64 random(14);
    while (v.size() < 20000)
    {
        const std::uint64_t u = random();
        double d;
        std::memcpy(&d, &u, sizeof d);
        if (std::isfinite(d)) v.push_back(d);
        v.push_back(std::ldexp(double(random() % 1000003) - 500001.0, int(random() % 120) - 80));
    }
    return v;
}

} // namespace

// The reader's numbers are strtod's to the bit (the fast path and the fallback), in every
// spelling a user may write: the writer's %.17g, shorter ones, exponents, a '+', hexadecimal,
// zeros of both signs, blanks and CR line ends
TEST(DiscCsv, NumbersAreStrtodsToTheBit)
{
    std::vector<std::string> spelt = {"+1.5", "0x1.8p1", "-0", "0", "0.000", "1e-310", "-4.9e-324",
        "2.2250738585072014e-308", ".5", "5.", "1E5", "  2.5\t", "007", "1e+02", "-1.7976931348623157e308"};
    const std::vector<double> values = testDoubles();
    const char* formats[] = {"%.17g", "%.15g", "%.3e", "%a"};
    for (std::size_t a = 0; a < values.size(); ++a)
    {
        char buf[64];
        std::snprintf(buf, sizeof buf, formats[a % 4], values[a]);
        spelt.push_back(buf);
    }
    // (strtod's ERANGE, a subnormal, is refused: the reader takes no numbers strtod does not)
    const auto strtodRefuses = [](const std::string& y)
    {
        errno = 0;
        std::strtod(y.c_str(), nullptr);
        return errno == ERANGE;
    };
    for (const char* y : {"1e-310", "-4.9e-324", "1e999"})
    {
        ASSERT_TRUE(strtodRefuses(y));
        EXPECT_NE(csvError(std::string("x,y,d\n0,") + y + ",1\n").find("finite number"),
                  std::string::npos) << y;
    }
    spelt.erase(std::remove_if(spelt.begin(), spelt.end(), strtodRefuses), spelt.end());
    ASSERT_GT(spelt.size(), 19000u);
    std::string text = "# every spelling in column y\r\nx,y,d\r\n";
    for (const std::string& y : spelt) text += "0," + y + ",1\r\n";
    text.resize(text.size() - 2);   // (the last line without its end)
    const std::string p = writeFile("spellings.csv", text);
    const std::vector<dda::Disc> discs = dda::readDiscsCsv(p);
    std::remove(p.c_str());
    ASSERT_EQ(discs.size(), spelt.size());
    int differ = 0;
    for (std::size_t a = 0; a < spelt.size(); ++a)
    {
        const double expected = std::strtod(spelt[a].c_str(), nullptr);
        if (bitsOf(discs[a].y) != bitsOf(expected) && differ++ < 5)
            ADD_FAILURE() << "'" << spelt[a] << "' read as " << g17(discs[a].y) << ", strtod "
                          << g17(expected);
    }
    EXPECT_EQ(differ, 0);
}

// The writers' text is printf's: every double as "%.17g", integers as "%d" / "%zu"
TEST(DiscCsv, WritersPrintAsPrintf)
{
    const std::vector<double> v = testDoubles();
    std::vector<dda::Disc> discs;
    for (std::size_t a = 0; a + 8 <= v.size(); a += 8)
    {
        dda::Disc c = disc(v[a], v[a + 1], std::fabs(v[a + 2]), std::fabs(v[a + 3]), v[a + 4],
                           v[a + 5]);
        c.omega = v[a + 6];
        c.theta = v[a + 7];
        c.fixed = a % 24 == 0;
        discs.push_back(c);
    }
    std::string expected = "id,x,y,theta,vx,vy,omega,d,fixed,rho\n";
    for (std::size_t a = 0; a < discs.size(); ++a)
    {
        const dda::Disc& d = discs[a];
        char row[512];
        std::snprintf(row, sizeof row, "%zu,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%d,%.17g\n",
                      a, d.x, d.y, d.theta, d.vx, d.vy, d.omega, d.d, d.fixed ? 1 : 0, d.rho);
        expected += row;
    }
    const std::string p = tempPath("printf.csv");
    dda::writeDiscsCsv(p, discs);
    const std::string written = readFile(p);
    std::remove(p.c_str());
    EXPECT_EQ(written.size(), expected.size());
    EXPECT_TRUE(written == expected);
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
    EXPECT_EQ(vtk,
        "# vtk DataFile Version 3.0\nddaFoam discs, time 0\nASCII\nDATASET POLYDATA\n"
        "POINTS 2 double\n1 2 0\n5 6 0\nVERTICES 2 4\n1 0\n1 1\nPOINT_DATA 2\n"
        "SCALARS radius double 1\nLOOKUP_TABLE default\n0.25\n0.5\n"
        "VECTORS velocity double\n3 4 0\n0 0 0\n"
        "SCALARS omega double 1\nLOOKUP_TABLE default\n0\n0\n"
        "SCALARS theta double 1\nLOOKUP_TABLE default\n0\n0\n"
        "SCALARS fixed int 1\nLOOKUP_TABLE default\n0\n0\n"
        "SCALARS id int 1\nLOOKUP_TABLE default\n0\n1\n");
    dda::writeVtkSeries(q, {{"discs_0.vtk", 0.0}, {"discs_1.vtk", 0.5}});
    EXPECT_EQ(readFile(q),
        "{\n  \"file-series-version\" : \"1.0\",\n  \"files\" : [\n"
        "    { \"name\" : \"discs_0.vtk\", \"time\" : 0 },\n"
        "    { \"name\" : \"discs_1.vtk\", \"time\" : 0.5 }\n  ]\n}\n");
    std::remove(p.c_str());
    std::remove(q.c_str());
}
