#pragma once
// Active contacts and their history (physics.md, "Contact"; ContactLaw.hpp for the law).
//
// A Contact is one contact point of a pair of bodies, keyed by (body i, body or wall k,
// feature): disc pairs have one point (feature 0), a polygon pair one or two (Shi's
// vertex-to-edge springs, PolygonCollision.hpp for the feature ids). A Contact is created when
// its point first overlaps (g_N < 0) and dropped as soon as it separates (g_N >= 0). Its
// tangential spring g_T persists across steps and is written to and read from a restart file
// (ContactIo.hpp, PolygonIo.hpp). The record also keeps the forces of its last evaluation, so
// that the state "bodies + contacts" is a complete restart state.

#include "dda/DeferredVector.hpp"

#include <atomic>
#include <cstdint>
#include <utility>
#include <vector>

namespace dda {

//! The shapes of a pair: which arrays of the World i and k index, and which narrow phase
//! (NarrowPhase.hpp, the table by shape pair) gives its contact points. A pair with a polygon
//! is owned by the polygon (i).
enum class ContactKind : std::uint8_t
{
    discDisc       = 0,  //!< i, k: discs, k > i
    discWall       = 1,  //!< i: disc, k: wall
    polygonPolygon = 2,  //!< i, k: polygons, k > i
    polygonDisc    = 3,  //!< i: polygon, k: disc
    polygonWall    = 4   //!< i: polygon, k: wall
};
constexpr int contactKinds = 5;

//! True for the kinds whose body i is a polygon.
inline bool polygonKind(ContactKind kind) { return kind >= ContactKind::polygonPolygon; }

struct Contact
{
    // --- key: (i, kind, k, feature) ---------------------------------------------------
    int  i    = 0;      //!< body index (disc, or polygon for the polygon kinds)
    int  k    = 0;      //!< body index (> i for pairs of one shape) or wall index
    bool wall = false;  //!< k is a wall (discWall, polygonWall)
    ContactKind kind = ContactKind::discDisc;
    bool slipping = false;        //!< Coulomb cap active at the last evaluation
    std::uint32_t feature = 0;    //!< contact point of the pair (0 for disc pairs)

    // --- history ----------------------------------------------------------------------
    double gT = 0.0;    //!< tangential spring elongation along t [m]

    // --- last evaluation (at the end of the last step) --------------------------------
    double gN = 0.0;            //!< gap [m], < 0 while active
    double nx = 0.0, ny = 1.0;  //!< unit normal from i to k (to the closest wall point)
    double li = 0.0;            //!< disc pairs: lever arm, centre of i to contact point [m]
    double lk = 0.0;            //!< disc pairs: the same for k [m] (0 for walls)
    double px = 0.0, py = 0.0;  //!< polygon kinds: contact point [m] (middle of the overlap);
                                //!< a disc pair's point is x_i + l_i n
    double fN = 0.0;            //!< normal force [N], compression positive (incl. damping)
    double fT = 0.0;            //!< tangential force on i along t = (-ny, nx) [N]

    //! (a disc contact's wall flag decides its key, so that a record written by the disc
    //! code is keyed the same whether or not it also set kind)
    std::uint64_t key() const { return polygonKind(kind) ? makeKey(i, k, kind) : makeKey(i, k, wall); }

    //! Disc contacts sort by (i, wall, k): disc-disc pairs of i first, then its walls.
    static std::uint64_t makeKey(int i, int k, bool wall)
    {
        return (std::uint64_t(std::uint32_t(i)) << 32)
             | (std::uint64_t(wall ? 1u : 0u) << 31)
             | std::uint64_t(std::uint32_t(k) & 0x7fffffffu);
    }

    //! Every contact: the disc kinds as above, then the polygon kinds by (i, kind, k), so that
    //! a list holds its disc contacts first (the top bit) and a disc scene's keys are those of
    //! the disc kinds. Ties (the points of one pair) are ordered by feature.
    static std::uint64_t makeKey(int i, int k, ContactKind kind)
    {
        if (!polygonKind(kind)) return makeKey(i, k, kind == ContactKind::discWall);
        return (std::uint64_t(1) << 63)
             | (std::uint64_t(std::uint32_t(i) & 0x7fffffffu) << 32)
             | (std::uint64_t(std::uint8_t(kind) - 2u) << 29)
             | std::uint64_t(std::uint32_t(k) & 0x1fffffffu);
    }

    //! The list's order: by key, then feature.
    bool operator<(const Contact& o) const
    {
        const std::uint64_t a = key(), b = o.key();
        return a != b ? a < b : feature < o.feature;
    }
    bool sameKey(const Contact& o) const { return key() == o.key() && feature == o.feature; }
};

class ContactSource;
struct ContactDeferral;
//! A std::vector<Contact> whose content may be owed by a ContactSource (DeferredVector.hpp):
//! every access fills it first (once), size() and empty() included, so a reader sees the
//! contacts of the last evaluation however they are kept. Element access and iteration fill
//! it; assignment, swap and the changes of size (clear, resize, push_back, insert, erase, a
//! non-const std::vector reference) also give it a new version(), by which an integrator
//! sees that the list is no longer the one it left.
//! A fill happens on the reading thread: read a deferred list from one thread at a time.
using ContactVector = DeferredVector<Contact, ContactSource, ContactDeferral>;

//! What can fill a ContactVector when it is read (ContactVector::defer): the explicit
//! integrator keeps the contacts of its last step in its pair list and writes the records of
//! world.contacts only when someone reads them.
class ContactSource
{
public:
    //! Writes the contacts the vector stands for into out (sorted), replacing its content.
    virtual void fillContacts(std::vector<Contact>& out) = 0;
    //! The vector no longer waits on this source (it was assigned or destroyed).
    virtual void contactsReleased(const ContactVector* list) = 0;
protected:
    ~ContactSource() = default;
};

//! The DeferredVector policy of the contacts: a fill may change the size; a write to a
//! contact's record is not a change the integrator must see; a fill is not locked.
struct ContactDeferral
{
    static constexpr bool everyWriteIsChange = false;
    static constexpr bool sizeOwed = true;
    static void fill(std::atomic<ContactSource*>& source, std::vector<Contact>& out)
    {
        ContactSource* s = source.load(std::memory_order_relaxed);
        if (!s) return;
        source.store(nullptr, std::memory_order_relaxed);
        s->fillContacts(out);
    }
    static void release(ContactSource* source, const ContactVector* list) { source->contactsReleased(list); }
};

//! The active contacts, sorted (Contact::operator<): deterministic order, so forces sum in the
//! same order after a restart. The disc contacts come first, then those with a polygon.
struct ContactList
{
    ContactVector contacts;

    //! The disc contact with this key, or nullptr.
    const Contact* find(int i, int k, bool wall) const;
    Contact*       find(int i, int k, bool wall);

    //! Index of the first contact with a polygon (size() when there is none).
    std::size_t polygonBegin() const;

    //! True when disc has a contact (with a disc, a wall or a polygon).
    bool touchesDisc(int disc) const;

    std::size_t size() const { return contacts.size(); }
    bool empty() const { return contacts.empty(); }
    void clear() { contacts.clear(); }
};

} // namespace dda
