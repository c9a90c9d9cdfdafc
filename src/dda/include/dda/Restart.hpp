#pragma once
// A complete restart state in one folder: startFrom latestTime continues a run so
// that it ends where an uninterrupted run ends, to round-off.
//   <dir>/discs.csv      DiscIo.hpp (positions, velocities, properties; %.17g)
//   <dir>/contacts.csv   ContactIo.hpp (tangential history and last contact forces)
//   <dir>/ddaState.csv   time,steps,dissipatedFriction,dissipatedDamping,externalWork
//                        (+ periodOrigin,periodLength in a periodic scene: readRestart
//                        throws when the settings' period is another one, or none)
// Everything else of a World (settings, walls) comes from the case's dictionaries.

#include "dda/DiscIo.hpp"
#include "dda/World.hpp"

#include <string>
#include <vector>

namespace dda {

//! Writes the three files into dir (which must exist); throws dda::Error.
void writeRestart(const std::string& dir, const World& world);

//! A World built from settings and walls with the state of dir; throws dda::Error /
//! dda::CsvError. defaults apply to columns discs.csv lacks (it has them all when written
//! by writeRestart).
World readRestart(const std::string& dir, const SceneSettings& settings,
                  const std::vector<Wall>& walls, const DiscDefaults& defaults = {});

} // namespace dda
