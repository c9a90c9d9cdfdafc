// The polygon tests build Worlds with polygons: the polygon narrow phase goes into the table of
// NarrowPhase.hpp before any test runs.
#include "dda/polygons/PolygonCollision.hpp"

namespace {

const bool registered = (dda::registerPolygonContacts(), true);

} // namespace
