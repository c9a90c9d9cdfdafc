#pragma once
// Sediment flux through gates across the bed: the counting of a disc's crossings from its
// centre's bed coordinate before and after a step, and the test of whether it is still in the
// domain. Pure arithmetic: the adapter (src/ddaFoamCoupling/coupling/sedimentFlux) feeds it the
// discs' positions along the bed tangent t (Exposure.hpp: s = p.t, h = p.n).
//
// Gates. A gate is the line s = g across the bed, g along t [m]. A centre at s is downstream of
// gate g when s >= g (a centre exactly on the gate counts as downstream). The crossings of a
// disc over a step are counted from its positions at the start and the end of the step only:
//     non-periodic:  c = side(s1) - side(s0),   side(s) = 1 if s >= g else 0,
// so +1 downstream, -1 upstream, and a disc that crosses a gate and comes back within the step
// (or crosses it three times) counts the net sign, 0 (or +-1). The sum over the steps
// telescopes: a disc's total is side(s_end) - side(s_start), exactly, whatever the steps.
//
// Periodic bed (period L > 0, the discs' centres wrapped into one period): the gates repeat
// every L; side(s) = floor((s - g)/L) counts the images of the gate at or below s, and a disc
// that wrapped during the step (w = round((s0 - s1)/L) = +1 downstream across the seam, -1
// upstream; it moved less than L/2 in the step) crosses c = side(s1) + w - side(s0) times.
// This is the count along its unwrapped path s0 -> s1 + w L, and it still telescopes (the w
// are integers, no round-off in the unwrapping). A gate on the seam counts the discs that
// wrap.
//
// Flux. Weighting each crossing with the disc's size gives the sediment flux: the adapter uses
// the disc's area pi d^2/4 [m^2] (a 2D disc's volume per unit width), so that the weighted sum
// over a step, divided by the step, is the volume flux per unit width q [m^2/s].

#include <cstddef>
#include <vector>

namespace dda {

//! Where a disc counts as in the domain: between the ends of the bed (non-periodic) and above
//! a floor (below it nothing holds a grain: it has left for good).
struct FluxDomain
{
    double sMin = 0.0;    //!< upstream end of the bed along t [m]
    double sMax = 0.0;    //!< downstream end of the bed along t [m], > sMin
    double hFloor = 0.0;  //!< lowest height along n a centre may have [m]
    double period = 0.0;  //!< > 0: the bed is periodic with this period [m]; its ends are no exits

    //! Why a centre at (s, h) is out of the domain.
    enum class Exit { none, belowFloor, upstreamEnd, downstreamEnd };

    //! none when (s, h) is in the domain; a centre exactly on an end or on the floor is in.
    Exit exit(double s, double h) const;
};

//! "below the floor" / "beyond the upstream end" / ... ; "in the domain" for none.
const char* toString(FluxDomain::Exit exit);

class FluxGates
{
public:
    //! Gates g [m] along t, finite and strictly increasing; period L >= 0 [m] (0: none), and
    //! with a period all gates within one period (g_last - g_first <= L, to 1e-12 L). Throws dda::Error
    //! naming the gate's index and value otherwise.
    explicit FluxGates(std::vector<double> gates, double period = 0.0);

    std::size_t size() const { return gates_.size(); }
    double gate(std::size_t k) const { return gates_[k]; }  //!< [m]
    const std::vector<double>& gates() const { return gates_; }
    double period() const { return period_; }              //!< [m], 0: none

    //! Net signed crossings of gate k by a centre at s0 at the start of a step and s1 at its
    //! end (wrapped into the same period as s0's when periodic): + downstream.
    long crossings(std::size_t k, double s0, double s1) const;

    //! For every gate k: count[k] += c_k and amount[k] += c_k weight, c_k = crossings(k, s0,
    //! s1). Both vectors have size() entries.
    void add
    (
        double s0,
        double s1,
        double weight,
        std::vector<double>& amount,
        std::vector<long>& count
    ) const;

private:
    long side(double g, double s) const;

    std::vector<double> gates_;
    double period_;
};

} // namespace dda
