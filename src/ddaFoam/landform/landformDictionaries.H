/*---------------------------------------------------------------------------*\
  ddaFoam: the OpenFOAM adapter of the DDA library (src/dda)
-------------------------------------------------------------------------------
Namespace
    Foam::ddaFoam

Description
    Readers of the triangular bedform (dda/Landform.hpp) and of the
    prescribed-shear threshold search (dda/LandformThreshold.hpp), shared by
    createLandform and landformShields.

    Landform geometry (system/createLandformDict; landformShields has alpha
    and d as lists and the size as nBase):
    \verbatim
    alpha       20;         // side angle [deg], 0 < alpha <= 60, < atan(mu)
    d           1e-3;       // grain diameter [m]
    height      0.02;       // [m] bed to heap top, or
    nBase       61;         // number of base grains (>= 2)
    fixedBase   yes;        // base row fixed (no: free, on a floor wall y = 0)
    \endverbatim

    Threshold search (system/landformShieldsDict), every entry optional
    with the defaults of dda::LandformThresholdSettings:
    \verbatim
    knScaled        1e4;    // kn d/W [-]
    settleTime      10;     // [t_g]
    restTime        2;      // [t_g]
    settleDamping   0.3;    // contact damping ratio while settling [-]
    settleViscousRate 2;    // background damping while settling [1/t_g]
    rampTime        1;      // [t_g]
    window          5;      // [t_g]
    shear
    {
        profile         uniform;    // uniform | crestSpeedUp | wallShear
        speedUp         0.5;        // k in u* = u*_0 (1 + k zeta)
        leeFactor       0;          // u* multiplier on the lee face (default 1)
        tangentNeighbours 2;
        minExposedWidth 0.25;       // [d]
        exposureInterval 10;        // [steps]
        wallShear                   // profile wallShear only: the coupled
        {                           // solver's shear (dda/WallShearProfile.hpp)
            d           1e-3;       // grain diameter of the coupled heaps [m]
            crest       0;          // x of their crest [m] (createLandform: 0)
            reference   (-90 -60);  // approach-flow window [d from the crest]
            tables                  // one <time>/bedShear.csv of ddaPisoFoam
            (                       // per side angle [deg] of the sweep;
                (20 "../dune/0.6/bedShear.csv")   // relative to the case
            );
        }
    }
    flux
    {
        leaveFraction   0.5;        // left its place: moved > this d
        threshold       1e-3;       // q*_c (see dda/LandformThreshold.hpp)
    }
    \endverbatim

    The friction check (paper 7.2.1): alpha >= atan(mu) stops with a
    FatalIOError on the alpha entry (the heap would collapse); within
    collapseWarning (3 degrees) below it a warning is printed.

SourceFiles
    landformDictionaries.C

\*---------------------------------------------------------------------------*/

#ifndef ddaFoam_landformDictionaries_H
#define ddaFoam_landformDictionaries_H

#include "dictionary.H"
#include "ddaDictionaries.H"
#include "fileName.H"
#include "scalarList.H"
#include "validEntries.H"

#include <vector>

#include "dda/ContactLaw.hpp"
#include "dda/Landform.hpp"
#include "dda/LandformThreshold.hpp"
#include "dda/WallShearProfile.hpp"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace ddaFoam
{

//- Checks a side angle [deg] (the entry 'alpha' of dict; value given so that
//- a list element can be checked): 0 < alpha <= 60, alpha < atan(mu)
//- (FatalIOError: the heap would collapse, paper 7.2.1); warns within 3
//- degrees of atan(mu).
void checkLandformAngle
(
    const dictionary& dict,
    const scalar alphaDeg,
    const dda::ContactSettings& contact
);

//- The entries of readLandformGeometry (system/createLandformDict)
entryList landformGeometryEntries();

//- The entries of readLandformThreshold and readWallShearProfiles
//- (system/landformShieldsDict), with shear { } and flux { }
entryList landformThresholdEntries();

//- alpha [deg], d, height or nBase (exactly one), fixedBase of dict.
dda::LandformGeometry readLandformGeometry(const dictionary& dict);

//- The optional entries of the threshold search (see above) into s.
void readLandformThreshold(const dictionary& dict, dda::LandformThresholdSettings& s);

//- With shear { profile wallShear; }: the profile of every side angle of
//- alphas [deg] from shear { wallShear { d; crest; reference; tables; } }
//- (paths relative to caseDir), in the order of alphas.  FatalIOError naming
//- the entry and the value for a missing table of an alpha, an unreadable
//- or bad table, or a bad window; empty without profile wallShear.
std::vector<dda::WallShearProfile> readWallShearProfiles
(
    const dictionary& dict,
    const scalarList& alphas,
    const fileName& caseDir
);

} // End namespace ddaFoam
} // End namespace Foam

#endif

// ************************************************************************* //
