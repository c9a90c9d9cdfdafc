#pragma once
// Internal: a minimal csv reader shared by DiscIo and ContactIo.

#include "dda/Error.hpp"

#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

namespace dda {
namespace csv {

struct Row
{
    int line = 0;                      //!< 1-based line number in the file
    std::vector<std::string> fields;   //!< trimmed
};

struct Table
{
    std::string path;
    std::vector<std::string> header;   //!< trimmed column names (line 1 of data)
    int headerLine = 0;
    std::vector<Row> rows;
};

//! Reads path; throws CsvError for a missing/empty file or a row with the wrong field count.
Table read(const std::string& path);

//! Index of each of 'allowed' in the header (-1 when absent); throws CsvError for unknown or
//! repeated columns and for a missing one of 'required'.
std::vector<int> columns(const Table& t, const std::vector<std::string>& allowed,
                         const std::vector<std::string>& required);

//! Parses a finite double; throws CsvError naming line, column and value.
double number(const Table& t, const Row& r, int col);

//! Parses an integer; throws CsvError.
long integer(const Table& t, const Row& r, int col);

//! Parses the finite doubles of columns col[c] into *to for each (c, to) pair; throws CsvError.
void numbers(const Table& t, const Row& r, const std::vector<int>& col,
             std::initializer_list<std::pair<int, double*>> into);

//! "%.17g"
std::string format(double v);

} // namespace csv
} // namespace dda
