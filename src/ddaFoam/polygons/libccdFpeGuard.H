/*---------------------------------------------------------------------------*\
  ddaFoam: the OpenFOAM adapter of the DDA library (src/dda)
-------------------------------------------------------------------------------
Class
    Foam::ddaFoam::libccdFpeGuard

Description
    Suspends the floating-point exception traps for its lifetime, restoring
    them (and clearing the flags raised meanwhile) when it goes out of scope.

    OpenFOAM traps division by zero, invalid operations and overflow
    (FOAM_SIGFPE, on by default). libccd's GJK/EPA divides by zero and makes
    NaNs on touching and degenerate configurations (a block resting exactly
    on a floor at the start) and relies on IEEE arithmetic to carry on; the
    polygon library tests every answer it takes from libccd (non-finite
    directions and depths that disagree with the exact face separations send
    it to the separating-axis search, PolygonCollision.hpp). So every call
    that can reach libccd (polygon contact passes, polygon steps) runs under
    this guard; a scene of discs only never builds one.

\*---------------------------------------------------------------------------*/

#ifndef ddaFoam_libccdFpeGuard_H
#define ddaFoam_libccdFpeGuard_H

#include <fenv.h>

namespace Foam
{
namespace ddaFoam
{

class libccdFpeGuard
{
    int traps_;

public:

    libccdFpeGuard()
    :
        traps_(fegetexcept())
    {
        fedisableexcept(FE_ALL_EXCEPT);
    }

    ~libccdFpeGuard()
    {
        feclearexcept(FE_ALL_EXCEPT);
        feenableexcept(traps_);
    }

    libccdFpeGuard(const libccdFpeGuard&) = delete;
    libccdFpeGuard& operator=(const libccdFpeGuard&) = delete;
};

} // End namespace ddaFoam
} // End namespace Foam

#endif

// ************************************************************************* //
