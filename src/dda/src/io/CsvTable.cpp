#include "io/CsvTable.hpp"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string_view>
#include <system_error>

namespace dda {
namespace csv {

namespace {

// s without the blanks (space, tab, CR, LF) at either end
std::string_view trim(std::string_view s)
{
    const auto b = s.find_first_not_of(" \t\r\n");
    if (b == std::string_view::npos) return {};
    const auto e = s.find_last_not_of(" \t\r\n");
    return s.substr(b, e - b + 1);
}

// the comma-separated fields of line, each trimmed
std::vector<std::string> split(std::string_view line)
{
    std::vector<std::string> f;
    std::size_t start = 0;
    for (;;)
    {
        const auto comma = line.find(',', start);
        const std::string_view field = trim(line.substr(start, comma - start));
        f.emplace_back(field.data(), field.size());
        if (comma == std::string_view::npos) break;
        start = comma + 1;
    }
    return f;
}

// the whole of in (a file that cannot be read, such as a folder, reads as empty)
std::string wholeFile(std::ifstream& in)
{
    std::string text;
    char chunk[1 << 16];
    while (in.read(chunk, sizeof chunk) || in.gcount() > 0)
        text.append(chunk, std::size_t(in.gcount()));
    return text;
}

std::string joined(const std::vector<std::string>& names)
{
    std::string s;
    for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
    return s;
}

} // namespace

Table read(const std::string& path)
{
    std::ifstream in(path);
    if (!in) throw CsvError(path, 0, "", "", "cannot open file");
    Table t;
    t.path = path;
    // the file read whole and cut at its newlines (lines as std::getline gives them): one
    // read instead of a stream's per-line calls and copies
    const std::string text = wholeFile(in);
    const std::string_view all(text);
    int lineNo = 0;
    for (std::size_t at = 0; at < all.size(); )
    {
        const std::size_t newline = all.find('\n', at);
        const std::size_t lineEnd = newline == std::string_view::npos ? all.size() : newline;
        const std::string_view s = trim(all.substr(at, lineEnd - at));
        at = lineEnd + 1;
        ++lineNo;
        if (s.empty() || s[0] == '#') continue;
        if (t.headerLine == 0)
        {
            t.header = split(s);
            t.headerLine = lineNo;
            continue;
        }
        Row r;
        r.line = lineNo;
        r.fields = split(s);
        if (r.fields.size() != t.header.size())
            throw CsvError(path, lineNo, "", std::string(s),
                "expected " + std::to_string(t.header.size()) + " fields ("
                + joined(t.header) + "), found " + std::to_string(r.fields.size()));
        t.rows.push_back(std::move(r));
    }
    if (t.headerLine == 0) throw CsvError(path, 0, "", "", "empty file (no header line)");
    return t;
}

std::vector<int> columns(const Table& t, const std::vector<std::string>& allowed,
                         const std::vector<std::string>& required)
{
    std::vector<int> idx(allowed.size(), -1);
    for (int c = 0; c < int(t.header.size()); ++c)
    {
        const std::string& name = t.header[c];
        int a = 0;
        while (a < int(allowed.size()) && allowed[a] != name) ++a;
        if (a == int(allowed.size()))
            throw CsvError(t.path, t.headerLine, name, "",
                           "unknown column; valid columns are " + joined(allowed));
        if (idx[a] != -1)
            throw CsvError(t.path, t.headerLine, name, "", "repeated column");
        idx[a] = c;
    }
    for (const std::string& req : required)
    {
        int a = 0;
        while (allowed[a] != req) ++a;
        if (idx[a] == -1)
            throw CsvError(t.path, t.headerLine, req, "",
                           "required column missing (header: " + joined(t.header) + ")");
    }
    return idx;
}

namespace {

// The field of row r in column col, read whole by parse (strtod or strtol): a field that is
// empty, has trailing characters or is out of range throws, with what as the complaint
template <class T, class Parse>
T parsedField(const Table& t, const Row& r, int col, Parse parse, const char* what)
{
    const std::string& s = r.fields[col];
    if (s.empty()) throw CsvError(t.path, r.line, t.header[col], "", "missing value");
    errno = 0;
    char* end = nullptr;
    const T v = parse(s.c_str(), &end);
    if (end != s.c_str() + s.size() || errno == ERANGE)
        throw CsvError(t.path, r.line, t.header[col], s, what);
    return v;
}

} // namespace

double number(const Table& t, const Row& r, int col)
{
    // std::from_chars (correctly rounded, as glibc's strtod) for the common field, a plain
    // normal number; strtod for the rest (zeros, subnormals, a leading '+', hexadecimal,
    // out of range, bad text), so that what is accepted or refused and why stays strtod's
    const std::string& s = r.fields[col];
    double fast = 0.0;
    const auto [end, error] = std::from_chars(s.data(), s.data() + s.size(), fast);
    if (error == std::errc() && end == s.data() + s.size() && std::isnormal(fast)) return fast;
    const char* what = "not a finite number";
    const double v = parsedField<double>(
        t, r, col, [](const char* c, char** e) { return std::strtod(c, e); }, what);
    if (!std::isfinite(v)) throw CsvError(t.path, r.line, t.header[col], r.fields[col], what);
    return v;
}

long integer(const Table& t, const Row& r, int col)
{
    return parsedField<long>(
        t, r, col, [](const char* c, char** e) { return std::strtol(c, e, 10); },
        "not an integer");
}

void numbers(const Table& t, const Row& r, const std::vector<int>& col,
             std::initializer_list<std::pair<int, double*>> into)
{
    for (const auto& [c, to] : into) *to = number(t, r, col[c]);
}

std::string format(double v)
{
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}

} // namespace csv
} // namespace dda
