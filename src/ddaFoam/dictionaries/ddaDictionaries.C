/*---------------------------------------------------------------------------*\
  ddaFoam: the OpenFOAM adapter of the DDA library (src/dda)
\*---------------------------------------------------------------------------*/

#include "ddaDictionaries.H"
#include "integratorModel.H"
#include "velocityModel.H"
#include "bodyScene.H"
#include "scalarList.H"
#include "StringStream.H"

#include <cmath>
#include <deque>
#include <string>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

bool positiveFinite(const Foam::scalar x)
{
    // !(x > 0) also catches NaN
    return x > 0 && std::isfinite(x);
}


//- The scalar entry key of dict, finite and > 0 (>= 0 when zeroAllowed);
//- what says what it is, with its unit, for the message
Foam::scalar getBounded
(
    const Foam::dictionary& dict,
    const Foam::word& key,
    const char* what,
    const bool zeroAllowed
)
{
    using namespace Foam;
    const scalar value = dict.get<scalar>(key, keyType::LITERAL);
    if (!(zeroAllowed ? value >= 0 : value > 0) || !std::isfinite(value))
    {
        FatalIOErrorInFunction(ddaFoam::entryStream(dict, key))
            << "Entry '" << key << "' (" << what
            << ") must be a finite number " << (zeroAllowed ? ">= 0" : "> 0")
            << ", found: " << key << ' ' << value << ';' << nl
            << exit(FatalIOError);
    }
    return value;
}


//- "(a b c)": a list as written in a dictionary (flatOutput would print
//- "2(a b)", and a uniform list as "2{0}")
template<class T>
std::string listText(const Foam::UList<T>& list)
{
    Foam::OStringStream os;
    os  << '(';
    forAll(list, i)
    {
        if (i) os << ' ';
        os  << list[i];
    }
    os  << ')';
    return os.str();
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

Foam::ITstream& Foam::ddaFoam::entryStream
(
    const dictionary& dict,
    const word& key
)
{
    return dict.lookupEntry(key, keyType::LITERAL).stream();
}


Foam::scalar Foam::ddaFoam::getPositive
(
    const dictionary& dict,
    const word& key,
    const char* what
)
{
    return getBounded(dict, key, what, false);
}


Foam::scalar Foam::ddaFoam::getPositiveOrDefault
(
    const dictionary& dict,
    const word& key,
    const scalar deflt,
    const char* what
)
{
    return dict.found(key, keyType::LITERAL) ? getPositive(dict, key, what) : deflt;
}


Foam::scalar Foam::ddaFoam::getNonNegative
(
    const dictionary& dict,
    const word& key,
    const char* what
)
{
    return getBounded(dict, key, what, true);
}


Foam::scalar Foam::ddaFoam::getNonNegativeOrDefault
(
    const dictionary& dict,
    const word& key,
    const scalar deflt,
    const char* what
)
{
    return dict.found(key, keyType::LITERAL) ? getNonNegative(dict, key, what) : deflt;
}


Foam::label Foam::ddaFoam::getLabelOrDefault
(
    const dictionary& dict,
    const word& key,
    const label deflt,
    const label lowest,
    const char* what
)
{
    if (!dict.found(key, keyType::LITERAL)) return deflt;
    // read as a number, so that 2.5 is refused with this message too
    const scalar value = dict.get<scalar>(key, keyType::LITERAL);
    if (!(value >= lowest) || value != std::floor(value) || value > labelMax)
    {
        FatalIOErrorInFunction(entryStream(dict, key))
            << "Entry '" << key << "' (" << what << ") must be a whole number >= "
            << lowest << ", found: " << key << ' ' << value << ';' << nl
            << exit(FatalIOError);
    }
    return label(value);
}


void Foam::ddaFoam::readScalarsOrDefault
(
    const dictionary& dict,
    std::initializer_list<optionalScalar> entries
)
{
    for (const optionalScalar& e : entries)
    {
        e.value = e.lowest == optionalScalar::positive
            ? getPositiveOrDefault(dict, e.key, e.value, e.what)
            : getNonNegativeOrDefault(dict, e.key, e.value, e.what);
    }
}


Foam::word Foam::ddaFoam::getChoice
(
    const dictionary& dict,
    const word& key,
    const wordList& valid
)
{
    const word value(dict.get<word>(key, keyType::LITERAL));

    if (!valid.found(value))
    {
        FatalIOErrorInFunction(entryStream(dict, key))
            << "Unknown " << key << " '" << value << "'." << nl
            << "Valid " << key << " names: " << listText(valid).c_str() << nl
            << exit(FatalIOError);
    }

    return value;
}


Foam::word Foam::ddaFoam::getChoiceOrDefault
(
    const dictionary& dict,
    const word& key,
    const word& deflt,
    const wordList& valid
)
{
    if (!dict.found(key, keyType::LITERAL))
    {
        return deflt;
    }

    return getChoice(dict, key, valid);
}


const Foam::Enum<dda::ParticleShape>& Foam::ddaFoam::particleShapeNames()
{
    // Every value of dda::ParticleShape, in the library's spelling
    static const Enum<dda::ParticleShape> names
    ({
        {dda::ParticleShape::sphere, dda::toString(dda::ParticleShape::sphere)},
        {dda::ParticleShape::cylinder, dda::toString(dda::ParticleShape::cylinder)}
    });
    return names;
}


namespace
{

// The types of the integrator's selection table: "energyConsistent | explicit"
std::string integratorChoices()
{
    std::string choices;
    for (const Foam::word& type : Foam::ddaFoam::integratorModel::types())
    {
        choices += (choices.empty() ? "" : " | ") + type;
    }
    return choices;
}

// One optional sub-dictionary per type of the table, named after it
Foam::ddaFoam::entryList integratorSubDictEntries()
{
    Foam::ddaFoam::entryList list;
    for (const Foam::word& type : Foam::ddaFoam::integratorModel::types())
    {
        list.push_back
        ({
            type, "the defaults below", "",
            "settings of integrator " + type,
            &Foam::ddaFoam::integratorModel::entries(type)
        });
    }
    return list;
}

} // End anonymous namespace


const Foam::ddaFoam::validEntries& Foam::ddaFoam::ddaPropertiesEntries()
{
    // Made again when the integrator table has grown (a case's libs (...) are
    // loaded after the applications first ask for the list, for -entries);
    // the lists made before stay valid for whoever holds them.
    static std::deque<validEntries> lists;
    static wordList known;
    const wordList types = integratorModel::types();
    if (!lists.empty() && types == known)
    {
        return lists.back();
    }
    known = types;
    lists.emplace_back
    (
        "constant/ddaProperties",
        entryList
        {
            {"particleShape", "sphere", "",
                "sphere | cylinder (physics.md \"Grain shape in a 2D model\")"},
            {"gravity", mandatory, "m/s^2",
                "(gx gy) or (gx gy 0); |g| > 0 for beds and thresholds"},
            {"fluid", "none (no buoyancy)", "",
                "the fluid; mandatory for the coupling and the threshold"
                " utilities", &fluidEntries()},
            {"fluidForces", "the defaults below", "",
                "Ling's drag and lift laws", &fluidForcesEntries()},
            {"contact", mandatory, "", "the contact law", &contactEntries()},
            {"integrator", mandatory, "", integratorChoices()},
        }
      + integratorSubDictEntries()
      + entryList
        {
            {"discs", mandatory, "",
                "the discs (optional in a scene with polygons)",
                &discsEntries()},
            {"walls", "none", "",
                "( name { start; end; } ... ): straight walls",
                nullptr, &wallEntries()},
            {"maxInitialOverlap", "0.01", "-",
                "largest overlap at the start, fraction of d"},
            {"energyInterval", Foam::name(bodyScene::defaultEnergyInterval),
                "steps", "DDA steps between rows of energy.dat (also a row at"
                " every write time and at the end); >= 1"},
            {"guard", "the defaults below", "",
                "the blow-up guard (disc and polygon scenes)", &guardEntries()},
            {"polygons", "none", "",
                "convex polygon bodies: ( { vertices; rho; fixed; } ... ) or"
                " { file; }", &polygonsFileEntries(), &polygonEntries()},
            {"periodic", "none (ddaPisoFoam: the mesh's cyclic ends)", "",
                "{ origin; length; }: the scene is periodic along x",
                &periodicEntries()},
            {"coupling", "none (ddaPisoFoam is pisoFoam)", "",
                "ddaPisoFoam's flow-grain coupling", &couplingEntries()},
        }
    );
    return lists.back();
}


const Foam::ddaFoam::validEntries& Foam::ddaFoam::fluidEntries()
{
    static const validEntries list
    (
        "fluid",
        {
            {"rho", mandatory, "kg/m^3", "fluid density, > 0"},
            {"nu", mandatory, "m^2/s",
                "kinematic viscosity, > 0 (ddaPisoFoam: the flow's)"},
        }
    );
    return list;
}


dda::Fluid Foam::ddaFoam::readFluid(const dictionary& ddaProperties)
{
    const dictionary& dict = ddaProperties.subDict("fluid", keyType::LITERAL);

    dda::Fluid fluid;
    fluid.rho = getPositive(dict, "rho", "fluid density [kg/m^3]");
    fluid.nu = getPositive(dict, "nu", "kinematic viscosity [m^2/s]");
    return fluid;
}


const Foam::ddaFoam::validEntries& Foam::ddaFoam::fluidForcesEntries()
{
    const dda::FluidForceSettings d;
    static const validEntries list
    (
        "fluidForces",
        {
            {"laminarLimit", shown(d.laminarLimit), "-",
                "Re* of the laminar-turbulent switch, > 0"},
            {"liftCoefficient", shown(d.liftCoefficient), "-",
                "lift coefficient C_L, > 0"},
            {"velocityModel", dda::toString(d.velocityModel), "",
                velocityModel::choices() + ": the velocity at the grain's top"},
            {"newtonDragCd", shown(d.newtonDragCd), "-",
                "drag coefficient above newtonReynolds, > 0"},
            {"newtonReynolds", shown(d.newtonReynolds), "-",
                "grain Reynolds number where C_d becomes newtonDragCd, > 0"},
        }
    );
    return list;
}


dda::FluidForceSettings Foam::ddaFoam::readFluidForces
(
    const dictionary& ddaProperties
)
{
    dda::FluidForceSettings settings;

    if (!ddaProperties.found("fluidForces", keyType::LITERAL))
    {
        return settings;
    }
    if (!ddaProperties.isDict("fluidForces", keyType::LITERAL))
    {
        FatalIOErrorInFunction(entryStream(ddaProperties, "fluidForces"))
            << "Entry 'fluidForces' must be a sub-dictionary"
            << " { laminarLimit ..; liftCoefficient ..; velocityModel ..; }"
            << nl << exit(FatalIOError);
    }

    const dictionary& dict =
        ddaProperties.subDict("fluidForces", keyType::LITERAL);

    readScalarsOrDefault
    (
        dict,
        {
            optionalScalar{"laminarLimit", settings.laminarLimit,
                "Re* of the laminar-turbulent switch [-]"},
            optionalScalar{"liftCoefficient", settings.liftCoefficient,
                "lift coefficient C_L [-]"},
            optionalScalar{"newtonDragCd", settings.newtonDragCd,
                "drag coefficient above newtonReynolds [-]"},
            optionalScalar{"newtonReynolds", settings.newtonReynolds,
                "grain Reynolds number where C_d becomes newtonDragCd [-]"},
        }
    );

    velocityModel::New(dict)->apply(settings);

    return settings;
}


dda::ParticleShape Foam::ddaFoam::readParticleShape
(
    const dictionary& ddaProperties,
    const dda::ParticleShape deflt
)
{
    return getEnumOrDefault
    (
        ddaProperties, "particleShape", particleShapeNames(), deflt
    );
}


Foam::vector2D Foam::ddaFoam::readGravity
(
    const dictionary& ddaProperties,
    const bool allowZero
)
{
    const scalarList g
    (
        ddaProperties.get<scalarList>("gravity", keyType::LITERAL)
    );

    if (g.size() != 2 && g.size() != 3)
    {
        FatalIOErrorInFunction(entryStream(ddaProperties, "gravity"))
            << "Entry 'gravity' must be (gx gy) or (gx gy gz) [m/s^2],"
            << " found: gravity " << listText(g).c_str() << ';' << nl
            << exit(FatalIOError);
    }
    // The discs move in the x-y plane: a z component would be dropped.
    if (g.size() == 3 && g[2] != 0)
    {
        FatalIOErrorInFunction(entryStream(ddaProperties, "gravity"))
            << "Entry 'gravity': the discs move in the x-y plane, gz must be 0,"
            << " found: gravity " << listText(g).c_str() << ';' << nl
            << exit(FatalIOError);
    }

    const vector2D gravity(g[0], g[1]);

    if
    (
        !std::isfinite(gravity.x()) || !std::isfinite(gravity.y())
     || !(allowZero || positiveFinite(mag(gravity)))
    )
    {
        FatalIOErrorInFunction(entryStream(ddaProperties, "gravity"))
            << "Entry 'gravity' [m/s^2] must have a finite magnitude"
            << (allowZero ? "," : " > 0,")
            << " found: gravity " << listText(g).c_str() << ';' << nl
            << exit(FatalIOError);
    }

    return gravity;
}


Foam::scalar Foam::ddaFoam::readGrainDensity(const dictionary& ddaProperties)
{
    const dictionary& dict = ddaProperties.subDict("discs", keyType::LITERAL);

    return getPositive(dict, "rho", "grain density [kg/m^3]");
}


// ************************************************************************* //
