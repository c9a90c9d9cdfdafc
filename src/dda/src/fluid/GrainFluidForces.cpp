#include "dda/GrainFluidForces.hpp"
#include "dda/Error.hpp"
#include "common/Checks.hpp"
#include "dda/World.hpp"
#include "dda/BedBodies.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace dda {

namespace {

// Unit vector of (x, y); throws for a zero or non-finite one.
void normalise(double& x, double& y, const char* what)
{
    const double n = std::hypot(x, y);
    if (!(n > 0.0) || !std::isfinite(n))
    {
        std::ostringstream os;
        os << "dda::GrainFluidForces: " << what << " (" << x << ", " << y
           << ") must be a finite non-zero vector";
        throw Error(os.str());
    }
    x /= n;
    y /= n;
}

} // namespace

GrainLoad GrainFluidForces::load(double d, const ExposedGrain& grain) const
{
    if (!(grain.uStar >= 0.0) || !std::isfinite(grain.uStar))
    {
        std::ostringstream os;
        os << "dda::GrainFluidForces: u* of disc " << grain.disc << " must be finite and >= 0, got "
           << grain.uStar << " m/s";
        throw Error(os.str());
    }
    if (!(d > 0.0) || !std::isfinite(d))
    {
        std::ostringstream os;
        os << "dda::GrainFluidForces: diameter of disc " << grain.disc << " must be > 0, got " << d;
        throw Error(os.str());
    }
    double fx = grain.flowX, fy = grain.flowY, nx = grain.normalX, ny = grain.normalY;
    normalise(fx, fy, "flow direction");
    normalise(nx, ny, "bed normal");
    if (std::abs(fx*nx + fy*ny) > 1e-6)
    {
        std::ostringstream os;
        os << "dda::GrainFluidForces: flow direction (" << fx << ", " << fy
           << ") of disc " << grain.disc << " is not along the bed (normal (" << nx << ", " << ny
           << "), flow . normal = " << fx*nx + fy*ny << ")";
        throw Error(os.str());
    }

    GrainLoad l;
    try
    {
        l.sphere = lingForces(grain.uStar, d, fluid_, settings_);
    }
    catch (const std::invalid_argument& e)
    {
        throw Error(std::string("dda::GrainFluidForces: ") + e.what());
    }
    // paper section 5: drag along the flow, lift along the normal, both at the centre
    const double k = shapeFactor(d);
    l.drag = k*l.sphere.drag;
    l.lift = k*l.sphere.lift;
    l.fx = l.drag*fx + l.lift*nx;
    l.fy = l.drag*fy + l.lift*ny;
    return l;
}

std::vector<GrainLoad> GrainFluidForces::apply(World& world, const std::vector<ExposedGrain>& grains,
                                               double loadFactor) const
{
    std::vector<GrainLoad> loads;
    loads.reserve(grains.size());
    const std::size_t nBodies = bodyCount(world);
    // compute everything first: a bad grain leaves the World untouched
    for (const ExposedGrain& g : grains)
    {
        if (g.disc >= nBodies)
        {
            std::ostringstream os;
            os << "dda::GrainFluidForces: body index " << g.disc << " out of range (the scene has "
               << world.discs.size() << " discs and " << world.polygons.size() << " polygons)";
            throw Error(os.str());
        }
        loads.push_back(load(bodyDiameter(world, g.disc), g));
    }
    for (std::size_t a = 0; a < grains.size(); ++a)
    {
        setBodyForce(world, grains[a].disc, loadFactor*loads[a].fx, loadFactor*loads[a].fy);
    }
    return loads;
}

std::optional<GrainFluidForces> makeGrainFluidForces(const SceneSettings& scene,
                                                     const std::optional<FluidForceSettings>& forces)
{
    if (!forces) return std::nullopt;
    if (!scene.fluid)
        throw Error("dda::GrainFluidForces: fluidForces needs a fluid { rho; nu; } in the scene");
    return GrainFluidForces(*scene.fluid, *forces, scene.shape);
}

} // namespace dda
