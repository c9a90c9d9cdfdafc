#pragma once
// Internal (not installed): the word of each value of a closed list (an enum class) and back,
// one table per list, so that toString and parse<Name> of a public header are one line each
// and can never disagree.

#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

namespace dda {
namespace detail {

template<class E>
class Names
{
public:
    //! (value, word) pairs; the first is the fallback of word()
    Names(std::initializer_list<std::pair<E, const char*>> names) : names_(names) {}

    //! The word of value
    const char* word(E value) const
    {
        for (const auto& n : names_) if (n.first == value) return n.second;
        return names_.front().second;
    }

    //! value of word; false (value left alone) for a word not in the table
    bool parse(const std::string& w, E& value) const
    {
        for (const auto& n : names_)
        {
            if (w == n.second) { value = n.first; return true; }
        }
        return false;
    }

private:
    std::vector<std::pair<E, const char*>> names_;
};

} // namespace detail
} // namespace dda
