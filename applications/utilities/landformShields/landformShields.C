/*---------------------------------------------------------------------------*\
  ddaFoam: the OpenFOAM adapter of the DDA library (src/dda)
-------------------------------------------------------------------------------
Application
    landformShields

Description
    The Shields diagram of a triangular bedform (paper 7.2, Figs. 6 and 7;
    physics.md "Bedforms") under a prescribed bed shear (no CFD:
    uniform or crestSpeedUp) or under the coupled solver's bed shear over a
    heap of the same shape (profile wallShear: a ddaPisoFoam bedShear.csv
    per alpha, dda/WallShearProfile.hpp):
    for every side angle alpha and grain size d, a heap of nBase base grains
    (dda/Landform.hpp) is built, settled, and its threshold friction velocity
    u*_0 is found by bisection on the sediment-flux criterion of
    dda/LandformThreshold.hpp (which documents the shear model, the flux
    q* = N d^2/(T L sqrt((s-1) g d)) and its threshold). The flat-bed
    single-grain curve (Ling's rolling limit, dda/LingCriterion.hpp) and the
    Paphitis (2001) fit are written next to it.

    Reads constant/ddaProperties (particleShape, gravity, fluid, discs.rho,
    contact: mu, kt/kn, normalDamping; integrator; fluidForces) and
    system/landformShieldsDict:
    \verbatim
    alpha       (10 15 20 25);      // side angles [deg], each < atan(mu)
    d           (1e-4 1e-3);        // grain sizes [m], or dMin/dMax/nD
    nBase       61;                 // base grains of every heap
    fixedBase   yes;
    relativeWidth 0.05;             // bisection: (theta_hi - theta_lo)/theta
    maxRuns     60;                 // runs per point at most
    nThreads    2;                  // points computed concurrently
    // the threshold search (landformDictionaries.H): knScaled, settleTime,
    // restTime, settleDamping, settleViscousRate, rampTime, window,
    // shear { profile; speedUp; leeFactor; ...; wallShear { d; crest;
    // reference; tables; } }, flux { leaveFraction; threshold; }
    snapshots                       // optional: Fig. 7 analogue
    {
        alpha       20;             // one of the sweep's points
        d           1e-3;
        instants    8;              // snapshots over the run
        uStarFactor 1.05;           // run at this x u*_hi of the bracket
    }
    \endverbatim

    Output (postProcessing/landformShields/<startTime>/):
        landformShields.dat  '#' header naming the columns, then one row per
                             (alpha, d), alpha outer, d increasing:
            alpha d Re_star theta theta_lo theta_hi uStar uStar_lo uStar_hi
            theta_flat Re_star_flat theta_flat_at_Re theta_paphitis_at_Re
            theta_max discs rows exposed runs left qStar
            first_x first_zeta first_upstream first_upwards first_rolling
            first_lifted frac_upstream frac_upwards frac_rolling frac_lifted
            rest_displacement rest_speed cpu_s
          alpha [deg]; d [m]; theta = (theta_lo + theta_hi)/2 with u*_0 (the
          upstream u*); Re_star = u*_0 d/nu; theta_flat, Re_star_flat: Ling's
          flat-bed rolling limit for the same d; theta_flat_at_Re: Ling's
          rolling limit at the landform's Re_star; theta_paphitis_at_Re the
          Paphitis fit there; theta_max the Shields number of the largest
          u* on the heap (the crest's, crestSpeedUp); exposed: exposed free grains; left, qStar: the
          run at u*_hi; first_*: the first grain to leave its place in that
          run (x [d] from the crest, zeta its height 0 toe .. 1 crest, 1/0
          flags), frac_*: fractions of all grains that left in it;
          rest_displacement [d], rest_speed [m/s]: residual motion of the
          settled heap over the no-flow rest window; cpu_s of the point.
        flatBed.dat          Re_star theta_ling_rolling theta_paphitis, for
                             the plot's flat-bed curves
        snapshots/alpha<A>_d<D>/discs_<k>.vtk, discs.vtk.series (ParaView;
            point data displacement [d]), snapshot_<k>.csv (x y d
            displacement_over_d fixed), departures.csv

Usage
    landformShields [-case dir]

\*---------------------------------------------------------------------------*/

#include "OFstream.H"
#include "OSspecific.H"
#include "scalarList.H"
#include "Switch.H"

#include "landformDictionaries.H"
#include "integratorModel.H"
#include "utilityCase.H"

#include "dda/Error.hpp"
#include "dda/LandformThreshold.hpp"
#include "dda/LingCriterion.hpp"
#include "dda/ShieldsCurves.hpp"
#include "dda/VtkWriter.hpp"

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

using namespace Foam;

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

constexpr double pi = 3.14159265358979323846;

struct Point
{
    double alphaDeg = 0, d = 0;
    dda::LandformSearch search;
    dda::CriticalShear flat{};
    double thetaFlatAtRe = 0, paphitisAtRe = 0;
    std::size_t discs = 0;
    int rows = 0;
    dda::SettleReport rest;
    double cpu = 0;
    double shearMax = 1;
    std::string error;
};

std::string fmt(const char* f, double x)
{
    char buf[64];
    std::snprintf(buf, sizeof(buf), f, x);
    return buf;
}

//- Legacy VTK of the discs with their displacement [d]
void writeSnapshotVtk
(
    const std::string& path,
    const dda::World& world,
    const std::vector<double>& displacement
)
{
    std::ofstream os(path);
    if (!os) throw dda::Error("cannot write " + path);
    const std::size_t n = world.discs.size();
    os << "# vtk DataFile Version 3.0\nlandform snapshot, t = " << world.time
       << "\nASCII\nDATASET POLYDATA\nPOINTS " << n << " double\n";
    os.precision(10);
    for (const dda::Disc& d : world.discs) os << d.x << ' ' << d.y << " 0\n";
    os << "VERTICES " << n << ' ' << 2*n << '\n';
    for (std::size_t i = 0; i < n; ++i) os << "1 " << i << '\n';
    os << "POINT_DATA " << n << "\nSCALARS radius double 1\nLOOKUP_TABLE default\n";
    for (const dda::Disc& d : world.discs) os << d.radius() << '\n';
    os << "SCALARS displacement double 1\nLOOKUP_TABLE default\n";
    for (std::size_t i = 0; i < n; ++i) os << displacement[i]/world.discs[i].d << '\n';
    os << "SCALARS fixed int 1\nLOOKUP_TABLE default\n";
    for (const dda::Disc& d : world.discs) os << (d.fixed ? 1 : 0) << '\n';
    os << "VECTORS velocity double\n";
    for (const dda::Disc& d : world.discs) os << d.vx << ' ' << d.vy << " 0\n";
}



//- The entries of snapshots { }, read in main
const Foam::ddaFoam::validEntries& snapshotEntries()
{
    using namespace Foam::ddaFoam;
    static const validEntries list
    (
        "snapshots",
        {
            {"alpha", mandatory, "deg", "side angle, one of the sweep's"},
            {"d", mandatory, "m", "grain diameter, > 0"},
            {"instants", "8", "", "snapshots over the run, >= 2"},
            {"uStarFactor", "1.05", "-", "u* of the run / u*_hi of the bracket"},
        }
    );
    return list;
}


//- The entries of system/landformShieldsDict: the sweep's, read in main,
//- and the threshold search's (readLandformThreshold)
const Foam::ddaFoam::validEntries& landformShieldsDictEntries()
{
    using namespace Foam::ddaFoam;
    static const validEntries list
    (
        "system/landformShieldsDict",
        entryList
        {
            {"alpha", mandatory, "deg",
                "(a1 a2 ...): side angles, each in (0, 60] and below"
                " atan(mu)"},
        }
      + grainSizeEntries()
      + entryList
        {
            {"nBase", "61", "", "base grains of every heap, >= 2"},
            {"fixedBase", "yes", "", "base row fixed (no: free on a floor)"},
            {"relativeWidth", "0.05", "-",
                "bisection: (theta_hi - theta_lo)/theta requested, > 0"},
            {"maxRuns", "60", "", "runs per point at most, >= 2"},
            {"nThreads", "1", "", "points computed concurrently, >= 1"},
            {"snapshots", "none", "", "snapshots around the onset",
                &snapshotEntries()},
        }
      + landformThresholdEntries()
    );
    return list;
}


//- The snapshots { } of the sweep (instants 0: none)
struct snapshotRequest
{
    scalar alpha = 0, d = 0, factor = 1;
    label instants = 0;
};


//- The sweep: every run's settings, the points and the bisection
struct sweep
{
    dda::LandformThresholdSettings s;
    scalarList alphas;
    //- profile wallShear: the coupled solver's shear over a heap of each
    //- alpha (empty otherwise)
    std::vector<dda::WallShearProfile> wallShear;
    scalarList sizes;
    label nBase;
    bool fixedBase;
    scalar relativeWidth;
    label maxRuns;
    label nThreads;
    snapshotRequest snapshots;

    //- The settings of side angle alpha [deg] (its wall-shear profile)
    dda::LandformThresholdSettings settingsFor(const scalar alphaDeg) const
    {
        dda::LandformThresholdSettings sa = s;
        forAll(alphas, k)
        {
            if (!wallShear.empty() && mag(alphas[k] - alphaDeg) < 1e-9)
            {
                sa.shear.wall = wallShear[k];
            }
        }
        return sa;
    }

    //- The heap of the sweep at (alpha [deg], d [m])
    dda::LandformGeometry geometry(const scalar alphaDeg, const scalar d) const
    {
        dda::LandformGeometry g;
        g.alpha = alphaDeg*pi/180;
        g.d = d;
        g.nBase = int(nBase);
        g.fixedBase = fixedBase;
        g.rho = s.rhoS;
        return g;
    }
};


//- The material, flow and integrator of every run, from ddaProperties
dda::LandformThresholdSettings readRunSettings
(
    const ddaFoam::utilityCase& utility
)
{
    const dictionary& ddaProperties = utility.ddaProperties();
    dda::LandformThresholdSettings s;
    s.shape = ddaFoam::readParticleShape(ddaProperties);
    s.g = mag(ddaFoam::readGravity(ddaProperties));
    s.fluid = ddaFoam::readFluid(ddaProperties);
    s.rhoS = ddaFoam::readGrainDensity(ddaProperties);
    s.forces = ddaFoam::readFluidForces(ddaProperties);
    s.contact = ddaFoam::readContactSettings(ddaProperties);
    const std::shared_ptr<const ddaFoam::integratorModel> model
    (
        ddaFoam::integratorModel::New(ddaProperties).ptr()
    );
    const ddaFoam::integratorSettings integ = model->settings();
    s.integrator = integ.name;
    s.explicitSettings = integ.explicitSettings;
    s.implicitSettings = integ.implicitSettings;
    s.newIntegrator = [model]() { return model->newIntegrator(); };
    utility.requireGrainSinks(s.rhoS, s.fluid.rho);
    return s;
}


//- snapshots { }: one of the sweep's angles when the shear is wallShear
snapshotRequest readSnapshots(const sweep& w, const dictionary& dict)
{
    snapshotRequest r;
    const dictionary* snapDict = dict.findDict("snapshots", keyType::LITERAL);
    if (!snapDict) return r;
    r.alpha = snapDict->get<scalar>("alpha", keyType::LITERAL);
    r.d = ddaFoam::getPositive(*snapDict, "d", "grain size [m]");
    r.instants = ddaFoam::getLabelOrDefault
        (*snapDict, "instants", 8, 2, "snapshots");
    r.factor = ddaFoam::getPositiveOrDefault
        (*snapDict, "uStarFactor", 1.05, "u* of the run / u*_hi");
    ddaFoam::checkLandformAngle(*snapDict, r.alpha, w.s.contact);
    bool inSweep = false;
    for (const scalar a : w.alphas) inSweep = inSweep || mag(a - r.alpha) < 1e-9;
    if (!w.wallShear.empty() && !inSweep)
    {
        FatalIOErrorInFunction(ddaFoam::entryStream(*snapDict, "alpha"))
            << "snapshots { alpha " << r.alpha << "; }: with shear"
            << " profile wallShear the snapshot angle must be one of the"
            << " sweep's 'alpha' " << w.alphas << " (each has its table)"
            << nl << exit(FatalIOError);
    }
    return r;
}


//- Stage 1: the input, all checked before anything is computed
sweep readSweep(const ddaFoam::utilityCase& utility)
{
    const dictionary& dict = utility.dict();
    sweep w;
    w.s = readRunSettings(utility);
    ddaFoam::readLandformThreshold(dict, w.s);

    w.alphas = dict.get<scalarList>("alpha", keyType::LITERAL);
    if (w.alphas.empty())
    {
        FatalIOErrorInFunction(ddaFoam::entryStream(dict, "alpha"))
            << "Entry 'alpha' (side angles [deg]) is empty" << nl
            << exit(FatalIOError);
    }
    for (const scalar a : w.alphas)
    {
        ddaFoam::checkLandformAngle(dict, a, w.s.contact);
    }
    w.wallShear = ddaFoam::readWallShearProfiles
    (
        dict, w.alphas, utility.runTime().globalPath()
    );
    w.sizes = ddaFoam::readGrainSizes(dict);
    w.nBase = ddaFoam::getLabelOrDefault(dict, "nBase", 61, 2, "base grains");
    w.fixedBase = dict.getOrDefault<Switch>("fixedBase", true);
    w.relativeWidth = ddaFoam::getPositiveOrDefault
        (dict, "relativeWidth", 0.05, "bisection width [-]");
    w.maxRuns = ddaFoam::getLabelOrDefault(dict, "maxRuns", 60, 2, "runs");
    w.nThreads =
        ddaFoam::getLabelOrDefault(dict, "nThreads", 1, 1, "threads");
    w.snapshots = readSnapshots(w, dict);
    return w;
}


//- Stage 2: the settings on screen
void printSweep(const sweep& w)
{
    const dda::LandformThresholdSettings& s = w.s;
    Info<< "Landform Shields diagram, "
        << (w.wallShear.empty()
            ? "prescribed shear" : "coupled solver's bed shear") << nl
        << "    alpha       " << w.alphas << " deg" << nl
        << "    d           " << w.sizes << " m" << nl
        << "    heap        nBase " << w.nBase << ", base "
        << (w.fixedBase ? "fixed" : "free on a floor") << nl
        << "    material    s = " << s.rhoS/s.fluid.rho << ", mu "
        << s.contact.mu << " (friction angle "
        << std::atan(s.contact.mu)*180/pi << " deg), kt/kn "
        << s.contact.kt/s.contact.kn << ", normalDamping "
        << s.contact.normalDamping << ", knScaled " << s.knScaled << nl
        << "    shear       " << dda::toString(s.shear.profile)
        << " (speedUp " << s.shear.speedUp << "), leeFactor "
        << s.shear.leeFactor << nl;
    forAll(w.wallShear, k)
    {
        Info<< "    wallShear   alpha " << w.alphas[k] << ": "
            << w.wallShear[k].source << ", u*_ref "
            << w.wallShear[k].uStarRef << " m/s, largest u*/u*_ref "
            << w.wallShear[k].largest(s.shear.leeFactor) << nl;
    }
    Info
        << "    flux        leaves its place beyond " << s.leaveFraction
        << " d; threshold q* = " << s.fluxThreshold << nl
        << "    runs        settle " << s.settleTime << " + rest "
        << s.restTime << " t_g; ramp " << s.rampTime << " + window "
        << s.window << " t_g" << nl
        << "    bisection   relativeWidth " << w.relativeWidth << ", "
        << w.nThreads << " thread(s)" << nl << endl;
}


//- The search of one point (alpha, d); an error is kept in p.error
void searchPoint(const sweep& w, Point& p)
{
    const dda::LandformThresholdSettings& s = w.s;
    const auto t0 = std::chrono::steady_clock::now();
    try
    {
        const dda::LandformThreshold lt
        (
            w.settingsFor(p.alphaDeg), w.geometry(p.alphaDeg, p.d)
        );
        p.discs = lt.heap().discs.size();
        p.rows = lt.heap().rows;
        p.rest = lt.restReport();
        p.shearMax = lt.largestShearFactor();
        dda::LingCriterionSettings ling;
        p.flat = dda::lingCriticalShear
        (
            dda::ThresholdLimit::rolling, p.d, s.rhoS, s.g, s.fluid,
            s.forces, ling
        );
        p.search =
            lt.bisection(w.relativeWidth, p.flat.uStar, int(w.maxRuns));
        const double Re = lt.ReStar(p.search.uStar);
        p.thetaFlatAtRe =
            dda::lingThetaAtReStar(dda::ThresholdLimit::rolling, Re, s.forces);
        p.paphitisAtRe = dda::paphitisTheta(Re);
    }
    catch (const std::exception& e)
    {
        p.error = e.what();
    }
    p.cpu = std::chrono::duration<double>
    (
        std::chrono::steady_clock::now() - t0
    ).count();
}


//- Stage 3: every point, on nThreads threads. Rows and progress lines come
//- in the sweep's order, whichever thread finishes first: a finished point
//- waits for those before it (printed, under printMutex, by the thread that
//- completes the run of finished points)
std::vector<Point> runSweep(const sweep& w)
{
    std::vector<Point> points;
    for (const scalar a : w.alphas)
    {
        for (const scalar d : w.sizes)
        {
            Point p;
            p.alphaDeg = a;
            p.d = d;
            points.push_back(p);
        }
    }

    std::mutex printMutex;
    std::vector<char> finished(points.size(), 0);
    std::size_t nPrinted = 0;
    ddaFoam::progressLine progress("point", 0, points.size());
    const auto printRow = [&](const Point& p)
    {
        if (p.error.empty())
            std::printf("    alpha %5.1f d %-9.3g %6zu discs: theta %.4f [%.4f %.4f],"
                        " flat %.4f, %d runs, %.1f s\n", p.alphaDeg, p.d, p.discs,
                        p.search.theta, p.search.thetaLo, p.search.thetaHi,
                        p.flat.theta, p.search.runs, p.cpu);
        else
            std::printf("    alpha %5.1f d %-9.3g failed: %s\n", p.alphaDeg, p.d,
                        p.error.c_str());
        std::printf
        (
            "%s\n",
            progress.line
            (
                double(nPrinted + 1),
                ddaFoam::format("alpha %g deg, d %g m", p.alphaDeg, p.d)
            ).c_str()
        );
        std::fflush(stdout);
    };
    std::atomic<std::size_t> next(0);
    const auto work = [&]()
    {
        for (std::size_t k = next++; k < points.size(); k = next++)
        {
            searchPoint(w, points[k]);
            std::lock_guard<std::mutex> lock(printMutex);
            finished[k] = 1;
            while (nPrinted < points.size() && finished[nPrinted])
            {
                printRow(points[nPrinted]);
                ++nPrinted;
            }
        }
    };
    {
        std::vector<std::thread> pool;
        for (label t = 0; t < w.nThreads; ++t) pool.emplace_back(work);
        for (std::thread& t : pool) t.join();
    }
    for (const Point& p : points)
    {
        if (!p.error.empty())
        {
            FatalErrorInFunction
                << "alpha " << p.alphaDeg << " deg, d " << p.d << " m: "
                << p.error << nl << exit(FatalError);
        }
    }
    return points;
}


//- One row of landformShields.dat
void writePoint(OFstream& os, const sweep& w, const Point& p)
{
    const dda::LandformSearch& r = p.search;
    const dda::LandformRun& hi = r.atHi;
    const double nu = w.s.fluid.nu;
    int up = 0, upw = 0, roll = 0, lift = 0;
    for (const dda::Departure& dep : hi.departures)
    {
        up += dep.upstreamFace(); upw += dep.upwards();
        roll += dep.rolling(p.d); lift += dep.lifted;
    }
    const double nDep = std::max<std::size_t>(1, hi.departures.size());
    dda::Departure first;
    if (!hi.departures.empty()) first = hi.departures.front();
    os  << p.alphaDeg << ' ' << p.d << ' ' << r.uStar*p.d/nu << ' '
        << r.theta << ' ' << r.thetaLo << ' ' << r.thetaHi << ' '
        << r.uStar << ' ' << r.uStarLo << ' ' << r.uStarHi << ' '
        << p.flat.theta << ' ' << p.flat.ReStar << ' ' << p.thetaFlatAtRe << ' '
        << p.paphitisAtRe << ' ' << r.theta*p.shearMax*p.shearMax << ' '
        << label(p.discs) << ' ' << p.rows << ' '
        << hi.exposed << ' ' << r.runs << ' ' << hi.left << ' ' << hi.qStar << ' '
        << first.x0/p.d << ' ' << first.zeta << ' ' << int(first.upstreamFace())
        << ' ' << int(first.upwards()) << ' ' << int(first.rolling(p.d)) << ' '
        << int(first.lifted) << ' ' << up/nDep << ' ' << upw/nDep << ' '
        << roll/nDep << ' ' << lift/nDep << ' ' << p.rest.largestDisplacement
        << ' ' << p.rest.largestSpeed << ' ' << p.cpu << nl;
}


//- Stage 4: landformShields.dat and flatBed.dat in outDir
void writeTables
(
    const fileName& outDir,
    const sweep& w,
    const std::vector<Point>& points
)
{
    const dda::LandformThresholdSettings& s = w.s;
    mkDir(outDir);
    {
        OFstream os(outDir/"landformShields.dat");
        os  << "# alpha d Re_star theta theta_lo theta_hi uStar uStar_lo uStar_hi"
            << " theta_flat Re_star_flat theta_flat_at_Re theta_paphitis_at_Re theta_max"
            << " discs rows exposed runs left qStar"
            << " first_x first_zeta first_upstream first_upwards first_rolling"
            << " first_lifted frac_upstream frac_upwards frac_rolling frac_lifted"
            << " rest_displacement rest_speed cpu_s" << nl;
        os  << "# nBase " << w.nBase << " fixedBase " << (w.fixedBase ? 1 : 0)
            << " shear " << dda::toString(s.shear.profile) << " speedUp "
            << s.shear.speedUp << " leeFactor " << s.shear.leeFactor
            << " leaveFraction " << s.leaveFraction << " fluxThreshold "
            << s.fluxThreshold << " mu " << s.contact.mu << " knScaled " << s.knScaled
            << " window " << s.window << " rampTime " << s.rampTime << nl;
        forAll(w.wallShear, k)
        {
            os  << "# wallShear alpha " << w.alphas[k] << " table "
                << w.wallShear[k].source << " uStar_ref "
                << w.wallShear[k].uStarRef << nl;
        }
        for (const Point& p : points) writePoint(os, w, p);
    }
    {
        OFstream os(outDir/"flatBed.dat");
        os  << "# Re_star theta_ling_rolling theta_paphitis" << nl;
        for (int k = 0; k <= 200; ++k)
        {
            const double Re = std::pow(10.0, -2.0 + 6.0*k/200.0);
            os  << Re << ' '
                << dda::lingThetaAtReStar(dda::ThresholdLimit::rolling, Re, s.forces)
                << ' ' << dda::paphitisTheta(Re) << nl;
        }
    }
    Info<< nl << "Wrote " << (outDir/"landformShields.dat") << nl;
}


//- The snapshot files of one run: discs_<k>.vtk, snapshot_<k>.csv, the
//- series, departures.csv
struct snapshotWriter
{
    const dda::LandformThreshold& lt;
    const fileName dir;
    const double uStar;
    std::vector<dda::SeriesEntry> series;
    int k = 0;

    void operator()
    (
        const dda::World& w,
        const double t,
        const std::vector<double>& disp
    )
    {
        const std::string name = "discs_" + std::to_string(k) + ".vtk";
        writeSnapshotVtk(dir/name, w, disp);
        series.push_back({name, t});
        std::ofstream csv(dir/("snapshot_" + std::to_string(k) + ".csv"));
        csv << "# t = " << t << " s = " << t/lt.grainTime() << " t_g; u*_0 = "
            << uStar << " m/s, theta = " << lt.theta(uStar)
            << "\nx,y,d,displacement_over_d,fixed\n";
        csv.precision(10);
        for (std::size_t i = 0; i < w.discs.size(); ++i)
            csv << w.discs[i].x << ',' << w.discs[i].y << ',' << w.discs[i].d << ','
                << disp[i]/w.discs[i].d << ',' << (w.discs[i].fixed ? 1 : 0) << '\n';
        ++k;
    }

    void departures(const dda::LandformRun& run, const scalar d) const
    {
        std::ofstream dep(dir/"departures.csv");
        dep << "disc,time,time_over_tg,x0_over_d,y0_over_d,zeta,dx_over_d,dy_over_d,"
               "rotation,upstream,upwards,rolling,lifted\n";
        for (const dda::Departure& e : run.departures)
            dep << e.disc << ',' << e.time << ',' << e.time/lt.grainTime() << ','
                << e.x0/d << ',' << e.y0/d << ',' << e.zeta << ','
                << e.dx/d << ',' << e.dy/d << ',' << e.rotation << ','
                << e.upstreamFace() << ',' << e.upwards() << ',' << e.rolling(d)
                << ',' << e.lifted << '\n';
    }
};


//- Stage 5: the snapshots around the onset (Fig. 7 analogue), a run at
//- uStarFactor x u*_hi of the point's bracket (searched when the point is
//- not in the sweep)
void writeSnapshots
(
    const fileName& outDir,
    const sweep& w,
    const std::vector<Point>& points
)
{
    const snapshotRequest& q = w.snapshots;
    const dda::LandformThresholdSettings& s = w.s;
    const Point* match = nullptr;
    for (const Point& p : points)
    {
        if (std::abs(p.alphaDeg - q.alpha) < 1e-9
         && std::abs(p.d - q.d) < 1e-9*q.d) match = &p;
    }
    try
    {
        const dda::LandformThreshold lt
        (
            w.settingsFor(q.alpha), w.geometry(q.alpha, q.d)
        );
        dda::LandformSearch search;
        if (match) search = match->search;
        else
        {
            const dda::CriticalShear flat = dda::lingCriticalShear
                (dda::ThresholdLimit::rolling, q.d, s.rhoS, s.g, s.fluid, s.forces);
            search = lt.bisection(w.relativeWidth, flat.uStar, int(w.maxRuns));
        }
        const double uStar = q.factor*search.uStarHi;
        const std::string tag =
            "alpha" + fmt("%g", q.alpha) + "_d" + fmt("%g", q.d);
        const fileName dir = outDir/"snapshots"/tag;
        mkDir(dir);
        snapshotWriter writer{lt, dir, uStar, {}, 0};
        const long interval = std::max(1L, lt.stepsPerRun()/q.instants);
        const dda::LandformRun run = lt.run
        (
            uStar,
            [&](const dda::World& wd, double t, const std::vector<double>& disp)
            {
                writer(wd, t, disp);
            },
            interval, false
        );
        dda::writeVtkSeries(dir/"discs.vtk.series", writer.series);
        writer.departures(run, q.d);
        Info<< "Snapshots: alpha " << q.alpha << " deg, d " << q.d << " m, u*_0 "
            << uStar << " m/s (theta " << lt.theta(uStar) << ", " << q.factor
            << " x u*_hi): " << run.left << " grains left their place in "
            << run.time/lt.grainTime() << " t_g; " << writer.series.size()
            << " snapshots in " << dir << nl;
    }
    catch (const std::exception& e)
    {
        FatalErrorInFunction << "snapshots: " << e.what() << nl << exit(FatalError);
    }
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    ddaFoam::utilityCase utility
    (
        argc, argv,
        "Threshold Shields number of triangular bedforms under a prescribed"
        " bed shear, by bisection on a sediment-flux criterion, for the side"
        " angles and grain sizes of system/landformShieldsDict; writes"
        " postProcessing/landformShields/<time>/landformShields.dat.",
        "landformShieldsDict", landformShieldsDictEntries()
    );

    const sweep w = readSweep(utility);
    printSweep(w);
    const std::vector<Point> points = runSweep(w);

    const Time& runTime = utility.runTime();
    const fileName outDir =
        runTime.globalPath()/"postProcessing"/"landformShields"/runTime.timeName();
    writeTables(outDir, w, points);
    if (w.snapshots.instants > 0)
    {
        writeSnapshots(outDir, w, points);
    }

    Info<< nl << "End" << nl << endl;
    return 0;
}

// ************************************************************************* //
