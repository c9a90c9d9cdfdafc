#include "dda/polygons/PolygonIo.hpp"
#include "dda/World.hpp"
#include "dda/ContactIo.hpp"
#include "dda/Restart.hpp"
#include "io/CsvTable.hpp"
#include "io/OutputFile.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <sstream>

namespace dda {

namespace {

using output::File;
using output::open;

//! polygonContacts.csv's kind column: 0 polygon, 1 disc, 2 wall
int fileKind(ContactKind kind) { return int(kind) - int(ContactKind::polygonPolygon); }

} // namespace

std::vector<PolygonBody> readPolygonsCsv(const std::string& path)
{
    enum { ID, X, Y, THETA, VX, VY, OMEGA, FIXED, RHO, NV, VERTS };
    const csv::Table t = csv::read(path);
    const std::vector<int> col = csv::columns(t,
        {"id", "x", "y", "theta", "vx", "vy", "omega", "fixed", "rho", "nVertices", "vertices"},
        {"x", "y", "theta", "vx", "vy", "omega", "fixed", "rho", "nVertices", "vertices"});
    std::vector<PolygonBody> polys;
    for (const csv::Row& r : t.rows)
    {
        if (col[ID] >= 0 && csv::integer(t, r, col[ID]) != long(polys.size()))
            throw CsvError(path, r.line, "id", r.fields[col[ID]],
                           "ids must count 0, 1, 2, ... in file order (expected "
                           + std::to_string(polys.size()) + ")");
        const double rho = csv::number(t, r, col[RHO]);
        if (!(rho > 0.0)) throw CsvError(path, r.line, "rho", r.fields[col[RHO]], "density must be > 0");
        const std::string& f = r.fields[col[FIXED]];
        if (f != "0" && f != "1") throw CsvError(path, r.line, "fixed", f, "must be 0 or 1");
        const long nv = csv::integer(t, r, col[NV]);
        if (nv < 3) throw CsvError(path, r.line, "nVertices", r.fields[col[NV]], "must be >= 3");
        const std::string& vs = r.fields[col[VERTS]];
        std::vector<double> nums;
        const char* s = vs.c_str();
        for (;;)
        {
            while (*s == ' ' || *s == '\t') ++s;
            if (!*s) break;
            char* end = nullptr;
            errno = 0;
            const double v = std::strtod(s, &end);
            if (end == s || errno == ERANGE || !std::isfinite(v))
                throw CsvError(path, r.line, "vertices", vs, "not a list of finite numbers");
            nums.push_back(v);
            s = end;
        }
        if (long(nums.size()) != 2*nv)
            throw CsvError(path, r.line, "vertices", vs,
                           "expected " + std::to_string(2*nv) + " numbers (nVertices "
                           + std::to_string(nv) + "), found " + std::to_string(nums.size()));
        std::vector<Point2> local(nv);
        for (long j = 0; j < nv; ++j) local[j] = {nums[2*j], nums[2*j + 1]};
        PolygonBody p;
        try
        {
            p = polygonFromBodyFrame(local, csv::number(t, r, col[X]), csv::number(t, r, col[Y]),
                                     csv::number(t, r, col[THETA]), rho, f == "1");
        }
        catch (const CsvError&) { throw; }
        catch (const Error& e)
        {
            throw CsvError(path, r.line, "vertices", vs, e.what());
        }
        p.vx = csv::number(t, r, col[VX]);
        p.vy = csv::number(t, r, col[VY]);
        p.omega = csv::number(t, r, col[OMEGA]);
        polys.push_back(std::move(p));
    }
    if (polys.empty()) throw CsvError(path, 0, "", "", "no polygons (header only)");
    return polys;
}

void writePolygonsCsv(const std::string& path, const std::vector<PolygonBody>& polys)
{
    File f = open(path, "dda::writePolygonsCsv");
    std::FILE* o = f.get();
    std::fputs("id,x,y,theta,vx,vy,omega,fixed,rho,nVertices,vertices\n", o);
    for (std::size_t a = 0; a < polys.size(); ++a)
    {
        const PolygonBody& p = polys[a];
        std::fprintf(o, "%zu,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%d,%.17g,%zu,", a, p.x, p.y,
                     p.theta, p.vx, p.vy, p.omega, p.fixed ? 1 : 0, p.rho, p.local.size());
        for (std::size_t j = 0; j < p.local.size(); ++j)
            std::fprintf(o, "%s%.17g %.17g", j ? " " : "", p.local[j].x, p.local[j].y);
        std::fputc('\n', o);
    }
    if (std::ferror(o)) throw Error("dda::writePolygonsCsv: error writing " + path);
}

void writePolygonsVtk(const std::string& path, const std::vector<PolygonBody>& polys, double time)
{
    File f = open(path, "dda::writePolygonsVtk");
    std::FILE* o = f.get();
    std::size_t nPoints = 0;
    for (const PolygonBody& p : polys) nPoints += p.local.size();
    std::fprintf(o, "# vtk DataFile Version 3.0\nddaFoam polygons, time %.17g\nASCII\nDATASET POLYDATA\n",
                 time);
    std::fprintf(o, "POINTS %zu double\n", nPoints);
    std::vector<Point2> w;
    for (const PolygonBody& p : polys)
    {
        p.worldVertices(w);
        for (const Point2& v : w) std::fprintf(o, "%.17g %.17g 0\n", v.x, v.y);
    }
    std::fprintf(o, "POLYGONS %zu %zu\n", polys.size(), nPoints + polys.size());
    std::size_t start = 0;
    for (const PolygonBody& p : polys)
    {
        std::fprintf(o, "%zu", p.local.size());
        for (std::size_t j = 0; j < p.local.size(); ++j) std::fprintf(o, " %zu", start + j);
        std::fputc('\n', o);
        start += p.local.size();
    }
    const std::size_t n = polys.size();
    std::fprintf(o, "CELL_DATA %zu\n", n);
    output::writeVtkBodyFields(o, polys);
    if (std::ferror(o)) throw Error("dda::writePolygonsVtk: error writing " + path);
}

void writePolygonContactsCsv(const std::string& path, const ContactList& list)
{
    File f = open(path, "dda::writePolygonContactsCsv");
    std::fputs("i,kind,k,feature,gT,gN,nx,ny,px,py,fN,fT,slipping\n", f.get());
    for (std::size_t q = list.polygonBegin(); q < list.size(); ++q)
    {
        const Contact& c = list.contacts[q];
        std::fprintf(f.get(), "%d,%d,%d,%u,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%d\n",
                     c.i, fileKind(c.kind), c.k, unsigned(c.feature), c.gT, c.gN, c.nx, c.ny, c.px,
                     c.py, c.fN, c.fT, c.slipping ? 1 : 0);
    }
    if (std::ferror(f.get())) throw Error("dda::writePolygonContactsCsv: error writing " + path);
}

ContactList readPolygonContactsCsv(const std::string& path, const World& world)
{
    enum { I, KIND, K, FEAT, GT, GN, NX, NY, PX, PY, FN, FT, SLIP };
    const std::vector<std::string> names =
        {"i", "kind", "k", "feature", "gT", "gN", "nx", "ny", "px", "py", "fN", "fT", "slipping"};
    const csv::Table t = csv::read(path);
    const std::vector<int> col = csv::columns(t, names, names);
    ContactList list;
    const long nP = long(world.polygons.size()), nD = long(world.discs.size()),
               nW = long(world.walls.size());
    for (const csv::Row& r : t.rows)
    {
        Contact c;
        const long i = csv::integer(t, r, col[I]), kind = csv::integer(t, r, col[KIND]),
                   k = csv::integer(t, r, col[K]), feat = csv::integer(t, r, col[FEAT]);
        if (i < 0 || i >= nP) throw CsvError(path, r.line, "i", r.fields[col[I]], "no such polygon");
        if (kind < 0 || kind > 2)
            throw CsvError(path, r.line, "kind", r.fields[col[KIND]], "must be 0, 1 or 2");
        const bool ok = kind == 0 ? (k > i && k < nP) : kind == 1 ? (k >= 0 && k < nD) : (k >= 0 && k < nW);
        if (!ok) throw CsvError(path, r.line, "k", r.fields[col[K]], "no such body");
        if (feat < 0 || feat > 0xffffffffL)
            throw CsvError(path, r.line, "feature", r.fields[col[FEAT]], "not a feature id");
        c.i = int(i); c.kind = ContactKind(kind + 2); c.k = int(k);
        c.wall = c.kind == ContactKind::polygonWall;
        c.feature = std::uint32_t(feat);
        csv::numbers(t, r, col, {{GT, &c.gT}, {GN, &c.gN}, {NX, &c.nx}, {NY, &c.ny},
                                 {PX, &c.px}, {PY, &c.py}, {FN, &c.fN}, {FT, &c.fT}});
        const long sl = csv::integer(t, r, col[SLIP]);
        if (sl != 0 && sl != 1) throw CsvError(path, r.line, "slipping", r.fields[col[SLIP]], "must be 0 or 1");
        c.slipping = sl == 1;
        if (!list.contacts.empty() && !(list.contacts.back() < c))
            throw CsvError(path, r.line, "", "",
                           "contacts must be sorted by (i, kind, k, feature) without repeats");
        list.contacts.push_back(c);
    }
    return list;
}

void writePolygonRestart(const std::string& dir, const World& world)
{
    writeRestart(dir, world);
    writePolygonsCsv(dir + "/polygons.csv", world.polygons);
    writePolygonContactsCsv(dir + "/polygonContacts.csv", world.contacts);
    // one energy budget for all bodies: ddaState.csv holds its cumulative terms
    const std::string path = dir + "/polygonState.csv";
    File f = open(path, "dda::writePolygonRestart");
    std::fprintf(f.get(), "dissipatedFriction,dissipatedDamping,externalWork\n%.17g,%.17g,%.17g\n",
                 0.0, 0.0, 0.0);
    if (std::ferror(f.get())) throw Error("dda::writePolygonRestart: error writing " + path);
}

void restorePolygonState(const std::string& dir, World& world)
{
    const ContactList polygonContacts = readPolygonContactsCsv(dir + "/polygonContacts.csv", world);
    world.contacts.contacts.insert(world.contacts.contacts.end(), polygonContacts.contacts.begin(),
                                   polygonContacts.contacts.end());
    world.contactsCurrent = true;
    const csv::Table t = csv::read(dir + "/polygonState.csv");
    const std::vector<std::string> names = {"dissipatedFriction", "dissipatedDamping", "externalWork"};
    const std::vector<int> col = csv::columns(t, names, names);
    if (t.rows.size() != 1)
        throw CsvError(t.path, 0, "", "", "expected exactly one row, found " + std::to_string(t.rows.size()));
    world.energy.dissipatedFriction += csv::number(t, t.rows[0], col[0]);
    world.energy.dissipatedDamping += csv::number(t, t.rows[0], col[1]);
    world.energy.externalWork += csv::number(t, t.rows[0], col[2]);
    world.updateEnergy();
}

World readPolygonRestart(const std::string& dir, const SceneSettings& settings,
                         const std::vector<Wall>& walls)
{
    const World w = readRestart(dir, settings, walls);
    World world(settings, w.discs, walls, readPolygonsCsv(dir + "/polygons.csv"));
    world.contacts = w.contacts;
    world.time = w.time;
    world.diagnostics.steps = w.diagnostics.steps;
    world.energy = w.energy;
    restorePolygonState(dir, world);
    return world;
}

void writePolygonsVtk(const std::string& path, const World& world)
{
    writePolygonsVtk(path, world.polygons, world.time);
}

} // namespace dda
