/*---------------------------------------------------------------------------*\
  ddaFoam: the OpenFOAM adapter of the DDA library (src/dda)
-------------------------------------------------------------------------------
Class
    Foam::ddaFoam::energyConsistentIntegratorModel

Description
    integrator energyConsistent: the implicit discrete-gradient step
    (dda/EnergyConsistentIntegrator.hpp) for discs, polygons and both, stable
    at any step.
    \verbatim
    energyConsistent { tolerance 1e-10; maxIterations 25; }   // optional
    \endverbatim

SourceFiles
    energyConsistentIntegratorModel.C

\*---------------------------------------------------------------------------*/

#ifndef ddaFoam_energyConsistentIntegratorModel_H
#define ddaFoam_energyConsistentIntegratorModel_H

#include "integratorModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace ddaFoam
{

class energyConsistentIntegratorModel
:
    public integratorModel
{
    dda::ImplicitSettings settings_;

public:

    //- Runtime type information
    TypeName("energyConsistent");

    //- From ddaProperties' optional energyConsistent { } sub-dictionary
    explicit energyConsistentIntegratorModel(const dictionary& ddaProperties);

    //- The entries of energyConsistent { }
    static const validEntries& entryList();

    const validEntries& subDictEntries() const override { return entryList(); }
    std::unique_ptr<dda::Integrator> newIntegrator() const override;
    integratorSettings settings() const override;
};

} // End namespace ddaFoam
} // End namespace Foam

#endif

// ************************************************************************* //
