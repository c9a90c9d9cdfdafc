/*---------------------------------------------------------------------------*\
  ddaFoam: the OpenFOAM adapter of the DDA library (src/dda)
\*---------------------------------------------------------------------------*/

#include "postProcessingTable.H"
#include "OSspecific.H"
#include "Time.H"

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

Foam::fileName Foam::ddaFoam::postProcessingTablePath
(
    const Time& runTime,
    const word& name
)
{
    const fileName outDir
    (
        runTime.globalPath()/"postProcessing"/name/runTime.timeName()
    );
    mkDir(outDir);
    return outDir/(name + ".dat");
}


Foam::autoPtr<Foam::OFstream> Foam::ddaFoam::openTableFile
(
    const fileName& path
)
{
    autoPtr<OFstream> osPtr(new OFstream(path));
    if (!osPtr->good())
    {
        FatalErrorInFunction
            << "Cannot write " << path << exit(FatalError);
    }
    return osPtr;
}


// ************************************************************************* //
