#pragma once
// The contact pass: broad phase -> narrow phase -> contact law, producing the new contact list
// from the old one (history) and the current state of the bodies. Shared by the integrators.
//
// Stages, in this order:
//   1. candidate pairs (BroadPhase.hpp), sorted by key: the disc kinds, then the polygon kinds
//   2. the contact points of each, from the narrow-phase table by the pair's kind
//      (NarrowPhase.hpp: the disc kinds inline, the polygon kinds through libdda_polygons);
//      points with g_N >= 0 are not contacts
//   3. history: g_T of the same key in the old list (0 for a new contact); old contacts that
//      are gone release their tangential spring energy into friction dissipation (the Coulomb
//      cap takes g_T to 0 with f_N as the pair separates)
//   4. the law (PenaltyCoulombContact.hpp) with the discs' current velocities taken as the
//      step's mean velocity: dg_T = v_t dt, damping with v_n
//   5. the new list, sorted by key, with the forces of this evaluation
//
// ExplicitIntegrator runs the same stages (2 - 5, with the same inline narrow phase and law,
// NarrowPhase.hpp and PenaltyCoulombContact.hpp) in its own loop over a pair list it keeps
// between steps (ExplicitIntegrator.hpp, "Cache"); evaluateContacts is still its start.

#include "dda/BroadPhase.hpp"
#include "dda/Contact.hpp"
#include "dda/ContactLaw.hpp"
#include "dda/PenaltyCoulombContact.hpp"
#include "dda/World.hpp"

#include <vector>

namespace dda {

struct ContactPassResult
{
    //! Over the step [J]: work of the average of the start- and end-of-step tangential forces
    //! over the step's relative tangential displacement, less the change of the springs'
    //! energy, plus the spring energy of contacts that opened. >= 0 up to O(dt^2) per step.
    double frictionDissipation = 0.0;
    //! Over the step [J]: -(f_D,start + f_D,end)/2 (g_N,end - g_N,start); about c v_n^2 dt.
    double dampingDissipation  = 0.0;
    double largestOverlapRatio = 0.0;  //!< disc contacts: max -g_N/min(d_i, d_k) [-]
    double largestPolygonOverlapRatio = 0.0;  //!< contacts with a polygon [-] (World.hpp)
    long   ccdFallbacks = 0;   //!< manifolds of this pass where libccd gave no answer
};

//! The energy the contact law dissipates over one step of dt > 0 [J], split by mechanism.
struct StepDissipation
{
    double friction = 0.0;
    double damping = 0.0;
};

//! Work-consistent budget terms of one contact over a step dt > 0, shared by the disc and the
//! polygon pass (ContactPass.cpp) and the energy-consistent integrators: the forces do the work of the
//! average of their start- and end-of-step values over the step's relative displacement
//! (the work velocity Verlet does), and what the springs do not store is dissipated:
//!     friction  0.5 (f_T,start + f_T,end) v_t dt - kt/2 (g_T,end^2 - g_T,start^2)
//!     damping  -0.5 (f_D,start + f_D,end) (g_N,end - g_N,start),  f_D = f_N + kn g_N
//! A contact that closed in the step has zero start forces and springs, and gNstart its gap
//! at the step's start (>= 0): the part-step before it closed is counted too.
StepDissipation contactStepDissipation(const ContactSettings& law, const ActiveModels& models,
                                       double dt, double vt, double gTstart, double fTstart,
                                       double gNstart, double fDstart, double gNend,
                                       const ContactLawResult& end);

//! A contact that opened in the step (g_N,start < 0 <= g_N,start + dgN): its tangential
//! spring's energy kt/2 g_T^2 goes to friction (the Coulomb cap takes g_T to 0 with f_N as
//! the pair separates), and with damping its damping force's work over the gap's change dgN,
//! with f_D = 0 at the open end. Left out, the damping budget is first order in dt.
StepDissipation openedStepDissipation(const ContactSettings& law, const ActiveModels& models,
                                      double gT, double fN, double gNstart, double dgN);

//! See the file comment. dt = 0 evaluates without history increment or dissipation.
//! next may not alias previous.
ContactPassResult updateContacts(const World& world, const ContactList& previous, double dt,
                                 BroadPhase& broadPhase, std::vector<CandidatePair>& scratch,
                                 ContactList& next);

//! The disc kinds only (previous's disc contacts for history): next gets the disc contacts.
ContactPassResult updateDiscContacts(const World& world, const ContactList& previous, double dt,
                                     BroadPhase& broadPhase, std::vector<CandidatePair>& scratch,
                                     ContactList& next);

//! The polygon kinds only (previous's polygon contacts for history): next gets the contacts
//! with a polygon; *ccdFallbacks (when given) counts the pass's fallbacks.
ContactPassResult updatePolygonContacts(const World& world, const ContactList& previous, double dt,
                                        ContactList& next, long* ccdFallbacks = nullptr);

//! Evaluates world.contacts at the current state (dt = 0, history kept), sets
//! world.contactsCurrent, world.diagnostics (largest overlaps, ccdFallbacks) and the energy
//! state terms.
//! Integrators call it before their first step; an adapter may call it at set-up to report
//! the initial overlap and energy.
void evaluateContacts(World& world);

} // namespace dda
