#pragma once
// Internal: the output files of the library's writers (discs, contacts, restart, VTK) and
// the body fields both VTK writers (discs: points, polygons: cells) put in a file.

#include "dda/Error.hpp"
#include "dda/Threads.hpp"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

namespace dda {
namespace output {

using File = std::unique_ptr<std::FILE, int(*)(std::FILE*)>;

//! path opened for writing; throws dda::Error "<who>: cannot write <path>"
inline File open(const std::string& path, const char* who)
{
    File f(std::fopen(path.c_str(), "w"), &std::fclose);
    if (!f) throw Error(std::string(who) + ": cannot write " + path);
    return f;
}

//! v written at at as printf's "%.17g" writes it (17 significant digits: every double reads
//! back exactly); the end of the text. std::to_chars with a precision formats "as if by printf
//! in the C locale" (C++17 [utility.to.chars]), the same bytes as glibc's printf, which
//! converts through multi-precision integers where libstdc++ uses Ryu printf's tables
//! (Adams 2019, "Ryu revisited: printf floating point conversion", OOPSLA).
inline char* field(char* at, char* end, double v)
{
    return std::to_chars(at, end, v, std::chars_format::general, 17).ptr;
}

//! n written at at in decimal, as printf's "%d" / "%zu" write it; the end of the text
template<class Int, typename std::enable_if<std::is_integral<Int>::value, int>::type = 0>
char* field(char* at, char* end, Int n)
{
    return std::to_chars(at, end, n).ptr;
}

//! A row of an output file appended to text: the fields (doubles as "%.17g", integers in
//! decimal) separated by separator, then a newline
template<class First, class... Rest>
void row(std::string& text, char separator, First first, Rest... rest)
{
    // a "%.17g" double is at most 24 characters ("-1.2345678901234567e-308"), a 64-bit
    // integer 20, so a field and its separator fit 25
    constexpr std::size_t widest = 25*(1 + sizeof...(Rest)) + 1;
    char line[widest];
    char* const end = line + widest;
    char* at = field(line, end, first);
    ((*at++ = separator, at = field(at, end, rest)), ...);
    *at++ = '\n';
    text.append(line, std::size_t(at - line));
}

//! Rows 0 .. n-1 written to o in order, row r appended to a text by format(text, r) (with
//! row). Converting doubles to 17 digits is most of an output's time (the final write of
//! the 20,100-disc heap, discs, contacts and VTK, is ~1.5 G instructions, a twentieth of 5,000
//! steps' on two threads), so the rows are formatted on the library's threads (Threads.hpp):
//! in rounds of at most rowsPerThread rows a thread, each thread a contiguous run of the
//! round's rows into a text of its own, the texts written in thread order by the caller. The
//! file is byte for byte the one-thread loop's for every T; the texts hold one round (~1 MB
//! a thread), whatever the file's size. format must only read.
template<class Format>
void writeRows(std::FILE* o, std::size_t n, const Format& format)
{
    constexpr std::size_t rowsPerThread = 4096;
    constexpr std::size_t fewestRowsPerThread = 256;   // (a thread's hand-over: microseconds)
    std::vector<std::string> text(std::size_t(std::max(1, threadCount())));
    for (std::size_t r0 = 0; r0 < n; )
    {
        const std::size_t rows = std::min(n - r0, rowsPerThread*text.size());
        int parts = 1;
        runOnThreads([&](int t, int T)
        {
            if (t == 0) parts = T;
            std::string& s = text[std::size_t(t)];
            s.clear();
            const auto share = shareOf(rows, t, T);
            for (std::size_t r = share.first; r < share.second; ++r) format(s, r0 + r);
        }, rows, fewestRowsPerThread);
        for (int t = 0; t < parts; ++t) std::fwrite(text[t].data(), 1, text[t].size(), o);
        r0 += rows;
    }
}

//! The legacy-VTK data of each body (Disc, PolygonBody) in the order of bodies: velocity,
//! omega, theta, fixed and the body's index as id
template<class Body>
void writeVtkBodyFields(std::FILE* o, const std::vector<Body>& bodies)
{
    const std::size_t n = bodies.size();
    std::fputs("VECTORS velocity double\n", o);
    writeRows(o, n, [&](std::string& s, std::size_t a) { row(s, ' ', bodies[a].vx, bodies[a].vy, 0); });
    std::fputs("SCALARS omega double 1\nLOOKUP_TABLE default\n", o);
    writeRows(o, n, [&](std::string& s, std::size_t a) { row(s, ' ', bodies[a].omega); });
    std::fputs("SCALARS theta double 1\nLOOKUP_TABLE default\n", o);
    writeRows(o, n, [&](std::string& s, std::size_t a) { row(s, ' ', bodies[a].theta); });
    std::fputs("SCALARS fixed int 1\nLOOKUP_TABLE default\n", o);
    writeRows(o, n, [&](std::string& s, std::size_t a) { row(s, ' ', bodies[a].fixed ? 1 : 0); });
    std::fputs("SCALARS id int 1\nLOOKUP_TABLE default\n", o);
    writeRows(o, n, [&](std::string& s, std::size_t a) { row(s, ' ', a); });
}

} // namespace output
} // namespace dda
