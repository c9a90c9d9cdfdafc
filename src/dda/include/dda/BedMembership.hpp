#pragma once
// Which free discs are in the bed and which are in flight (the flight rule of the coupling,
// docs/coupling.md "Grains in flight"). Pure geometry and bookkeeping: no mesh, no fluid.
//
// Frame: the bed normal n (into the fluid) and tangent t of Exposure.hpp; s = p.t, h = p.n.
//
// Clearance. A disc's clearance c_i is how far it would fall along -n before it touches a
// grain of the bed, or the smallest gap to a wall:
//     c_i = min( min_{j in bed, j != i, |s_i - s_j| < r_i + r_j}
//                    h_i - h_j - sqrt((r_i + r_j)^2 - (s_i - s_j)^2),
//                min_walls (distance(centre, wall) - r_i) )
// (+infinity with no such grain or wall). It is the height of the disc's centre above the
// upper envelope of the bed grains dilated by its radius: 0 for a grain resting on the bed,
// in a pocket as on a crest, and small for a grain rolling over a neighbour (its centre stays
// on the dilated envelope), so that losing contact for a few steps changes nothing; negative
// for a grain buried under another.
//
// Rule, per free disc, each time update() is called with the time dt since the last call:
//  - in the bed -> in flight: its clearance exceeds liftOffHeight d_i and it touches no
//    grain of the bed and no wall, continuously for at least liftOffTime (the time above
//    accumulates dt per call in which this holds, and restarts from 0 in a call where it
//    does not);
//  - in flight -> in the bed (it lands): it touches a grain of the bed or a wall (an active
//    contact of world.contacts), or its clearance falls to liftOffHeight d_i or below.
// Fixed discs are always in the bed. Every decision of one call uses the membership of the
// call before (the order of the discs does not matter). initialise() puts a disc that meets
// the height and contact conditions directly in flight (a grain released in the flow).

#include "dda/World.hpp"

#include <cstddef>
#include <utility>
#include <vector>

namespace dda {

struct FlightSettings
{
    double liftOffHeight = 0.5;   //!< clearance threshold as a fraction of the disc's d [-], > 0
    double liftOffTime = 1.0e-3;  //!< time above it before the disc is in flight [s], >= 0
};

//! Throws dda::Error unless liftOffHeight > 0 and liftOffTime >= 0 (both finite).
void checkFlightSettings(const FlightSettings& settings);

class BedMembership
{
public:
    //! Bed normal (nx, ny), normalised here (throws dda::Error for a zero one) and the rule's
    //! settings (checked, see checkFlightSettings).
    BedMembership(double nx, double ny, const FlightSettings& settings);

    //! All discs of world in the bed, then the ones that are clear of the bed and touch
    //! nothing in flight at once.
    void initialise(const World& world);

    //! One application of the rule after a time dt [s] >= 0 (see the file comment).
    //! The disc list must have the size of the last initialise().
    void update(const World& world, double dt);

    //! The same rule with the active contacts given as pairs (i, k) of disc indices (k < 0: a
    //! wall) instead of world.contacts, for a scene whose contacts are held elsewhere (the
    //! ranks that share it out); disc-disc and disc-wall contacts only. Throws dda::Error for
    //! an index outside the discs.
    void update(const World& world, const std::vector<std::pair<int, int>>& touching,
                double dt);

    //! 1 for the discs of the bed (fixed ones included), 0 for those in flight: the mask of
    //! Exposure::update.
    const std::vector<char>& inBed() const { return inBed_; }
    bool inFlight(std::size_t i) const { return !inBed_[i]; }
    int nInFlight() const;

    //! The clearance c_i [m] of the last update/initialise (+infinity: nothing below).
    double clearance(std::size_t i) const { return clearance_[i]; }
    //! How long disc i has met the lift-off conditions while in the bed [s].
    double timeAbove(std::size_t i) const { return timeAbove_[i]; }

    //! For a restart: sets disc i's state (i within the last initialise()'s size).
    void setState(std::size_t i, bool inFlight, double timeAbove);

    //! The same with the clearance [m] as measured elsewhere (another copy's update of the
    //! same disc, as a rank of a shared scene measures its own discs).
    void setState(std::size_t i, bool inFlight, double timeAbove, double clearance);

    //! The state of every disc at once, for a share of a scene's discs (a rank of a shared
    //! scene: its discs' entries of the scene's membership): the next update() is given a
    //! World of inBed.size() discs; the clearances are +infinity until it. Throws dda::Error
    //! when the sizes differ.
    void assign(std::vector<char> inBed, std::vector<double> timeAbove);

    const FlightSettings& settings() const { return settings_; }
    double nx() const { return nx_; }   //!< the unit bed normal
    double ny() const { return ny_; }

private:
    double nx_, ny_;
    FlightSettings settings_;
    std::vector<char> inBed_;
    std::vector<double> clearance_, timeAbove_;

    // work space
    std::vector<char> touches_;
    std::vector<double> cs_, ch_, top_;
    std::vector<std::vector<int>> buckets_;

    //! clearance_ from the discs, walls and inBed_; touches_ cleared
    void measure(const World& world);
    //! touches_ from the active contacts of world.contacts
    void markContacts(const World& world);
    void checkSize(const World& world) const;
    //! The rule's decisions from clearance_ and touches_
    void apply(const World& world, double dt);
    bool clearOfBed(const World& world, std::size_t i) const;
};

} // namespace dda
