/*---------------------------------------------------------------------------*\
  ddaFoam: the OpenFOAM adapter of the DDA library (src/dda)
-------------------------------------------------------------------------------
Application
    angularShieldsCurve

Description
    The single-grain Shields diagram of angular grains:
    shieldsCurve's experiment (paper 7.1, Fig. 1) with grain 3 a convex
    polygon resting on two fixed discs, run with the DDA under Ling's drag
    and lift, bisection on u*, for a list of sizes and shapes.
    dda::SingleGrainThreshold with a polygon grain (src/dda/include/dda/
    polygons/PolygonGrain.hpp) documents the set-up (the polygon has the
    area of the disc of diameter d: d is its equivalent diameter, with
    which Ling's laws and theta are evaluated), the detection, and the
    statics (tipping) estimate.

    Reads constant/ddaProperties as shieldsCurve does (particleShape,
    gravity, fluid, discs.rho = the grain density, contact, integrator,
    fluidForces) and system/angularShieldsDict:
    \verbatim
    d       (1e-5 1e-4 1e-3);           // equivalent diameters [m], or
    dMin    1e-5;  dMax 1e-2;  nD 12;   // nD log-spaced sizes
    grainShapes                         // or one: grainShape { ... }
    (
        square    { type polygon;   sides 4; }
        hexagon   { type polygon;   sides 6; }
        rectangle { type rectangle; aspectRatio 2; }   // width/height
    );
    relativeWidth   0.002;  maxRuns 200;
    motionTolerance 0.02;   window 20;  rampTime 1;
    stepsPerContactTime 20; knScaled 1e4;  maxStaticOverlap 0.01;
    \endverbatim

    Output postProcessing/angularShields/<startTime>/angularShields.dat, a
    '#' line naming the columns, a '#' line with the settings, one row per
    shape and size:
    \verbatim
    shape d Re_star theta theta_lo theta_hi theta_tipping beta_deg
    mu_tipping theta_disc theta_paphitis ratio_disc ratio_paphitis_disc
    mode runs cpu_s
    \endverbatim
    theta the DDA's threshold (middle of its bracket [theta_lo, theta_hi]),
    Re_star at theta; theta_tipping the statics estimate (tipping over the
    downstream disc about the contact point, line pivot-centroid at
    beta_deg), mu_tipping the friction it needs; theta_disc Ling's rolling
    limit of a disc (60 degrees, physics.md) and theta_paphitis the Paphitis
    (2001) curve, both at the same Re_star; ratio_disc = theta/theta_disc,
    ratio_paphitis_disc = theta_paphitis/theta_disc.

Usage
    angularShieldsCurve [-case DIR]
\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "Time.H"
#include "IOdictionary.H"
#include "OFstream.H"
#include "OSspecific.H"

#include "ddaDictionaries.H"
#include "ddaSceneDictionaries.H"
#include "ddaFormat.H"
#include "postProcessingTable.H"
#include "progressLine.H"
#include "utilityCase.H"
#include "libccdFpeGuard.H"

#include "dda/Error.hpp"
#include "dda/LingCriterion.hpp"
#include "dda/ShieldsCurves.hpp"
#include "dda/polygons/PolygonGrain.hpp"

#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <ctime>
#include <memory>
#include <string>
#include <vector>

using namespace Foam;

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

using Foam::ddaFoam::format;

struct namedShape
{
    word name;
    dda::PolygonGrainShape shape;
};

//- One grain shape dictionary: type polygon { sides >= 3 } | rectangle
//- { aspectRatio > 0 }
dda::PolygonGrainShape readShape(const dictionary& sd)
{
    dda::PolygonGrainShape shape;
    enum class shapeType { polygon, rectangle };
    static const Enum<shapeType> shapeTypes
    ({
        {shapeType::polygon, "polygon"},
        {shapeType::rectangle, "rectangle"}
    });
    if (ddaFoam::getEnum(sd, "type", shapeTypes) == shapeType::polygon)
    {
        shape.kind = dda::PolygonGrainShape::Kind::regular;
        shape.sides = sd.get<label>("sides");
        if (shape.sides < 3)
        {
            FatalIOErrorInFunction(ddaFoam::entryStream(sd, "sides"))
                << "Entry 'sides' (regular polygon) must be >= 3, found: sides "
                << shape.sides << ';' << exit(FatalIOError);
        }
    }
    else
    {
        shape.kind = dda::PolygonGrainShape::Kind::rectangle;
        shape.aspectRatio =
            ddaFoam::getPositive(sd, "aspectRatio", "width/height [-]");
    }
    return shape;
}

std::vector<namedShape> readShapes(const dictionary& dict)
{
    std::vector<namedShape> shapes;
    if (dict.found("grainShape") == dict.found("grainShapes"))
    {
        FatalIOErrorInFunction(dict)
            << "Give either 'grainShape { type polygon; sides 6; }' or a list"
            << " 'grainShapes ( name { ... } ... );', "
            << (dict.found("grainShape") ? "not both" : "found neither")
            << exit(FatalIOError);
    }
    if (dict.found("grainShape"))
    {
        shapes.push_back({"grain", readShape(dict.subDict("grainShape"))});
        return shapes;
    }
    PtrList<entry> entries(dict.lookup("grainShapes"));
    for (const entry& e : entries)
    {
        if (!e.isDict())
        {
            FatalIOErrorInFunction(dict)
                << "Entry 'grainShapes': '" << e.keyword() << "' must be a"
                << " dictionary { type polygon; sides 6; }" << exit(FatalIOError);
        }
        shapes.push_back({e.keyword(), readShape(e.dict())});
    }
    if (shapes.empty())
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'grainShapes' is empty" << exit(FatalIOError);
    }
    return shapes;
}

//- The entries of a grain shape (readShape)
const ddaFoam::validEntries& grainShapeEntries()
{
    using namespace ddaFoam;
    static const validEntries list
    (
        "grainShape",
        {
            {"type", mandatory, "", "polygon | rectangle"},
            {"sides", "mandatory with type polygon", "",
                "regular polygon: number of sides, >= 3"},
            {"aspectRatio", "mandatory with type rectangle", "-",
                "rectangle: width/height, > 0"},
        }
    );
    return list;
}


//- The entries of system/angularShieldsDict, read in main and readShapes
const ddaFoam::validEntries& angularShieldsDictEntries()
{
    using namespace ddaFoam;
    static const validEntries list
    (
        "system/angularShieldsDict",
        grainSizeEntries() + thresholdRunEntries() + entryList
        {
            {"grainShape", "or grainShapes", "", "one grain shape",
                &grainShapeEntries()},
            {"grainShapes", "or grainShape", "",
                "( name { type; ... } ... ): the grain shapes",
                nullptr, &grainShapeEntries()},
        }
    );
    return list;
}


struct Row
{
    word shape;
    scalar d;
    dda::ThresholdSearch search;
    scalar ReStar, thetaTipping, beta, muTipping, thetaDisc, thetaPaphitis;
    scalar cpu;
};


//- The settings line and the column heads of the table on screen
void printHeader
(
    const dda::SingleGrainSettings& settings,
    const scalarList& sizes,
    const std::vector<namedShape>& shapes
)
{
    Info<< "angularShieldsCurve: " << shapes.size() << " shapes, "
        << sizes.size() << " sizes from " << sizes.first() << " to "
        << sizes.last() << " m; s " << settings.rhoS/settings.fluid.rho
        << ", mu " << settings.contact.mu
        << ", integrator " << settings.integrator.c_str() << nl << endl;
    Info<< format
        (
            "%-10s %11s %10s %9s %9s %9s %7s %9s %6s %5s %8s %7s\n",
            "shape", "d [m]", "Re*", "theta", "th_tip", "th_disc", "beta",
            "ratio", "mu_tip", "runs", "mode", "cpu [s]"
        ).c_str();
}


//- postProcessing/angularShields/<time>/angularShields.dat
fileName writeTable
(
    const Time& runTime,
    const dda::SingleGrainSettings& settings,
    const scalar relativeWidth,
    const std::vector<namedShape>& shapes,
    const std::vector<Row>& rows
)
{
    const dda::Fluid& fluid = settings.fluid;
    const scalar s = settings.rhoS/fluid.rho;
    const fileName outFile
    (
        ddaFoam::postProcessingTablePath(runTime, "angularShields")
    );
    autoPtr<OFstream> osPtr(ddaFoam::openTableFile(outFile));
    OFstream& os = *osPtr;
    os  << "# shape d Re_star theta theta_lo theta_hi theta_tipping beta_deg"
        << " mu_tipping theta_disc theta_paphitis ratio_disc"
        << " ratio_paphitis_disc mode runs cpu_s" << nl;
    os  << "# settings: s " << s << " g " << settings.g << " nu " << fluid.nu
        << " rho_f " << fluid.rho << " particleShape "
        << dda::toString(settings.shape) << " integrator "
        << settings.integrator.c_str() << " mu " << settings.contact.mu
        << " relativeWidth " << relativeWidth << " knScaled "
        << settings.knScaled << " window " << settings.window
        << " motionTolerance " << settings.motionTolerance << " shapes";
    for (const namedShape& ns : shapes)
    {
        std::string what = dda::describe(ns.shape);
        for (char& c : what) if (c == ' ') c = '_';
        os  << ' ' << ns.name << '=' << what.c_str();
    }
    os  << nl;
    for (const Row& r : rows)
    {
        os  << format
            (
                "%s %.10g %.10g %.10g %.10g %.10g %.10g %.6g %.6g %.10g %.10g"
                " %.8g %.8g %s %d %.4g",
                r.shape.c_str(), r.d, r.ReStar, r.search.theta,
                r.search.thetaLo, r.search.thetaHi, r.thetaTipping, r.beta,
                r.muTipping, r.thetaDisc, r.thetaPaphitis,
                r.search.theta/r.thetaDisc, r.thetaPaphitis/r.thetaDisc,
                dda::toString(r.search.mode), r.search.runs, r.cpu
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
        "Critical Shields number of an angular grain (convex polygon) resting"
        " on two fixed discs, found with the DDA under Ling's drag and lift,"
        " for the sizes and shapes of system/angularShieldsDict; writes"
        " postProcessing/angularShields/<time>/angularShields.dat.",
        "angularShieldsDict", angularShieldsDictEntries()
    );
    const Time& runTime = utility.runTime();
    const dictionary& dict = utility.dict();

    // --- input, all checked before any run or output ---------------------------
    dda::SingleGrainSettings settings =
        ddaFoam::readSingleGrainSettings(utility.ddaProperties());
    utility.requireGrainSinks(settings.rhoS, settings.fluid.rho);
    const scalarList sizes = ddaFoam::readGrainSizes(dict);
    const std::vector<namedShape> shapes = readShapes(dict);
    const ddaFoam::thresholdBisection bisection =
        ddaFoam::readThresholdRun(dict, settings);
    const scalar relativeWidth = bisection.relativeWidth;
    const label maxRuns = bisection.maxRuns;

    // --- the set-ups (checked before any output), then the searches ------------
    const dda::Fluid& fluid = settings.fluid;
    printHeader(settings, sizes, shapes);

    std::vector<Row> rows;
    scalar cpuTotal = 0;
    // one progress line per (shape, size), after its row (progressLine.H)
    ddaFoam::progressLine progress("point", 0, shapes.size()*sizes.size());
    for (const namedShape& ns : shapes)
    {
        forAll(sizes, i)
        {
            Row r;
            r.shape = ns.name;
            r.d = sizes[i];
            try
            {
                // libccd runs with IEEE arithmetic (libccdFpeGuard.H)
                ddaFoam::libccdFpeGuard guard;
                const dda::SingleGrainThreshold setup(settings, ns.shape, r.d);
                r.thetaTipping = setup.tippingTheta();
                r.beta = setup.tippingAngle()*180/M_PI;
                r.muTipping = setup.tippingFriction();
                const std::clock_t c0 = std::clock();
                r.search = setup.bisection
                (
                    relativeWidth, setup.uStarOfTheta(r.thetaTipping), maxRuns
                );
                r.cpu = scalar(std::clock() - c0)/CLOCKS_PER_SEC;
            }
            catch (const std::exception& e)
            {
                FatalErrorInFunction
                    << "Shape '" << ns.name << "' (" << dda::describe(ns.shape).c_str()
                    << "), d = " << r.d << " m: " << e.what() << exit(FatalError);
            }
            r.ReStar = r.search.uStar*r.d/fluid.nu;
            r.thetaDisc = dda::lingThetaAtReStar
            (
                dda::ThresholdLimit::rolling, r.ReStar, settings.forces
            );
            r.thetaPaphitis = dda::paphitisTheta(r.ReStar);
            cpuTotal += r.cpu;
            Info<< format
                (
                    "%-10s %11.4e %10.4g %9.5f %9.5f %9.5f %7.3f %9.4f %6.3f %5d %8s %7.3f\n",
                    r.shape.c_str(), r.d, r.ReStar, r.search.theta,
                    r.thetaTipping, r.thetaDisc, r.beta,
                    r.search.theta/r.thetaDisc, r.muTipping, r.search.runs,
                    dda::toString(r.search.mode), r.cpu
                ).c_str();
            rows.push_back(r);
            progress.update
            (
                rows.size(), format("shape %s, d %g m", ns.name.c_str(), r.d), true
            );
        }
    }
    Info<< nl << "Total: " << cpuTotal << " CPU s" << nl << endl;

    utility.end(writeTable(runTime, settings, relativeWidth, shapes, rows));
    return 0;
}


// ************************************************************************* //
