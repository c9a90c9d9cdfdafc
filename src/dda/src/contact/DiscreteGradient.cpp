// Discrete-gradient contact forces (physics.md, "The discrete-gradient contact force").
#include "dda/DiscreteGradient.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dda {
namespace dg {

namespace {

inline P2 operator+(P2 a, P2 b) { return {a.x + b.x, a.y + b.y}; }
inline P2 operator-(P2 a, P2 b) { return {a.x - b.x, a.y - b.y}; }
inline P2 operator*(double s, P2 a) { return {s*a.x, s*a.y}; }
inline double dot(P2 a, P2 b) { return a.x*b.x + a.y*b.y; }
// sqrt(x^2 + y^2), not std::hypot: lengths here are O(1) m, far from overflow, and hypot
// was the largest single cost of a Newton iteration
inline double norm(P2 a) { return std::sqrt(a.x*a.x + a.y*a.y); }
inline M22 outer(P2 a, P2 b) { return {a.x*b.x, a.x*b.y, a.y*b.x, a.y*b.y}; }
inline M22 operator+(M22 a, M22 b) { return {a.xx + b.xx, a.xy + b.xy, a.yx + b.yx, a.yy + b.yy}; }
inline M22 operator*(double s, M22 a) { return {s*a.xx, s*a.xy, s*a.yx, s*a.yy}; }

// Fill the force and its derivative from dPi, w, dW (all pairs share this).
void finish(NormalStep& s, double kn)
{
    s.energy0 = penaltyEnergy(kn, s.g0);
    s.energy1 = penaltyEnergy(kn, s.g1);
    s.dPi = penaltyDiscreteDerivative(kn, s.g0, s.g1);
    s.fN = -s.dPi;
    s.forceB = s.fN*s.w;
    // forceB = -dPi(g1) w(x1):  d/dx1 = -dPi'(g1) w (x) n1  - dPi dW
    const double ddPi = penaltyDiscreteDerivativeDg1(kn, s.g0, s.g1);
    s.dForceB = (-ddPi)*outer(s.w, s.n1) + (-s.dPi)*s.dW;
    s.touching = s.g0 < 0.0 || s.g1 < 0.0;
}

// The "endpoint" formula, w = (x0 + x1)/(r0 + r1), shared by disc-disc and disc-segment end.
void pointPair(NormalStep& s, P2 x0, P2 x1)
{
    const double r0 = norm(x0), r1 = norm(x1);
    const double rs = r0 + r1;
    s.n1 = r1 > 0.0 ? (1.0/r1)*x1 : P2{};
    if (rs > 0.0) {
        const P2 xs = x0 + x1;
        s.w = (1.0/rs)*xs;
        // d/dx1 [ xs / rs ] = I/rs - xs (x) n1 / rs^2
        s.dW = (1.0/rs)*M22{1.0, 0.0, 0.0, 1.0} + (-1.0/(rs*rs))*outer(xs, s.n1);
    }
}

// grad of the distance to the segment at c (unit vector from the closest point to c).
P2 distanceGradient(P2 a, P2 b, P2 c)
{
    P2 p;
    const double d = segmentDistance(a, b, c, &p);
    return d > 0.0 ? (1.0/d)*(c - p) : P2{};
}

// Gonzalez's midpoint discrete gradient of the segment distance (any change of feature).
P2 gonzalezDirection(P2 a, P2 b, P2 c0, P2 c1)
{
    const P2 dc = c1 - c0;
    const P2 gm = distanceGradient(a, b, 0.5*(c0 + c1));
    const double dc2 = dot(dc, dc);
    const double d0 = segmentDistance(a, b, c0), d1 = segmentDistance(a, b, c1);
    const double scale = std::max({d0, d1, norm(b - a)});
    // For |dc| below ~1e-7 of the scale the correction is O(|dc|^2) (midpoint rule on a
    // smooth function) and only round-off noise of order eps*scale/|dc| would be added.
    if (dc2 <= 1e-14*scale*scale) return gm;
    return gm + ((d1 - d0 - dot(gm, dc))/dc2)*dc;
}

} // namespace

double penaltyEnergy(double kn, double g)
{
    return g < 0.0 ? 0.5*kn*g*g : 0.0;
}

double penaltyDerivative(double kn, double g)
{
    return g < 0.0 ? kn*g : 0.0;
}

double penaltyDiscreteDerivative(double kn, double g0, double g1)
{
    if (g0 <= 0.0 && g1 <= 0.0) return 0.5*kn*(g0 + g1);      // (g1^2 - g0^2)/(2(g1 - g0))
    if (g0 >= 0.0 && g1 >= 0.0) return 0.0;
    // One gap on each side of 0: |g1 - g0| >= the overlap, never a small denominator.
    return (penaltyEnergy(kn, g1) - penaltyEnergy(kn, g0))/(g1 - g0);
}

double penaltyDiscreteDerivativeDg1(double kn, double g0, double g1)
{
    if (g0 <= 0.0 && g1 <= 0.0) return 0.5*kn;
    if (g0 >= 0.0 && g1 >= 0.0) return 0.0;
    // d/dg1 (Pi1 - Pi0)/(g1 - g0) = (Pi'(g1) - DPi)/(g1 - g0)
    return (penaltyDerivative(kn, g1) - penaltyDiscreteDerivative(kn, g0, g1))/(g1 - g0);
}

NormalStep discDiscNormal(double kn, double radiusSum, P2 x0, P2 x1)
{
    NormalStep s;
    s.g0 = norm(x0) - radiusSum;
    s.g1 = norm(x1) - radiusSum;
    pointPair(s, x0, x1);
    finish(s, kn);
    return s;
}

double segmentDistance(P2 a, P2 b, P2 c, P2* closest, int* region)
{
    const P2 u = b - a;
    const double L2 = dot(u, u);
    double s = L2 > 0.0 ? dot(c - a, u)/L2 : 0.0;
    int reg = 1;
    if (s <= 0.0) { s = 0.0; reg = 0; }
    else if (s >= 1.0) { s = 1.0; reg = 2; }
    const P2 p = a + s*u;
    if (closest) *closest = p;
    if (region) *region = reg;
    return norm(c - p);
}

NormalStep discSegmentNormal(double kn, double radius, P2 a, P2 b, P2 c0, P2 c1)
{
    NormalStep s;
    P2 p0, p1;
    int reg0 = 0, reg1 = 0;
    const double d0 = segmentDistance(a, b, c0, &p0, &reg0);
    const double d1 = segmentDistance(a, b, c1, &p1, &reg1);
    s.g0 = d0 - radius;
    s.g1 = d1 - radius;
    s.n1 = d1 > 0.0 ? (1.0/d1)*(c1 - p1) : P2{};

    const P2 u = b - a;
    const double L = norm(u);
    const P2 nf = L > 0.0 ? P2{-u.y/L, u.x/L} : P2{};
    const double side0 = dot(c0 - a, nf), side1 = dot(c1 - a, nf);

    if (reg0 == 1 && reg1 == 1 && side0*side1 > 0.0) {
        // Flat face, same side: d = |nf.(c - a)| is linear, w = +-nf exactly, dW = 0.
        s.w = side0 > 0.0 ? nf : -1.0*nf;
    } else if (reg0 == reg1 && reg0 != 1) {
        const P2 q = reg0 == 0 ? a : b;
        pointPair(s, c0 - q, c1 - q);
        s.n1 = d1 > 0.0 ? (1.0/d1)*(c1 - q) : P2{};
    } else {
        s.w = gonzalezDirection(a, b, c0, c1);
        // dW by central differences (see header: the rare change-of-feature case).
        const double h = 1e-7*std::max({L, d0, d1, 1e-12});
        const P2 wxp = gonzalezDirection(a, b, c0, c1 + P2{h, 0.0});
        const P2 wxm = gonzalezDirection(a, b, c0, c1 - P2{h, 0.0});
        const P2 wyp = gonzalezDirection(a, b, c0, c1 + P2{0.0, h});
        const P2 wym = gonzalezDirection(a, b, c0, c1 - P2{0.0, h});
        const double k = 0.5/h;
        s.dW = {k*(wxp.x - wxm.x), k*(wyp.x - wym.x), k*(wxp.y - wxm.y), k*(wyp.y - wym.y)};
    }
    finish(s, kn);
    return s;
}

double tangentialIncrement(P2 t, P2 dxA, double dthetaA, double lA,
                           P2 dxB, double dthetaB, double lB)
{
    return dot(t, dxB - dxA) - lA*dthetaA - lB*dthetaB;
}

P2 unitTangent(P2 n)
{
    const double l = norm(n);
    return l > 0.0 ? P2{-n.y/l, n.x/l} : P2{};
}

namespace {

// Evaluate the law on branch b (DiscreteGradient.hpp).
TangentialStep tangentialOnBranch(double kt, double mu, double fN, double gT0, double dgT,
                                  const TangentialBranch& b)
{
    TangentialStep s;
    s.gT0 = gT0;
    s.branch = b;
    s.energy0 = 0.5*kt*gT0*gT0;
    const bool limited = mu >= 0.0;
    s.cap = limited ? std::max(0.0, mu*fN/kt) : std::numeric_limits<double>::infinity();
    const double g0c = limited && b.clamp != 0 ? b.clamp*s.cap : gT0;
    s.trial = g0c + dgT;
    s.slipping = b.clamp != 0 || b.slip != 0;
    const double clampPart = 0.5*kt*(gT0*gT0 - g0c*g0c);
    const int dir = b.slip > 0 ? 1 : -1;
    if (!limited || b.slip == 0) {                 // stick
        s.gT1 = s.trial;
        s.fT = 0.5*kt*(g0c + s.gT1);
        s.dissipated = clampPart;
    } else if (b.slip == 1 || b.slip == -1) {      // partial slip: the spring ends at the cap
        s.gT1 = dir*s.cap;
        s.fT = 0.5*kt*(g0c + s.trial);
        s.dissipated = 0.5*kt*(s.trial - s.gT1)*(s.trial + s.gT1) + clampPart;
    } else {                                       // slip: the Coulomb force of the step
        s.gT1 = dir*s.cap;
        s.fT = kt*s.gT1;
        // fT dgT - (energy1 - energy0) as a sum of parts >= 0 on the branch's range:
        // dgT = 2 (gT1 - g0') + e with dir e >= 0
        const double e = dgT - 2.0*(s.gT1 - g0c);
        s.dissipated = 0.5*kt*(3.0*s.cap - dir*g0c)*(s.cap - dir*g0c)
                     + kt*s.cap*dir*e + clampPart;
    }
    s.energy1 = 0.5*kt*s.gT1*s.gT1;
    return s;
}

} // namespace

namespace {
constexpr double slipTolerance = 1e-9;   // relative to cap: energy
constexpr double stickTolerance = 1e-6;  // relative to cap: Coulomb (energy exact)
int signOf(double v) { return v > 0.0 ? 1 : -1; }

// The free law's slip state for the clamped start g0c and the trial (cap finite).
int slipState(double cap, double g0c, double trial)
{
    const double mid = 0.5*(g0c + trial);   // the stick spring at mid-step
    if (std::abs(mid) > cap) return 2*signOf(mid);
    if (std::abs(trial) > cap) return signOf(trial);
    return 0;
}
} // namespace

TangentialStep tangentialStep(double kt, double mu, double fN, double gT0, double dgT)
{
    if (kt <= 0.0) {
        TangentialStep s;
        s.gT0 = gT0;
        return s;
    }
    TangentialBranch b;
    if (mu >= 0.0) {
        const double cap = std::max(0.0, mu*fN/kt);
        if (std::abs(gT0) > cap) b.clamp = signOf(gT0);
        const double g0c = b.clamp != 0 ? b.clamp*cap : gT0;
        b.slip = slipState(cap, g0c, g0c + dgT);
    }
    return tangentialOnBranch(kt, mu, fN, gT0, dgT, b);
}

TangentialStep tangentialStep(double kt, double mu, double fN, double gT0, double dgT,
                              const TangentialBranch& forced)
{
    if (kt <= 0.0 || mu < 0.0) return tangentialStep(kt, mu, fN, gT0, dgT);
    TangentialStep s = tangentialOnBranch(kt, mu, fN, gT0, dgT, forced);
    const double cap = s.cap;
    // clamp: energy (a clamp that raises the spring to the cap would create energy)
    const bool clampOk = forced.clamp == 0 ? std::abs(gT0) <= cap*(1.0 + slipTolerance)
                                           : forced.clamp*gT0 >= cap*(1.0 - slipTolerance);
    // With cap = 0 (no normal force in the step) all slip states are the same function
    // (gT1 = 0, fT = 0 for the slip, fT = kt g0'/2 = 0 for the partial slip): any is consistent.
    const double mid = 0.5*(s.trial + (forced.clamp != 0 ? forced.clamp*cap : gT0));
    const double up = cap*(1.0 + stickTolerance), down = cap*(1.0 - slipTolerance);
    const int dir = forced.slip > 0 ? 1 : -1;
    bool slipOk = true;
    if (forced.slip == 0) slipOk = std::abs(s.trial) <= up;
    else if (forced.slip == 1 || forced.slip == -1)
        slipOk = cap == 0.0 || (dir*s.trial >= down && std::abs(mid) <= up);
    else slipOk = cap == 0.0 || dir*mid >= down;
    s.consistent = slipOk && clampOk;
    return s;
}

TangentialBranch nextBranch(const TangentialStep& s)
{
    TangentialBranch b = s.branch;
    const double cap = s.cap;
    if (std::abs(s.gT0) > cap*(1.0 + slipTolerance)) b.clamp = signOf(s.gT0);
    else if (b.clamp != 0 && b.clamp*s.gT0 < cap*(1.0 - slipTolerance)) b.clamp = 0;
    // the trial with the new clamp
    const double g0old = s.branch.clamp != 0 ? s.branch.clamp*cap : s.gT0;
    const double g0new = b.clamp != 0 ? b.clamp*cap : s.gT0;
    const double trial = s.trial - g0old + g0new;
    const int next = slipState(cap, g0new, trial);
    if (cap == 0.0) b.slip = next != 0 ? next : 2*signOf(trial);   // no normal force: never stick
    // a slip whose direction would reverse sticks first (a resting pile would otherwise cycle
    // between the two slip directions)
    else if (b.slip != 0 && next != 0 && (next > 0) != (b.slip > 0)) b.slip = 0;
    else b.slip = next;
    return b;
}

DampingStep normalDampingStep(double c, double g0, double g1, double dt)
{
    DampingStep s;
    if (c <= 0.0 || dt <= 0.0) return s;
    const double o0 = std::min(g0, 0.0), o1 = std::min(g1, 0.0);
    s.fD = c*(o1 - o0)/dt;
    s.dfD_dg1 = g1 < 0.0 ? c/dt : 0.0;
    s.dissipated = s.fD*(g1 - g0);
    return s;
}

DampingStep highFrequencyStep(double chi, double kn, double g0, double g1)
{
    DampingStep s;
    if (!(chi > 0.0)) return s;
    const double o0 = std::min(g0, 0.0), o1 = std::min(g1, 0.0);
    s.fD = 0.5*chi*kn*(o1 - o0);
    s.dfD_dg1 = g1 < 0.0 ? 0.5*chi*kn : 0.0;
    s.dissipated = s.fD*(g1 - g0);
    return s;
}

namespace {

// A row of derivatives by z = (dx_i, dy_i, dth_i, dx_k, dy_k, dth_k).
struct Row
{
    double v[6] = {0, 0, 0, 0, 0, 0};
    Row& add(double s, const Row& o) { for (int c = 0; c < 6; ++c) v[c] += s*o.v[c]; return *this; }
};

// d/dz of a function of X given its gradient gX by X: X = x_k - x_i + const for two discs,
// X = c_i for a wall.
Row byX(bool wall, P2 gX)
{
    Row r;
    r.v[0] = wall ? gX.x : -gX.x;
    r.v[1] = wall ? gX.y : -gX.y;
    if (!wall) { r.v[3] = gX.x; r.v[4] = gX.y; }
    return r;
}

void addRow(double (&dQ)[6][6], int row, double s, const Row& r)
{
    for (int c = 0; c < 6; ++c) dQ[row][c] += s*r.v[c];
}

} // namespace

ContactStep contactStep(const ContactGeometry& g, const ContactModel& m, double gT0,
                        const double z[6], double dt, const TangentialBranch* forced,
                        bool withJacobian)
{
    ContactStep e;
    const bool wall = g.wall;
    const P2 dxi{z[0], z[1]};
    const P2 dxk = wall ? P2{} : P2{z[3], z[4]};
    const double dthi = z[2], dthk = wall ? 0.0 : z[5];
    P2 xm;   // disc-disc: x_k - x_i at mid-step
    if (!wall) {
        const P2 x1 = g.x0 + (dxk - dxi);
        e.normal = discDiscNormal(m.kn, g.ri + g.rk, g.x0, x1);
        // lever arms: ContactLaw's middle of the overlap at the mid-step distance, so that
        // l_i + l_k = |x_{n+1/2}| and the tangential forces conserve angular momentum
        xm = g.x0 + 0.5*(dxk - dxi);
        const double gm = norm(xm) - (g.ri + g.rk);
        e.li = g.ri + 0.5*gm;
        e.lk = g.rk + 0.5*gm;
    } else {
        e.normal = discSegmentNormal(m.kn, g.ri, g.a, g.b, g.x0, g.x0 + dxi);
        e.li = g.ri + 0.5*(e.normal.g0 + e.normal.g1);   // centre to the wall, mid-step
        e.lk = 0.0;
    }
    // For two discs "B" is k and w points from i to k; for a wall the disc is "B" and w points
    // from the wall to the disc, so the normal from i to k is -w.
    const double sgn = wall ? -1.0 : 1.0;
    const P2 w = e.normal.w;
    const double wl = norm(w);
    e.n = wl > 0.0 ? (sgn/wl)*w : P2{0.0, sgn};
    e.damping = normalDampingStep(m.c, e.normal.g0, e.normal.g1, dt);
    e.highFrequency = highFrequencyStep(m.highFrequencyDissipation, m.kn, e.normal.g0,
                                        e.normal.g1);
    const double A = e.normal.fN - e.damping.fD - e.highFrequency.fD;    // along w on "B"
    const double sB = wall ? 1.0 : -1.0;            // sign of A w in Q_i
    e.Q[0] = sB*A*w.x; e.Q[1] = sB*A*w.y;
    if (!wall) { e.Q[3] = A*w.x; e.Q[4] = A*w.y; }

    Row dA, dTx, dTy, dLi, dLk, dDgT;
    if (withJacobian) {
        const double ddPi = penaltyDiscreteDerivativeDg1(m.kn, e.normal.g0, e.normal.g1);
        const P2 dAdX = (-ddPi - e.damping.dfD_dg1 - e.highFrequency.dfD_dg1)*e.normal.n1;
        dA = byX(wall, dAdX);
        const M22 MAw = outer(w, dAdX) + A*e.normal.dW;
        const Row rx = byX(wall, {MAw.xx, MAw.xy}), ry = byX(wall, {MAw.yx, MAw.yy});
        addRow(e.dQ, 0, sB, rx);
        addRow(e.dQ, 1, sB, ry);
        if (!wall) { addRow(e.dQ, 3, 1.0, rx); addRow(e.dQ, 4, 1.0, ry); }
    }

    if (!m.friction) {
        e.tangential.gT0 = gT0;
        return e;
    }
    const P2 t{-e.n.y, e.n.x};
    const double dgT = tangentialIncrement(t, dxi, dthi, e.li, dxk, dthk, e.lk);
    // Coulomb cap with the step's compressive normal force incl. damping and the high-frequency
    // term (ContactLaw.hpp)
    const double fNcap = std::max(0.0, A);
    e.tangential = forced ? tangentialStep(m.kt, m.mu, fNcap, gT0, dgT, *forced)
                          : tangentialStep(m.kt, m.mu, fNcap, gT0, dgT);
    const double fT = e.tangential.fT;   // on i along +t, on k along -t
    e.Q[0] += fT*t.x;  e.Q[1] += fT*t.y;  e.Q[2] += fT*e.li;
    if (!wall) { e.Q[3] -= fT*t.x;  e.Q[4] -= fT*t.y;  e.Q[5] += fT*e.lk; }
    if (!withJacobian || m.kt <= 0.0) return e;

    // the turning tangent: n = sgn w/|w|, dn/dX = sgn (I - w w^T/|w|^2) dW/|w|, t = perp(n)
    if (wl > 0.0) {
        const P2 u = (1.0/wl)*w;
        const M22 P{1.0 - u.x*u.x, -u.x*u.y, -u.y*u.x, 1.0 - u.y*u.y};
        const M22& W = e.normal.dW;
        const M22 dn = (sgn/wl)*M22{P.xx*W.xx + P.xy*W.yx, P.xx*W.xy + P.xy*W.yy,
                                    P.yx*W.xx + P.yy*W.yx, P.yx*W.xy + P.yy*W.yy};
        dTx = byX(wall, {-dn.yx, -dn.yy});
        dTy = byX(wall, {dn.xx, dn.xy});
    }
    if (!wall) {
        const double lm = norm(xm);
        if (lm > 0.0) dLi = byX(false, (0.25/lm)*xm);
        dLk = dLi;
    } else {
        dLi = byX(true, 0.5*e.normal.n1);
    }
    // dgT = t.(dx_k - dx_i) - l_i dth_i - l_k dth_k
    const P2 D = dxk - dxi;
    dDgT.add(D.x, dTx).add(D.y, dTy).add(-dthi, dLi).add(-dthk, dLk);
    dDgT.v[0] -= t.x; dDgT.v[1] -= t.y; dDgT.v[2] -= e.li;
    if (!wall) { dDgT.v[3] += t.x; dDgT.v[4] += t.y; dDgT.v[5] -= e.lk; }

    // the branch's law (tangentialOnBranch), differentiated
    const TangentialBranch& b = e.tangential.branch;
    const bool limited = m.mu >= 0.0;
    Row dCap;
    if (limited && A > 0.0 && e.tangential.cap > 0.0) dCap.add(m.mu/m.kt, dA);
    Row dG0c;
    if (limited && b.clamp != 0) dG0c.add(b.clamp, dCap);
    Row dFT;   // slip: fT = +-kt cap; stick and partial slip: fT = kt (2 g0' + dgT)/2
    if (limited && (b.slip == 2 || b.slip == -2)) dFT.add((b.slip > 0 ? 1.0 : -1.0)*m.kt, dCap);
    else dFT.add(m.kt, dG0c).add(0.5*m.kt, dDgT);
    addRow(e.dQ, 0, t.x, dFT); addRow(e.dQ, 0, fT, dTx);
    addRow(e.dQ, 1, t.y, dFT); addRow(e.dQ, 1, fT, dTy);
    addRow(e.dQ, 2, e.li, dFT); addRow(e.dQ, 2, fT, dLi);
    if (!wall) {
        addRow(e.dQ, 3, -t.x, dFT); addRow(e.dQ, 3, -fT, dTx);
        addRow(e.dQ, 4, -t.y, dFT); addRow(e.dQ, 4, -fT, dTy);
        addRow(e.dQ, 5, e.lk, dFT); addRow(e.dQ, 5, fT, dLk);
    }
    return e;
}

PointStep pointStep(const PointGeometry& g, const ContactModel& m, double fE, double dfE,
                    double gT0, const double z[6], double dt, const TangentialBranch* forced,
                    bool withJacobian)
{
    PointStep e;
    const P2 n = g.n, w = g.w, t{-n.y, n.x};
    auto cross = [](P2 r, P2 a) { return r.x*a.y - r.y*a.x; };
    const double G[6] = {-w.x, -w.y, -cross(g.ri, w), w.x, w.y, cross(g.rk, w)};
    const double T[6] = {-t.x, -t.y, -cross(g.ri, t), t.x, t.y, cross(g.rk, t)};
    const int nz = g.wall ? 3 : 6;
    for (int c = 0; c < nz; ++c) {
        e.G[c] = G[c];
        e.T[c] = T[c];
        e.dgN += G[c]*z[c];
        e.dgT += T[c]*z[c];
    }
    e.fE = fE;
    // d(fE)/dz = dfE G; the damping's, c/dt G inside the clamp, that of its bound outside
    double dFD = 0.0;   // d fD / d dgN
    if (m.c > 0.0) {
        const double fD = m.c*e.dgN/dt;
        e.fD = std::clamp(fD, -fE, fE);
        dFD = fD > fE ? dfE : fD < -fE ? -dfE : m.c/dt;
        e.dampingDissipated = e.fD*e.dgN;
    }
    const double A = fE - e.fD;
    const double dA = dfE - dFD;   // by dgN
    if (m.friction) {
        const double fNcap = std::max(0.0, A);
        e.tangential = forced ? tangentialStep(m.kt, m.mu, fNcap, gT0, e.dgT, *forced)
                              : tangentialStep(m.kt, m.mu, fNcap, gT0, e.dgT);
    } else {
        e.tangential.gT0 = gT0;
    }
    const double fT = e.tangential.fT;
    for (int c = 0; c < nz; ++c) e.Q[c] = A*e.G[c] - fT*e.T[c];
    if (!withJacobian) return e;

    // fT by dgN (through the cap) and by dgT (the spring), on the evaluated branch
    double dFTn = 0.0, dFTt = 0.0;
    if (m.friction) {
        const TangentialBranch& b = e.tangential.branch;
        const bool limited = m.mu >= 0.0;
        const double dCap = limited && A > 0.0 && e.tangential.cap > 0.0 ? m.mu/m.kt*dA : 0.0;
        if (limited && (b.slip == 2 || b.slip == -2)) dFTn = (b.slip > 0 ? 1.0 : -1.0)*m.kt*dCap;
        else {
            if (limited && b.clamp != 0) dFTn = m.kt*b.clamp*dCap;
            dFTt = 0.5*m.kt;
        }
    }
    for (int r = 0; r < nz; ++r)
        for (int c = 0; c < nz; ++c)
            e.dQ[r][c] = e.G[r]*dA*e.G[c] - e.T[r]*(dFTn*e.G[c] + dFTt*e.T[c]);
    return e;
}

} // namespace dg
} // namespace dda
