#pragma once
// Internal (not installed): the bracketing search on u* that SingleGrainThreshold (disc and
// polygon grains) and LandformThreshold share (SingleGrainThreshold.hpp, "Searches"):
// bracket from theta 0.3x .. 3x of the estimate, expanded by 2x in u* (4x in theta) until it
// brackets, then halved in log u* until (theta_hi - theta_lo)/mean <= relativeWidth.

#include <cmath>

namespace dda {
namespace detail {

template<class Result>
struct Bracket
{
    double lo = 0.0, hi = 0.0;  //!< still at lo, moving at hi [m/s]
    Result atHi;                //!< the run at hi
};

//! run(u) -> Result (with bool .moving): one run, counted by the caller.
//! theta(u) -> double: the Shields number of u.
//! budget(what, lo, hi): called before every run after the first one or two; throws when the
//! run budget is spent (lo, hi: the current bracket).
template<class Result, class Run, class Theta, class Budget>
Bracket<Result> bisectThreshold(double relativeWidth, double uStarEstimate, Run&& run,
                                Theta&& theta, Budget&& budget)
{
    // start bracket: theta 0.3x .. 3x of the estimate; expand by 4x in theta (2x in u*)
    double lo = uStarEstimate*std::sqrt(0.3), hi = uStarEstimate*std::sqrt(3.0);
    Result atHi;
    bool haveHi = false;
    Result r = run(lo);
    while (r.moving)
    {
        hi = lo; atHi = r; haveHi = true;
        lo *= 0.5;
        budget("no u* without motion found", lo, hi);
        r = run(lo);
    }
    if (!haveHi)
    {
        atHi = run(hi);
        while (!atHi.moving)
        {
            lo = hi;
            hi *= 2.0;
            budget("no u* with motion found", lo, hi);
            atHi = run(hi);
        }
    }

    // halve in log u* until the bracket in theta is narrow enough
    const auto width = [&] {
        const double tl = theta(lo), th = theta(hi);
        return (th - tl)/(0.5*(th + tl));
    };
    while (width() > relativeWidth)
    {
        budget("the bracket did not narrow to relativeWidth", lo, hi);
        const double mid = std::sqrt(lo*hi);
        r = run(mid);
        if (r.moving) { hi = mid; atHi = r; }
        else lo = mid;
    }
    Bracket<Result> b;
    b.lo = lo;
    b.hi = hi;
    b.atHi = atHi;
    return b;
}

} // namespace detail
} // namespace dda
