/*---------------------------------------------------------------------------*\
  ddaFoam: the OpenFOAM adapter of the DDA library (src/dda)
-------------------------------------------------------------------------------
Application
    lingCriterion

Description
    The analytic threshold of motion of a single grain resting on two fixed
    grains (physics.md "Single grain on a bed"; paper 2, 7.1) with the drag
    and lift laws of Ling (1995) (physics.md "Drag and lift laws"), for a
    list of grain sizes, next to the experimental Shields fits of Paphitis
    (2001), Soulsby & Whitehouse (1997) and Brownlie (1981), each evaluated
    at the same d (physics.md "Experimental Shields curve").

    Reads constant/ddaProperties (gravity, fluid, discs.rho, fluidForces,
    particleShape; the other entries are ignored) and
    system/lingCriterionDict:
    \verbatim
    d       (1e-5 1e-4 1e-3);       // grain diameters [m], or
    dMin    1e-5;                   // log-spaced: nD sizes from dMin
    dMax    1e-2;                   //   to dMax [m], dMin < dMax
    nD      40;                     //   (nD >= 2)
    \endverbatim

    Prints the table and writes, rows in increasing d,
    postProcessing/lingCriterion/<startTime>/lingCriterion.dat
    with one '#' header line naming the columns:
    \verbatim
    d s Re_star_rolling theta_rolling uStar_rolling
    Re_star_lifting theta_lifting uStar_lifting
    theta_paphitis theta_soulsby_whitehouse theta_brownlie regime_rolling
    Re_star_paphitis Re_star_soulsby_whitehouse Re_star_brownlie
    D_star Re_p regime_lifting
    \endverbatim
    d [m]; s = rho_s/rho_f; Re* = u* d/nu; theta = rho_f u*^2/((rho_s -
    rho_f) g d); u* [m/s]. Each Shields fit's theta is at its own Re*
    (Re_star_<fit>): the fit's threshold for that d, put on Re* axes by
    u* = sqrt(theta (s-1) g d). regime_*: laminar | turbulent | switch (the
    grain holds under the laminar law up to Re* = laminarLimit and moves
    under the turbulent one there).

    All input is checked before anything is computed or written.

Usage
    lingCriterion [-case dir]

\*---------------------------------------------------------------------------*/

#include "scalarList.H"

#include "utilityCase.H"

#include "dda/LingCriterion.hpp"
#include "dda/ShieldsCurves.hpp"

#include <algorithm>
#include <exception>
#include <string>
#include <vector>

using namespace Foam;

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

using Foam::ddaFoam::format;

const char* regimeName(const dda::CriticalShear& c)
{
    return c.atRegimeSwitch ? "switch" : (c.laminar ? "laminar" : "turbulent");
}


//- One row of the table
struct Row
{
    scalar d;
    dda::CriticalShear rolling;
    dda::CriticalShear lifting;
    dda::ShieldsPoint paphitis;
    dda::ShieldsPoint soulsbyWhitehouse;
    dda::ShieldsPoint brownlie;
    scalar Dstar;
    scalar Rep;
};


//- The material, the fluid forces and the sizes of the table
struct tableInput
{
    scalar g;
    dda::Fluid fluid;
    scalar rhoS;
    dda::FluidForceSettings forces;
    dda::LingCriterionSettings criterion;
    scalarList sizes;
};


//- The entries of system/lingCriterionDict (readGrainSizes)
const ddaFoam::validEntries& lingCriterionDictEntries()
{
    static const ddaFoam::validEntries list
    (
        "system/lingCriterionDict", ddaFoam::grainSizeEntries()
    );
    return list;
}


//- Stage 1: the input, all checked before anything is computed or written
tableInput readInput(const ddaFoam::utilityCase& utility)
{
    const dictionary& ddaProperties = utility.ddaProperties();
    tableInput in;
    in.g = mag(ddaFoam::readGravity(ddaProperties));
    in.fluid = ddaFoam::readFluid(ddaProperties);
    in.rhoS = ddaFoam::readGrainDensity(ddaProperties);
    in.forces = ddaFoam::readFluidForces(ddaProperties);
    in.criterion.shape = ddaFoam::readParticleShape(ddaProperties);
    in.sizes = ddaFoam::readGrainSizes(utility.dict());
    utility.requireGrainSinks(in.rhoS, in.fluid.rho);
    if (in.criterion.shape == dda::ParticleShape::cylinder)
    {
        WarningInFunction
            << "particleShape cylinder: the weight is per metre of depth"
            << " while the Ling forces are those on a sphere; this table is"
            << " not the analytic curve of physics.md (use sphere)" << endl;
    }

    Info<< "Grain on two fixed grains (compacity angle 60 deg)" << nl;
    ddaFoam::printMaterial
    (
        in.criterion.shape, in.g, in.fluid, in.rhoS, in.forces
    );
    Info<< "    grain sizes     " << in.sizes.size() << " from "
        << in.sizes.first() << " to " << in.sizes.last() << " m" << nl
        << endl;
    return in;
}


//- Stage 2: every row, before anything is written
std::vector<Row> computeRows(const tableInput& in)
{
    const scalar s = in.rhoS/in.fluid.rho;
    const scalar nu = in.fluid.nu;
    std::vector<Row> rows;
    rows.reserve(in.sizes.size());
    for (const scalar d : in.sizes)
    {
        try
        {
            Row r;
            r.d = d;
            r.rolling = dda::lingCriticalShear
            (
                dda::ThresholdLimit::rolling, d, in.rhoS, in.g, in.fluid,
                in.forces, in.criterion
            );
            r.lifting = dda::lingCriticalShear
            (
                dda::ThresholdLimit::lifting, d, in.rhoS, in.g, in.fluid,
                in.forces, in.criterion
            );
            r.paphitis = dda::shieldsFitPoint
            (
                dda::ShieldsFit::paphitis2001, d, s, in.g, nu
            );
            r.soulsbyWhitehouse = dda::shieldsFitPoint
            (
                dda::ShieldsFit::soulsbyWhitehouse1997, d, s, in.g, nu
            );
            r.brownlie = dda::shieldsFitPoint
            (
                dda::ShieldsFit::brownlie1981, d, s, in.g, nu
            );
            r.Dstar = dda::dimensionlessGrainSize(d, s, in.g, nu);
            r.Rep = dda::grainReynolds(d, s, in.g, nu);
            rows.push_back(r);
        }
        catch (const std::exception& e)
        {
            FatalErrorInFunction
                << "Grain diameter d = " << d << " m: " << e.what() << nl
                << exit(FatalError);
        }
    }
    return rows;
}


//- Stage 3: the table on screen
void printRows(const std::vector<Row>& rows)
{
    Info<< format
        (
            "%12s %11s %9s %11s %9s %9s %9s %9s  %s\n",
            "d [m]", "Re*_roll", "th_roll", "Re*_lift", "th_lift",
            "th_Paph", "th_S&W", "th_Brown", "regime_rolling"
        ).c_str();
    for (const Row& r : rows)
    {
        Info<< format
            (
                "%12.5g %11.5g %9.5f %11.5g %9.5f %9.5f %9.5f %9.5f  %s\n",
                r.d, r.rolling.ReStar, r.rolling.theta, r.lifting.ReStar,
                r.lifting.theta, r.paphitis.theta, r.soulsbyWhitehouse.theta,
                r.brownlie.theta, regimeName(r.rolling)
            ).c_str();
    }
    Info<< "(each Shields fit's theta at its own Re*, see the .dat file)"
        << nl << endl;
}


//- Stage 4: postProcessing/lingCriterion/<time>/lingCriterion.dat, aligned
//- columns: header "# name ...", rows indented to match
fileName writeTable
(
    const Time& runTime,
    const scalar s,
    const std::vector<Row>& rows
)
{
    const fileName outFile
    (
        ddaFoam::postProcessingTablePath(runTime, "lingCriterion")
    );
    autoPtr<OFstream> osPtr(ddaFoam::openTableFile(outFile));
    OFstream& os = *osPtr;

    const std::vector<std::string> columns
    {
        "d", "s", "Re_star_rolling", "theta_rolling", "uStar_rolling",
        "Re_star_lifting", "theta_lifting", "uStar_lifting",
        "theta_paphitis", "theta_soulsby_whitehouse", "theta_brownlie",
        "regime_rolling",
        "Re_star_paphitis", "Re_star_soulsby_whitehouse",
        "Re_star_brownlie", "D_star", "Re_p", "regime_lifting"
    };
    const auto writeLine =
        [&](const char* lead, const std::vector<std::string>& f)
    {
        std::string line(lead);
        for (std::size_t i = 0; i < f.size(); ++i)
        {
            std::string field(f[i]);
            if (i + 1 < f.size())
            {
                field.resize
                (
                    std::max<std::size_t>(columns[i].size(), 18) + 1, ' '
                );
            }
            line += field;
        }
        os  << line.c_str() << nl;
    };

    writeLine("# ", columns);
    const auto num = [](const scalar x) { return format("%.12g", x); };
    for (const Row& r : rows)
    {
        writeLine
        (
            "  ",
            {
                num(r.d), num(s),
                num(r.rolling.ReStar), num(r.rolling.theta),
                num(r.rolling.uStar),
                num(r.lifting.ReStar), num(r.lifting.theta),
                num(r.lifting.uStar),
                num(r.paphitis.theta), num(r.soulsbyWhitehouse.theta),
                num(r.brownlie.theta), regimeName(r.rolling),
                num(r.paphitis.ReStar), num(r.soulsbyWhitehouse.ReStar),
                num(r.brownlie.ReStar), num(r.Dstar), num(r.Rep),
                regimeName(r.lifting)
            }
        );
    }
    return outFile;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    ddaFoam::utilityCase utility
    (
        argc, argv,
        "Analytic threshold of motion (rolling and lifting limits, Ling 1995"
        " forces) of a grain on two fixed grains, for the sizes in"
        " system/lingCriterionDict, with the Paphitis, Soulsby & Whitehouse"
        " and Brownlie Shields fits; writes"
        " postProcessing/lingCriterion/<time>/lingCriterion.dat.",
        "lingCriterionDict", lingCriterionDictEntries()
    );

    const tableInput in = readInput(utility);
    const std::vector<Row> rows = computeRows(in);
    printRows(rows);
    utility.end(writeTable(utility.runTime(), in.rhoS/in.fluid.rho, rows));

    return 0;
}


// ************************************************************************* //
