#pragma once
// Internal: the output files of the library's writers (discs, contacts, restart, VTK) and
// the body fields both VTK writers (discs: points, polygons: cells) put in a file.

#include "dda/Error.hpp"
#include "dda/Threads.hpp"

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <cstdio>
#include <cstring>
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

namespace detail {

//! The 17 significant digits of the normal double whose bits are bits, rounded to nearest
//! (ties to even) as printf rounds the exact binary value, and the decimal exponent x of the
//! first digit (|v| = 0.d... 10^(x+1), 10^16 <= digits < 10^17). False, nothing found, where
//! the exact path does not reach: |v| 10^s must be m 5^s 2^(q+s) (|v| = m 2^q, m < 2^53)
//! with 0 <= s <= 27, so that m 5^s < 2^116 is exact in 128 bits: 1e-11 <= |v| < 1e17 in
//! practice.
inline bool exactDigits17(std::uint64_t bits, std::uint64_t& digits, int& x)
{
    using u128 = unsigned __int128;
    static constexpr std::uint64_t pow5[28] = {1ull, 5ull, 25ull, 125ull, 625ull, 3125ull,
        15625ull, 78125ull, 390625ull, 1953125ull, 9765625ull, 48828125ull, 244140625ull,
        1220703125ull, 6103515625ull, 30517578125ull, 152587890625ull, 762939453125ull,
        3814697265625ull, 19073486328125ull, 95367431640625ull, 476837158203125ull,
        2384185791015625ull, 11920928955078125ull, 59604644775390625ull,
        298023223876953125ull, 1490116119384765625ull, 7450580596923828125ull};
    constexpr std::uint64_t e16 = 10000000000000000ull, e17 = 100000000000000000ull;
    const std::uint64_t m = (bits & ((std::uint64_t(1) << 52) - 1)) | (std::uint64_t(1) << 52);
    const int q = int((bits >> 52) & 0x7ff) - 1075;
    x = ((q + 52)*78913) >> 18;   // floor(log10 2^(q+52)), 78913/2^18 ~ log10 2: off by <= 1
    for (int attempt = 0; attempt < 3; ++attempt)
    {
        const int s = 16 - x, shift = q + s;   // |v| 10^s = m 5^s 2^shift
        if (s < 0 || s > 27 || shift > 10 || shift < -70) return false;
        u128 n = u128(m)*pow5[s];
        int r = 0;                             // |v| 10^s = n / 2^r
        if (shift >= 0) n <<= shift;
        else r = -shift;
        if (n < (u128(e16) << r)) { --x; continue; }
        if (n >= (u128(e17) << r)) { ++x; continue; }
        u128 d = n >> r;
        if (r > 0)
        {
            const u128 rest = n - (d << r), half = u128(1) << (r - 1);
            if (rest > half || (rest == half && (d & 1))) ++d;
        }
        digits = std::uint64_t(d);
        if (digits == e17) { digits = e16; ++x; }   // (rounded up to the next power of ten)
        return true;
    }
    return false;
}

//! "%.17g"'s text of the sign, the 17 digits and the decimal exponent x at o; the end
inline char* g17Text(char* o, bool negative, std::uint64_t digits, int x)
{
    char d[17];
    for (int i = 16; i >= 0; --i) { d[i] = char('0' + digits % 10); digits /= 10; }
    int last = 16;                         // %g drops the trailing zeros (and a bare point)
    while (last > 0 && d[last] == '0') --last;
    if (negative) *o++ = '-';
    if (x >= -4 && x < 17)                 // %g's fixed notation: -4 <= x < precision
    {
        if (x < 0)
        {
            *o++ = '0';
            *o++ = '.';
            for (int i = 0; i < -x - 1; ++i) *o++ = '0';
            for (int i = 0; i <= last; ++i) *o++ = d[i];
            return o;
        }
        for (int i = 0; i <= x; ++i) *o++ = d[i];
        if (last > x) *o++ = '.';
        for (int i = x + 1; i <= last; ++i) *o++ = d[i];
        return o;
    }
    *o++ = d[0];
    if (last > 0) *o++ = '.';
    for (int i = 1; i <= last; ++i) *o++ = d[i];
    *o++ = 'e';
    *o++ = x < 0 ? '-' : '+';
    const int ax = x < 0 ? -x : x;         // at least two digits
    if (ax >= 100) *o++ = char('0' + ax/100);
    *o++ = char('0' + ax/10 % 10);
    *o++ = char('0' + ax % 10);
    return o;
}

} // namespace detail

//! v written at at as printf's "%.17g" writes it (17 significant digits: every double reads
//! back exactly); the end of the text. Zeros and the common magnitudes (1e-11 .. 1e17) by
//! the exact 128-bit rounding of detail::exactDigits17, the rest by std::to_chars with a
//! precision, which formats "as if by printf in the C locale" (C++17 [utility.to.chars];
//! libstdc++ uses Ryu printf: Adams 2019, "Ryu revisited: printf floating point conversion",
//! OOPSLA). Both give the bytes of glibc's printf, which converts through multi-precision
//! integers at several times the instructions.
inline char* field(char* at, char* end, double v)
{
    std::uint64_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    const int biased = int((bits >> 52) & 0x7ff);
    std::uint64_t digits;
    int x;
    if (biased != 0 && biased != 0x7ff && detail::exactDigits17(bits, digits, x))
        return detail::g17Text(at, bits >> 63, digits, x);
    if ((bits << 1) == 0)                  // a zero, "0" or "-0"
    {
        if (bits >> 63) *at++ = '-';
        *at++ = '0';
        return at;
    }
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
//! row). Converting doubles to 17 digits is most of an output's time (a write of the
//! 20,100-disc heap, discs, contacts and VTK, is ~0.27 G instructions, 24 steps' worth), so
//! the rows are formatted on the library's threads (Threads.hpp):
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
    writeRows(o, n, [&](std::string& s, std::size_t a)
              { row(s, ' ', bodies[a].vx, bodies[a].vy, 0); });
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
