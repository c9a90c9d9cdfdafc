#include "dda/World.hpp"
#include "dda/Error.hpp"
#include "dda/NarrowPhase.hpp"

#include <algorithm>
#include <cmath>
#include <mutex>
#include <sstream>

namespace dda {

namespace {

std::string str(double v)
{
    std::ostringstream os;
    os.precision(17);
    os << v;
    return os.str();
}

void require(bool ok, const std::string& message)
{
    if (!ok) throw Error(message);
}

//! require() for the checks run once per body: the message is built only when the check
//! fails (building it for every disc of a million-disc scene took seconds).
template<class MakeMessage>
void requireEach(bool ok, const MakeMessage& makeMessage)
{
    if (!ok) throw Error(makeMessage());
}

//! log10 |v|, far below any double's for v = 0: a product of terms is a finite double when the
//! sum of their logs stays below 300 (DBL_MAX is 1.8e308; the margin covers the sums of terms)
double lg(double v) { return v == 0.0 ? -1000.0 : std::log10(std::fabs(v)); }

//! The energy budget squares a body's velocities and multiplies its position by its weight:
//! a state whose terms would overflow is refused before any of that arithmetic runs (an
//! overflow traps in an application with floating-point exceptions enabled).
//! who is "disc" or "polygon", index the body's.
void requireRepresentableState(double mass, double inertia, double x, double y, double vx,
                               double vy, double omega, double g, const char* who,
                               std::size_t index)
{
    const double lm = lg(mass);
    requireEach(lm + 2*std::max(lg(vx), lg(vy)) < 300.0 && lg(inertia) + 2*lg(omega) < 300.0,
            [&]{ return "dda::World: " + std::string(who) + " " + std::to_string(index)
                 + ": velocity (vx " + str(vx) + ", vy " + str(vy) + ", omega " + str(omega)
                 + ") too large: its kinetic energy is beyond the range of a double"; });
    requireEach(lm + lg(g) + std::max(lg(x), lg(y)) < 300.0,
            [&]{ return "dda::World: " + std::string(who) + " " + std::to_string(index)
                 + ": position (x " + str(x) + ", y " + str(y)
                 + ") too large: its gravitational energy is beyond the range of a double"; });
}

void validate(const SceneSettings& s, const std::vector<Disc>& discs, const std::vector<Wall>& walls)
{
    const ContactSettings& c = s.contact;
    require(std::isfinite(c.kn) && c.kn > 0.0, "dda::World: contact kn must be > 0, got " + str(c.kn));
    require(std::isfinite(c.kt) && c.kt >= 0.0, "dda::World: contact kt must be >= 0, got " + str(c.kt));
    require(std::isfinite(c.mu) && c.mu >= 0.0, "dda::World: contact mu must be >= 0, got " + str(c.mu));
    require(std::isfinite(c.normalDamping) && c.normalDamping >= 0.0 && c.normalDamping < 1.0,
            "dda::World: contact normalDamping (damping ratio) must be in [0, 1), got "
            + str(c.normalDamping));
    require(std::isfinite(s.gx) && std::isfinite(s.gy), "dda::World: gravity must be finite");
    require(s.broadPhaseMargin > 0.0 && std::isfinite(s.broadPhaseMargin),
            "dda::World: broadPhaseMargin must be > 0, got " + str(s.broadPhaseMargin));
    if (s.fluid)
    {
        require(s.fluid->rho > 0.0 && std::isfinite(s.fluid->rho),
                "dda::World: fluid rho must be > 0, got " + str(s.fluid->rho));
        require(s.fluid->nu > 0.0 && std::isfinite(s.fluid->nu),
                "dda::World: fluid nu must be > 0, got " + str(s.fluid->nu));
    }
    if (s.period)
    {
        const Period& p = *s.period;
        require(std::isfinite(p.origin), "dda::World: period origin must be finite, got " + str(p.origin));
        require(std::isfinite(p.length) && p.length > 0.0,
                "dda::World: period length must be > 0, got " + str(p.length));
        double dMax = 0.0;
        for (const Disc& d : discs) dMax = std::max(dMax, d.d);
        const double range = (1.0 + s.broadPhaseMargin)*dMax;
        require(p.length > 2.0*range,
                "dda::World: period length " + str(p.length) + " m must exceed twice the contact"
                " range (1 + broadPhaseMargin) d_max = " + str(range) + " m");
    }
    for (std::size_t a = 0; a < discs.size(); ++a)
    {
        const Disc& d = discs[a];
        const auto id = [a]{ return "dda::World: disc " + std::to_string(a) + ": "; };
        requireEach(std::isfinite(d.d) && d.d > 0.0,
                    [&]{ return id() + "d must be > 0, got " + str(d.d); });
        requireEach(std::isfinite(d.rho) && d.rho > 0.0,
                    [&]{ return id() + "rho must be > 0, got " + str(d.rho); });
        requireEach(std::isfinite(d.x) && std::isfinite(d.y) && std::isfinite(d.theta)
                 && std::isfinite(d.vx) && std::isfinite(d.vy) && std::isfinite(d.omega),
                    [&]{ return id() + "position and velocity must be finite"; });
        if (s.period)
            requireEach(d.x >= s.period->origin && d.x < s.period->origin + s.period->length,
                    [&]{ return id() + "x = " + str(d.x) + " m outside the period ["
                         + str(s.period->origin) + ", "
                         + str(s.period->origin + s.period->length) + ")"; });
    }
    for (std::size_t w = 0; w < walls.size(); ++w)
    {
        const Wall& wall = walls[w];
        const std::string id = "dda::World: wall " + std::to_string(w)
                             + (wall.name.empty() ? "" : " (" + wall.name + ")") + ": ";
        require(std::isfinite(wall.x0) && std::isfinite(wall.y0)
             && std::isfinite(wall.x1) && std::isfinite(wall.y1), id + "end points must be finite");
        require(wall.length() > 0.0, id + "zero length (start = end = ("
                + str(wall.x0) + " " + str(wall.y0) + "))");
    }
}

} // namespace

World::World(const SceneSettings& s, std::vector<Disc> d, std::vector<Wall> w,
             std::vector<PolygonBody> p)
:
    settings(s), discs(std::move(d)), walls(std::move(w)), polygons(std::move(p))
{
    validate(settings, discs, walls);
    if (!polygons.empty())
    {
        // the polygon passes take no periodic images: a period would wrap the discs only
        require(!settings.period,
                "dda::World: a periodic scene (SceneSettings::period) takes discs only, got "
                + std::to_string(polygons.size()) + " polygons");
        require(polygonContactsRegistered(),
                "dda::World: polygon bodies need the polygon narrow phase (library"
                " dda_polygons): call dda::registerPolygonContacts() before building the scene");
    }
    const double gMax = std::max(std::fabs(settings.gx), std::fabs(settings.gy));
    for (std::size_t a = 0; a < polygons.size(); ++a)
    {
        PolygonBody& q = polygons[a];
        const std::string who = "dda::World: polygon " + std::to_string(a);
        require(std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.theta)
             && std::isfinite(q.vx) && std::isfinite(q.vy) && std::isfinite(q.omega),
                who + ": position and velocity must be finite");
        computeMassProperties(q, settings.shape, who.c_str());
        requireRepresentableState(q.mass, q.inertia, q.x, q.y, q.vx, q.vy, q.omega, gMax,
                                  "polygon", a);
        if (!q.fixed && (smallestFreePolygonMass == 0.0 || q.mass < smallestFreePolygonMass))
            smallestFreePolygonMass = q.mass;
    }

    for (std::size_t a = 0; a < discs.size(); ++a)
    {
        Disc& disc = discs[a];
        requireEach(lg(disc.rho) + 3*lg(disc.d) < 300.0,
                [&]{ return "dda::World: disc " + std::to_string(a) + ": d " + str(disc.d)
                     + " and rho " + str(disc.rho) + " give a mass beyond the range of a double"; });
        disc.volume  = grainVolume(settings.shape, disc.d);
        disc.mass    = grainMass(settings.shape, disc.d, disc.rho);
        disc.inertia = grainInertia(settings.shape, disc.d, disc.rho);
        requireRepresentableState(disc.mass, disc.inertia, disc.x, disc.y, disc.vx, disc.vy,
                                  disc.omega, gMax, "disc", a);
        largestDiameter = std::max(largestDiameter, disc.d);
        if (!disc.fixed && (smallestFreeMass == 0.0 || disc.mass < smallestFreeMass))
            smallestFreeMass = disc.mass;
    }

    models.walls    = !walls.empty();
    models.friction = settings.contact.hasFriction();
    models.damping  = settings.contact.hasDamping();
    models.buoyancy = settings.fluid.has_value();
    models.broadPhase = int(discs.size() + polygons.size()) <= settings.allPairsMaxDiscs
                      ? BroadPhaseKind::allPairs : BroadPhaseKind::cellGrid;

    updateEnergy();
}

namespace {

//! (m - rho_f V) g_c [N] of a free body (Disc or PolygonBody); 0 when fixed
template<class Body>
double weight(const World& w, const Body& b, double gc)
{
    if (b.fixed) return 0.0;
    const double m = w.models.buoyancy ? b.mass - w.settings.fluid->rho*b.volume : b.mass;
    return m*gc;
}

} // namespace

// One lock for every vector: fills are rare (at an output, a scan, a copy), and the readers
// that race for the first access of one vector then wait for one fill.
void DiscDeferral::fill(std::atomic<DiscSource*>& source, std::vector<Disc>& out)
{
    static std::mutex lock;
    const std::lock_guard<std::mutex> guard(lock);
    DiscSource* s = source.load(std::memory_order_relaxed);
    if (!s) return;
    s->fillDiscs(out);
    source.store(nullptr, std::memory_order_release);
}

double World::weightX(const Disc& disc) const { return weight(*this, disc, settings.gx); }
double World::weightY(const Disc& disc) const { return weight(*this, disc, settings.gy); }
double World::weightX(const PolygonBody& p) const { return weight(*this, p, settings.gx); }
double World::weightY(const PolygonBody& p) const { return weight(*this, p, settings.gy); }

int World::wrapIntoPeriod()
{
    if (!settings.period) return 0;
    const double x0 = settings.period->origin, L = settings.period->length;
    int moved = 0;
    for (Disc& d : discs)
    {
        if (d.x >= x0 && d.x < x0 + L) continue;
        const double before = d.x;
        d.x -= L*std::floor((d.x - x0)/L);
        // round-off may leave x on x0 + L: that end belongs to the next period
        if (d.x >= x0 + L) d.x -= L;
        if (d.x < x0) d.x = x0;
        const double shift = d.x - before;
        const double w = weightX(d);
        energy.gravitational -= w*shift;
        // (a halo disc's work is counted by the process that owns it)
        if (!d.halo) energy.externalWork -= w*shift;
        ++moved;
    }
    return moved;
}

void World::updateEnergy()
{
    double kin = 0.0, grav = 0.0;
    for (const Disc& d : discs)
    {
        if (d.fixed) continue;
        kin += 0.5*d.mass*(d.vx*d.vx + d.vy*d.vy) + 0.5*d.inertia*d.omega*d.omega;
        grav -= weightX(d)*d.x + weightY(d)*d.y;
    }
    double en = 0.0, et = 0.0;
    const double kn = settings.contact.kn, kt = settings.contact.kt;
    const std::size_t p0 = polygons.empty() ? contacts.size() : contacts.polygonBegin();
    for (std::size_t a = 0; a < p0; ++a)
    {
        const Contact& c = contacts.contacts[a];
        en += 0.5*kn*c.gN*c.gN;
        et += 0.5*kt*c.gT*c.gT;
    }
    // the polygons' terms are summed apart and added: each shape's sum is in body order
    double pkin = 0.0, pgrav = 0.0, pen = 0.0, pet = 0.0;
    for (const PolygonBody& p : polygons)
    {
        if (p.fixed) continue;
        pkin += 0.5*p.mass*(p.vx*p.vx + p.vy*p.vy) + 0.5*p.inertia*p.omega*p.omega;
        pgrav -= weightX(p)*p.x + weightY(p)*p.y;
    }
    for (std::size_t a = p0; a < contacts.size(); ++a)
    {
        const Contact& c = contacts.contacts[a];
        pen += 0.5*kn*c.gN*c.gN;
        pet += 0.5*kt*c.gT*c.gT;
    }
    energy.kinetic = kin + pkin;
    energy.gravitational = grav + pgrav;
    energy.elasticNormal = en + pen;
    energy.elasticTangential = et + pet;
}

void World::resetEnergyAccumulators()
{
    energy.dissipatedFriction = 0.0;
    energy.dissipatedDamping = 0.0;
    energy.externalWork = 0.0;
    energy.dissipatedHighFrequency = 0.0;
}

} // namespace dda
