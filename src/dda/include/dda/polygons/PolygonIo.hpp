#pragma once
// State of the polygon bodies per write time: <time>/polygons.csv and VTK polygons.
//
// polygons.csv: a header line, then one polygon a line, comma separated:
//   id,x,y,theta,vx,vy,omega,fixed,rho,nVertices,vertices
// SI units, %.17g (a written file reads back exactly); vertices is "x0 y0 x1 y1 ..." in the
// body frame (about the centroid (x, y), before the rotation theta), counter-clockwise.
// read: all columns required but id (if present it must count 0, 1, ...); nVertices must match
// the vertex list; CsvError (file, line, column, value) for anything malformed, dda::Error for
// a polygon that is not convex and counter-clockwise.
// polygonContacts.csv: the polygon contacts with their history, for restarts:
//   i,kind,k,feature,gT,gN,nx,ny,px,py,fN,fT,slipping   (kind 0 polygon, 1 disc, 2 wall)
// A polygon restart folder (writePolygonRestart) holds the disc restart (Restart.hpp: discs,
// disc contacts, time, the scene's cumulative energy terms), polygons.csv, polygonContacts.csv
// and polygonState.csv (cumulative energy terms added to ddaState.csv's on reading: written 0,
// as the World keeps one budget for all bodies); readPolygonRestart continues a run exactly
// as the uninterrupted run.
// VTK: legacy ASCII PolyData, one POLYGON cell per body (vertices in world coordinates), cell
// data velocity [m/s], omega [rad/s], theta [rad], fixed (0/1), id.

#include "dda/PolygonBody.hpp"

#include <string>
#include <vector>

namespace dda {

class World;
struct ContactList;
struct SceneSettings;
struct Wall;

std::vector<PolygonBody> readPolygonsCsv(const std::string& path);
void writePolygonsCsv(const std::string& path, const std::vector<PolygonBody>& polygons);

//! The contacts with a polygon of the list (those of the disc kinds: ContactIo.hpp).
void writePolygonContactsCsv(const std::string& path, const ContactList& contacts);

//! Reads and checks (indices against world, sorted unique keys); throws dda::CsvError.
ContactList readPolygonContactsCsv(const std::string& path, const World& world);

//! Writes the complete state into dir (which must exist); throws dda::Error.
void writePolygonRestart(const std::string& dir, const World& world);

//! A World from settings and walls with the state of dir.
World readPolygonRestart(const std::string& dir, const SceneSettings& settings,
                         const std::vector<Wall>& walls);

//! The polygon part of dir into a world that holds its discs, polygons, disc contacts, time
//! and ddaState.csv's terms: polygonContacts.csv appended to world.contacts, polygonState.csv
//! added to the cumulative energy terms.
void restorePolygonState(const std::string& dir, World& world);

//! Writes the polygons of world; throws dda::Error.
void writePolygonsVtk(const std::string& path, const World& world);
void writePolygonsVtk(const std::string& path, const std::vector<PolygonBody>& polygons, double time);

} // namespace dda
