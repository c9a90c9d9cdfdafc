#include "dda/Restart.hpp"
#include "dda/ContactIo.hpp"
#include "io/CsvTable.hpp"
#include "io/OutputFile.hpp"

#include <cstdio>
#include <memory>
#include <optional>

namespace dda {

void writeRestart(const std::string& dir, const World& world)
{
    writeDiscsCsv(dir + "/discs.csv", world);
    writeContactsCsv(dir + "/contacts.csv", world.contacts);
    const std::string path = dir + "/ddaState.csv";
    const output::File f = output::open(path, "dda::writeRestart");
    // a periodic scene also records its period: a restart with another one would start
    // from discs outside it, or from contacts that no longer match the geometry
    const std::optional<Period>& period = world.settings.period;
    std::fprintf(f.get(), "time,steps,dissipatedFriction,dissipatedDamping,externalWork%s\n"
                          "%.17g,%ld,%.17g,%.17g,%.17g",
                 period ? ",periodOrigin,periodLength" : "",
                 world.time, world.diagnostics.steps, world.energy.dissipatedFriction,
                 world.energy.dissipatedDamping, world.energy.externalWork);
    if (period) std::fprintf(f.get(), ",%.17g,%.17g", period->origin, period->length);
    std::fprintf(f.get(), "\n");
    if (std::ferror(f.get())) throw Error("dda::writeRestart: error writing " + path);
}

namespace {

//! The period the restart was written with must be the settings' one (or both none).
void checkPeriod(const csv::Table& t, const csv::Row& r, int originCol, int lengthCol,
                 const SceneSettings& settings)
{
    if ((originCol < 0) != (lengthCol < 0))
        throw CsvError(t.path, r.line, "periodOrigin", "",
                       "periodOrigin and periodLength come together");
    const bool written = originCol >= 0;
    std::string problem;
    if (written && !settings.period)
        problem = "the restart was written by a periodic scene (origin "
                + csv::format(csv::number(t, r, originCol)) + " m, length "
                + csv::format(csv::number(t, r, lengthCol)) + " m), the scene has no period";
    else if (!written && settings.period)
        problem = "the restart was written by a scene without period, the scene has one (length "
                + csv::format(settings.period->length) + " m)";
    else if (written && (csv::number(t, r, originCol) != settings.period->origin
                      || csv::number(t, r, lengthCol) != settings.period->length))
        problem = "the restart's period (origin " + csv::format(csv::number(t, r, originCol))
                + " m, length " + csv::format(csv::number(t, r, lengthCol))
                + " m) differs from the scene's (origin " + csv::format(settings.period->origin)
                + " m, length " + csv::format(settings.period->length) + " m)";
    if (!problem.empty()) throw Error("dda::readRestart: " + t.path + ": " + problem);
}

} // namespace

World readRestart(const std::string& dir, const SceneSettings& settings,
                  const std::vector<Wall>& walls, const DiscDefaults& defaults)
{
    // the period first: discs outside another period would be reported as bad discs
    const csv::Table t = csv::read(dir + "/ddaState.csv");
    const std::vector<std::string> required =
        {"time", "steps", "dissipatedFriction", "dissipatedDamping", "externalWork"};
    std::vector<std::string> names = required;
    names.insert(names.end(), {"periodOrigin", "periodLength"});
    const std::vector<int> col = csv::columns(t, names, required);
    if (t.rows.size() != 1)
        throw CsvError(t.path, 0, "", "", "expected exactly one row, found "
                       + std::to_string(t.rows.size()));
    const csv::Row& r = t.rows[0];
    checkPeriod(t, r, col[5], col[6], settings);

    World world(settings, readDiscsCsv(dir + "/discs.csv", defaults), walls);
    restoreContacts(dir + "/contacts.csv", world);
    world.time = csv::number(t, r, col[0]);
    world.diagnostics.steps = csv::integer(t, r, col[1]);
    world.energy.dissipatedFriction = csv::number(t, r, col[2]);
    world.energy.dissipatedDamping = csv::number(t, r, col[3]);
    world.energy.externalWork = csv::number(t, r, col[4]);
    return world;
}

} // namespace dda
