#pragma once
// ParaView output: legacy ASCII VTK PolyData, one vertex per disc centre, and the ".series"
// JSON index that makes ParaView read a list of files as one time series.
//   point data: radius [m], velocity [m/s] (3 components, z = 0), omega [rad/s],
//               theta [rad], fixed (0/1), id
// In ParaView: Glyph filter, glyph type Sphere, scale by "radius" (scale factor 2).

#include <string>
#include <utility>
#include <vector>

namespace dda {

class World;

//! Writes the discs of world to path (a ".vtk" file); throws dda::Error.
void writeVtk(const std::string& path, const World& world);

struct SeriesEntry
{
    std::string name;  //!< file name, relative to the .series file
    double time;       //!< [s]
};

//! Writes {"file-series-version":"1.0","files":[{"name":...,"time":...},...]} to path
//! (e.g. "VTK/discs.vtk.series"); throws dda::Error.
void writeVtkSeries(const std::string& path, const std::vector<SeriesEntry>& files);

} // namespace dda
