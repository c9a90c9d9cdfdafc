#include "dda/StabilityGuard.hpp"
#include "dda/Error.hpp"
#include "dda/ExplicitIntegrator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <sstream>

namespace dda {

namespace {

//! The state and loads of a body (Disc or PolygonBody) are finite
template<class Body>
bool bodyFinite(const Body& d)
{
    return std::isfinite(d.x) & std::isfinite(d.y) & std::isfinite(d.theta)
         & std::isfinite(d.vx) & std::isfinite(d.vy) & std::isfinite(d.omega)
         & std::isfinite(d.extFx) & std::isfinite(d.extFy) & std::isfinite(d.extTorque);
}

//! Whether every value firstNonFinite looks at is finite: the guard runs after every sub-step,
//! so the pass that finds nothing builds no string.
bool allFinite(const World& w)
{
    // a sum of finite values can overflow to Inf: the test is per value, and branch-free
    bool ok = true;
    for (const Disc& d : w.discs) ok &= bodyFinite(d);
    for (const PolygonBody& p : w.polygons) ok &= bodyFinite(p);
    for (const Contact& c : w.contacts.contacts)
        ok &= std::isfinite(c.gN) & std::isfinite(c.gT) & std::isfinite(c.fN) & std::isfinite(c.fT);
    const EnergyBudget& b = w.energy;
    ok &= std::isfinite(b.kinetic) & std::isfinite(b.gravitational)
        & std::isfinite(b.elasticNormal) & std::isfinite(b.elasticTangential)
        & std::isfinite(b.dissipatedFriction) & std::isfinite(b.dissipatedDamping)
        & std::isfinite(b.externalWork) & std::isfinite(w.time);
    return ok;
}

//! The values every call checks: the budget's terms, the time and the overlap ratio (a
//! non-finite state, load or contact force reaches the budget within its step).
bool budgetFinite(const World& w)
{
    const EnergyBudget& b = w.energy;
    return std::isfinite(b.kinetic) & std::isfinite(b.gravitational)
         & std::isfinite(b.elasticNormal) & std::isfinite(b.elasticTangential)
         & std::isfinite(b.dissipatedFriction) & std::isfinite(b.dissipatedDamping)
         & std::isfinite(b.externalWork) & std::isfinite(w.time)
         & std::isfinite(w.diagnostics.largestOverlapRatio);
}

//! First non-finite value of world: "disc 3 vx = nan", or "" when all are finite; a disc a is
//! named ids[a] when ids is not empty.
std::string firstNonFinite(const World& w, double& value, const std::vector<int>& ids)
{
    auto discName = [&ids](std::size_t a) { return ids.empty() ? long(a) : long(ids[a]); };
    auto bad = [&](double v) { if (std::isfinite(v)) return false; value = v; return true; };
    std::ostringstream os;
    auto badBody = [&](const char* shape, long a, const auto& d)
    {
        const struct { const char* name; double v; } f[] = {
            {"x", d.x}, {"y", d.y}, {"theta", d.theta}, {"vx", d.vx}, {"vy", d.vy},
            {"omega", d.omega}, {"extFx", d.extFx}, {"extFy", d.extFy}, {"extTorque", d.extTorque}};
        for (const auto& e : f)
            if (bad(e.v)) { os << shape << " " << a << " " << e.name << " = " << e.v; return true; }
        return false;
    };
    for (std::size_t a = 0; a < w.discs.size(); ++a)
        if (badBody("disc", discName(a), w.discs[a])) return os.str();
    for (std::size_t a = 0; a < w.polygons.size(); ++a)
        if (badBody("polygon", long(a), w.polygons[a])) return os.str();
    for (const Contact& c : w.contacts.contacts)
    {
        const struct { const char* name; double v; } f[] = {
            {"gN", c.gN}, {"gT", c.gT}, {"fN", c.fN}, {"fT", c.fT}};
        for (const auto& e : f)
            if (bad(e.v))
            {
                const bool discK = !c.wall && c.kind != ContactKind::polygonPolygon;
                os << "contact (" << (polygonKind(c.kind) ? "polygon " : "")
                   << (polygonKind(c.kind) ? long(c.i) : discName(std::size_t(c.i))) << ", "
                   << (c.wall ? "wall " : discK ? "disc " : "polygon ")
                   << (discK ? discName(std::size_t(c.k)) : long(c.k)) << ") "
                   << e.name << " = " << e.v;
                return os.str();
            }
    }
    const EnergyBudget& b = w.energy;
    const struct { const char* name; double v; } f[] = {
        {"kinetic", b.kinetic}, {"gravitational", b.gravitational},
        {"elasticNormal", b.elasticNormal}, {"elasticTangential", b.elasticTangential},
        {"dissipatedFriction", b.dissipatedFriction}, {"dissipatedDamping", b.dissipatedDamping},
        {"externalWork", b.externalWork}};
    for (const auto& e : f)
        if (bad(e.v)) { os << "energy budget " << e.name << " = " << e.v; return os.str(); }
    if (bad(w.time)) { os << "time = " << w.time; return os.str(); }
    if (bad(w.diagnostics.largestOverlapRatio))
    {
        os << "largest overlap ratio = " << w.diagnostics.largestOverlapRatio;
        return os.str();
    }
    return "";
}

//! Advice on the time step: names deltaT, the explicit critical step and the other integrator.
std::string stepAdvice(const World& w, double dt, const std::string& integrator)
{
    std::ostringstream os;
    os.precision(4);
    const double crit = explicitCriticalStep(w);
    os << "lower deltaT";
    if (dt > 0.0 && std::isfinite(dt)) os << " (now " << dt << " s";
    if (std::isfinite(crit))
        os << (dt > 0.0 && std::isfinite(dt) ? ", " : " (") << "explicit critical step " << crit
           << " s = " << (dt > 0.0 ? dt/crit : 0.0) << " of it)";
    else if (dt > 0.0 && std::isfinite(dt)) os << ")";
    if (integrator != "energyConsistent") os << " or use integrator energyConsistent";
    return os.str();
}

} // namespace

const char* toString(GuardFailure failure)
{
    switch (failure)
    {
        case GuardFailure::none:         return "none";
        case GuardFailure::nonFinite:    return "nonFinite";
        case GuardFailure::overlap:      return "overlap";
        case GuardFailure::energyGrowth: return "energyGrowth";
    }
    return "?";
}

StabilityGuard::StabilityGuard(GuardSettings settings)
:
    settings_(std::move(settings))
{
    if (!std::isfinite(settings_.maxEnergyGrowth) || !std::isfinite(settings_.maxOverlap)
     || !std::isfinite(settings_.energyScale))
        throw Error("dda::StabilityGuard: maxEnergyGrowth, maxOverlap and energyScale must be finite");
    if (settings_.checkInterval < 1)
        throw Error("dda::StabilityGuard: checkInterval must be >= 1, got "
                    + std::to_string(settings_.checkInterval));
}

double StabilityGuard::energyScale(const World& world) const
{
    if (settings_.energyScale > 0.0) return settings_.energyScale;
    double lift = 0.0;
    for (const Disc& d : world.discs)
        if (!d.fixed) lift += std::hypot(world.weightX(d), world.weightY(d))*d.d;
    for (const PolygonBody& p : world.polygons)   // lifted by its size 2 R
        if (!p.fixed) lift += std::hypot(world.weightX(p), world.weightY(p))*2.0*p.boundingRadius;
    const double e0 = std::abs(world.energy.kinetic) + std::abs(world.energy.elastic());
    const double floor = 0.5*world.settings.contact.kn*std::pow(1e-6*world.largestDiameter, 2);
    const double s = e0 + lift;
    return std::isfinite(s) ? std::max(s, floor) : floor;
}

StabilityGuard::Reference StabilityGuard::referenceOf(const World& world) const
{
    Reference r;
    r.total = world.energy.total();
    r.scale = energyScale(world);
    r.externalWork = world.energy.externalWork;
    r.time = world.time;
    return r;
}

void StabilityGuard::reset(const World& world)
{
    ref_ = referenceOf(world);
    started_ = true;
    lastTime_ = world.time;
    lastGoodTime_ = world.time;
    sinceScan_ = 0;
    if (settings_.keepLastGood) lastGood_ = world;
    else lastGood_.reset();
}

void StabilityGuard::dropLastGood()
{
    settings_.keepLastGood = false;
    lastGood_.reset();
}

GuardVerdict StabilityGuard::observe(const World& world, bool keep, bool full, int steps)
{
    if (!started_) reset(world);
    const double dt = world.time - lastTime_;
    sinceScan_ += std::max(steps, 1);
    // the scan and the copy at kept calls only: the last good state is then one the caller
    // can restart from (the end of an outer step)
    const bool scan = full || (keep && sinceScan_ >= settings_.checkInterval);
    GuardVerdict v = evaluate(ref_, world, dt, scan);
    if (v.ok())
    {
        lastTime_ = world.time;
        if (scan) sinceScan_ = 0;
        if (scan && keep)
        {
            lastGoodTime_ = world.time;
            if (settings_.keepLastGood) lastGood_ = world;
        }
    }
    else if (!v.message.empty())
    {
        std::ostringstream os;
        os.precision(6);
        os << v.message << "; the last good state is at time " << lastGoodTime_ << " s";
        v.message = os.str();
    }
    return v;
}

GuardVerdict StabilityGuard::check(const World& before, const World& after) const
{
    return evaluate(referenceOf(before), after, after.time - before.time);
}

GuardVerdict StabilityGuard::evaluate(const Reference& ref, const World& w, double dt,
                                      bool scan) const
{
    GuardVerdict v;
    v.time = w.time;
    // the message is only built for a failing state
    auto header = [&w]()
    {
        auto os = std::make_unique<std::ostringstream>();
        os->precision(4);
        *os << "dda::StabilityGuard: at time " << w.time << " s (step " << w.diagnostics.steps
            << "): ";
        return os;
    };

    // 1. finite
    if (settings_.checkFinite && !(budgetFinite(w) && (!scan || allFinite(w))))
    {
        double bad = 0.0;
        const std::string where =
            firstNonFinite(w, bad, discIds_ ? *discIds_ : std::vector<int>());
        if (!where.empty())
        {
            const auto out = header();
            std::ostringstream& os = *out;
            v.failure = GuardFailure::nonFinite;
            v.value = bad;
            v.limit = std::numeric_limits<double>::max();
            os << "non-finite value, " << where << ". The step blew up: " << stepAdvice(w, dt, settings_.integrator)
               << "; check the loads (extFx, extFy, extTorque) the caller sets";
            v.message = os.str();
            return v;
        }
    }

    // 2. overlap (of disc contacts and of contacts with a polygon)
    const double ratio = std::max(w.diagnostics.largestOverlapRatio,
                                  w.diagnostics.largestPolygonOverlapRatio);
    if (settings_.maxOverlap > 0.0 && ratio > settings_.maxOverlap)
    {
        const double kn = w.settings.contact.kn;
        const auto out = header();
        std::ostringstream& os = *out;
        v.failure = GuardFailure::overlap;
        v.value = ratio;
        v.limit = settings_.maxOverlap;
        // The guard trips as the overlap passes the limit, so ratio/limit is
        // close to 1 and says nothing of how much stiffer the contact must be;
        // the scaling laws do.
        os << "largest overlap " << ratio << " of the smaller diameter exceeds maxOverlap "
           << settings_.maxOverlap << " (kn = " << kn << " N/m). kn is too soft for the load: "
           << "the overlap falls as 1/kn under a static load and as 1/sqrt(kn) in an impact, "
           << "so raise kn (10x for a tenfold smaller static overlap), or reduce the load; "
           << "if deltaT is near the explicit critical step, "
           << stepAdvice(w, dt, settings_.integrator);
        v.message = os.str();
        return v;
    }

    // 3. energy growth
    if (settings_.maxEnergyGrowth > 0.0)
    {
        const double scale = ref.scale + std::abs(w.energy.externalWork - ref.externalWork);
        const double growth = w.energy.total() - ref.total;
        const double rel = growth/scale;
        if (rel > settings_.maxEnergyGrowth)
        {
            const auto out = header();
            std::ostringstream& os = *out;
            v.failure = GuardFailure::energyGrowth;
            v.value = rel;
            v.limit = settings_.maxEnergyGrowth;
            os << "the energy budget's total grew by " << growth << " J since time " << ref.time
               << " s, " << rel << " of the energy scale " << scale << " J (maxEnergyGrowth "
               << settings_.maxEnergyGrowth << "). The integration creates energy: "
               << stepAdvice(w, dt, settings_.integrator)
               << (settings_.integrator == "energyConsistent"
                   ? "; with energyConsistent, tighten its tolerance" : "")
               << "; if loads act, set extFx/extFy/extTorque before the step (their work is then "
                  "in the budget's externalWork)";
            v.message = os.str();
            return v;
        }
        v.value = rel;
        v.limit = settings_.maxEnergyGrowth;
    }
    return v;
}

} // namespace dda
