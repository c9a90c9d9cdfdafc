// The energy-consistent step for scenes with polygon bodies (PolygonEnergyConsistentIntegrator.hpp
// for the scheme; physics.md "Time integration (paper 3.2.2)").
#include "dda/polygons/PolygonEnergyConsistentIntegrator.hpp"
#include "dda/ContactPass.hpp"
#include "dda/DiscreteGradient.hpp"
#include "dda/Error.hpp"
#include "dda/PenaltyCoulombContact.hpp"
#include "integrators/StepHalving.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>
#include <tuple>

namespace dda {

namespace {

struct Dof { bool polygon; int index; };

//! The free bodies of the scene as unknowns, 3 each.
std::vector<Dof> freeBodies(const World& s)
{
    std::vector<Dof> d;
    for (std::size_t a = 0; a < s.discs.size(); ++a)
        if (!s.discs[a].fixed) d.push_back({false, int(a)});
    for (std::size_t a = 0; a < s.polygons.size(); ++a)
        if (!s.polygons[a].fixed) d.push_back({true, int(a)});
    return d;
}

template<class F>
void forBody(World& s, const Dof& d, F f)
{
    if (d.polygon) f(s.polygons[d.index]); else f(s.discs[d.index]);
}

//! One interacting pair: its penalty energy and the generalised normal contact forces on its
//! bodies (the elastic part kn <-g> only: friction and damping are per contact point, below).
struct PairRecord
{
    int type = 0, i = 0, kind = 0, k = 0;  // key: type 0 disc contact, 1 polygon contact
    int bi = -1, bk = -1;                  // unknowns (body index into dofs), -1 = does not move
    double V = 0.0;
    double noise = 0.0;   // round-off of V [J]: kn |g| dg, dg = eps (|p| + size) of the gaps
    double fi[3] = {0, 0, 0}, fk[3] = {0, 0, 0};
    bool operator<(const PairRecord& o) const
    {
        return std::tie(type, i, kind, k) < std::tie(o.type, o.i, o.kind, o.k);
    }
    bool sameKey(const PairRecord& o) const
    {
        return type == o.type && i == o.i && kind == o.kind && k == o.k;
    }
};

//! The key of one contact point: its tangential history and its frozen stick/slip branch are
//! kept under it. Disc contacts: (0, i, wall, k, 0); polygon contacts: (1, i, kind, k, feature).
struct PointKey
{
    int type = 0, i = 0, kind = 0, k = 0;
    std::uint32_t feature = 0;
    bool operator<(const PointKey& o) const
    {
        return std::tie(type, i, kind, k, feature) < std::tie(o.type, o.i, o.kind, o.k, o.feature);
    }
    bool operator==(const PointKey& o) const
    {
        return type == o.type && i == o.i && kind == o.kind && k == o.k && feature == o.feature;
    }
};

//! One contact point at a configuration: where it is, its normal and gap, the centres of its
//! bodies there (lever arms), the damping coefficient of the pair.
struct PointRecord
{
    PointKey key;
    int bi = -1, bk = -1;
    double px = 0, py = 0, nx = 0, ny = 1, gN = 0;
    double xi = 0, yi = 0, xk = 0, yk = 0;
    double c = 0;   // 2 zeta sqrt(kn m_eff) [N s/m]
};

//! What one contact point does over the step (friction and damping).
struct PointStep
{
    PointKey key;
    dg::TangentialStep tangential;
    double fElastic = 0.0;   // kn <-g_mid> [N]
    double fD = 0.0;         // damping force magnitude [N]; on k: -fD n, on i: +fD n
    double dgN = 0.0;        // normal relative displacement of the material points [m]
};

//! Evaluates contacts at configuration q: the pairs with their penalty energy and normal
//! forces, and the contact points.
class ContactEnergy
{
public:
    ContactEnergy(World& s, const std::vector<Dof>& dofs, BroadPhase& bp,
                  std::vector<CandidatePair>& pairs)
    : s_(s), dofs_(dofs), bp_(bp), pairs_(pairs)
    {
        discDof_.assign(s.discs.size(), -1);
        polyDof_.assign(s.polygons.size(), -1);
        for (std::size_t b = 0; b < dofs.size(); ++b)
            (dofs[b].polygon ? polyDof_ : discDof_)[dofs[b].index] = int(b);
    }

    void evaluate(const Eigen::VectorXd& q, std::vector<PairRecord>& out,
                  std::vector<PointRecord>* points = nullptr)
    {
        for (std::size_t b = 0; b < dofs_.size(); ++b)
            forBody(s_, dofs_[b], [&](auto& body) {
                body.x = q[3*b]; body.y = q[3*b + 1]; body.theta = q[3*b + 2];
            });
        discPass_ = updateDiscContacts(s_, empty_, 0.0, bp_, pairs_, discs_);
        fallbacks_ = 0;
        polygonPass_ = updatePolygonContacts(s_, emptyPolygon_, 0.0, polys_, &fallbacks_);
        const ContactSettings& law = s_.settings.contact;
        const double kn = law.kn;
        const bool damping = s_.models.damping;
        const double eps = std::numeric_limits<double>::epsilon();
        out.clear();
        if (points) points->clear();
        auto record = [&](int type, int i, int kind, int k, int bi, int bk) -> PairRecord& {
            PairRecord key;
            key.type = type; key.i = i; key.kind = kind; key.k = k;
            if (out.empty() || !out.back().sameKey(key))
            {
                key.bi = bi; key.bk = bk;
                out.push_back(key);
            }
            return out.back();
        };
        // The pair forces are the elastic ones, kn <-g>: the contact pass's fN also holds the
        // damping of the bodies' velocities at the start of the step, which is no part of the
        // potential V whose discrete gradient this is.
        for (const Contact& c : discs_.contacts)
        {
            const int bi = discDof_[c.i], bk = c.wall ? -1 : discDof_[c.k];
            PairRecord& r = record(0, c.i, c.wall ? 1 : 0, c.k, bi, bk);
            r.V += 0.5*kn*c.gN*c.gN;
            r.noise += kn*std::abs(c.gN)*eps*(std::abs(s_.discs[c.i].x)
                     + std::abs(s_.discs[c.i].y) + s_.discs[c.i].d);
            const double fN = -kn*c.gN;
            const double fx = -fN*c.nx, fy = -fN*c.ny;
            r.fi[0] += fx; r.fi[1] += fy;
            r.fk[0] -= fx; r.fk[1] -= fy;
            if (!points) continue;
            const Disc& D = s_.discs[c.i];
            PointRecord p;
            p.key = {0, c.i, c.wall ? 1 : 0, c.k, 0};
            p.bi = bi; p.bk = bk;
            p.nx = c.nx; p.ny = c.ny; p.gN = c.gN;
            p.xi = D.x; p.yi = D.y;
            p.px = D.x + c.li*c.nx; p.py = D.y + c.li*c.ny;
            if (!c.wall) { p.xk = s_.discs[c.k].x; p.yk = s_.discs[c.k].y; }
            if (damping)
                p.c = dampingCoefficient(law, s_.models,
                          contactEffectiveMass(D, c.wall ? nullptr : &s_.discs[c.k]));
            points->push_back(p);
        }
        for (const Contact& c : polys_.contacts)
        {
            const PolygonBody& P = s_.polygons[c.i];
            int bk = -1;
            double kx = 0.0, ky = 0.0, mk = 0.0;
            if (c.kind == ContactKind::polygonPolygon)
            {
                const PolygonBody& Q = s_.polygons[c.k];
                bk = polyDof_[c.k]; kx = Q.x; ky = Q.y; mk = Q.fixed ? 0.0 : Q.mass;
            }
            else if (c.kind == ContactKind::polygonDisc)
            {
                const Disc& D = s_.discs[c.k];
                bk = discDof_[c.k]; kx = D.x; ky = D.y; mk = D.fixed ? 0.0 : D.mass;
            }
            const int bi = polyDof_[c.i];
            PairRecord& r = record(1, c.i, int(c.kind), c.k, bi, bk);
            r.V += 0.5*kn*c.gN*c.gN;
            r.noise += kn*std::abs(c.gN)*eps*(std::abs(c.px) + std::abs(c.py) + 2.0*P.boundingRadius);
            const double fN = -kn*c.gN;
            const double fx = -fN*c.nx, fy = -fN*c.ny;
            r.fi[0] += fx; r.fi[1] += fy; r.fi[2] += (c.px - P.x)*fy - (c.py - P.y)*fx;
            r.fk[0] -= fx; r.fk[1] -= fy; r.fk[2] -= (c.px - kx)*fy - (c.py - ky)*fx;
            if (!points) continue;
            PointRecord p;
            p.key = {1, c.i, int(c.kind), c.k, c.feature};
            p.bi = bi; p.bk = bk;
            p.nx = c.nx; p.ny = c.ny; p.gN = c.gN; p.px = c.px; p.py = c.py;
            p.xi = P.x; p.yi = P.y; p.xk = kx; p.yk = ky;
            if (damping)
            {
                // m_eff as the explicit pass (ContactPass.cpp): both free, or the free one
                const double mi = P.fixed ? 0.0 : P.mass;
                const double mEff = (mi > 0.0 && mk > 0.0) ? mi*mk/(mi + mk) : std::max(mi, mk);
                p.c = dampingCoefficient(law, s_.models, mEff);
            }
            points->push_back(p);
        }
        std::sort(out.begin(), out.end());
    }

    //! The contact lists of the last evaluate (geometry; forces of the dt = 0 pass).
    const ContactList& discContacts() const { return discs_; }
    const ContactList& polygonContacts() const { return polys_; }
    double largestDiscOverlapRatio() const { return discPass_.largestOverlapRatio; }
    double largestPolygonOverlapRatio() const { return polygonPass_.largestPolygonOverlapRatio; }
    long ccdFallbacks() const { return fallbacks_; }

private:
    World& s_;
    const std::vector<Dof>& dofs_;
    BroadPhase& bp_;
    std::vector<CandidatePair>& pairs_;
    std::vector<int> discDof_, polyDof_;
    ContactList empty_, discs_;
    ContactList emptyPolygon_, polys_;
    ContactPassResult discPass_;
    ContactPassResult polygonPass_;
    long fallbacks_ = 0;
};

//! Total generalised contact force of the pairs.
void totalForce(const std::vector<PairRecord>& r, Eigen::VectorXd& F)
{
    F.setZero();
    for (const PairRecord& p : r)
        for (int c = 0; c < 3; ++c)
        {
            if (p.bi >= 0) F[3*p.bi + c] += p.fi[c];
            if (p.bk >= 0) F[3*p.bk + c] += p.fk[c];
        }
}

//! Sorted (key, value) list with lookup.
template<class T>
struct KeyedList
{
    std::vector<std::pair<PointKey, T>> items;
    const T* find(const PointKey& k) const
    {
        auto it = std::lower_bound(items.begin(), items.end(), k,
                                   [](const std::pair<PointKey, T>& a, const PointKey& b) {
                                       return a.first < b; });
        return it != items.end() && it->first == k ? &it->second : nullptr;
    }
    void sort()
    {
        std::sort(items.begin(), items.end(),
                  [](const std::pair<PointKey, T>& a, const std::pair<PointKey, T>& b) {
                      return a.first < b.first; });
    }
};

} // namespace

PolygonEnergyConsistentIntegrator::PolygonEnergyConsistentIntegrator(ImplicitSettings settings,
                                                                     int maxStepCuts)
:
    settings_(settings), maxStepCuts_(maxStepCuts)
{
    if (!(settings_.tolerance > 0.0) || settings_.maxIterations < 1 || maxStepCuts_ < 0)
        throw Error("dda::PolygonEnergyConsistentIntegrator: tolerance must be > 0, "
                    "maxIterations >= 1 and maxStepCuts >= 0");
}

// One Newton solve over dt: the unknowns, the contact evaluations and the iterate of the
// attempt, with its stages as member functions.
struct PolygonEnergyConsistentIntegrator::Step
{
    PolygonEnergyConsistentIntegrator& self;
    World& scene;
    const double dt;
    const ContactSettings& law;
    const bool friction, damping;
    const std::vector<Dof> dofs;
    const std::size_t n;
    Eigen::VectorXd q0, v0, M, Fw, Facc;
    double sizeRef = 0.0;
    KeyedList<double> history;   // tangential history at n, by contact point
    ContactEnergy energy;
    std::vector<PairRecord> pairs0, pairs1, pairsM;
    std::vector<PointRecord> pointsM;
    std::vector<PointStep> steps;
    std::map<PointKey, dg::TangentialBranch> branches;   // once frozen (see newton)
    bool frozen = false;
    Eigen::VectorXd Falg, u, R;
    double scale = 0.0, rel = 0.0;
    int it = 0;

    Step(PolygonEnergyConsistentIntegrator& integrator, World& s, double h);
    Eigen::VectorXd residual(const Eigen::VectorXd& u, double& scale);
    void mismatchForces(const Eigen::VectorXd& u);
    void pointForces(const Eigen::VectorXd& u);
    bool newton();
    void newtonStep();
    void restore();
    void commitBodies();
    void commitContacts();
};

// The unknowns (x, y, theta of every free body), the loads, the tangential history at n, the
// predictor's forces and the contacts at q_n
PolygonEnergyConsistentIntegrator::Step::Step(PolygonEnergyConsistentIntegrator& integrator,
                                              World& s, double h)
:
    self(integrator), scene(s), dt(h), law(s.settings.contact),
    friction(s.models.friction), damping(s.models.damping), dofs(freeBodies(s)),
    n(3*dofs.size()), q0(n), v0(n), M(n), Fw(n), Facc(n),
    energy(s, dofs, integrator.broadPhase_, integrator.pairs_), Falg(n)
{
    for (std::size_t b = 0; b < dofs.size(); ++b)
    {
        const Dof& d = dofs[b];
        forBody(scene, d, [&](auto& body) {
            q0.segment<3>(3*b) << body.x, body.y, body.theta;
            v0.segment<3>(3*b) << body.vx, body.vy, body.omega;
            M.segment<3>(3*b) << body.mass, body.mass, body.inertia;
            Fw.segment<3>(3*b) << body.extFx, body.extFy, body.extTorque;
        });
        if (d.polygon)
        {
            const PolygonBody& p = scene.polygons[d.index];
            Fw[3*b] += scene.weightX(p); Fw[3*b + 1] += scene.weightY(p);
            sizeRef = std::max(sizeRef, p.boundingRadius);
        }
        else
        {
            const Disc& c = scene.discs[d.index];
            Fw[3*b] += scene.weightX(c); Fw[3*b + 1] += scene.weightY(c);
            sizeRef = std::max(sizeRef, c.radius());
        }
    }

    for (const Contact& c : scene.contacts.contacts)
        history.items.push_back({polygonKind(c.kind) ? PointKey{1, c.i, int(c.kind), c.k, c.feature}
                                                     : PointKey{0, c.i, c.wall ? 1 : 0, c.k, 0}, c.gT});
    history.sort();

    // predictor: explicit, with the contact forces of the last step (friction included), so
    // that a body resting on friction starts near its resting solution
    DiscForces discF, polyF;
    accumulateForces(scene, discF, polyF);
    for (std::size_t b = 0; b < dofs.size(); ++b)
    {
        const DiscForces& f = dofs[b].polygon ? polyF : discF;
        const int a = dofs[b].index;
        Facc.segment<3>(3*b) << f.fx[a], f.fy[a], f.torque[a];
    }
    energy.evaluate(q0, pairs0);
}

// The residual of the increments u = q1 - q0 (and its scale): the discrete-gradient normal
// forces (mismatchForces), friction and damping at the mid-step points (pointForces)
Eigen::VectorXd PolygonEnergyConsistentIntegrator::Step::residual(const Eigen::VectorXd& u,
                                                                  double& scale)
{
    energy.evaluate(q0 + u, pairs1);
    energy.evaluate(q0 + 0.5*u, pairsM, (friction || damping) ? &pointsM : nullptr);
    totalForce(pairsM, Falg);
    mismatchForces(u);
    pointForces(u);
    const Eigen::VectorXd inertia = M.cwiseProduct(u - dt*v0);
    scale = inertia.norm() + 0.5*dt*dt*(Falg.norm() + Fw.norm()) + M.cwiseProduct(dt*v0).norm()
          + 1e-300;
    return Eigen::VectorXd(inertia - 0.5*dt*dt*(Falg + Fw));
}

// The discrete gradient corrected pair by pair: e = V_p(q1) - V_p(q0) + F_p(q_mid) . u is the
// mismatch of the mid-point force; for two moving bodies it is removed by a central force pair
// s d (d the mid-step line of centres, s = -e/(d . (dx_k - dx_i))), which keeps linear and
// angular momentum; against a fixed body or wall (or when the centres do not approach:
// |d . du| < 0.1 |du|), along the mass-weighted increment of the moving bodies (Gonzalez 1996).
void PolygonEnergyConsistentIntegrator::Step::mismatchForces(const Eigen::VectorXd& u)
{
    std::size_t a = 0, b = 0, m = 0;
    auto gen = [&](const double* f, int body) {
        return body < 0 ? 0.0 : f[0]*u[3*body] + f[1]*u[3*body + 1] + f[2]*u[3*body + 2];
    };
    // walk the union of the three sorted lists
    for (;;)
    {
        const PairRecord* next = nullptr;
        for (const PairRecord* c : {a < pairs0.size() ? &pairs0[a] : nullptr,
                                    b < pairs1.size() ? &pairs1[b] : nullptr,
                                    m < pairsM.size() ? &pairsM[m] : nullptr})
            if (c && (!next || *c < *next)) next = c;
        if (!next) break;
        const PairRecord key = *next;
        double e = 0.0, noise = 0.0;
        if (a < pairs0.size() && pairs0[a].sameKey(key)) { e -= pairs0[a].V; noise += pairs0[a++].noise; }
        if (b < pairs1.size() && pairs1[b].sameKey(key)) { e += pairs1[b].V; noise += pairs1[b++].noise; }
        if (m < pairsM.size() && pairsM[m].sameKey(key))
        {
            const PairRecord& p = pairsM[m++];
            const double w = gen(p.fi, p.bi) + gen(p.fk, p.bk);
            e += w;
            noise += 4.0*std::numeric_limits<double>::epsilon()*std::abs(w) + 2.0*p.noise;
        }
        // A mismatch within the round-off of its terms is no mismatch: removing it would add
        // a force ~ noise/|u|, which grows without bound as a body comes to rest (a block
        // resting on friction, |u| ~ 1e-14 m: force noise 1e-7 of its weight, and Newton
        // stalled on it). The gaps are differences of coordinates: their round-off is
        // eps (|p| + size), far above eps |g| (PairRecord::noise). Gonzalez's discrete
        // gradient of the disc scheme has the same cut (DiscreteGradient.cpp,
        // gonzalezDirection). What is left, <= 4 noise per pair and step, is round-off of the
        // budget's elastic energy itself.
        if (!(std::abs(e) > 4.0*noise)) continue;
        const int bi = key.bi, bk = key.bk;
        if (bi >= 0 && bk >= 0)
        {
            const double dx = q0[3*bk] + 0.5*u[3*bk] - q0[3*bi] - 0.5*u[3*bi];
            const double dy = q0[3*bk + 1] + 0.5*u[3*bk + 1] - q0[3*bi + 1] - 0.5*u[3*bi + 1];
            const double len = std::hypot(dx, dy);
            const double rx = u[3*bk] - u[3*bi], ry = u[3*bk + 1] - u[3*bi + 1];
            const double D = len > 0.0 ? (dx*rx + dy*ry)/len : 0.0;
            if (std::abs(D) > 0.1*std::hypot(rx, ry) && D != 0.0)
            {
                const double sc = -e/D;
                Falg[3*bk] += sc*dx/len;  Falg[3*bk + 1] += sc*dy/len;
                Falg[3*bi] -= sc*dx/len;  Falg[3*bi + 1] -= sc*dy/len;
                continue;
            }
        }
        double uMu = 0.0;
        for (int body : {bi, bk})
            if (body >= 0)
                for (int c = 0; c < 3; ++c) uMu += M[3*body + c]*u[3*body + c]*u[3*body + c];
        if (!(uMu > 0.0)) continue;
        for (int body : {bi, bk})
            if (body >= 0)
                for (int c = 0; c < 3; ++c) Falg[3*body + c] -= e/uMu*M[3*body + c]*u[3*body + c];
    }
}

// Friction and damping at the mid-step contact points. With r = p - (centre at mid-step) the
// lever arm of a body, the material points at p move over the step by dx + dtheta (-r_y, r_x);
// d = that of k minus that of i. The tangential spring takes dgT = t . d (as
// DiscreteGradient.hpp's tangentialIncrement for discs), the damping dgN = n . d. A force F_i
// at p on i (and -F_i on k) has the generalised forces (F_i, r_i x F_i) and
// (-F_i, -(r_k x F_i)), so its work over the step is exactly -F_i . d: -fT dgT for the spring,
// -fD dgN for the damping.
void PolygonEnergyConsistentIntegrator::Step::pointForces(const Eigen::VectorXd& u)
{
    steps.resize(pointsM.size());
    for (std::size_t c = 0; c < pointsM.size(); ++c)
    {
        const PointRecord& p = pointsM[c];
        PointStep& s = steps[c];
        s.key = p.key;
        const double rix = p.px - p.xi, riy = p.py - p.yi;
        const double rkx = p.px - p.xk, rky = p.py - p.yk;
        double ddx = 0.0, ddy = 0.0;
        if (p.bi >= 0)
        {
            const double ux = u[3*p.bi], uy = u[3*p.bi + 1], th = u[3*p.bi + 2];
            ddx -= ux - th*riy; ddy -= uy + th*rix;
        }
        if (p.bk >= 0)
        {
            const double ux = u[3*p.bk], uy = u[3*p.bk + 1], th = u[3*p.bk + 2];
            ddx += ux - th*rky; ddy += uy + th*rkx;
        }
        const double tx = -p.ny, ty = p.nx;
        s.dgN = p.nx*ddx + p.ny*ddy;
        const double dgT = tx*ddx + ty*ddy;
        s.fElastic = -law.kn*p.gN;
        // Damping c dgN/dt (the mid-step normal relative velocity), limited to the elastic
        // force kn <-g_mid>: a point exists only while it overlaps at mid-step, and the limit
        // makes its force go to 0 with its overlap (continuous for Newton when a point
        // appears or leaves: the disc scheme's o = min(g, 0) does that for discs), and no
        // tension when the bodies separate. Its work -fD dgN is <= 0 whatever the limit:
        // fD has the sign of dgN.
        s.fD = damping ? std::clamp(p.c*s.dgN/dt, -s.fElastic, s.fElastic) : 0.0;
        if (friction)
        {
            const double* g0 = history.find(p.key);
            const double gT0 = g0 ? *g0 : 0.0;
            // Coulomb cap with the step's compressive normal force incl. damping (as discs)
            const double fNcap = std::max(0.0, s.fElastic - s.fD);
            auto br = frozen ? branches.find(p.key) : branches.end();
            s.tangential = br != branches.end()
                ? dg::tangentialStep(law.kt, law.mu, fNcap, gT0, dgT, br->second)
                : dg::tangentialStep(law.kt, law.mu, fNcap, gT0, dgT);
        }
        else s.tangential = dg::TangentialStep{};
        const double fT = s.tangential.fT;
        const double Fx = s.fD*p.nx + fT*tx, Fy = s.fD*p.ny + fT*ty;   // on i
        if (p.bi >= 0)
        {
            Falg[3*p.bi] += Fx; Falg[3*p.bi + 1] += Fy;
            Falg[3*p.bi + 2] += rix*Fy - riy*Fx;
        }
        if (p.bk >= 0)
        {
            Falg[3*p.bk] -= Fx; Falg[3*p.bk + 1] -= Fy;
            Falg[3*p.bk + 2] -= rkx*Fy - rky*Fx;
        }
    }
}

// Newton from the predictor. The tangential law is piecewise smooth (stick/slip, and the
// clamp of an old spring to a smaller cap); iterates that straddle its kinks can cycle. As in
// DDA's open-close iteration (the disc integrator, EnergyConsistentIntegrator.cpp, uses a
// semi-smooth Newton instead): the first
// freeIterations iterations pick each point's branch afresh; then the branches are frozen,
// Newton converges on the smooth piece, the branches are checked, inconsistent ones switched
// (dg::nextBranch) and Newton continues. True when converged on consistent branches.
bool PolygonEnergyConsistentIntegrator::Step::newton()
{
    const ImplicitSettings& settings = self.settings_;
    u = dt*v0 + 0.5*dt*dt*Facc.cwiseQuotient(M);
    R = residual(u, scale);
    rel = R.norm()/scale;
    const int freeIterations = 4;
    int quietSwitches = 0;
    for (;;)
    {
        if (rel <= settings.tolerance)
        {
            bool consistent = true;
            if (frozen) for (const PointStep& s : steps) consistent = consistent && s.tangential.consistent;
            if (consistent && u.allFinite()) return true;
            for (const PointStep& s : steps)
                if (!s.tangential.consistent) branches[s.key] = dg::nextBranch(s.tangential);
            R = residual(u, scale);
            rel = R.norm()/scale;
            // a switch that changed nothing measurable: check the new branches at once
            if (rel <= settings.tolerance && ++quietSwitches < 4) continue;
        }
        if (it >= settings.maxIterations) return false;
        if (friction && !frozen && it >= freeIterations)
        {
            for (const PointStep& s : steps) branches[s.key] = s.tangential.branch;
            frozen = true;
            R = residual(u, scale);
            rel = R.norm()/scale;
        }
        ++it;
        quietSwitches = 0;
        newtonStep();
    }
}

// One iteration: the finite-difference Jacobian (central, dense: 3 unknowns per free body),
// its solve, and backtracking on |R|
void PolygonEnergyConsistentIntegrator::Step::newtonStep()
{
    Eigen::MatrixXd J(n, n);
    for (std::size_t j = 0; j < n; ++j)
    {
        const double h = (j % 3 == 2 ? 1e-7 : 1e-7*sizeRef) + 1e-7*std::abs(u[j]);
        Eigen::VectorXd up = u, um = u;
        up[j] += h; um[j] -= h;
        double s1, s2;
        J.col(j) = (residual(up, s1) - residual(um, s2))/(2.0*h);
    }
    const Eigen::VectorXd du = J.partialPivLu().solve(-R);
    double lambda = 1.0;
    Eigen::VectorXd uNew, RNew;
    double sNew = 0.0;
    for (int bt = 0; bt < 8; ++bt, lambda *= 0.5)
    {
        uNew = u + lambda*du;
        RNew = residual(uNew, sNew);
        if (RNew.norm() < R.norm()) break;
    }
    u = uNew; R = RNew; scale = sNew;
    rel = R.norm()/scale;
}

// the positions at n (the contact evaluations moved the bodies)
void PolygonEnergyConsistentIntegrator::Step::restore()
{
    for (std::size_t b = 0; b < dofs.size(); ++b)
        forBody(scene, dofs[b], [&](auto& body) {
            body.x = q0[3*b]; body.y = q0[3*b + 1]; body.theta = q0[3*b + 2];
        });
}

// positions, velocities and the external work of the loads (weights are in the
// gravitational energy)
void PolygonEnergyConsistentIntegrator::Step::commitBodies()
{
    for (std::size_t b = 0; b < dofs.size(); ++b)
        forBody(scene, dofs[b], [&](auto& body) {
            body.x = q0[3*b] + u[3*b]; body.y = q0[3*b + 1] + u[3*b + 1];
            body.theta = q0[3*b + 2] + u[3*b + 2];
            body.vx = 2.0*u[3*b]/dt - v0[3*b];
            body.vy = 2.0*u[3*b + 1]/dt - v0[3*b + 1];
            body.omega = 2.0*u[3*b + 2]/dt - v0[3*b + 2];
        });
    double wDisc = 0.0, wPoly = 0.0;
    for (std::size_t b = 0; b < dofs.size(); ++b)
    {
        const Dof& d = dofs[b];
        forBody(scene, d, [&](auto& body) {
            (d.polygon ? wPoly : wDisc) += body.extFx*u[3*b] + body.extFy*u[3*b + 1]
                                         + body.extTorque*u[3*b + 2];
        });
    }
    scene.energy.externalWork += wDisc;
    scene.energy.externalWork += wPoly;
}

// The contacts at n+1: the geometry of the end configuration; the forces and the new
// tangential elongation those of the step's mid-step point with the same key. Dissipation:
// the friction and damping of every mid-step point; a spring of n that no mid-step point
// carries on, and a mid-step spring that no contact at n+1 carries on, are released by slip
// (as the explicit pass does with a contact that ends). Then kinetic + gravitational +
// elastic (normal, tangential) + dissipated - external work is conserved to the Newton
// tolerance (header comment).
void PolygonEnergyConsistentIntegrator::Step::commitContacts()
{
    KeyedList<const PointStep*> mid;
    for (const PointStep& s : steps) mid.items.push_back({s.key, &s});
    mid.sort();
    double fricDisc = 0.0, fricPoly = 0.0, dampDisc = 0.0, dampPoly = 0.0;
    for (const PointStep& s : steps)
    {
        double& f = s.key.type == 0 ? fricDisc : fricPoly;
        (s.key.type == 0 ? dampDisc : dampPoly) += s.fD*s.dgN;
        f += s.tangential.dissipated;
    }
    for (const auto& h : history.items)
        if (!mid.find(h.first))
            (h.first.type == 0 ? fricDisc : fricPoly) += 0.5*law.kt*h.second*h.second;

    energy.evaluate(q0 + u, pairs1);
    KeyedList<bool> kept;   // mid-step points carried on at n+1
    // a contact's forces and spring from the mid-step point of its key
    auto carryOn = [&](const PointKey& key, auto& c)
    {
        const PointStep* const* s = mid.find(key);
        c.fN = -law.kn*c.gN; c.fT = 0.0; c.gT = 0.0; c.slipping = false;
        if (!s) return;
        c.fN = (*s)->fElastic - (*s)->fD;
        c.fT = (*s)->tangential.fT;
        c.gT = friction ? (*s)->tangential.gT1 : 0.0;
        c.slipping = (*s)->tangential.slipping;
        kept.items.push_back({key, true});
    };
    ContactList discNext = energy.discContacts();
    for (Contact& c : discNext.contacts) carryOn(PointKey{0, c.i, c.wall ? 1 : 0, c.k, 0}, c);
    ContactList polyNext = energy.polygonContacts();
    for (Contact& c : polyNext.contacts)
        carryOn(PointKey{1, c.i, int(c.kind), c.k, c.feature}, c);
    kept.sort();
    for (const PointStep& s : steps)
        if (!kept.find(s.key))
            (s.key.type == 0 ? fricDisc : fricPoly) += s.tangential.energy1;
    scene.contacts = std::move(discNext);
    scene.contacts.contacts.insert(scene.contacts.contacts.end(), polyNext.contacts.begin(),
                                   polyNext.contacts.end());
    scene.contactsCurrent = true;
    scene.contactsCurrent = true;
    scene.energy.dissipatedFriction += fricDisc;
    scene.energy.dissipatedFriction += fricPoly;
    scene.energy.dissipatedDamping += dampDisc;
    scene.energy.dissipatedDamping += dampPoly;
}

bool PolygonEnergyConsistentIntegrator::attempt(World& scene, double dt, StepReport& report)
{
    Step step(*this, scene, dt);
    const bool done = step.newton();
    report.newtonIterations += step.it;
    report.residual = step.rel;
    if (!done)
    {
        step.restore();
        return false;
    }
    // the evaluations of u itself (the last call may have been another iterate's)
    step.R = step.residual(step.u, step.scale);
    step.commitBodies();
    step.commitContacts();
    scene.diagnostics.largestOverlapRatio = step.energy.largestDiscOverlapRatio();
    scene.diagnostics.largestPolygonOverlapRatio = step.energy.largestPolygonOverlapRatio();
    scene.diagnostics.ccdFallbacks += step.energy.ccdFallbacks();
    scene.time += dt;
    ++scene.diagnostics.steps;
    scene.updateEnergy();
    return true;
}

double PolygonEnergyConsistentIntegrator::stableStep(const World&) const
{
    return std::numeric_limits<double>::infinity();
}

StepReport PolygonEnergyConsistentIntegrator::step(World& scene, double dt)
{
    if (!(dt > 0.0) || !std::isfinite(dt))
        throw Error("dda::PolygonEnergyConsistentIntegrator: deltaT must be > 0");
    if (!scene.contactsCurrent || !scene.contactsCurrent) evaluateContacts(scene);

    StepReport report;
    const World before = scene;
    const long steps0 = scene.diagnostics.steps;
    auto piece = [&](double h, int)
    {
        if (attempt(scene, h, report)) return true;
        report.message = "step cut";
        return false;
    };
    auto giveUp = [&](int depth)
    {
        scene = before;
        std::ostringstream os;
        os << "dda::PolygonEnergyConsistentIntegrator: Newton did not converge in the step "
           << "from time " << before.time << " s with deltaT = " << dt << " s (cut to "
           << std::ldexp(dt, -depth) << " s; relative residual " << report.residual
           << ", tolerance " << settings_.tolerance << "); the state before the step is kept";
        throw Error(os.str());
    };
    detail::halvingSteps(dt, maxStepCuts_, piece, giveUp);
    // a cut step counts as one step
    scene.diagnostics.steps = steps0 + 1;
    scene.time = before.time + dt;
    return report;
}

std::unique_ptr<Integrator> makePolygonIntegrator(const std::string& name,
                                                  const ExplicitSettings& settings,
                                                  const ImplicitSettings& implicitSettings)
{
    if (name == "explicit") return std::make_unique<ExplicitIntegrator>(settings);
    if (name == "energyConsistent")
        return std::make_unique<PolygonEnergyConsistentIntegrator>(implicitSettings);
    throw Error("dda::makePolygonIntegrator: unknown integrator '" + name
                + "'; valid integrators for polygon scenes are explicit, energyConsistent");
}

} // namespace dda
