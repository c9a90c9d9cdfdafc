#include "io/CsvTable.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>

namespace dda {
namespace csv {

namespace {

std::string trim(const std::string& s)
{
    const auto b = s.find_first_not_of(" \t\r\n");
    if (b == std::string::npos) return "";
    const auto e = s.find_last_not_of(" \t\r\n");
    return s.substr(b, e - b + 1);
}

std::vector<std::string> split(const std::string& line)
{
    std::vector<std::string> f;
    std::size_t start = 0;
    for (;;)
    {
        const auto comma = line.find(',', start);
        f.push_back(trim(line.substr(start, comma - start)));
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    return f;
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
    std::string line;
    int lineNo = 0;
    while (std::getline(in, line))
    {
        ++lineNo;
        const std::string s = trim(line);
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
            throw CsvError(path, lineNo, "", s,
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
