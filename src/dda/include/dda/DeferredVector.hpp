#pragma once
// A std::vector<T> whose content may be owed by a source: the explicit integrator keeps what
// it computes in its own arrays and writes it into the vector only when someone reads it
// (world.discs: DiscVector.hpp; world.contacts: Contact.hpp). Every access fills the vector
// first, once; version() tells the integrator whether the vector is still the one it left.
//
// What the two uses differ in is a Policy (DiscDeferral, ContactDeferral):
//   - everyWriteIsChange: true when any non-const access (element, iteration, data()) gives
//     a new version(), counted lazily at the next version(); false when only the changes of
//     size, assignment, swap and the non-const std::vector reference do, at once;
//   - sizeOwed: true when a fill may change the size, so that size() and empty() fill first;
//   - fill(source, v): writes what the source owes into v and clears source (under a lock,
//     or not, as the use needs);
//   - release(source, vector): tells a source the vector no longer waits on it.

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <utility>
#include <vector>

namespace dda {

//! A new version for a DeferredVector: one counter for every vector of every kind, so that
//! two vectors never share a version.
std::uint64_t nextDeferredVersion();

template<class T, class Source, class Policy>
class DeferredVector
{
public:
    using value_type = T;
    using iterator = typename std::vector<T>::iterator;
    using const_iterator = typename std::vector<T>::const_iterator;
    using size_type = std::size_t;

    DeferredVector() = default;
    DeferredVector(std::vector<T> v) : v_(std::move(v)) {}
    DeferredVector(std::initializer_list<T> v) : v_(v) {}
    DeferredVector(const DeferredVector& o) : v_(o.vec()) {}
    DeferredVector(DeferredVector&& o) : v_(std::move(o.forChange())) { o.touch(); }
    DeferredVector& operator=(const DeferredVector& o)
    {
        if (this != &o) { const std::vector<T>& v = o.vec(); release(); v_ = v; touch(); }
        return *this;
    }
    DeferredVector& operator=(DeferredVector&& o)
    {
        if (this != &o)
        {
            std::vector<T>& v = o.forChange();
            release();
            v_ = std::move(v);
            touch();
            o.touch();
        }
        return *this;
    }
    DeferredVector& operator=(std::vector<T> v) { release(); v_ = std::move(v); touch(); return *this; }
    DeferredVector& operator=(std::initializer_list<T> v) { release(); v_ = v; touch(); return *this; }
    ~DeferredVector() { release(); }

    // --- reading: filled first, the version kept ---------------------------------------
    const std::vector<T>& vec() const { fill(); return v_; }
    operator const std::vector<T>&() const { return vec(); }
    const T& operator[](std::size_t a) const { return vec()[a]; }
    const T& at(std::size_t a) const { return vec().at(a); }
    const T& front() const { return vec().front(); }
    const T& back() const { return vec().back(); }
    const T* data() const { return vec().data(); }
    const_iterator begin() const { return vec().begin(); }
    const_iterator end() const { return vec().end(); }
    const_iterator cbegin() const { return vec().cbegin(); }
    const_iterator cend() const { return vec().cend(); }
    std::size_t size() const { return sized().size(); }
    bool empty() const { return sized().empty(); }
    std::size_t capacity() const { return v_.capacity(); }

    // --- writing: filled first; a new version as the Policy says -----------------------
    operator std::vector<T>&() { return forChange(); }
    //! (the same, by name: for a template that deduces std::vector<T>)
    std::vector<T>& edit() { return forChange(); }
    T& operator[](std::size_t a) { return forWrite()[a]; }
    T& at(std::size_t a) { return forWrite().at(a); }
    T& front() { return forWrite().front(); }
    T& back() { return forWrite().back(); }
    T* data() { return forWrite().data(); }
    iterator begin() { return forWrite().begin(); }
    iterator end() { return forWrite().end(); }
    void clear() { release(); v_.clear(); touch(); }
    void reserve(std::size_t n) { forWrite().reserve(n); }
    void resize(std::size_t n) { forChange().resize(n); }
    void resize(std::size_t n, const T& t) { forChange().resize(n, t); }
    void push_back(const T& t) { forChange().push_back(t); }
    template<class... Args>
    T& emplace_back(Args&&... args) { return forChange().emplace_back(std::forward<Args>(args)...); }
    void pop_back() { forChange().pop_back(); }
    iterator insert(const_iterator at, const T& t)
    {
        const auto offset = at - v_.cbegin();
        std::vector<T>& v = forChange();
        return v.insert(v.begin() + offset, t);
    }
    template<class It>
    iterator insert(const_iterator at, It first, It last)
    {
        const auto offset = at - v_.cbegin();
        std::vector<T>& v = forChange();
        return v.insert(v.begin() + offset, first, last);
    }
    iterator erase(const_iterator at)
    {
        const auto offset = at - v_.cbegin();
        std::vector<T>& v = forChange();
        return v.erase(v.begin() + offset);
    }
    iterator erase(const_iterator first, const_iterator last)
    {
        const auto a = first - v_.cbegin(), b = last - v_.cbegin();
        std::vector<T>& v = forChange();
        return v.erase(v.begin() + a, v.begin() + b);
    }
    void swap(DeferredVector& o) { forChange().swap(o.forChange()); }
    void swap(std::vector<T>& v) { forChange().swap(v); }

    // --- deferred content ---------------------------------------------------------------
    //! The vector as stored, not filled: what the source owes may be stale in it.
    const std::vector<T>& records() const { return v_; }
    //! From now on the content is what source fills, at the first access.
    void defer(Source* source)
    {
        if (source_.load(std::memory_order_relaxed) != source) release();
        source_.store(source, std::memory_order_release);
        touch();
    }
    //! Fills it now when deferred.
    void materialise() const { fill(); }
    Source* deferredTo() const { return source_.load(std::memory_order_acquire); }
    //! Changes at assignment, deferral and the writes the Policy counts; unique across
    //! vectors. (Not to be called while another thread writes through a
    //! non-const access.)
    std::uint64_t version() const
    {
        if (changed_.load(std::memory_order_relaxed))
        {
            version_ = nextDeferredVersion();
            changed_.store(false, std::memory_order_relaxed);
        }
        return version_;
    }

private:
    void fill() const
    {
        if (source_.load(std::memory_order_acquire)) Policy::fill(source_, v_);
    }
    const std::vector<T>& sized() const
    {
        if (Policy::sizeOwed) fill();
        return v_;
    }
    //! for a write that keeps the size
    std::vector<T>& forWrite()
    {
        fill();
        if (Policy::everyWriteIsChange) changed_.store(true, std::memory_order_relaxed);
        return v_;
    }
    //! for a change of size or of the whole vector
    std::vector<T>& forChange()
    {
        fill();
        if (Policy::everyWriteIsChange) changed_.store(true, std::memory_order_relaxed);
        else touch();
        return v_;
    }
    void release()
    {
        Source* s = source_.load(std::memory_order_relaxed);
        if (!s) return;
        source_.store(nullptr, std::memory_order_relaxed);
        Policy::release(s, this);
    }
    void touch()
    {
        version_ = nextDeferredVersion();
        changed_.store(false, std::memory_order_relaxed);
    }

    mutable std::vector<T> v_;
    mutable std::atomic<Source*> source_{nullptr};
    mutable std::atomic<bool> changed_{false};
    mutable std::uint64_t version_ = nextDeferredVersion();
};

} // namespace dda
