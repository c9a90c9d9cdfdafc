/*---------------------------------------------------------------------------*\
  ddaFoam: the OpenFOAM adapter of the DDA library (src/dda)
\*---------------------------------------------------------------------------*/

#include "sedimentFlux.H"
#include "ddaDictionaries.H"
#include "DynamicList.H"
#include "OSspecific.H"
#include "vector2D.H"

#include "dda/Error.hpp"
#include "dda/ParticleShape.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * //

namespace
{

using namespace Foam;

//- The shortest %g text that reads back as x: distinct numbers give
//  distinct texts (the gates' column names), typed ones read as typed
std::string shortest(const double x)
{
    char buf[64];
    for (int digits = 1; digits < 17; ++digits)
    {
        std::snprintf(buf, sizeof(buf), "%.*g", digits, x + 0.0);
        if (std::strtod(buf, nullptr) == x) return buf;
    }
    std::snprintf(buf, sizeof(buf), "%.17g", x + 0.0);
    return buf;
}


//- x to 12 digits, for messages
std::string g12(const double x)
{
    char buf[64];
    std::snprintf(buf, sizeof(buf), "%.12g", x + 0.0);
    return buf;
}


//- The bed tangent t = (n_y, -n_x) of the unit bed normal n: bedNormal, or
//  against gravity (as bedCoupling and dda::Exposure)
vector2D bedTangent(const dictionary& ddaProperties)
{
    const dictionary& dict = ddaProperties.subDict("coupling");
    vector2D n = -ddaFoam::readGravity(ddaProperties);
    if (dict.found("bedNormal", keyType::LITERAL))
    {
        n = dict.get<vector2D>("bedNormal", keyType::LITERAL);
    }
    n /= mag(n);
    return vector2D(n.y(), -n.x());
}


//- The lowest and highest bed coordinate of the bed faces' points, over
//  all ranks
void bedRange
(
    const fvMesh& mesh,
    const labelList& bedPatches,
    const scalar tx,
    const scalar ty,
    scalar& sMin,
    scalar& sMax
)
{
    sMin = GREAT;
    sMax = -GREAT;
    const pointField& points = mesh.points();
    for (const label patchi : bedPatches)
    {
        for (const label pointi : mesh.boundaryMesh()[patchi].meshPoints())
        {
            const scalar s = points[pointi].x()*tx + points[pointi].y()*ty;
            sMin = min(sMin, s);
            sMax = max(sMax, s);
        }
    }
    reduce(sMin, minOp<scalar>());
    reduce(sMax, maxOp<scalar>());
}


//- coupling { fluxGates (...); } checked against the bed [sMin, sMax], or
//  its two ends. FatalIOError on the entry, naming the gate and its value.
std::vector<double> readGates
(
    const dictionary& couplingDict,
    const scalar sMin,
    const scalar sMax,
    const scalar tx,
    const scalar ty
)
{
    if (!couplingDict.found("fluxGates", keyType::LITERAL))
    {
        return {sMin, sMax};
    }
    const scalarList g(couplingDict.get<scalarList>("fluxGates", keyType::LITERAL));
    ITstream& is = ddaFoam::entryStream(couplingDict, "fluxGates");
    if (g.empty())
    {
        FatalIOErrorInFunction(is)
            << "Entry 'fluxGates' needs at least one gate [m], found ()"
            << exit(FatalIOError);
    }
    // ends typed in decimal: a gate within 1e-9 of the bed's length of an
    // end is on the bed
    const scalar tol = 1e-9*(sMax - sMin);
    forAll(g, k)
    {
        if (!std::isfinite(g[k]))
        {
            FatalIOErrorInFunction(is)
                << "Entry 'fluxGates': gate " << k << " is not a finite number,"
                << " found " << g12(g[k]).c_str() << exit(FatalIOError);
        }
        if (k > 0 && !(g[k] > g[k - 1]))
        {
            FatalIOErrorInFunction(is)
                << "Entry 'fluxGates' must increase strictly: gate " << k
                << " (" << shortest(g[k]).c_str() << " m) follows "
                << shortest(g[k - 1]).c_str() << " m" << exit(FatalIOError);
        }
        if (g[k] < sMin - tol || g[k] > sMax + tol)
        {
            FatalIOErrorInFunction(is)
                << "Entry 'fluxGates': gate " << k << " ("
                << shortest(g[k]).c_str() << " m) is outside the bed, which"
                << " spans " << shortest(sMin).c_str() << " to "
                << shortest(sMax).c_str() << " m along the bed tangent ("
                << shortest(tx).c_str() << ' ' << shortest(ty).c_str() << ")"
                << exit(FatalIOError);
        }
    }
    return std::vector<double>(g.begin(), g.end());
}


//- The domain: the bed's ends, and the floor below which nothing holds a
//  grain (the lowest of the mesh points, the discs' bottoms and the walls'
//  ends, along the bed normal)
dda::FluxDomain domainOf
(
    const fvMesh& mesh,
    const labelList& bedPatches,
    const dda::Exposure& frame,
    const dda::World& world,
    const scalar period
)
{
    dda::FluxDomain d;
    bedRange(mesh, bedPatches, frame.tx(), frame.ty(), d.sMin, d.sMax);
    scalar floor = GREAT;
    for (const point& p : mesh.points()) floor = min(floor, frame.h(p.x(), p.y()));
    reduce(floor, minOp<scalar>());
    for (const dda::Disc& disc : world.discs)
    {
        floor = min(floor, frame.h(disc.x, disc.y) - disc.radius());
    }
    for (const dda::Wall& w : world.walls)
    {
        floor = min(floor, min(frame.h(w.x0, w.y0), frame.h(w.x1, w.y1)));
    }
    d.hFloor = floor;
    d.period = period;
    return d;
}


} // End anonymous namespace


// * * * * * * * * * * * * * * Static Functions  * * * * * * * * * * * * * //

void Foam::ddaFoam::sedimentFlux::checkEntries
(
    const fvMesh& mesh,
    const labelList& bedPatches,
    const dictionary& ddaProperties
)
{
    const vector2D t = bedTangent(ddaProperties);
    scalar sMin, sMax;
    bedRange(mesh, bedPatches, t.x(), t.y(), sMin, sMax);
    readGates(ddaProperties.subDict("coupling"), sMin, sMax, t.x(), t.y());
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * //

Foam::ddaFoam::sedimentFlux::sedimentFlux
(
    const fvMesh& mesh,
    const labelList& bedPatches,
    const dictionary& couplingDict,
    const dda::Exposure& frame,
    const dda::World& world,
    const scalar period
)
:
    mesh_(mesh),
    tx_(frame.tx()),
    ty_(frame.ty()),
    nx_(frame.nx()),
    ny_(frame.ny()),
    domain_(domainOf(mesh, bedPatches, frame, world, period)),
    gates_(std::vector<double>()),
    area_(),
    net_(),
    leftDomain_(0),
    returned_(0)
{
    try
    {
        gates_ = dda::FluxGates
        (
            readGates(couplingDict, domain_.sMin, domain_.sMax, tx_, ty_),
            period
        );
    }
    catch (const dda::Error& e)
    {
        FatalIOErrorInFunction(couplingDict)
            << "Entry 'fluxGates': " << e.what() << exit(FatalIOError);
    }
    area_.assign(gates_.size(), 0.0);
    net_.assign(gates_.size(), 0);

    label nOut = 0;
    for (const dda::Disc& d : world.discs)
    {
        const double s = d.x*tx_ + d.y*ty_;
        const double h = d.x*nx_ + d.y*ny_;
        s_.push_back(s);
        const dda::FluxDomain::Exit e = domain_.exit(s, h);
        out_.push_back(!d.fixed && e != dda::FluxDomain::Exit::none);
        if (out_.back())
        {
            ++nOut;
            WarningInFunction
                << "Disc " << label(s_.size() - 1) << " at ("
                << g12(d.x).c_str() << ' ' << g12(d.y).c_str() << ") is " << dda::toString(e) << " at the start:"
                << " out of the domain, counted for no gate" << endl;
        }
    }

    Info<< "ddaPisoFoam: sediment flux through " << label(gates_.size())
        << " gates at s =";
    for (const word& g : gateNames()) Info<< ' ' << g.c_str();
    Info<< " m; the domain: bed from " << shortest(domain_.sMin).c_str()
        << " to " << shortest(domain_.sMax).c_str() << " m along ("
        << shortest(tx_).c_str() << ' ' << shortest(ty_).c_str() << ")"
        << (period > 0 ? " (periodic)" : "") << ", floor at h = "
        << shortest(domain_.hFloor).c_str() << " m" << nl << endl;

    if (Pstream::master()) openFile(nOut);
}


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::wordList Foam::ddaFoam::sedimentFlux::gateNames() const
{
    wordList names(gates_.size());
    forAll(names, k) names[k] = word(shortest(gates_.gate(k)), false);
    return names;
}


void Foam::ddaFoam::sedimentFlux::openFile(const label nOutAtStart)
{
    const fileName dir =
        mesh_.time().globalPath()/"postProcessing"/"ddaCoupling"
       /mesh_.time().timeName();
    mkDir(dir);
    file_.reset(new OFstream(dir/"sedimentFlux.dat"));
    OFstream& os = file_();

    const wordList names = gateNames();
    os  << "# time deltaT";
    for (const word& g : names) os << " q_" << g.c_str();
    for (const word& g : names) os << " N_" << g.c_str();
    os  << " leftDomain returned\n"
        << "# q_<s>: grain volume per unit width (disc area pi d^2/4) that"
        << " crossed the gate at s [m] along the bed tangent ("
        << shortest(tx_).c_str() << ' ' << shortest(ty_).c_str()
        << ") during the step, downstream minus upstream, per second"
        << " [m^2/s]; N_<s>: net number of grains across it since "
        << mesh_.time().timeName() << " s; leftDomain: grains that left the"
        << " domain (bed from s = " << shortest(domain_.sMin).c_str()
        << " to " << shortest(domain_.sMax).c_str() << " m"
        << (domain_.period > 0 ? ", periodic" : "") << ", floor at h = "
        << shortest(domain_.hFloor).c_str() << " m along the bed normal ("
        << shortest(nx_).c_str() << ' ' << shortest(ny_).c_str()
        << ")); returned: those that came back; "
        << nOutAtStart << " free discs out of the domain at the start,"
        << " counted in neither\n";
    os.flush();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * //

void Foam::ddaFoam::sedimentFlux::count
(
    label i,
    double s0,
    bool out0,
    double x,
    double y,
    double dia,
    scalar time
)
{
    const double s = x*tx_ + y*ty_;
    const double h = x*nx_ + y*ny_;
    const dda::FluxDomain::Exit e = domain_.exit(s, h);
    const bool out = e != dda::FluxDomain::Exit::none;

    // a step counts when the disc is in the domain at its start or end
    if (!out0 || !out)
    {
        gates_.add
        (
            s0, s, dda::grainVolume(dda::ParticleShape::cylinder, dia),
            area_, net_
        );
    }
    if (out && !out0)
    {
        ++leftDomain_;
        WarningInFunction
            << "Disc " << i << " left the domain at t = "
            << g12(time).c_str() << " s: its centre (" << g12(x).c_str()
            << ' ' << g12(y).c_str() << ") is "
            << dda::toString(e) << " (bed s = "
            << shortest(domain_.sMin).c_str() << " to "
            << shortest(domain_.sMax).c_str() << " m, here "
            << g12(s).c_str() << "; floor h = "
            << shortest(domain_.hFloor).c_str() << " m, here "
            << g12(h).c_str() << "). Counted in"
            << " sedimentFlux.dat's leftDomain" << endl;
    }
    else if (!out && out0)
    {
        ++returned_;
        WarningInFunction
            << "Disc " << i << " came back into the domain at t = "
            << g12(time).c_str() << " s, at (" << g12(x).c_str() << ' '
            << g12(y).c_str() << "); counted in"
            << " sedimentFlux.dat's returned" << endl;
    }
    out_[i] = out;
    s_[i] = s;
}


bool Foam::ddaFoam::sedimentFlux::counts
(
    double s0,
    bool out0,
    double s,
    bool out
) const
{
    if (out != out0) return true;
    if (out) return false;
    for (std::size_t k = 0; k < gates_.size(); ++k)
    {
        if (gates_.crossings(k, s0, s) != 0) return true;
    }
    return false;
}


void Foam::ddaFoam::sedimentFlux::writeRow
(
    const scalar time,
    const scalar deltaT
)
{
    if (!file_.valid()) return;
    char buf[64];
    OFstream& os = file_();
    std::snprintf(buf, sizeof(buf), "%.15g %.15g", time, deltaT);
    os  << buf;
    for (const double a : area_)
    {
        std::snprintf(buf, sizeof(buf), " %.17g", a/deltaT);
        os  << buf;
    }
    for (const long n : net_) os << ' ' << label(n);
    os  << ' ' << leftDomain_ << ' ' << returned_ << '\n';
    os.flush();
}


void Foam::ddaFoam::sedimentFlux::update
(
    const dda::World& world,
    const scalar time,
    const scalar deltaT
)
{
    std::fill(area_.begin(), area_.end(), 0.0);
    const std::vector<dda::Disc>& discs = world.discs;
    for (std::size_t i = 0; i < discs.size(); ++i)
    {
        const dda::Disc& d = discs[i];
        if (d.fixed) continue;
        count(label(i), s_[i], out_[i], d.x, d.y, d.d, time);
    }
    writeRow(time, deltaT);
}


void Foam::ddaFoam::sedimentFlux::update
(
    const dda::World& mine,
    const std::vector<int>& ids,
    const std::function<int(std::size_t)>& owner,
    const scalar time,
    const scalar deltaT
)
{
    const int me = Pstream::myProcNo();
    const int nProcs = Pstream::nProcs();
    if (counter_.empty()) counter_.assign(s_.size(), -1);

    // the hand-over: the previous position of each disc counted here at
    // the last call and owned elsewhere now, to every rank (few: the discs
    // that crossed a strip edge since); a disc's first counter is every
    // rank, which set s_, out_ for every disc at the start
    List<scalarList> moved(nProcs);
    {
        DynamicList<scalar> buf;
        for (std::size_t i = 0; i < counter_.size(); ++i)
        {
            if (counter_[i] == me && owner(i) != me)
            {
                buf.append(double(i));
                buf.append(s_[i]);
                buf.append(out_[i] ? 1 : 0);
            }
        }
        moved[me].transfer(buf);
    }
    Pstream::gatherList(moved);
    Pstream::scatterList(moved);
    for (const scalarList& in : moved)
    {
        for (label j = 0; j + 3 <= in.size(); j += 3)
        {
            const std::size_t i = std::size_t(in[j]);
            if (owner(i) != me) continue;
            s_[i] = in[j + 1];
            out_[i] = in[j + 2] != 0;
        }
    }

    // this rank's owned discs: their new positions into s_, out_; the
    // ones whose step counts for something sent to every rank
    DynamicList<scalar> buf;
    for (std::size_t a = 0; a < mine.discs.size(); ++a)
    {
        const dda::Disc& d = mine.discs[a];
        if (d.halo || d.fixed) continue;
        const std::size_t i = std::size_t(ids[a]);
        const double s = d.x*tx_ + d.y*ty_;
        const double h = d.x*nx_ + d.y*ny_;
        const bool out = domain_.exit(s, h) != dda::FluxDomain::Exit::none;
        if (counts(s_[i], out_[i], s, out))
        {
            for (const double c : {double(i), s_[i], out_[i] ? 1.0 : 0.0, d.x, d.y, d.d})
            {
                buf.append(c);
            }
        }
        s_[i] = s;
        out_[i] = out;
    }
    for (std::size_t i = 0; i < counter_.size(); ++i)
    {
        counter_[i] = owner(i);
    }
    List<scalarList> all(nProcs);
    all[me].transfer(buf);
    Pstream::gatherList(all);
    Pstream::scatterList(all);

    // in disc order, as the whole scene's update sums them
    std::vector<std::pair<label, const scalar*>> steps;
    for (const scalarList& in : all)
    {
        for (label j = 0; j + 6 <= in.size(); j += 6)
        {
            steps.push_back({label(in[j]), &in[j]});
        }
    }
    std::sort(steps.begin(), steps.end());

    std::fill(area_.begin(), area_.end(), 0.0);
    for (const auto& st : steps)
    {
        const scalar* c = st.second;
        count(st.first, c[1], c[2] != 0, c[3], c[4], c[5], time);
    }
    writeRow(time, deltaT);
}


// ************************************************************************* //
