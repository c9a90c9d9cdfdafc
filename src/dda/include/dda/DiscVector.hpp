#pragma once
// The discs of a World (World::discs): a std::vector<Disc> whose state may be owed.
//
// The explicit integrator keeps the discs' state (x, y, theta, vx, vy, omega) in its own
// arrays from step to step and writes it into the records of world.discs only when someone
// reads them (an output, the guard's scan, a copy of the World, the coupling), the way
// world.contacts is a ContactVector (Contact.hpp): both are a DeferredVector
// (DeferredVector.hpp), the discs with the policy DiscDeferral below. What a DiscSource owes
// is the state only: the properties (d, rho, fixed, halo, mass, inertia, volume) and the
// loads (extFx, extFy, extTorque) of the records are always current, which records() gives
// without a fill.
//
// Reads and writes are told apart by constness:
//   - a const access (element, iteration, data(), the conversion to const std::vector<Disc>&)
//     fills the state first, once, and keeps the version(): the source still holds what the
//     records now hold, so the integrator goes on from its own arrays;
//   - a non-const access (element, iteration, data(), the conversion to std::vector<Disc>&,
//     assignment, swap, a change of size) fills first and gives the vector a new version():
//     the integrator then re-reads the records, loads included, at its next step. A reference
//     or pointer taken by a non-const access is good for writes until the next step: take a
//     new one after each step (a write through an old one is not seen by the integrator).
//     Read through a const reference (const World&, cbegin) what is only read, so that a
//     read does not cost the integrator a re-read.
// A fill is made under a lock (several threads may read at once); a non-const access is for
// one thread at a time, between steps.

#include "dda/DeferredVector.hpp"
#include "dda/Disc.hpp"

#include <atomic>
#include <cstdint>
#include <vector>

namespace dda {

class DiscSource;
struct DiscDeferral;
using DiscVector = DeferredVector<Disc, DiscSource, DiscDeferral>;

//! What can fill the state of a DiscVector when it is read (DiscVector::defer).
class DiscSource
{
public:
    //! Writes the state (x, y, theta, vx, vy, omega) of the discs it keeps into out.
    virtual void fillDiscs(std::vector<Disc>& out) = 0;
    //! The vector no longer waits on this source (it was assigned or destroyed).
    virtual void discsReleased(const DiscVector* list) = 0;
protected:
    ~DiscSource() = default;
};

//! The DeferredVector policy of the discs: any non-const access is a write the integrator
//! must see; a source owes the state only, never the size; a fill is locked.
struct DiscDeferral
{
    static constexpr bool everyWriteIsChange = true;
    static constexpr bool sizeOwed = false;
    static void fill(std::atomic<DiscSource*>& source, std::vector<Disc>& out);
    static void release(DiscSource* source, const DiscVector* list) { source->discsReleased(list); }
};

} // namespace dda
