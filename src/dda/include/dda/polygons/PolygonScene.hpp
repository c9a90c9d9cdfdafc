#pragma once
// A scene with convex polygon bodies: a World (discs, walls, settings, disc-disc and
// disc-wall contacts, time, the discs' energy) and, next to it, the polygons and their
// contacts. Nothing of it is in the World or its integrators: a scene of discs only is a plain
// World with ExplicitIntegrator / EnergyConsistentIntegrator and never reaches this code or
// libccd (target dda links no libccd; PolygonLibraryTest checks both).
//
//     dda::PolygonScene scene(settings, discs, walls,
//                             {dda::rectanglePolygon(0.01, 0.01, 0, 0.005, 2650, false)});
//     dda::PolygonExplicitIntegrator verlet;           // PolygonIntegrator.hpp
//     for (...) verlet.step(scene, dt);
//     scene.energy().total();                          // discs + polygons
//
// Polygon contacts (PolygonCollision.hpp for the geometry) follow ContactLaw.hpp with the
// same settings: one penalty spring kn and one tangential spring kt per contact point (Shi's
// vertex-to-edge springs; a face resting on a face has two points), the Coulomb cap, optional
// normal damping with m_eff = m_i m_k/(m_i + m_k) of the two bodies' masses. The tangential
// elongation g_T is kept per contact point under the key (i, kind, k, feature).

#include "dda/EnergyBudget.hpp"
#include "dda/World.hpp"
#include "dda/polygons/PolygonBody.hpp"

#include <cstdint>
#include <vector>

namespace dda {

enum class PolygonContactKind : std::uint8_t
{
    polygonPolygon = 0,  //!< k: polygon index > i
    polygonDisc    = 1,  //!< k: disc index in world.discs
    polygonWall    = 2   //!< k: wall index in world.walls
};

struct PolygonContact
{
    // --- key (i, kind, k, feature) ------------------------------------------------------
    int i = 0;                       //!< polygon index
    int k = 0;                       //!< polygon, disc or wall index (kind)
    PolygonContactKind kind = PolygonContactKind::polygonPolygon;
    std::uint32_t feature = 0;       //!< manifold point id (PolygonCollision.hpp)

    // --- history ----------------------------------------------------------------------
    double gT = 0.0;                 //!< tangential spring elongation along t [m]

    // --- last evaluation ----------------------------------------------------------------
    double gN = 0.0;                 //!< gap [m], < 0
    double nx = 0.0, ny = 1.0;       //!< unit normal from i to k
    double px = 0.0, py = 0.0;       //!< contact point [m] (middle of the overlap)
    double fN = 0.0;                 //!< normal force [N], compression positive
    double fT = 0.0;                 //!< tangential force on i along t = (-ny, nx) [N]
    bool   slipping = false;

    bool operator<(const PolygonContact& o) const
    {
        if (i != o.i) return i < o.i;
        if (kind != o.kind) return kind < o.kind;
        if (k != o.k) return k < o.k;
        return feature < o.feature;
    }
    bool sameKey(const PolygonContact& o) const
    {
        return i == o.i && kind == o.kind && k == o.k && feature == o.feature;
    }
};

//! Active polygon contacts, sorted by key.
struct PolygonContactList
{
    std::vector<PolygonContact> contacts;
    std::size_t size() const { return contacts.size(); }
    bool empty() const { return contacts.empty(); }
};

class PolygonScene
{
public:
    //! Validates and sets up (the World as its constructor does; every polygon's mass
    //! properties from settings.shape). Throws dda::Error naming the polygon.
    PolygonScene(const SceneSettings& settings, std::vector<Disc> discs, std::vector<Wall> walls,
                 std::vector<PolygonBody> polygons);

    World world;                          //!< discs, walls, settings, time, disc contacts
    std::vector<PolygonBody> polygons;
    PolygonContactList contacts;          //!< polygon-polygon, -disc, -wall contacts
    bool contactsCurrent = false;

    //! Polygons' kinetic and gravitational energy, polygon contacts' elastic energy and the
    //! cumulative terms of polygon contacts (EnergyBudget.hpp conventions).
    EnergyBudget polygonEnergy;
    double largestPolygonOverlapRatio = 0.0;  //!< max -g_N / size of the smaller body [-]
    long   ccdFallbacks = 0;   //!< manifolds where libccd gave no direction (full SAT used)

    //! world.energy + polygonEnergy, term by term.
    EnergyBudget energy() const;

    double weightX(const PolygonBody& p) const;  //!< (m - rho_f V) g_x [N]; 0 when fixed
    double weightY(const PolygonBody& p) const;

    //! Recomputes the state terms of world.energy and polygonEnergy.
    void updateEnergy();

    double smallestFreePolygonMass = 0.0;  //!< [kg]; 0 when no polygon is free

    //! Broad phase of the polygon contacts (PolygonBroadPhase.hpp): the rule of the discs'
    //! (World.cpp), allPairs for at most settings.allPairsMaxDiscs polygons and discs in all,
    //! else cellGrid.
    BroadPhaseKind polygonBroadPhase = BroadPhaseKind::cellGrid;
};

//! Result of a polygon contact pass (as ContactPassResult).
struct PolygonContactPassResult
{
    double frictionDissipation = 0.0;  //!< [J]
    double dampingDissipation  = 0.0;  //!< [J]
    double largestOverlapRatio = 0.0;  //!< [-]
};

//! The polygon contacts of the current state, with history from previous, the bodies' current
//! velocities taken as the step's mean (as ContactPass.hpp). dt = 0: no history increment.
//! Candidates: bounding circles (inflated by broadPhaseMargin of the largest size) that
//! overlap, from PolygonBroadPhase's cell grid (O(N)), or allPolygonPairs when
//! scene.polygonBroadPhase says allPairs; walls: every wall within reach of each polygon.
PolygonContactPassResult updatePolygonContacts(const PolygonScene& scene,
                                               const PolygonContactList& previous, double dt,
                                               PolygonContactList& next, long* ccdFallbacks = nullptr);

//! Evaluates disc and polygon contacts at the current state (dt = 0), sets contactsCurrent
//! (of the scene and of its world) and the energy state terms.
void evaluateContacts(PolygonScene& scene);

} // namespace dda
