#include "dda/ContactIo.hpp"
#include "dda/World.hpp"
#include "io/CsvTable.hpp"
#include "io/OutputFile.hpp"

#include <algorithm>
#include <cstdio>
#include <memory>

namespace dda {

void writeContactsCsv(const std::string& path, const ContactList& list)
{
    const output::File f = output::open(path, "dda::writeContactsCsv");
    std::fputs("i,k,wall,gT,gN,nx,ny,li,lk,fN,fT,slipping\n", f.get());
    const std::vector<Contact>& contacts = list.contacts.vec();
    // (the disc contacts come first; PolygonIo.hpp)
    const std::size_t discContacts = std::size_t(std::find_if(contacts.begin(), contacts.end(),
        [](const Contact& c) { return polygonKind(c.kind); }) - contacts.begin());
    output::writeRows(f.get(), discContacts, [&](std::string& s, std::size_t q)
    {
        const Contact& c = contacts[q];
        output::row(s, ',', c.i, c.k, c.wall ? 1 : 0, c.gT, c.gN, c.nx, c.ny, c.li, c.lk, c.fN,
                    c.fT, c.slipping ? 1 : 0);
    });
    if (std::ferror(f.get())) throw Error("dda::writeContactsCsv: error writing " + path);
}

ContactList readContactsCsv(const std::string& path, const World& world)
{
    enum { I, K, WALL, GT, GN, NX, NY, LI, LK, FN, FT, SLIP };
    const std::vector<std::string> names =
        {"i", "k", "wall", "gT", "gN", "nx", "ny", "li", "lk", "fN", "fT", "slipping"};
    const csv::Table t = csv::read(path);
    const std::vector<int> col = csv::columns(t, names, names);

    auto flag = [&](const csv::Row& r, int c) {
        const long v = csv::integer(t, r, col[c]);
        if (v != 0 && v != 1) throw CsvError(path, r.line, names[c], r.fields[col[c]], "must be 0 or 1");
        return v == 1;
    };

    ContactList list;
    list.contacts.reserve(t.rows.size());
    const long nDiscs = long(world.discs.size()), nWalls = long(world.walls.size());
    for (const csv::Row& r : t.rows)
    {
        Contact c;
        const long i = csv::integer(t, r, col[I]);
        const long k = csv::integer(t, r, col[K]);
        c.wall = flag(r, WALL);
        c.kind = c.wall ? ContactKind::discWall : ContactKind::discDisc;
        if (i < 0 || i >= nDiscs)
            throw CsvError(path, r.line, "i", r.fields[col[I]], "no such disc");
        if (c.wall ? (k < 0 || k >= nWalls) : (k <= i || k >= nDiscs))
            throw CsvError(path, r.line, "k", r.fields[col[K]],
                           c.wall ? "no such wall" : "no such disc (k must be > i)");
        c.i = int(i); c.k = int(k);
        csv::numbers(t, r, col, {{GT, &c.gT}, {GN, &c.gN}, {NX, &c.nx}, {NY, &c.ny},
                                 {LI, &c.li}, {LK, &c.lk}, {FN, &c.fN}, {FT, &c.fT}});
        c.slipping = flag(r, SLIP);
        if (!list.contacts.empty() && !(list.contacts.back().key() < c.key()))
            throw CsvError(path, r.line, "", "",
                           "contacts must be sorted by (i, wall, k) without repeats");
        list.contacts.push_back(c);
    }
    return list;
}

void restoreContacts(const std::string& path, World& world)
{
    world.contacts = readContactsCsv(path, world);
    world.contactsCurrent = true;
    world.updateEnergy();
}

} // namespace dda
