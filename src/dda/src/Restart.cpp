#include "dda/Restart.hpp"
#include "dda/ContactIo.hpp"
#include "CsvTable.hpp"

#include <cstdio>
#include <memory>

namespace dda {

void writeRestart(const std::string& dir, const World& world)
{
    writeDiscsCsv(dir + "/discs.csv", world);
    writeContactsCsv(dir + "/contacts.csv", world.contacts);
    const std::string path = dir + "/ddaState.csv";
    std::unique_ptr<std::FILE, int(*)(std::FILE*)> f(std::fopen(path.c_str(), "w"), &std::fclose);
    if (!f) throw Error("dda::writeRestart: cannot write " + path);
    std::fprintf(f.get(), "time,steps,dissipatedFriction,dissipatedDamping,externalWork\n"
                          "%.17g,%ld,%.17g,%.17g,%.17g\n",
                 world.time, world.diagnostics.steps, world.energy.dissipatedFriction,
                 world.energy.dissipatedDamping, world.energy.externalWork);
    if (std::ferror(f.get())) throw Error("dda::writeRestart: error writing " + path);
}

World readRestart(const std::string& dir, const SceneSettings& settings,
                  const std::vector<Wall>& walls, const DiscDefaults& defaults)
{
    World world(settings, readDiscsCsv(dir + "/discs.csv", defaults), walls);
    restoreContacts(dir + "/contacts.csv", world);

    const csv::Table t = csv::read(dir + "/ddaState.csv");
    const std::vector<std::string> names =
        {"time", "steps", "dissipatedFriction", "dissipatedDamping", "externalWork"};
    const std::vector<int> col = csv::columns(t, names, names);
    if (t.rows.size() != 1)
        throw CsvError(t.path, 0, "", "", "expected exactly one row, found "
                       + std::to_string(t.rows.size()));
    const csv::Row& r = t.rows[0];
    world.time = csv::number(t, r, col[0]);
    world.diagnostics.steps = csv::integer(t, r, col[1]);
    world.energy.dissipatedFriction = csv::number(t, r, col[2]);
    world.energy.dissipatedDamping = csv::number(t, r, col[3]);
    world.energy.externalWork = csv::number(t, r, col[4]);
    return world;
}

} // namespace dda
