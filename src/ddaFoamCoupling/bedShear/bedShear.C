/*---------------------------------------------------------------------------*\
  ddaFoam: the OpenFOAM adapter of the DDA library (src/dda)
\*---------------------------------------------------------------------------*/

#include "bedShear.H"
#include "wallPolyPatch.H"
#include "OFstream.H"

#include <algorithm>
#include <array>
#include <cstdio>
#include <vector>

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


void Foam::ddaFoam::bedShear::writeTable(const fileName& file) const
{
    // 7 numbers a face, gathered on the master
    List<scalarList> rows(Pstream::nProcs());
    scalarList& mine = rows[Pstream::myProcNo()];
    mine.setSize(7*nFaces());
    label k = 0;
    for (const label patchi : patchIDs_)
    {
        const vectorField& tau = wallShearStress_.boundaryField()[patchi];
        const vectorField& Cf = mesh_.Cf().boundaryField()[patchi];
        const scalarField& magSf = mesh_.magSf().boundaryField()[patchi];
        forAll(tau, i)
        {
            mine[k++] = Cf[i].x();
            mine[k++] = Cf[i].y();
            mine[k++] = Cf[i].z();
            mine[k++] = tau[i].x();
            mine[k++] = tau[i].y();
            mine[k++] = tau[i].z();
            mine[k++] = magSf[i];
        }
    }
    Pstream::gatherList(rows);
    if (!Pstream::master()) return;

    std::vector<std::array<scalar, 7>> faces;
    for (const scalarList& r : rows)
    {
        for (label i = 0; i + 6 < r.size(); i += 7)
        {
            faces.push_back
            ({{r[i], r[i+1], r[i+2], r[i+3], r[i+4], r[i+5], r[i+6]}});
        }
    }
    std::sort
    (
        faces.begin(), faces.end(),
        [](const std::array<scalar, 7>& a, const std::array<scalar, 7>& b)
        {
            return a[0] < b[0] || (a[0] == b[0] && a[1] < b[1]);
        }
    );

    mkDir(file.path());
    OFstream os(file);
    os  << "x,y,z,tauX,tauY,tauZ,area\n";
    char buf[256];
    for (const std::array<scalar, 7>& f : faces)
    {
        std::snprintf
        (
            buf, sizeof(buf), "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n",
            f[0], f[1], f[2], f[3], f[4], f[5], f[6]
        );
        os  << buf;
    }
}


// ************************************************************************* //
