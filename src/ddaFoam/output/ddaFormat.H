/*---------------------------------------------------------------------------*\
  ddaFoam: the OpenFOAM adapter of the DDA library (src/dda)
-------------------------------------------------------------------------------
Namespace
    Foam::ddaFoam

Description
    printf-style formatting to a std::string, for the fixed-width tables of
    the utilities (lingCriterion, shieldsCurve, angularShieldsCurve).

SourceFiles
    ddaFormat.C

\*---------------------------------------------------------------------------*/

#ifndef ddaFoam_ddaFormat_H
#define ddaFoam_ddaFormat_H

#include <string>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace ddaFoam
{

//- The printf-formatted string (vsnprintf), of any length
std::string format(const char* fmt, ...)
    __attribute__((format(printf, 1, 2)));

} // End namespace ddaFoam
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
