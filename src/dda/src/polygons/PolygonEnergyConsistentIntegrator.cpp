#include "dda/polygons/PolygonEnergyConsistentIntegrator.hpp"
#include "dda/ContactPass.hpp"
#include "dda/Error.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace dda {

namespace {

struct Dof { bool polygon; int index; };

//! The free bodies of the scene as unknowns, 3 each.
std::vector<Dof> freeBodies(const PolygonScene& s)
{
    std::vector<Dof> d;
    for (std::size_t a = 0; a < s.world.discs.size(); ++a)
        if (!s.world.discs[a].fixed) d.push_back({false, int(a)});
    for (std::size_t a = 0; a < s.polygons.size(); ++a)
        if (!s.polygons[a].fixed) d.push_back({true, int(a)});
    return d;
}

template<class F>
void forBody(PolygonScene& s, const Dof& d, F f)
{
    if (d.polygon) f(s.polygons[d.index]); else f(s.world.discs[d.index]);
}

//! One interacting pair: its penalty energy and the generalised contact forces on its bodies.
struct PairRecord
{
    int type = 0, i = 0, kind = 0, k = 0;  // key: type 0 disc contact, 1 polygon contact
    int bi = -1, bk = -1;                  // unknowns (body index into dofs), -1 = does not move
    double V = 0.0;
    double fi[3] = {0, 0, 0}, fk[3] = {0, 0, 0};
    bool operator<(const PairRecord& o) const
    {
        if (type != o.type) return type < o.type;
        if (i != o.i) return i < o.i;
        if (kind != o.kind) return kind < o.kind;
        return k < o.k;
    }
    bool sameKey(const PairRecord& o) const
    {
        return type == o.type && i == o.i && kind == o.kind && k == o.k;
    }
};

//! Evaluates contacts at configuration q: the pairs with their penalty energy and forces.
class ContactEnergy
{
public:
    ContactEnergy(PolygonScene& s, const std::vector<Dof>& dofs, BroadPhase& bp,
                  std::vector<CandidatePair>& pairs)
    : s_(s), dofs_(dofs), bp_(bp), pairs_(pairs)
    {
        discDof_.assign(s.world.discs.size(), -1);
        polyDof_.assign(s.polygons.size(), -1);
        for (std::size_t b = 0; b < dofs.size(); ++b)
            (dofs[b].polygon ? polyDof_ : discDof_)[dofs[b].index] = int(b);
    }

    void evaluate(const Eigen::VectorXd& q, std::vector<PairRecord>& out)
    {
        for (std::size_t b = 0; b < dofs_.size(); ++b)
            forBody(s_, dofs_[b], [&](auto& body) {
                body.x = q[3*b]; body.y = q[3*b + 1]; body.theta = q[3*b + 2];
            });
        updateContacts(s_.world, empty_, 0.0, bp_, pairs_, discs_);
        updatePolygonContacts(s_, emptyPolygon_, 0.0, polys_);
        const double kn = s_.world.settings.contact.kn;
        out.clear();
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
        for (const Contact& c : discs_.contacts)
        {
            PairRecord& r = record(0, c.i, c.wall ? 1 : 0, c.k, discDof_[c.i],
                                   c.wall ? -1 : discDof_[c.k]);
            r.V += 0.5*kn*c.gN*c.gN;
            const double fx = -c.fN*c.nx - c.fT*c.ny, fy = -c.fN*c.ny + c.fT*c.nx;
            r.fi[0] += fx; r.fi[1] += fy; r.fi[2] += c.li*c.fT;
            r.fk[0] -= fx; r.fk[1] -= fy; r.fk[2] += c.lk*c.fT;
        }
        for (const PolygonContact& c : polys_.contacts)
        {
            int bk = -1;
            double kx = 0.0, ky = 0.0;
            if (c.kind == PolygonContactKind::polygonPolygon)
            {
                bk = polyDof_[c.k]; kx = s_.polygons[c.k].x; ky = s_.polygons[c.k].y;
            }
            else if (c.kind == PolygonContactKind::polygonDisc)
            {
                bk = discDof_[c.k]; kx = s_.world.discs[c.k].x; ky = s_.world.discs[c.k].y;
            }
            PairRecord& r = record(1, c.i, int(c.kind), c.k, polyDof_[c.i], bk);
            r.V += 0.5*kn*c.gN*c.gN;
            const double fx = -c.fN*c.nx - c.fT*c.ny, fy = -c.fN*c.ny + c.fT*c.nx;
            const PolygonBody& P = s_.polygons[c.i];
            r.fi[0] += fx; r.fi[1] += fy; r.fi[2] += (c.px - P.x)*fy - (c.py - P.y)*fx;
            r.fk[0] -= fx; r.fk[1] -= fy; r.fk[2] -= (c.px - kx)*fy - (c.py - ky)*fx;
        }
        std::sort(out.begin(), out.end());
    }

private:
    PolygonScene& s_;
    const std::vector<Dof>& dofs_;
    BroadPhase& bp_;
    std::vector<CandidatePair>& pairs_;
    std::vector<int> discDof_, polyDof_;
    ContactList empty_, discs_;
    PolygonContactList emptyPolygon_, polys_;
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

bool PolygonEnergyConsistentIntegrator::attempt(PolygonScene& scene, double dt, StepReport& report)
{
    const std::vector<Dof> dofs = freeBodies(scene);
    const std::size_t n = 3*dofs.size();
    Eigen::VectorXd q0(n), v0(n), M(n), Fw(n);
    double sizeRef = 0.0;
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
            const Disc& c = scene.world.discs[d.index];
            Fw[3*b] += scene.world.weightX(c); Fw[3*b + 1] += scene.world.weightY(c);
            sizeRef = std::max(sizeRef, c.radius());
        }
    }
    ContactEnergy energy(scene, dofs, broadPhase_, pairs_);
    std::vector<PairRecord> pairs0, pairs1, pairsM;
    energy.evaluate(q0, pairs0);
    Eigen::VectorXd F0(n);
    totalForce(pairs0, F0);

    // residual of the increments u = q1 - q0. The discrete gradient is corrected pair by pair:
    // e = V_p(q1) - V_p(q0) + F_p(q_mid) . u is the mismatch of the mid-point force; for two
    // moving bodies it is removed by a central force pair s d (d the mid-step line of centres,
    // s = -e/(d . (dx_k - dx_i))), which keeps linear and angular momentum; against a fixed
    // body or wall (or when the centres do not approach: |d . du| < 0.1 |du|), along the
    // mass-weighted increment of the moving bodies (Gonzalez 1996).
    Eigen::VectorXd Falg(n);
    auto residual = [&](const Eigen::VectorXd& u, double& scale) {
        energy.evaluate(q0 + u, pairs1);
        energy.evaluate(q0 + 0.5*u, pairsM);
        totalForce(pairsM, Falg);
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
            double e = 0.0;
            if (a < pairs0.size() && pairs0[a].sameKey(key)) e -= pairs0[a++].V;
            if (b < pairs1.size() && pairs1[b].sameKey(key)) e += pairs1[b++].V;
            if (m < pairsM.size() && pairsM[m].sameKey(key))
            {
                const PairRecord& p = pairsM[m++];
                e += gen(p.fi, p.bi) + gen(p.fk, p.bk);
            }
            if (e == 0.0) continue;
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
        const Eigen::VectorXd inertia = M.cwiseProduct(u - dt*v0);
        scale = inertia.norm() + 0.5*dt*dt*(Falg.norm() + Fw.norm()) + M.cwiseProduct(dt*v0).norm()
              + 1e-300;
        return Eigen::VectorXd(inertia - 0.5*dt*dt*(Falg + Fw));
    };

    // predictor: explicit
    Eigen::VectorXd u = dt*v0 + 0.5*dt*dt*(F0 + Fw).cwiseQuotient(M);
    double scale = 0.0;
    Eigen::VectorXd R = residual(u, scale);
    double rel = R.norm()/scale;
    Eigen::MatrixXd J(n, n);
    int it = 0;
    for (; it < settings_.maxIterations && rel > settings_.tolerance; ++it)
    {
        // finite-difference Jacobian (central)
        for (std::size_t j = 0; j < n; ++j)
        {
            const double h = (j % 3 == 2 ? 1e-7 : 1e-7*sizeRef) + 1e-7*std::abs(u[j]);
            Eigen::VectorXd up = u, um = u;
            up[j] += h; um[j] -= h;
            double s1, s2;
            J.col(j) = (residual(up, s1) - residual(um, s2))/(2.0*h);
        }
        const Eigen::VectorXd du = J.partialPivLu().solve(-R);
        // backtracking on |R|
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
    report.newtonIterations += it;
    report.residual = rel;
    if (!(rel <= settings_.tolerance) || !u.allFinite())
    {
        // restore positions
        for (std::size_t b = 0; b < dofs.size(); ++b)
            forBody(scene, dofs[b], [&](auto& body) {
                body.x = q0[3*b]; body.y = q0[3*b + 1]; body.theta = q0[3*b + 2];
            });
        return false;
    }
    // commit
    for (std::size_t b = 0; b < dofs.size(); ++b)
        forBody(scene, dofs[b], [&](auto& body) {
            body.x = q0[3*b] + u[3*b]; body.y = q0[3*b + 1] + u[3*b + 1];
            body.theta = q0[3*b + 2] + u[3*b + 2];
            body.vx = 2.0*u[3*b]/dt - v0[3*b];
            body.vy = 2.0*u[3*b + 1]/dt - v0[3*b + 1];
            body.omega = 2.0*u[3*b + 2]/dt - v0[3*b + 2];
        });
    // external work of the loads (weights are in the gravitational energy)
    double wDisc = 0.0, wPoly = 0.0;
    for (std::size_t b = 0; b < dofs.size(); ++b)
    {
        const Dof& d = dofs[b];
        forBody(scene, d, [&](auto& body) {
            (d.polygon ? wPoly : wDisc) += body.extFx*u[3*b] + body.extFy*u[3*b + 1]
                                         + body.extTorque*u[3*b + 2];
        });
    }
    scene.world.energy.externalWork += wDisc;
    scene.polygonEnergy.externalWork += wPoly;
    scene.world.time += dt;
    ++scene.world.diagnostics.steps;
    evaluateContacts(scene);
    return true;
}

StepReport PolygonEnergyConsistentIntegrator::step(PolygonScene& scene, double dt)
{
    const ActiveModels& m = scene.world.models;
    if (m.friction || m.damping)
        throw Error("dda::PolygonEnergyConsistentIntegrator: integrator energyConsistent supports "
                    "polygon scenes with frictionless, undamped contacts only (kt = 0 or mu = 0, "
                    "normalDamping 0; issue 8); use integrator explicit");
    if (!(dt > 0.0)) throw Error("dda::PolygonEnergyConsistentIntegrator: deltaT must be > 0");
    if (!scene.contactsCurrent || !scene.world.contactsCurrent) evaluateContacts(scene);

    StepReport report;
    // recursive halving: a stack of (dt, depth) pieces
    struct Piece { double dt; int depth; };
    std::vector<Piece> todo = {{dt, 0}};
    const PolygonScene before = scene;
    while (!todo.empty())
    {
        const Piece p = todo.back();
        todo.pop_back();
        if (attempt(scene, p.dt, report)) continue;
        if (p.depth >= maxStepCuts_)
        {
            scene = before;
            std::ostringstream os;
            os << "dda::PolygonEnergyConsistentIntegrator: Newton did not converge in the step "
               << "from time " << before.world.time << " s with deltaT = " << dt << " s (cut to "
               << p.dt << " s; relative residual " << report.residual << ", tolerance "
               << settings_.tolerance << "); the state before the step is kept";
            throw Error(os.str());
        }
        todo.push_back({0.5*p.dt, p.depth + 1});
        todo.push_back({0.5*p.dt, p.depth + 1});
        report.message = "step cut";
    }
    return report;
}

} // namespace dda
