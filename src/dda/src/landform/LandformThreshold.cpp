#include "dda/LandformThreshold.hpp"
#include "dda/ContactPass.hpp"
#include "dda/Error.hpp"
#include "dda/Exposure.hpp"
#include "dda/IntegratorFactory.hpp"
#include "dda/LingCriterion.hpp"

#include "common/Checks.hpp"
#include "common/Names.hpp"
#include "thresholds/ThresholdBisection.hpp"
#include "thresholds/ThresholdScene.hpp"

#include <algorithm>
#include <cmath>

namespace dda {

namespace {

using detail::pi;
using detail::str;

const detail::Checks checks{"dda::LandformThreshold"};

bool touchesAnything(const World& world, int disc)
{
    for (const Contact& c : world.contacts.contacts)
        if (c.i == disc || (!c.wall && c.k == disc)) return true;
    return false;
}

//! shear profile uniform: u* = u*_0
class UniformShear final : public ShearProfileLaw
{
public:
    const char* name() const override { return "uniform"; }
    double uStar(double uStar0, const ShearPoint& p, double leeFactor) const override
    {
        double f = 1.0;
        if (p.x > 0.0) f *= leeFactor;
        return uStar0*f;
    }
    double largestFactor(double leeFactor) const override
    {
        return std::max(1.0, leeFactor);
    }
};

//! shear profile crestSpeedUp: u* = u*_0 (1 + k zeta), zeta clipped to [0, 1]
class CrestSpeedUpShear final : public ShearProfileLaw
{
public:
    explicit CrestSpeedUpShear(double speedUp) : k_(speedUp) {}
    const char* name() const override { return "crestSpeedUp"; }
    double uStar(double uStar0, const ShearPoint& p, double leeFactor) const override
    {
        double f = 1.0 + k_*std::min(1.0, std::max(0.0, p.zeta));
        if (p.x > 0.0) f *= leeFactor;
        return uStar0*f;
    }
    double largestFactor(double leeFactor) const override
    {
        return std::max(1.0 + k_, (1.0 + k_)*leeFactor);
    }
private:
    double k_;
};

//! shear profile wallShear: u* = u*_0 |f(x/d)|, f of the coupled solver's table
class WallShearTable final : public ShearProfileLaw
{
public:
    explicit WallShearTable(const WallShearProfile& wall) : wall_(wall) {}
    const char* name() const override { return "wallShear"; }
    double uStar(double uStar0, const ShearPoint& p, double leeFactor) const override
    {
        const double f = wall_.at(p.x/p.d);
        const double u = uStar0*std::abs(f)*(p.x > 0.0 ? leeFactor : 1.0);
        return f < 0.0 ? -u : u;
    }
    double largestFactor(double leeFactor) const override { return wall_.largest(leeFactor); }
private:
    WallShearProfile wall_;
};

std::shared_ptr<const ShearProfileLaw> shearLawOf(const PrescribedShear& shear)
{
    if (shear.law) return shear.law;
    switch (shear.profile)
    {
        case ShearProfile::crestSpeedUp:
            return std::make_shared<CrestSpeedUpShear>(shear.speedUp);
        case ShearProfile::wallShear:
            return std::make_shared<WallShearTable>(shear.wall);
        default:
            return std::make_shared<UniformShear>();
    }
}

} // namespace

const detail::Names<ShearProfile> profiles{{ShearProfile::uniform, "uniform"},
                                           {ShearProfile::crestSpeedUp, "crestSpeedUp"},
                                           {ShearProfile::wallShear, "wallShear"}};
const char* toString(ShearProfile profile) { return profiles.word(profile); }
bool parseShearProfile(const std::string& w, ShearProfile& p) { return profiles.parse(w, p); }

bool Departure::rolling(double d) const
{
    return std::abs(rotation)*0.5*d > 0.5*std::hypot(dx, dy);
}

LandformThreshold::LandformThreshold(const LandformThresholdSettings& settings,
                                     const LandformGeometry& geometry)
:
    settings_(settings),
    geometry_(geometry),
    forces_(settings.fluid, settings.forces, settings.shape),
    shearLaw_(shearLawOf(settings.shear))
{
    const LandformThresholdSettings& s = settings_;
    checks.requirePositive(s.g, "gravity |g|");
    checks.requireDenserThanFluid(s.rhoS, s.fluid.rho);
    checks.requireNonNegative(s.settleTime, "settleTime");
    checks.requireNonNegative(s.settleViscousRate, "settleViscousRate");
    checks.requirePositive(s.restTime, "restTime");
    checks.requireNonNegative(s.rampTime, "rampTime");
    checks.requirePositive(s.window, "window");
    checks.requirePositive(s.leaveFraction, "leaveFraction");
    checks.requirePositive(s.fluxThreshold, "fluxThreshold");
    checks.requireNonNegative(s.shear.speedUp, "shear speedUp");
    checks.requireNonNegative(s.shear.leeFactor, "shear leeFactor");
    checks.requireNonNegative(s.shear.minExposedWidth, "shear minExposedWidth");
    if (s.shear.tangentNeighbours < 1) checks.fail("tangentNeighbours must be >= 1");
    if (s.shear.exposureInterval < 1) checks.fail("exposureInterval must be >= 1");
    if (!s.shear.law && s.shear.profile == ShearProfile::wallShear && s.shear.wall.empty())
        checks.fail("shear profile wallShear needs a wall shear profile (bedShear.csv of a"
                    " coupled run), none given");
    if (!(s.settleDamping >= 0.0 && s.settleDamping < 1.0))
        checks.fail("settleDamping must be in [0, 1), got " + str(s.settleDamping));
    if (!(geometry.alpha < std::atan(s.contact.mu)))
        checks.fail("alpha = " + str(geometry.alpha*180/pi) + " degrees is not below the friction"
                    " angle atan(mu) = " + str(std::atan(s.contact.mu)*180/pi) + " degrees: the"
                    " heap would collapse (paper 7.2.1)");

    LandformGeometry g = geometry;
    g.rho = s.rhoS;
    heap_ = makeLandform(g);
    const double d = g.d;

    // --- stiffness and scene -----------------------------------------------------------
    const double W = submergedWeight(s.shape, d, s.rhoS, s.g, s.fluid);
    const double m = grainMass(s.shape, d, s.rhoS);
    const ContactSettings contact = checks.scaledContact(s.contact, s.knScaled, W, d);
    kn_ = contact.kn;
    tg_ = std::sqrt(d*m/W);

    const SceneSettings scene = detail::thresholdScene(s.shape, s.g, s.fluid, contact);
    std::vector<Wall> walls;
    if (!g.fixedBase) walls.push_back(landformFloor(heap_));
    const double runDamping = contact.normalDamping;
    const double settleDamping = std::max(runDamping, s.settleDamping);
    try
    {
        settled_.emplace(scene, heap_.discs, walls);
        evaluateContacts(*settled_);
    }
    catch (const Error& e)
    {
        checks.fail(std::string("building the heap: ") + e.what());
    }
    World& world = *settled_;

    // --- step: the explicit stable step, the smaller of settling's and the runs' -----------
    const ExplicitIntegrator probe(s.explicitSettings);
    setContactDamping(world, settleDamping);
    dt_ = probe.stableStep(world);
    setContactDamping(world, runDamping);
    dt_ = std::min(dt_, probe.stableStep(world));

    nRamp_ = long(std::ceil(s.rampTime*tg_/dt_));
    nWindow_ = long(std::ceil(s.window*tg_/dt_));
    if (double(nRamp_ + nWindow_) > double(s.maxStepsPerRun))
        checks.fail("a run needs " + str(nRamp_ + nWindow_) + " steps, more than maxStepsPerRun "
                    + str(s.maxStepsPerRun) + ": lower knScaled, rampTime or window");

    // --- threshold count: q* = N d^2/(T L sqrt((s-1) g d)) >= q*_c --------------------------
    const double sMinus1 = s.rhoS/s.fluid.rho - 1.0;
    const double T = nWindow_*dt_;
    const double nc = s.fluxThreshold*T*heap_.baseLength()*std::sqrt(sMinus1*s.g*d)/(d*d);
    nThreshold_ = std::max(1, int(std::ceil(nc - 1e-9)));

    // --- settle, then the no-flow window ---------------------------------------------------
    std::unique_ptr<Integrator> integrator;
    try
    {
        integrator = (s.newIntegrator ? s.newIntegrator()
                   : makeIntegrator(s.integrator, s.explicitSettings, s.implicitSettings));
        setContactDamping(world, settleDamping);
        SettleSettings st;
        st.dt = dt_;
        st.steps = long(std::ceil(s.settleTime*tg_/dt_));
        st.dampedSteps = long(0.7*st.steps);
        st.viscousRate = s.settleViscousRate/tg_;
        st.windowSteps = st.steps - st.dampedSteps;
        settleReport_ = settle(world, *integrator, st);
        setContactDamping(world, runDamping);
        SettleSettings rest;
        rest.dt = dt_;
        rest.steps = long(std::ceil(s.restTime*tg_/dt_));
        rest.windowSteps = rest.steps;
        restReport_ = settle(world, *integrator, rest);
    }
    catch (const Error& e)
    {
        checks.fail(std::string("settling the heap: ") + e.what());
    }
    world.time = 0.0;
    world.resetEnergyAccumulators();

    // toe and crest of the settled heap (centres)
    yToe_ = 0.5*d;
    yCrest_ = yToe_;
    for (const Disc& disc : world.discs) yCrest_ = std::max(yCrest_, disc.y);
    if (!(yCrest_ > yToe_ + 0.1*d)) yCrest_ = yToe_ + d;
}

double LandformThreshold::theta(double uStar) const
{
    return shieldsNumber(uStar, geometry_.d, settings_.rhoS, settings_.g, settings_.fluid);
}

double LandformThreshold::uStarOfTheta(double th) const
{
    return uStarOfShieldsNumber(th, geometry_.d, settings_.rhoS, settings_.g, settings_.fluid);
}

double LandformThreshold::wallShearFactor(double x) const
{
    return settings_.shear.wall.at(x/geometry_.d);
}

double LandformThreshold::largestShearFactor() const
{
    return shearLaw_->largestFactor(settings_.shear.leeFactor);
}

double LandformThreshold::shearFactor(double zeta, bool leeFace) const
{
    const double d = geometry_.d;
    return shearLaw_->uStar(1.0, ShearPoint{leeFace ? d : -d, zeta, d}, settings_.shear.leeFactor);
}

LandformRun LandformThreshold::run(double uStar, const RunObserver& observer,
                                   long observeInterval, bool stopEarly) const
{
    if (!(uStar >= 0.0) || !std::isfinite(uStar)) checks.fail("u* must be >= 0, got " + str(uStar));
    const LandformThresholdSettings& s = settings_;
    const PrescribedShear& sh = s.shear;
    const double d = geometry_.d;
    World world = *settled_;
    std::unique_ptr<Integrator> integrator =
        (s.newIntegrator ? s.newIntegrator()
                   : makeIntegrator(s.integrator, s.explicitSettings, s.implicitSettings));
    const std::size_t n = world.discs.size();
    const std::vector<Disc> start = world.discs;

    Exposure exposure(0.0, 1.0);
    std::vector<ExposedGrain> grains;
    std::vector<GrainLoad> loads;
    std::vector<int> order;
    std::vector<char> left(n, 0);
    std::vector<char> touching(n, 0);
    std::vector<double> displacement(n, 0.0);

    LandformRun result;
    result.uStar = uStar;

    // exposed free grains, their frame and their u*; loads of the full u*
    const auto updateLoads = [&] {
        for (const ExposedGrain& e : grains) world.discs[e.disc].extFx = world.discs[e.disc].extFy = 0.0;
        exposure.update(world.discs);
        order.clear();
        for (std::size_t i = 0; i < n; ++i)
            if (exposure.exposedWidth()[i] >= sh.minExposedWidth*world.discs[i].d
                && exposure.exposedWidth()[i] > 0.0)
                order.push_back(int(i));
        std::sort(order.begin(), order.end(),
                  [&](int a, int b) { return world.discs[a].x < world.discs[b].x; });
        grains.clear();
        const int m = int(order.size());
        for (int k = 0; k < m; ++k)
        {
            const Disc& disc = world.discs[order[k]];
            if (disc.fixed) continue;
            const Disc& a = world.discs[order[std::max(0, k - sh.tangentNeighbours)]];
            const Disc& b = world.discs[order[std::min(m - 1, k + sh.tangentNeighbours)]];
            double tx = b.x - a.x, ty = b.y - a.y;
            const double l = std::hypot(tx, ty);
            if (!(l > 0.0)) { tx = 1.0; ty = 0.0; }
            else { tx /= l; ty /= l; }
            if (tx < 0.0) { tx = -tx; ty = -ty; }
            ExposedGrain e;
            e.disc = std::size_t(order[k]);
            const double zeta = (disc.y - yToe_)/(yCrest_ - yToe_);
            e.normalX = -ty; e.normalY = tx;
            const double u = shearLaw_->uStar(uStar, ShearPoint{disc.x, zeta, d},
                                              sh.leeFactor);
            e.uStar = std::abs(u);
            if (u < 0.0) { tx = -tx; ty = -ty; }   // the near-bed flow runs upstream
            e.flowX = tx; e.flowY = ty;
            grains.push_back(e);
        }
        loads.resize(grains.size());
        std::fill(touching.begin(), touching.end(), 0);
        // supported: touching a wall or a disc that has not left its place (two grains in
        // flight that touch each other are not on the bed)
        for (const Contact& c : world.contacts.contacts)
        {
            if (c.wall) { touching[c.i] = 1; continue; }
            if (!left[c.k]) touching[c.i] = 1;
            if (!left[c.i]) touching[c.k] = 1;
        }
        for (std::size_t k = 0; k < grains.size(); ++k)
        {
            loads[k] = forces_.load(world.discs[grains[k].disc].d, grains[k]);
            if (!touching[grains[k].disc])
            {
                // not on the bed: Ling's lift is that of a grain at the bed; keep the drag
                // only, along the mean flow (+x; -x where the near-bed flow runs upstream)
                loads[k].fx = grains[k].flowX < 0.0 ? -loads[k].drag : loads[k].drag;
                loads[k].fy = 0.0;
            }
        }
    };

    const auto checkDepartures = [&](double t) {
        double largest = 0.0;
        for (std::size_t i = 0; i < n; ++i)
        {
            const Disc& now = world.discs[i];
            const double dx = now.x - start[i].x, dy = now.y - start[i].y;
            displacement[i] = std::hypot(dx, dy);
            if (now.fixed) continue;
            largest = std::max(largest, displacement[i]/now.d);
            if (!left[i] && displacement[i] > s.leaveFraction*now.d)
            {
                left[i] = 1;
                Departure dep;
                dep.disc = int(i);
                dep.time = t;
                dep.x0 = start[i].x; dep.y0 = start[i].y;
                dep.dx = dx; dep.dy = dy;
                dep.rotation = now.theta - start[i].theta;
                dep.zeta = (start[i].y - yToe_)/(yCrest_ - yToe_);
                dep.lifted = !touchesAnything(world, int(i));
                result.departures.push_back(dep);
            }
        }
        result.largestDisplacement = largest;
    };

    updateLoads();
    result.exposed = int(grains.size());
    if (observer) observer(world, 0.0, displacement);

    const long total = nRamp_ + nWindow_;
    long step = 0;
    for (; step < total; ++step)
    {
        if (step > 0 && step % sh.exposureInterval == 0)
        {
            checkDepartures(step*dt_);
            if (stopEarly && int(result.departures.size()) >= nThreshold_) break;
            updateLoads();
        }
        const double f = step < nRamp_
            ? 0.5*(1.0 - std::cos(pi*(step + 0.5)/double(nRamp_))) : 1.0;
        for (std::size_t k = 0; k < grains.size(); ++k)
        {
            Disc& disc = world.discs[grains[k].disc];
            disc.extFx = f*loads[k].fx;
            disc.extFy = f*loads[k].fy;
        }
        try
        {
            integrator->step(world, dt_);
        }
        catch (const Error& e)
        {
            checks.fail("d = " + str(d) + " m, u* = " + str(uStar) + " m/s, step " + str(step + 1)
                        + ": " + e.what());
        }
        if (observer && observeInterval > 0 && (step + 1) % observeInterval == 0)
        {
            checkDepartures((step + 1)*dt_);
            observer(world, (step + 1)*dt_, displacement);
        }
    }
    checkDepartures(step*dt_);
    if (observer) observer(world, step*dt_, displacement);

    const double sMinus1 = s.rhoS/s.fluid.rho - 1.0;
    const double T = nWindow_*dt_;
    result.left = int(result.departures.size());
    result.qStar = result.left*d*d/(T*heap_.baseLength()*std::sqrt(sMinus1*s.g*d));
    result.moving = result.qStar >= s.fluxThreshold*(1.0 - 1e-12);
    result.steps = step;
    result.time = step*dt_;
    return result;
}

LandformSearch LandformThreshold::bisection(double relativeWidth, double uStarEstimate,
                                            int maxRuns) const
{
    checks.requirePositive(relativeWidth, "relativeWidth");
    checks.requirePositive(uStarEstimate, "the u* estimate");
    LandformSearch s;
    const auto runOnce = [&](double u) {
        LandformRun r = run(u);
        ++s.runs;
        s.steps += r.steps;
        return r;
    };
    const auto bracket = detail::bisectThreshold<LandformRun>(
        relativeWidth, uStarEstimate, runOnce,
        [&](double u) { return theta(u); },
        [&](const char* what, double lo, double hi) {
            if (s.runs >= maxRuns)
                checks.fail("d = " + str(geometry_.d) + " m: " + what + " within " + str(maxRuns)
                            + " runs (last bracket u* " + str(lo) + " .. " + str(hi) + " m/s)");
        });
    const double lo = bracket.lo, hi = bracket.hi;
    const LandformRun& atHi = bracket.atHi;
    s.uStarLo = lo;
    s.uStarHi = hi;
    s.thetaLo = theta(lo);
    s.thetaHi = theta(hi);
    s.theta = 0.5*(s.thetaLo + s.thetaHi);
    s.uStar = uStarOfTheta(s.theta);
    s.relativeWidth = (s.thetaHi - s.thetaLo)/s.theta;
    s.atHi = atHi;
    return s;
}

} // namespace dda
