#pragma once
// The mean-velocity law behind the drag and lift of a grain resting on a bed (physics.md,
// "Drag and lift laws"): from the friction velocity u* and the grain diameter d, the fluid
// velocity V_f at the grain centre z = d/2, the shear rate G = du/dz there, and the forces they
// give. The library's laws implement it (LingFluidForces.hpp: "ling", the paper's switch, and
// "spalding"); a user's law derives from it and is set in FluidForceSettings::velocityLaw, which
// then replaces FluidForceSettings::velocityModel wherever the library computes the forces on a
// grain of the bed (lingForces: the threshold searches, the coupling, lingCriterion). A user's
// law is taken to be continuous in u*: lingCriticalShear brackets its threshold from u* = 0.

namespace dda {

struct Fluid;
struct FluidForceSettings;
struct GrainFlowForces;

class VelocityLaw
{
public:
    virtual ~VelocityLaw() = default;

    //! The law's name in tables and messages ("ling", "spalding", a user's)
    virtual const char* name() const = 0;

    //! Forces [N] on a sphere of diameter d [m, > 0] resting on a bed at friction velocity
    //! uStar [m/s, >= 0, finite; checked before the call], with V_f [m/s], G [1/s], C_d [-],
    //! Re_p [-] and the regime flag of GrainFlowForces. settings carries laminarLimit,
    //! liftCoefficient and the drag cap. A law of V_f and G alone returns
    //! sampledFlowForces(V_f, G, ...).
    virtual GrainFlowForces forces(double uStar, double d, const Fluid& fluid,
                                   const FluidForceSettings& settings) const = 0;
};

//! The forces of a sampled velocity Vf [m/s] >= 0 and shear rate G [1/s] >= 0 at the centre of
//! a grain of diameter d [m]: Schiller-Naumann drag with the Newton cap and Saffman lift
//! (physics.md, Drag and lift laws), as the paper's turbulent law and Spalding's use them.
GrainFlowForces sampledFlowForces(double Vf, double G, double d, const Fluid& fluid,
                                  const FluidForceSettings& settings, bool laminar);

//! The law of settings: settings.velocityLaw when set, otherwise the library's law of
//! settings.velocityModel.
const VelocityLaw& velocityLawOf(const FluidForceSettings& settings);

//! true for the paper's switch (velocityModel lingSwitch, no velocityLaw): the forces jump at
//! Re* = laminarLimit; every other law is one law at every Re*.
bool jumpsAtLaminarLimit(const FluidForceSettings& settings);

} // namespace dda
