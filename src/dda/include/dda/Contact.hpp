#pragma once
// Active contacts and their history (physics.md, "Contact"; ContactLaw.hpp for the law).
//
// A Contact is created when a pair first overlaps (g_N < 0) and dropped as soon as it
// separates (g_N >= 0). Its tangential spring g_T persists across steps and is written to
// and read from a restart file (ContactIo.hpp). The record also keeps the forces of its last
// evaluation, so that the state "discs + contacts" is a complete restart state.

#include <cstdint>
#include <vector>

namespace dda {

struct Contact
{
    // --- key: (i, wall, k) ------------------------------------------------------------
    int  i    = 0;      //!< disc index
    int  k    = 0;      //!< disc index (> i) or, when wall, wall index
    bool wall = false;  //!< k is a wall

    // --- history ----------------------------------------------------------------------
    double gT = 0.0;    //!< tangential spring elongation along t [m]

    // --- last evaluation (at the end of the last step) --------------------------------
    double gN = 0.0;            //!< gap [m], < 0 while active
    double nx = 0.0, ny = 1.0;  //!< unit normal from i to k (to the closest wall point)
    double li = 0.0;            //!< lever arm, centre of i to contact point [m]
    double lk = 0.0;            //!< lever arm, centre of k to contact point [m] (0 for walls)
    double fN = 0.0;            //!< normal force [N], compression positive (incl. damping)
    double fT = 0.0;            //!< tangential force on i along t = (-ny, nx) [N]
    bool   slipping = false;    //!< Coulomb cap active at the last evaluation

    std::uint64_t key() const { return makeKey(i, k, wall); }

    //! Contacts sort by (i, wall, k): disc-disc pairs of i first, then its walls.
    static std::uint64_t makeKey(int i, int k, bool wall)
    {
        return (std::uint64_t(std::uint32_t(i)) << 32)
             | (std::uint64_t(wall ? 1u : 0u) << 31)
             | std::uint64_t(std::uint32_t(k) & 0x7fffffffu);
    }
};

//! The active contacts, sorted by key (deterministic order, so forces sum in the same order
//! after a restart).
struct ContactList
{
    std::vector<Contact> contacts;

    //! The contact with this key, or nullptr.
    const Contact* find(int i, int k, bool wall) const;
    Contact*       find(int i, int k, bool wall);

    std::size_t size() const { return contacts.size(); }
    bool empty() const { return contacts.empty(); }
    void clear() { contacts.clear(); }
};

} // namespace dda
