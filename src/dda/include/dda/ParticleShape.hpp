#pragma once
// How a 2D disc stands for a 3D grain (physics.md, "Grain shape in a 2D model").
//  sphere  : a sphere whose centre stays in the plane, V = pi d^3/6, I = m d^2/10
//  cylinder: a disc of unit depth,                      V = pi d^2/4, I = m d^2/8
// Volumes, masses and inertias of a cylinder are per metre of depth.

#include <string>

namespace dda {

enum class ParticleShape { sphere, cylinder };

//! Volume of one grain of diameter d [m] -> [m^3] (sphere) or [m^2] (cylinder).
double grainVolume(ParticleShape shape, double d);

//! Mass [kg] (or [kg/m] for cylinders) of a grain of diameter d and density rho.
double grainMass(ParticleShape shape, double d, double rho);

//! Moment of inertia about the centre [kg m^2] (or per metre for cylinders).
double grainInertia(ParticleShape shape, double d, double rho);

//! "sphere" / "cylinder"
const char* toString(ParticleShape shape);

//! Parses "sphere" / "cylinder"; returns false for anything else.
bool parseParticleShape(const std::string& word, ParticleShape& shape);

} // namespace dda
