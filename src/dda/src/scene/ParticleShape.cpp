#include "dda/ParticleShape.hpp"

#include <cmath>

namespace dda {

namespace { constexpr double pi = 3.14159265358979323846; }

double grainVolume(ParticleShape shape, double d)
{
    return shape == ParticleShape::sphere ? pi*d*d*d/6.0 : pi*d*d/4.0;
}

double grainMass(ParticleShape shape, double d, double rho)
{
    return rho*grainVolume(shape, d);
}

double grainInertia(ParticleShape shape, double d, double rho)
{
    const double m = grainMass(shape, d, rho);
    return shape == ParticleShape::sphere ? m*d*d/10.0 : m*d*d/8.0;
}

const char* toString(ParticleShape shape)
{
    return shape == ParticleShape::sphere ? "sphere" : "cylinder";
}

bool parseParticleShape(const std::string& word, ParticleShape& shape)
{
    if (word == "sphere")   { shape = ParticleShape::sphere;   return true; }
    if (word == "cylinder") { shape = ParticleShape::cylinder; return true; }
    return false;
}

} // namespace dda
