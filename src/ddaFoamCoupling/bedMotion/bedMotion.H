/*---------------------------------------------------------------------------*\
  ddaFoam: the OpenFOAM adapter of the DDA library (src/dda)
-------------------------------------------------------------------------------
Class
    Foam::ddaFoam::bedMotion

Description
    moveBed: the points of the bed patches follow the upper envelope of the
    discs through OpenFOAM's dynamic mesh.  The mesh is a
    dynamicMotionSolverFvMesh with a displacement motion solver (e.g.
    displacementLaplacian) whose pointDisplacement is fixedValue on the bed
    patches; this class sets those values each fluid step:

        pointDisplacement(p) = n (1/m) sum_k [H_t(s_k) - H_ref(s_k)],
        s_k = s_p + w ((k + 1/2)/m - 1/2),  k = 0 .. m-1,  m = 16

    with s_p = p.t the point's bed coordinate (unchanged by the motion, which
    is along n), H_t the envelope of the discs now and H_ref that of the
    discs of constant/discs.csv (the discs the initial mesh was made for:
    the displacement is from the motion solver's points0, the mesh of
    constant/polyMesh, so a restart continues it); a sample where either
    envelope has no disc below adds zero.  The mean over a window of width
    w (smoothingWidth, default the largest diameter) is there because the
    envelope itself has cusps between grains, down to their centres: a bed
    point on a cusp would fold the wall cells.

    With maxBedStep L > 0 a bed point moves from its displacement of the
    previous step toward that target by at most L (a grain lifted off or
    landing raises the bed by at most L a step; the bed lags behind fast
    grains, and the log says by how much).

    Mesh quality, every step: the motion solver's new points are computed
    first and the cells they would give checked before the mesh is moved:
    the run stops with a FatalError (naming the cell, the numbers, and "The
    mesh was not moved") when the smallest ratio of a cell's volume
    (sum over its faces of C_f.S_f/3) to its volume at the start of the run
    would fall below minVolumeRatio (default 0.1), or the largest
    non-orthogonality of the internal faces would exceed
    maxNonOrthogonality (default 75 degrees): the last mesh used has no
    inverted or folded cell.

    Serial and decomposed runs move the mesh the same (to round-off) with
    'diffusivity quadratic inverseFaceDistance (bed)' and p solved with
    relTol 0 (docs/coupling.md, "Bed-mesh motion"): the constructor sets
    OpenFOAM's FaceCellWave<wallPoint> propagation tolerance to 0, without
    which the wall distance depends on the decomposition.  Not
    'inverseDistance': its bed faces get a diffusivity of 1/SMALL and the
    cellDisplacement solve stops after one iteration, unconverged.

    \verbatim
    coupling
    {
        ...
        moveBed         yes;            // default no
        smoothingWidth  2e-4;           // [m], default the largest diameter
        maxBedStep      0;              // [m] a step, default 0 = no limit
        meshQuality     { minVolumeRatio 0.1; maxNonOrthogonality 75; }
    }
    \endverbatim

SourceFiles
    bedMotion.C

\*---------------------------------------------------------------------------*/

#ifndef ddaFoam_bedMotion_H
#define ddaFoam_bedMotion_H

#include "fvMesh.H"
#include "volFields.H"
#include "surfaceFields.H"
#include "pointFields.H"
#include "dynamicFvMesh.H"

#include "dda/Exposure.hpp"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace ddaFoam
{

class bedMotion
{
    // Private data

        const fvMesh& mesh_;
        const labelList patchIDs_;

        //- Envelope of the reference discs (same frame as the coupling's)
        dda::Exposure reference_;

        scalar width_;
        scalar minVolumeRatio_;
        scalar maxNonOrthogonality_;

        //- Cell volumes at the start of the run (cellVolumes)
        scalarField V0_;

        //- Cell volumes of mesh with the points p: sum_f C_f.S_f/3
        static scalarField cellVolumes(const polyMesh& mesh, const pointField& p);

        //- Largest non-orthogonality [deg] of the internal faces of mesh
        //  with the points p (cell centres: mean of the face centres)
        static scalar nonOrthogonality(const polyMesh& mesh, const pointField& p);

        //- Largest |displacement| set on the last call [m]
        scalar largestDisplacement_;

        //- maxBedStep: the most a bed point moves in one fluid step [m];
        //  0 = no limit (the bed is on the smoothed envelope every step)
        scalar maxStep_;

        //- Largest |target - displacement| left by maxBedStep on the last
        //  call [m] (0 without the limit)
        scalar largestLag_;


public:

    //- mesh must own a pointVectorField pointDisplacement, fixedValue on
    //  every bed patch (FatalError otherwise, naming what is missing).
    //  referenceInBed: the mask of the reference discs' grains of the bed
    //  (dda::Exposure::update; empty: all)
    bedMotion
    (
        const fvMesh& mesh,
        const labelList& bedPatches,
        const dda::Exposure& frame,
        const std::vector<dda::Disc>& referenceDiscs,
        const std::vector<char>& referenceInBed,
        const dictionary& couplingDict
    );

    // Member Functions

        //- FatalIOError (on dict) unless mesh owns a pointDisplacement that
        //  is fixedValue on every bed patch
        static void checkMesh
        (
            const fvMesh& mesh,
            const labelList& bedPatches,
            const dictionary& dict
        );

        //- FatalIOError (on couplingDict) for a bad smoothingWidth,
        //  maxBedStep or meshQuality entry; called before any output
        static void checkEntries(const dictionary& couplingDict);

        //- Sets pointDisplacement on the bed patches from the envelope now
        void setDisplacement(const dda::Exposure& current);

        //- Moves mesh (a dynamicMotionSolverFvMesh) with its motion solver
        //  after checking the cells of the new points: FatalError instead
        //  of a motion that would break meshQuality
        void move(dynamicFvMesh& mesh);

        scalar largestDisplacement() const { return largestDisplacement_; }
        scalar largestLag() const { return largestLag_; }
};

} // End namespace ddaFoam
} // End namespace Foam

#endif

// ************************************************************************* //
