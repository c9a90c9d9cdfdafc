/*---------------------------------------------------------------------------*\
  ddaFoam: the OpenFOAM adapter of the DDA library (src/dda)
\*---------------------------------------------------------------------------*/

#include "bedCoupling.H"
#include "ddaFormat.H"
#include "meshPeriod.H"
#include "ddaDictionaries.H"
#include "polygonDictionaries.H"
#include "Switch.H"
#include "OSspecific.H"
#include "vector2D.H"
#include "IFstream.H"
#include "interpolationCellPoint.H"
#include "HashSet.H"
#include "DynamicList.H"
#include "memInfo.H"

#include "dda/BedBodies.hpp"
#include "dda/ContactPass.hpp"
#include "dda/polygons/PolygonIo.hpp"
#include "dda/DiscIo.hpp"
#include "dda/Error.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <limits>
#include <sstream>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * //

namespace
{

//- This process's CPU seconds
double cpuNow()
{
    return double(std::clock())/CLOCKS_PER_SEC;
}

using namespace Foam;

//- The coupling sub-dictionary, or nullptr
const dictionary* couplingDict(const dictionary& ddaProperties)
{
    return ddaProperties.findDict("coupling", keyType::LITERAL);
}


//- constant/ddaProperties of the mesh's case, read and not registered (the
//- selector and the checks read it on their own)
IOobject unregisteredPropertiesIO(const fvMesh& mesh)
{
    return IOobject
    (
        "ddaProperties",
        mesh.time().constant(),
        mesh,
        IOobject::MUST_READ,
        IOobject::NO_WRITE,
        false
    );
}


//- <time>/name in the case's folder (of every rank: the global path), with its header line
autoPtr<OFstream> timeCsv(const Time& runTime, const word& name, const char* header)
{
    const fileName file = runTime.globalPath()/runTime.timeName()/name;
    mkDir(file.path());
    autoPtr<OFstream> os(new OFstream(file));
    os() << header;
    return os;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Selector  * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::ddaFoam::bedCoupling>
Foam::ddaFoam::bedCoupling::New(const fvMesh& mesh, const scalar nuFlow)
{
    IOobject io(unregisteredPropertiesIO(mesh));
    if (!io.typeHeaderOk<IOdictionary>(true))
    {
        Info<< "ddaPisoFoam: no constant/ddaProperties: flow only (pisoFoam)"
            << nl << endl;
        return nullptr;
    }
    const IOdictionary props(io);
    ddaPropertiesEntries().check(props);
    const dictionary* dict = couplingDict(props);
    if (!dict)
    {
        Info<< "ddaPisoFoam: constant/ddaProperties has no coupling"
            << " dictionary: flow only (pisoFoam)" << nl << endl;
        return nullptr;
    }
    if (!dict->get<Switch>("couple"))
    {
        Info<< "ddaPisoFoam: coupling { couple off; }: flow only (pisoFoam)"
            << nl << endl;
        return nullptr;
    }
    return autoPtr<bedCoupling>(new bedCoupling(mesh, nuFlow));
}


Foam::label Foam::ddaFoam::bedCoupling::readSubsteps(const dictionary& dict)
{
    ITstream& is = dict.lookupEntry("substeps", keyType::LITERAL).stream();
    const token tok(is);
    if (tok.isWord() && tok.wordToken() == "auto") return 0;
    if (tok.isLabel() && tok.labelToken() >= 1) return tok.labelToken();
    FatalIOErrorInFunction(is)
        << "Entry 'substeps' must be 'auto' or an integer >= 1, found "
        << tok << exit(FatalIOError);
    return 0;
}


Foam::scalar Foam::ddaFoam::bedCoupling::validate
(
    const fvMesh& mesh,
    const scalar nuFlow,
    const bool meshIsPeriodic
)
{
    const IOdictionary props(unregisteredPropertiesIO(mesh));
    const dictionary& dict = props.subDict("coupling");

    // the bed motion follows the envelope of discs (bedMotion.H)
    if
    (
        props.found("polygons", keyType::LITERAL)
     && dict.getOrDefault<Switch>("moveBed", false)
    )
    {
        FatalIOErrorInFunction(entryStream(dict, "moveBed"))
            << "Entry 'moveBed' is 'yes' in a scene with 'polygons': the bed"
            << " patch follows the discs only. Use 'moveBed no' with polygons"
            << exit(FatalIOError);
    }

    discDecomposition::read(props, dict);
    const labelList bed =
        bedShear::findPatches(mesh, dict.get<wordRes>("bedPatches"), dict);
    if (dict.getOrDefault<Switch>("moveBed", false))
    {
        bedMotion::checkMesh(mesh, bed, dict);
        bedMotion::checkEntries(dict);
    }

    if (!props.found("fluid", keyType::LITERAL))
    {
        FatalIOErrorInFunction(props)
            << "The coupling needs the fluid: fluid { rho ..; nu ..; }"
            << exit(FatalIOError);
    }
    const dda::Fluid fluid = readFluid(props);
    if (mag(nuFlow - fluid.nu) > 1e-9*fluid.nu)
    {
        FatalIOErrorInFunction(props)
            << "fluid { nu " << fluid.nu << "; } differs from the flow's"
            << " kinematic viscosity " << nuFlow
            << " (constant/transportProperties)" << exit(FatalIOError);
    }
    readFluidForces(props);

    if (dict.found("bedNormal", keyType::LITERAL))
    {
        const vector2D n = dict.get<vector2D>("bedNormal", keyType::LITERAL);
        if (!(mag(n) > 0) || !std::isfinite(mag(n)))
        {
            FatalIOErrorInFunction(dict)
                << "Entry 'bedNormal' must be a non-zero vector (nx ny),"
                << " found " << n << exit(FatalIOError);
        }
    }
    // a periodic scene (the mesh's, or an entry) is periodic along x: the bed
    // coordinate s = p.t must be too, t = (ny, -nx) along +-x
    if (meshIsPeriodic || props.found("periodic", keyType::LITERAL))
    {
        const vector2D n = dict.found("bedNormal", keyType::LITERAL)
          ? dict.get<vector2D>("bedNormal", keyType::LITERAL)
          : vector2D(-readGravity(props));
        if (mag(n.x()) > 1e-12*mag(n))
        {
            FatalIOErrorInFunction(dict)
                << "The disc scene is periodic along x, but the bed normal ("
                << n.x() << ' ' << n.y() << ") (bedNormal, or against gravity)"
                << " is not normal to x: a periodic channel needs bedNormal"
                << " (0 1) or (0 -1)" << exit(FatalIOError);
        }
    }
    checkBedPatches(mesh, bed, props);

    getPositiveOrDefault
    (
        dict, "stepsPerContact", 20,
        "energyConsistent sub-steps per contact time [-]"
    );
    if (dict.getOrDefault<label>("maxSubsteps", 1000000) < 1)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'maxSubsteps' must be >= 1, found "
            << dict.get<label>("maxSubsteps") << exit(FatalIOError);
    }

    readFlightSettings(dict);
    sedimentFlux::checkEntries(mesh, bed, props);

    const label n = readSubsteps(dict);
    return n > 0 ? mesh.time().deltaTValue()/n : 0;
}


dda::FlightSettings Foam::ddaFoam::bedCoupling::readFlightSettings
(
    const dictionary& couplingDict
)
{
    dda::FlightSettings s;
    const dictionary* dict = couplingDict.findDict("flight", keyType::LITERAL);
    if (!dict)
    {
        if (couplingDict.found("flight", keyType::LITERAL))
        {
            FatalIOErrorInFunction(couplingDict)
                << "Entry 'flight' must be a dictionary"
                << " { liftOffHeight ..; liftOffTime ..; }, found "
                << couplingDict.lookupEntry("flight", keyType::LITERAL)
                << exit(FatalIOError);
        }
        return s;
    }
    s.liftOffHeight =
        dict->getOrDefault<scalar>("liftOffHeight", s.liftOffHeight);
    if (!(s.liftOffHeight > 0) || !std::isfinite(s.liftOffHeight))
    {
        FatalIOErrorInFunction(*dict)
            << "Entry 'liftOffHeight' (clearance above the bed that puts a"
            << " grain in flight, as a fraction of its diameter) must be"
            << " > 0, found " << s.liftOffHeight << exit(FatalIOError);
    }
    s.liftOffTime = dict->getOrDefault<scalar>("liftOffTime", s.liftOffTime);
    if (!(s.liftOffTime >= 0) || !std::isfinite(s.liftOffTime))
    {
        FatalIOErrorInFunction(*dict)
            << "Entry 'liftOffTime' (time above liftOffHeight before a grain"
            << " is in flight [s]) must be >= 0, found " << s.liftOffTime
            << exit(FatalIOError);
    }
    return s;
}


std::pair<std::optional<dda::Period>, Foam::string>
Foam::ddaFoam::bedCoupling::periodOfMesh(const fvMesh& mesh)
{
    wordList patches;
    const std::optional<dda::Period> period = meshPeriod(mesh, patches);
    string names;
    for (const word& name : patches) names += (names.empty() ? "" : " ") + name;
    const string source("the mesh (its streamwise ends are the cyclic patches " + names + ")");
    if (period)
    {
        Info<< "ddaPisoFoam: cyclic channel: the streamwise ends x = "
            << period->origin << " and x = " << period->origin + period->length
            << " are the cyclic patches " << names.c_str()
            << ": the disc scene is periodic along x with length "
            << period->length << " from origin " << period->origin << endl;
    }
    return {period, source};
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * //

Foam::ddaFoam::bedCoupling::bedCoupling
(
    const fvMesh& mesh,
    const scalar nuFlow
)
:
    mesh_(mesh),
    meshPeriod_(periodOfMesh(mesh)),
    scene_
    (
        mesh.time(),
        validate(mesh, nuFlow, meshPeriod_.first.has_value()),
        meshPeriod_.first,
        meshPeriod_.second
    ),
    shear_
    (
        mesh,
        scene_.dict().subDict("coupling").get<wordRes>("bedPatches"),
        scene_.dict().subDict("coupling")
    ),
    exposure_(0, 1),
    forces_(),
    membership_(0, 1, dda::FlightSettings()),
    zMid_(0.5*(mesh.bounds().min().z() + mesh.bounds().max().z())),
    rule_(substepRule::automatic),
    fixedSubsteps_(1),
    stepsPerContact_(20),
    maxSubsteps_(1000000),
    anyFree_(false),
    exposureCurrent_(false),
    lastSubsteps_(0),
    lastExit_(clock::now()),
    tFlow_(0), tShear_(0), tMap_(0), tDda_(0), tMesh_(0),
    sumFlow_(0), sumShear_(0), sumMap_(0), sumDda_(0), sumMesh_(0),
    nSteps_(0)
{
    readSettings(scene_.dict());
    collectFaces();

    const dictionary& cdict = scene_.dict().subDict("coupling");
    if (cdict.getOrDefault<Switch>("moveBed", false))
    {
        // the reference: the discs the initial mesh was made for
        const dictionary& discsDict = scene_.dict().subDict("discs");
        fileName file = discsDict.get<fileName>("file");
        file.expand();
        if (!file.isAbsolute()) file = mesh_.time().globalPath()/file;
        std::vector<dda::Disc> reference;
        try
        {
            reference = dda::readDiscsCsv(file, dda::DiscDefaults());
        }
        catch (const dda::Error& e)
        {
            FatalErrorInFunction
                << "moveBed: reading the reference discs: " << e.what()
                << exit(FatalError);
        }
        // the grains of the bed among them, by the rule at the start of a
        // run: a grain released in flight is not part of the bed the mesh
        // was made for
        std::vector<char> referenceInBed;
        try
        {
            dda::World world
            (
                scene_.world().settings, reference, scene_.world().walls
            );
            dda::evaluateContacts(world);
            dda::BedMembership m
            (
                exposure_.nx(), exposure_.ny(), membership_.settings()
            );
            m.initialise(world);
            referenceInBed = m.inBed();
        }
        catch (const dda::Error& e)
        {
            FatalErrorInFunction
                << "moveBed: the reference discs: " << e.what()
                << exit(FatalError);
        }
        motion_.reset
        (
            new bedMotion
            (
                mesh_, shear_.patchIDs(), exposure_, reference, referenceInBed,
                cdict
            )
        );
    }

    const dda::World& world = scene_.world();
    for (std::size_t b = 0; b < dda::bodyCount(world); ++b)
    {
        anyFree_ = anyFree_ || !dda::bodyFixed(world, b);
        x0_.push_back(dda::bodyX(world, b));
        y0_.push_back(dda::bodyY(world, b));
    }
    startFlightState();
    if
    (
        discDecomposition::read(scene_.dict(), cdict)
     == discDecomposition::mode::shared
     && Pstream::parRun() && anyFree_
    )
    {
        decomposition_.reset(new discDecomposition(scene_, cdict));
        // each rank's guard watches the rank's part, which keeps the last
        // good state
        decomposition_->keepLastGood(scene_.shareGuard(*decomposition_));
        // split before the first fluid step: no step on the whole scene.
        // The envelope and the flight rule go per strip when the bed
        // tangent is +-x (a strip of x an interval of s); else they read
        // the whole scene, which every merge then gathers
        const bool alongX =
            exposure_.nx() == 0 && std::abs(exposure_.ny()) == 1
         && membership_.nx() == 0 && std::abs(membership_.ny()) == 1;
        decomposition_->start(scene_.world(), !alongX);
    }

    // a periodic scene (the bed tangent is then +-x): the discs wrap, the
    // gates repeat every period
    const std::optional<dda::Period>& period = scene_.world().settings.period;
    flux_.reset
    (
        new sedimentFlux
        (
            mesh_, shear_.patchIDs(), cdict, exposure_, scene_.world(),
            period ? period->length : 0
        )
    );

    Info<< "ddaPisoFoam: coupling on: " << scene_.world().discs.size()
        << " discs";
    if (!world.polygons.empty())
    {
        Info<< " and " << world.polygons.size() << " polygons";
    }
    Info<< " (" << (anyFree_ ? "some free" : "all fixed: no DDA steps")
        << "), bed patches";
    for (const label patchi : shear_.patchIDs())
    {
        Info<< ' ' << mesh_.boundary()[patchi].name();
    }
    Info<< " (" << returnReduce(shear_.nFaces(), sumOp<label>()) << " faces)"
        << ", bed normal (" << exposure_.nx() << ' ' << exposure_.ny() << ")"
        << nl << "    flight: liftOffHeight "
        << membership_.settings().liftOffHeight << " d, liftOffTime "
        << membership_.settings().liftOffTime << " s; "
        << membership_.nInFlight() << " discs in flight at the start"
        << nl << endl;

    if (Pstream::master())
    {
        const fileName dir =
            mesh_.time().globalPath()/"postProcessing"/"ddaCoupling"
           /mesh_.time().timeName();
        mkDir(dir);
        log_.reset(new OFstream(dir/"coupling.dat"));
        log_().precision(15);
        log_()
            << "# time substeps exposedGrains loadedGrains meanBedShear"
            << " maxBedShear maxUStar maxDisplacement flow_s shear_s"
            << " mapping_s dda_s mesh_s inFlight\n"
            << "# shear [m^2/s^2] (kinematic), u* [m/s], displacement of a"
            << " free disc since the start of the run [m]; wall-clock"
            << " seconds of this step's parts (mesh_s: moveBed's"
            << " displacement, check and mesh motion; flow_s without it);"
            << " inFlight: grains in flight at the end of the step\n";
    }
    lastExit_ = clock::now();
}


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::ddaFoam::bedCoupling::readSettings(const dictionary& props)
{
    const dictionary& dict = props.subDict("coupling");

    // --- the fluid and its forces
    if (!props.found("fluid", keyType::LITERAL))
    {
        FatalIOErrorInFunction(props)
            << "The coupling needs the fluid: fluid { rho ..; nu ..; }"
            << exit(FatalIOError);
    }
    const dda::Fluid fluid = readFluid(props);
    try
    {
        forces_.reset
        (
            new dda::GrainFluidForces
            (
                fluid, readFluidForces(props), scene_.world().settings.shape
            )
        );
    }
    catch (const dda::Error& e)
    {
        FatalIOErrorInFunction(props) << e.what() << exit(FatalIOError);
    }

    // --- bed normal: default against gravity
    // (+ 0.0: no "-0" in the messages)
    vector2D n(-scene_.world().settings.gx + 0.0, -scene_.world().settings.gy + 0.0);
    if (dict.found("bedNormal", keyType::LITERAL))
    {
        n = dict.get<vector2D>("bedNormal", keyType::LITERAL);
    }
    try
    {
        exposure_ = dda::Exposure(n.x(), n.y());
    }
    catch (const dda::Error& e)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'bedNormal': " << e.what() << exit(FatalIOError);
    }
    membership_ = dda::BedMembership(n.x(), n.y(), readFlightSettings(dict));
    flightDrag_.reset
    (
        new dda::FlightDrag
        (
            fluid, readFluidForces(props), scene_.world().settings.shape
        )
    );

    setBedPeriod();

    // --- sub-steps
    fixedSubsteps_ = readSubsteps(dict);
    rule_ = fixedSubsteps_ > 0 ? substepRule::fixed : substepRule::automatic;
    fixedSubsteps_ = max(fixedSubsteps_, label(1));
    stepsPerContact_ = getPositiveOrDefault
    (
        dict, "stepsPerContact", stepsPerContact_,
        "energyConsistent sub-steps per contact time [-]"
    );
    maxSubsteps_ = dict.getOrDefault<label>("maxSubsteps", maxSubsteps_);
    if (maxSubsteps_ < 1)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'maxSubsteps' must be >= 1, found " << maxSubsteps_
            << exit(FatalIOError);
    }
}


void Foam::ddaFoam::bedCoupling::checkBedPatches
(
    const fvMesh& mesh,
    const labelList& bed,
    const dictionary& props
)
{
    const dictionary& dict = props.subDict("coupling");

    // The bed normal as readSettings takes it: bedNormal, else -gravity
    vector2D n2 = -readGravity(props);
    if (dict.found("bedNormal", keyType::LITERAL))
    {
        n2 = dict.get<vector2D>("bedNormal", keyType::LITERAL);
    }
    if (!(mag(n2) > 0)) return;         // validate's own message
    n2 /= mag(n2);
    const vector n(n2.x(), n2.y(), 0);
    const vector t(n2.y(), -n2.x(), 0);

    // The discs the run starts from (bodyScene reports a missing or bad
    // file itself, right after)
    std::vector<dda::Disc> discs;
    {
        fileName file = mesh.time().globalPath()/mesh.time().timeName()/"discs.csv";
        if (!isFile(file))
        {
            file = props.subDict("discs").getOrDefault<fileName>("file", "");
            file.expand();
            if (!file.isAbsolute()) file = mesh.time().globalPath()/file;
        }
        try
        {
            if (isFile(file)) discs = dda::readDiscsCsv(file, dda::DiscDefaults());
        }
        catch (const dda::Error&)
        {}
    }
    // and the polygons (bodyScene reports bad ones itself): their extent
    // along the bed and their bottom along the normal
    std::vector<dda::PolygonBody> polygons;
    if (props.found("polygons", keyType::LITERAL))
    {
        const fileName file =
            mesh.time().globalPath()/mesh.time().timeName()/"polygons.csv";
        try
        {
            polygons = isFile(file)
              ? dda::readPolygonsCsv(file)
              : readPolygons(props, mesh.time().globalPath());
        }
        catch (const dda::Error&)
        {}
    }
    std::vector<scalar> pLo, pHi, pBottom;
    for (const dda::PolygonBody& p : polygons)
    {
        std::vector<dda::Point2> v;
        p.worldVertices(v);
        scalar lo = GREAT, hi = -GREAT, bottom = GREAT;
        for (const dda::Point2& q : v)
        {
            lo = min(lo, q.x*t.x() + q.y*t.y());
            hi = max(hi, q.x*t.x() + q.y*t.y());
            bottom = min(bottom, q.x*n.x() + q.y*n.y());
        }
        pLo.push_back(lo);
        pHi.push_back(hi);
        pBottom.push_back(bottom);
    }

    const pointField& points = mesh.points();
    for (const label patchi : bed)
    {
        const polyPatch& pp = mesh.boundaryMesh()[patchi];

        // Boundary face normals point out of the fluid: on a bed, into the
        // grains, i.e. against bedNormal; on a lid along it
        const scalar area = gSum(pp.magFaceAreas());
        if (!(area > 0))
        {
            FatalIOErrorInFunction(entryStream(dict, "bedPatches"))
                << "Entry 'bedPatches': patch '" << pp.name() << "' has no"
                << " faces" << exit(FatalIOError);
        }
        const vector meanNormal = gSum(pp.faceAreas())/area;
        if (!((meanNormal & n) < 0))
        {
            FatalIOErrorInFunction(entryStream(dict, "bedPatches"))
                << "Entry 'bedPatches': patch '" << pp.name() << "' looks"
                << " away from the grains: the mean outward normal of its"
                << " faces " << meanNormal << " does not point against the"
                << " bed normal " << n << " (a bed's faces point out of the"
                << " fluid, into the bed; a lid's along the bed normal). Is '"
                << pp.name() << "' the lid?" << exit(FatalIOError);
        }
        if (discs.empty() && polygons.empty()) continue;

        // Its extent along the bed and its top along the normal
        scalar sLo = GREAT, sHi = -GREAT, top = -GREAT;
        for (const label pointi : pp.meshPoints())
        {
            sLo = min(sLo, points[pointi] & t);
            sHi = max(sHi, points[pointi] & t);
            top = max(top, points[pointi] & n);
        }
        reduce(sLo, minOp<scalar>());
        reduce(sHi, maxOp<scalar>());
        reduce(top, maxOp<scalar>());
        bool grainUnder = false;
        for (const dda::Disc& d : discs)
        {
            const scalar s = d.x*t.x() + d.y*t.y();
            const scalar h = d.x*n.x() + d.y*n.y();
            const scalar r = 0.5*d.d;
            grainUnder = grainUnder
             || (s + r > sLo && s - r < sHi && h - r < top);
        }
        for (std::size_t k = 0; k < polygons.size(); ++k)
        {
            grainUnder = grainUnder
             || (pHi[k] > sLo && pLo[k] < sHi && pBottom[k] < top);
        }
        if (!grainUnder)
        {
            const std::string andPolygons = polygons.empty() ? std::string()
              : " and " + std::to_string(polygons.size()) + " polygons";
            FatalIOErrorInFunction(entryStream(dict, "bedPatches"))
                << "Entry 'bedPatches': patch '" << pp.name() << "' has no"
                << " grain under it: it spans " << sLo << " to " << sHi
                << " m along the bed (tangent " << t << "), up to " << top
                << " m along the bed normal " << n << ", and none of the "
                << label(discs.size()) << " discs"
                << andPolygons.c_str() << " reaches into that"
                << exit(FatalIOError);
        }
    }
}


void Foam::ddaFoam::bedCoupling::setBedPeriod()
{
    const std::optional<dda::Period>& period = scene_.world().settings.period;
    if (!period) return;
    // the bed tangent is +-x (validate): [x0, x0 + L) in s = tx x (tx = -1
    // reverses it)
    const scalar tx = exposure_.tx() > 0 ? 1 : -1;
    const scalar s0 = tx > 0 ? period->origin : -(period->origin + period->length);
    exposure_.setPeriod(s0, period->length);
}


void Foam::ddaFoam::bedCoupling::collectFaces()
{
    const pointField& points = mesh_.points();
    const vector t(exposure_.tx(), exposure_.ty(), 0);

    DynamicList<scalar> s0, s1, area;
    for (const label patchi : shear_.patchIDs())
    {
        const polyPatch& pp = mesh_.boundaryMesh()[patchi];
        const scalarField& magSf = mesh_.magSf().boundaryField()[patchi];
        forAll(pp, facei)
        {
            scalar lo = GREAT, hi = -GREAT;
            for (const label pointi : pp[facei])
            {
                const scalar s = points[pointi] & t;
                lo = min(lo, s);
                hi = max(hi, s);
            }
            s0.append(lo);
            s1.append(hi);
            area.append(magSf[facei]);
        }
    }
    faceS0_.transfer(s0);
    faceS1_.transfer(s1);
    faceArea_.transfer(area);
}


Foam::label Foam::ddaFoam::bedCoupling::substeps(scalar deltaT) const
{
    const dda::World& world = scene_.world();
    const scalar stable = scene_.integrator().stableStep(world);
    if (rule_ == substepRule::fixed)
    {
        if (deltaT/fixedSubsteps_ > stable)
        {
            FatalErrorInFunction
                << "coupling { substeps " << fixedSubsteps_ << "; }: the DDA"
                << " step deltaT/substeps = " << deltaT/fixedSubsteps_
                << " is above the " << scene_.integrator().name()
                << " integrator's stable step " << stable
                << "; use 'substeps auto;'" << exit(FatalError);
        }
        return fixedSubsteps_;
    }

    // automatic: a scheme with a stability limit from its own stable step,
    // one without (energyConsistent) from the contact time
    scalar h = GREAT;
    if (std::isfinite(stable))
    {
        h = stable;
    }
    else if (world.smallestFreeMass > 0 || world.smallestFreePolygonMass > 0)
    {
        // the lightest free body, disc or polygon
        scalar mMin = world.smallestFreeMass;
        const scalar mPolygon = world.smallestFreePolygonMass;
        if (mPolygon > 0 && (!(mMin > 0) || mPolygon < mMin)) mMin = mPolygon;
        const scalar mEff = 0.5*mMin;
        const scalar tc =
            constant::mathematical::pi*std::sqrt(mEff/world.settings.contact.kn);
        h = tc/stepsPerContact_;
    }
    if (!(h > 0) || !std::isfinite(h)) return 1;

    const double ratio = deltaT/h;
    if (ratio > double(maxSubsteps_))
    {
        FatalErrorInFunction
            << "The fluid step " << deltaT << " needs "
            << ratio << " DDA sub-steps of at most " << h
            << ", more than coupling { maxSubsteps " << maxSubsteps_
            << "; }. Lower deltaT, soften kn, or raise maxSubsteps."
            << exit(FatalError);
    }
    label n = max(label(1), label(std::ceil(ratio)));
    if (deltaT/n > h) ++n;     // round-off at an exact ratio
    return n;
}


const std::vector<char>& Foam::ddaFoam::bedCoupling::bodiesInBed()
{
    const std::vector<char>& discs = membership_.inBed();
    const std::size_t nPolygons = scene_.world().polygons.size();
    if (nPolygons == 0) return discs;
    // polygons are grains of the bed (the flight rule is the discs')
    bodyInBed_.assign(discs.begin(), discs.end());
    bodyInBed_.resize(discs.size() + nPolygons, 1);
    return bodyInBed_;
}


void Foam::ddaFoam::bedCoupling::map()
{
    const dda::World& world0 = scene_.world();
    const label nBodies = label(dda::bodyCount(world0));

    const double c0 = cpuNow();
    if (!exposureCurrent_ || anyFree_)
    {
        // a shared scene: every rank its strip's envelope, from its discs
        if
        (
            !decomposition_
         || !decomposition_->exposure(exposure_, membership_.inBed())
        )
        {
            exposure_.update(world0.discs, world0.polygons, bodiesInBed());
        }
        exposureCurrent_ = true;
    }
    const double c1 = cpuNow();
    cpu_[cpuExposure] += c1 - c0;
    if (motion_) collectFaces();    // the bed faces have moved

    // --- this rank's faces, then the sum over the ranks of the sums of
    // the bodies that own a part of the envelope (the others' are zero on
    // every rank; every rank has the same envelope): a reduction of the
    // exposed grains, not of the scene
    std::vector<label> owners;
    for (const dda::EnvelopeSegment& seg : exposure_.segments())
    {
        if (seg.disc >= 0) owners.push_back(seg.disc);
    }
    std::sort(owners.begin(), owners.end());
    owners.erase(std::unique(owners.begin(), owners.end()), owners.end());
    List<scalar> sums(4*label(owners.size()), Zero);
    {
        std::vector<double> local(4*nBodies, 0.0);
        label facei = 0;
        for (const label patchi : shear_.patchIDs())
        {
            const vectorField& tau = shear_.field().boundaryField()[patchi];
            forAll(tau, i)
            {
                dda::addBedFace
                (
                    exposure_, faceS0_[facei], faceS1_[facei],
                    faceArea_[facei], tau[i].x(), tau[i].y(), tau[i].z(),
                    local
                );
                ++facei;
            }
        }
        forAll(owners, j)
        {
            for (label c = 0; c < 4; ++c)
            {
                sums[4*j + c] = local[4*std::size_t(owners[j]) + c];
            }
        }
    }
    Pstream::listCombineGather(sums, plusEqOp<scalar>());
    Pstream::listCombineScatter(sums);
    const double c2 = cpuNow();
    cpu_[cpuMapping] += c2 - c1;

    // --- the grains and their flow
    grains_.clear();
    tau_.clear();
    forAll(owners, j)
    {
        const label i = owners[j];
        const scalar w = sums[4*j];
        if (!(w > 0)) continue;
        const vector tau(sums[4*j + 1]/w, sums[4*j + 2]/w, sums[4*j + 3]/w);
        const scalar along = -(tau.x()*exposure_.tx() + tau.y()*exposure_.ty());
        dda::ExposedGrain g;
        g.disc = std::size_t(i);
        g.uStar = std::sqrt(mag(tau));
        const scalar sign = along < 0 ? -1 : 1;
        g.flowX = sign*exposure_.tx();
        g.flowY = sign*exposure_.ty();
        g.normalX = exposure_.nx();
        g.normalY = exposure_.ny();
        grains_.push_back(g);
        tau_.push_back(tau.x());
        tau_.push_back(tau.y());
        tau_.push_back(tau.z());
    }

    // --- loads: zero everywhere, then on the exposed grains
    dda::World& world = scene_.world();
    try
    {
        if (heldPart())
        {
            // every rank the loads of every exposed grain (few, from the
            // envelope every rank holds and the grains' diameters), set on
            // the discs it owns only
            loads_.clear();
            for (const dda::ExposedGrain& g : grains_)
            {
                loads_.push_back
                (
                    forces_->load(dda::bodyDiameter(world, g.disc), g)
                );
            }
            setOwnedFluidLoads();
        }
        else
        {
            dda::clearBodyLoads(world);
            loads_ = forces_->apply(world, grains_);
        }
    }
    catch (const dda::Error& e)
    {
        FatalErrorInFunction
            << "Fluid forces at time " << mesh_.time().timeName() << ": "
            << e.what() << exit(FatalError);
    }
    cpu_[cpuForces] += cpuNow() - c2;
}


void Foam::ddaFoam::bedCoupling::setOwnedFluidLoads()
{
    // the grain of each disc (the entries of the last grains cleared)
    if (grainOf_.size() != scene_.world().discs.size())
    {
        grainOf_.assign(scene_.world().discs.size(), -1);
    }
    for (const std::size_t i : loadedGrains_) grainOf_[i] = -1;
    loadedGrains_.clear();
    for (std::size_t k = 0; k < grains_.size(); ++k)
    {
        grainOf_[grains_[k].disc] = label(k);
        loadedGrains_.push_back(grains_[k].disc);
    }

    std::vector<dda::Disc>& discs = scene_.world().discs;
    const dda::World& held = *heldPart();
    const std::vector<int>& ids = decomposition_->discIds();
    for (std::size_t a = 0; a < held.discs.size(); ++a)
    {
        if (held.discs[a].halo) continue;
        dda::Disc& d = discs[ids[a]];
        const label k = grainOf_[ids[a]];
        d.extFx = k < 0 ? 0 : loads_[k].fx;
        d.extFy = k < 0 ? 0 : loads_[k].fy;
        d.extTorque = 0;
    }
}


void Foam::ddaFoam::bedCoupling::writeGrainForces() const
{
    if (!Pstream::master()) return;
    autoPtr<OFstream> os = timeCsv
    (
        mesh_.time(), "grainForces.csv", "id,x,y,exposedWidth,tauX,tauY,tauZ,uStar,drag,lift,Fx,Fy\n"
    );
    const dda::World& world = scene_.world();
    char buf[512];
    for (std::size_t k = 0; k < grains_.size(); ++k)
    {
        const std::size_t i = grains_[k].disc;
        const dda::GrainLoad& l = loads_[k];
        std::snprintf
        (
            buf, sizeof(buf),
            "%zu,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n",
            i, dda::bodyX(world, i), dda::bodyY(world, i), exposure_.exposedWidth()[i],
            tau_[3*k], tau_[3*k + 1], tau_[3*k + 2], grains_[k].uStar,
            l.drag, l.lift, l.fx, l.fy
        );
        os() << buf;
    }
}


void Foam::ddaFoam::bedCoupling::startFlightState()
{
    const dda::World& world = scene_.world();
    const std::size_t n = world.discs.size();
    membership_.initialise(world);
    flightU_.assign(3*n, 0.0);
    flightFound_.assign(n, 0);
    flightLoads_.assign(n, dda::FlightLoad());
    reportedOutside_.assign(n, 0);
    seedCell_.assign(n, -1);

    const fileName file =
        mesh_.time().globalPath()/mesh_.time().timeName()/"flightState.csv";
    if (!isFile(file)) return;

    // a restart: the state as it was written, not the rule applied again
    // (a disc part-way through its liftOffTime keeps its time above)
    IFstream is(file);
    std::string line;
    is.getLine(line);
    if (line != "id,inFlight,timeAbove")
    {
        FatalIOErrorInFunction(is)
            << "The header of " << file << " must be id,inFlight,timeAbove,"
            << " found '" << line.c_str() << "'" << exit(FatalIOError);
    }
    std::size_t rows = 0;
    for (label lineNo = 2; is.good(); ++lineNo)
    {
        is.getLine(line);
        if (line.empty()) continue;
        std::istringstream row(line);
        long id = -1;
        int inFlight = -1;
        double timeAbove = -1;
        char c1 = 0, c2 = 0;
        row >> id >> c1 >> inFlight >> c2 >> timeAbove;
        if
        (
            !row || c1 != ',' || c2 != ',' || id < 0 || std::size_t(id) >= n
         || (inFlight != 0 && inFlight != 1) || !(timeAbove >= 0)
         || (inFlight == 1 && world.discs[id].fixed)
        )
        {
            FatalIOErrorInFunction(is)
                << file << " line " << lineNo << ": expected id (0 to "
                << label(n) - 1 << ", a free disc if in flight),inFlight (0 or"
                << " 1),timeAbove (>= 0 s), found '" << line.c_str() << "'"
                << exit(FatalIOError);
        }
        membership_.setState(std::size_t(id), inFlight == 1, timeAbove);
        ++rows;
    }
    if (rows != n)
    {
        FatalIOErrorInFunction(is)
            << file << " has " << label(rows) << " rows for " << label(n)
            << " discs" << exit(FatalIOError);
    }
}


void Foam::ddaFoam::bedCoupling::writeFlightState() const
{
    if (!Pstream::master()) return;
    autoPtr<OFstream> os =
        timeCsv(mesh_.time(), "flightState.csv", "id,inFlight,timeAbove\n");
    char buf[128];
    for (std::size_t i = 0; i < membership_.inBed().size(); ++i)
    {
        std::snprintf
        (
            buf, sizeof(buf), "%zu,%d,%.17g\n",
            i, membership_.inFlight(i) ? 1 : 0, membership_.timeAbove(i)
        );
        os() << buf;
    }
}


Foam::label Foam::ddaFoam::bedCoupling::findCell
(
    const point& p,
    const boundBox& rankBox,
    label& seed
) const
{
    if (!rankBox.contains(p))
    {
        seed = -1;
        return -1;
    }
    const vectorField& C = mesh_.cellCentres();
    label c = seed;
    if (c < 0 || c >= mesh_.nCells())
    {
        scalar best = GREAT;
        forAll(C, celli)
        {
            const scalar d2 = magSqr(C[celli] - p);
            if (d2 < best) { best = d2; c = celli; }
        }
    }
    // A grain moves a cell or so in a fluid step: from the last cell the
    // walk takes a few steps. The octree (polyMesh::findCell) is rebuilt
    // after every mesh motion (moveBed), tens of ms on the dune's mesh,
    // so it only decides when the walk stalls (a non-convex domain, or a
    // point of this rank's box in another rank's cells).
    // A centre on a face, edge or point shared by several cells is in each
    // of them: the lowest index among them (all share a point with the one
    // found) makes the answer independent of where the search started, so
    // that a restarted run, which starts without seeds, is bit-identical.
    auto lowestHolding = [&](const label found)
    {
        label lowest = found;
        for (const label pointi : mesh_.cellPoints()[found])
        {
            for (const label other : mesh_.pointCells()[pointi])
            {
                if
                (
                    other < lowest
                 && mesh_.pointInCell(p, other, polyMesh::CELL_TETS)
                )
                {
                    lowest = other;
                }
            }
        }
        return lowest;
    };
    for (label steps = 0; steps <= mesh_.nCells(); ++steps)
    {
        if (mesh_.pointInCell(p, c, polyMesh::CELL_TETS))
        {
            seed = lowestHolding(c);
            return seed;
        }
        label next = -1;
        scalar best = magSqr(C[c] - p);
        for (const label facei : mesh_.cells()[c])
        {
            if (!mesh_.isInternalFace(facei)) continue;
            const label own = mesh_.faceOwner()[facei];
            const label nbr = own == c ? mesh_.faceNeighbour()[facei] : own;
            const scalar d2 = magSqr(C[nbr] - p);
            if (d2 < best) { best = d2; next = nbr; }
        }
        if (next < 0) break;
        c = next;
    }
    // The walk stalls where the nearest centre is not the holding cell
    // (stretched cells at the bed; a seed from the nearest centre, for a
    // grain that has just left the bed): the two rings of cells around it
    // hold the point nearly always, and cost far less than the octree.
    {
        labelHashSet ring(mesh_.cellPoints()[c].size()*8);
        DynamicList<label> front(1, c), next;
        ring.insert(c);
        for (label r = 0; r < 2; ++r)
        {
            next.clear();
            for (const label celli : front)
            {
                for (const label pointi : mesh_.cellPoints()[celli])
                {
                    for (const label other : mesh_.pointCells()[pointi])
                    {
                        if (!ring.insert(other)) continue;
                        if (mesh_.pointInCell(p, other, polyMesh::CELL_TETS))
                        {
                            seed = lowestHolding(other);
                            return seed;
                        }
                        next.append(other);
                    }
                }
            }
            front.transfer(next);
        }
    }
    seed = mesh_.findCell(p);
    if (seed >= 0) seed = lowestHolding(seed);
    return seed;
}


void Foam::ddaFoam::bedCoupling::sampleFlow()
{
    const std::vector<dda::Disc>& discs = scene_.world().discs;
    std::fill(flightFound_.begin(), flightFound_.end(), 0);
    if (membership_.nInFlight() == 0) return;

    // a shared scene: the centres from the grains' owners
    const bool shared = heldPart() != nullptr;
    std::vector<label> flying;
    std::vector<point> at;
    for (std::size_t i = 0; i < discs.size(); ++i)
    {
        if (!membership_.inFlight(i)) continue;
        flying.push_back(label(i));
        at.push_back
        (
            shared ? point::zero : point(discs[i].x, discs[i].y, zMid_)
        );
    }
    if (shared) flightPositions(flying, at);

    // every rank: the cells it holds; then (sum of U, found-count) reduced,
    // so that a centre on a face between two ranks gives the same bits
    // everywhere
    const volVectorField& U = mesh_.lookupObject<volVectorField>("U");
    const interpolationCellPoint<vector> interp(U);
    const boundBox rankBox(mesh_.points(), false);
    List<scalar> sums(4*flying.size(), Zero);
    forAll(flying, k)
    {
        const point& p = at[k];
        const label celli = findCell(p, rankBox, seedCell_[flying[k]]);
        if (celli < 0) continue;
        const vector u = interp.interpolate(p, celli);
        sums[4*k] += u.x();
        sums[4*k + 1] += u.y();
        sums[4*k + 2] += u.z();
        sums[4*k + 3] += 1;
    }
    Pstream::listCombineGather(sums, plusEqOp<scalar>());
    Pstream::listCombineScatter(sums);

    forAll(flying, k)
    {
        const label i = flying[k];
        const scalar found = sums[4*k + 3];
        if (found > 0)
        {
            for (label c = 0; c < 3; ++c) flightU_[3*i + c] = sums[4*k + c]/found;
            flightFound_[i] = 1;
        }
        else if (!reportedOutside_[i])
        {
            reportedOutside_[i] = 1;
            WarningInFunction
                << "Disc " << i << " is in flight at (" << at[k].x() << ' '
                << at[k].y() << ") at time " << mesh_.time().timeName()
                << ", outside every fluid cell: no fluid force on it while"
                << " it stays outside (gravity and buoyancy only). Reported"
                << " once." << endl;
        }
    }
}


void Foam::ddaFoam::bedCoupling::flightPositions
(
    const std::vector<label>& flying,
    std::vector<point>& at
) const
{
    // each grain's centre from its owner's World, to every rank (the cell
    // that holds it may be on any rank)
    const dda::World& held = *heldPart();
    const std::vector<int>& ids = decomposition_->discIds();
    List<scalarList> all(Pstream::nProcs());
    DynamicList<scalar> mine;
    std::size_t k = 0;
    for (std::size_t a = 0; a < held.discs.size() && k < flying.size(); ++a)
    {
        // both increasing in the global id
        while (k < flying.size() && flying[k] < ids[a]) ++k;
        if (k == flying.size() || flying[k] != ids[a] || held.discs[a].halo)
        {
            continue;
        }
        mine.append(scalar(k));
        mine.append(held.discs[a].x);
        mine.append(held.discs[a].y);
    }
    all[Pstream::myProcNo()].transfer(mine);
    Pstream::gatherList(all);
    Pstream::scatterList(all);
    for (const scalarList& buf : all)
    {
        for (label j = 0; j + 3 <= buf.size(); j += 3)
        {
            at[std::size_t(buf[j])] = point(buf[j + 1], buf[j + 2], zMid_);
        }
    }
}


void Foam::ddaFoam::bedCoupling::applyFlightDrag(const scalar h)
{
    std::vector<dda::Disc>& discs = scene_.world().discs;
    for (std::size_t i = 0; i < discs.size(); ++i)
    {
        // a shared scene: each disc's drag on its owner, from its state
        // there (flightForces.csv gathers them: gatherFlightLoads)
        if (!flightFound_[i] || (decomposition_ && !decomposition_->owns(i)))
        {
            continue;
        }
        dda::Disc& d = discs[i];
        // a failure is a dda::Error: the caller stops the run as at a failed
        // DDA step (the state before this sub-step, which is good, written),
        // on every rank of a shared scene at once
        dda::FlightLoad l;
        try
        {
            l = flightDrag_->load
            (
                d.d, flightU_[3*i], flightU_[3*i + 1], d.vx, d.vy
            );
        }
        catch (const dda::Error& e)
        {
            throw dda::Error
            (
                "drag of disc " + std::to_string(i) + " in flight at time "
              + std::string(mesh_.time().timeName()) + ": " + e.what()
            );
        }
        // explicit in the disc's velocity over a sub-step: stable and
        // accurate while h is well below the relaxation time m/k
        const scalar rate = flightDrag_->dragRate(d.d, l.slip);
        if (h*rate > d.mass)
        {
            throw dda::Error
            (
                ddaFoam::format
                (
                    "the DDA sub-step %.6g s is above the drag relaxation"
                    " time m/k = %.6g s of disc %zu in flight (d %.6g m,"
                    " slip %.6g m/s): its drag would be unstable. Lower"
                    " deltaT or raise the sub-steps",
                    h, d.mass/rate, i, d.d, l.slip
                )
            );
        }
        d.extFx = l.fx;
        d.extFy = l.fy;
        d.extTorque = 0;
        flightLoads_[i] = l;
    }
}


void Foam::ddaFoam::bedCoupling::gatherFlightLoads()
{
    // the last sub-step's drag of each disc in flight is its owner's
    const label nValues = 6;
    List<scalarList> all(Pstream::nProcs());
    DynamicList<scalar> mine;
    for (std::size_t i = 0; i < flightLoads_.size(); ++i)
    {
        if (!membership_.inFlight(i) || !decomposition_->owns(i)) continue;
        const dda::FlightLoad& l = flightLoads_[i];
        const scalar v[nValues] = {scalar(i), l.fx, l.fy, l.slip, l.Rep, l.Cd};
        for (const scalar x : v) mine.append(x);
    }
    all[Pstream::myProcNo()].transfer(mine);
    Pstream::gatherList(all);
    if (!Pstream::master()) return;
    for (const scalarList& buf : all)
    {
        for (label j = 0; j + nValues <= buf.size(); j += nValues)
        {
            dda::FlightLoad& l = flightLoads_[std::size_t(buf[j])];
            l.fx = buf[j + 1]; l.fy = buf[j + 2]; l.slip = buf[j + 3];
            l.Rep = buf[j + 4]; l.Cd = buf[j + 5];
        }
    }
}


void Foam::ddaFoam::bedCoupling::writeFlightForces() const
{
    if (!Pstream::master()) return;
    autoPtr<OFstream> os = timeCsv
    (
        mesh_.time(), "flightForces.csv", "id,x,y,vx,vy,Ux,Uy,Uz,found,clearance,Rep,Cd,Fx,Fy\n"
    );
    const std::vector<dda::Disc>& discs = scene_.world().discs;
    char buf[512];
    for (std::size_t i = 0; i < discs.size(); ++i)
    {
        if (!membership_.inFlight(i)) continue;
        const dda::Disc& d = discs[i];
        const dda::FlightLoad& l = flightLoads_[i];
        const bool found = flightFound_[i];
        const double clearance = membership_.clearance(i);
        std::snprintf
        (
            buf, sizeof(buf),
            "%zu,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%d,%.17g,%.17g,"
            "%.17g,%.17g,%.17g\n",
            i, d.x, d.y, d.vx, d.vy, flightU_[3*i], flightU_[3*i + 1],
            flightU_[3*i + 2], found ? 1 : 0,
            std::isfinite(clearance) ? clearance : -1.0,
            found ? l.Rep : 0.0, found ? l.Cd : 0.0,
            found ? l.fx : 0.0, found ? l.fy : 0.0
        );
        os() << buf;
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * //

void Foam::ddaFoam::bedCoupling::update(const volSymmTensorField& devReff)
{
    const Time& runTime = mesh_.time();
    auto seconds = [](clock::time_point a, clock::time_point b)
    {
        return std::chrono::duration<scalar>(b - a).count();
    };
    const clock::time_point t0 = clock::now();

    // 1. shear
    const double c0 = cpuNow();
    shear_.update(devReff);
    const clock::time_point t1 = clock::now();
    cpu_[cpuShear] += cpuNow() - c0;

    // 2.-4. exposure, mapping (with the reduction), forces on the bed;
    // the flow at the grains in flight
    map();
    const double c1 = cpuNow();
    sampleFlow();
    const clock::time_point t2 = clock::now();
    const double c2 = cpuNow();
    cpu_[cpuFlightFlow] += c2 - c1;

    // 5. DDA sub-steps to the fluid's new time, the drag of the grains in
    // flight from their velocity at each sub-step; 6. the flight rule
    const scalar deltaT = runTime.deltaTValue();
    lastSubsteps_ = 0;
    if (anyFree_)
    {
        lastSubsteps_ = substeps(deltaT);
        if (decomposition_)
        {
            std::function<void(scalar)> drag;
            if (membership_.nInFlight() > 0)
            {
                drag = [this](scalar h) { applyFlightDrag(h); };
            }
            // a disc handed over at a new split takes its bed load from
            // the grains' loads on its new owner (each rank sets its own)
            decomposition_->advance
            (
                scene_, deltaT, lastSubsteps_, drag, membership_.inBed(),
                [this]() { setOwnedFluidLoads(); }
            );
        }
        else if (membership_.nInFlight() > 0)
        {
            scene_.advance
            (
                deltaT, lastSubsteps_,
                [this](scalar h) { applyFlightDrag(h); }
            );
        }
        else
        {
            scene_.advance(deltaT, lastSubsteps_);
        }
    }
    scene_.world().time = runTime.value();
    const double c3 = cpuNow();
    cpu_[cpuAdvance] += c3 - c2;
    if (anyFree_ && decomposition_)
    {
        // the shared scene: every rank the rule for its discs; or over the
        // whole scene, which holds no contacts between writes
        if (!decomposition_->flightRule(membership_, deltaT))
        {
            membership_.update
            (
                scene_.world(), decomposition_->touching(), deltaT
            );
        }
    }
    else if (anyFree_)
    {
        membership_.update(scene_.world(), deltaT);
    }
    const double c4 = cpuNow();
    cpu_[cpuRule] += c4 - c3;
    if (heldPart())
    {
        // the owners count their discs, the crossings gathered
        const discDecomposition& dd = *decomposition_;
        flux_->update
        (
            *dd.heldWorld(), dd.discIds(),
            [&dd](std::size_t i) { return dd.owner(i); },
            runTime.value(), deltaT
        );
    }
    else
    {
        flux_->update(scene_.world(), runTime.value(), deltaT);
    }
    const clock::time_point t3 = clock::now();
    cpu_[cpuFlux] += cpuNow() - c4;

    // the mesh motion (moveBed) ran between lastExit_ and t0, before PISO
    tFlow_ = seconds(lastExit_, t0) - tMesh_;
    tShear_ = seconds(t0, t1);
    tMap_ = seconds(t1, t2);
    tDda_ = seconds(t2, t3);
    if (nSteps_ > 0)        // the first flow step includes the set-up
    {
        sumFlow_ += tFlow_; sumShear_ += tShear_;
        sumMap_ += tMap_; sumDda_ += tDda_; sumMesh_ += tMesh_;
    }
    ++nSteps_;

    const scalar maxDisp = largestDisplacement();
    if (log_.valid())
    {
        scalar meanTau = 0, maxTau = 0, maxU = 0;
        // (flushed every step below: a run stopped by a check keeps all its rows)
        shear_.stats(meanTau, maxTau);
        for (const dda::ExposedGrain& g : grains_) maxU = max(maxU, g.uStar);
        log_()
            << runTime.value() << ' ' << lastSubsteps_ << ' '
            << exposure_.nExposed() << ' ' << label(grains_.size()) << ' '
            << meanTau << ' ' << maxTau << ' ' << maxU << ' ' << maxDisp << ' '
            << tFlow_ << ' ' << tShear_ << ' ' << tMap_ << ' ' << tDda_ << ' '
            << tMesh_ << ' ' << membership_.nInFlight() << '\n';
        log_().flush();
    }
    else
    {
        scalar meanTau = 0, maxTau = 0;
        shear_.stats(meanTau, maxTau);   // collective: every rank takes part
    }

    if (lastSubsteps_ > 0)
    {
        Info<< "DDA: " << lastSubsteps_ << " sub-steps of "
            << deltaT/lastSubsteps_ << " s, " << grains_.size()
            << " grains loaded, " << membership_.nInFlight()
            << " in flight" << endl;
    }
    lastExit_ = clock::now();
}


Foam::scalar Foam::ddaFoam::bedCoupling::largestDisplacement() const
{
    // a shared scene: each rank its owned discs, the largest over the ranks
    // (a max: the same bits in any order)
    const dda::World* held = heldPart();
    const dda::World& world = held ? *held : scene_.world();
    scalar maxDisp = 0;
    for (std::size_t a = 0; a < dda::bodyCount(world); ++a)
    {
        if (dda::bodyFixed(world, a) || (held && world.discs[a].halo)) continue;
        const std::size_t i = held ? decomposition_->discIds()[a] : a;
        // (a cyclic channel: the displacement through the seam)
        const scalar dx = world.imageDx(dda::bodyX(world, a) - x0_[i]);
        maxDisp = max(maxDisp, std::hypot(dx, dda::bodyY(world, a) - y0_[i]));
    }
    if (held) reduce(maxDisp, maxOp<scalar>());
    return maxDisp;
}


void Foam::ddaFoam::bedCoupling::setBedDisplacement()
{
    meshStart_ = clock::now();
    // a shared scene: the strips' envelopes with their owners' circles
    // (height() is what moveBed reads), else the whole scene's
    if
    (
        !decomposition_
     || !decomposition_->exposure(exposure_, membership_.inBed(), true)
    )
    {
        exposure_.update(scene_.world().discs, membership_.inBed());
    }
    motion_->setDisplacement(exposure_);
}


void Foam::ddaFoam::bedCoupling::moveMesh(dynamicFvMesh& mesh)
{
    motion_->move(mesh);
    tMesh_ = std::chrono::duration<scalar>(clock::now() - meshStart_).count();
}


void Foam::ddaFoam::bedCoupling::write()
{
    if (decomposition_) decomposition_->completeScene(scene_);
    scene_.write();
    writeGrainForces();
    if (decomposition_) gatherFlightLoads();
    writeFlightForces();
    writeFlightState();
    shear_.writeTable
    (
        mesh_.time().globalPath()/mesh_.time().timeName()/"bedShear.csv"
    );
    if (log_.valid()) log_().flush();
}


std::string Foam::ddaFoam::bedCoupling::progress(const scalar seconds)
{
    const dda::World& w = scene_.world();
    label nFree = 0;
    for (const dda::Disc& d : w.discs) nFree += d.fixed ? 0 : 1;
    for (const dda::PolygonBody& p : w.polygons) nFree += p.fixed ? 0 : 1;
    const label steps = scene_.stepsThisRun();
    const scalar rate =
        seconds > 0 ? nFree*(steps - stepsAtProgress_)/seconds : 0.0;
    stepsAtProgress_ = steps;
    // "disc-steps/s" is the word of disc scenes' logs; with polygons they count too
    return ddaFoam::format
    (
        ", %d sub-steps, %.4g %s-steps/s", int(lastSubsteps_), rate,
        w.polygons.empty() ? "disc" : "body"
    );
}


void Foam::ddaFoam::bedCoupling::summary() const
{
    if (anyFree_) scene_.summary("ddaPisoFoam", "flow, coupling and output");
    if (decomposition_) decomposition_->summary();
    const std::string cpu = ddaFoam::format
    (
        "CPU s: shear %.3f, exposure %.3f, mapping %.3f, fluid forces %.3f,"
        " flow at grains in flight %.3f, DDA advance %.3f, flight rule %.3f,"
        " flux %.3f",
        cpu_[cpuShear], cpu_[cpuExposure], cpu_[cpuMapping], cpu_[cpuForces],
        cpu_[cpuFlightFlow], cpu_[cpuAdvance], cpu_[cpuRule], cpu_[cpuFlux]
    );
    Pout<< "ddaPisoFoam: rank " << Pstream::myProcNo() << ' ' << cpu.c_str()
        << endl;
    // what the rank holds after its last write (the process's peak RSS
    // includes the start-up's reading and first split of the whole scene)
    const memInfo mem;
    Pout<< "ddaPisoFoam: rank " << Pstream::myProcNo()
        << " resident memory at the end "
        << ddaFoam::format("%.1f", mem.rss()/1024.0).c_str() << " MiB" << endl;
    const label n = max(nSteps_ - 1, label(1));
    const scalar coupling = sumShear_ + sumMap_ + sumDda_ + sumMesh_;
    Info<< nl << "ddaPisoFoam: mean wall-clock per fluid step over "
        << nSteps_ - 1 << " steps (master):" << nl
        << "    flow (PISO, turbulence) " << 1e3*sumFlow_/n << " ms" << nl
        << "    coupling " << 1e3*coupling/n << " ms: shear "
        << 1e3*sumShear_/n << ", exposure+mapping+reduction "
        << 1e3*sumMap_/n << ", DDA sub-steps " << 1e3*sumDda_/n
        << ", mesh motion " << 1e3*sumMesh_/n << nl
        << "    coupling/flow " << (sumFlow_ > 0 ? coupling/sumFlow_ : 0)
        << endl;
}


// ************************************************************************* //
