/*---------------------------------------------------------------------------*\
  ddaFoam: the OpenFOAM adapter of the DDA library (src/dda)
-------------------------------------------------------------------------------
Namespace
    Foam::ddaFoam

Description
    Readers that turn the entries of constant/ddaProperties into the plain
    settings of src/dda, and check them.

    \verbatim
    particleShape   sphere;              // sphere | cylinder
    gravity         (0 -9.81);           // (gx gy) or (gx gy 0) [m/s^2]
    fluid           { rho 1000; nu 1e-6; }
    discs           { file "constant/discs.csv"; rho 2650; }
    fluidForces                           // optional; library defaults
    {
        laminarLimit    30;               // Re_lam [-]
        liftCoefficient 1;                // C_L [-]
        velocityModel   ling;             // ling | spalding
        newtonDragCd    0.44;             // C_d above newtonReynolds [-]
        newtonReynolds  1000;             // [-]
    }
    \endverbatim

    Every bad entry stops the run with a FatalIOError that names the entry
    and the value found (OpenFOAM adds the file and the line): a missing
    mandatory entry, a value that must be positive and is not (NaN
    included), a word that is not one of the valid names (they are listed).

    Entries are looked up literally (no regular expressions, no recursion
    into parent dictionaries).

SourceFiles
    ddaDictionaries.C

\*---------------------------------------------------------------------------*/

#ifndef ddaFoam_ddaDictionaries_H
#define ddaFoam_ddaDictionaries_H

#include "dictionary.H"
#include "Enum.H"
#include "ITstream.H"
#include "vector2D.H"
#include "wordList.H"

#include <initializer_list>

#include "validEntries.H"

#include "dda/Fluid.hpp"
#include "dda/LingFluidForces.hpp"
#include "dda/ParticleShape.hpp"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace ddaFoam
{

// Generic checked readers

//- The stream of the (mandatory) entry key of dict: a FatalIOError raised on
//- it names the file and the line of the entry itself, where one raised on
//- dict gives the dictionary's whole line range.
ITstream& entryStream(const dictionary& dict, const word& key);

//- The scalar entry key of dict, which must be > 0.
//  what says what the entry is, with its unit, for the error message.
scalar getPositive(const dictionary& dict, const word& key, const char* what);

//- As getPositive, deflt when the entry is absent (the default is not
//- checked).
scalar getPositiveOrDefault
(
    const dictionary& dict,
    const word& key,
    const scalar deflt,
    const char* what
);

//- The scalar entry key of dict, which must be finite and >= 0 (what as
//- for getPositive).
scalar getNonNegative(const dictionary& dict, const word& key, const char* what);

//- The scalar entry key of dict, >= 0; deflt when absent.
scalar getNonNegativeOrDefault
(
    const dictionary& dict,
    const word& key,
    const scalar deflt,
    const char* what
);

//- The whole-number entry key of dict, >= lowest; deflt when absent.
label getLabelOrDefault
(
    const dictionary& dict,
    const word& key,
    const label deflt,
    const label lowest,
    const char* what
);

//- One optional scalar entry of a reader's table (readScalarsOrDefault): its
//- key, the setting it is read into (holding the default), what it is with
//- its unit (for the message), and its bound: > 0, or >= 0
struct optionalScalar
{
    enum bound { positive, nonNegative };

    const char* key;
    scalar& value;
    const char* what;
    bound lowest = positive;
};

//- Each entry of the table in turn, as getPositiveOrDefault or
//- getNonNegativeOrDefault (its bound) with its setting as the default
void readScalarsOrDefault
(
    const dictionary& dict,
    std::initializer_list<optionalScalar> entries
);

//- The word entry key of dict, which must be one of valid.
word getChoice(const dictionary& dict, const word& key, const wordList& valid);

//- As getChoice, deflt when the entry is absent.
word getChoiceOrDefault
(
    const dictionary& dict,
    const word& key,
    const word& deflt,
    const wordList& valid
);

//- The word entry key of dict as the value names (a closed list of words)
//- gives it; an unknown word stops the run as getChoice does.
template<class EnumType>
EnumType getEnum
(
    const dictionary& dict,
    const word& key,
    const Enum<EnumType>& names
)
{
    return names[getChoice(dict, key, names.names())];
}

//- As getEnum, deflt when the entry is absent.
template<class EnumType>
EnumType getEnumOrDefault
(
    const dictionary& dict,
    const word& key,
    const Enum<EnumType>& names,
    const EnumType deflt
)
{
    return dict.found(key, keyType::LITERAL) ? getEnum(dict, key, names) : deflt;
}


// constant/ddaProperties

//- fluid { rho [kg/m^3]; nu [m^2/s]; }, both mandatory and > 0.
dda::Fluid readFluid(const dictionary& ddaProperties);

//- The optional sub-dictionary fluidForces; each entry optional, the
//- defaults are those of dda::FluidForceSettings. laminarLimit,
//- liftCoefficient, newtonDragCd, newtonReynolds > 0; velocityModel one of
//- ling | spalding.
dda::FluidForceSettings readFluidForces(const dictionary& ddaProperties);

//- particleShape sphere | cylinder; deflt when absent (sphere: the Shields
//- cases, physics.md "Grain shape in a 2D model").
dda::ParticleShape readParticleShape
(
    const dictionary& ddaProperties,
    const dda::ParticleShape deflt = dda::ParticleShape::sphere
);

//- gravity (gx gy) or (gx gy gz) [m/s^2], mandatory. The discs move in the
//- x-y plane: gz must be 0, and |g| > 0 unless allowZero (a scene of its own:
//- collisions, a free body; beds and thresholds need gravity).
vector2D readGravity(const dictionary& ddaProperties, bool allowZero = false);

//- Grain density discs { rho [kg/m^3]; }, mandatory and > 0.
scalar readGrainDensity(const dictionary& ddaProperties);


// The valid entries of constant/ddaProperties (validEntries.H), each list
// defined next to its reader: check a case's file with
// ddaPropertiesEntries().check(ddaProperties) before reading it

//- The whole file (ddaDictionaries.C): the top-level keys of every reader
const validEntries& ddaPropertiesEntries();

//- fluid { } (ddaDictionaries.C)
const validEntries& fluidEntries();

//- fluidForces { } (ddaDictionaries.C)
const validEntries& fluidForcesEntries();

//- contact { } (ddaSceneDictionaries.C)
const validEntries& contactEntries();

//- discs { }, walls ( name { } ), guard { } (bodyScene.C)
const validEntries& discsEntries();
const validEntries& wallEntries();
const validEntries& guardEntries();

//- polygons ( { } ) and polygons { file; } (polygonDictionaries.C)
const validEntries& polygonEntries();
const validEntries& polygonsFileEntries();

//- coupling { }, its flight { } and meshQuality { } (couplingEntries.C)
const validEntries& couplingEntries();
const validEntries& flightEntries();

//- periodic { } (bodyScene.C)
const validEntries& periodicEntries();
const validEntries& meshQualityEntries();


// Names, for messages and for the lists of valid words

//- The names of dda::ParticleShape, in the library's spelling
const Enum<dda::ParticleShape>& particleShapeNames();


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace ddaFoam
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
