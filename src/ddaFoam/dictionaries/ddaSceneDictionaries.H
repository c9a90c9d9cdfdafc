/*---------------------------------------------------------------------------*\
  ddaFoam: the OpenFOAM adapter of the DDA library (src/dda)
-------------------------------------------------------------------------------
Namespace
    Foam::ddaFoam

Description
    Readers of the DDA scene's contact law (constant/ddaProperties), shared
    by ddaSolver (bodyScene) and shieldsCurve, and of the grain sizes of the
    single-grain utilities (lingCriterion, shieldsCurve). The integrator is
    chosen by run-time selection (integrators/integratorModel.H). The
    generic checked readers are in ddaDictionaries.H.

    \verbatim
    contact         { kn 1e7; kt 1e7; mu 0.5; normalDamping 0; }
    \endverbatim

    Every bad entry stops the run with a FatalIOError that names the entry
    and the value found.

SourceFiles
    ddaSceneDictionaries.C

\*---------------------------------------------------------------------------*/

#ifndef ddaFoam_ddaSceneDictionaries_H
#define ddaFoam_ddaSceneDictionaries_H

#include "dictionary.H"
#include "IOobject.H"
#include "scalarList.H"
#include "validEntries.H"

#include "dda/ContactLaw.hpp"
#include "dda/SingleGrainThreshold.hpp"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class Time;

namespace ddaFoam
{

//- The grain-size entries of readGrainSizes (d, dMin, dMax, nD), part of
//- the lists of the utilities' dictionaries
entryList grainSizeEntries();

//- contact { kn [N/m] > 0; kt [N/m] >= 0; mu >= 0; normalDamping; } of
//- ddaProperties; normalDamping (damping ratio) in [0, 1), 0 when absent.
dda::ContactSettings readContactSettings(const dictionary& ddaProperties);

//- Grain sizes, checked, in increasing order: either
//-     d (d1 d2 ...);                  // [m], non-empty, each > 0
//- or nD log-spaced sizes
//-     dMin ..; dMax ..; nD ..;        // [m], 0 < dMin < dMax, nD >= 2
scalarList readGrainSizes(const dictionary& dict);

//- The entries of one single-grain threshold run and of its bisection,
//- read by readThresholdRun (shieldsCurve, angularShieldsCurve)
entryList thresholdRunEntries();

//- The bisection of a single-grain search
struct thresholdBisection
{
    scalar relativeWidth;   //!< (theta_hi - theta_lo)/theta requested [-]
    label maxRuns;          //!< DDA runs per grain size at most
};

//- Reads the run entries of a single-grain sweep's dictionary into
//- settings (motionTolerance, window, rampTime, stepsPerContactTime,
//- knScaled, maxStepsPerRun, maxStaticOverlap), checked as the library
//- checks them, and returns the bisection's (relativeWidth, maxRuns)
thresholdBisection readThresholdRun
(
    const dictionary& dict,
    dda::SingleGrainSettings& settings
);

//- The IOobject of constant/ddaProperties (MUST_READ, NO_WRITE)
IOobject ddaPropertiesIO(const Time& runTime);

//- The IOobject of system/<name> (MUST_READ, NO_WRITE)
IOobject systemDictIO(const Time& runTime, const word& name);

//- The ddaProperties block of the single-grain utilities (shieldsCurve,
//- angularShieldsCurve), read in this order: particleShape, |gravity|,
//- fluid, discs.rho, contact, fluidForces, integrator (with its optional
//- sub-dictionary). The search settings keep their defaults.
dda::SingleGrainSettings readSingleGrainSettings
(
    const dictionary& ddaProperties
);


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace ddaFoam
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
