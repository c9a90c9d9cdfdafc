/*---------------------------------------------------------------------------*\
  ddaFoam: the OpenFOAM adapter of the DDA library (src/dda)
\*---------------------------------------------------------------------------*/

#include "ddaSceneDictionaries.H"
#include "ddaDictionaries.H"
#include "integratorModel.H"
#include "landformDictionaries.H"
#include "ListOps.H"
#include "Time.H"


#include <cmath>

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

const Foam::ddaFoam::validEntries& Foam::ddaFoam::contactEntries()
{
    static const validEntries list
    (
        "contact",
        {
            {"kn", mandatory, "N/m",
                "normal penalty stiffness, > 0 (cylinder: per m of depth)"},
            {"kt", mandatory, "N/m", "tangential penalty stiffness, >= 0"},
            {"mu", mandatory, "-", "Coulomb friction coefficient, >= 0"},
            {"normalDamping", "0", "-", "normal damping ratio, in [0, 1)"},
        }
    );
    return list;
}


Foam::ddaFoam::entryList Foam::ddaFoam::grainSizeEntries()
{
    return
    {
        {"d", "or dMin, dMax, nD", "m", "grain diameters (d1 d2 ...), each > 0"},
        {"dMin", "or d", "m", "smallest of nD log-spaced diameters, > 0"},
        {"dMax", "or d", "m", "largest of nD log-spaced diameters, > dMin"},
        {"nD", "or d", "", "number of log-spaced diameters, >= 2"},
    };
}


Foam::ddaFoam::entryList Foam::ddaFoam::thresholdRunEntries()
{
    const dda::SingleGrainSettings d;
    return
    {
        {"relativeWidth", "0.002", "-",
            "bisection: (theta_hi - theta_lo)/theta requested, > 0"},
        {"maxRuns", "200", "", "bisection: DDA runs per size at most, >= 1"},
        {"motionTolerance", shown(d.motionTolerance), "-",
            "motion: displacement above this fraction of d, > 0"},
        {"window", shown(d.window), "t_g",
            "detection window at full load, > 0 (t_g = sqrt(d/g'))"},
        {"rampTime", shown(d.rampTime), "t_g", "load ramp-in, >= 0"},
        {"stepsPerContactTime", shown(d.stepsPerContactTime), "-",
            "deltaT = t_c/this, > 0"},
        {"knScaled", "contact.kn as given", "-",
            "kn = knScaled W/d per size, > 0"},
        {"maxStepsPerRun", shown(d.maxStepsPerRun), "",
            "DDA steps per run at most"},
        {"maxStaticOverlap", shown(d.maxStaticOverlap), "-",
            "largest static overlap of the seated grain, fraction of d"},
    };
}


Foam::ddaFoam::thresholdBisection Foam::ddaFoam::readThresholdRun
(
    const dictionary& dict,
    dda::SingleGrainSettings& settings
)
{
    thresholdBisection b;
    b.relativeWidth = getPositiveOrDefault
    (
        dict, "relativeWidth", 0.002,
        "bisection: requested (theta_hi - theta_lo)/theta [-]"
    );
    b.maxRuns = getLabelOrDefault
    (
        dict, "maxRuns", 200, 1, "bisection: DDA runs per grain size at most"
    );
    readScalarsOrDefault
    (
        dict,
        {
            optionalScalar{"motionTolerance", settings.motionTolerance,
                "displacement that counts as motion, fraction of d [-]"},
            optionalScalar{"window", settings.window,
                "detection window at full load, in t_g = sqrt(d/g') [-]"},
            optionalScalar{"rampTime", settings.rampTime,
                "ramp-in of the fluid load, in t_g = sqrt(d/g') [-]",
                optionalScalar::nonNegative},
            optionalScalar{"stepsPerContactTime", settings.stepsPerContactTime,
                "DDA steps per contact time pi sqrt(m/kn) [-]"},
        }
    );
    settings.knScaled = dict.found("knScaled", keyType::LITERAL)
      ? getPositive(dict, "knScaled", "dimensionless stiffness kn d/W [-]")
      : 0;
    settings.maxStepsPerRun = getLabelOrDefault
    (
        dict, "maxStepsPerRun", settings.maxStepsPerRun, 1,
        "DDA steps per run at most"
    );
    settings.maxStaticOverlap = getPositiveOrDefault
    (
        dict, "maxStaticOverlap", settings.maxStaticOverlap,
        "largest static overlap of the seated grain, fraction of d [-]"
    );
    return b;
}


dda::ContactSettings Foam::ddaFoam::readContactSettings
(
    const dictionary& ddaProperties
)
{
    const dictionary& contactDict = ddaProperties.subDict("contact");

    dda::ContactSettings contact;
    contact.kn = getPositive(contactDict, "kn", "normal penalty stiffness");
    contact.kt = getNonNegative
    (
        contactDict, "kt", "tangential penalty stiffness [N/m]"
    );
    contact.mu = getNonNegative
    (
        contactDict, "mu", "Coulomb friction coefficient [-]"
    );
    contact.normalDamping =
        contactDict.getOrDefault<scalar>("normalDamping", 0);
    if
    (
        !(contact.normalDamping >= 0)
     || !(contact.normalDamping < 1)
    )
    {
        FatalIOErrorInFunction(contactDict)
            << "Entry 'normalDamping' (damping ratio) must be in [0, 1), found "
            << contact.normalDamping << exit(FatalIOError);
    }
    return contact;
}


Foam::scalarList Foam::ddaFoam::readGrainSizes(const dictionary& dict)
{
    const bool hasList = dict.found("d", keyType::LITERAL);
    const bool hasRange =
        dict.found("dMin", keyType::LITERAL)
     || dict.found("dMax", keyType::LITERAL)
     || dict.found("nD", keyType::LITERAL);

    if (hasList == hasRange)
    {
        FatalIOErrorInFunction(dict)
            << "Give the grain sizes either as 'd (d1 d2 ...);' or as"
            << " 'dMin ..; dMax ..; nD ..;' (log-spaced), "
            << (hasList ? "not both" : "found neither") << nl
            << exit(FatalIOError);
    }

    if (hasList)
    {
        scalarList d(dict.get<scalarList>("d", keyType::LITERAL));
        if (d.empty())
        {
            FatalIOErrorInFunction(ddaFoam::entryStream(dict, "d"))
                << "Entry 'd' (grain diameters [m]) is empty, found: d ();"
                << nl << exit(FatalIOError);
        }
        forAll(d, i)
        {
            if (!(d[i] > 0) || !std::isfinite(d[i]))
            {
                FatalIOErrorInFunction(ddaFoam::entryStream(dict, "d"))
                    << "Entry 'd' (grain diameters [m]): element " << i
                    << " must be a finite number > 0, found: " << d[i] << nl
                    << exit(FatalIOError);
            }
        }
        Foam::sort(d);
        return d;
    }

    const scalar dMin =
        getPositive(dict, "dMin", "smallest grain diameter [m]");
    const scalar dMax =
        getPositive(dict, "dMax", "largest grain diameter [m]");
    const label nD = dict.get<label>("nD", keyType::LITERAL);

    if (!(dMin < dMax))
    {
        FatalIOErrorInFunction(ddaFoam::entryStream(dict, "dMax"))
            << "Entry 'dMin' must be smaller than 'dMax', found: dMin "
            << dMin << "; dMax " << dMax << ';' << nl
            << exit(FatalIOError);
    }
    if (nD < 2)
    {
        FatalIOErrorInFunction(ddaFoam::entryStream(dict, "nD"))
            << "Entry 'nD' (number of log-spaced sizes) must be >= 2,"
            << " found: nD " << nD << ';' << nl
            << exit(FatalIOError);
    }

    scalarList d(nD);
    forAll(d, i)
    {
        d[i] = dMin*std::pow(dMax/dMin, scalar(i)/scalar(nD - 1));
    }
    d.last() = dMax;
    return d;
}


Foam::IOobject Foam::ddaFoam::ddaPropertiesIO(const Time& runTime)
{
    return IOobject
    (
        "ddaProperties",
        runTime.constant(),
        runTime,
        IOobject::MUST_READ,
        IOobject::NO_WRITE
    );
}


Foam::IOobject Foam::ddaFoam::systemDictIO
(
    const Time& runTime,
    const word& name
)
{
    return IOobject
    (
        name,
        runTime.system(),
        runTime,
        IOobject::MUST_READ,
        IOobject::NO_WRITE
    );
}


dda::SingleGrainSettings Foam::ddaFoam::readSingleGrainSettings
(
    const dictionary& ddaProperties
)
{
    dda::SingleGrainSettings settings;
    settings.shape = readParticleShape(ddaProperties);
    settings.g = mag(readGravity(ddaProperties));
    settings.fluid = readFluid(ddaProperties);
    settings.rhoS = readGrainDensity(ddaProperties);
    settings.contact = readContactSettings(ddaProperties);
    settings.forces = readFluidForces(ddaProperties);

    // the runs' integrators from the selected model (a type a case's libs (...)
    // adds included); the name and settings for the messages
    const std::shared_ptr<const integratorModel> model
    (
        integratorModel::New(ddaProperties).ptr()
    );
    const integratorSettings integrator = model->settings();
    settings.integrator = integrator.name;
    settings.explicitSettings = integrator.explicitSettings;
    settings.implicitSettings = integrator.implicitSettings;
    settings.newIntegrator = [model]() { return model->newIntegrator(); };

    return settings;
}


// ************************************************************************* //
