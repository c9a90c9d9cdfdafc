// Halo discs (Disc.hpp, Disc::halo): a scene split into two strips, each advanced in its own
// World with the other strip's discs within reach as halo copies kicked with their owner's
// whole load, gives every owned disc the trajectory of the whole scene's, to the bit. This is
// what ddaPisoFoam's discDecomposition shared does over MPI ranks, here within one process.
#include "TestScenes.hpp"
#include "dda/ExplicitIntegrator.hpp"
#include "dda/HexPile.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

using namespace ddaTest;

namespace {

//! A heap of 465 discs (base 30) on a floor under tilted gravity, started with a pattern of
//! velocities: it slides and settles, contacts open and close.
dda::World slidingHeap()
{
    dda::SceneSettings s;
    s.shape = dda::ParticleShape::cylinder;
    s.gx = 2.0;
    s.gy = -9.81;
    s.contact = {1e5, 8e4, 0.5, 0.3};
    std::vector<dda::Disc> discs = dda::makeHexPile(30, 30, 0.01, 2650, false);
    for (std::size_t a = 0; a < discs.size(); ++a)
    {
        discs[a].vx = 0.02*double(int(a % 7) - 3);
        discs[a].vy = -0.03*double(a % 5);
        discs[a].omega = 0.5*double(int(a % 3) - 1);
    }
    return dda::World(s, discs, {wall(-0.2, 0.0, 0.6, 0.0)});
}

//! One strip [lo, hi) of a scene: its World (owned discs and, as halo, the others within
//! width of the strip, in increasing id) and the ids it holds.
struct Strip
{
    std::vector<int> ids;
    std::vector<int> localOf;   // per id of the scene, -1 when not held
    std::unique_ptr<dda::World> world;
    dda::ExplicitIntegrator verlet;

    Strip(const dda::World& scene, double lo, double hi, double width)
        : localOf(scene.discs.size(), -1)
    {
        std::vector<dda::Disc> discs;
        for (std::size_t i = 0; i < scene.discs.size(); ++i)
        {
            const double x = scene.discs[i].x;
            const bool owned = lo <= x && x < hi;
            if (!owned && (x < lo ? lo - x : x - hi) > width) continue;
            localOf[i] = int(ids.size());
            ids.push_back(int(i));
            discs.push_back(scene.discs[i]);
            discs.back().halo = !owned;
        }
        world.reset(new dda::World(scene.settings, discs, scene.walls));
    }

    //! weight + loads + contact forces of local disc a, summed as the integrator sums them
    void load(std::size_t a, double& fx, double& fy, double& t) const
    {
        const dda::World& w = *world;
        double cx = 0, cy = 0, ct = 0;
        for (const dda::Contact& c : w.contacts.contacts)
        {
            if (int(a) != c.i && (c.wall || int(a) != c.k)) continue;
            const double px = -c.fN*c.nx - c.fT*c.ny, py = -c.fN*c.ny + c.fT*c.nx;
            if (int(a) == c.i) { cx += px; cy += py; ct += c.li*c.fT; }
            else { cx -= px; cy -= py; ct += c.lk*c.fT; }
        }
        const dda::Disc& d = w.discs[a];
        fx = (w.weightX(d) + d.extFx) + cx;
        fy = (w.weightY(d) + d.extFy) + cy;
        t = d.extTorque + ct;
    }
};

//! The halo discs of `to` take their state and whole load from their owner `from`.
void exchange(const Strip& from, Strip& to)
{
    for (std::size_t a = 0; a < to.ids.size(); ++a)
    {
        dda::Disc& h = to.world->discs[a];
        const int o = from.localOf[to.ids[a]];
        if (!h.halo || o < 0 || from.world->discs[o].halo) continue;
        const dda::Disc& d = from.world->discs[o];
        h.x = d.x; h.y = d.y; h.theta = d.theta; h.vx = d.vx; h.vy = d.vy; h.omega = d.omega;
        from.load(std::size_t(o), h.extFx, h.extFy, h.extTorque);
    }
}

} // namespace

TEST(HaloDiscs, TwoStripsGiveTheWholeScenesTrajectoryToTheBit)
{
    dda::World whole = slidingHeap();
    dda::ExplicitIntegrator verlet;
    const double dt = 0.9*verlet.stableStep(whole);
    verlet.step(whole, dt);   // contacts and their forces of a running scene
    std::vector<double> xs;
    for (const dda::Disc& d : whole.discs) xs.push_back(d.x);
    std::nth_element(xs.begin(), xs.begin() + long(xs.size()/2), xs.end());
    const double edge = xs[xs.size()/2], dMax = whole.largestDiameter;
    const double width = (1 + whole.settings.broadPhaseMargin)*dMax + dMax;
    const double inf = 1e30;
    Strip left(whole, -inf, edge, width), right(whole, edge, inf, width);
    for (Strip* s : {&left, &right})
    {
        for (const dda::Contact& c : whole.contacts.contacts)   // the contacts held there
        {
            const int i = s->localOf[c.i], k = c.wall ? c.k : s->localOf[c.k];
            if (i < 0 || k < 0) continue;
            dda::Contact local = c;
            local.i = i;
            local.k = k;
            s->world->contacts.contacts.push_back(local);
        }
        s->world->contactsCurrent = true;
    }
    const std::size_t halo = std::count_if(left.world->discs.begin(), left.world->discs.end(),
                                           [](const dda::Disc& d) { return d.halo; });
    EXPECT_GT(halo, 20u);   // a real halo: some 3 columns of the heap's rows

    // while no disc moves d_max/2, nothing beyond the halo reaches an owned disc
    const long steps = 60;
    double moved = 0;
    std::vector<double> x0, y0;
    for (const dda::Disc& d : whole.discs) { x0.push_back(d.x); y0.push_back(d.y); }
    for (long n = 0; n < steps; ++n)
    {
        exchange(left, right);
        exchange(right, left);
        verlet.step(whole, dt);
        left.verlet.step(*left.world, dt);
        right.verlet.step(*right.world, dt);
    }
    int differing = 0, owned = 0;
    for (const Strip* s : {&left, &right})
    {
        for (std::size_t a = 0; a < s->ids.size(); ++a)
        {
            const dda::Disc &p = s->world->discs[a], &q = whole.discs[s->ids[a]];
            if (p.halo) continue;
            ++owned;
            moved = std::max(moved, std::hypot(q.x - x0[s->ids[a]], q.y - y0[s->ids[a]]));
            differing += p.x != q.x || p.y != q.y || p.theta != q.theta || p.vx != q.vx
                      || p.vy != q.vy || p.omega != q.omega;
        }
    }
    EXPECT_EQ(owned, int(whole.discs.size()));
    EXPECT_LT(moved, 0.5*dMax);
    EXPECT_GT(moved, 0.05*dMax);   // the heap does move
    EXPECT_EQ(differing, 0) << "owned discs whose state differs from the whole scene's after "
                            << steps << " steps";
    // the contacts of each owned disc (by its first disc), with their history, as the whole's
    int contactsDiffering = 0, contacts = 0;
    for (const Strip* s : {&left, &right})
    {
        for (const dda::Contact& c : s->world->contacts.contacts)
        {
            if (s->world->discs[c.i].halo) continue;
            ++contacts;
            const dda::Contact* w =
                whole.contacts.find(s->ids[c.i], c.wall ? c.k : s->ids[c.k], c.wall);
            contactsDiffering += !w || w->gT != c.gT || w->fN != c.fN || w->fT != c.fT;
        }
    }
    EXPECT_EQ(contacts, int(whole.contacts.size()));
    EXPECT_EQ(contactsDiffering, 0);
    // halo discs are out of the energy sums: the strips' kinetic energies add up to the whole's
    const double kinetic = left.world->energy.kinetic + right.world->energy.kinetic;
    EXPECT_NEAR(kinetic, whole.energy.kinetic, 1e-12*whole.energy.kinetic);
    EXPECT_GT(whole.energy.kinetic, 0.0);
}

TEST(HaloDiscs, LastContactLoadIsTheSumOfTheContactsInKeyOrder)
{
    // what a rank sends as a halo disc's load: the integrator's own F_{n+1} sums, bit for bit
    // the sums of world.contacts in key order; refused for a World it did not step last, or
    // whose contacts changed since
    dda::World w = slidingHeap();
    std::unique_ptr<dda::Integrator> integrator(new dda::ExplicitIntegrator());
    double fx = 1, fy = 1, t = 1;
    EXPECT_FALSE(integrator->lastContactLoad(w, 0, fx, fy, t));   // no step yet
    EXPECT_EQ(fx, 1.0);
    const double dt = integrator->stableStep(w);
    for (int step = 0; step < 40; ++step) integrator->step(w, dt);
    const std::size_t n = w.discs.size();
    std::vector<double> sx(n, 0.0), sy(n, 0.0), st(n, 0.0);
    for (const dda::Contact& c : w.contacts.contacts)
    {
        const double cx = -c.fN*c.nx - c.fT*c.ny, cy = -c.fN*c.ny + c.fT*c.nx;
        sx[c.i] += cx; sy[c.i] += cy; st[c.i] += c.li*c.fT;
        if (c.wall) continue;
        sx[c.k] -= cx; sy[c.k] -= cy; st[c.k] += c.lk*c.fT;
    }
    ASSERT_GT(w.contacts.size(), n);
    std::size_t loaded = 0;
    for (std::size_t a = 0; a < n; ++a)
    {
        ASSERT_TRUE(integrator->lastContactLoad(w, a, fx, fy, t));
        EXPECT_EQ(fx, sx[a]) << "disc " << a;
        EXPECT_EQ(fy, sy[a]) << "disc " << a;
        EXPECT_EQ(t, st[a]) << "disc " << a;
        loaded += fx != 0.0 ? 1 : 0;
    }
    EXPECT_GT(loaded, n/2);
    EXPECT_FALSE(integrator->lastContactLoad(w, n, fx, fy, t));
    dda::World other = w;
    EXPECT_FALSE(integrator->lastContactLoad(other, 0, fx, fy, t));
    w.contacts.contacts.pop_back();
    EXPECT_FALSE(integrator->lastContactLoad(w, 0, fx, fy, t));
}
