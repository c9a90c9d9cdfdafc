#pragma once
// A scene of bodies: discs and convex polygons, walls, loads, contact law, contact history,
// time and diagnostics.
// Integrators (Integrator.hpp) advance it; I/O (DiscIo.hpp, ContactIo.hpp, VtkWriter.hpp)
// reads and writes it. Building a World:
//
//     dda::SceneSettings s;            // from constant/ddaProperties
//     s.shape = dda::ParticleShape::sphere;  s.gx = 0;  s.gy = -9.81;
//     s.fluid = dda::Fluid{1000, 1e-6};      // optional: buoyancy
//     s.contact = {1e7, 1e7, 0.5, 0.0};
//     dda::World world(s, dda::readDiscsCsv("constant/discs.csv", defaults), walls);
//
// The constructor validates everything (throws dda::Error naming the entry and value),
// derives mass, inertia and volume of every disc and selects the models the scene uses.
// Polygon bodies (PolygonBody.hpp) are the fourth argument; a scene with polygons needs their
// narrow phase (libdda_polygons, libccd) registered first in the table of NarrowPhase.hpp:
//     dda::registerPolygonContacts();              // dda/polygons/PolygonCollision.hpp
//     dda::World world(s, discs, walls, {dda::rectanglePolygon(...)});
// A scene of discs only never reaches that code or libccd (target dda links no libccd).
// Then
//     dda::evaluateContacts(world);             // ContactPass.hpp: contacts at t = 0
//     world.diagnostics.largestOverlapRatio     // reject a start that overlaps too much
//     dda::ExplicitIntegrator integrator;       // or EnergyConsistentIntegrator
//     for (...) { set disc.extFx/extFy/extTorque; integrator.step(world, deltaT); }
//     world.energy.total(), world.energy.*      // EnergyBudget.hpp; EnergyLog.hpp writes it
//     dda::writeRestart(timeDir, world);        // Restart.hpp; readRestart to continue
//     dda::writeVtk(file, world);               // VtkWriter.hpp, with writeVtkSeries

#include "dda/Contact.hpp"
#include "dda/ContactLaw.hpp"
#include "dda/Disc.hpp"
#include "dda/DiscVector.hpp"
#include "dda/EnergyBudget.hpp"
#include "dda/Fluid.hpp"
#include "dda/ParticleShape.hpp"
#include "dda/PolygonBody.hpp"
#include "dda/Wall.hpp"

#include <cmath>
#include <optional>
#include <vector>

namespace dda {

//! How candidate pairs are found (BroadPhase.hpp).
enum class BroadPhaseKind
{
    allPairs,  //!< every pair: for a handful of discs
    cellGrid   //!< hashed uniform grid, O(N) per step
};

//! A periodic direction along x: a disc whose centre leaves [origin, origin + length)
//! re-enters at the other end (x wrapped by -+length; velocity, spin and contacts kept), and a
//! pair of discs is seen through its nearest image: the x distance of the pair is
//! dx - length round(dx/length) (the minimum-image convention). That is the nearest image
//! whenever length > 2 (1 + broadPhaseMargin) d_max, which World checks. Walls are not
//! periodic (a wall meant to serve both ends spans the period).
struct Period
{
    double origin = 0.0;   //!< x0 [m]: the upstream end
    double length = 0.0;   //!< L [m] > 0
};

//! The x distance dx [m] of a pair to its nearest image in a period L [m]: in [-L/2, L/2].
//! One formula for every pass, so that they agree to the bit.
inline double nearestImage(double dx, double L) { return dx - L*std::nearbyint(dx/L); }

struct SceneSettings
{
    ParticleShape shape = ParticleShape::sphere;  //!< sets mass, inertia, volume
    double gx = 0.0;                              //!< gravity [m/s^2]
    double gy = -9.81;                            //!< gravity [m/s^2]
    std::optional<Fluid> fluid;                   //!< buoyancy (and later fluid forces) when set
    ContactSettings contact;

    //! Scenes with at most this many discs use all pairs instead of the cell grid.
    int allPairsMaxDiscs = 8;
    //! Broad-phase margin as a fraction of the largest diameter [-] (cell size = (1+m) d_max).
    double broadPhaseMargin = 0.1;
    //! Periodic along x when set (Period above).
    std::optional<Period> period;
};

//! Which models are built: decided once, at set-up, from the scene.
struct ActiveModels
{
    bool walls     = false;  //!< any wall: disc-wall pass
    bool friction  = false;  //!< kt > 0 and mu > 0: tangential springs
    bool damping   = false;  //!< normalDamping > 0
    bool buoyancy  = false;  //!< a fluid is given
    BroadPhaseKind broadPhase = BroadPhaseKind::cellGrid;  //!< by discs + polygons
};

//! Diagnostics of the last step.
struct StepDiagnostics
{
    double largestOverlapRatio = 0.0;  //!< max over disc contacts of -g_N / min(d_i, d_k) [-]
    //! max over contacts with a polygon of -g_N / the smaller size (2 R or d) [-]
    double largestPolygonOverlapRatio = 0.0;
    long   steps = 0;                  //!< steps taken since set-up / restart
    //! polygon manifolds where libccd gave no direction (the full separating-axis search
    //! was used, PolygonCollision.hpp), since set-up
    long   ccdFallbacks = 0;
};

class World
{
public:
    //! Validates and sets up (every polygon's mass properties from settings.shape). Throws
    //! dda::Error on bad settings, discs, walls or polygons, on a period with polygons (the
    //! polygon contacts take no periodic images) and on polygons without their narrow phase
    //! registered (see above).
    World(const SceneSettings& settings, std::vector<Disc> discs, std::vector<Wall> walls = {},
          std::vector<PolygonBody> polygons = {});

    // --- scene -------------------------------------------------------------------------
    SceneSettings      settings;
    ActiveModels       models;
    //! the discs; after an explicit step their state is written when first read (DiscVector.hpp:
    //! read through a const reference what is only read)
    DiscVector         discs;
    std::vector<Wall>  walls;
    std::vector<PolygonBody> polygons;

    // --- state besides the discs ---------------------------------------------------------
    //! active contacts with history, sorted (disc pairs first); after an explicit step the
    //! records are written when first read (ContactVector, Contact.hpp)
    ContactList contacts;
    bool   contactsCurrent = false;  //!< contacts (incl. forces) evaluated at the current state
    double time = 0.0;          //!< [s]

    // --- diagnostics ---------------------------------------------------------------------
    EnergyBudget    energy;      //!< updated every step (and by updateEnergy())
    StepDiagnostics diagnostics;

    // --- derived ---------------------------------------------------------------------------
    double largestDiameter = 0.0;  //!< of the discs [m]
    double smallestFreeMass = 0.0; //!< of the discs [kg]; 0 when no disc is free
    double smallestFreePolygonMass = 0.0;  //!< [kg]; 0 when no polygon is free

    //! Effective gravity force on disc i: (m - rho_f V) g [N]; zero for fixed discs.
    double weightX(const Disc& disc) const;
    double weightY(const Disc& disc) const;
    //! The same for a polygon: (m - rho_f V) g [N]; zero for fixed polygons.
    double weightX(const PolygonBody& p) const;
    double weightY(const PolygonBody& p) const;

    //! The x distance dx = x_k - x_i of a pair [m] as the pair sees it: its nearest image
    //! when the scene is periodic, dx otherwise.
    double imageDx(double dx) const
    {
        return settings.period ? nearestImage(dx, settings.period->length) : dx;
    }

    //! Moves every disc whose centre has left [x0, x0 + L) back into it (by a whole number
    //! of periods; fixed discs too), keeping its velocity, spin and contacts. The weight's
    //! potential changes by -w_x s for a shift s: the same amount is counted as external
    //! work (the periodic ends feed the scene what gravity along x takes out of it), so the
    //! energy budget's total stays the same. Returns the number of discs moved; nothing to do
    //! when the scene is not periodic.
    int wrapIntoPeriod();

    //! Recomputes the state terms of the energy budget (kinetic, gravitational, elastic)
    //! from the bodies and the contact list. The cumulative terms are left alone.
    void updateEnergy();

    //! Clears the cumulative terms of the energy budget (dissipation, external work).
    void resetEnergyAccumulators();
};

} // namespace dda
