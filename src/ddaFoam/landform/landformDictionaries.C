/*---------------------------------------------------------------------------*\
  ddaFoam: the OpenFOAM adapter of the DDA library (src/dda)
\*---------------------------------------------------------------------------*/

#include "landformDictionaries.H"
#include "shearProfileModel.H"
#include "ddaDictionaries.H"
#include "Switch.H"
#include "Tuple2.H"
#include "Vector2D.H"

#include "dda/Error.hpp"

#include <cmath>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{
constexpr double pi = 3.14159265358979323846;
}

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

void Foam::ddaFoam::checkLandformAngle
(
    const dictionary& dict,
    const scalar alphaDeg,
    const dda::ContactSettings& contact
)
{
    if (!(alphaDeg > 0) || !(alphaDeg <= 60) || !std::isfinite(alphaDeg))
    {
        FatalIOErrorInFunction(entryStream(dict, "alpha"))
            << "Entry 'alpha' (side angle of the landform [deg]) must be in"
            << " (0, 60] (the densest packing has 60-degree faces), found: "
            << alphaDeg << nl << exit(FatalIOError);
    }
    const scalar phi = std::atan(contact.mu)*180/pi;
    if (!(alphaDeg < phi))
    {
        FatalIOErrorInFunction(entryStream(dict, "alpha"))
            << "Entry 'alpha' (" << alphaDeg << " deg) is not below the"
            << " friction angle atan(mu) = " << phi << " deg (contact mu "
            << contact.mu << " in constant/ddaProperties): the heap would"
            << " collapse (paper 7.2.1: alpha must be lower than phi)."
            << " Lower alpha or raise mu." << nl << exit(FatalIOError);
    }
    if (alphaDeg > phi - 3)
    {
        WarningInFunction
            << "alpha = " << alphaDeg << " deg is within 3 deg of the friction"
            << " angle atan(mu) = " << phi << " deg: the faces are close to"
            << " collapse (paper 7.2.1), grains may creep while settling"
            << endl;
    }
}


Foam::ddaFoam::entryList Foam::ddaFoam::landformGeometryEntries()
{
    return
    {
        {"alpha", mandatory, "deg",
            "side angle, in (0, 60] and below atan(mu) of contact"},
        {"d", mandatory, "m", "grain diameter, > 0"},
        {"height", "or nBase", "m", "bed to heap top, >= 2 d"},
        {"nBase", "or height", "", "number of base grains, >= 2"},
        {"fixedBase", "yes", "",
            "base row fixed (no: free, on a floor wall at y = 0)"},
    };
}


namespace
{

const Foam::ddaFoam::validEntries& wallShearEntries()
{
    using namespace Foam::ddaFoam;
    static const validEntries list
    (
        "wallShear",
        {
            {"d", mandatory, "m", "grain diameter of the coupled heaps, > 0"},
            {"crest", "0", "m", "x of their crest"},
            {"reference", mandatory, "-",
                "(lo hi): approach-flow window, in d from the crest"},
            {"tables", mandatory, "",
                "((alpha \"<case>/<time>/bedShear.csv\") ...): one"
                " ddaPisoFoam bedShear.csv per side angle [deg], relative to"
                " the case"},
        }
    );
    return list;
}


const Foam::ddaFoam::validEntries& shearEntries()
{
    using namespace Foam::ddaFoam;
    const dda::PrescribedShear d;
    static const validEntries list
    (
        "shear",
        {
            {"profile", dda::toString(d.profile), "",
                shearProfileModel::choices()},
            {"speedUp", shown(d.speedUp), "-",
                "crestSpeedUp: k in u* = u*_0 (1 + k zeta), >= 0"},
            {"leeFactor", shown(d.leeFactor), "-",
                "u* multiplier on the lee face, >= 0"},
            {"tangentNeighbours", shown(d.tangentNeighbours), "",
                "exposed neighbours each side for the tangent, >= 1"},
            {"minExposedWidth", shown(d.minExposedWidth), "-",
                "exposed if owning this fraction of d of the envelope, >= 0"},
            {"exposureInterval", shown(d.exposureInterval), "",
                "steps between exposure updates, >= 1"},
            {"wallShear", "mandatory with profile wallShear", "",
                "the coupled solver's bed shear", &wallShearEntries()},
        }
    );
    return list;
}


const Foam::ddaFoam::validEntries& fluxEntries()
{
    using namespace Foam::ddaFoam;
    const dda::LandformThresholdSettings d;
    static const validEntries list
    (
        "flux",
        {
            {"leaveFraction", shown(d.leaveFraction), "-",
                "a grain left its place: moved more than this fraction of d,"
                " > 0"},
            {"threshold", shown(d.fluxThreshold), "-",
                "dimensionless flux q*_c of the threshold, > 0"},
        }
    );
    return list;
}

} // End anonymous namespace


Foam::ddaFoam::entryList Foam::ddaFoam::landformThresholdEntries()
{
    const dda::LandformThresholdSettings d;
    return
    {
        {"knScaled", shown(d.knScaled), "-", "kn d/W, > 0"},
        {"settleTime", shown(d.settleTime), "t_g",
            "settling time, >= 0 (t_g = sqrt(d/g'))"},
        {"restTime", shown(d.restTime), "t_g",
            "no-flow window after settling, > 0"},
        {"settleDamping", shown(d.settleDamping), "-",
            "contact damping ratio while settling, in [0, 1)"},
        {"settleViscousRate", shown(d.settleViscousRate), "1/t_g",
            "background damping while settling, >= 0"},
        {"rampTime", shown(d.rampTime), "t_g", "load ramp, >= 0"},
        {"window", shown(d.window), "t_g", "detection window, > 0"},
        {"shear", "the defaults below", "", "the bed shear model",
            &shearEntries()},
        {"flux", "the defaults below", "", "the sediment-flux criterion",
            &fluxEntries()},
    };
}


dda::LandformGeometry Foam::ddaFoam::readLandformGeometry(const dictionary& dict)
{
    dda::LandformGeometry g;
    g.alpha = dict.get<scalar>("alpha", keyType::LITERAL)*pi/180;
    g.d = getPositive(dict, "d", "grain diameter [m]");
    const bool hasHeight = dict.found("height", keyType::LITERAL);
    const bool hasBase = dict.found("nBase", keyType::LITERAL);
    if (hasHeight == hasBase)
    {
        FatalIOErrorInFunction(dict)
            << "Give the size of the landform either as 'height' [m] or as"
            << " 'nBase' (number of base grains), "
            << (hasHeight ? "not both" : "found neither") << nl
            << exit(FatalIOError);
    }
    if (hasHeight)
    {
        g.height = getPositive(dict, "height", "landform height [m]");
        if (!(g.height >= 2*g.d))
        {
            FatalIOErrorInFunction(entryStream(dict, "height"))
                << "Entry 'height' (" << g.height << " m) must be at least"
                << " two grain diameters (2 d = " << 2*g.d << " m)" << nl
                << exit(FatalIOError);
        }
    }
    else
    {
        g.nBase = getLabelOrDefault(dict, "nBase", 0, 2, "number of base grains");
    }
    g.fixedBase = dict.getOrDefault<Switch>("fixedBase", true);
    return g;
}


void Foam::ddaFoam::readLandformThreshold
(
    const dictionary& dict,
    dda::LandformThresholdSettings& s
)
{
    readScalarsOrDefault
    (
        dict,
        {
            optionalScalar{"knScaled", s.knScaled, "kn d/W [-]"},
            optionalScalar{"settleTime", s.settleTime, "[t_g]",
                optionalScalar::nonNegative},
            optionalScalar{"restTime", s.restTime, "[t_g]"},
            optionalScalar{"settleDamping", s.settleDamping,
                "damping ratio while settling [-]", optionalScalar::nonNegative},
        }
    );
    if (!(s.settleDamping < 1))
    {
        FatalIOErrorInFunction(entryStream(dict, "settleDamping"))
            << "Entry 'settleDamping' must be below 1, found: "
            << s.settleDamping << nl << exit(FatalIOError);
    }
    readScalarsOrDefault
    (
        dict,
        {
            optionalScalar{"settleViscousRate", s.settleViscousRate, "[1/t_g]",
                optionalScalar::nonNegative},
            optionalScalar{"rampTime", s.rampTime, "[t_g]",
                optionalScalar::nonNegative},
            optionalScalar{"window", s.window, "[t_g]"},
        }
    );

    if (const dictionary* sh = dict.findDict("shear", keyType::LITERAL))
    {
        shearProfileModel::New(*sh)->apply(s.shear);
        s.shear.speedUp = getNonNegativeOrDefault
        (
            *sh, "speedUp", s.shear.speedUp, "crest speed-up k [-]"
        );
        s.shear.leeFactor = getNonNegativeOrDefault
        (
            *sh, "leeFactor", s.shear.leeFactor, "u* multiplier on the lee face [-]"
        );
        s.shear.tangentNeighbours = getLabelOrDefault
        (
            *sh, "tangentNeighbours", s.shear.tangentNeighbours, 1,
            "exposed neighbours for the tangent"
        );
        s.shear.minExposedWidth = getNonNegativeOrDefault
        (
            *sh, "minExposedWidth", s.shear.minExposedWidth, "[d]"
        );
        s.shear.exposureInterval = getLabelOrDefault
        (
            *sh, "exposureInterval", s.shear.exposureInterval, 1, "[steps]"
        );
    }
    if (const dictionary* fl = dict.findDict("flux", keyType::LITERAL))
    {
        s.leaveFraction = getPositiveOrDefault
        (
            *fl, "leaveFraction", s.leaveFraction, "displacement that leaves a place [d]"
        );
        s.fluxThreshold = getPositiveOrDefault
        (
            *fl, "threshold", s.fluxThreshold, "dimensionless flux q*_c [-]"
        );
    }
}

std::vector<dda::WallShearProfile> Foam::ddaFoam::readWallShearProfiles
(
    const dictionary& dict,
    const scalarList& alphas,
    const fileName& caseDir
)
{
    std::vector<dda::WallShearProfile> profiles;
    const dictionary* sh = dict.findDict("shear", keyType::LITERAL);
    if (!sh || !shearProfileModel::New(*sh)->fromWallShear())
    {
        return profiles;
    }
    if (!sh->isDict("wallShear"))
    {
        FatalIOErrorInFunction(*sh)
            << "shear { profile wallShear; } needs the dictionary"
            << " shear { wallShear { d; reference (lo hi); tables"
            << " ((alpha \"<case>/<time>/bedShear.csv\") ...); } } of the"
            << " coupled solver's bed shear over the heaps" << nl
            << exit(FatalIOError);
    }
    const dictionary& ws = sh->subDict("wallShear");
    const scalar d = ws.get<scalar>("d", keyType::LITERAL);
    if (!(d > 0))
    {
        FatalIOErrorInFunction(entryStream(ws, "d"))
            << "Entry 'd' (grain diameter of the coupled heaps [m]) must be"
            << " > 0, found: " << d << nl << exit(FatalIOError);
    }
    const scalar crest = ws.getOrDefault<scalar>("crest", 0);
    const Vector2D<scalar> ref =
        ws.get<Vector2D<scalar>>("reference", keyType::LITERAL);
    if (!(ref.x() < ref.y()))
    {
        FatalIOErrorInFunction(entryStream(ws, "reference"))
            << "Entry 'reference' (approach-flow window [d from the crest])"
            << " must be (lo hi) with lo < hi, found: " << ref << nl
            << exit(FatalIOError);
    }
    const List<Tuple2<scalar, fileName>> tables
    (
        ws.get<List<Tuple2<scalar, fileName>>>("tables", keyType::LITERAL)
    );

    for (const scalar alpha : alphas)
    {
        label found = -1;
        forAll(tables, k)
        {
            if (mag(tables[k].first() - alpha) < 1e-9) found = k;
        }
        if (found < 0)
        {
            FatalIOErrorInFunction(entryStream(ws, "tables"))
                << "Entry 'tables' has no bed-shear table for the side angle "
                << alpha << " deg of the sweep (entry 'alpha')" << nl
                << exit(FatalIOError);
        }
        fileName file = tables[found].second();
        file.expand();
        if (!file.isAbsolute()) file = caseDir/file;
        try
        {
            profiles.push_back
            (
                dda::makeWallShearProfile
                (
                    dda::readBedShearCsv(file), d, crest, ref.x(), ref.y(),
                    file
                )
            );
        }
        catch (const dda::Error& e)
        {
            FatalIOErrorInFunction(entryStream(ws, "tables"))
                << "Entry 'tables', side angle " << alpha << " deg: "
                << e.what() << nl << exit(FatalIOError);
        }
    }
    return profiles;
}


// ************************************************************************* //
