#pragma once
// Selects an integrator by the name a case gives (ddaProperties: integrator explicit;).

#include "dda/ExplicitIntegrator.hpp"
#include "dda/Integrator.hpp"

#include <memory>
#include <string>
#include <vector>

namespace dda {

//! "explicit", "energyConsistent"
std::vector<std::string> integratorNames();

//! The integrator called name; throws dda::Error listing the valid names for any other.
std::unique_ptr<Integrator> makeIntegrator(const std::string& name,
                                           const ExplicitSettings& explicitSettings = {},
                                           const ImplicitSettings& implicitSettings = {});

} // namespace dda
