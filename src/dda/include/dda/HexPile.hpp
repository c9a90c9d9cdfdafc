#pragma once
// Scene shared by tests and benchmarks: a triangular pile of equal discs in the densest
// (hexagonal) packing, every disc touching its neighbours exactly (gap 0).
//   row 0 (the base): nBase discs centred at y = d/2, x = j d, j = 0..nBase-1
//   row r: nBase - r discs at x = (r/2 + j) d, y = d/2 + r d sqrt(3)/2
// Every disc above the base rests on two below it: the pile stands without friction.
// Either the base row is fixed, or it is free and stands on a floor wall at y = 0
// (hexPileFloor), which then needs friction to hold the base.

#include "dda/Disc.hpp"
#include "dda/Wall.hpp"

#include <vector>

namespace dda {

//! rows in [1, nBase]; discs are nBase + (nBase-1) + ... + (nBase-rows+1).
std::vector<Disc> makeHexPile(int nBase, int rows, double d, double rho, bool fixedBase = true);

//! A floor wall under the pile, one diameter wider on each side.
Wall hexPileFloor(int nBase, double d);

//! Base width of the full triangular pile with about n discs: smallest nBase with
//! nBase (nBase + 1)/2 >= n.
int hexPileBaseFor(int n);

} // namespace dda
