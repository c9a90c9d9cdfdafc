/*---------------------------------------------------------------------------*\
  ddaFoam: the OpenFOAM adapter of the DDA library (src/dda)
-------------------------------------------------------------------------------
Class
    Foam::ddaFoam::explicitIntegratorModel

Description
    integrator explicit: velocity Verlet over discs and polygons
    (dda/ExplicitIntegrator.hpp), refused above its stable step.
    \verbatim
    explicit        { safetyFactor 0.3; }   // optional; in (0, 1]
    \endverbatim

SourceFiles
    explicitIntegratorModel.C

\*---------------------------------------------------------------------------*/

#ifndef ddaFoam_explicitIntegratorModel_H
#define ddaFoam_explicitIntegratorModel_H

#include "integratorModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace ddaFoam
{

class explicitIntegratorModel
:
    public integratorModel
{
    dda::ExplicitSettings settings_;

public:

    //- Runtime type information
    TypeName("explicit");

    //- From ddaProperties' optional explicit { } sub-dictionary
    explicit explicitIntegratorModel(const dictionary& ddaProperties);

    //- The entries of explicit { }
    static const validEntries& entryList();

    const validEntries& subDictEntries() const override { return entryList(); }
    std::unique_ptr<dda::Integrator> newIntegrator() const override;
    integratorSettings settings() const override;
};

} // End namespace ddaFoam
} // End namespace Foam

#endif

// ************************************************************************* //
