#pragma once
// A rigid convex polygon: Shi's DDA blocks next to the library's discs. Plain data;
// the World (World.hpp) owns them in World::polygons, and a polygon's index there is its id.
//
// Geometry: vertices counter-clockwise, at least 3, strictly convex, stored in the body frame
// about the centroid; the world position of vertex j is  x + R(theta) local[j].
// Mass properties from the geometry (area A, polar second moment of area J about the
// centroid) and ParticleShape (physics.md, "Grain shape in a 2D model"):
//   cylinder: a prism of unit depth:  V = A [m^2 per m],  m = rho A,  I = rho J
//   sphere  : the rule the discs use, applied to the disc of the same area, d_eq = sqrt(4A/pi):
//             V = (2/3) d_eq A (= pi d_eq^3/6, the sphere of the same cross-section),
//             m = rho V, I = (4/5) m J/A (the radius of gyration squared is 4/5 of the prism's,
//             as I = m d^2/10 for a sphere is 4/5 of m d^2/8 for a disc).
// Sign conventions as Disc.hpp: x right, y up, angles counter-clockwise.

#include "dda/ParticleShape.hpp"

#include <vector>

namespace dda {

//! A point or vector of the plane [m] (a plain struct: no Eigen fixed-size types in headers).
struct Point2 { double x = 0.0, y = 0.0; };

struct PolygonBody
{
    // --- state ------------------------------------------------------------------------
    double x     = 0.0;  //!< centroid [m]
    double y     = 0.0;  //!< centroid [m]
    double theta = 0.0;  //!< rotation of the body frame [rad], ccw (accumulated)
    double vx    = 0.0;  //!< centroid velocity [m/s]
    double vy    = 0.0;  //!< [m/s]
    double omega = 0.0;  //!< [rad/s], ccw

    // --- properties -------------------------------------------------------------------
    std::vector<Point2> local;  //!< vertices in the body frame about the centroid [m], ccw
    double rho   = 2650.0;      //!< density [kg/m^3]
    bool   fixed = false;       //!< fixed polygons never move

    // --- derived (computeMassProperties) ----------------------------------------------
    double area    = 0.0;  //!< [m^2]
    double volume  = 0.0;  //!< [m^3] (sphere) or [m^2] (cylinder)
    double mass    = 0.0;  //!< [kg] or [kg/m]
    double inertia = 0.0;  //!< about the centroid [kg m^2] or [kg m^2/m]
    double boundingRadius = 0.0;  //!< largest centroid-vertex distance [m]

    // --- external loads, constant over a step -------------------------------------------
    double extFx = 0.0, extFy = 0.0;  //!< [N] (or [N/m])
    double extTorque = 0.0;           //!< [N m] (or [N m/m]), ccw

    std::size_t size() const { return local.size(); }

    //! World position of vertex j [m].
    Point2 vertex(std::size_t j) const;

    //! All vertices in world coordinates (ccw) [m]; out is overwritten.
    void worldVertices(std::vector<Point2>& out) const;
};

//! A polygon from its vertices in world coordinates (ccw; e.g. the ddaProperties entry
//! `vertices ((0 0) (0.01 0) (0.01 0.01) (0 0.01))`): centroid -> (x, y), theta = 0.
//! Throws dda::Error (fewer than 3 vertices, not finite, clockwise, not strictly convex,
//! rho <= 0).
PolygonBody makePolygon(const std::vector<Point2>& worldVertices, double rho, bool fixed);

//! A polygon from body-frame vertices and a pose (the polygons.csv form). Vertices whose
//! centroid is off the origin by more than 1e-9 of the size are recentred (x, y move with
//! them); below that they are taken as centred, so that a written file reads back exactly.
PolygonBody polygonFromBodyFrame(const std::vector<Point2>& local, double x, double y,
                                 double theta, double rho, bool fixed);

//! A regular n-gon of circumradius R [m], centred at (x, y), one vertex at angle phase [rad].
PolygonBody regularPolygon(int n, double R, double x, double y, double rho, bool fixed,
                           double phase = 0.0);

//! An axis-aligned rectangle of width w and height h [m], centred at (x, y).
PolygonBody rectanglePolygon(double w, double h, double x, double y, double rho, bool fixed);

//! Fills area, volume, mass, inertia, boundingRadius from local, rho and shape; validates
//! (throws dda::Error with who as the prefix of the message).
void computeMassProperties(PolygonBody& p, ParticleShape shape, const char* who = "dda::PolygonBody");

} // namespace dda
