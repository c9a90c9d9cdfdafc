/*---------------------------------------------------------------------------*\
  ddaFoam: the OpenFOAM adapter of the DDA library (src/dda)
\*---------------------------------------------------------------------------*/

#include "ddaFormat.H"

#include <cstdarg>
#include <cstdio>
#include <vector>

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

std::string Foam::ddaFoam::format(const char* fmt, ...)
{
    char buf[512];
    va_list args;
    va_start(args, fmt);
    va_list again;
    va_copy(again, args);
    const int n = std::vsnprintf(buf, sizeof(buf), fmt, args);
    va_end(args);
    if (n < 0)
    {
        va_end(again);
        return std::string();
    }
    if (std::size_t(n) < sizeof(buf))
    {
        va_end(again);
        return std::string(buf, std::size_t(n));
    }
    std::vector<char> big(std::size_t(n) + 1);
    std::vsnprintf(big.data(), big.size(), fmt, again);
    va_end(again);
    return std::string(big.data(), std::size_t(n));
}


// ************************************************************************* //
