/*---------------------------------------------------------------------------*\
  ddaFoam: the OpenFOAM adapter of the DDA library (src/dda)
\*---------------------------------------------------------------------------*/

#include "integratorModel.H"
#include "modelSelection.H"

// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::ddaFoam::integratorModel>
Foam::ddaFoam::integratorModel::New(const dictionary& ddaProperties)
{
    return selectModel<integratorModel>
    (
        ddaProperties,
        "integrator",
        ddaProperties.get<word>("integrator", keyType::LITERAL),
        ddaProperties
    );
}


// ************************************************************************* //
