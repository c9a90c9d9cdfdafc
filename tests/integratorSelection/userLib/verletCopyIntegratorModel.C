/*---------------------------------------------------------------------------*\
  ddaFoam: a user's integrator type, added through a case's libs (...)
-------------------------------------------------------------------------------
Description
    integrator verletCopy: the library's velocity Verlet under another type
    name, with its own sub-dictionary verletCopy { safetyFactor; }
    (mandatory). tests/integratorSelection builds it outside the project and
    checks that a case selects it, that its sub-dictionary is checked, and
    that it steps exactly as integrator explicit with the same safety factor.
\*---------------------------------------------------------------------------*/

#include "integratorModel.H"
#include "addToRunTimeSelectionTable.H"
#include "validEntries.H"

namespace Foam
{
namespace ddaFoam
{

class verletCopyIntegratorModel
:
    public integratorModel
{
    dda::ExplicitSettings settings_;

public:

    TypeName("verletCopy");

    explicit verletCopyIntegratorModel(const dictionary& ddaProperties)
    {
        if (const dictionary* sub = ddaProperties.findDict(typeName))
        {
            settings_.safetyFactor = sub->get<scalar>("safetyFactor");
        }
    }

    const validEntries& subDictEntries() const override
    {
        static const validEntries list
        (
            typeName,
            {{"safetyFactor", mandatory, "-", "step / critical step"}}
        );
        return list;
    }

    std::unique_ptr<dda::Integrator> newIntegrator() const override
    {
        return std::make_unique<dda::ExplicitIntegrator>(settings_);
    }

    integratorSettings settings() const override
    {
        integratorSettings s;
        // a name the library's makeIntegrator does not know: a threshold search
        // that did not build its integrators with newIntegrator() would fail
        s.name = typeName;
        s.explicitSettings = settings_;
        return s;
    }
};

defineTypeNameAndDebug(verletCopyIntegratorModel, 0);
addToRunTimeSelectionTable
(
    integratorModel,
    verletCopyIntegratorModel,
    dictionary
);

} // End namespace ddaFoam
} // End namespace Foam

// ************************************************************************* //
