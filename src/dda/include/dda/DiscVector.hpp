#pragma once
// The discs of a World (World::discs): a std::vector<Disc> whose state may be owed.
//
// The explicit integrator keeps the discs' state (x, y, theta, vx, vy, omega) in its own
// arrays from step to step and writes it into the records of world.discs only when someone
// reads them (an output, the guard's scan, a copy of the World, the coupling), the way
// world.contacts is a ContactVector (Contact.hpp). What a DiscSource owes is the state only:
// the properties (d, rho, fixed, halo, mass, inertia, volume) and the loads (extFx, extFy,
// extTorque) of the records are always current, which records() gives without a fill.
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

#include "dda/Disc.hpp"

#include <atomic>
#include <cstdint>
#include <initializer_list>
#include <utility>
#include <vector>

namespace dda {

class DiscVector;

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

class DiscVector
{
public:
    using value_type = Disc;
    using iterator = std::vector<Disc>::iterator;
    using const_iterator = std::vector<Disc>::const_iterator;
    using size_type = std::size_t;

    DiscVector() = default;
    DiscVector(std::vector<Disc> v) : v_(std::move(v)) {}
    DiscVector(std::initializer_list<Disc> v) : v_(v) {}
    DiscVector(const DiscVector& o) : v_(o.vec()) {}
    DiscVector(DiscVector&& o) : v_(std::move(o.mut())) { o.touch(); }
    DiscVector& operator=(const DiscVector& o)
    {
        if (this != &o) { const std::vector<Disc>& v = o.vec(); release(); v_ = v; touch(); }
        return *this;
    }
    DiscVector& operator=(DiscVector&& o)
    {
        if (this != &o) { std::vector<Disc>& v = o.mut(); release(); v_ = std::move(v); touch(); o.touch(); }
        return *this;
    }
    DiscVector& operator=(std::vector<Disc> v) { release(); v_ = std::move(v); touch(); return *this; }
    DiscVector& operator=(std::initializer_list<Disc> v) { release(); v_ = v; touch(); return *this; }
    ~DiscVector() { release(); }

    // --- reading: the state filled first ---------------------------------------------
    const std::vector<Disc>& vec() const { fill(); return v_; }
    operator const std::vector<Disc>&() const { return vec(); }
    const Disc& operator[](std::size_t a) const { return vec()[a]; }
    const Disc& at(std::size_t a) const { return vec().at(a); }
    const Disc& front() const { return vec().front(); }
    const Disc& back() const { return vec().back(); }
    const Disc* data() const { return vec().data(); }
    const_iterator begin() const { return vec().begin(); }
    const_iterator end() const { return vec().end(); }
    const_iterator cbegin() const { return vec().cbegin(); }
    const_iterator cend() const { return vec().cend(); }
    //! (never owed)
    std::size_t size() const { return v_.size(); }
    bool empty() const { return v_.empty(); }
    std::size_t capacity() const { return v_.capacity(); }

    // --- writing: filled first, then a new version ------------------------------------
    operator std::vector<Disc>&() { return mut(); }
    //! (the same, by name: for a template that deduces std::vector<Body>)
    std::vector<Disc>& edit() { return mut(); }
    Disc& operator[](std::size_t a) { return mut()[a]; }
    Disc& at(std::size_t a) { return mut().at(a); }
    Disc& front() { return mut().front(); }
    Disc& back() { return mut().back(); }
    Disc* data() { return mut().data(); }
    iterator begin() { return mut().begin(); }
    iterator end() { return mut().end(); }
    void clear() { release(); v_.clear(); touch(); }
    void reserve(std::size_t n) { mut().reserve(n); }
    void resize(std::size_t n) { mut().resize(n); }
    void resize(std::size_t n, const Disc& d) { mut().resize(n, d); }
    void push_back(const Disc& d) { mut().push_back(d); }
    template<class... Args>
    Disc& emplace_back(Args&&... args) { return mut().emplace_back(std::forward<Args>(args)...); }
    void pop_back() { mut().pop_back(); }
    iterator insert(const_iterator at, const Disc& d)
    {
        const auto offset = at - v_.cbegin();
        std::vector<Disc>& v = mut();
        return v.insert(v.begin() + offset, d);
    }
    template<class It>
    iterator insert(const_iterator at, It first, It last)
    {
        const auto offset = at - v_.cbegin();
        std::vector<Disc>& v = mut();
        return v.insert(v.begin() + offset, first, last);
    }
    iterator erase(const_iterator at)
    {
        const auto offset = at - v_.cbegin();
        std::vector<Disc>& v = mut();
        return v.erase(v.begin() + offset);
    }
    iterator erase(const_iterator first, const_iterator last)
    {
        const auto a = first - v_.cbegin(), b = last - v_.cbegin();
        std::vector<Disc>& v = mut();
        return v.erase(v.begin() + a, v.begin() + b);
    }
    void swap(DiscVector& o) { mut().swap(o.mut()); }
    void swap(std::vector<Disc>& v) { mut().swap(v); }

    // --- deferred state ---------------------------------------------------------------
    //! The records as stored, not filled: properties and loads current, the state
    //! (x, y, theta, vx, vy, omega) possibly owed to deferredTo()
    const std::vector<Disc>& records() const { return v_; }
    //! From now on the state is what source fills, at the first access.
    void defer(DiscSource* source)
    {
        if (source_.load(std::memory_order_relaxed) != source) release();
        source_.store(source, std::memory_order_release);
        touch();
    }
    //! Fills it now when deferred.
    void materialise() const { fill(); }
    DiscSource* deferredTo() const { return source_.load(std::memory_order_acquire); }
    //! Changes at every non-const access, assignment and deferral; unique across vectors.
    //! (Not to be called while another thread writes through a non-const access.)
    std::uint64_t version() const
    {
        if (changed_.load(std::memory_order_relaxed))
        {
            version_ = nextVersion();
            changed_.store(false, std::memory_order_relaxed);
        }
        return version_;
    }

private:
    void fill() const
    {
        if (source_.load(std::memory_order_acquire)) fillLocked();
    }
    void fillLocked() const;
    std::vector<Disc>& mut()
    {
        fill();
        changed_.store(true, std::memory_order_relaxed);
        return v_;
    }
    void release();
    void touch()
    {
        version_ = nextVersion();
        changed_.store(false, std::memory_order_relaxed);
    }
    static std::uint64_t nextVersion();

    mutable std::vector<Disc> v_;
    mutable std::atomic<DiscSource*> source_{nullptr};
    mutable std::atomic<bool> changed_{false};
    mutable std::uint64_t version_ = nextVersion();
};

} // namespace dda
