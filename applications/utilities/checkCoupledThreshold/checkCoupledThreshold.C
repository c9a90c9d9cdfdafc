/*---------------------------------------------------------------------------*\
  ddaFoam: the OpenFOAM adapter of the DDA library (src/dda)
-------------------------------------------------------------------------------
Application
    checkCoupledThreshold

Description
    Checks system/coupledThresholdDict, the settings of the two-way coupled
    threshold study of triangular bedforms (paper 7.2, Fig. 6;
    tutorials/landform/coupledThreshold, docs/landform.md), against
    constant/ddaProperties, and prints them as one line

        coupledThresholdSettings {"alpha": [...], "d": [...], ...}

    (JSON) for the study's driver, coupledThreshold.py, which runs it first
    and stops, having written nothing, when it fails. It writes no file.
    \verbatim
    alpha       (10 15 20 25);  // side angles [deg], each in (0, atan(mu))
    d           (4e-4 2e-3 8e-3);   // grain diameters [m], each > 0
    nBase       41;             // base grains of every heap, >= 3
    knScaled    1e4;            // kn = knScaled W/d (kt the same)
    search      ramp;           // ramp | bisection
    jobs        2;              // points run at the same time
    flow { depth; upstream; downstream; dx; dxFlat; ny; courant;
           precursorTime; spinUpTime; spinUpTheta; reference; bedSmoothing; }
    ramp { start; fastRate; rate; end; }
    bisection { lo; hi; relativeWidth; maxRuns; approach; hold; }
    criterion { window; threshold; gateSpacing; writeInterval; }
    \endverbatim
    Lengths in grain diameters, times in t_g = sqrt(d/g'),
    g' = (s - 1)/s g, Shields numbers relative to the one-way threshold of
    the same heap (ramp, bisection) or to Ling's flat-bed rolling threshold
    at the same d (spinUpTheta): -entries lists every entry with its default
    and meaning.

Usage
    checkCoupledThreshold [-case dir]

\*---------------------------------------------------------------------------*/

#include "scalarList.H"
#include "Enum.H"

#include "utilityCase.H"

#include <cmath>
#include <sstream>
#include <string>

using namespace Foam;

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

enum class searchMethod { ramp, bisection };

const Enum<searchMethod> searchMethodNames
({
    {searchMethod::ramp, "ramp"},
    {searchMethod::bisection, "bisection"},
});

using ddaFoam::mandatory;

const ddaFoam::validEntries& flowEntries()
{
    static const ddaFoam::validEntries list
    (
        "flow",
        {
            {"depth", "40", "d", "channel depth above the flat bed, > heap height"},
            {"upstream", "40", "d", "flat bed before the upstream toe, > 0"},
            {"downstream", "120", "d", "flat bed after the downstream toe, > 0"},
            {"dx", "1", "d", "cell length along the heap, > 0"},
            {"dxFlat", "4", "d", "cell length at the channel's ends, > 0"},
            {"ny", "20", "", "cells across the depth, >= 4"},
            {"courant", "0.25", "-",
                "fluid step = courant d / (largest Ubar of the run), > 0"},
            {"precursorTime", "800", "t_g",
                "one-column precursor over the flat bed, > 0"},
            {"spinUpTime", "30", "t_g",
                "flow over the heap, grains held fixed, > 0"},
            {"spinUpTheta", "0.1", "-",
                "Shields number of the spin-up / Ling's flat-bed rolling"
                " threshold at d, > 0"},
            {"reference", "(-55 -30)", "d",
                "(lo hi): approach-flow window of the flat bed, from the crest,"
                " lo < hi, upstream of the heap"},
            {"bedSmoothing", "3", "d",
                "bed line averaging width (coupling smoothingWidth), > 0"},
        }
    );
    return list;
}


const ddaFoam::validEntries& rampEntries()
{
    static const ddaFoam::validEntries list
    (
        "ramp",
        {
            {"start", "0.5", "-",
                "theta where the slow ramp starts / the one-way theta, > 0"},
            {"fastRate", "0.3", "-",
                "relative growth of theta per window before start, > 0"},
            {"rate", "0.1", "-",
                "relative growth of theta per window from start on (the"
                " bracket's width), in (0, fastRate]"},
            {"end", "2.5", "-",
                "theta where the ramp ends / the one-way theta, > start"},
        }
    );
    return list;
}


const ddaFoam::validEntries& bisectionEntries()
{
    static const ddaFoam::validEntries list
    (
        "bisection",
        {
            {"lo", "0.5", "-", "first lower theta / the one-way theta, > 0"},
            {"hi", "2", "-", "first upper theta / the one-way theta, > lo"},
            {"relativeWidth", "0.1", "-",
                "stop at (theta_hi - theta_lo)/theta <= this, > 0"},
            {"maxRuns", "10", "", "coupled runs per point at most, >= 2"},
            {"approach", "2", "window",
                "ramp from the spin-up to the run's Ubar (half cosine), > 0"},
            {"hold", "1", "window", "then held at it, > 0"},
        }
    );
    return list;
}


const ddaFoam::validEntries& criterionEntries()
{
    static const ddaFoam::validEntries list
    (
        "criterion",
        {
            {"window", "5", "t_g",
                "the flux window T (docs/landform.md), > 0"},
            {"threshold", "1e-3", "-",
                "q*_c: N_c = ceil(q*_c T L sqrt((s-1) g d)/d^2) grains, > 0"},
            {"gateSpacing", "0.5", "d",
                "flux gates over the heap, midway between lattice columns,"
                " in (0, 1]"},
            {"writeInterval", "0.5", "window",
                "fields and discs written every this, > 0"},
        }
    );
    return list;
}


const ddaFoam::validEntries& coupledThresholdDictEntries()
{
    static const ddaFoam::validEntries list
    (
        "system/coupledThresholdDict",
        {
            {"alpha", mandatory, "deg",
                "side angles, a non-empty list, each in (0, atan(mu))"},
            {"d", mandatory, "m", "grain diameters, a non-empty list, each > 0"},
            {"nBase", "41", "", "base grains of every heap, >= 3"},
            {"knScaled", "1e4", "-", "kn = kt = knScaled W/d, > 0"},
            {"search", "ramp", "", "ramp | bisection"},
            {"jobs", "2", "", "points run at the same time, >= 1"},
            {"flow", "the defaults below", "", "channel, mesh, spin-up", &flowEntries()},
            {"ramp", "the defaults below", "", "search ramp: the discharge ramp", &rampEntries()},
            {"bisection", "the defaults below", "", "search bisection: runs at fixed Ubar", &bisectionEntries()},
            {"criterion", "the defaults below", "", "the flux onset", &criterionEntries()},
        }
    );
    return list;
}


//- Reads the checked numbers of one (sub-)dictionary into the JSON object
//- json: positive() > 0, count() >= min
struct reader
{
    const dictionary& dict;
    std::ostringstream& json;
    bool first = true;

    void put(const word& key, const std::string& value)
    {
        json << (first ? "" : ", ") << '"' << key << "\": " << value;
        first = false;
    }

    scalar positive(const word& key, const scalar deflt, const char* what)
    {
        const scalar v =
            ddaFoam::getPositiveOrDefault(dict, key, deflt, what);
        std::ostringstream s;
        s.precision(17);
        s << v;
        put(key, s.str());
        return v;
    }

    label count(const word& key, const label deflt, const label min)
    {
        const label n = dict.getOrDefault<label>(key, deflt, keyType::LITERAL);
        if (n < min)
        {
            FatalIOErrorInFunction(ddaFoam::entryStream(dict, key))
                << "Entry '" << key << "' must be >= " << min << ", found: "
                << key << ' ' << n << ';' << nl << exit(FatalIOError);
        }
        put(key, std::to_string(n));
        return n;
    }
};


std::string jsonList(const scalarList& values)
{
    std::ostringstream s;
    s.precision(17);
    s << '[';
    forAll(values, i)
    {
        s << (i ? ", " : "") << values[i];
    }
    s << ']';
    return s.str();
}


//- The list key of dict: not empty, every value in (lo, hi)
scalarList checkedList
(
    const dictionary& dict,
    const word& key,
    const scalar lo,
    const scalar hi,
    const std::string& range
)
{
    const scalarList values(dict.get<scalarList>(key, keyType::LITERAL));
    if (values.empty())
    {
        FatalIOErrorInFunction(ddaFoam::entryStream(dict, key))
            << "Entry '" << key << "' is an empty list: give at least one"
            << " value, each " << range.c_str() << nl << exit(FatalIOError);
    }
    for (const scalar v : values)
    {
        if (!(v > lo && v < hi))
        {
            FatalIOErrorInFunction(ddaFoam::entryStream(dict, key))
                << "Entry '" << key << "' has the value " << v
                << ": each must be " << range.c_str() << nl
                << exit(FatalIOError);
        }
    }
    return values;
}


//- flow { reference (lo hi); }: lo < hi < 0 (upstream of the crest)
void checkReference(const dictionary& flow, std::ostringstream& json)
{
    scalarList ref({-55, -30});
    if (flow.found("reference", keyType::LITERAL))
    {
        ref = flow.get<scalarList>("reference", keyType::LITERAL);
    }
    if (ref.size() != 2 || !(ref[0] < ref[1]) || !(ref[1] < 0))
    {
        FatalIOErrorInFunction(ddaFoam::entryStream(flow, "reference"))
            << "Entry 'reference' of 'flow' must be (lo hi) in diameters from"
            << " the crest with lo < hi < 0 (the flat bed upstream), found: "
            << ref << nl << exit(FatalIOError);
    }
    json << ", \"reference\": " << jsonList(ref);
}


//- The sub-dictionary key of dict, or an empty one
const dictionary& subOrEmpty(const dictionary& dict, const word& key)
{
    const dictionary* p = dict.findDict(key, keyType::LITERAL);
    return p ? *p : dictionary::null;
}


//- flow { }: the channel, the mesh and the spin-up
void readFlow(const dictionary& dict, std::ostringstream& json)
{
    const dictionary& flow = subOrEmpty(dict, "flow");
    json << ", \"flow\": {";
    reader f{flow, json};
    f.positive("depth", 40, "channel depth [d]");
    f.positive("upstream", 40, "flat bed upstream [d]");
    f.positive("downstream", 120, "flat bed downstream [d]");
    f.positive("dx", 1, "cell length on the heap [d]");
    f.positive("dxFlat", 4, "cell length at the ends [d]");
    f.count("ny", 20, 4);
    f.positive("courant", 0.25, "fluid step factor");
    f.positive("precursorTime", 800, "precursor duration [t_g]");
    f.positive("spinUpTime", 30, "spin-up duration [t_g]");
    f.positive("spinUpTheta", 0.1, "spin-up theta / Ling's");
    f.positive("bedSmoothing", 3, "bed line averaging width [d]");
    checkReference(flow, json);
    json << '}';
}


//- ramp { }: rate <= fastRate, end > start
void readRamp(const dictionary& dict, std::ostringstream& json)
{
    const dictionary& ramp = subOrEmpty(dict, "ramp");
    json << ", \"ramp\": {";
    reader r{ramp, json};
    const scalar start = r.positive("start", 0.5, "theta_start/theta_oneWay");
    const scalar fast = r.positive("fastRate", 0.3, "growth per window");
    const scalar rate = r.positive("rate", 0.1, "growth per window");
    const scalar end = r.positive("end", 2.5, "theta_end/theta_oneWay");
    json << '}';
    if (rate > fast)
    {
        FatalIOErrorInFunction(ddaFoam::entryStream(ramp, "rate"))
            << "Entry 'rate' of 'ramp' (" << rate << ") must not exceed"
            << " 'fastRate' (" << fast << ")" << nl << exit(FatalIOError);
    }
    if (!(end > start))
    {
        FatalIOErrorInFunction(ddaFoam::entryStream(ramp, "end"))
            << "Entry 'end' of 'ramp' (" << end << ") must exceed 'start' ("
            << start << ")" << nl << exit(FatalIOError);
    }
}


//- bisection { }: hi > lo
void readBisection(const dictionary& dict, std::ostringstream& json)
{
    const dictionary& bis = subOrEmpty(dict, "bisection");
    json << ", \"bisection\": {";
    reader b{bis, json};
    const scalar lo = b.positive("lo", 0.5, "theta_lo/theta_oneWay");
    const scalar hi = b.positive("hi", 2, "theta_hi/theta_oneWay");
    b.positive("relativeWidth", 0.1, "bracket width");
    b.count("maxRuns", 10, 2);
    b.positive("approach", 2, "approach [windows]");
    b.positive("hold", 1, "hold [windows]");
    json << '}';
    if (!(hi > lo))
    {
        FatalIOErrorInFunction(ddaFoam::entryStream(bis, "hi"))
            << "Entry 'hi' of 'bisection' (" << hi << ") must exceed 'lo' ("
            << lo << ")" << nl << exit(FatalIOError);
    }
}


//- criterion { }: gateSpacing <= 1 d
void readCriterion(const dictionary& dict, std::ostringstream& json)
{
    const dictionary& crit = subOrEmpty(dict, "criterion");
    json << ", \"criterion\": {";
    reader c{crit, json};
    c.positive("window", 5, "flux window [t_g]");
    c.positive("threshold", 1e-3, "q*_c");
    const scalar gate = c.positive("gateSpacing", 0.5, "gate spacing [d]");
    c.positive("writeInterval", 0.5, "write interval [windows]");
    json << '}';
    if (gate > 1)
    {
        FatalIOErrorInFunction(ddaFoam::entryStream(crit, "gateSpacing"))
            << "Entry 'gateSpacing' of 'criterion' (" << gate << " d) must"
            << " be at most 1 d: a grain that leaves its place must cross a"
            << " gate" << nl << exit(FatalIOError);
    }
}


//- Reads and checks every setting of coupledThresholdDict, as JSON
std::string readSettings(const dictionary& dict, const scalar mu)
{
    std::ostringstream json;
    const scalar alphaMax = std::atan(mu)*180/M_PI;
    std::ostringstream alphaRange;
    alphaRange << "in (0, atan(mu) = " << alphaMax << ") deg (mu " << mu
        << " of constant/ddaProperties contact: a steeper heap collapses,"
        << " paper 7.2.1)";
    const scalarList alpha =
        checkedList(dict, "alpha", 0, alphaMax, alphaRange.str());
    const scalarList d = checkedList(dict, "d", 0, GREAT, "> 0 [m]");
    json << "{\"alpha\": " << jsonList(alpha) << ", \"d\": " << jsonList(d);

    reader top{dict, json, false};
    top.count("nBase", 41, 3);
    top.positive("knScaled", 1e4, "kn d/W");
    const searchMethod method =
        searchMethodNames.getOrDefault("search", dict, searchMethod::ramp);
    top.put("search", '"' + std::string(searchMethodNames[method]) + '"');
    top.count("jobs", 2, 1);

    readFlow(dict, json);
    readRamp(dict, json);
    readBisection(dict, json);
    readCriterion(dict, json);
    json << ", \"mu\": " << mu << '}';
    return json.str();
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    ddaFoam::utilityCase utility
    (
        argc, argv,
        "Checks system/coupledThresholdDict (the two-way coupled threshold"
        " study of bedforms, tutorials/landform/coupledThreshold) against"
        " constant/ddaProperties and prints the settings as one JSON line"
        " for coupledThreshold.py; writes nothing.",
        "coupledThresholdDict", coupledThresholdDictEntries()
    );
    const dictionary& ddaProperties = utility.ddaProperties();

    const scalar mu = ddaFoam::readContactSettings(ddaProperties).mu;
    const dda::Fluid fluid = ddaFoam::readFluid(ddaProperties);
    const scalar rhoS = ddaFoam::readGrainDensity(ddaProperties);
    const scalar g = mag(ddaFoam::readGravity(ddaProperties));
    utility.requireGrainSinks(rhoS, fluid.rho);
    std::string json = readSettings(utility.dict(), mu);
    std::ostringstream material;
    material.precision(17);
    material << ", \"rhoS\": " << rhoS << ", \"rhoF\": " << fluid.rho
        << ", \"nu\": " << fluid.nu << ", \"g\": " << g
        << ", \"shape\": \""
        << dda::toString(ddaFoam::readParticleShape(ddaProperties)) << "\"}";
    json.back() = ' ';
    json += material.str();

    Info<< "coupledThresholdSettings " << json.c_str() << nl << endl;
    Info<< "End" << nl << endl;
    return 0;
}


// ************************************************************************* //
