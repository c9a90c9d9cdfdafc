#include "dda/IntegratorFactory.hpp"
#include "dda/EnergyConsistentIntegrator.hpp"
#include "dda/Error.hpp"

namespace dda {

std::vector<std::string> integratorNames()
{
    return {"explicit", "energyConsistent"};
}

std::unique_ptr<Integrator> makeIntegrator(const std::string& name,
                                           const ExplicitSettings& explicitSettings,
                                           const ImplicitSettings& implicitSettings)
{
    if (name == "explicit") return std::make_unique<ExplicitIntegrator>(explicitSettings);
    if (name == "energyConsistent") return std::make_unique<EnergyConsistentIntegrator>(implicitSettings);
    std::string valid;
    for (const std::string& n : integratorNames()) valid += (valid.empty() ? "" : ", ") + n;
    throw Error("dda::makeIntegrator: unknown integrator '" + name + "'; valid integrators are " + valid);
}

} // namespace dda
