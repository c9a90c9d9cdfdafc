#include "dda/polygons/PolygonSceneRestart.hpp"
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

PolygonScene readPolygonSceneRestart(const std::string& dir, const SceneSettings& settings,
                                     const std::vector<Wall>& walls)
{
    if (!csv::read(dir + "/discs.csv").rows.empty())
        return readPolygonRestart(dir, settings, walls);

    // no discs: no disc contacts either (contacts.csv is the header only)
    if (!csv::read(dir + "/contacts.csv").rows.empty())
        throw CsvError(dir + "/contacts.csv", 0, "", "", "disc contacts in a scene without discs");
    PolygonScene scene(settings, {}, walls, readPolygonsCsv(dir + "/polygons.csv"));

    const OneRow state = readOneRow(dir + "/ddaState.csv",
        {"time", "steps", "dissipatedFriction", "dissipatedDamping", "externalWork"});
    scene.world.time = state.number(0);
    scene.world.diagnostics.steps = state.integer(1);
    scene.world.energy.dissipatedFriction = state.number(2);
    scene.world.energy.dissipatedDamping = state.number(3);
    scene.world.energy.externalWork = state.number(4);
    scene.world.contactsCurrent = true;

    scene.contacts = readPolygonContactsCsv(dir + "/polygonContacts.csv", scene);
    scene.contactsCurrent = true;
    const OneRow pstate = readOneRow(dir + "/polygonState.csv",
        {"dissipatedFriction", "dissipatedDamping", "externalWork"});
    scene.polygonEnergy.dissipatedFriction = pstate.number(0);
    scene.polygonEnergy.dissipatedDamping = pstate.number(1);
    scene.polygonEnergy.externalWork = pstate.number(2);
    scene.updateEnergy();
    return scene;
}

} // namespace dda
