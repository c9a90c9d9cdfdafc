#pragma once
// The part the fluid's load models on one grain share (GrainFluidForces.hpp on the bed,
// FlightDrag.hpp in flight): the fluid, the laws' settings and the grain shape, checked when
// a model is built, and the shape's factor from the sphere force (the units:
// GrainFluidForces.hpp).

#include "dda/Fluid.hpp"
#include "dda/LingFluidForces.hpp"
#include "dda/ParticleShape.hpp"

namespace dda {

//! What a model of the fluid's load on a grain holds (GrainFluidForces on the bed,
//! FlightDrag in flight): the fluid, the laws' settings and the grain shape, with the shape's
//! factor from the sphere force.
class GrainForceModel
{
public:
    //! Factor from the sphere force [N] to the grain's load: 1 (sphere) or 3/(2 d) [1/m].
    double shapeFactor(double d) const { return sphereForceFactor(shape_, d); }

    const Fluid& fluid() const { return fluid_; }
    const FluidForceSettings& settings() const { return settings_; }
    ParticleShape shape() const { return shape_; }

protected:
    //! Throws dda::Error "<who>: ..." for fluid.rho <= 0 or fluid.nu <= 0 (or non-finite).
    GrainForceModel(const Fluid& fluid, const FluidForceSettings& settings, ParticleShape shape,
                    const char* who);

    Fluid fluid_;
    FluidForceSettings settings_;
    ParticleShape shape_;
};

} // namespace dda
