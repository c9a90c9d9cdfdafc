#pragma once
// discs.csv: a header line naming the columns, then one disc a
// line, comma separated. Blank lines and lines starting with '#' are skipped.
//   read : required x, y, d; optional rho, fixed (0/1), vx, vy, omega, theta, id (ignored);
//          any order. Unknown or repeated columns, malformed numbers, missing or extra fields,
//          non-positive d or rho and an empty file throw dda::CsvError (file, line, column,
//          value).
//   write: id,x,y,theta,vx,vy,omega,d,fixed,rho, SI units, %.17g (restarts are exact).

#include "dda/Disc.hpp"

#include <string>
#include <vector>

namespace dda {

class World;

//! Values of the optional columns when a file does not have them.
struct DiscDefaults
{
    double rho = 2650.0;   //!< [kg/m^3]
    bool   fixed = false;
};

std::vector<Disc> readDiscsCsv(const std::string& path, const DiscDefaults& defaults = {});

//! Writes world.discs; throws dda::Error when the file cannot be written.
void writeDiscsCsv(const std::string& path, const World& world);

//! The same, for a bare list of discs.
void writeDiscsCsv(const std::string& path, const std::vector<Disc>& discs);

} // namespace dda
