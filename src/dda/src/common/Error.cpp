#include "dda/Error.hpp"

namespace dda {

namespace {

std::string csvMessage(const std::string& file, int line, const std::string& column,
                       const std::string& value, const std::string& reason)
{
    std::string m = file;
    if (line > 0) m += ", line " + std::to_string(line);
    if (!column.empty()) m += ", column '" + column + "'";
    m += ": ";
    m += reason;
    if (!value.empty()) m += " (value '" + value + "')";
    return m;
}

} // namespace

CsvError::CsvError(const std::string& file_, int line_, const std::string& column_,
                   const std::string& value_, const std::string& reason)
:
    Error(csvMessage(file_, line_, column_, value_, reason)),
    file(file_), line(line_), column(column_), value(value_)
{}

} // namespace dda
