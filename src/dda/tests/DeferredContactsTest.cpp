// world.contacts after explicit steps is written from the integrator's pair list when it is
// read (ContactVector::defer): the records are those of the contact pass at the step's end,
// whenever, how often and after whatever they are read.
#include "TestScenes.hpp"
#include "dda/ContactPass.hpp"
#include "dda/Error.hpp"
#include "dda/HexPile.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

using namespace ddaTest;

namespace {

// A hex pile of free discs sliding down a floor (gravity along x) against a wall: contacts
// open, close and slip, and the pair list is rebuilt
dda::World slidingHeap()
{
    std::vector<dda::Disc> discs = dda::makeHexPile(10, 8, 0.01, 2650, false);
    for (std::size_t a = 0; a < discs.size(); ++a) discs[a].vy = -0.05*double(a % 3);
    return dda::World(slidingPile(), discs, {wall(-0.1, 0.0, 0.15, 0.0), wall(0.15, 0.0, 0.15, 0.2)});
}

// every field of every record equal, bit for bit
void expectSameRecords(const dda::ContactList& a, const dda::ContactList& b)
{
    ASSERT_EQ(a.size(), b.size());
    int differing = 0;
    for (std::size_t q = 0; q < a.size(); ++q)
    {
        const dda::Contact &p = a.contacts[q], &r = b.contacts[q];
        differing += p.i != r.i || p.k != r.k || p.wall != r.wall || p.kind != r.kind
                  || p.slipping != r.slipping || p.feature != r.feature || p.gT != r.gT
                  || p.gN != r.gN || p.nx != r.nx || p.ny != r.ny || p.li != r.li
                  || p.lk != r.lk || p.px != r.px || p.py != r.py || p.fN != r.fN
                  || p.fT != r.fT;
    }
    EXPECT_EQ(differing, 0) << "records that differ, of " << a.size();
}

//! A source that hands out one contact with gN = -1e-6 and counts its calls
struct CountingSource : dda::ContactSource
{
    int fills = 0, releases = 0;
    void fillContacts(std::vector<dda::Contact>& out) override
    {
        ++fills;
        out.assign(1, dda::Contact{});
        out[0].gN = -1e-6;
    }
    void contactsReleased(const dda::ContactVector*) override { ++releases; }
};

} // namespace

TEST(DeferredContacts, FilledOnceAtTheFirstReadAndCopiedFilled)
{
    CountingSource source;
    dda::ContactVector v;
    const std::uint64_t v0 = v.version();
    v.defer(&source);
    EXPECT_NE(v.version(), v0);
    EXPECT_EQ(source.fills, 0);             // nothing written until read
    EXPECT_EQ(v.size(), 1u);
    EXPECT_EQ(v[0].gN, -1e-6);
    EXPECT_EQ(source.fills, 1);
    EXPECT_EQ(v.deferredTo(), nullptr);
    const std::uint64_t filled = v.version();
    for (const dda::Contact& c : v) EXPECT_EQ(c.gN, -1e-6);
    EXPECT_EQ(v.version(), filled);         // reading is not a change
    EXPECT_EQ(source.fills, 1);

    v.defer(&source);
    const dda::ContactVector copy = v;      // a copy holds the contacts, not the source
    EXPECT_EQ(source.fills, 2);
    EXPECT_EQ(copy.deferredTo(), nullptr);
    EXPECT_EQ(copy.size(), 1u);

    v.defer(&source);
    v = std::vector<dda::Contact>{};        // assigned: the source is told, not asked
    EXPECT_EQ(source.fills, 2);
    EXPECT_EQ(source.releases, 1);
    EXPECT_TRUE(v.empty());
    {
        dda::ContactVector gone;
        gone.defer(&source);
    }
    EXPECT_EQ(source.releases, 2);          // destroyed while owed
}

TEST(DeferredContacts, ReadEveryStepOrOnlyAtTheEndGiveTheSameRecords)
{
    dda::World read = slidingHeap(), unread = slidingHeap();
    dda::ExplicitIntegrator a, b;
    const double dt = 0.5*a.stableStep(read);
    std::size_t touching = 0;
    for (int n = 0; n < 1500; ++n)
    {
        a.step(read, dt);
        touching += read.contacts.size();   // filled after every step
        b.step(unread, dt);
    }
    EXPECT_GT(touching, 1500u*50u);          // the heap is in contact throughout
    expectSameRecords(read.contacts, unread.contacts);
    // reading is not a change of the scene: the pair list is kept as often either way
    EXPECT_EQ(a.pairListBuilds(), b.pairListBuilds());
    EXPECT_GT(a.pairListBuilds(), 1);
    EXPECT_EQ(read.diagnostics.largestOverlapRatio, unread.diagnostics.largestOverlapRatio);

    // The geometry is that of the contact pass at the state the discs are in (another
    // code: ContactPass.cpp's evaluation from the positions), and the forces close the
    // budget's elastic terms: kn g_N^2/2 summed over the records
    dda::World fresh = unread;
    dda::evaluateContacts(fresh);
    ASSERT_EQ(fresh.contacts.size(), unread.contacts.size());
    double elasticN = 0.0;
    int slipping = 0;
    for (std::size_t q = 0; q < fresh.contacts.size(); ++q)
    {
        const dda::Contact &p = unread.contacts.contacts[q], &r = fresh.contacts.contacts[q];
        ASSERT_EQ(p.key(), r.key());
        EXPECT_NEAR(p.gN, r.gN, 1e-18) << q;
        EXPECT_NEAR(p.nx, r.nx, 1e-15) << q;
        EXPECT_NEAR(p.ny, r.ny, 1e-15) << q;
        EXPECT_NEAR(p.li, r.li, 1e-18) << q;
        // Coulomb: |f_T| <= mu f_N, on the cone exactly where the record says it slips
        const double cap = 0.3*std::max(p.fN, 0.0);
        if (p.slipping) { EXPECT_NEAR(std::abs(p.fT), cap, 1e-12*cap) << q; ++slipping; }
        else EXPECT_LE(std::abs(p.fT), cap*(1 + 1e-12)) << q;
        EXPECT_EQ(p.fT, 8e4*p.gT) << q;
        elasticN += 0.5*1e5*p.gN*p.gN;
    }
    EXPECT_GT(slipping, 0);
    EXPECT_NEAR(elasticN, unread.energy.elasticNormal, 1e-12*unread.energy.elasticNormal);
}

TEST(DeferredContacts, OutliveTheIntegratorAndAreNotTakenFromAnotherWorld)
{
    dda::World kept = slidingHeap(), twin = slidingHeap(), other = slidingHeap();
    dda::ExplicitIntegrator b;
    {
        dda::ExplicitIntegrator a;
        const double dt = 0.5*a.stableStep(kept);
        for (int n = 0; n < 400; ++n) { a.step(kept, dt); b.step(twin, dt); }
        // the same integrator now steps another world: twin's contacts are written first
        for (int n = 0; n < 50; ++n) b.step(other, dt);
    }   // a gone before kept's contacts were read
    expectSameRecords(kept.contacts, twin.contacts);
    EXPECT_GT(kept.contacts.size(), 50u);
}

TEST(DeferredContacts, AssignedListStartsTheNextStepAfresh)
{
    dda::World w = slidingHeap(), twin = slidingHeap();
    dda::ExplicitIntegrator a, b;
    const double dt = 0.5*a.stableStep(w);
    for (int n = 0; n < 300; ++n) { a.step(w, dt); b.step(twin, dt); }
    const long builds = a.pairListBuilds();
    // the caller's own list, with every spring cleared, replaces the integrator's
    dda::ContactList cleared = twin.contacts;
    for (dda::Contact& c : cleared.contacts) { c.gT = 0.0; c.fT = 0.0; }
    w.contacts = cleared;
    EXPECT_EQ(w.contacts.contacts[0].gT, 0.0);
    a.step(w, dt);
    EXPECT_EQ(a.pairListBuilds(), builds + 1);   // not continued: set up from the new list
    b.step(twin, dt);
    // the springs restarted from zero: after one step each is at most one increment
    double largest = 0.0, largestTwin = 0.0;
    for (const dda::Contact& c : w.contacts.contacts) largest = std::max(largest, std::abs(c.gT));
    for (const dda::Contact& c : twin.contacts.contacts) largestTwin = std::max(largestTwin, std::abs(c.gT));
    EXPECT_LT(largest, 0.5*largestTwin);
}

TEST(DeferredContacts, NonFiniteStepKeepsTheRecordsOfTheStateBefore)
{
    dda::World w = slidingHeap(), twin = slidingHeap();
    dda::ExplicitIntegrator a, b;
    const double dt = 0.5*a.stableStep(w);
    for (int n = 0; n < 300; ++n) { a.step(w, dt); b.step(twin, dt); }
    const dda::ContactList before = twin.contacts;   // read: filled before the failure
    w.discs[7].extFx = std::nan("");                 // w's still owed by the integrator
    EXPECT_THROW(a.step(w, dt), dda::Error);
    expectSameRecords(w.contacts, before);
    EXPECT_EQ(w.discs[7].x, twin.discs[7].x);
}

TEST(DeferredContacts, ChangesOfSizeFillFirstAndGiveANewVersion)
{
    CountingSource source;
    dda::ContactVector v;
    v.defer(&source);
    std::uint64_t version = v.version();
    dda::Contact c;
    c.gN = -2e-6;
    v.push_back(c);                          // appended to the filled contact
    EXPECT_EQ(source.fills, 1);
    ASSERT_EQ(v.size(), 2u);
    EXPECT_EQ(v[0].gN, -1e-6);
    EXPECT_EQ(v[1].gN, -2e-6);
    EXPECT_NE(v.version(), version);
    version = v.version();
    v.emplace_back().gN = -3e-6;
    v.insert(v.begin(), c);
    EXPECT_NE(v.version(), version);
    ASSERT_EQ(v.size(), 4u);
    EXPECT_EQ(v.front().gN, -2e-6);
    EXPECT_EQ(v.back().gN, -3e-6);
    v.erase(v.begin(), v.begin() + 1);
    v.pop_back();
    ASSERT_EQ(v.size(), 2u);
    EXPECT_EQ(v[0].gN, -1e-6);
    v.defer(&source);
    std::vector<dda::Contact>& raw = v;      // a reference for changes: filled, new version
    EXPECT_EQ(source.fills, 2);
    EXPECT_EQ(raw.size(), 1u);
}
