#include "dda/DeferredVector.hpp"

namespace dda {

std::uint64_t nextDeferredVersion()
{
    static std::atomic<std::uint64_t> counter{0};
    return ++counter;
}

} // namespace dda
