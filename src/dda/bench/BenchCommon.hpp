#pragma once
// What the library's benchmark programs share: their clock and their key=value arguments.

#include <cstdio>
#include <cstdlib>
#include <cstring>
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

//! The program's key=value arguments; anything else stops it (exit 2) with a message
//! naming the program.
inline std::map<std::string, std::string> parseArgs(int argc, char** argv, const char* program)
{
    std::map<std::string, std::string> a;
    for (int i = 1; i < argc; ++i)
    {
        const char* eq = std::strchr(argv[i], '=');
        if (!eq)
        {
            std::fprintf(stderr, "%s: expected key=value, got '%s'\n", program, argv[i]);
            std::exit(2);
        }
        a[std::string(argv[i], std::size_t(eq - argv[i]))] = eq + 1;
    }
    return a;
}

//! The number given as key=value on the command line (parsed into a), or def.
inline double num(const std::map<std::string, std::string>& a, const char* key, double def)
{
    const auto it = a.find(key);
    return it == a.end() ? def : std::stod(it->second);
}

} // namespace ddabench
