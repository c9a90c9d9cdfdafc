// The flight rule: clearance above the bed, contacts, the time above (BedMembership.hpp).

#include "dda/BedMembership.hpp"
#include "dda/Error.hpp"
#include "common/Checks.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace dda {

void checkFlightSettings(const FlightSettings& s)
{
    if (!(s.liftOffHeight > 0.0) || !std::isfinite(s.liftOffHeight))
    {
        std::ostringstream os;
        os << "liftOffHeight must be > 0 (a fraction of the grain diameter), got "
           << s.liftOffHeight;
        throw Error(os.str());
    }
    if (!(s.liftOffTime >= 0.0) || !std::isfinite(s.liftOffTime))
    {
        std::ostringstream os;
        os << "liftOffTime must be >= 0 [s], got " << s.liftOffTime;
        throw Error(os.str());
    }
}


BedMembership::BedMembership(double nx, double ny, const FlightSettings& settings)
:
    settings_(settings)
{
    detail::Checks{"dda::BedMembership"}.unitBedNormal(nx, ny, nx_, ny_);
    checkFlightSettings(settings_);
}


int BedMembership::nInFlight() const
{
    int n = 0;
    for (char b : inBed_) n += b ? 0 : 1;
    return n;
}


void BedMembership::setState(std::size_t i, bool inFlight, double timeAbove)
{
    inBed_[i] = inFlight ? 0 : 1;
    timeAbove_[i] = timeAbove;
}


void BedMembership::setState(std::size_t i, bool inFlight, double timeAbove, double clearance)
{
    setState(i, inFlight, timeAbove);
    clearance_[i] = clearance;
}


void BedMembership::assign(std::vector<char> inBed, std::vector<double> timeAbove)
{
    if (inBed.size() != timeAbove.size())
    {
        std::ostringstream os;
        os << "dda::BedMembership::assign: " << inBed.size() << " memberships and "
           << timeAbove.size() << " times above";
        throw Error(os.str());
    }
    clearance_.assign(inBed.size(), INFINITY);
    inBed_.swap(inBed);
    timeAbove_.swap(timeAbove);
}


void BedMembership::measure(const World& world)
{
    const std::vector<Disc>& discs = world.discs;
    const std::size_t n = discs.size();
    const double tx = ny_, ty = -nx_;
    cs_.resize(n); ch_.resize(n); top_.resize(n);
    double rMax = 0.0, sMin = INFINITY, sMax = -INFINITY;
    for (std::size_t i = 0; i < n; ++i)
    {
        cs_[i] = discs[i].x*tx + discs[i].y*ty;
        ch_[i] = discs[i].x*nx_ + discs[i].y*ny_;
        top_[i] = ch_[i] + discs[i].radius();
        rMax = std::max(rMax, discs[i].radius());
        if (!inBed_[i]) continue;
        // the buckets span the bed only: a grain in flight far away (one that left the
        // domain) costs no buckets
        sMin = std::min(sMin, cs_[i]);
        sMax = std::max(sMax, cs_[i]);
    }
    clearance_.assign(n, INFINITY);
    touches_.assign(n, 0);
    if (n == 0) return;
    if (!(sMax >= sMin)) sMin = sMax = 0.0;   // no grain in the bed

    // bed discs in buckets of their centre's s, width >= 2 r_max, highest top first: a disc's
    // candidates lie within r_i + r_max, and a bucket is left as soon as the lower bound
    // h_i - r_i - top_j of the drop onto j cannot beat the best so far
    // (at most 4 n + 1 buckets: wider ones when the discs are spread far apart)
    const double span = sMax - sMin;
    const double w = std::max(2.0*rMax, span/(4.0*double(n)));
    const int nb = std::isfinite(span) ? static_cast<int>(std::floor(span/w)) + 1 : 1;
    // clamped as doubles first: a grain far from the bed gives an empty range
    auto bucket = [&](double v)
    {
        if (nb == 1) return 0;
        const double k = std::floor((v - sMin)/w);
        return k < 0.0 ? -1 : (k > nb ? nb : static_cast<int>(k));
    };
    buckets_.assign(nb, {});
    for (std::size_t j = 0; j < n; ++j)
    {
        if (!inBed_[j]) continue;
        buckets_[std::clamp(bucket(cs_[j]), 0, nb - 1)].push_back(int(j));
    }
    for (std::vector<int>& b : buckets_)
    {
        std::sort(b.begin(), b.end(), [&](int a, int c)
        {
            return top_[a] > top_[c] || (top_[a] == top_[c] && a < c);
        });
    }

    for (std::size_t i = 0; i < n; ++i)
    {
        if (discs[i].fixed) continue;
        const double ri = discs[i].radius();
        double best = INFINITY;
        const int b0 = std::max(0, bucket(cs_[i] - ri - rMax));
        const int b1 = std::min(nb - 1, bucket(cs_[i] + ri + rMax));
        for (int b = b0; b <= b1; ++b)
        {
            for (int j : buckets_[b])
            {
                if (ch_[i] - ri - top_[j] >= best) break;
                if (std::size_t(j) == i) continue;
                const double reach = ri + discs[j].radius();
                const double ds = cs_[i] - cs_[j];
                if (std::abs(ds) >= reach) continue;
                best = std::min(best, ch_[i] - ch_[j] - std::sqrt(reach*reach - ds*ds));
            }
        }
        for (const Wall& wall : world.walls)
        {
            best = std::min(best, closestPoint(wall, discs[i].x, discs[i].y).distance - ri);
        }
        clearance_[i] = best;
    }

}


void BedMembership::markContacts(const World& world)
{
    for (const Contact& c : world.contacts.contacts)
    {
        if (!(c.gN < 0.0)) continue;
        // a pair with a polygon is keyed by the polygon (i); polygons are grains of the bed
        if (c.kind == ContactKind::polygonDisc) { touches_[c.k] = 1; continue; }
        if (polygonKind(c.kind)) continue;
        if (c.wall) { touches_[c.i] = 1; continue; }
        if (inBed_[c.k]) touches_[c.i] = 1;
        if (inBed_[c.i]) touches_[c.k] = 1;
    }
}


bool BedMembership::clearOfBed(const World& world, std::size_t i) const
{
    return !touches_[i] && clearance_[i] > settings_.liftOffHeight*world.discs[i].d;
}


void BedMembership::initialise(const World& world)
{
    const std::size_t n = world.discs.size();
    inBed_.assign(n, 1);
    timeAbove_.assign(n, 0.0);
    measure(world);
    markContacts(world);
    for (std::size_t i = 0; i < n; ++i)
    {
        if (!world.discs[i].fixed && clearOfBed(world, i)) inBed_[i] = 0;
    }
}


void BedMembership::checkSize(const World& world) const
{
    if (world.discs.size() != inBed_.size())
    {
        std::ostringstream os;
        os << "dda::BedMembership: " << world.discs.size() << " discs, initialised with "
           << inBed_.size();
        throw Error(os.str());
    }
}


void BedMembership::update(const World& world, double dt)
{
    checkSize(world);
    measure(world);
    markContacts(world);
    apply(world, dt);
}


void BedMembership::update(const World& world, const std::vector<std::pair<int, int>>& touching,
                           double dt)
{
    checkSize(world);
    measure(world);
    const int n = int(inBed_.size());
    for (const std::pair<int, int>& p : touching)
    {
        const int i = p.first, k = p.second;
        if (i < 0 || i >= n || k >= n)
        {
            std::ostringstream os;
            os << "dda::BedMembership: touching pair (" << i << ", " << k << ") outside the "
               << n << " discs";
            throw Error(os.str());
        }
        if (k < 0) { touches_[i] = 1; continue; }
        if (inBed_[k]) touches_[i] = 1;
        if (inBed_[i]) touches_[k] = 1;
    }
    apply(world, dt);
}


void BedMembership::apply(const World& world, double dt)
{
    std::vector<char> next(inBed_);
    for (std::size_t i = 0; i < inBed_.size(); ++i)
    {
        if (world.discs[i].fixed) continue;
        const bool clear = clearOfBed(world, i);
        if (!inBed_[i])
        {
            if (!clear) { next[i] = 1; timeAbove_[i] = 0.0; }
            continue;
        }
        timeAbove_[i] = clear ? timeAbove_[i] + dt : 0.0;
        if (clear && timeAbove_[i] >= settings_.liftOffTime) next[i] = 0;
    }
    inBed_.swap(next);
}

} // namespace dda
