// The energy-consistent implicit integrator (EnergyConsistentIntegrator.hpp for the stages;
// physics.md "Time integration (paper 3.2.2)").
#include "dda/EnergyConsistentIntegrator.hpp"

#include "dda/ContactPass.hpp"
#include "dda/DiscreteGradient.hpp"
#include "dda/Error.hpp"
#include "dda/NarrowPhase.hpp"
#include "dda/PenaltyCoulombContact.hpp"
#include "dda/World.hpp"
#include "integrators/StepHalving.hpp"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/Sparse>
#include <Eigen/SparseLU>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>

namespace dda {

namespace {

using dg::P2;

// Start-of-step data of one pair, fixed during the Newton iterations.
struct PairData
{
    int i = 0, k = 0;
    bool wall = false;
    int dofI = -1, dofK = -1;  // first unknown of i / k, -1 when fixed (or a wall)
    double ri = 0.0, rk = 0.0;
    double shiftK = 0.0;       // added to k's x: its nearest image to i (periodic scenes) [m]
    double gT0 = 0.0;          // tangential history at n
    double c = 0.0;            // damping coefficient c = 2 zeta sqrt(kn m_eff) [N s/m]
    P2 a, b;                   // the wall's end points
    // the tangential branch at the last Newton iterate, whether the one before had it too,
    // and how often it changed in this solve (the Jacobian of a pair whose branch differs
    // from the expected one at the start, or has just changed for the first time, is taken
    // on stick: newton())
    dg::TangentialBranch branchBefore;
    bool settled = false;
    int switches = 0;
    // the states of the last two iterates, for the iterate trace only
    dg::TangentialBranch traceBranch, traceBranch2;
    bool closedBefore = false, closedBefore2 = false;
};

// Start-of-step data of a pair with a polygon: i the polygon, k a polygon, a disc or a wall as
// its kind says. Its contact points at any configuration are the narrow phase's
// (NarrowPhase.hpp), at most two; their springs are kept under their feature.
struct PolygonPairData
{
    int i = 0, k = 0;
    ContactKind kind = ContactKind::polygonPolygon;
    int dofI = -1, dofK = -1;  // first unknown of i / k, -1 when fixed (or a wall)
    double c = 0.0;            // damping coefficient of its points [N s/m]
    double sizeRef = 0.0;      // the size its overlap ratio is measured against [m]
    double V0 = 0.0;           // penalty energy of its contacts at n [J]
    double noise0 = 0.0;       // round-off of V0 [J]
    int count0 = 0;            // its contacts at n: their features and springs
    std::uint32_t feature0[2] = {0, 0};
    double gT0[2] = {0.0, 0.0};
    // each point's branch at the last Jacobian and how often it changed in this solve (the
    // stick Jacobian after a change, as for disc pairs: newton())
    int known = 0;
    std::uint32_t knownFeature[2] = {0, 0};
    dg::TangentialBranch knownBranch[2];
    int switches[2] = {0, 0};

    double springAt(std::uint32_t feature) const
    {
        for (int a = 0; a < count0; ++a) if (feature0[a] == feature) return gT0[a];
        return 0.0;
    }
};

// One evaluation of a polygon pair at a trial increment: its points at mid-step (friction,
// damping, the elastic force) and at n+1 (the energy, the contacts committed), and the pair's
// generalised forces with the discrete gradient's correction
struct PolygonPairEval
{
    Manifold mid, end;
    dg::PointGeometry geometry[2];
    dg::PointStep point[2];
    double V1 = 0.0;
    double Q[6] = {0, 0, 0, 0, 0, 0};
    bool ccdFailed = false;
};

// Position (x, y, theta) of a body at n and its trial increment over the step. The Newton
// unknowns are the increments, not the end positions: q_{n+1} - q_n is then free of the
// round-off of |q| (a resting pile moves by 1e-9 of its coordinates in a step).
struct Pose { double x0, y0, th0, dx, dy, dth; };

// The pair's algorithmic forces over the step (DiscreteGradient.hpp, contactStep), with the
// pair's block of the Jacobian when asked for.
void evaluatePair(const PairData& p, const Pose& I, const Pose& K, const ContactSettings& law,
                  bool friction, double chi, double dt, bool withJacobian, dg::ContactStep& e,
                  const dg::TangentialBranch* forced = nullptr)
{
    dg::ContactGeometry g;
    g.wall = p.wall;
    g.ri = p.ri;
    if (!p.wall) {
        g.x0 = {K.x0 + p.shiftK - I.x0, K.y0 - I.y0};
        g.rk = p.rk;
    } else {
        g.x0 = {I.x0, I.y0};
        g.a = p.a;
        g.b = p.b;
    }
    dg::ContactModel m;
    m.kn = law.kn; m.kt = law.kt; m.mu = law.mu; m.c = p.c; m.friction = friction;
    m.highFrequencyDissipation = chi;
    const double z[6] = {I.dx, I.dy, I.dth, K.dx, K.dy, K.dth};
    e = dg::contactStep(g, m, p.gT0, z, dt, forced, withJacobian);
}

// The blocks of a pair's -h2 dQ in J, as triplets: rows and columns of body dofs[0] (i) and
// dofs[1] (k), the first nb of each body's three unknowns; a body of dof < 0 (a wall, fixed)
// has none
void addPairBlocks(std::vector<Eigen::Triplet<double>>& trip, const int dofs[2], int nb,
                   double h2, const double (&dQ)[6][6])
{
    for (int rb = 0; rb < 2; ++rb) {
        if (dofs[rb] < 0) continue;
        for (int cb = 0; cb < 2; ++cb) {
            if (dofs[cb] < 0) continue;
            for (int r = 0; r < nb; ++r)
                for (int s = 0; s < nb; ++s)
                    trip.emplace_back(dofs[rb] + r, dofs[cb] + s, -h2*dQ[3*rb + r][3*cb + s]);
        }
    }
}

// The length that turns a body's rotation row into force units: a disc's radius, a
// polygon's bounding radius
double rotationRadius(const Disc& d) { return d.radius(); }
double rotationRadius(const PolygonBody& p) { return p.boundingRadius; }

std::string str(double v)
{
    std::ostringstream os;
    os.precision(6);
    os << v;
    return os.str();
}

} // namespace

struct EnergyConsistentIntegrator::Workspace
{
    Eigen::SparseMatrix<double> J;
    // direct solver for small systems, and the fallback of the iterative one
    Eigen::SparseLU<Eigen::SparseMatrix<double>, Eigen::COLAMDOrdering<int>> lu;
    // large systems: BiCGSTAB preconditioned by an incomplete LU (J = M - dt^2/2 K is
    // dominated by the mass matrix unless dt is many contact times; the LU's fill-in grows
    // quickly with N in a packing)
    Eigen::BiCGSTAB<Eigen::SparseMatrix<double>, Eigen::DiagonalPreconditioner<double>> bicg;
    // Buffers kept from step to step: allocated anew each step (large blocks are mmap'ed and
    // returned), they cost page faults, 15 % of a step of 10,000 discs (docs/performance.md)
    std::vector<Eigen::Triplet<double>> triplets;
    std::vector<PairData> pairs;
    std::vector<dg::ContactStep> evals;
    // the increments of the last two steps committed, for the predictor (valid while the
    // World is the one the last step left, with the same step and unknowns)
    Eigen::VectorXd lastU, lastU2;
    double lastTime = 0.0, lastDt = 0.0;
    long lastSteps = -1;
    // a cut step's pieces summed, to stand for the whole step in lastU
    Eigen::VectorXd pieceSum;
    bool summing = false;
    // the pairs (key, unknowns) and the size the LU's symbolic analysis was done for: a step
    // with the same pairs reuses it
    std::vector<std::uint64_t> pattern;
    // steps for which the iterative solver is left out after it failed
    int iterativeRest = 0;
    // whether the attempt under way can still be cut (newton() may then give up on a
    // stagnating iteration before the cap)
    bool canCut = false;
    // Newton iterations of every attempt, the failed ones included
    long iterationsTotal = 0;
    // the tangential branch of every pair at the end of the last two steps committed (with
    // lastU, lastU2), sorted by pair key: the branches Newton's start is expected to have
    std::vector<std::pair<std::uint64_t, dg::TangentialBranch>> lastBranches, lastBranches2;
    // the pairs with a polygon (key, unknowns) the symbolic analysis was done for: pattern
    // holds the disc pairs only, and is cleared when these change
    std::vector<std::uint64_t> polygonPattern;
    // the start of a restart from the pieces (restartFromPieces): their increments summed
    Eigen::VectorXd forcedStart;
};

namespace {
// Unknowns above which the iterative solver is tried first.
constexpr int iterativeFrom = 600;
// Newton stops at a third of the round-off floor (residual()) when that is above the
// tolerance: the floor bounds the noise of R from above, and a step accepted at the bound
// itself keeps an error of that size (a sphere sliding on a 20 degree slope from gap 0,
// SlideAccuracyTest: 5.2e-7 of the distance at the floor, 6.8e-8 at a third, 1.3e-8 at a
// tenth, where the 55-disc heap at 10 dtCrit needs 5.0 iterations per step and cuts a step).
constexpr double floorMargin = 1.0/3.0;
// Newton gives up on an attempt that can still be cut when the best relative residual of
// its last stagnationWindow iterates is not below stagnationFactor times the best before
// them: such an attempt almost never converges within the cap (325-disc heap, kn 1e10, at
// 100 dtCrit: 89 of the 92 attempts that failed at the cap of 25 stagnate so, 3 of the 192
// that converged; at 10 dtCrit 12 of 12 and 1 of 112), and cutting it at once spares the
// rest of the cap. A window of 6 cuts steps of the 55-disc heap at 10 dtCrit that converge.
constexpr int stagnationWindow = 8;
constexpr double stagnationFactor = 0.5;
}

EnergyConsistentIntegrator::~EnergyConsistentIntegrator() = default;
EnergyConsistentIntegrator::EnergyConsistentIntegrator(EnergyConsistentIntegrator&&) noexcept = default;
EnergyConsistentIntegrator&
EnergyConsistentIntegrator::operator=(EnergyConsistentIntegrator&&) noexcept = default;

EnergyConsistentIntegrator::EnergyConsistentIntegrator(ImplicitSettings settings, int maxStepCuts)
:
    settings_(settings), maxStepCuts_(maxStepCuts), ws_(std::make_unique<Workspace>())
{
    if (!(settings_.tolerance > 0.0) || settings_.maxIterations < 1)
        throw Error("energyConsistent: tolerance must be > 0 and maxIterations >= 1, got "
                    + str(settings_.tolerance) + " and " + std::to_string(settings_.maxIterations));
    const double chi = settings_.highFrequencyDissipation;
    if (!(chi >= 0.0 && chi < 1.0))
        throw Error("energyConsistent: highFrequencyDissipation must be in [0, 1), got "
                    + str(chi));
}

double EnergyConsistentIntegrator::stableStep(const World&) const
{
    return std::numeric_limits<double>::infinity();
}

StepReport EnergyConsistentIntegrator::step(World& world, double dt)
{
    if (!(dt > 0.0) || !std::isfinite(dt))
        throw Error("energyConsistent: deltaT must be > 0, got " + str(dt));
    // the contact points of a polygon pair carry their own normal law (pointStep), which has
    // no high-frequency term: refused rather than left undamped without a word
    if (settings_.highFrequencyDissipation > 0.0 && !world.polygons.empty())
        throw Error("energyConsistent: highFrequencyDissipation "
                    + str(settings_.highFrequencyDissipation)
                    + " is for disc contacts only; the scene has "
                    + std::to_string(world.polygons.size()) + " polygons (set it to 0)");
    // the whole step, else pieces (StepHalving.hpp); the copy of the world is made only
    // when the whole step failed (attempt leaves the world as it was)
    const double t0 = world.time;
    const long steps0 = world.diagnostics.steps;
    StepReport report;
    std::string failure, pieceFailure;
    std::unique_ptr<World> backup;
    double overlap = 0.0;
    auto piece = [&](double h, int depth)
    {
        std::string f;
        ws_->canCut = depth < maxStepCuts_;
        const StepReport r = attempt(world, h, f);
        if (!f.empty())
        {
            if (depth > 0) pieceFailure = f;
            else
            {
                failure = f;
                if (maxStepCuts_ > 0) backup = std::make_unique<World>(world);
            }
            return false;
        }
        if (depth == 0)
        {
            report = r;
            return true;
        }
        overlap = std::max(overlap, world.diagnostics.largestOverlapRatio);
        report.newtonIterations += r.newtonIterations;
        report.residual = std::max(report.residual, r.residual);
        return true;
    };
    auto giveUp = [&](int depth)
    {
        if (depth == 0) throw Error(failure);
        world = *backup;
        throw Error(failure + "; also with the step cut to deltaT/"
                    + std::to_string(1L << depth) + ": " + pieceFailure);
    };
    Workspace& ws = *ws_;
    const Eigen::VectorXd lastBefore = ws.lastU;
    const auto branchesBefore = ws.lastBranches;
    ws.summing = true;
    ws.pieceSum.resize(0);
    int deepest = 0;
    try { deepest = detail::halvingSteps(dt, maxStepCuts_, piece, giveUp); }
    catch (...) { ws.summing = false; throw; }
    ws.summing = false;
    if (deepest == 0) return report;
    const bool restarted = restart_ && backup;
    if (restarted && restartWhole(*backup, world, dt, report))
    {
        ws.lastU2 = lastBefore;
        ws.lastBranches2 = branchesBefore;
        return report;
    }

    world.time = t0 + dt;
    world.diagnostics.steps = steps0 + 1;
    world.diagnostics.largestOverlapRatio = overlap;
    report.converged = true;
    report.message = "step cut to deltaT/" + std::to_string(1L << deepest)
                   + (restarted ? " (Newton did not converge on the whole step, nor on it again"
                                  " from the pieces' increments)"
                                : " (Newton did not converge on the whole step)");
    // the whole step's increments start the next step's Newton (predictor)
    ws.lastU2 = lastBefore;
    ws.lastU = ws.pieceSum;
    ws.lastBranches2 = branchesBefore;
    ws.lastDt = dt;
    ws.lastTime = world.time;
    ws.lastSteps = world.diagnostics.steps;
    return report;
}

// One Newton solve over dt: the unknowns, the candidate pairs and the iterate of the attempt,
// with the stages of EnergyConsistentIntegrator.hpp as its member functions.
struct EnergyConsistentIntegrator::Step
{
    EnergyConsistentIntegrator& self;
    World& world;
    const double dt;
    const ContactSettings& law;
    const bool friction, damping;
    const double chi;   //!< ImplicitSettings::highFrequencyDissipation
    const int nd;
    const double h2;                      // dt^2/2
    std::vector<int> dof;                 // first unknown of each disc, -1 when fixed
    const int np;
    std::vector<int> polyDof;             // first unknown of each polygon, -1 when fixed
    int n = 0;                            // unknowns: 3 per free disc, then per free polygon
    Eigen::VectorXd q0, v0, mass, fConst, rowWeight;
    Eigen::VectorXd q1;                   // the increments q_{n+1} - q_n (see Pose)
    double baseMargin = 0.0, dmax = 0.0;
    double reach = 0.0;   // displacement of a disc [m] the candidates cover
    int pairSet = 0;      // bumped by every detection: the Jacobian's pattern follows the pairs
    std::vector<PairData>& pd;
    std::vector<dg::ContactStep>& evals;
    const Pose wallPose{0, 0, 0, 0, 0, 0};
    double floorRel = 0.0;
    Eigen::VectorXd noise;
    std::vector<Eigen::Triplet<double>>& trip;
    // the Newton iteration
    Eigen::VectorXd R, Rtrial, qTrial, delta;
    double scale = 0.0, res = 0.0;
    double stepLength = 0.0;    // the last line search's lambda
    bool backtracked = false;   // the last line search fell back to |R| backtracking
    int iterations = 0;
    int analysedSet = -1;
    // the pairs with a polygon, their evaluations at pevalsAt, the polygons' vertices of the
    // configuration the narrow phase is asked about
    std::vector<PolygonPairData> ppd;
    std::vector<PolygonPairEval> pevals;
    Eigen::VectorXd pevalsAt;
    std::vector<std::vector<Point2>> verts;

    Step(EnergyConsistentIntegrator& integrator, World& w, double h);
    double largestMove(const Eigen::VectorXd& q) const;
    void detect(double move);
    Pose pose(int j, int dofj, const Eigen::VectorXd& q) const;
    double residual(const Eigen::VectorXd& q, Eigen::VectorXd& R, double& scale);
    void jacobian(const Eigen::VectorXd& q, Eigen::SparseMatrix<double>& J);
    void predictor();
    void expectBranches(const std::vector<std::pair<std::uint64_t, dg::TangentialBranch>>& expected);
    bool newton();
    bool stagnating() const;
    bool newtonDirection();
    void lineSearch();
    bool potentialLineSearch();
    void traceIterate();
    std::string failure() const;
    StepReport commit();
    // the pairs with a polygon
    void detectPolygonPair(const CandidatePair& cp);
    Manifold polygonManifold(const PolygonPairData& p, const Eigen::VectorXd& q, double s,
                             P2& ci, P2& ck);
    void evaluatePolygonPair(const PolygonPairData& p, const Eigen::VectorXd& q,
                             PolygonPairEval& e);
    void polygonForces(const Eigen::VectorXd& q, Eigen::VectorXd& F, Eigen::VectorXd& Fabs);
    void polygonJacobian(const Eigen::VectorXd& q);
    template<class Body>
    void loadBodies(const std::vector<Body>& bodies, const std::vector<int>& dofs);
    template<class Body>
    double commitBodies(std::vector<Body>& bodies, const std::vector<int>& dofs);
    void commitPolygonContacts(ContactList& next, double& friction, double& damping);
};

// The unknowns; 2. the predictor (exact for constant forces); 3. the candidate pairs, their
// margin covering the predicted motion
EnergyConsistentIntegrator::Step::Step(EnergyConsistentIntegrator& integrator, World& w,
                                       double h)
:
    self(integrator), world(w), dt(h),
    law(w.settings.contact), friction(w.models.friction), damping(w.models.damping),
    chi(integrator.settings_.highFrequencyDissipation),
    nd(int(w.discs.size())), h2(0.5*h*h), dof(nd, -1), np(int(w.polygons.size())),
    polyDof(np, -1), pd(integrator.ws_->pairs), evals(integrator.ws_->evals),
    trip(integrator.ws_->triplets)
{
    for (int j = 0; j < nd; ++j) if (!world.discs[j].fixed) { dof[j] = n; n += 3; }
    for (int j = 0; j < np; ++j) if (!world.polygons[j].fixed) { polyDof[j] = n; n += 3; }
    for (Eigen::VectorXd* v : {&q0, &v0, &mass, &fConst, &rowWeight, &noise, &R, &Rtrial,
                               &qTrial, &delta})
        v->resize(n);
    loadBodies(world.discs.vec(), dof);
    loadBodies(world.polygons, polyDof);
    double polygonDiameter = 0.0;
    for (const PolygonBody& p : world.polygons)
        polygonDiameter = std::max(polygonDiameter, 2.0*p.boundingRadius);
    verts.resize(np);
    q1 = dt*v0 + h2*fConst.cwiseQuotient(mass);
    baseMargin = world.settings.broadPhaseMargin;
    // the broad phase's margin is relative to the discs' largest diameter when there are
    // discs (the polygons' margin, relative to the largest body, is then at least as wide)
    dmax = std::max(world.largestDiameter > 0.0 ? world.largestDiameter : polygonDiameter,
                    1e-300);
    pd.clear();
    const Workspace& ws = *self.ws_;
    const bool history = ws.lastSteps == world.diagnostics.steps && ws.lastTime == world.time
                      && ws.lastDt == dt;
    double move = largestMove(q1);
    for (const Eigen::VectorXd* u : {&ws.lastU, &ws.lastU2})
        if (history && u->size() == n) move = std::max(move, largestMove(*u));
    // the last increments scaled to this step's length, a start too (predictor())
    if (!history && ws.lastSteps == world.diagnostics.steps && ws.lastTime == world.time
        && ws.lastDt > 0.0 && ws.lastU.size() == n)
        move = std::max(move, largestMove(ws.lastU)*dt/ws.lastDt);
    if (ws.forcedStart.size() == n) move = std::max(move, largestMove(ws.forcedStart));
    detect(1.5*move + 1e-12*dmax);
}

double EnergyConsistentIntegrator::Step::largestMove(const Eigen::VectorXd& q) const
{
    double m = 0.0;
    for (int j = 0; j < nd; ++j)
        if (dof[j] >= 0) m = std::max(m, std::sqrt(q[dof[j]]*q[dof[j]] + q[dof[j] + 1]*q[dof[j] + 1]));
    // a polygon's bounding circle moves with its centre
    for (int j = 0; j < np; ++j)
        if (polyDof[j] >= 0)
            m = std::max(m, std::sqrt(q[polyDof[j]]*q[polyDof[j]] + q[polyDof[j] + 1]*q[polyDof[j] + 1]));
    return m;
}

void EnergyConsistentIntegrator::Step::detect(double move)
{
    // the broad phase inflates every box by h = margin dmax/2: two discs that each move by
    // at most h cannot meet unless their inflated boxes at q_n overlap
    const double h = std::max(0.5*baseMargin*dmax, move);
    world.settings.broadPhaseMargin = 2.0*h/dmax;
    try { self.broadPhase_.findPairs(world, self.pairs_); }
    catch (...) { world.settings.broadPhaseMargin = baseMargin; throw; }
    world.settings.broadPhaseMargin = baseMargin;
    reach = h;
    ++pairSet;
    pd.clear();
    pd.reserve(self.pairs_.size());
    ppd.clear();
    pevalsAt.resize(0);
    for (const CandidatePair& cp : self.pairs_) {
        if (polygonKind(cp.kind)) { detectPolygonPair(cp); continue; }
        PairData p;
        p.i = cp.i; p.k = cp.k; p.wall = cp.wall;
        const Disc& di = world.discs[cp.i];
        p.ri = di.radius();
        p.dofI = dof[cp.i];
        if (cp.wall) {
            const Wall& wl = world.walls[cp.k];
            p.a = {wl.x0, wl.y0};
            p.b = {wl.x1, wl.y1};
        } else {
            p.rk = world.discs[cp.k].radius();
            p.dofK = dof[cp.k];
            // the positions are wrapped only at the commit: the image is fixed over the step
            const double dx = world.discs[cp.k].x - di.x;
            p.shiftK = world.imageDx(dx) - dx;
        }
        if (p.dofI < 0 && p.dofK < 0) continue;
        if (const Contact* c = world.contacts.find(cp.i, cp.k, cp.wall)) p.gT0 = c->gT;
        if (damping)
            p.c = 2.0*law.normalDamping*std::sqrt(law.kn*contactEffectiveMass(
                      di, cp.wall ? nullptr : &world.discs[cp.k]));
        pd.push_back(p);
    }
    if (np == 0) return;
    // new pairs with a polygon change the Jacobian's pattern: a new symbolic analysis
    Workspace& ws = *self.ws_;
    std::vector<std::uint64_t> pattern;
    pattern.reserve(2*ppd.size());
    for (const PolygonPairData& p : ppd) {
        pattern.push_back(Contact::makeKey(p.i, p.k, p.kind));
        pattern.push_back((std::uint64_t(std::uint32_t(p.dofI)) << 32) | std::uint32_t(p.dofK));
    }
    if (pattern != ws.polygonPattern) {
        ws.pattern.clear();
        ws.polygonPattern = std::move(pattern);
    }
}

Pose EnergyConsistentIntegrator::Step::pose(int j, int dofj, const Eigen::VectorXd& q) const
{
    const Disc& d = world.discs[j];
    if (dofj < 0) return Pose{d.x, d.y, d.theta, 0.0, 0.0, 0.0};
    return Pose{d.x, d.y, d.theta, q[dofj], q[dofj + 1], q[dofj + 2]};
}

// R(u) = M (u - dt v0) - dt^2/2 F(q); scale = the size of its terms (for the relative
// residual). The round-off floor: the gaps carry an error ~ eps (r_i + r_k + |coordinates|),
// which the stiffnesses turn into a force noise; a relative residual below it is unreachable
// (stiff contacts in a resting pile). Newton stops at max(tolerance, floorMargin floor).
double EnergyConsistentIntegrator::Step::residual(const Eigen::VectorXd& q, Eigen::VectorXd& R,
                                                  double& scale)
{
    Eigen::VectorXd F = fConst, Fabs = fConst.cwiseAbs();
    noise.setZero();
    const double eps = std::numeric_limits<double>::epsilon();
    evals.resize(pd.size());
    for (std::size_t c = 0; c < pd.size(); ++c) {
        const PairData& p = pd[c];
        const Pose I = pose(p.i, p.dofI, q);
        const Pose K = p.wall ? wallPose : pose(p.k, p.dofK, q);
        evaluatePair(p, I, K, law, friction, chi, dt, false, evals[c]);
        const dg::ContactStep& e = evals[c];
        const double L = p.ri + p.rk + (p.wall ? std::abs(I.x0) + std::abs(I.y0)
                                      + std::abs(p.a.x) + std::abs(p.a.y) : 0.0);
        const double nz = 4.0*eps*L*(law.kn + (friction ? law.kt : 0.0));
        for (int s = 0; s < 2; ++s) {
            if (p.dofI >= 0) noise[p.dofI + s] += nz;
            if (p.dofK >= 0) noise[p.dofK + s] += nz;
        }
        for (int s = 0; s < 3; ++s) {
            if (p.dofI >= 0) { F[p.dofI + s] += e.Q[s]; Fabs[p.dofI + s] += std::abs(e.Q[s]); }
            if (p.dofK >= 0) { F[p.dofK + s] += e.Q[3 + s]; Fabs[p.dofK + s] += std::abs(e.Q[3 + s]); }
        }
    }
    if (!ppd.empty()) polygonForces(q, F, Fabs);
    const Eigen::VectorXd inertial = mass.cwiseProduct(q - dt*v0);
    R = inertial - h2*F;
    scale = std::max({rowWeight.cwiseProduct(inertial).lpNorm<Eigen::Infinity>(),
                      rowWeight.cwiseProduct(mass.cwiseProduct(dt*v0)).lpNorm<Eigen::Infinity>(),
                      h2*rowWeight.cwiseProduct(Fabs).lpNorm<Eigen::Infinity>()});
    const double r = n > 0 ? rowWeight.cwiseProduct(R).lpNorm<Eigen::Infinity>() : 0.0;
    const double nzMax = n > 0 ? h2*noise.lpNorm<Eigen::Infinity>() : 0.0;
    floorRel = scale > 0.0 ? nzMax/scale : 0.0;
    return scale > 0.0 ? r/scale : r;
}

// J = M - dt^2/2 dF/du, the pairs' blocks in closed form (DiscreteGradient.hpp, contactStep)
// on the branches of the residual's evaluation. Every pair writes its whole block, zeros
// included, so that the pattern depends on the pairs only (the symbolic analysis is reused).
void EnergyConsistentIntegrator::Step::jacobian(const Eigen::VectorXd& q,
                                                Eigen::SparseMatrix<double>& J)
{
    trip.clear();
    for (int a = 0; a < n; ++a) trip.emplace_back(a, a, mass[a]);
    const int nb = friction ? 3 : 2;   // without friction nothing depends on the rotations
    dg::ContactStep e;
    for (std::size_t c = 0; c < pd.size(); ++c) {
        const PairData& p = pd[c];
        dg::TangentialBranch b = evals[c].tangential.branch;
        if (!p.settled && p.switches < 2) b.slip = 0;
        evaluatePair(p, pose(p.i, p.dofI, q), p.wall ? wallPose : pose(p.k, p.dofK, q),
                     law, friction, chi, dt, true, e, &b);
        const int dofs[2] = {p.dofI, p.wall ? -1 : p.dofK};
        addPairBlocks(trip, dofs, nb, h2, e.dQ);
    }
    if (!ppd.empty()) polygonJacobian(q);
    J.resize(n, n);
    J.setFromTriplets(trip.begin(), trip.end());
}

// 2. (continued) The start of Newton: of the free-fall predictor, the motion at constant
// velocity (dt v_n) and the increments of the last two steps (a stiff bed stepped far beyond
// its contact time rattles with a period of about two steps), the one of smallest residual.
// On the first piece of a cut step (or the first step of another length) the last step's
// increments scaled to the new length, dt/dt_last u_n, stand for them (325-disc heap, kn
// 1e10, 100 dtCrit: 32.1 -> 25.4 iterations per step counting the attempts given up; the
// pieces otherwise start from free fall or dt v_n only). Only a start: the step is the root
// of R whichever it is.
void EnergyConsistentIntegrator::Step::predictor()
{
    const Workspace& ws = *self.ws_;
    if (ws.forcedStart.size() == n) {
        q1 = ws.forcedStart;
        res = residual(q1, R, scale);
        return;
    }
    res = residual(q1, R, scale);
    const bool same = ws.lastSteps == world.diagnostics.steps && ws.lastTime == world.time;
    const bool history = same && ws.lastDt == dt;
    const bool rescaled = same && ws.lastDt != dt && ws.lastDt > 0.0 && ws.lastU.size() == n;
    const Eigen::VectorXd constantVelocity = dt*v0;
    const Eigen::VectorXd scaledLast = rescaled ? Eigen::VectorXd((dt/ws.lastDt)*ws.lastU)
                                                : Eigen::VectorXd();
    const Eigen::VectorXd* candidates[4] = {&constantVelocity, &ws.lastU, &ws.lastU2, &scaledLast};
    // compared by the size of R itself: a relative residual can be small because the start
    // is far off (its terms, the scale, are large)
    double best = res*scale;
    int chosen = 0;
    for (int k = 0; k < 4; ++k) {
        if (candidates[k]->size() != n || (k > 0 && k < 3 && !history)) continue;
        double s = 0.0;
        const double r = residual(*candidates[k], Rtrial, s)*s;
        if (r < best) { q1 = *candidates[k]; best = r; chosen = k; }
    }
    res = residual(q1, R, scale);   // evals of the chosen start
    if (history || (rescaled && chosen == 3))
        expectBranches(chosen == 2 ? ws.lastBranches2 : ws.lastBranches);
}

// The branch predictor: a pair whose branch at the start is the one it ended with in the step
// the start was taken from (the step before last for its increments, else the last step)
// counts as settled, and gets its exact Jacobian in the first iteration; the other pairs, as
// changed, get the stick one. Measured on the 55-disc heap (kn 1e10), alone: 6.2 -> 5.0
// iterations per step at 10 dtCrit, 4.3 -> 3.0 at 100 (with the last step's branches for
// every start: 6.0 and one cut step at 10 dtCrit).
void EnergyConsistentIntegrator::Step::expectBranches(
    const std::vector<std::pair<std::uint64_t, dg::TangentialBranch>>& expected)
{
    std::size_t b = 0;
    for (std::size_t c = 0; c < pd.size(); ++c) {
        const std::uint64_t key = Contact::makeKey(pd[c].i, pd[c].k, pd[c].wall);
        while (b < expected.size() && expected[b].first < key) ++b;
        if (b == expected.size() || expected[b].first != key) continue;
        pd[c].branchBefore = expected[b].second;
        pd[c].settled = expected[b].second == evals[c].tangential.branch;
    }
}

// 4. Newton. The tangential law is piecewise smooth (stick/slip, and the clamp of an old
// spring to a smaller cap): a semi-smooth Newton, the law's branch chosen afresh at every
// iterate. Two safeguards keep it from cycling between branches on a stiff bed, where a
// slipping pair has no tangential stiffness and the rotations only their small inertia:
//  - the Jacobian of a pair whose branch changed at the last iterate is taken on stick (its
//    spring's stiffness), so the step after a switch stays short; pairs that kept their branch
//    get their exact derivative (quadratic convergence once the branches have settled). At
//    the start a pair counts as changed unless its branch is the one of the step the start
//    came from (expectBranches). From its second change in the solve on, a pair gets its
//    exact derivative even right after a change: a pair that keeps switching would otherwise
//    be solved for on a branch it is not on at every iterate (measured on the 55-disc heap,
//    kn 1e10, 10 dtCrit: 5.0 -> 4.5 iterations per step; from the first change on: 5.4 and
//    a cut step);
//  - the line search goes to the minimum of the step's incremental potential along the
//    direction (potentialLineSearch), not to a decrease of |R| (non-smooth at the kinks).
// True when converged.
bool EnergyConsistentIntegrator::Step::newton()
{
    const ImplicitSettings& settings = self.settings_;
    self.history_.clear();
    predictor();
    self.history_.push_back(res);
    if (self.tracing_) traceIterate();
    for (;;) {
        // at least one iteration: a start that already meets the tolerance (dt v_n on a
        // scene in equilibrium) would otherwise let the error grow to the tolerance, step
        // after step, never corrected
        if (iterations > 0 && res <= std::max(settings.tolerance, floorMargin*floorRel))
            return true;
        if (iterations >= settings.maxIterations || stagnating()) return false;
        ++iterations;
        ++self.ws_->iterationsTotal;
        if (!newtonDirection()) return false;
        lineSearch();
        const double move = largestMove(q1);
        if (move > reach) {
            // a disc left the region the candidates cover: widen and re-evaluate
            detect(1.5*move);
            res = residual(q1, R, scale);
        }
        for (std::size_t c = 0; c < pd.size(); ++c) {
            pd[c].settled = pd[c].branchBefore == evals[c].tangential.branch;
            if (!pd[c].settled) ++pd[c].switches;
            pd[c].branchBefore = evals[c].tangential.branch;
        }
        self.history_.push_back(res);
        if (self.tracing_) traceIterate();
    }
}

// The iterate's record (IterateTrace), against the states of the last two iterates, which
// then shift by one iterate.
void EnergyConsistentIntegrator::Step::traceIterate()
{
    IterateTrace t;
    t.step = world.diagnostics.steps + 1;
    t.dt = dt;
    t.iteration = iterations;
    t.residual = res;
    t.lambda = iterations > 0 ? stepLength : 0.0;
    t.backtracked = iterations > 0 && backtracked;
    t.pairs = int(pd.size());
    for (std::size_t c = 0; c < pd.size(); ++c) {
        PairData& p = pd[c];
        const bool closed = evals[c].normal.g1 < 0.0;
        const dg::TangentialBranch b = evals[c].tangential.branch;
        t.closed += closed;
        t.slipping += b.slip != 0;
        if (iterations > 0) {
            const bool oc = closed != p.closedBefore;
            t.openClose += oc;
            t.openCloseBack += oc && iterations > 1 && closed == p.closedBefore2;
            const dg::TangentialBranch& last = p.traceBranch;
            const bool ss = (b.slip != 0) != (last.slip != 0);
            t.stickSlip += ss;
            t.stickSlipBack += ss && iterations > 1 && (b.slip != 0) == (p.traceBranch2.slip != 0);
            const bool bc = !(b == last);
            t.branch += bc;
            t.branchBack += bc && iterations > 1 && b == p.traceBranch2;
        }
        p.closedBefore2 = p.closedBefore;
        p.closedBefore = closed;
        p.traceBranch2 = p.traceBranch;
        p.traceBranch = b;
    }
    self.trace_.push_back(t);
}

// True when the attempt can still be cut and the best relative residual of the last
// stagnationWindow iterates is not below stagnationFactor times the best before them.
bool EnergyConsistentIntegrator::Step::stagnating() const
{
    const std::vector<double>& h = self.history_;
    if (!self.ws_->canCut || int(h.size()) <= stagnationWindow) return false;
    const auto recentStart = h.end() - stagnationWindow;
    const double before = *std::min_element(h.begin(), recentStart);
    const double recent = *std::min_element(recentStart, h.end());
    return recent > stagnationFactor*before;
}

// J delta = -R: SparseLU (J is not symmetric with friction; the symbolic analysis is reused
// while the pairs do not change, across iterations and steps), or from iterativeFrom unknowns
// BiCGSTAB + Jacobi first. False when the solver fails.
bool EnergyConsistentIntegrator::Step::newtonDirection()
{
    Eigen::SparseMatrix<double>& J = self.ws_->J;
    auto& lu = self.ws_->lu;
    jacobian(q1, J);
    Workspace& ws = *self.ws_;
    if (n >= iterativeFrom && ws.iterativeRest == 0) {
        auto& it = ws.bicg;
        it.setTolerance(1e-12);
        it.setMaxIterations(200);
        it.compute(J);
        if (it.info() == Eigen::Success) {
            delta = it.solve(-R);
            if (it.info() == Eigen::Success && delta.allFinite()) return true;
        }
        // Jacobi-preconditioned BiCGSTAB converges while J is dominated by the mass matrix
        // (dt up to a few dtCrit); on a stiff bed at 10-100 dtCrit it does not within 200
        // iterations and the LU follows anyway (325-disc heap at 100 dtCrit: 28 s with it,
        // 16 s without): left out for the next steps
        ws.iterativeRest = 20;
    }
    if (analysedSet != pairSet) {
        // the symbolic analysis is redone only for new pairs, also from step to step
        std::vector<std::uint64_t> pattern;
        pattern.reserve(2*pd.size() + 2);
        pattern.push_back(std::uint64_t(n));
        pattern.push_back(friction ? 1u : 0u);
        for (const PairData& p : pd) {
            pattern.push_back(Contact::makeKey(p.i, p.k, p.wall));
            pattern.push_back((std::uint64_t(std::uint32_t(p.dofI)) << 32) | std::uint32_t(p.dofK));
        }
        if (pattern != ws.pattern) {
            lu.analyzePattern(J);
            ws.pattern = std::move(pattern);
        }
        analysedSet = pairSet;
    }
    lu.factorize(J);
    if (lu.info() != Eigen::Success) return false;
    delta = lu.solve(-R);
    return lu.info() == Eigen::Success && delta.allFinite();
}

// The minimum of the potential along delta (potentialLineSearch); where delta does not descend
// it, backtracking on the weighted 2-norm of R: full steps unless they make things worse (a
// contact opening or closing can send the first iterate far at large dt).
void EnergyConsistentIntegrator::Step::lineSearch()
{
    backtracked = false;
    if (potentialLineSearch()) return;
    backtracked = true;
    const double merit = rowWeight.cwiseProduct(R).squaredNorm();
    double lambda = 1.0, resTrial = 0.0, scaleTrial = 0.0;
    for (int ls = 0; ls < 10; ++ls, lambda *= 0.5) {
        qTrial = q1 + lambda*delta;
        stepLength = lambda;
        resTrial = residual(qTrial, Rtrial, scaleTrial);
        const double m = rowWeight.cwiseProduct(Rtrial).squaredNorm();
        if (std::isfinite(m) && m < (1.0 - 1e-4*lambda)*merit) break;
    }
    q1 = qTrial;
    R = Rtrial;
    res = resTrial;
    scale = scaleTrial;
}

// The minimum of the step's incremental potential along the Newton direction. R is the
// gradient of Phi(u) = (u - dt v_n)^T M (u - dt v_n)/2 - dt^2/2 (W.u - contact potentials)
// (exactly for the stick springs and the penalty at fixed frames, nearly for the rest), and
// Phi is convex on each branch: f(lambda) = delta . R(u + lambda delta) grows with lambda.
// A step to where f changes sign is a step to the lowest Phi on the line; regula falsi
// (Illinois) on f finds it. False when delta is no descent direction (f(0) >= 0).
bool EnergyConsistentIntegrator::Step::potentialLineSearch()
{
    const double f0 = delta.dot(R);
    if (!(f0 < 0.0)) return false;
    double lo = 0.0, flo = f0, hi = 1.0;
    double resTrial = 0.0, scaleTrial = 0.0;
    qTrial = q1 + delta;
    resTrial = residual(qTrial, Rtrial, scaleTrial);
    double fhi = delta.dot(Rtrial);
    double lambda = 1.0;
    int side = 0;
    for (int ls = 0; ls < 8 && std::isfinite(fhi) && fhi > 0.25*std::abs(f0); ++ls) {
        // f crosses zero in (lo, hi)
        lambda = lo + (hi - lo)*flo/(flo - fhi);
        qTrial = q1 + lambda*delta;
        resTrial = residual(qTrial, Rtrial, scaleTrial);
        const double f = delta.dot(Rtrial);
        if (std::abs(f) <= 0.25*std::abs(f0)) break;
        if (f < 0.0) { lo = lambda; flo = f; if (side == -1) fhi *= 0.5; side = -1; }
        else { hi = lambda; fhi = f; if (side == 1) flo *= 0.5; side = 1; }
    }
    if (!std::isfinite(fhi) || !Rtrial.allFinite()) return false;
    stepLength = lambda;
    q1 = qTrial;
    R = Rtrial;
    res = resTrial;
    scale = scaleTrial;
    return true;
}

// 5. failure (the World is as it was): why
std::string EnergyConsistentIntegrator::Step::failure() const
{
    const ImplicitSettings& settings = self.settings_;
    std::ostringstream os;
    os.precision(6);
    os << "energyConsistent: Newton did not converge in step " << world.diagnostics.steps + 1
       << " (time " << world.time << " -> " << world.time + dt << ", deltaT " << dt
       << "): relative residual " << res << " after " << iterations
       << " iterations (tolerance " << settings.tolerance << ", cap "
       << settings.maxIterations << ")";
    if (iterations < settings.maxIterations)
        os << ", given up as stagnating (the best residual of the last " << stagnationWindow
           << " iterations not below " << stagnationFactor << " of the best before)";
    return os.str();
}

long EnergyConsistentIntegrator::newtonIterationsTotal() const
{
    return ws_->iterationsTotal;
}

// The whole step from its pieces' summed increments. On the stiff frictional heaps the whole
// step's Newton from free fall stalls at a local minimum of |R| at a stick/slip kink (the
// return-mapped slip law's R is no gradient), while the step has a root next to the pieces'
// answer (docs/accuracy.md, "The start of the 325-disc heap"). The stagnation rule applies:
// the pieces are there to fall back on.
bool EnergyConsistentIntegrator::restartWhole(const World& start, World& world, double dt,
                                              StepReport& report)
{
    // the whole step's attempt again, Newton started from the pieces' summed increments
    Workspace& ws = *ws_;
    World whole = start;
    ws.forcedStart = ws.pieceSum;
    ws.canCut = true;
    std::string failure;
    StepReport r;
    try {
        r = attempt(whole, dt, failure);
    } catch (const Error& e) {
        // the pieces' answer stands: the world is left at their end, a valid step
        failure = e.what();
    } catch (...) {
        ws.forcedStart.resize(0);
        throw;
    }
    ws.forcedStart.resize(0);
    if (!failure.empty()) {
        ++restartsFailed_;
        return false;
    }
    ++restartsConverged_;
    report.newtonIterations += r.newtonIterations;
    report.residual = r.residual;
    report.converged = true;
    report.message.clear();
    world = std::move(whole);
    return true;
}

StepReport EnergyConsistentIntegrator::attempt(World& world, double dt, std::string& failure)
{
    failure.clear();
    if (!world.contactsCurrent) evaluateContacts(world);   // 1.
    Step step(*this, world, dt);                            // 2., 3.
    if (!step.newton())                                     // 4.
    {
        failure = step.failure();                           // 5.
        return StepReport{};
    }
    return step.commit();                                   // 6.
}

// 6. commit: positions, velocities, the new contact list, energy accumulators, time,
//    diagnostics
StepReport EnergyConsistentIntegrator::Step::commit()
{
    Workspace& ws = *self.ws_;
    std::swap(ws.lastU2, ws.lastU);
    ws.lastU = q1;
    ws.lastDt = dt;
    if (ws.iterativeRest > 0) --ws.iterativeRest;
    if (ws.summing) {
        if (ws.pieceSum.size() == n) ws.pieceSum += q1;
        else ws.pieceSum = q1;
    }
    double frictionDissipation = 0.0, dampingDissipation = 0.0, highFrequencyDissipation = 0.0;
    double externalWork = commitBodies(world.discs.edit(), dof);
    if (np > 0) externalWork += commitBodies(world.polygons, polyDof);
    world.wrapIntoPeriod();
    ContactList next;
    next.contacts.reserve(pd.size());
    std::swap(ws.lastBranches, ws.lastBranches2);
    ws.lastBranches.clear();
    for (std::size_t c = 0; c < pd.size(); ++c)
        ws.lastBranches.emplace_back(Contact::makeKey(pd[c].i, pd[c].k, pd[c].wall),
                                     evals[c].tangential.branch);
    double largestOverlap = 0.0;
    for (std::size_t c = 0; c < pd.size(); ++c) {
        const PairData& p = pd[c];
        const dg::ContactStep& e = evals[c];
        frictionDissipation += e.tangential.dissipated;
        dampingDissipation += e.damping.dissipated;
        highFrequencyDissipation += e.highFrequency.dissipated;
        if (!(e.normal.g1 < 0.0)) {
            // separated at n+1: the contact is dropped and its spring released by slip
            frictionDissipation += e.tangential.energy1;
            continue;
        }
        Contact ct;
        ct.i = p.i; ct.k = p.k; ct.wall = p.wall;
        ct.kind = p.wall ? ContactKind::discWall : ContactKind::discDisc;
        ct.gT = friction ? e.tangential.gT1 : 0.0;
        ct.gN = e.normal.g1;
        // geometry of the end of the step, as NarrowPhase.hpp defines it (normal from i to k,
        // lever arms to the middle of the overlap / to the wall); the forces are the step's
        // algorithmic ones (they moved the discs from n to n+1)
        const double nsign = p.wall ? -1.0 : 1.0;
        ct.nx = nsign*e.normal.n1.x; ct.ny = nsign*e.normal.n1.y;
        ct.li = p.wall ? p.ri + e.normal.g1 : p.ri + 0.5*e.normal.g1;
        ct.lk = p.wall ? 0.0 : p.rk + 0.5*e.normal.g1;
        ct.fN = e.normal.fN - e.damping.fD - e.highFrequency.fD;
        ct.fT = e.tangential.fT;
        ct.slipping = e.tangential.slipping;
        next.contacts.push_back(ct);
        const double dmin = p.wall ? 2.0*p.ri : 2.0*std::min(p.ri, p.rk);
        largestOverlap = std::max(largestOverlap, -e.normal.g1/dmin);
    }
    if (np > 0) commitPolygonContacts(next, frictionDissipation, dampingDissipation);
    // disc contacts of the old list the candidates missed (cannot happen: they overlap at n)
    // (both lists are sorted by key: one merge walk)
    {
        std::size_t c = 0;
        const std::size_t discContacts = world.contacts.polygonBegin();
        for (std::size_t o = 0; o < discContacts; ++o) {
            const Contact& old = world.contacts.contacts[o];
            const std::uint64_t key = old.key();
            while (c < pd.size() && Contact::makeKey(pd[c].i, pd[c].k, pd[c].wall) < key) ++c;
            const bool found = c < pd.size()
                            && Contact::makeKey(pd[c].i, pd[c].k, pd[c].wall) == key;
            if (!found) frictionDissipation += 0.5*law.kt*old.gT*old.gT;
        }
    }
    world.contacts = std::move(next);
    world.contactsCurrent = true;
    world.time += dt;
    world.energy.dissipatedFriction += frictionDissipation;
    // the high-frequency term is booked with the damping (EnergyBudget.hpp), and apart
    world.energy.dissipatedDamping += dampingDissipation + highFrequencyDissipation;
    world.energy.dissipatedHighFrequency += highFrequencyDissipation;
    world.energy.externalWork += externalWork;
    world.updateEnergy();
    world.diagnostics.largestOverlapRatio = largestOverlap;
    ++world.diagnostics.steps;
    ws.lastTime = world.time;
    ws.lastSteps = world.diagnostics.steps;

    StepReport report;
    report.newtonIterations = iterations;
    report.residual = res;
    report.converged = true;
    return report;
}

// ---------------------------------------------------------------------------------------------
// The pairs with a polygon. A pair's contact points (the narrow phase's manifold, NarrowPhase.hpp)
// are found afresh at the mid-step and the end configurations of every Newton iterate; each
// point is a point with a normal, a gap, the gap's gradient w and lever arm vectors to the two
// centres (dg::pointStep). The normal force is a discrete gradient of the pair's penalty energy
// V_p = sum of kn/2 g^2 over its points (Gonzalez 1996): the mid-step points' elastic forces
// kn <-g_mid> along w (the gradient of V_p there) plus a correction C_p that makes it exact,
//     C_p . u = -(V_p(n+1) - V_p(n) + sum of fE dgN),
// a central force pair along the mid-step line of centres when both bodies move and their
// centres approach (|d . du| >= 0.1 |du|: linear and angular momentum are kept), else along
// the mass-weighted increment of the moving bodies. V_p(n) is that of the World's contacts,
// the energy the budget holds. A mismatch within 4 times the round-off of its terms is left
// uncorrected: the correction would be a force ~ noise/|u|, unbounded as the bodies come to
// rest. Friction and damping act at the mid-step points, under their key (i, kind, k, feature),
// with the spring of the contact at n of the same key.

// the candidate's data at n: unknowns, damping, the energy and springs of its contacts at n
void EnergyConsistentIntegrator::Step::detectPolygonPair(const CandidatePair& cp)
{
    PolygonPairData p;
    p.i = cp.i; p.k = cp.k; p.kind = cp.kind;
    const PolygonBody& P = world.polygons[cp.i];
    p.dofI = polyDof[cp.i];
    double mk = 0.0;   // 0: immovable
    const double Ra = P.boundingRadius;
    p.sizeRef = 2.0*Ra;
    if (cp.kind == ContactKind::polygonPolygon) {
        const PolygonBody& Q = world.polygons[cp.k];
        p.dofK = polyDof[cp.k];
        mk = Q.fixed ? 0.0 : Q.mass;
        p.sizeRef = 2.0*std::min(Ra, Q.boundingRadius);
    } else if (cp.kind == ContactKind::polygonDisc) {
        const Disc& D = world.discs[cp.k];
        p.dofK = dof[cp.k];
        mk = D.fixed ? 0.0 : D.mass;
        p.sizeRef = std::min(2.0*Ra, D.d);
    }
    if (p.dofI < 0 && p.dofK < 0) return;
    if (damping) {
        // m_eff as the explicit pass (ContactPass.cpp): both free, or the free one
        const double mi = P.fixed ? 0.0 : P.mass;
        p.c = dampingCoefficient(law, world.models,
                                 (mi > 0.0 && mk > 0.0) ? mi*mk/(mi + mk) : std::max(mi, mk));
    }
    const std::vector<Contact>& cs = world.contacts.contacts;
    const std::uint64_t key = Contact::makeKey(cp.i, cp.k, cp.kind);
    auto it = std::lower_bound(cs.begin() + std::ptrdiff_t(world.contacts.polygonBegin()), cs.end(),
                               key, [](const Contact& c, std::uint64_t k) { return c.key() < k; });
    const double eps = std::numeric_limits<double>::epsilon();
    for (; it != cs.end() && it->key() == key && p.count0 < 2; ++it) {
        p.feature0[p.count0] = it->feature;
        p.gT0[p.count0++] = it->gT;
        p.V0 += 0.5*law.kn*it->gN*it->gN;
        p.noise0 += law.kn*std::abs(it->gN)*eps*(std::abs(it->px) + std::abs(it->py) + 2.0*Ra);
    }
    ppd.push_back(p);
}

// The pair's manifold with its bodies at n + s u (the World's bodies are moved there for the
// narrow phase and put back exactly); ci, ck the centres there
Manifold EnergyConsistentIntegrator::Step::polygonManifold(const PolygonPairData& p,
                                                           const Eigen::VectorXd& q, double s,
                                                           P2& ci, P2& ck)
{
    struct Moved { double* x; double* y; double* th; double x0, y0, th0; };
    Moved moved[2];
    int count = 0;
    auto move = [&](double& x, double& y, double& th, int dofb) {
        moved[count++] = Moved{&x, &y, &th, x, y, th};
        if (dofb < 0) return;
        x += s*q[dofb]; y += s*q[dofb + 1]; th += s*q[dofb + 2];
    };
    PolygonBody& P = world.polygons[p.i];
    move(P.x, P.y, P.theta, p.dofI);
    P.worldVertices(verts[p.i]);
    ci = {P.x, P.y};
    ck = {0.0, 0.0};
    if (p.kind == ContactKind::polygonPolygon) {
        PolygonBody& Q = world.polygons[p.k];
        move(Q.x, Q.y, Q.theta, p.dofK);
        Q.worldVertices(verts[p.k]);
        ck = {Q.x, Q.y};
    } else if (p.kind == ContactKind::polygonDisc) {
        Disc& D = world.discs[p.k];
        move(D.x, D.y, D.theta, p.dofK);
        ck = {D.x, D.y};
    }
    Manifold m = narrowPhase(p.kind)(NarrowPhaseInput{world, verts}, p.i, p.k);
    for (int b = 0; b < count; ++b) {
        *moved[b].x = moved[b].x0; *moved[b].y = moved[b].y0; *moved[b].th = moved[b].th0;
    }
    if (m.count == 2 && m.points[1].feature < m.points[0].feature)
        std::swap(m.points[0], m.points[1]);
    return m;
}

// The pair at increments q: its points at mid-step and at n+1, their forces, the correction
void EnergyConsistentIntegrator::Step::evaluatePolygonPair(const PolygonPairData& p,
                                                           const Eigen::VectorXd& q,
                                                           PolygonPairEval& e)
{
    const double eps = std::numeric_limits<double>::epsilon();
    const double kn = law.kn;
    const double Ra = world.polygons[p.i].boundingRadius;
    P2 ci, ck;
    e.end = polygonManifold(p, q, 1.0, ci, ck);
    e.mid = polygonManifold(p, q, 0.5, ci, ck);
    e.ccdFailed = e.end.ccdFailed;
    double z[6] = {0, 0, 0, 0, 0, 0};
    for (int s = 0; s < 3; ++s) {
        if (p.dofI >= 0) z[s] = q[p.dofI + s];
        if (p.dofK >= 0) z[3 + s] = q[p.dofK + s];
    }
    double noise = p.noise0;
    e.V1 = 0.0;
    for (int a = 0; a < e.end.count; ++a) {
        const ManifoldPoint& mp = e.end.points[a];
        e.V1 += 0.5*kn*mp.gN*mp.gN;
        noise += kn*std::abs(mp.gN)*eps*(std::abs(mp.p.x) + std::abs(mp.p.y) + 2.0*Ra);
    }
    dg::ContactModel m;
    m.kn = kn; m.kt = law.kt; m.mu = law.mu; m.c = p.c; m.friction = friction;
    std::fill(e.Q, e.Q + 6, 0.0);
    double work = 0.0;   // of the mid-step elastic forces, sum of fE dgN [J]
    for (int a = 0; a < e.mid.count; ++a) {
        const ManifoldPoint& mp = e.mid.points[a];
        dg::PointGeometry& g = e.geometry[a];
        g.n = {e.mid.n.x, e.mid.n.y};
        g.w = mp.w.x == 0.0 && mp.w.y == 0.0 ? g.n : P2{mp.w.x, mp.w.y};
        g.ri = {mp.p.x - ci.x, mp.p.y - ci.y};
        g.rk = {mp.p.x - ck.x, mp.p.y - ck.y};
        g.wall = p.kind == ContactKind::polygonWall;
        e.point[a] = dg::pointStep(g, m, -kn*mp.gN, -0.5*kn, p.springAt(mp.feature), z, dt,
                                   nullptr, false);
        for (int c = 0; c < 6; ++c) e.Q[c] += e.point[a].Q[c];
        work += e.point[a].fE*e.point[a].dgN;
        noise += kn*std::abs(mp.gN)*eps*(std::abs(mp.p.x) + std::abs(mp.p.y) + 2.0*Ra);
    }
    const double mismatch = e.V1 - p.V0 + work;
    noise += 4.0*eps*std::abs(work);
    if (!(std::abs(mismatch) > 4.0*noise)) return;
    if (p.dofI >= 0 && p.dofK >= 0) {
        const double dx = ck.x - ci.x, dy = ck.y - ci.y, len = std::hypot(dx, dy);
        const double rx = z[3] - z[0], ry = z[4] - z[1];
        const double D = len > 0.0 ? (dx*rx + dy*ry)/len : 0.0;
        if (D != 0.0 && std::abs(D) > 0.1*std::hypot(rx, ry)) {
            const double sc = -mismatch/D;
            e.Q[3] += sc*dx/len; e.Q[4] += sc*dy/len;
            e.Q[0] -= sc*dx/len; e.Q[1] -= sc*dy/len;
            return;
        }
    }
    double uMu = 0.0;
    for (int s = 0; s < 3; ++s) {
        if (p.dofI >= 0) uMu += mass[p.dofI + s]*z[s]*z[s];
        if (p.dofK >= 0) uMu += mass[p.dofK + s]*z[3 + s]*z[3 + s];
    }
    if (!(uMu > 0.0)) return;
    for (int s = 0; s < 3; ++s) {
        if (p.dofI >= 0) e.Q[s] -= mismatch/uMu*mass[p.dofI + s]*z[s];
        if (p.dofK >= 0) e.Q[3 + s] -= mismatch/uMu*mass[p.dofK + s]*z[3 + s];
    }
}

// Every polygon pair's forces into F (and their sizes into Fabs), with the round-off floor of
// the residual (as the disc pairs': the gaps are differences of coordinates)
void EnergyConsistentIntegrator::Step::polygonForces(const Eigen::VectorXd& q, Eigen::VectorXd& F,
                                                     Eigen::VectorXd& Fabs)
{
    const double eps = std::numeric_limits<double>::epsilon();
    pevals.resize(ppd.size());
    for (std::size_t c = 0; c < ppd.size(); ++c) {
        const PolygonPairData& p = ppd[c];
        PolygonPairEval& e = pevals[c];
        evaluatePolygonPair(p, q, e);
        const PolygonBody& P = world.polygons[p.i];
        const double L = std::abs(P.x) + std::abs(P.y) + 2.0*P.boundingRadius;
        const double nz = 4.0*eps*L*(law.kn + (friction ? law.kt : 0.0))*std::max(e.mid.count, 1);
        for (int s = 0; s < 3; ++s) {
            if (p.dofI >= 0) {
                F[p.dofI + s] += e.Q[s]; Fabs[p.dofI + s] += std::abs(e.Q[s]);
                if (s < 2) noise[p.dofI + s] += nz;
            }
            if (p.dofK >= 0) {
                F[p.dofK + s] += e.Q[3 + s]; Fabs[p.dofK + s] += std::abs(e.Q[3 + s]);
                if (s < 2) noise[p.dofK + s] += nz;
            }
        }
    }
    pevalsAt = q;
}

// The polygon pairs' blocks of J, each point's dg::pointStep derivative on its branch: the
// stick one for a point whose branch changed since the last Jacobian (its first two changes in
// the solve), as for disc pairs (newton()). The correction's derivative is left out. Every
// pair writes its whole block, zeros included: the pattern depends on the pairs only.
void EnergyConsistentIntegrator::Step::polygonJacobian(const Eigen::VectorXd& q)
{
    if (pevalsAt.size() != q.size() || pevalsAt != q) {
        Eigen::VectorXd F = fConst, Fabs = fConst;
        polygonForces(q, F, Fabs);
    }
    dg::ContactModel m;
    m.kn = law.kn; m.kt = law.kt; m.mu = law.mu; m.friction = friction;
    double dQ[6][6];
    for (std::size_t c = 0; c < ppd.size(); ++c) {
        PolygonPairData& p = ppd[c];
        const PolygonPairEval& e = pevals[c];
        m.c = p.c;
        double z[6] = {0, 0, 0, 0, 0, 0};
        for (int s = 0; s < 3; ++s) {
            if (p.dofI >= 0) z[s] = q[p.dofI + s];
            if (p.dofK >= 0) z[3 + s] = q[p.dofK + s];
        }
        for (auto& row : dQ) std::fill(row, row + 6, 0.0);
        int known = 0;
        std::uint32_t knownFeature[2] = {0, 0};
        dg::TangentialBranch knownBranch[2];
        int switches[2] = {0, 0};
        for (int a = 0; a < e.mid.count; ++a) {
            const std::uint32_t f = e.mid.points[a].feature;
            const dg::TangentialBranch now = e.point[a].tangential.branch;
            int before = -1;
            for (int b = 0; b < p.known; ++b) if (p.knownFeature[b] == f) before = b;
            const bool settled = before >= 0 && p.knownBranch[before] == now;
            const int sw = (before >= 0 ? p.switches[before] : 0) + (settled ? 0 : 1);
            dg::TangentialBranch b = now;
            if (!settled && sw <= 2) b.slip = 0;
            const dg::PointStep ps = dg::pointStep(e.geometry[a], m, e.point[a].fE, -0.5*law.kn,
                                                   p.springAt(f), z, dt, &b, true);
            for (int r = 0; r < 6; ++r)
                for (int s = 0; s < 6; ++s) dQ[r][s] += ps.dQ[r][s];
            knownFeature[known] = f;
            knownBranch[known] = now;
            switches[known++] = sw;
        }
        p.known = known;
        for (int a = 0; a < known; ++a) {
            p.knownFeature[a] = knownFeature[a];
            p.knownBranch[a] = knownBranch[a];
            p.switches[a] = switches[a];
        }
        const int dofs[2] = {p.dofI, p.dofK};
        addPairBlocks(trip, dofs, 3, h2, dQ);
    }
}

// q0, v0, the mass, the constant loads and the row weights of the bodies (discs or polygons)
// with unknowns, dofs[j] the first of body j's three (-1: fixed); the rotation rows in force
// units (divided by the body's radius, a polygon's bounding radius) for the norms
template<class Body>
void EnergyConsistentIntegrator::Step::loadBodies(const std::vector<Body>& bodies,
                                                  const std::vector<int>& dofs)
{
    for (int j = 0; j < int(bodies.size()); ++j) {
        if (dofs[j] < 0) continue;
        const Body& b = bodies[j];
        const int a = dofs[j];
        q0.segment<3>(a) << b.x, b.y, b.theta;
        v0.segment<3>(a) << b.vx, b.vy, b.omega;
        mass.segment<3>(a) << b.mass, b.mass, b.inertia;
        fConst.segment<3>(a) << world.weightX(b) + b.extFx, world.weightY(b) + b.extFy,
                                b.extTorque;
        rowWeight.segment<3>(a) << 1.0, 1.0, 1.0/rotationRadius(b);
    }
}

// positions and velocities of the bodies (discs or polygons) with unknowns, dofs[j] the first
// of body j's three (-1: fixed); the external work of their loads over the step
template<class Body>
double EnergyConsistentIntegrator::Step::commitBodies(std::vector<Body>& bodies,
                                                      const std::vector<int>& dofs)
{
    double externalWork = 0.0;
    for (int j = 0; j < int(bodies.size()); ++j) {
        if (dofs[j] < 0) continue;
        Body& b = bodies[j];
        const int a = dofs[j];
        externalWork += b.extFx*q1[a] + b.extFy*q1[a + 1] + b.extTorque*q1[a + 2];
        const Eigen::Vector3d v1 = 2.0*q1.segment<3>(a)/dt - v0.segment<3>(a);
        b.x = q0[a] + q1[a]; b.y = q0[a + 1] + q1[a + 1]; b.theta = q0[a + 2] + q1[a + 2];
        b.vx = v1[0]; b.vy = v1[1]; b.omega = v1[2];
    }
    return externalWork;
}

// The contacts with a polygon at n+1: the points of the end configuration, each with the forces
// and the new spring of the mid-step point of its key (none: the elastic force alone, no
// spring). Dissipation: the friction and damping of every mid-step point; a spring of n that no
// mid-step point carries on, and a mid-step spring that no end point carries on, are released
// by slip (as the explicit pass does when a contact ends). Appended to next in key order.
void EnergyConsistentIntegrator::Step::commitPolygonContacts(ContactList& next, double& friction_,
                                                             double& damping_)
{
    const std::size_t first = next.contacts.size();
    double largest = 0.0;
    long fallbacks = 0;
    for (std::size_t c = 0; c < ppd.size(); ++c) {
        const PolygonPairData& p = ppd[c];
        const PolygonPairEval& e = pevals[c];
        if (e.ccdFailed) ++fallbacks;
        for (int a = 0; a < e.mid.count; ++a) {
            friction_ += e.point[a].tangential.dissipated;
            damping_ += e.point[a].dampingDissipated;
        }
        for (int b = 0; b < p.count0; ++b) {
            bool carried = false;
            for (int a = 0; a < e.mid.count; ++a) carried = carried || e.mid.points[a].feature == p.feature0[b];
            if (!carried) friction_ += 0.5*law.kt*p.gT0[b]*p.gT0[b];
        }
        bool kept[2] = {false, false};
        for (int a = 0; a < e.end.count; ++a) {
            const ManifoldPoint& mp = e.end.points[a];
            Contact ct;
            ct.i = p.i; ct.k = p.k; ct.kind = p.kind; ct.wall = p.kind == ContactKind::polygonWall;
            ct.feature = mp.feature;
            ct.gN = mp.gN; ct.nx = e.end.n.x; ct.ny = e.end.n.y; ct.px = mp.p.x; ct.py = mp.p.y;
            ct.fN = -law.kn*mp.gN;
            for (int b = 0; b < e.mid.count; ++b) {
                if (e.mid.points[b].feature != mp.feature) continue;
                const dg::PointStep& ps = e.point[b];
                ct.fN = ps.fE - ps.fD;
                ct.fT = ps.tangential.fT;
                ct.gT = friction ? ps.tangential.gT1 : 0.0;
                ct.slipping = ps.tangential.slipping;
                kept[b] = true;
            }
            next.contacts.push_back(ct);
            largest = std::max(largest, -mp.gN/p.sizeRef);
        }
        for (int b = 0; b < e.mid.count; ++b)
            if (!kept[b]) friction_ += e.point[b].tangential.energy1;
    }
    std::sort(next.contacts.begin() + std::ptrdiff_t(first), next.contacts.end());
    world.diagnostics.largestPolygonOverlapRatio = largest;
    world.diagnostics.ccdFallbacks += fallbacks;
}

} // namespace dda
