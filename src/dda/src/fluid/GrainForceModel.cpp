#include "dda/GrainForceModel.hpp"
#include "common/Checks.hpp"

namespace dda {

GrainForceModel::GrainForceModel(const Fluid& fluid, const FluidForceSettings& settings,
                                 ParticleShape shape, const char* who)
:
    fluid_(fluid),
    settings_(settings),
    shape_(shape)
{
    detail::Checks{who}.requireFluid(fluid);
}

} // namespace dda
