#pragma once
// Internal (not installed): the scene settings the threshold searches build their set-ups with
// (SingleGrainThreshold, its polygon grain, LandformThreshold): gravity -g along y, the fluid
// for buoyancy, the contact law of the run.

#include "dda/World.hpp"

namespace dda {
namespace detail {

inline SceneSettings thresholdScene(ParticleShape shape, double g, const Fluid& fluid,
                                    const ContactSettings& contact)
{
    SceneSettings scene;
    scene.shape = shape;
    scene.gx = 0.0;
    scene.gy = -g;
    scene.fluid = fluid;
    scene.contact = contact;
    return scene;
}

} // namespace detail
} // namespace dda
