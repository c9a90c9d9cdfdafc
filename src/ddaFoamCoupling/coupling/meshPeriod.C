/*---------------------------------------------------------------------------*\
  ddaFoam: the OpenFOAM adapter of the DDA library (src/dda)
\*---------------------------------------------------------------------------*/

#include "meshPeriod.H"
#include "cyclicPolyPatch.H"
#include "cyclicAMIPolyPatch.H"
#include "processorCyclicPolyPatch.H"
#include "DynamicList.H"

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * //

std::optional<dda::Period> Foam::ddaFoam::meshPeriod
(
    const polyMesh& mesh,
    wordList& patches
)
{
    patches.clear();
    const pointField& points = mesh.points();
    scalar xMin = GREAT, xMax = -GREAT;
    for (const point& p : points)
    {
        xMin = min(xMin, p.x());
        xMax = max(xMax, p.x());
    }
    reduce(xMin, minOp<scalar>());
    reduce(xMax, maxOp<scalar>());
    if (!(xMax > xMin)) return std::nullopt;
    const scalar tol = 1e-9*(xMax - xMin);

    // faces on each end, and those of them on cyclic patches
    label onEnd[2] = {0, 0}, cyclicOnEnd[2] = {0, 0};
    DynamicList<word> names;
    for (const polyPatch& pp : mesh.boundaryMesh())
    {
        // the patch's run-time type name (a virtual): cyclic, cyclicAMI, or
        // a cyclic's part on a processor boundary
        const word& type = pp.type();
        const bool split = type == processorCyclicPolyPatch::typeName;
        const bool cyclic =
            split
         || type == cyclicPolyPatch::typeName
         || type == cyclicAMIPolyPatch::typeName;
        label patchOnEnds = 0;
        forAll(pp, facei)
        {
            bool lo = true, hi = true;
            for (const label pointi : pp[facei])
            {
                lo = lo && mag(points[pointi].x() - xMin) <= tol;
                hi = hi && mag(points[pointi].x() - xMax) <= tol;
            }
            for (int end = 0; end < 2; ++end)
            {
                if (end == 0 ? !lo : !hi) continue;
                ++onEnd[end];
                if (cyclic) ++cyclicOnEnd[end];
                ++patchOnEnds;
            }
        }
        // cyclic and cyclicAMI patches are on every rank, in the same order
        // (processor patches come after them): a collective sum per patch
        if (cyclic && !split && returnReduce(patchOnEnds, sumOp<label>()) > 0)
        {
            names.append(pp.name());
        }
    }
    for (int end = 0; end < 2; ++end)
    {
        reduce(onEnd[end], sumOp<label>());
        reduce(cyclicOnEnd[end], sumOp<label>());
    }
    patches.transfer(names);

    const bool allCyclic =
        onEnd[0] > 0 && onEnd[1] > 0
     && cyclicOnEnd[0] == onEnd[0] && cyclicOnEnd[1] == onEnd[1];
    const bool anyCyclic = cyclicOnEnd[0] > 0 || cyclicOnEnd[1] > 0;
    if (!allCyclic && anyCyclic)
    {
        FatalErrorInFunction
            << "The streamwise ends of the mesh (x = " << xMin << " and x = "
            << xMax << ") are partly cyclic: " << cyclicOnEnd[0] << " of "
            << onEnd[0] << " and " << cyclicOnEnd[1] << " of " << onEnd[1]
            << " boundary faces; the disc scene can only be periodic when"
            << " both ends are a cyclic pair as a whole" << exit(FatalError);
    }
    if (!allCyclic) return std::nullopt;

    dda::Period period;
    period.origin = xMin;
    period.length = xMax - xMin;
    return period;
}


// ************************************************************************* //
