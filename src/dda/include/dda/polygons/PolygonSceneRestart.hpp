#pragma once
// Restart of a PolygonScene whose scene may have no discs at all (a block on a floor).
//
// writePolygonRestart (PolygonIo.hpp) writes discs.csv even when there are no discs (its header
// only); readPolygonRestart reads it through readDiscsCsv, which refuses a file without discs.
// readPolygonSceneRestart is readPolygonRestart when discs.csv has discs, and otherwise builds
// the scene without discs and restores the rest of the folder the same way: ddaState.csv (time,
// steps, the discs' cumulative energy terms, all zero here), polygons.csv, polygonContacts.csv,
// polygonState.csv. The result continues a run exactly as the uninterrupted run.

#include "dda/polygons/PolygonScene.hpp"

#include <string>
#include <vector>

namespace dda {

//! A PolygonScene from settings and walls with the state of the restart folder dir (written by
//! writePolygonRestart); throws dda::Error / dda::CsvError.
PolygonScene readPolygonSceneRestart(const std::string& dir, const SceneSettings& settings,
                                     const std::vector<Wall>& walls);

} // namespace dda
