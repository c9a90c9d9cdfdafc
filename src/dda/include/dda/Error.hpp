#pragma once
// Errors thrown by the library. The OpenFOAM adapter turns them into FatalError.

#include <stdexcept>
#include <string>

namespace dda {

//! Any failure of the library: bad settings, an unstable step, an unreadable file.
class Error : public std::runtime_error
{
public:
    explicit Error(const std::string& message) : std::runtime_error(message) {}
};

//! A csv file that cannot be read. what() reads
//! "<file>, line <line>, column '<column>': <reason> (value '<value>')"
//! (line, column and value left out when they do not apply).
class CsvError : public Error
{
public:
    CsvError(const std::string& file, int line, const std::string& column,
             const std::string& value, const std::string& reason);

    std::string file;    //!< path as given
    int         line;    //!< 1-based line number (1 = header); 0 = whole file
    std::string column;  //!< column name ("" when not column-specific)
    std::string value;   //!< offending text ("" when none)
};

} // namespace dda
