#pragma once
// What the library's benchmark programs share: their clock and their key=value arguments.

#include <ctime>
#include <map>
#include <string>

namespace ddabench {

//! CPU time of this process [s]: less disturbed than the wall clock by other processes.
inline double processCpuSeconds()
{
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return double(t.tv_sec) + 1e-9*double(t.tv_nsec);
}

//! The number given as key=value on the command line (parsed into a), or def.
inline double num(const std::map<std::string, std::string>& a, const char* key, double def)
{
    const auto it = a.find(key);
    return it == a.end() ? def : std::stod(it->second);
}

} // namespace ddabench
