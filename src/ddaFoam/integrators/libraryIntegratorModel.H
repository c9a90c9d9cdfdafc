/*---------------------------------------------------------------------------*\
  ddaFoam: the OpenFOAM adapter of the DDA library (src/dda)
-------------------------------------------------------------------------------
Class
    Foam::ddaFoam::libraryIntegratorModel

Description
    An integrator of the library behind the run-time selection table: it
    reads its optional sub-dictionary (named after its type) into its
    settings, builds the library's integrator from them and reports them in
    the slot of integratorSettings they belong to. Each instance defines its
    type name, its sub-dictionary reader and its entry list in its own .C.

    The library's integrators:
    - explicit: velocity Verlet over discs and polygons
      (dda/ExplicitIntegrator.hpp), refused above its stable step;
    - energyConsistent: the implicit discrete-gradient step
      (dda/EnergyConsistentIntegrator.hpp) for discs, polygons and both,
      stable at any step.
    \verbatim
    explicit         { safetyFactor 0.3; }      // optional; in (0, 1]
    energyConsistent                           // optional
    {
        tolerance 1e-10; maxIterations 25;
        highFrequencyDissipation 0;            // chi in [0, 1)
    }
    \endverbatim

SourceFiles
    explicitIntegratorModel.C
    energyConsistentIntegratorModel.C

\*---------------------------------------------------------------------------*/

#ifndef ddaFoam_libraryIntegratorModel_H
#define ddaFoam_libraryIntegratorModel_H

#include "integratorModel.H"

#include "dda/EnergyConsistentIntegrator.hpp"
#include "dda/Error.hpp"
#include "dda/ExplicitIntegrator.hpp"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace ddaFoam
{

template<class Integrator, class Settings, Settings integratorSettings::*Slot>
class libraryIntegratorModel
:
    public integratorModel
{
    Settings settings_;

    //- Reads the model's sub-dictionary sub into settings_ and checks it
    void read(const dictionary& sub);

public:

    //- Runtime type information (each instance defines its own name)
    TypeName("libraryIntegratorModel");

    //- From ddaProperties' optional sub-dictionary named after the type
    explicit libraryIntegratorModel(const dictionary& ddaProperties)
    {
        const dictionary* sub = ddaProperties.findDict(typeName);
        if (sub) read(*sub);
    }

    //- The entries of the type's sub-dictionary
    static const validEntries& entryList();

    const validEntries& subDictEntries() const override
    {
        return entryList();
    }

    //- The library refuses a bad DDA_SIMD environment variable at
    //  construction; it stops here as a FatalError, before any output
    std::unique_ptr<dda::Integrator> newIntegrator() const override
    {
        try
        {
            return std::make_unique<Integrator>(settings_);
        }
        catch (const dda::Error& e)
        {
            FatalErrorInFunction
                << e.what() << exit(FatalError);
        }
        return nullptr;
    }

    integratorSettings settings() const override
    {
        integratorSettings s;
        s.name = typeName;
        s.*Slot = settings_;
        return s;
    }
};


typedef libraryIntegratorModel
<
    dda::ExplicitIntegrator,
    dda::ExplicitSettings,
    &integratorSettings::explicitSettings
> explicitIntegratorModel;

typedef libraryIntegratorModel
<
    dda::EnergyConsistentIntegrator,
    dda::ImplicitSettings,
    &integratorSettings::implicitSettings
> energyConsistentIntegratorModel;

// Defined in explicitIntegratorModel.C and energyConsistentIntegratorModel.C
template<> void explicitIntegratorModel::read(const dictionary& sub);
template<> const validEntries& explicitIntegratorModel::entryList();
template<> void energyConsistentIntegratorModel::read(const dictionary& sub);
template<> const validEntries& energyConsistentIntegratorModel::entryList();

} // End namespace ddaFoam
} // End namespace Foam

#endif

// ************************************************************************* //
