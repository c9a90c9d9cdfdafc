#include "dda/VtkWriter.hpp"
#include "dda/Error.hpp"
#include "dda/World.hpp"
#include "io/OutputFile.hpp"

#include <cstdio>

namespace dda {

namespace {

using output::File;
using output::open;

// JSON string escaping for file names
std::string jsonString(const std::string& s)
{
    std::string o = "\"";
    for (char c : s)
    {
        if (c == '"' || c == '\\') { o += '\\'; o += c; }
        else if (static_cast<unsigned char>(c) < 0x20)
        {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\u%04x", c);
            o += buf;
        }
        else o += c;
    }
    return o + "\"";
}

} // namespace

void writeVtk(const std::string& path, const World& world)
{
    File f = open(path, "dda::writeVtk");
    std::FILE* o = f.get();
    const std::vector<Disc>& discs = world.discs;
    const std::size_t n = discs.size();
    std::fprintf(o, "# vtk DataFile Version 3.0\nddaFoam discs, time %.17g\nASCII\nDATASET POLYDATA\n",
                 world.time);
    std::fprintf(o, "POINTS %zu double\n", n);
    output::writeRows(o, n, [&](std::string& s, std::size_t a)
                      { output::row(s, ' ', discs[a].x, discs[a].y, 0); });
    std::fprintf(o, "VERTICES %zu %zu\n", n, 2*n);
    output::writeRows(o, n, [&](std::string& s, std::size_t a) { output::row(s, ' ', 1, a); });
    std::fprintf(o, "POINT_DATA %zu\n", n);
    std::fputs("SCALARS radius double 1\nLOOKUP_TABLE default\n", o);
    output::writeRows(o, n, [&](std::string& s, std::size_t a)
                      { output::row(s, ' ', discs[a].radius()); });
    output::writeVtkBodyFields(o, discs);
    if (std::ferror(o)) throw Error("dda::writeVtk: error writing " + path);
}

void writeVtkSeries(const std::string& path, const std::vector<SeriesEntry>& files)
{
    File f = open(path, "dda::writeVtkSeries");
    std::FILE* o = f.get();
    std::fputs("{\n  \"file-series-version\" : \"1.0\",\n  \"files\" : [\n", o);
    for (std::size_t a = 0; a < files.size(); ++a)
        std::fprintf(o, "    { \"name\" : %s, \"time\" : %.17g }%s\n",
                     jsonString(files[a].name).c_str(), files[a].time,
                     a + 1 < files.size() ? "," : "");
    std::fputs("  ]\n}\n", o);
    if (std::ferror(o)) throw Error("dda::writeVtkSeries: error writing " + path);
}

} // namespace dda
