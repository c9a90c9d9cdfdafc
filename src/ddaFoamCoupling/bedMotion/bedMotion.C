/*---------------------------------------------------------------------------*\
  ddaFoam: the OpenFOAM adapter of the DDA library (src/dda)
\*---------------------------------------------------------------------------*/

#include "bedMotion.H"
#include "ddaDictionaries.H"
#include "fixedValuePointPatchFields.H"
#include "unitConversion.H"
#include "dynamicMotionSolverFvMesh.H"
#include "motionSolver.H"
#include "FaceCellWave.H"
#include "wallPoint.H"

#include <cmath>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * //

Foam::ddaFoam::bedMotion::bedMotion
(
    const fvMesh& mesh,
    const labelList& bedPatches,
    const dda::Exposure& frame,
    const std::vector<dda::Disc>& referenceDiscs,
    const std::vector<char>& referenceInBed,
    const dictionary& couplingDict
)
:
    mesh_(mesh),
    patchIDs_(bedPatches),
    reference_(frame.nx(), frame.ny()),
    width_(0),
    minVolumeRatio_(0.1),
    maxNonOrthogonality_(75),
    V0_(cellVolumes(mesh, mesh.points())),
    largestDisplacement_(0),
    maxStep_(couplingDict.getOrDefault<scalar>("maxBedStep", 0)),
    largestLag_(0)
{
    checkEntries(couplingDict);
    const dictionary* q = couplingDict.findDict("meshQuality");
    if (q)
    {
        minVolumeRatio_ = q->getOrDefault<scalar>("minVolumeRatio", minVolumeRatio_);
        maxNonOrthogonality_ =
            q->getOrDefault<scalar>("maxNonOrthogonality", maxNonOrthogonality_);
    }

    checkMesh(mesh, patchIDs_, couplingDict);
    for (const dda::Disc& d : referenceDiscs) width_ = max(width_, d.d);
    width_ = couplingDict.getOrDefault<scalar>("smoothingWidth", width_);
    reference_.update(referenceDiscs, referenceInBed);

    // The wall distance of the distance-based motion diffusivities
    // (inverseFaceDistance, and the meshWave of inverseDistance) comes from
    // a FaceCellWave<wallPoint> that keeps the distance a face or cell got
    // first unless a later one is more than propagationTol (default 1 %)
    // shorter: the result depends on the order in which the wave arrives,
    // which a processor boundary changes, so a decomposed run moved the mesh
    // differently (docs/coupling.md, "Bed-mesh motion"). With 0 any shorter
    // distance replaces the one held and the result no longer depends on
    // the order (wallPoint still ignores changes of the squared distance
    // below SMALL, 1e-15 m^2). A static of OpenFOAM's wave, for the whole
    // run (one per process: the template static is a unique symbol, shared
    // with libmeshTools); set before the motion solver's first solve (its
    // diffusivity recomputes the distances before each solve).
    FaceCellWave<wallPoint>::setPropagationTol(0);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * //

void Foam::ddaFoam::bedMotion::checkMesh
(
    const fvMesh& mesh,
    const labelList& bedPatches,
    const dictionary& dict
)
{
    if (!mesh.foundObject<pointVectorField>("pointDisplacement"))
    {
        FatalIOErrorInFunction(dict)
            << "moveBed yes needs a moving mesh with a displacement motion"
            << " solver: constant/dynamicMeshDict with"
            << " 'dynamicFvMesh dynamicMotionSolverFvMesh;', 'motionSolver"
            << " displacementLaplacian;' (libs (\"libfvMotionSolvers.so\"))"
            << " and 0/pointDisplacement, fixedValue on the bed patches"
            << exit(FatalIOError);
    }
    const pointVectorField& pd =
        mesh.lookupObject<pointVectorField>("pointDisplacement");
    for (const label patchi : bedPatches)
    {
        if (!isA<fixedValuePointPatchVectorField>(pd.boundaryField()[patchi]))
        {
            FatalIOErrorInFunction(dict)
                << "moveBed yes: pointDisplacement on the bed patch '"
                << mesh.boundaryMesh()[patchi].name() << "' must be"
                << " fixedValue, found " << pd.boundaryField()[patchi].type()
                << exit(FatalIOError);
        }
    }
}


void Foam::ddaFoam::bedMotion::checkEntries(const dictionary& couplingDict)
{
    const scalar width = couplingDict.getOrDefault<scalar>("smoothingWidth", 0);
    if (!(width >= 0) || !std::isfinite(width))
    {
        FatalIOErrorInFunction(couplingDict)
            << "Entry 'smoothingWidth' must be >= 0, found " << width
            << exit(FatalIOError);
    }
    const scalar maxStep = couplingDict.getOrDefault<scalar>("maxBedStep", 0);
    if (!(maxStep >= 0) || !std::isfinite(maxStep))
    {
        FatalIOErrorInFunction(couplingDict)
            << "Entry 'maxBedStep' (the most a bed point moves in one fluid"
            << " step [m]; 0 = no limit) must be >= 0, found " << maxStep
            << exit(FatalIOError);
    }
    if (const dictionary* q = couplingDict.findDict("meshQuality"))
    {
        const scalar ratio = q->getOrDefault<scalar>("minVolumeRatio", 0.1);
        const scalar angle = q->getOrDefault<scalar>("maxNonOrthogonality", 75);
        if (!(ratio > 0 && ratio < 1))
        {
            FatalIOErrorInFunction(*q)
                << "Entry 'minVolumeRatio' must be in (0, 1), found "
                << ratio << exit(FatalIOError);
        }
        if (!(angle > 0 && angle < 90))
        {
            FatalIOErrorInFunction(*q)
                << "Entry 'maxNonOrthogonality' must be in (0, 90) degrees,"
                << " found " << angle << exit(FatalIOError);
        }
    }
}


void Foam::ddaFoam::bedMotion::setDisplacement(const dda::Exposure& current)
{
    pointVectorField& pd =
        const_cast<fvMesh&>(mesh_).lookupObjectRef<pointVectorField>
        (
            "pointDisplacement"
        );
    const vector n(reference_.nx(), reference_.ny(), 0);
    const vector t(reference_.tx(), reference_.ty(), 0);

    largestDisplacement_ = 0;
    largestLag_ = 0;
    for (const label patchi : patchIDs_)
    {
        const polyPatch& pp = mesh_.boundaryMesh()[patchi];
        const pointField& localPoints = pp.localPoints();
        pointPatchVectorField& ppf = pd.boundaryFieldRef()[patchi];
        fixedValuePointPatchVectorField& fixed =
            refCast<fixedValuePointPatchVectorField>(ppf);
        vectorField disp(localPoints.size(), Zero);
        forAll(localPoints, i)
        {
            const scalar s = localPoints[i] & t;
            constexpr int m = 16;
            scalar sum = 0;
            for (int k = 0; k < m; ++k)
            {
                const scalar sk = s + width_*((k + 0.5)/m - 0.5);
                const scalar h = current.height(sk), h0 = reference_.height(sk);
                if (std::isfinite(h) && std::isfinite(h0)) sum += h - h0;
            }
            scalar target = sum/m;
            if (maxStep_ > 0)
            {
                // maxBedStep: from where the point is (its displacement of the
                // last step, restart-safe: pointDisplacement is written with
                // the fields) toward the target by at most maxStep_, so that
                // a grain lifted off or landing on the bed cannot raise a bump
                // of its size in one step
                const scalar now = fixed[i] & n;
                const scalar moved = min(max(target - now, -maxStep_), maxStep_);
                largestLag_ = max(largestLag_, mag(target - now - moved));
                target = now + moved;
            }
            disp[i] = target*n;
            largestDisplacement_ = max(largestDisplacement_, mag(target));
        }
        fixed == disp;
    }
    reduce(largestDisplacement_, maxOp<scalar>());
    reduce(largestLag_, maxOp<scalar>());
}


Foam::scalarField Foam::ddaFoam::bedMotion::cellVolumes
(
    const polyMesh& mesh,
    const pointField& p
)
{
    const faceList& faces = mesh.faces();
    const labelList& own = mesh.faceOwner();
    const labelList& nei = mesh.faceNeighbour();
    scalarField V(mesh.nCells(), Zero);
    forAll(faces, facei)
    {
        const scalar c = (faces[facei].centre(p) & faces[facei].areaNormal(p))/3;
        V[own[facei]] += c;
        if (facei < nei.size()) V[nei[facei]] -= c;
    }
    return V;
}


Foam::scalar Foam::ddaFoam::bedMotion::nonOrthogonality
(
    const polyMesh& mesh,
    const pointField& p
)
{
    // cell centres as the mean of their face centres (enough for a check)
    const faceList& faces = mesh.faces();
    const labelList& own = mesh.faceOwner();
    const labelList& nei = mesh.faceNeighbour();
    vectorField C(mesh.nCells(), Zero);
    labelList n(mesh.nCells(), Zero);
    pointField Cf(faces.size());
    forAll(faces, facei)
    {
        Cf[facei] = faces[facei].centre(p);
        C[own[facei]] += Cf[facei];
        ++n[own[facei]];
        if (facei < nei.size())
        {
            C[nei[facei]] += Cf[facei];
            ++n[nei[facei]];
        }
    }
    forAll(C, celli) C[celli] /= max(n[celli], label(1));
    scalar minCos = 1;
    forAll(nei, facei)
    {
        const vector d = C[nei[facei]] - C[own[facei]];
        const vector S = faces[facei].areaNormal(p);
        minCos = min(minCos, (d & S)/(mag(d)*mag(S) + VSMALL));
    }
    reduce(minCos, minOp<scalar>());
    return radToDeg(std::acos(max(-1.0, min(1.0, minCos))));
}


void Foam::ddaFoam::bedMotion::move(dynamicFvMesh& mesh)
{
    if (!isA<dynamicMotionSolverFvMesh>(mesh))
    {
        FatalErrorInFunction
            << "moveBed yes needs 'dynamicFvMesh dynamicMotionSolverFvMesh;'"
            << " in constant/dynamicMeshDict, found " << mesh.type()
            << exit(FatalError);
    }

    // --- the new points, checked before the mesh moves
    const tmp<pointField> tnewPoints =
        const_cast<motionSolver&>
        (
            refCast<dynamicMotionSolverFvMesh>(mesh).motion()
        ).newPoints();
    const pointField& newPoints = tnewPoints();
    const scalarField V(cellVolumes(mesh, newPoints));
    scalar minRatio = GREAT;
    label worst = -1;
    forAll(V, celli)
    {
        const scalar ratio = V[celli]/V0_[celli];
        if (ratio < minRatio) { minRatio = ratio; worst = celli; }
    }
    const scalar angle = nonOrthogonality(mesh, newPoints);
    const scalar localMin = minRatio;
    reduce(minRatio, minOp<scalar>());
    if (minRatio < minVolumeRatio_ || angle > maxNonOrthogonality_)
    {
        if (localMin == minRatio && worst >= 0)
        {
            Pout<< "bedMotion: cell " << worst << " at "
                << mesh.C()[worst] << " would keep " << minRatio
                << " of its start volume" << endl;
        }
        FatalErrorInFunction
            << "Mesh quality at time " << mesh.time().timeName()
            << ": moving the bed (largest bed displacement "
            << largestDisplacement_ << " m) would leave a cell with "
            << minRatio << " of its volume at the start (meshQuality"
            << " minVolumeRatio " << minVolumeRatio_ << ") and a"
            << " non-orthogonality of " << angle << " degrees"
            << " (maxNonOrthogonality " << maxNonOrthogonality_ << ")." << nl
            << "    Stopping before a cell inverts: the bed has moved too far"
            << " for this mesh (finer or taller cells near the bed, or a"
            << " larger smoothingWidth). The mesh was not moved."
            << exit(FatalError);
    }

    // --- move (as dynamicMotionSolverFvMesh::update)
    mesh.fvMesh::movePoints(tnewPoints());
    volVectorField* Uptr = mesh.getObjectPtr<volVectorField>("U");
    if (Uptr) Uptr->correctBoundaryConditions();

    Info<< "moveBed: largest bed displacement " << largestDisplacement_;
    if (maxStep_ > 0)
    {
        Info<< " m, largest lag behind the envelope (maxBedStep "
            << maxStep_ << " m) " << largestLag_;
    }
    Info<< " m, smallest volume ratio " << minRatio
        << ", largest non-orthogonality " << angle << " deg" << endl;

}


// ************************************************************************* //
