/*---------------------------------------------------------------------------*\
  ddaFoam: the OpenFOAM adapter of the DDA library (src/dda)
-------------------------------------------------------------------------------
Class
    Foam::ddaFoam::bedShear

Description
    The wall shear stress on the bed patches, the same quantity, sign and
    units as OpenFOAM's wallShearStress function object
    (src/functionObjects/field/wallShearStress): on every face of a bed
    patch

        wallShearStress = (-Sf/|Sf|) & devReff        [m^2/s^2, kinematic]

    with Sf the outward (out of the fluid) face area vector and devReff the
    effective deviatoric stress of the turbulence model (laminar, RAS or
    LES), turbulence->devReff().  For a no-slip bed under a flow in +x it
    points in -x: it is the stress of the wall on the fluid, so the fluid
    drags the grains along -wallShearStress.

    The field is the volVectorField "wallShearStress" (zero on every other
    patch and in the cells, as the function object's), written at write
    times.  A wallShearStress function object in the same run finds this
    field (same name) and fills the same values on its own patches.

    Bed patches must be wall patches; a name that matches no patch, or a
    patch that is not a wall, stops the run with the list of wall patches.

SourceFiles
    bedShear.C

\*---------------------------------------------------------------------------*/

#ifndef ddaFoam_bedShear_H
#define ddaFoam_bedShear_H

#include "fvMesh.H"
#include "volFields.H"
#include "surfaceFields.H"
#include "wordRes.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace ddaFoam
{

class bedShear
{
    // Private data

        const fvMesh& mesh_;

        //- The bed patches, in increasing order of patch index
        labelList patchIDs_;

        //- The wall shear stress field [m^2/s^2]
        volVectorField wallShearStress_;


public:

    //- The bed patches are those of mesh whose names match patchNames
    //  (names or regular expressions); dict is for the error messages
    bedShear
    (
        const fvMesh& mesh,
        const wordRes& patchNames,
        const dictionary& dict
    );

    // Member Functions

        //- The bed patches of mesh matching patchNames, sorted; FatalIOError
        //  (on dict) when a name matches no patch or a patch is not a wall
        static labelList findPatches
        (
            const fvMesh& mesh,
            const wordRes& patchNames,
            const dictionary& dict
        );

        //- Recomputes the field on the bed patches from devReff
        //  [m^2/s^2] (turbulence->devReff())
        void update(const volSymmTensorField& devReff);

        const labelList& patchIDs() const { return patchIDs_; }
        const volVectorField& field() const { return wallShearStress_; }
        const fvMesh& mesh() const { return mesh_; }

        //- Number of bed faces on this rank
        label nFaces() const;

        //- Area-weighted mean and max |tau| over all bed faces (all ranks)
        void stats(scalar& meanMag, scalar& maxMag) const;

        //- Writes the bed faces of all ranks to file (master only; every
        //  rank must call it): the csv "x,y,z,tauX,tauY,tauZ,area" (face
        //  centre [m], wall shear stress [m^2/s^2], face area [m^2]), one
        //  row per face, sorted by x then y (the same rows serial and in
        //  parallel), 17 significant digits.  The table the landform
        //  threshold search reads as a coupled-CFD shear profile.
        void writeTable(const fileName& file) const;
};

} // End namespace ddaFoam
} // End namespace Foam

#endif

// ************************************************************************* //
