/*---------------------------------------------------------------------------*\
  ddaFoam: the OpenFOAM adapter of the DDA library (src/dda)
-------------------------------------------------------------------------------
Application
    shieldsCurve

Description
    The Shields diagram of a single grain from first principles (paper 7.1,
    Fig. 5): for each grain size, the set-up of the paper's Fig. 1
    (grain 3 resting on grains 1 and 2 of the same diameter, touching,
    fixed) is run with the DDA under Ling's drag and lift for a friction
    velocity u*, and the critical u* is searched for: bisection (default) or
    the paper's ramp u* += du* (7.1.2). dda::SingleGrainThreshold
    (src/dda/include/dda/SingleGrainThreshold.hpp) documents the set-up, the
    detection of motion, the time scales and the searches.

    Reads constant/ddaProperties (particleShape, gravity, fluid, discs.rho,
    contact, integrator with its optional sub-dictionary, fluidForces; the
    set-up is built in its own frame: flow along the bed, gravity of
    magnitude |gravity| along the bed normal) and system/shieldsCurveDict:
    \verbatim
    d       (1e-5 1e-4 1e-3);       // grain diameters [m], or
    dMin    1e-5;  dMax 1e-2;  nD 40;   // nD log-spaced sizes

    search          bisection;      // bisection | ramp
    relativeWidth   0.002;          // bisection: (theta_hi - theta_lo)/theta
    deltaUStar      0.001;          // ramp: u* step, fraction of the estimate
    rampStart       0.5;            // ramp: first u*, fraction of the estimate
    maxRuns         200;            // bisection: runs per size at most

    motionTolerance 0.02;           // motion: displacement > tol d [-]
    window          20;             // at full load [t_g = sqrt(d/g')]
    rampTime        1;              // load ramp-in [t_g]
    stepsPerContactTime 20;         // deltaT = t_c/this
    knScaled        1e4;            // kn = knScaled W/d per size (optional;
                                    // absent: contact.kn as given)
    maxStepsPerRun  5000000;
    maxStaticOverlap 0.01;          // [d]
    \endverbatim
    The estimate of u*_cr that places the search's start (bisection: theta
    0.3x .. 3x of it, expanded as needed; ramp: its start and step) is Ling's
    analytic rolling limit; the result is the DDA's own bracket.

    Output, rows in increasing d,
    postProcessing/shieldsCurve/<startTime>/shieldsCurve.dat, a '#' line
    naming the columns, a '#' line with the settings, then one row per size:
    \verbatim
    d Re_star theta theta_lo theta_hi theta_ling_rolling theta_ling_lifting
    theta_shields cpu_s mode runs regime Re_star_lo Re_star_hi
    Re_star_ling_rolling Re_star_ling_lifting theta_ling_penalty kn deltaT
    steps
    \endverbatim
    d [m]; theta = (theta_lo + theta_hi)/2 the DDA's critical Shields number
    and [theta_lo, theta_hi] its bracket (still at lo, moving at hi); Re_star
    = u* d/nu at theta; theta_ling_* Ling's analytic limits (physics.md,
    "Single grain on a bed") at their own Re* (Re_star_ling_*);
    theta_shields the Paphitis (2001) curve at Re_star; cpu_s the CPU
    seconds of the search; mode rolling | sliding | lifting (how the grain
    moved at theta_hi); runs the DDA runs; regime laminar | turbulent |
    switch (the bracket straddles Re* = laminarLimit, where the Ling laws
    jump: the threshold is the switch itself; velocityModel spalding is
    smooth and never reports switch); theta_ling_penalty Ling's
    rolling limit at the contact angle of the penalty contact at its
    threshold (SingleGrainThreshold.hpp); kn [N/m] (cylinder: per m) and
    deltaT [s] of the runs; steps the DDA steps of the search.

    All input is checked, and every size's set-up built, before any DDA run
    or output.

Usage
    shieldsCurve [-case dir]

\*---------------------------------------------------------------------------*/

#include "scalarList.H"

#include "landformDictionaries.H"
#include "utilityCase.H"

#include "dda/Error.hpp"
#include "dda/LingCriterion.hpp"
#include "dda/ShieldsCurves.hpp"
#include "dda/SingleGrainThreshold.hpp"

#include <ctime>
#include <exception>
#include <memory>
#include <string>
#include <vector>

using namespace Foam;

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

using Foam::ddaFoam::format;

struct Row
{
    scalar d;
    dda::ThresholdSearch search;
    dda::CriticalShear rolling;
    dda::CriticalShear lifting;
    scalar ReStar, ReStarLo, ReStarHi;
    scalar thetaShields;
    scalar thetaPenalty;
    scalar kn, deltaT;
    scalar cpu;
    std::string regime;
};

enum class searchKind { bisection, ramp };

const Enum<searchKind> searchNames
({
    {searchKind::bisection, "bisection"},
    {searchKind::ramp, "ramp"}
});

//- The entries of system/shieldsCurveDict, read by readSweep
const ddaFoam::validEntries& shieldsCurveDictEntries()
{
    using namespace ddaFoam;
    static const validEntries list
    (
        "system/shieldsCurveDict",
        grainSizeEntries() + thresholdRunEntries() + entryList
        {
            {"search", "bisection", "", "bisection | ramp (the paper's)"},
            {"deltaUStar", "0.001", "-",
                "ramp: u* step, fraction of the estimated critical u*, > 0"},
            {"rampStart", "0.5", "-",
                "ramp: first u*, fraction of the estimated critical u*, > 0"},
        }
    );
    return list;
}


//- The sweep: the settings of every run, the sizes and the search
struct sweep
{
    dda::SingleGrainSettings settings;
    scalarList sizes;
    searchKind search;
    scalar relativeWidth;
    label maxRuns;
    scalar deltaUStar;
    scalar rampStart;
    //- Every size's set-up (static seat, time scales, step counts)
    std::vector<std::unique_ptr<dda::SingleGrainThreshold>> setups;
};


//- Stage 1: the input, all checked and every size set up before any run
sweep readSweep(const ddaFoam::utilityCase& utility)
{
    const IOdictionary& ddaProperties = utility.ddaProperties();
    const IOdictionary& dict = utility.dict();
    sweep w;
    w.settings = ddaFoam::readSingleGrainSettings(ddaProperties);
    utility.requireGrainSinks(w.settings.rhoS, w.settings.fluid.rho);
    w.sizes = ddaFoam::readGrainSizes(dict);
    w.search = ddaFoam::getEnumOrDefault
    (
        dict, "search", searchNames, searchKind::bisection
    );
    const ddaFoam::thresholdBisection bisection =
        ddaFoam::readThresholdRun(dict, w.settings);
    w.relativeWidth = bisection.relativeWidth;
    w.maxRuns = bisection.maxRuns;
    w.deltaUStar = ddaFoam::getPositiveOrDefault
    (
        dict, "deltaUStar", 0.001,
        "ramp: u* step as a fraction of the estimated critical u* [-]"
    );
    w.rampStart = ddaFoam::getPositiveOrDefault
    (
        dict, "rampStart", 0.5,
        "ramp: first u* as a fraction of the estimated critical u* [-]"
    );
    for (const scalar d : w.sizes)
    {
        try
        {
            w.setups.emplace_back(new dda::SingleGrainThreshold(w.settings, d));
        }
        catch (const std::exception& e)
        {
            FatalIOErrorInFunction(dict)
                << "Grain diameter d = " << d << " m: " << e.what() << nl
                << "    (settings in " << dict.objectPath() << " and "
                << ddaProperties.objectPath() << ")" << nl
                << exit(FatalIOError);
        }
    }
    return w;
}


//- Stage 2: the settings on screen, and the table's column heads
void printSweep(const sweep& w)
{
    const dda::SingleGrainSettings& settings = w.settings;
    const dda::SingleGrainThreshold& first = *w.setups.front();
    Info<< "Grain on two fixed grains, found with the DDA" << nl;
    ddaFoam::printMaterial
    (
        settings.shape, settings.g, settings.fluid, settings.rhoS,
        settings.forces
    );
    Info<< "    integrator      " << settings.integrator.c_str() << nl
        << "    contact         "
        << (settings.knScaled > 0
            ? "kn = " + format("%g", settings.knScaled) + " W/d per size"
            : "kn = " + format("%g", settings.contact.kn) + " N/m").c_str()
        << ", mu " << settings.contact.mu << ", static overlap "
        << first.staticOverlap() << " d (first size)" << nl
        << "    search          " << searchNames[w.search]
        << (w.search == searchKind::bisection
            ? " to relativeWidth " + format("%g", w.relativeWidth)
            : " in steps of " + format("%g", w.deltaUStar) + " u*_estimate")
           .c_str()
        << nl
        << "    detection       motion > " << settings.motionTolerance
        << " d within a window of " << settings.window << " t_g after a "
        << settings.rampTime << " t_g ramp; " << settings.stepsPerContactTime
        << " steps per contact time ("
        << first.rampSteps() + first.windowSteps() << " steps per run)" << nl
        << "    grain sizes     " << w.sizes.size() << " from "
        << w.sizes.first() << " to " << w.sizes.last() << " m" << nl << endl;

    Info<< format
        (
            "%11s %10s %9s %9s %9s %9s %5s %8s %8s %10s\n",
            "d [m]", "Re*", "theta", "th_lo", "th_hi", "th_Ling", "runs",
            "mode", "cpu [s]", "regime"
        ).c_str();
}


//- The search of one size: the DDA's bracket, Ling's limits, the regime
Row searchSize(const sweep& w, const label i)
{
    const dda::SingleGrainSettings& settings = w.settings;
    const dda::Fluid& fluid = settings.fluid;
    const scalar d = w.sizes[i];
    const dda::SingleGrainThreshold& setup = *w.setups[i];
    Row r;
    r.d = d;
    try
    {
        r.rolling = dda::lingCriticalShear
        (
            dda::ThresholdLimit::rolling, d, settings.rhoS, settings.g,
            fluid, settings.forces
        );
        r.lifting = dda::lingCriticalShear
        (
            dda::ThresholdLimit::lifting, d, settings.rhoS, settings.g,
            fluid, settings.forces
        );
        const std::clock_t c0 = std::clock();
        r.search = w.search == searchKind::bisection
          ? setup.bisection(w.relativeWidth, r.rolling.uStar, w.maxRuns)
          : setup.ramp
            (
                w.rampStart*r.rolling.uStar, w.deltaUStar*r.rolling.uStar
            );
        r.cpu = scalar(std::clock() - c0)/CLOCKS_PER_SEC;
        r.thetaPenalty = setup.penaltyRollingTheta();
    }
    catch (const std::exception& e)
    {
        FatalErrorInFunction
            << "Grain diameter d = " << d << " m: " << e.what() << nl
            << exit(FatalError);
    }
    r.ReStar = r.search.uStar*d/fluid.nu;
    r.ReStarLo = r.search.uStarLo*d/fluid.nu;
    r.ReStarHi = r.search.uStarHi*d/fluid.nu;
    r.thetaShields = dda::paphitisTheta(r.ReStar);
    r.kn = setup.kn();
    r.deltaT = setup.deltaT();
    // The Ling laws jump at Re* = laminarLimit; Spalding's law (and a
    // user's) is smooth, its regime is for information only (Re* < laminarLimit)
    const scalar lam = settings.forces.laminarLimit;
    const bool smooth = !dda::jumpsAtLaminarLimit(settings.forces);
    r.regime =
        (!smooth && r.ReStarLo < lam && r.ReStarHi >= lam) ? "switch"
      : ((smooth ? r.ReStar : r.ReStarHi) < lam ? "laminar" : "turbulent");
    return r;
}


//- Stage 3: the searches, one row and one progress line per size
std::vector<Row> runSweep(const sweep& w)
{
    std::vector<Row> rows;
    scalar cpuTotal = 0;
    label runsTotal = 0;
    ddaFoam::progressLine progress("point", 0, w.sizes.size());
    forAll(w.sizes, i)
    {
        const Row r = searchSize(w, i);
        cpuTotal += r.cpu;
        runsTotal += r.search.runs;
        Info<< format
            (
                "%11.4e %10.4g %9.5f %9.5f %9.5f %9.5f %5d %8s %8.3f %10s\n",
                r.d, r.ReStar, r.search.theta, r.search.thetaLo,
                r.search.thetaHi, r.rolling.theta, r.search.runs,
                dda::toString(r.search.mode), r.cpu, r.regime.c_str()
            ).c_str();
        rows.push_back(r);
        progress.update(i + 1, format("d %g m", r.d), true);
    }
    Info<< nl << "Total: " << runsTotal << " DDA runs, " << cpuTotal
        << " CPU s" << nl << endl;
    return rows;
}


//- Stage 4: postProcessing/shieldsCurve/<time>/shieldsCurve.dat
fileName writeTable(const Time& runTime, const sweep& w, const std::vector<Row>& rows)
{
    const dda::SingleGrainSettings& settings = w.settings;
    const dda::Fluid& fluid = settings.fluid;
    const fileName outFile
    (
        ddaFoam::postProcessingTablePath(runTime, "shieldsCurve")
    );
    autoPtr<OFstream> osPtr(ddaFoam::openTableFile(outFile));
    OFstream& os = *osPtr;
    os  << "# d Re_star theta theta_lo theta_hi theta_ling_rolling"
        << " theta_ling_lifting theta_shields cpu_s mode runs regime"
        << " Re_star_lo Re_star_hi Re_star_ling_rolling"
        << " Re_star_ling_lifting theta_ling_penalty kn deltaT steps" << nl;
    os  << "# settings: s " << settings.rhoS/fluid.rho << " g " << settings.g
        << " nu " << fluid.nu << " rho_f " << fluid.rho << " shape "
        << dda::toString(settings.shape) << " integrator "
        << settings.integrator.c_str() << " search " << searchNames[w.search]
        << " relativeWidth " << w.relativeWidth << " deltaUStar "
        << w.deltaUStar << " knScaled " << settings.knScaled << " mu "
        << settings.contact.mu << " motionTolerance "
        << settings.motionTolerance << " window " << settings.window
        << " rampTime " << settings.rampTime << " stepsPerContactTime "
        << settings.stepsPerContactTime << " laminarLimit "
        << settings.forces.laminarLimit << " velocityModel "
        << dda::velocityLawOf(settings.forces).name() << nl;
    for (const Row& r : rows)
    {
        os  << format
            (
                "%.10g %.10g %.10g %.10g %.10g %.10g %.10g %.10g %.4g"
                " %s %d %s %.10g %.10g %.10g %.10g %.10g %.6g %.6g %ld",
                r.d, r.ReStar, r.search.theta, r.search.thetaLo,
                r.search.thetaHi, r.rolling.theta, r.lifting.theta,
                r.thetaShields, r.cpu, dda::toString(r.search.mode),
                r.search.runs, r.regime.c_str(), r.ReStarLo, r.ReStarHi,
                r.rolling.ReStar, r.lifting.ReStar, r.thetaPenalty, r.kn,
                r.deltaT, r.search.steps
            ).c_str() << nl;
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
        "Critical Shields number of a grain resting on two fixed grains,"
        " found with the DDA under Ling's drag and lift (bisection or the"
        " paper's ramp of u*), for the sizes in system/shieldsCurveDict;"
        " writes postProcessing/shieldsCurve/<time>/shieldsCurve.dat.",
        "shieldsCurveDict", shieldsCurveDictEntries()
    );

    const sweep w = readSweep(utility);
    printSweep(w);
    const std::vector<Row> rows = runSweep(w);
    utility.end(writeTable(utility.runTime(), w, rows));

    return 0;
}


// ************************************************************************* //
