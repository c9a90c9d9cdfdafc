#pragma once
// Internal (not installed): DDA's practice of cutting a step that does not converge
// (physics.md, "Friction and DDA's own practice"), for the implicit integrator
// (EnergyConsistentIntegrator.cpp). Each piece is itself energy consistent, so the whole step
// is.

#include <algorithm>
#include <cmath>
#include <vector>

namespace dda {
namespace detail {

//! Advances over dt by pieces: the whole step first (depth 0); a piece of depth d that fails
//! is done as two pieces of depth d + 1 (size dt/2^(d+1)), in time order, down to depth
//! maxCuts.
//! attempt(h, depth) -> bool: one piece of size h = dt/2^depth; true when it advanced the
//! state, false when it failed with the state left as it was.
//! giveUp(depth): called when a piece of depth >= maxCuts fails; restores the state before
//! the step and throws.
//! Returns the depth of the smallest piece done (0: the step was not cut).
template<class Attempt, class GiveUp>
int halvingSteps(double dt, int maxCuts, Attempt&& attempt, GiveUp&& giveUp)
{
    int deepest = 0;
    std::vector<int> todo{0};   // depths of the pieces still to do, the next one last
    while (!todo.empty())
    {
        const int depth = todo.back();
        todo.pop_back();
        if (attempt(std::ldexp(dt, -depth), depth))
        {
            deepest = std::max(deepest, depth);
            continue;
        }
        if (depth >= maxCuts) giveUp(depth);
        todo.push_back(depth + 1);
        todo.push_back(depth + 1);
    }
    return deepest;
}

} // namespace detail
} // namespace dda
