#include "dda/Contact.hpp"

#include <algorithm>

namespace dda {

namespace {

template<class Vec>
auto findIn(Vec& v, std::uint64_t key) -> decltype(&v[0])
{
    auto it = std::lower_bound(v.begin(), v.end(), key,
        [](const Contact& c, std::uint64_t k) { return c.key() < k; });
    return (it != v.end() && it->key() == key) ? &*it : nullptr;
}

} // namespace

const Contact* ContactList::find(int i, int k, bool wall) const
{
    return findIn(contacts, Contact::makeKey(i, k, wall));
}

Contact* ContactList::find(int i, int k, bool wall)
{
    return findIn(contacts, Contact::makeKey(i, k, wall));
}

std::size_t ContactList::polygonBegin() const
{
    const auto it = std::partition_point(contacts.begin(), contacts.end(),
        [](const Contact& c) { return !polygonKind(c.kind); });
    return std::size_t(it - contacts.begin());
}

bool ContactList::touchesDisc(int disc) const
{
    for (const Contact& c : contacts)
    {
        if (polygonKind(c.kind) ? c.kind == ContactKind::polygonDisc && c.k == disc
                                : c.i == disc || (!c.wall && c.k == disc))
            return true;
    }
    return false;
}

} // namespace dda
