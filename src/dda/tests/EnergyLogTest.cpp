// energy.dat: a '#' header naming the columns, time first and total among them.
#include "TestScenes.hpp"
#include "dda/EnergyLog.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <unistd.h>

using namespace ddaTest;

TEST(EnergyLog, HeaderNamesColumnsAndAppendKeepsOneHeader)
{
    const std::string p = "/tmp/ddaTests_" + std::to_string(::getpid()) + "_energy.dat";
    dda::World world(frictionless(1e6, -9.81), {disc(0, 1, 0.01, 2650)});
    dda::ExplicitIntegrator verlet;
    {
        dda::EnergyLog log(p);
        log.write(world, verlet.step(world, 1e-4));
    }
    {
        dda::EnergyLog log(p, true);
        log.write(world, verlet.step(world, 1e-4));
    }
    std::ifstream in(p);
    std::string header, line1, line2, extra;
    std::getline(in, header);
    std::getline(in, line1);
    std::getline(in, line2);
    EXPECT_FALSE(std::getline(in, extra));
    std::remove(p.c_str());
    EXPECT_EQ(header.rfind("# time ", 0), 0u);
    EXPECT_NE(header.find(" total "), std::string::npos);
    std::istringstream row(line2);
    double t = 0;
    row >> t;
    EXPECT_NEAR(t, 2e-4, 1e-15);
    int columns = 1;
    for (std::string f; row >> f;) ++columns;
    std::istringstream names(header.substr(2));
    int named = 0;
    for (std::string f; names >> f;) ++named;
    EXPECT_EQ(columns, named);
}
