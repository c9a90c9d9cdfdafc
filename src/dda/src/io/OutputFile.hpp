#pragma once
// Internal: the output files of the library's writers (discs, contacts, restart, VTK) and
// the body fields both VTK writers (discs: points, polygons: cells) put in a file.

#include "dda/Error.hpp"

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

namespace dda {
namespace output {

using File = std::unique_ptr<std::FILE, int(*)(std::FILE*)>;

//! path opened for writing; throws dda::Error "<who>: cannot write <path>"
inline File open(const std::string& path, const char* who)
{
    File f(std::fopen(path.c_str(), "w"), &std::fclose);
    if (!f) throw Error(std::string(who) + ": cannot write " + path);
    return f;
}

//! The legacy-VTK data of each body (Disc, PolygonBody) in the order of bodies: velocity,
//! omega, theta, fixed and the body's index as id
template<class Body>
void writeVtkBodyFields(std::FILE* o, const std::vector<Body>& bodies)
{
    std::fputs("VECTORS velocity double\n", o);
    for (const Body& b : bodies) std::fprintf(o, "%.17g %.17g 0\n", b.vx, b.vy);
    std::fputs("SCALARS omega double 1\nLOOKUP_TABLE default\n", o);
    for (const Body& b : bodies) std::fprintf(o, "%.17g\n", b.omega);
    std::fputs("SCALARS theta double 1\nLOOKUP_TABLE default\n", o);
    for (const Body& b : bodies) std::fprintf(o, "%.17g\n", b.theta);
    std::fputs("SCALARS fixed int 1\nLOOKUP_TABLE default\n", o);
    for (const Body& b : bodies) std::fprintf(o, "%d\n", b.fixed ? 1 : 0);
    std::fputs("SCALARS id int 1\nLOOKUP_TABLE default\n", o);
    for (std::size_t a = 0; a < bodies.size(); ++a) std::fprintf(o, "%zu\n", a);
}

} // namespace output
} // namespace dda
