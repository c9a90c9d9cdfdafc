/*---------------------------------------------------------------------------*\
  ddaFoam: the OpenFOAM adapter of the DDA library (src/dda)
-------------------------------------------------------------------------------
Function
    Foam::ddaFoam::meshPeriod

Description
    The period along x of a mesh whose streamwise ends are a cyclic pair.

    The ends are the planes x = xMin and x = xMax of the mesh's points (over
    all ranks). When every boundary face lying on them (all its points
    within 1e-9 of the mesh's length of the plane) belongs to a cyclic or
    cyclicAMI patch, or in a parallel run to the processorCyclic patches a
    cyclic pair is split into, the two ends map onto each other by the
    translation (xMax - xMin, 0, 0): the period is [xMin, xMax). A face of
    another patch on an end (an inlet or outlet, a wall) means no period;
    ends that are partly cyclic are an error. Collective: every rank calls
    it and gets the same answer.

SourceFiles
    meshPeriod.C

\*---------------------------------------------------------------------------*/

#ifndef ddaFoam_meshPeriod_H
#define ddaFoam_meshPeriod_H

#include "polyMesh.H"
#include "wordList.H"

#include "dda/World.hpp"

#include <optional>

namespace Foam
{
namespace ddaFoam
{

//- The period of mesh along x (see above), or none; patches: the names of
//  the cyclic patches on the ends (for the log)
std::optional<dda::Period> meshPeriod(const polyMesh& mesh, wordList& patches);

} // End namespace ddaFoam
} // End namespace Foam

#endif

// ************************************************************************* //
