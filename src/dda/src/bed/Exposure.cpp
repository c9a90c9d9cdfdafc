// The upper envelope of the disc assembly and the bed-face mapping (Exposure.hpp).

#include "dda/Exposure.hpp"
#include "dda/Error.hpp"
#include "dda/Threads.hpp"
#include "common/Checks.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

namespace dda {

Exposure::Exposure(double nx, double ny)
{
    detail::Checks{"dda::Exposure"}.unitBedNormal(nx, ny, nx_, ny_);
}


void Exposure::setPeriod(double origin, double length)
{
    if (!(length > 0.0) || !std::isfinite(length) || !std::isfinite(origin))
    {
        std::ostringstream os;
        os << "bed period: length " << length << " must be > 0 and the origin " << origin
           << " finite";
        throw Error(os.str());
    }
    periodOrigin_ = origin;
    periodLength_ = length;
}


int Exposure::nExposed() const
{
    int n = 0;
    for (double w : width_) n += w > 0.0 ? 1 : 0;
    return n;
}


double Exposure::height(double s) const
{
    if (!framed_ && circles_.empty())
    {
        throw Error("dda::Exposure::height: an envelope assembled from pieces has no"
                    " discs' frame; update() the exposure from the discs first");
    }
    if (periodic()) s -= periodLength_*std::floor((s - periodOrigin_)/periodLength_);
    const std::size_t k = firstSegmentEndingAfter(s);
    if (k >= segments_.size() || segments_[k].s0 > s || segments_[k].disc < 0) return -INFINITY;
    const int i = segments_[k].disc;
    double cs, ch, r;
    if (framed_)
    {
        if (isPolygonEntry(i)) return polygonTop(i, s);
        cs = cs_[i]; ch = ch_[i]; r = r_[i];
    }
    else
    {
        // assemble checked that every owner has its circle
        const auto c = std::lower_bound
        (
            circles_.begin(), circles_.end(), i,
            [](const EnvelopeCircle& a, int d) { return a.disc < d; }
        );
        cs = c->s; ch = c->h; r = c->r;
    }
    double ds = s - cs;
    if (periodic()) ds -= periodLength_*std::nearbyint(ds/periodLength_);   // the owner's image
    const double q = r*r - ds*ds;
    return ch + std::sqrt(std::max(0.0, q));
}


std::size_t Exposure::firstSegmentEndingAfter(double s) const
{
    const auto it = std::upper_bound
    (
        segments_.begin(), segments_.end(), s,
        [](double v, const EnvelopeSegment& seg) { return v < seg.s1; }
    );
    return static_cast<std::size_t>(it - segments_.begin());
}


void Exposure::addPeriodicImages()
{
    // the discs' centres into [s_p, s_p + L) first (a scene wraps its discs after each step;
    // this keeps the envelope right for positions taken inside one)
    const int n = static_cast<int>(cs_.size());
    const double s0 = periodOrigin_, L = periodLength_;
    for (int i = 0; i < n; ++i)
    {
        cs_[i] -= L*std::floor((cs_[i] - s0)/L);
        // an image wherever the span crosses an end (r < L/2: at most one of the two)
        const double shift = cs_[i] - r_[i] < s0 ? L : cs_[i] + r_[i] > s0 + L ? -L : 0.0;
        if (shift == 0.0) continue;
        cs_.push_back(cs_[i] + shift);
        ch_.push_back(ch_[i]);
        r_.push_back(r_[i]);
        discOf_.push_back(i);
    }
}


void Exposure::addSegment(double s0, double s1, int owner)
{
    if (periodic())
    {
        // only the period is kept: the images stand for the discs beyond its ends
        s0 = std::max(s0, periodOrigin_);
        s1 = std::min(s1, periodOrigin_ + periodLength_);
        if (!(s1 > s0)) return;
    }
    if (!segments_.empty() && segments_.back().disc == owner && segments_.back().s1 == s0)
    {
        segments_.back().s1 = s1;
    }
    else
    {
        segments_.push_back({s0, s1, owner});
    }
}


double Exposure::polygonTop(int i, double s) const
{
    const int first = polyFirst_[i], m = polyCount_[i];
    double top = -INFINITY;
    for (int k = 0; k < m; ++k)
    {
        const int a = first + k, b = first + (k + 1)%m;
        const double lo = std::min(ps_[a], ps_[b]), hi = std::max(ps_[a], ps_[b]);
        // an edge along n is covered by its neighbours' ends
        if (s < lo || s > hi || !(hi > lo)) continue;
        top = std::max(top, ph_[a] + (ph_[b] - ph_[a])*(s - ps_[a])/(ps_[b] - ps_[a]));
    }
    return top;
}


void Exposure::addPolygonCrossings(int i, int j)
{
    const int first = polyFirst_[i], m = polyCount_[i];
    auto inUnit = [](double t) { return t >= 0.0 && t <= 1.0; };
    for (int k = 0; k < m; ++k)
    {
        const int a = first + k, b = first + (k + 1)%m;
        const double es = ps_[b] - ps_[a], eh = ph_[b] - ph_[a];
        if (!isPolygonEntry(j))
        {
            // |a + t e - c_j|^2 = r_j^2, t in [0, 1]
            const double fs = ps_[a] - cs_[j], fh = ph_[a] - ch_[j];
            const double A = es*es + eh*eh, B = fs*es + fh*eh;
            const double C = fs*fs + fh*fh - r_[j]*r_[j];
            const double q = B*B - A*C;
            if (!(A > 0.0) || q < 0.0) continue;
            const double root = std::sqrt(q);
            for (const double t : {(-B - root)/A, (-B + root)/A})
            {
                if (inUnit(t)) breaks_.push_back(ps_[a] + t*es);
            }
            continue;
        }
        const int firstJ = polyFirst_[j], mJ = polyCount_[j];
        for (int l = 0; l < mJ; ++l)
        {
            const int c = firstJ + l, d = firstJ + (l + 1)%mJ;
            const double fs = ps_[d] - ps_[c], fh = ph_[d] - ph_[c];
            const double den = es*fh - eh*fs;
            if (den == 0.0) continue;   // parallel: their ends are breakpoints already
            const double gs = ps_[c] - ps_[a], gh = ph_[c] - ph_[a];
            const double t = (gs*fh - gh*fs)/den, u = (gs*eh - gh*es)/den;
            if (inUnit(t) && inUnit(u)) breaks_.push_back(ps_[a] + t*es);
        }
    }
}


void Exposure::addPolygonEntries(const std::vector<PolygonBody>& polygons, int nDiscs)
{
    const int n = nDiscs + static_cast<int>(polygons.size());
    std::vector<double>& cs = cs_;
    std::vector<double>& ch = ch_;
    std::vector<double>& r = r_;
    // a polygon's entry: its centroid and bounding radius (its s-span lies within
    // cs -+ r, which the buckets and the pair search need), and its vertices
    polyFirst_.assign(n, -1);
    polyCount_.assign(n, 0);
    ps_.clear();
    ph_.clear();
    std::vector<Point2> v;
    for (int p = 0; p < n - nDiscs; ++p)
    {
        const int i = nDiscs + p;
        cs[i] = s(polygons[p].x, polygons[p].y);
        ch[i] = h(polygons[p].x, polygons[p].y);
        r[i] = 0.0;
        discOf_[i] = i;
        polygons[p].worldVertices(v);
        polyFirst_[i] = static_cast<int>(ps_.size());
        polyCount_[i] = static_cast<int>(v.size());
        for (const Point2& q : v)
        {
            ps_.push_back(s(q.x, q.y));
            ph_.push_back(h(q.x, q.y));
            r[i] = std::max(r[i], std::hypot(ps_.back() - cs[i], ph_.back() - ch[i]));
        }
    }
}


void Exposure::update(const std::vector<Disc>& discs)
{
    update(discs, std::vector<PolygonBody>(), std::vector<char>());
}


void Exposure::update(const std::vector<Disc>& discs, const std::vector<char>& inBed)
{
    update(discs, std::vector<PolygonBody>(), inBed);
}


void Exposure::update(const std::vector<Disc>& discs, const std::vector<PolygonBody>& polygons,
                      const std::vector<char>& inBed)
{
    const int nDiscs = static_cast<int>(discs.size());
    const int n = nDiscs + static_cast<int>(polygons.size());
    if (!inBed.empty() && inBed.size() != std::size_t(n))
    {
        std::ostringstream os;
        os << "dda::Exposure: the bed mask has " << inBed.size() << " entries for "
           << discs.size() << " discs";
        if (!polygons.empty()) os << " and " << polygons.size() << " polygons";
        throw Error(os.str());
    }
    if (!polygons.empty() && periodic())
    {
        throw Error("dda::Exposure: a periodic bed takes discs only (the scene's polygons"
                    " have no periodic images)");
    }
    // i runs over the discs and then their periodic images (discOf_: the disc of each)
    auto counted = [&](int i) { return inBed.empty() || inBed[discOf_[i]] != 0; };
    segments_.clear();
    width_.assign(n, 0.0);
    framed_ = true;
    std::vector<EnvelopeCircle>().swap(circles_);
    if (n == 0) return;

    cs_.assign(n, 0.0); ch_.assign(n, 0.0); r_.assign(n, 0.0);
    discOf_.resize(n);
    std::vector<double>& cs = cs_;
    std::vector<double>& ch = ch_;
    std::vector<double>& r = r_;
    polyFirst_.clear();
    polyCount_.clear();
    // The loops over every disc run on T threads (Threads.hpp), each writing its own discs'
    // entries, or its own copy of the column bounds, joined by a maximum (exact in any
    // order): the envelope is the same for every T. The rest works on the live discs only.
    constexpr std::size_t grain = 2048;   // fewest discs per thread
    runOnThreads([&](int t, int T)
    {
        const auto share = shareOf(std::size_t(nDiscs), t, T);
        for (int i = int(share.first); i < int(share.second); ++i)
        {
            cs[i] = s(discs[i].x, discs[i].y);
            ch[i] = h(discs[i].x, discs[i].y);
            r[i] = discs[i].radius();
            discOf_[i] = i;
        }
    }, std::size_t(nDiscs), grain);
    if (!polygons.empty()) addPolygonEntries(polygons, nDiscs);
    if (periodic()) addPeriodicImages();
    const int nAll = static_cast<int>(cs.size());   // discs, then images
    double rMax = 0.0, sMin = INFINITY, sMax = -INFINITY;
    for (int i = 0; i < nAll; ++i)
    {
        rMax = std::max(rMax, r[i]);
        sMin = std::min(sMin, cs[i] - r[i]);
        sMax = std::max(sMax, cs[i] + r[i]);
    }

    // --- drop the discs that lie strictly below the envelope over all of their span (most
    // of a deep heap): columns of width r_min/4; over column k, H >= LB_k, the largest over
    // the discs spanning the whole column of the lowest point of their arc there (an
    // endpoint: the arc is concave). Disc i is buried if its highest point over every
    // column it touches is below that column's LB (strictly: ties stay).
    double rMin = rMax;
    for (int i = 0; i < nAll; ++i) rMin = std::min(rMin, r[i]);
    const double c = 0.25*rMin;
    const int nc = std::max(1, static_cast<int>(std::ceil((sMax - sMin)/c)));
    std::vector<double> lb(nc, -INFINITY);
    auto arc = [&](int i, double v)
    {
        const double q = r[i]*r[i] - (v - cs[i])*(v - cs[i]);
        return ch[i] + std::sqrt(std::max(0.0, q));
    };
    std::vector<std::vector<double>> lbOf(threadCount());   // threads 1 .. T-1
    int lbThreads = 1;
    runOnThreads([&](int t, int T)
    {
        if (t == 0) lbThreads = T;
        std::vector<double>& bound = t == 0 ? lb : lbOf[t];
        if (t > 0) bound.assign(nc, -INFINITY);
        const auto share = shareOf(std::size_t(nAll), t, T);
        for (int i = int(share.first); i < int(share.second); ++i)
        {
            if (!counted(i) || isPolygonEntry(i)) continue;
            const int k0 = static_cast<int>(std::ceil((cs[i] - r[i] - sMin)/c));
            const int k1 = static_cast<int>(std::floor((cs[i] + r[i] - sMin)/c)) - 1;
            for (int k = std::max(k0, 0); k <= std::min(k1, nc - 1); ++k)
            {
                const double a = sMin + k*c, b = a + c;
                bound[k] = std::max(bound[k], std::min(arc(i, a), arc(i, b)));
            }
        }
    }, std::size_t(nAll), grain);
    for (int t = 1; t < lbThreads; ++t)
        for (int k = 0; k < nc; ++k) lb[k] = std::max(lb[k], lbOf[t][k]);
    std::vector<char> live(nAll, 1);
    // disc i is live unless below its columns' bounds over all of its span
    auto bury = [&](int i)
    {
        if (!counted(i)) { live[i] = 0; return; }
        if (isPolygonEntry(i)) return;      // never dropped
        const double a0 = cs[i] - r[i], b0 = cs[i] + r[i];
        const int k0 = std::clamp(static_cast<int>(std::floor((a0 - sMin)/c)), 0, nc - 1);
        const int k1 = std::clamp(static_cast<int>(std::floor((b0 - sMin)/c)), 0, nc - 1);
        bool buried = true;
        for (int k = k0; k <= k1 && buried; ++k)
        {
            const double a = std::max(a0, sMin + k*c), b = std::min(b0, sMin + (k + 1)*c);
            const double top = (a <= cs[i] && cs[i] <= b) ? ch[i] + r[i]
                             : arc(i, cs[i] < a ? a : b);
            buried = top < lb[k];
        }
        live[i] = buried ? 0 : 1;
    };
    runOnThreads([&](int t, int T)
    {
        const auto share = shareOf(std::size_t(nAll), t, T);
        for (int i = int(share.first); i < int(share.second); ++i) bury(i);
    }, std::size_t(nAll), grain);

    // --- bucket grid along s, width 2 r_max: a disc's span touches at most 2 buckets
    const double w = 2.0*rMax;
    const int nb = std::max(1, static_cast<int>(std::ceil((sMax - sMin)/w)) + 1);
    buckets_.assign(nb, {});
    auto bucketOf = [&](double v)
    {
        return std::clamp(static_cast<int>(std::floor((v - sMin)/w)), 0, nb - 1);
    };
    for (int i = 0; i < nAll; ++i)
    {
        if (!live[i]) continue;
        const int b0 = bucketOf(cs[i] - r[i]), b1 = bucketOf(cs[i] + r[i]);
        for (int b = b0; b <= b1; ++b) buckets_[b].push_back(i);
    }

    // --- breakpoints: span ends, and every crossing of two circles (in s)
    breaks_.clear();
    order_.clear();
    for (int i = 0; i < nAll; ++i)
    {
        if (!live[i]) continue;
        if (isPolygonEntry(i))
        {
            // its span's ends and the kinks of its upper chain
            for (int k = 0; k < polyCount_[i]; ++k) breaks_.push_back(ps_[polyFirst_[i] + k]);
        }
        else
        {
            breaks_.push_back(cs[i] - r[i]);
            breaks_.push_back(cs[i] + r[i]);
        }
        order_.push_back(i);
    }
    const int nLive = static_cast<int>(order_.size());
    std::sort(order_.begin(), order_.end(), [&](int a, int b)
    {
        return cs[a] < cs[b] || (cs[a] == cs[b] && a < b);
    });
    for (int a = 0; a < nLive; ++a)
    {
        const int i = order_[a];
        for (int b = a + 1; b < nLive; ++b)
        {
            const int j = order_[b];
            if (cs[j] - cs[i] >= r[i] + rMax) break;
            if (isPolygonEntry(i) || isPolygonEntry(j))
            {
                if (isPolygonEntry(i)) addPolygonCrossings(i, j);
                else addPolygonCrossings(j, i);
                continue;
            }
            const double ds = cs[j] - cs[i], dh = ch[j] - ch[i];
            const double dist = std::hypot(ds, dh);
            if (!(dist > 0.0) || dist >= r[i] + r[j] || dist <= std::abs(r[i] - r[j])) continue;
            // chord: distance a0 from centre i along the line of centres, half-length hc
            const double a0 = (r[i]*r[i] - r[j]*r[j] + dist*dist)/(2.0*dist);
            const double hc = std::sqrt(std::max(0.0, r[i]*r[i] - a0*a0));
            const double es = ds/dist, eh = dh/dist;
            // points: centre_i + a0 e +- hc e_perp, e_perp = (-eh, es); only s is needed
            breaks_.push_back(cs[i] + a0*es - hc*eh);
            breaks_.push_back(cs[i] + a0*es + hc*eh);
        }
    }
    std::sort(breaks_.begin(), breaks_.end());
    breaks_.erase(std::unique(breaks_.begin(), breaks_.end()), breaks_.end());

    // --- owner of each elementary interval: the highest disc at its midpoint
    for (std::size_t k = 0; k + 1 < breaks_.size(); ++k)
    {
        const double s0 = breaks_[k], s1 = breaks_[k + 1];
        if (!(s1 > s0)) continue;
        const double m = 0.5*(s0 + s1);
        int owner = -1;
        double best = -INFINITY;
        for (int i : buckets_[bucketOf(m)])
        {
            double top;
            if (isPolygonEntry(i))
            {
                top = polygonTop(i, m);
                if (top == -INFINITY) continue;
            }
            else
            {
                const double q = r[i]*r[i] - (m - cs[i])*(m - cs[i]);
                if (q <= 0.0) continue;
                top = ch[i] + std::sqrt(q);
            }
            if (top > best || (top == best && i < owner)) { best = top; owner = i; }
        }
        if (owner >= 0) owner = discOf_[owner];
        addSegment(s0, s1, owner);
    }
    for (const EnvelopeSegment& seg : segments_)
    {
        if (seg.disc >= 0) width_[seg.disc] += seg.s1 - seg.s0;
    }
}


std::vector<EnvelopeSegment> Exposure::piece(double lo, double hi,
                                             const std::vector<int>& ids) const
{
    std::vector<EnvelopeSegment> out;
    for (std::size_t k = firstSegmentEndingAfter(lo); k < segments_.size(); ++k)
    {
        const EnvelopeSegment& seg = segments_[k];
        if (seg.s0 >= hi) break;
        const double a = std::max(seg.s0, lo), b = std::min(seg.s1, hi);
        if (!(b > a)) continue;
        int owner = seg.disc;
        if (owner >= 0 && !ids.empty())
        {
            if (std::size_t(owner) >= ids.size())
            {
                throw Error("dda::Exposure::piece: body " + std::to_string(owner)
                            + " has no id (" + std::to_string(ids.size()) + " given)");
            }
            owner = ids[owner];
        }
        out.push_back({a, b, owner});
    }
    return out;
}


EnvelopeCircle Exposure::circle(int i, int id) const
{
    if (!framed_ || i < 0 || std::size_t(i) >= cs_.size() || isPolygonEntry(i))
    {
        throw Error("dda::Exposure::circle: no disc " + std::to_string(i) + " in the frame of"
                    " the last update() (" + std::to_string(cs_.size()) + " entries"
                    + (framed_ ? ")" : ", assembled since)"));
    }
    return {id, cs_[i], ch_[i], r_[i]};
}


void Exposure::assemble(std::vector<EnvelopeSegment> pieces, std::size_t nBodies,
                        std::vector<EnvelopeCircle> circles)
{
    assemble(std::move(pieces), nBodies);
    std::sort(circles.begin(), circles.end(),
              [](const EnvelopeCircle& a, const EnvelopeCircle& b) { return a.disc < b.disc; });
    // a disc owning segments in two pieces comes with each: one kept
    std::size_t m = 0;
    for (std::size_t j = 0; j < circles.size(); ++j)
    {
        const EnvelopeCircle& c = circles[j];
        if (m > 0 && circles[m - 1].disc == c.disc)
        {
            const EnvelopeCircle& b = circles[m - 1];
            if (b.s != c.s || b.h != c.h || b.r != c.r)
            {
                throw Error("dda::Exposure::assemble: two different circles of disc "
                            + std::to_string(c.disc));
            }
            continue;
        }
        circles[m++] = c;
    }
    circles.resize(m);
    for (const EnvelopeSegment& seg : segments_)
    {
        if (seg.disc < 0) continue;
        const auto c = std::lower_bound
        (
            circles.begin(), circles.end(), seg.disc,
            [](const EnvelopeCircle& a, int d) { return a.disc < d; }
        );
        if (c == circles.end() || c->disc != seg.disc)
        {
            throw Error("dda::Exposure::assemble: no circle of disc "
                        + std::to_string(seg.disc) + ", the owner of [" + std::to_string(seg.s0)
                        + ", " + std::to_string(seg.s1) + "]");
        }
    }
    circles_ = std::move(circles);
}


void Exposure::assemble(std::vector<EnvelopeSegment> pieces, std::size_t nBodies)
{
    std::vector<EnvelopeCircle>().swap(circles_);
    std::sort(pieces.begin(), pieces.end(),
              [](const EnvelopeSegment& a, const EnvelopeSegment& b) { return a.s0 < b.s0; });
    segments_.clear();
    width_.assign(nBodies, 0.0);
    framed_ = false;
    // the discs' frame of an earlier update() is not this envelope's: released
    std::vector<double>().swap(cs_);
    std::vector<double>().swap(ch_);
    std::vector<double>().swap(r_);
    std::vector<int>().swap(discOf_);
    polyFirst_.clear(); polyCount_.clear(); ps_.clear(); ph_.clear();
    for (const EnvelopeSegment& seg : pieces)
    {
        if (seg.disc < -1 || (seg.disc >= 0 && std::size_t(seg.disc) >= nBodies)
         || !(seg.s1 > seg.s0))
        {
            throw Error("dda::Exposure::assemble: a piece [" + std::to_string(seg.s0) + ", "
                        + std::to_string(seg.s1) + "] of body " + std::to_string(seg.disc)
                        + " (" + std::to_string(nBodies) + " bodies)");
        }
        if (!segments_.empty() && seg.s0 < segments_.back().s1)
        {
            throw Error("dda::Exposure::assemble: the pieces overlap at s = "
                        + std::to_string(seg.s0));
        }
        if (!segments_.empty() && segments_.back().disc == seg.disc
         && segments_.back().s1 == seg.s0)
        {
            segments_.back().s1 = seg.s1;
        }
        else
        {
            segments_.push_back(seg);
        }
    }
    for (const EnvelopeSegment& seg : segments_)
    {
        if (seg.disc >= 0) width_[seg.disc] += seg.s1 - seg.s0;
    }
}


void addBedFace(const Exposure& exposure, double s0, double s1, double area,
                double tauX, double tauY, double tauZ, std::vector<double>& sums)
{
    if (s1 < s0) std::swap(s0, s1);
    auto add = [&](int i, double weight)
    {
        double* p = &sums[4*static_cast<std::size_t>(i)];
        p[0] += weight;
        p[1] += weight*tauX;
        p[2] += weight*tauY;
        p[3] += weight*tauZ;
    };
    const double span = s1 - s0;
    if (span > 1e-12*std::sqrt(std::abs(area)))
    {
        exposure.forEachOverlap(s0, s1, [&](int i, double len) { add(i, area*len/span); });
    }
    else
    {
        // A point: the owner of the envelope there
        const auto& segs = exposure.segments();
        for (const EnvelopeSegment& seg : segs)
        {
            if (seg.s0 <= s0 && s0 < seg.s1)
            {
                if (seg.disc >= 0) add(seg.disc, area);
                break;
            }
        }
    }
}

} // namespace dda
