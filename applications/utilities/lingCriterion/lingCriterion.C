/*---------------------------------------------------------------------------*\
  ddaFoam: the OpenFOAM adapter of the DDA library (src/dda)
-------------------------------------------------------------------------------
Application
    lingCriterion

Group
    grpDdaFoamUtilities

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

#include "argList.H"
#include "Time.H"
#include "IOdictionary.H"
#include "OFstream.H"
#include "OSspecific.H"
#include "scalarList.H"
#include "ListOps.H"

#include "ddaDictionaries.H"
#include "ddaSceneDictionaries.H"
#include "ddaFormat.H"
#include "postProcessingTable.H"

#include "dda/LingCriterion.hpp"
#include "dda/ShieldsCurves.hpp"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

using namespace Foam;

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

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


using Foam::ddaFoam::format;

//- The entries of system/lingCriterionDict (readGrainSizes)
const ddaFoam::validEntries& lingCriterionDictEntries()
{
    static const ddaFoam::validEntries list
    (
        "system/lingCriterionDict", ddaFoam::grainSizeEntries()
    );
    return list;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Analytic threshold of motion (rolling and lifting limits, Ling 1995"
        " forces) of a grain on two fixed grains, for the sizes in"
        " system/lingCriterionDict, with the Paphitis, Soulsby & Whitehouse"
        " and Brownlie Shields fits; writes"
        " postProcessing/lingCriterion/<time>/lingCriterion.dat.\n"
        "Reads constant/ddaProperties and system/lingCriterionDict:"
        " -entries lists their entries, docs/dictionaries.md describes them"
    );
    argList::noParallel();
    argList::noFunctionObjects();
    ddaFoam::entriesOption
    (
        argc, argv,
        {&ddaFoam::ddaPropertiesEntries(), &lingCriterionDictEntries()}
    );

    #include "setRootCase.H"
    #include "createTime.H"

    IOdictionary ddaProperties(ddaFoam::ddaPropertiesIO(runTime));
    IOdictionary lingCriterionDict
    (
        ddaFoam::systemDictIO(runTime, "lingCriterionDict")
    );
    ddaFoam::ddaPropertiesEntries().check(ddaProperties);
    lingCriterionDictEntries().check(lingCriterionDict);

    // Input, all checked before anything is computed or written
    const vector2D gravity = ddaFoam::readGravity(ddaProperties);
    const dda::Fluid fluid = ddaFoam::readFluid(ddaProperties);
    const scalar rhoS = ddaFoam::readGrainDensity(ddaProperties);
    const dda::FluidForceSettings forces =
        ddaFoam::readFluidForces(ddaProperties);
    dda::LingCriterionSettings criterion;
    criterion.shape = ddaFoam::readParticleShape(ddaProperties);
    const scalarList sizes = ddaFoam::readGrainSizes(lingCriterionDict);

    if (!(rhoS > fluid.rho))
    {
        FatalIOErrorInFunction
        (
            ddaFoam::entryStream
            (
                ddaProperties.subDict("discs", keyType::LITERAL), "rho"
            )
        )
            << "Entry 'rho' of 'discs' (grain density, " << rhoS
            << " kg/m^3) must exceed 'rho' of 'fluid' (" << fluid.rho
            << " kg/m^3): a grain no denser than the fluid has no threshold of motion"
            << nl << exit(FatalIOError);
    }
    if (criterion.shape == dda::ParticleShape::cylinder)
    {
        WarningInFunction
            << "particleShape cylinder: the weight is per metre of depth"
            << " while the Ling forces are those on a sphere; this table is"
            << " not the analytic curve of physics.md (use sphere)" << endl;
    }

    const scalar g = mag(gravity);
    const scalar s = rhoS/fluid.rho;

    Info<< "Grain on two fixed grains (compacity angle 60 deg)" << nl
        << "    particleShape   " << dda::toString(criterion.shape) << nl
        << "    gravity         " << g << " m/s^2" << nl
        << "    fluid           rho " << fluid.rho << " kg/m^3, nu "
        << fluid.nu << " m^2/s" << nl
        << "    discs           rho " << rhoS << " kg/m^3 (s = " << s << ")"
        << nl
        << "    fluidForces     velocityModel "
        << dda::toString(forces.velocityModel)
        << ", laminarLimit " << forces.laminarLimit
        << ", liftCoefficient " << forces.liftCoefficient << nl
        << "    grain sizes     " << sizes.size() << " from " << sizes.first()
        << " to " << sizes.last() << " m" << nl << endl;

    // Compute every row before writing anything
    std::vector<Row> rows;
    rows.reserve(sizes.size());
    for (const scalar d : sizes)
    {
        try
        {
            Row r;
            r.d = d;
            r.rolling = dda::lingCriticalShear
            (
                dda::ThresholdLimit::rolling, d, rhoS, g, fluid, forces,
                criterion
            );
            r.lifting = dda::lingCriticalShear
            (
                dda::ThresholdLimit::lifting, d, rhoS, g, fluid, forces,
                criterion
            );
            r.paphitis = dda::shieldsFitPoint
            (
                dda::ShieldsFit::paphitis2001, d, s, g, fluid.nu
            );
            r.soulsbyWhitehouse = dda::shieldsFitPoint
            (
                dda::ShieldsFit::soulsbyWhitehouse1997, d, s, g, fluid.nu
            );
            r.brownlie = dda::shieldsFitPoint
            (
                dda::ShieldsFit::brownlie1981, d, s, g, fluid.nu
            );
            r.Dstar = dda::dimensionlessGrainSize(d, s, g, fluid.nu);
            r.Rep = dda::grainReynolds(d, s, g, fluid.nu);
            rows.push_back(r);
        }
        catch (const std::exception& e)
        {
            FatalErrorInFunction
                << "Grain diameter d = " << d << " m: " << e.what() << nl
                << exit(FatalError);
        }
    }

    // Table on screen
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

    // The .dat file
    const fileName outFile
    (
        ddaFoam::postProcessingTablePath(runTime, "lingCriterion")
    );
    {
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

        // Aligned columns: header "# name ...", rows indented to match
        auto writeLine = [&](const char* lead, const std::vector<std::string>& f)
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
        for (const Row& r : rows)
        {
            const auto num = [](const scalar x) { return format("%.12g", x); };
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
    }

    Info<< "Wrote " << runTime.relativePath(outFile) << nl << nl
        << "End" << nl << endl;

    return 0;
}


// ************************************************************************* //
