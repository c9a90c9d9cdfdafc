#pragma once
// Restart of a World with polygons that may have no discs at all (a block on a floor).
//
// writePolygonRestart (PolygonIo.hpp) writes discs.csv even when there are no discs (its header
// only); readPolygonRestart reads it through readDiscsCsv, which refuses a file without discs.
// readPolygonSceneRestart is readPolygonRestart when discs.csv has discs, and otherwise builds
// the world without discs and restores the rest of the folder the same way: ddaState.csv (time,
// steps, the cumulative energy terms), polygons.csv, polygonContacts.csv, polygonState.csv.
// The result continues a run exactly as the uninterrupted run.

#include "dda/World.hpp"

#include <string>
#include <vector>

namespace dda {

//! A World from settings and walls with the state of the restart folder dir (written by
//! writePolygonRestart); throws dda::Error / dda::CsvError.
World readPolygonSceneRestart(const std::string& dir, const SceneSettings& settings,
                              const std::vector<Wall>& walls);

} // namespace dda
