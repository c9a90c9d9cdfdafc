// One explicit step of a sliding pile, against its definition written out pair by pair and
// disc by disc with the scalar law (penaltyCoulomb, PenaltyCoulombContact.hpp) and the
// scalar narrow phase (NarrowPhase.hpp): every contact's gap, normal, lever arms, forces and
// elongation, every disc's state, the kinetic, gravitational and elastic energies and the
// largest overlap, to the bit.
// The integrator evaluates the law four contacts per AVX2 instruction or two per SSE2
// instruction (DDA_SIMD chooses; each is run here) and the kicks with x, y in the lanes of
// one register, compiled for the same instructions: they must do exactly the scalar IEEE
// operations.
#include "TestScenes.hpp"
#include "dda/Error.hpp"
#include "dda/HexPile.hpp"
#include "dda/NarrowPhase.hpp"
#include "dda/PenaltyCoulombContact.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>

using namespace ddaTest;

namespace {

struct Forces { double x = 0.0, y = 0.0, t = 0.0; };

// the contact forces of the contacts cs on each disc, summed from 0 in the contacts' (key)
// order: the explicit step's F
std::vector<Forces> contactForces(const std::vector<dda::Contact>& cs, std::size_t n)
{
    std::vector<Forces> f(n);
    for (const dda::Contact& c : cs)
    {
        const double fx = -c.fN*c.nx - c.fT*c.ny, fy = -c.fN*c.ny + c.fT*c.nx;
        f[c.i].x += fx;
        f[c.i].y += fy;
        f[c.i].t += c.li*c.fT;
        if (c.wall) continue;
        f[c.k].x -= fx;
        f[c.k].y -= fy;
        f[c.k].t += c.lk*c.fT;
    }
    return f;
}

// half kick of the free disc d with the contact forces f (weight + 0: no external load)
void halfKick(const dda::World& w, const dda::Disc& d, const Forces& f, double h, dda::Disc& q)
{
    q.vx = q.vx + h*((w.weightX(d) + 0.0) + f.x)*(1.0/d.mass);
    q.vy = q.vy + h*((w.weightY(d) + 0.0) + f.y)*(1.0/d.mass);
    q.omega = q.omega + h*(0.0 + f.t)*(1.0/d.inertia);
}

// What one checked step had: contacts, slipping ones, wall ones, closed and opened ones
struct StepCounts { int contacts = 0, slipping = 0, walls = 0, closed = 0, opened = 0; };

// One step of world, checked against the scalar definition (EXPECTs)
StepCounts checkStep(dda::World& world, dda::ExplicitIntegrator& integrator, double dt)
{
    const double h = 0.5*dt;
    // x_n, v_n and the contacts of step n, read without disturbing the integrator
    const dda::World& cw = world;
    const std::vector<dda::Disc> start = cw.discs;
    const std::vector<dda::Contact> before = cw.contacts.contacts;
    const dda::EnergyBudget budget = world.energy;
    integrator.step(world, dt);
    const std::vector<dda::Disc>& end = cw.discs;
    const std::vector<dda::Contact>& after = cw.contacts.contacts;

    // 3 - 4: half kick and drift
    const std::size_t n = start.size();
    std::vector<dda::Disc> half = start;
    const std::vector<Forces> fn = contactForces(before, n);
    for (std::size_t a = 0; a < n; ++a)
    {
        dda::Disc& q = half[a];
        halfKick(world, start[a], fn[a], h, q);
        q.x = q.x + dt*q.vx;
        q.y = q.y + dt*q.vy;
        q.theta = q.theta + dt*q.omega;
    }

    // 6: each contact at x_{n+1} with v_{n+1/2}, and the budget's terms of every pair that
    // touches or touched, in key order
    std::map<std::uint64_t, const dda::Contact*> last;
    for (const dda::Contact& c : before) last[dda::Contact::makeKey(c.i, c.k, c.wall)] = &c;
    std::map<std::uint64_t, const dda::Contact*> pairs = last;
    for (const dda::Contact& c : after) pairs[dda::Contact::makeKey(c.i, c.k, c.wall)] = &c;
    const dda::ContactSettings& law = world.settings.contact;
    const auto gapAt = [&](const std::vector<dda::Disc>& at, const dda::Contact& c)
    {
        const dda::Disc &i = at[c.i], &k = at[c.wall ? c.i : c.k];
        return c.wall ? dda::discWallGeometry(i.x, i.y, i.radius(), world.walls[c.k]).gN
                      : dda::discDiscGeometry(k.x - i.x, k.y - i.y, i.radius(), k.radius()).gN;
    };
    double elasticN = 0.0, elasticT = 0.0, overlap = 0.0;
    int slipping = 0, walls = 0, closed = 0;
    std::map<std::uint64_t, double> frictionTerm, dampingTerm;
    for (const dda::Contact& c : after)
    {
        const dda::Disc &i = half[c.i], &k = half[c.wall ? c.i : c.k];
        const double ri = i.radius(), rk = k.radius();
        const dda::ContactGeometry g =
            c.wall ? dda::discWallGeometry(i.x, i.y, ri, world.walls[c.k])
                   : dda::discDiscGeometry(k.x - i.x, k.y - i.y, ri, rk);
        EXPECT_EQ(c.gN, g.gN);
        EXPECT_EQ(c.nx, g.nx);
        EXPECT_EQ(c.ny, g.ny);
        EXPECT_EQ(c.li, g.li);
        EXPECT_EQ(c.lk, g.lk);
        const auto old = last.find(dda::Contact::makeKey(c.i, c.k, c.wall));
        const double gTold = old == last.end() ? 0.0 : old->second->gT;
        closed += old == last.end();
        double dvx, dvy, spin;
        if (c.wall) { dvx = -i.vx; dvy = -i.vy; spin = g.li*i.omega; }
        else { dvx = k.vx - i.vx; dvy = k.vy - i.vy; spin = g.li*i.omega + g.lk*k.omega; }
        const double tx = -g.ny, ty = g.nx;
        const double vn = dvx*g.nx + dvy*g.ny;
        const double vt = dvx*tx + dvy*ty - spin;
        const double damping = dda::dampingCoefficient(law, world.models,
            dda::contactEffectiveMass(start[c.i], c.wall ? nullptr : &start[c.k]));
        const dda::ContactLawResult r = dda::penaltyCoulomb(law, world.models, g.gN, gTold,
                                                            vt*dt, vn, damping);
        EXPECT_EQ(c.fN, r.fN) << "contact " << c.i << " " << c.k;
        EXPECT_EQ(c.gT, r.gT) << "contact " << c.i << " " << c.k;
        EXPECT_EQ(c.fT, r.fT);
        EXPECT_EQ(c.slipping, r.slipping);
        const std::uint64_t key = dda::Contact::makeKey(c.i, c.k, c.wall);
        frictionTerm[key] = 0.5*(law.kt*gTold + r.fT)*vt*dt - 0.5*law.kt*(r.gT*r.gT - gTold*gTold);
        const double fDold = old == last.end() ? 0.0 : old->second->fN + law.kn*old->second->gN;
        const double gNold = old == last.end() ? gapAt(start, c) : old->second->gN;
        dampingTerm[key] = 0.5*(fDold + (r.fN + law.kn*g.gN))*(g.gN - gNold);
        slipping += r.slipping;
        walls += c.wall;
        elasticN += 0.5*law.kn*g.gN*g.gN;
        elasticT += 0.5*law.kt*r.gT*r.gT;
        const double dRef = 2.0*(c.wall ? ri : std::min(ri, rk));
        if (-g.gN > overlap*dRef) overlap = std::max(overlap, -g.gN/dRef);
    }
    double friction = 0.0, dampingWork = 0.0;
    int opened = 0;
    for (const auto& [key, c] : pairs)
    {
        if (frictionTerm.count(key))
        {
            friction += frictionTerm[key];
            dampingWork -= dampingTerm[key];
            continue;
        }
        // opened in this step: its spring to friction, the damping work up to its gap at x_{n+1}
        friction += 0.5*law.kt*c->gT*c->gT;
        dampingWork -= 0.5*(c->fN + law.kn*c->gN)*(gapAt(half, *c) - c->gN);
        ++opened;
    }
    EXPECT_EQ(world.energy.dissipatedFriction, budget.dissipatedFriction + friction);
    EXPECT_EQ(world.energy.dissipatedDamping, budget.dissipatedDamping + dampingWork);
    EXPECT_EQ(world.energy.elasticNormal, elasticN);
    EXPECT_EQ(world.energy.elasticTangential, elasticT);
    EXPECT_EQ(world.diagnostics.largestOverlapRatio, overlap);

    // 7: the second half kick with F_{n+1}
    const std::vector<Forces> fn1 = contactForces(after, n);
    for (std::size_t a = 0; a < n; ++a)
    {
        dda::Disc q = half[a];
        halfKick(world, start[a], fn1[a], h, q);
        EXPECT_EQ(end[a].x, q.x) << "disc " << a;
        EXPECT_EQ(end[a].y, q.y) << "disc " << a;
        EXPECT_EQ(end[a].theta, q.theta) << "disc " << a;
        EXPECT_EQ(end[a].vx, q.vx) << "disc " << a;
        EXPECT_EQ(end[a].vy, q.vy) << "disc " << a;
        EXPECT_EQ(end[a].omega, q.omega) << "disc " << a;
    }
    // 7's energies at x_{n+1}, v_{n+1}, as World::updateEnergy sums them: disc by disc in
    // index order from 0 (the pile's discs are one of the integrator's blocks of discs)
    double kinetic = 0.0, gravitational = 0.0;
    for (const dda::Disc& q : end)
    {
        kinetic += 0.5*q.mass*(q.vx*q.vx + q.vy*q.vy) + 0.5*q.inertia*q.omega*q.omega;
        gravitational -= world.weightX(q)*q.x + world.weightY(q)*q.y;
    }
    EXPECT_EQ(world.energy.kinetic, 0.0 + kinetic);
    EXPECT_EQ(world.energy.gravitational, 0.0 + gravitational);
    return StepCounts{int(after.size()), slipping, walls, closed, opened};
}

// DDA_SIMD = value while it lives (the integrator reads it when constructed), then as it was
class SimdChoice
{
public:
    explicit SimdChoice(const char* value)
    {
        const char* old = std::getenv("DDA_SIMD");
        had_ = old != nullptr;
        if (had_) old_ = old;
        setenv("DDA_SIMD", value, 1);
    }
    ~SimdChoice()
    {
        if (had_) setenv("DDA_SIMD", old_.c_str(), 1);
        else unsetenv("DDA_SIMD");
    }
    SimdChoice(const SimdChoice&) = delete;
    SimdChoice& operator=(const SimdChoice&) = delete;
private:
    bool had_ = false;
    std::string old_;
};

// 200 checked steps of a pile of 33 free discs of three sizes falling onto a floor against a
// wall, gravity tilted (sliding contacts, wall contacts), with the contact law's settings s,
// the law pass run with the instructions simd (DDA_SIMD)
StepCounts checkPile(const dda::SceneSettings& s, const char* simd)
{
    std::vector<dda::Disc> pile = dda::makeHexPile(8, 6, 0.01, 2650, false);
    for (std::size_t a = 0; a < pile.size(); ++a)
    {
        pile[a].vy = -0.05*double(a % 3);
        // three sizes: r_i + r_k, min(r_i, r_k) and the lever arms then differ by pair
        const double f = 1.0 - 0.04*double(a % 3);
        pile[a].d *= f;
        pile[a].mass *= f*f;
        pile[a].inertia *= f*f*f*f;
    }
    dda::World world(s, pile, {wall(-0.1, 0.0, 0.15, 0.0), wall(0.15, 0.0, 0.15, 0.2)});
    const SimdChoice choice(simd);
    dda::ExplicitIntegrator integrator;
    const std::string lanes = integrator.lawLanes();
    EXPECT_TRUE(lanes == simd || lanes == "scalar") << lanes;
    const double dt = 0.5*integrator.stableStep(world);
    run(world, integrator, dt, 300);
    StepCounts all;
    for (int n = 0; n < 200; ++n)
    {
        const StepCounts c = checkStep(world, integrator, dt);
        all.contacts = std::max(all.contacts, c.contacts);
        all.slipping += c.slipping;
        all.walls += c.walls;
        all.closed += c.closed;
        all.opened += c.opened;
        if (::testing::Test::HasFailure()) break;
    }
    // every case of the two-lane law and of its scalar fallback was there (contacts: the
    // most in one step; undamped and frictionless the pile bounces apart, 17 at most)
    EXPECT_GT(all.contacts, 10);
    EXPECT_GT(all.walls, 0);
    EXPECT_GT(all.closed, 0);
    EXPECT_GT(all.opened, 0);
    return all;
}

bool cpuHasAvx2()
{
#if defined(__x86_64__) && defined(__GNUC__)
    return __builtin_cpu_supports("avx2");
#else
    return false;
#endif
}

// The law pass with the instructions of the test's parameter, when this build and CPU run
// them (a build with -DDDA_EXPLICIT_SCALAR runs the scalar law alone: the sse2 case then
// checks it, the avx2 case is skipped)
class ExplicitLaw : public ::testing::TestWithParam<const char*>
{
protected:
    void SetUp() override
    {
        const std::string simd = GetParam();
        if (simd == "avx2" && !cpuHasAvx2())
            GTEST_SKIP() << "this CPU has no AVX2: the four-lane law is not run";
        const SimdChoice choice(GetParam());
        if (simd == "avx2" && std::string(dda::ExplicitIntegrator().lawLanes()) == "scalar")
            GTEST_SKIP() << "built with -DDDA_EXPLICIT_SCALAR: the scalar law alone (the sse2 "
                            "case checks it)";
    }
};

} // namespace

// friction and damping: slipping and sticking contacts
TEST_P(ExplicitLaw, StepIsTheScalarLawPairByPair)
{
    const StepCounts all = checkPile(slidingPile(), GetParam());
    EXPECT_GT(all.slipping, 0);
    EXPECT_LT(all.slipping, 200*all.contacts);
    RecordProperty("slippingContactSteps", all.slipping);
    RecordProperty("closedContacts", all.closed);
    RecordProperty("openedContacts", all.opened);
}

// the law's other instances: without friction, without damping, without either
TEST_P(ExplicitLaw, StepIsTheScalarLawWithoutFrictionOrDamping)
{
    for (int models = 0; models < 3; ++models)
    {
        dda::SceneSettings s = slidingPile();
        if (models != 1) s.contact.mu = 0.0;
        if (models != 0) s.contact.normalDamping = 0.0;
        SCOPED_TRACE(models == 0 ? "no friction" : models == 1 ? "no damping" : "neither");
        const StepCounts all = checkPile(s, GetParam());
        if (models == 1) EXPECT_GT(all.slipping, 0);
        else EXPECT_EQ(all.slipping, 0);
        if (HasFailure()) break;
    }
}

INSTANTIATE_TEST_SUITE_P(Lanes, ExplicitLaw, ::testing::Values("avx2", "sse2"),
                         [](const ::testing::TestParamInfo<const char*>& info)
                         { return std::string(info.param); });

// a value of DDA_SIMD the library does not know is refused, naming the variable and value
TEST(ExplicitLawChoice, UnknownSimdIsRefused)
{
    const SimdChoice choice("avx9");
    try
    {
        dda::ExplicitIntegrator integrator;
        ADD_FAILURE() << "DDA_SIMD = avx9 accepted";
    }
    catch (const dda::Error& e)
    {
        const std::string what = e.what();
        EXPECT_NE(what.find("DDA_SIMD"), std::string::npos) << what;
        EXPECT_NE(what.find("'avx9'"), std::string::npos) << what;
        EXPECT_NE(what.find("sse2, avx2"), std::string::npos) << what;
    }
}
