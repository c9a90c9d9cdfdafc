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

class ContactVector;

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

//! A std::vector<Contact> whose content may be owed by a ContactSource: every access fills
//! it first (once), so a reader sees the contacts of the last evaluation however they are
//! kept. Element access and iteration fill it; assignment, swap and the changes of size
//! (clear, resize, push_back, insert, erase, a non-const std::vector reference) also give it
//! a new version(), by which an integrator sees that the list is no longer the one it left.
//! A fill happens on the reading thread: read a deferred list from one thread at a time.
class ContactVector
{
public:
    using value_type = Contact;
    using iterator = std::vector<Contact>::iterator;
    using const_iterator = std::vector<Contact>::const_iterator;
    using size_type = std::size_t;

    ContactVector() = default;
    ContactVector(std::vector<Contact> v) : v_(std::move(v)) {}
    ContactVector(const ContactVector& o) : v_(o.vec()) {}
    ContactVector(ContactVector&& o) : v_(std::move(o.vec_())) { o.touch(); }
    ContactVector& operator=(const ContactVector& o)
    {
        if (this != &o) { const std::vector<Contact>& v = o.vec(); release(); v_ = v; touch(); }
        return *this;
    }
    ContactVector& operator=(ContactVector&& o)
    {
        if (this != &o) { std::vector<Contact>& v = o.vec_(); release(); v_ = std::move(v); touch(); o.touch(); }
        return *this;
    }
    ContactVector& operator=(std::vector<Contact> v) { release(); v_ = std::move(v); touch(); return *this; }
    ~ContactVector() { release(); }

    // --- the contacts (filled first when deferred) ------------------------------------
    const std::vector<Contact>& vec() const { fill(); return v_; }
    operator const std::vector<Contact>&() const { return vec(); }
    //! for changes of any kind: a new version
    operator std::vector<Contact>&() { touch(); return vec_(); }

    std::size_t size() const { return vec().size(); }
    bool empty() const { return vec().empty(); }
    const Contact& operator[](std::size_t q) const { return vec()[q]; }
    Contact& operator[](std::size_t q) { return vec_()[q]; }
    const Contact& at(std::size_t q) const { return vec().at(q); }
    Contact& at(std::size_t q) { return vec_().at(q); }
    const Contact& front() const { return vec().front(); }
    Contact& front() { return vec_().front(); }
    const Contact& back() const { return vec().back(); }
    Contact& back() { return vec_().back(); }
    const Contact* data() const { return vec().data(); }
    Contact* data() { return vec_().data(); }
    const_iterator begin() const { return vec().begin(); }
    const_iterator end() const { return vec().end(); }
    iterator begin() { return vec_().begin(); }
    iterator end() { return vec_().end(); }
    std::size_t capacity() const { return v_.capacity(); }

    void clear() { release(); v_.clear(); touch(); }
    void reserve(std::size_t n) { vec_().reserve(n); }
    void resize(std::size_t n) { vec_().resize(n); touch(); }
    void push_back(const Contact& c) { vec_().push_back(c); touch(); }
    template<class... Args>
    Contact& emplace_back(Args&&... args)
    {
        Contact& c = vec_().emplace_back(std::forward<Args>(args)...);
        touch();
        return c;
    }
    void pop_back() { vec_().pop_back(); touch(); }
    iterator insert(const_iterator at, const Contact& c)
    {
        const auto offset = at - v_.cbegin();
        vec_();
        touch();
        return v_.insert(v_.begin() + offset, c);
    }
    template<class It>
    iterator insert(const_iterator at, It first, It last)
    {
        const auto offset = at - v_.cbegin();
        vec_();
        touch();
        return v_.insert(v_.begin() + offset, first, last);
    }
    iterator erase(const_iterator first, const_iterator last)
    {
        const auto a = first - v_.cbegin(), b = last - v_.cbegin();
        vec_();
        touch();
        return v_.erase(v_.begin() + a, v_.begin() + b);
    }
    void swap(ContactVector& o) { vec_().swap(o.vec_()); touch(); o.touch(); }
    void swap(std::vector<Contact>& v) { vec_().swap(v); touch(); }

    // --- deferred content ---------------------------------------------------------------
    //! From now on the content is what source fills, at the first access.
    void defer(ContactSource* source)
    {
        if (source_ != source) release();
        source_ = source;
        touch();
    }
    //! Fills it now when deferred.
    void materialise() const { fill(); }
    ContactSource* deferredTo() const { return source_; }
    //! Changes when the list is assigned, swapped, resized or deferred; unique across lists.
    std::uint64_t version() const { return version_; }

private:
    void fill() const
    {
        if (!source_) return;
        ContactSource* s = source_;
        source_ = nullptr;
        s->fillContacts(v_);
    }
    std::vector<Contact>& vec_() { fill(); return v_; }
    void release()
    {
        if (!source_) return;
        ContactSource* s = source_;
        source_ = nullptr;
        s->contactsReleased(this);
    }
    void touch() { version_ = nextVersion(); }
    static std::uint64_t nextVersion();

    mutable std::vector<Contact> v_;
    mutable ContactSource* source_ = nullptr;
    std::uint64_t version_ = nextVersion();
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
