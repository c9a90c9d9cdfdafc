#pragma once
// A triangular bedform (paper 7.2.1; physics.md "Bedforms"): equal discs in the densest
// (hexagonal) packing, cut by a triangle whose sides rise at alpha from a base row.
//
// Geometry (x to the right, y up, the bed at y = 0, the heap symmetric about x = 0):
//   row r has its centres at y_r = d/2 + r d sqrt(3)/2 on the lattice
//       x = (j - (nBase - 1)/2 + r/2) d,  j integer
//   (row 0, the base, holds nBase discs from x = -W0 to W0, W0 = (nBase - 1) d/2);
//   a lattice disc is kept when its centre lies in the triangle of the centres
//       |x| <= W0 - (y - d/2)/tan(alpha)        (+ 1e-9 d, so that lattice points on the
//                                                 line are kept on both sides alike)
//   so the apex of the centres' triangle is at y = d/2 + W0 tan(alpha) and the heap's height,
//   from the bed to the top of the highest disc, is about d + W0 tan(alpha).
// Row r then holds the lattice points of [-w_r, w_r], w_r = W0 - r (sqrt(3)/2) d/tan(alpha):
//   2 floor(w_r/d) + 1 of them when the row's lattice contains x = 0 (nBase - 1 + r even),
//   2 floor(w_r/d + 1/2) otherwise (landformRowCount).
// Why alpha <= 60 degrees: from row to row the half width shrinks by (sqrt(3)/2) d/tan(alpha)
// >= d/2, so every disc above the base has both lattice neighbours of the row below (at
// x -+ d/2) inside the heap and rests on two discs, as in HexPile.hpp: the packed heap stands
// even without friction. At alpha = 60 degrees the heap is makeHexPile's full triangle. For
// alpha < 60 degrees the faces are staircases of terraces one row high; their mean slope is
// alpha (the outermost disc of every row lies within one lattice spacing d of the side line).
//
// Sizing: either nBase (>= 2) directly, or the height h: nBase is the largest with
// d + W0 tan(alpha) <= h (at least 2).

#include "dda/Disc.hpp"
#include "dda/Wall.hpp"

#include <vector>

namespace dda {

struct LandformGeometry
{
    double alpha = 0.0;      //!< side angle [rad], in (0, pi/3]
    double d = 0.0;          //!< grain diameter [m], > 0
    int nBase = 0;           //!< discs in the base row, >= 2; 0: from height
    double height = 0.0;     //!< [m], used when nBase == 0: bed to top of the apex disc, >= 2 d
    bool fixedBase = true;   //!< base row fixed; otherwise it is free on a floor wall at y = 0
    double rho = 2650.0;     //!< grain density [kg/m^3], > 0
};

struct Landform
{
    std::vector<Disc> discs;  //!< row by row from the base, left to right in each row
    std::vector<int> row;     //!< row index of each disc
    int nBase = 0;            //!< discs in the base row
    int rows = 0;             //!< rows with at least one disc
    double alpha = 0.0;       //!< [rad]
    double d = 0.0;           //!< [m]
    double halfWidth = 0.0;   //!< W0: x of the outermost base centre [m]
    double apexY = 0.0;       //!< y of the apex of the centres' triangle [m]
    double topY = 0.0;        //!< top of the highest disc, the heap's height [m]
    double baseLength() const { return 2.0*halfWidth + d; }  //!< bed length covered [m]
};

//! Builds the heap (see the file comment). Throws dda::Error naming the bad setting.
Landform makeLandform(const LandformGeometry& geometry);

//! Discs that row r (>= 0) of the heap holds, from the closed form of the file comment
//! (0 above the apex). For tests and reports; makeLandform counts by construction.
int landformRowCount(int nBase, double alpha, int r);

//! The floor wall under a heap with a free base: y = 0, one diameter beyond each end.
Wall landformFloor(const Landform& heap);

//! Straight-line fit of a face: the outermost disc of each row (left or right side), rows
//! 0 .. rows-2 (the apex row is shared by both faces). Rows are found from y as
//! round((y - d/2)/(d sqrt(3)/2)), so the fit works on a settled heap too.
struct FaceFit
{
    double angle = 0.0;          //!< atan of |slope| of the least-squares line y(x) [rad]
    double largestOffset = 0.0;  //!< largest distance of a fitted centre from the ideal side
                                 //!< line through the outermost base centre at alpha [m]
    int points = 0;              //!< centres used
};

//! side -1: left (x < 0) face, +1: right face. d the grain diameter, alpha the ideal angle
//! [rad] of the line largestOffset is measured from; halfWidth the base row's outermost |x|.
FaceFit fitFace(const std::vector<Disc>& discs, double d, double alpha, double halfWidth,
                int side);

} // namespace dda
