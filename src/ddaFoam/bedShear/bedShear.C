/*---------------------------------------------------------------------------*\
  ddaFoam: the OpenFOAM adapter of the DDA library (src/dda)
\*---------------------------------------------------------------------------*/

#include "bedShear.H"
#include "wallPolyPatch.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * //

Foam::ddaFoam::bedShear::bedShear
(
    const fvMesh& mesh,
    const wordRes& patchNames,
    const dictionary& dict
)
:
    mesh_(mesh),
    patchIDs_(),
    wallShearStress_
    (
        IOobject
        (
            "wallShearStress",
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::AUTO_WRITE
        ),
        mesh,
        dimensionedVector(sqr(dimLength)/sqr(dimTime), Zero)
    )
{
    patchIDs_ = findPatches(mesh, patchNames, dict);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * //

Foam::labelList Foam::ddaFoam::bedShear::findPatches
(
    const fvMesh& mesh,
    const wordRes& patchNames,
    const dictionary& dict
)
{
    const polyBoundaryMesh& pbm = mesh.boundaryMesh();

    wordList wallNames;
    forAll(pbm, patchi)
    {
        if (isA<wallPolyPatch>(pbm[patchi])) wallNames.append(pbm[patchi].name());
    }

    if (patchNames.empty())
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'bedPatches' is empty; the wall patches are "
            << wallNames << exit(FatalIOError);
    }

    DynamicList<label> ids;
    for (const wordRe& name : patchNames)
    {
        DynamicList<label> matches;
        forAll(pbm, patchi)
        {
            if (name.match(pbm[patchi].name())) matches.append(patchi);
        }
        if (matches.empty())
        {
            FatalIOErrorInFunction(dict)
                << "Entry 'bedPatches': '" << name << "' matches no patch;"
                << " the wall patches are " << wallNames << exit(FatalIOError);
        }
        for (const label patchi : matches)
        {
            if (!isA<wallPolyPatch>(pbm[patchi]))
            {
                FatalIOErrorInFunction(dict)
                    << "Entry 'bedPatches': patch '" << pbm[patchi].name()
                    << "' is of type " << pbm[patchi].type()
                    << ", not a wall; the wall patches are " << wallNames
                    << exit(FatalIOError);
            }
            if (!ids.found(patchi)) ids.append(patchi);
        }
    }
    labelList result;
    result.transfer(ids);
    Foam::sort(result);
    return result;
}



void Foam::ddaFoam::bedShear::update(const volSymmTensorField& devReff)
{
    // As functionObjects::wallShearStress::calcShearStress (v1912)
    for (const label patchi : patchIDs_)
    {
        vectorField& ssp = wallShearStress_.boundaryFieldRef()[patchi];
        const vectorField& Sfp = mesh_.Sf().boundaryField()[patchi];
        const scalarField& magSfp = mesh_.magSf().boundaryField()[patchi];
        const symmTensorField& Reffp = devReff.boundaryField()[patchi];

        ssp = (-Sfp/magSfp) & Reffp;
    }
}


Foam::label Foam::ddaFoam::bedShear::nFaces() const
{
    label n = 0;
    for (const label patchi : patchIDs_) n += mesh_.boundary()[patchi].size();
    return n;
}


void Foam::ddaFoam::bedShear::stats(scalar& meanMag, scalar& maxMag) const
{
    scalar sumA = 0, sumTauA = 0;
    maxMag = 0;
    for (const label patchi : patchIDs_)
    {
        const scalarField& magSfp = mesh_.magSf().boundaryField()[patchi];
        const scalarField magTau(mag(wallShearStress_.boundaryField()[patchi]));
        sumA += sum(magSfp);
        sumTauA += sum(magSfp*magTau);
        if (magTau.size()) maxMag = max(maxMag, max(magTau));
    }
    reduce(sumA, sumOp<scalar>());
    reduce(sumTauA, sumOp<scalar>());
    reduce(maxMag, maxOp<scalar>());
    meanMag = sumA > 0 ? sumTauA/sumA : 0;
}


// ************************************************************************* //
