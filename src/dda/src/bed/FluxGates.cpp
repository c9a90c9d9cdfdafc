#include "dda/FluxGates.hpp"

#include "dda/Error.hpp"

#include <cmath>
#include <sstream>
#include <utility>

namespace dda {

FluxDomain::Exit FluxDomain::exit(double s, double h) const
{
    if (h < hFloor) return Exit::belowFloor;
    if (period > 0.0) return Exit::none;
    if (s < sMin) return Exit::upstreamEnd;
    if (s > sMax) return Exit::downstreamEnd;
    return Exit::none;
}


const char* toString(FluxDomain::Exit exit)
{
    switch (exit)
    {
        case FluxDomain::Exit::belowFloor:    return "below the floor";
        case FluxDomain::Exit::upstreamEnd:   return "beyond the upstream end of the bed";
        case FluxDomain::Exit::downstreamEnd: return "beyond the downstream end of the bed";
        case FluxDomain::Exit::none:          break;
    }
    return "in the domain";
}


FluxGates::FluxGates(std::vector<double> gates, double period)
:
    gates_(std::move(gates)),
    period_(period)
{
    if (!(period_ >= 0.0) || !std::isfinite(period_))
    {
        std::ostringstream msg;
        msg << "FluxGates: the period must be finite and >= 0, found " << period_;
        throw Error(msg.str());
    }
    for (std::size_t k = 0; k < gates_.size(); ++k)
    {
        std::ostringstream msg;
        if (!std::isfinite(gates_[k]))
        {
            msg << "FluxGates: gate " << k << " is not finite: " << gates_[k];
        }
        else if (k > 0 && !(gates_[k] > gates_[k - 1]))
        {
            msg << "FluxGates: the gates must increase strictly, gate " << k << " ("
                << gates_[k] << " m) follows " << gates_[k - 1] << " m";
        }
        // (the two ends of a periodic bed, taken from mesh points, may be a
        // period apart only to round-off)
        else if (period_ > 0.0 && gates_[k] - gates_[0] > period_*(1.0 + 1e-12))
        {
            msg << "FluxGates: gate " << k << " (" << gates_[k] << " m) is more than one"
                << " period (" << period_ << " m) from the first (" << gates_[0] << " m)";
        }
        if (!msg.str().empty()) throw Error(msg.str());
    }
}


long FluxGates::side(double g, double s) const
{
    if (period_ > 0.0) return long(std::floor((s - g)/period_));
    return s >= g ? 1 : 0;
}


long FluxGates::crossings(std::size_t k, double s0, double s1) const
{
    const double g = gates_[k];
    // the wraps of the step: a disc moves less than half a period in one step
    const long w = period_ > 0.0 ? std::lround((s0 - s1)/period_) : 0;
    return side(g, s1) + w - side(g, s0);
}


void FluxGates::add
(
    double s0,
    double s1,
    double weight,
    std::vector<double>& amount,
    std::vector<long>& count
) const
{
    for (std::size_t k = 0; k < gates_.size(); ++k)
    {
        const long c = crossings(k, s0, s1);
        if (c == 0) continue;
        count[k] += c;
        amount[k] += double(c)*weight;
    }
}

} // namespace dda
