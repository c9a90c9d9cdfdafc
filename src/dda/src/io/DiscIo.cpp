#include "dda/DiscIo.hpp"
#include "dda/World.hpp"
#include "io/CsvTable.hpp"
#include "io/OutputFile.hpp"

#include <cstdio>
#include <memory>

namespace dda {

std::vector<Disc> readDiscsCsv(const std::string& path, const DiscDefaults& defaults)
{
    enum { X, Y, D, RHO, FIXED, VX, VY, OMEGA, THETA, ID };
    const csv::Table t = csv::read(path);
    const std::vector<int> col = csv::columns(t,
        {"x", "y", "d", "rho", "fixed", "vx", "vy", "omega", "theta", "id"}, {"x", "y", "d"});

    std::vector<Disc> discs;
    discs.reserve(t.rows.size());
    for (const csv::Row& r : t.rows)
    {
        Disc disc;
        disc.x = csv::number(t, r, col[X]);
        disc.y = csv::number(t, r, col[Y]);
        disc.d = csv::number(t, r, col[D]);
        if (!(disc.d > 0.0))
            throw CsvError(path, r.line, "d", r.fields[col[D]], "diameter must be > 0");
        disc.rho = defaults.rho;
        if (col[RHO] >= 0)
        {
            disc.rho = csv::number(t, r, col[RHO]);
            if (!(disc.rho > 0.0))
                throw CsvError(path, r.line, "rho", r.fields[col[RHO]], "density must be > 0");
        }
        disc.fixed = defaults.fixed;
        if (col[FIXED] >= 0)
        {
            const std::string& f = r.fields[col[FIXED]];
            if (f != "0" && f != "1")
                throw CsvError(path, r.line, "fixed", f, "must be 0 or 1");
            disc.fixed = f == "1";
        }
        if (col[VX] >= 0) disc.vx = csv::number(t, r, col[VX]);
        if (col[VY] >= 0) disc.vy = csv::number(t, r, col[VY]);
        if (col[OMEGA] >= 0) disc.omega = csv::number(t, r, col[OMEGA]);
        if (col[THETA] >= 0) disc.theta = csv::number(t, r, col[THETA]);
        if (col[ID] >= 0 && csv::integer(t, r, col[ID]) != long(discs.size()))
            throw CsvError(path, r.line, "id", r.fields[col[ID]],
                           "ids must count 0, 1, 2, ... in file order (expected "
                           + std::to_string(discs.size()) + ")");
        discs.push_back(disc);
    }
    if (discs.empty()) throw CsvError(path, 0, "", "", "no discs (header only)");
    return discs;
}

void writeDiscsCsv(const std::string& path, const std::vector<Disc>& discs)
{
    const output::File f = output::open(path, "dda::writeDiscsCsv");
    std::fputs("id,x,y,theta,vx,vy,omega,d,fixed,rho\n", f.get());
    output::writeRows(f.get(), discs.size(), [&](std::string& s, std::size_t a)
    {
        const Disc& d = discs[a];
        output::row(s, ',', a, d.x, d.y, d.theta, d.vx, d.vy, d.omega, d.d, d.fixed ? 1 : 0, d.rho);
    });
    if (std::ferror(f.get())) throw Error("dda::writeDiscsCsv: error writing " + path);
}

void writeDiscsCsv(const std::string& path, const World& world)
{
    writeDiscsCsv(path, world.discs);
}

} // namespace dda
