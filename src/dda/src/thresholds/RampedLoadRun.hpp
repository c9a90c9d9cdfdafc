#pragma once
// Internal (not installed): the run of the single-grain threshold searches that
// SingleGrainThreshold with a disc or a polygon grain (PolygonGrain.hpp) shares
// (SingleGrainThreshold.hpp, "One run"): the flow load of the grain ramped in smoothly over
// nRamp steps, (1 - cos)/2 at each step's mid time so that the contact springs stay
// quasi-static, then held for nWindow steps; the grain moves when its centre has left its
// start by more than tolerance, and the run stops there. The mode of motion: lifting when the
// grain touches nothing then, rolling when its rotation times d/2 exceeds half its
// displacement, else sliding.

#include "dda/Error.hpp"
#include "dda/GrainFluidForces.hpp"
#include "dda/SingleGrainThreshold.hpp"

#include <cmath>
#include <string>

namespace dda {
namespace detail {

//! grain() -> the loaded body of the scene being stepped (x, y, theta, extFx, extFy);
//! step() advances the scene by one step; touching() -> whether the grain has a contact;
//! failed(n, e) is called (and must throw) when step n (1-based) throws e.
template<class Body, class Grain, class Step, class Touching, class Failed>
MotionResult rampedLoadRun(double uStar, const GrainLoad& load, const Body& start, Grain&& grain,
                           Step&& step, Touching&& touching, Failed&& failed, long nRamp,
                           long nWindow, double dt, double d, double tolerance)
{
    constexpr double pi = 3.14159265358979323846;
    const long total = nRamp + nWindow;
    MotionResult result;
    result.uStar = uStar;
    double displacement = 0.0;
    long n = 0;
    for (; n < total; ++n)
    {
        // smooth ramp (1 - cos)/2 at the step's mid time, then the full load
        const double f = n < nRamp ? 0.5*(1.0 - std::cos(pi*(n + 0.5)/double(nRamp))) : 1.0;
        grain().extFx = f*load.fx;
        grain().extFy = f*load.fy;
        try
        {
            step();
        }
        catch (const Error& e)
        {
            failed(n + 1, e);
        }
        displacement = std::hypot(grain().x - start.x, grain().y - start.y);
        if (displacement > tolerance)
        {
            ++n;
            result.moving = true;
            break;
        }
    }
    result.steps = n;
    result.time = n*dt;
    result.displacement = displacement/d;
    result.rotation = grain().theta - start.theta;
    if (result.moving)
    {
        if (!touching())
            result.mode = MotionMode::lifting;
        else if (std::abs(result.rotation)*0.5*d > 0.5*displacement)
            result.mode = MotionMode::rolling;
        else
            result.mode = MotionMode::sliding;
    }
    return result;
}

} // namespace detail
} // namespace dda
