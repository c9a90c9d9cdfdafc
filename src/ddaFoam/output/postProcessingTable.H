/*---------------------------------------------------------------------------*\
  ddaFoam: the OpenFOAM adapter of the DDA library (src/dda)
-------------------------------------------------------------------------------
Namespace
    Foam::ddaFoam

Description
    The table file of a utility (lingCriterion, shieldsCurve,
    angularShieldsCurve): postProcessing/<name>/<timeName>/<name>.dat,
    opened on the master; the caller writes its '#' header and its rows.

SourceFiles
    postProcessingTable.C

\*---------------------------------------------------------------------------*/

#ifndef ddaFoam_postProcessingTable_H
#define ddaFoam_postProcessingTable_H

#include "autoPtr.H"
#include "fileName.H"
#include "OFstream.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class Time;

namespace ddaFoam
{

//- The path postProcessing/<name>/<timeName>/<name>.dat of the case; its
//- folder is created.
fileName postProcessingTablePath(const Time& runTime, const word& name);

//- Opens the table file at path; FatalError if it cannot be written.
autoPtr<OFstream> openTableFile(const fileName& path);


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace ddaFoam
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
