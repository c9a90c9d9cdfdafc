#pragma once
// Fluid forces on the exposed grains of a bed, discs and polygons alike (BedBodies.hpp):
// each exposed grain sees a local friction velocity u* and a flow direction along the bed;
// it gets Ling's drag along the flow and lift along the bed normal, both at its centre (a
// polygon: its centroid, with the sphere of its equivalent diameter d_eq = sqrt(4 A/pi), as
// the prescribed-shear polygon threshold, PolygonGrain.hpp) (paper section 5: no torque), with the laws of LingFluidForces.hpp (physics.md,
// "Drag and lift laws"; the velocity model, lingSwitch or spalding, is in FluidForceSettings).
//
// Units. The Ling laws give the force on a sphere of diameter d, in N.
//  sphere  : extFx/extFy [N] = the sphere force.
//  cylinder: extFx/extFy [N/m] (per metre of depth) = the sphere force times
//            V_cylinder/V_sphere = (pi d^2/4)/(pi d^3/6) = 3/(2 d) [1/m].
//            Why: the disc then carries the same fluid force per unit volume as the sphere
//            it stands for, so force/submerged-weight - and hence the threshold Shields
//            number of LingCriterion.hpp - is the same for both shapes; only the DDA's
//            inertia (I = m d^2/8 against m d^2/10) differs. Scaling by 1/d instead would
//            make a cylinder's F/W 2/3 of the sphere's and its threshold theta 1.5 times
//            higher in the drag-dominated regime, with no physical reason (a cylinder's own
//            2D drag laws, Lamb/Oseen, are different laws altogether, not a rescaling).
//
// Scenes pay only for what they use: a World knows nothing of fluid forces; an adapter builds
// a GrainFluidForces only when the case has a fluidForces entry (makeGrainFluidForces), and
// then needs the fluid (throws otherwise).
//
//     auto forces = dda::makeGrainFluidForces(world.settings, fluidForceSettingsOrNullopt);
//     if (forces) forces->apply(world, exposedGrains);     // before each step
//
// Sign conventions: flow and normal are unit vectors in the x-y plane, normal pointing away
// from the bed (into the fluid), flow along the bed (normal . flow = 0).

#include "dda/Fluid.hpp"
#include "dda/GrainForceModel.hpp"
#include "dda/LingFluidForces.hpp"
#include "dda/ParticleShape.hpp"

#include <cstddef>
#include <optional>
#include <vector>

namespace dda {

class World;
struct Disc;
struct SceneSettings;

//! One exposed grain and the flow it sees.
struct ExposedGrain
{
    std::size_t disc = 0;  //!< body index (BedBodies.hpp): discs, then polygons
    double uStar = 0.0;    //!< local friction velocity u* [m/s], >= 0
    double flowX = 1.0;    //!< flow direction along the bed, unit vector [-]
    double flowY = 0.0;
    double normalX = 0.0;  //!< bed normal, unit vector pointing into the fluid [-]
    double normalY = 1.0;
};

//! The load on one disc and the flow sample behind it.
struct GrainLoad
{
    double fx = 0.0;      //!< [N] (sphere) or [N/m] (cylinder)
    double fy = 0.0;      //!< [N] (sphere) or [N/m] (cylinder)
    double drag = 0.0;    //!< along the flow, same unit as fx
    double lift = 0.0;    //!< along the normal, same unit as fx
    GrainFlowForces sphere{};  //!< Ling's sphere forces [N] and the sampled V_f, G, C_d, Re_p
};

class GrainFluidForces : public GrainForceModel
{
public:
    //! Throws dda::Error for fluid.rho <= 0 or fluid.nu <= 0 (or non-finite).
    GrainFluidForces(const Fluid& fluid, const FluidForceSettings& settings, ParticleShape shape)
    :
        GrainForceModel(fluid, settings, shape, "dda::GrainFluidForces")
    {}

    //! Load on a disc of diameter d [m] (see the file comment for units). Throws dda::Error
    //! for u* < 0 or non-finite, d <= 0, a zero or non-finite direction, or flow and normal not
    //! perpendicular (|flow . normal| > 1e-6 after normalising; they are normalised here).
    GrainLoad load(double d, const ExposedGrain& grain) const;

    //! Sets extFx, extFy of every listed body (disc or polygon, BedBodies.hpp) to
    //! loadFactor x load(d) with d its diameter or d_eq (loadFactor in [0, 1] lets a caller
    //! ramp the load in). extTorque and the bodies not listed are left alone (the forces act
    //! at the centre). Returns the loads, in the order of grains. Throws dda::Error for a body
    //! index out of range (nothing is changed then) or as load().
    std::vector<GrainLoad> apply(World& world, const std::vector<ExposedGrain>& grains,
                                 double loadFactor = 1.0) const;
};

//! The scene's fluid-force model: none (std::nullopt) when forces is empty; otherwise one
//! built from scene.fluid and scene.shape. Throws dda::Error when forces are asked for and
//! the scene has no fluid ("fluidForces needs a fluid { rho; nu; }").
std::optional<GrainFluidForces> makeGrainFluidForces(const SceneSettings& scene,
                                                     const std::optional<FluidForceSettings>& forces);

} // namespace dda
