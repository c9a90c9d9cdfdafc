/*---------------------------------------------------------------------------*\
  ddaFoam: the OpenFOAM adapter of the DDA library (src/dda)
-------------------------------------------------------------------------------
Namespace
    Foam::ddaFoam

Description
    Reader of the optional convex polygon bodies of constant/ddaProperties
    (physics.md "Polygon bodies"), in one of two forms:

    \verbatim
    polygons
    (
        { vertices ((0 0) (0.01 0) (0.01 0.01) (0 0.01)); rho 2650; fixed no; }
    );
    polygons { file "constant/polygons.csv"; }   // the <time>/polygons.csv format
    \endverbatim

    vertices: world coordinates [m], at least 3, strictly convex; clockwise
    lists are reversed, with a note; rho [kg/m^3] > 0 mandatory; fixed
    optional (no). Every bad entry is a FatalIOError naming the polygon, the
    entry and the value (fewer than 3 vertices, zero area, not convex, rho
    <= 0, a malformed csv line), raised before any output.

SourceFiles
    polygonDictionaries.C

\*---------------------------------------------------------------------------*/

#ifndef ddaFoam_polygonDictionaries_H
#define ddaFoam_polygonDictionaries_H

#include "dictionary.H"
#include "fileName.H"

#include "dda/PolygonBody.hpp"

#include <vector>

namespace Foam
{
namespace ddaFoam
{

//- The polygons of ddaProperties (entry 'polygons'; call only when found);
//- casePath resolves a relative file name.
std::vector<dda::PolygonBody> readPolygons
(
    const dictionary& ddaProperties,
    const fileName& casePath
);

} // End namespace ddaFoam
} // End namespace Foam

#endif

// ************************************************************************* //
