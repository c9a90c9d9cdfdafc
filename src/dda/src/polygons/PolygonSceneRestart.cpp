#include "dda/polygons/PolygonSceneRestart.hpp"
#include "dda/World.hpp"
#include "dda/polygons/PolygonIo.hpp"
#include "io/CsvTable.hpp"

namespace dda {

namespace {

//! The single data row of a one-row csv file and its columns (all required).
struct OneRow
{
    csv::Table table;
    std::vector<int> col;
    double number(int c) const { return csv::number(table, table.rows[0], col[c]); }
    long integer(int c) const { return csv::integer(table, table.rows[0], col[c]); }
};

OneRow readOneRow(const std::string& path, const std::vector<std::string>& names)
{
    OneRow r{csv::read(path), {}};
    r.col = csv::columns(r.table, names, names);
    if (r.table.rows.size() != 1)
        throw CsvError(path, 0, "", "", "expected exactly one row, found "
                       + std::to_string(r.table.rows.size()));
    return r;
}

} // namespace

World readPolygonSceneRestart(const std::string& dir, const SceneSettings& settings,
                              const std::vector<Wall>& walls)
{
    if (!csv::read(dir + "/discs.csv").rows.empty())
        return readPolygonRestart(dir, settings, walls);

    // no discs: no disc contacts either (contacts.csv is the header only)
    if (!csv::read(dir + "/contacts.csv").rows.empty())
        throw CsvError(dir + "/contacts.csv", 0, "", "", "disc contacts in a scene without discs");
    World world(settings, {}, walls, readPolygonsCsv(dir + "/polygons.csv"));

    const OneRow state = readOneRow(dir + "/ddaState.csv",
        {"time", "steps", "dissipatedFriction", "dissipatedDamping", "externalWork"});
    world.time = state.number(0);
    world.diagnostics.steps = state.integer(1);
    world.energy.dissipatedFriction = state.number(2);
    world.energy.dissipatedDamping = state.number(3);
    world.energy.externalWork = state.number(4);
    restorePolygonState(dir, world);
    return world;
}

} // namespace dda
