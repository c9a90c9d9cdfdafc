#pragma once
// The discrete-gradient contact forces of the energy-consistent integrator
// (physics.md, "Time integration (paper 3.2.2)", "The discrete-gradient contact force",
// "Friction and DDA's own practice"; Gonzalez & Simo 1996, Laursen & Chawla 1997,
// Bravo, Perez-Aparicio & Laursen 2010).
//
// Free functions, one contact at a time, over one step n -> n+1. The integrator
// (EnergyConsistentIntegrator) calls them inside its Newton loop with the trial end-of-step
// positions, and assembles the derivatives given here into its Jacobian.
//
// Conventions (all SI):
//  - pair (A, B); relative position x = x_B - x_A [m]; r = |x|; gap g = r - (r_A + r_B) [m],
//    negative = overlap. For a wall, A is the (fixed) segment and x = c - p(c), with p(c) the
//    point of the segment closest to the disc centre c; gap g = |x| - r_disc.
//  - the algorithmic normal force acts on B along +w with magnitude fN >= 0 (on A: minus it),
//    where w is the discrete-gradient direction, w . (x_{n+1} - x_n) = g_{n+1} - g_n exactly.
//    Hence work(normal) = -(Pi(g_{n+1}) - Pi(g_n)) exactly, whatever the step.
//  - tangent t = perp(n) = (-n_y, n_x) with n = w/|w| the mid-step normal (A -> B);
//    tangential relative displacement of the contact points over the step (B relative to A)
//        dgT = t . (dx_B - dx_A) - l_A dtheta_A - l_B dtheta_B      [m]
//    (theta counter-clockwise positive; l the lever arms, centre to contact point: the
//    integrator passes ContactLaw's, to the middle of the overlap at mid-step, so that
//    l_A + l_B = |x_{n+1/2}| and the tangential forces conserve angular momentum). The
//    generalised tangential force is  Q_A = ( fT t,  fT l_A),  Q_B = (-fT t,  fT l_B), so
//    that Q . dq = -fT dgT exactly (t held at its mid-step value).
//
// Public types are plain structs (no Eigen fixed-size types in public headers: style.md).

namespace dda {
namespace dg {

//! A 2-vector [m] or [N] or [-], as the field says.
struct P2 { double x = 0.0, y = 0.0; };

//! A 2x2 matrix, row-major: (xx xy; yx yy). Here always a derivative d(force)/d(position).
struct M22 { double xx = 0.0, xy = 0.0, yx = 0.0, yy = 0.0; };

// ---------------------------------------------------------------------------------------------
// Normal penalty, Pi(g) = (kn/2) <-g>^2   (physics.md, "Contact")

//! Pi(g) [J] (or [J/m] for cylinders), kn [N/m].
double penaltyEnergy(double kn, double g);

//! Pi'(g) = -kn <-g>  [N] (<= 0: the potential decreases as the gap opens).
double penaltyDerivative(double kn, double g);

//! The discrete derivative (Pi(g1) - Pi(g0)) / (g1 - g0) [N], <= 0.
//! Pi is piecewise quadratic, so it is evaluated in closed form with no division by
//! (g1 - g0) when both gaps are on the same side of 0: kn (g0 + g1)/2 in overlap, 0 when open.
//! Its limit g1 -> g0 is therefore Pi'(g0) exactly (no threshold is needed); when the
//! contact opens or closes in the step the denominator is at least the overlap, never tiny.
//! The result is C1 in g1 for fixed g0 != 0 (Newton sees no kink when a contact opens/closes).
double penaltyDiscreteDerivative(double kn, double g0, double g1);

//! d/dg1 of penaltyDiscreteDerivative [N/m].
double penaltyDiscreteDerivativeDg1(double kn, double g0, double g1);

//! One pair's normal part over a step.
struct NormalStep
{
    double g0 = 0.0, g1 = 0.0;        //!< gaps at n and n+1 [m]
    double energy0 = 0.0;             //!< Pi(g0) [J]
    double energy1 = 0.0;             //!< Pi(g1) [J]
    double dPi = 0.0;                 //!< discrete derivative of Pi [N], <= 0
    double fN = 0.0;                  //!< algorithmic normal force magnitude = -dPi [N], >= 0
    P2 w;                             //!< discrete-gradient direction [-]: w.(x1 - x0) = g1 - g0
    P2 n1;                            //!< grad of the gap at the end of the step [-] (unit)
    P2 forceB;                        //!< force on B = fN w [N] (on A: -forceB)
    M22 dForceB;                      //!< d forceB / d x1 [N/m] (x0 held fixed)
    M22 dW;                           //!< d w / d x1 [1/m]
    bool touching = false;            //!< overlap at n or n+1 (g0 < 0 or g1 < 0)
};

//! Disc-disc. x0, x1 = x_B - x_A at n and n+1 [m]; radiusSum = r_A + r_B [m].
//! w = x_{n+1/2} / rbar, rbar = (r_n + r_{n+1})/2 (physics.md).
NormalStep discDiscNormal(double kn, double radiusSum, P2 x0, P2 x1);

//! Disc-segment (two-sided segment [a, b] fixed in space; B is the disc, centre c).
//! Both centres in the segment's face region, same side: w = the segment's unit normal.
//! Both in the region of the same end point: the disc-disc formula with that point.
//! Otherwise (the closest feature changes during the step): Gonzalez's midpoint discrete
//! gradient of the distance, w = grad d(c_mid) + (d1 - d0 - grad d(c_mid).dc) dc/|dc|^2,
//! whose dW is taken by central finite differences (a rare case: a disc passing a segment end).
double segmentDistance(P2 a, P2 b, P2 c, P2* closest = nullptr, int* region = nullptr);
NormalStep discSegmentNormal(double kn, double radius, P2 a, P2 b, P2 c0, P2 c1);

// ---------------------------------------------------------------------------------------------
// Tangential spring with Coulomb limit, (kt/2) gT^2 while stuck, |fT| <= mu fN.

//! dgT of the step (see the conventions above). t = perp of the mid-step normal.
double tangentialIncrement(P2 t, P2 dxA, double dthetaA, double lA,
                           P2 dxB, double dthetaB, double lB);

//! perp(n/|n|) = (-n_y, n_x)/|n|; zero vector if n = 0.
P2 unitTangent(P2 n);

//! Which piece of the (piecewise smooth) tangential law a step is on (see tangentialStep).
//! The disc integrator picks it afresh at every Newton iterate; the polygon integrator
//! freezes it after a few iterations, converges on the smooth piece and then checks that the
//! branch is consistent (DDA's open-close iteration on contact states), switching with
//! nextBranch() if not.
struct TangentialBranch
{
    int clamp = 0;  //!< 0: gT0' = gT0;  +-1: gT0' = +-cap (the spring held more than the cap)
    int slip  = 0;  //!< 0: stick;  +-1: partial slip;  +-2: slip (see tangentialStep)
    bool operator==(const TangentialBranch& o) const { return clamp == o.clamp && slip == o.slip; }
};

struct TangentialStep
{
    double gT0 = 0.0;          //!< spring elongation at n (the pair's history) [m]
    double gT1 = 0.0;          //!< spring elongation at n+1 (new history) [m], |gT1| <= cap
    double trial = 0.0;        //!< gT0' + dgT [m]
    double cap = 0.0;          //!< mu fN/kt [m] (infinite when mu < 0)
    double fT = 0.0;           //!< algorithmic tangential force [N]: Q . dq = -fT dgT
    double energy0 = 0.0;      //!< (kt/2) gT0^2 [J]
    double energy1 = 0.0;      //!< (kt/2) gT1^2 [J]
    double dissipated = 0.0;   //!< fT dgT - (energy1 - energy0) [J], >= 0 (0 while stuck)
    bool slipping = false;     //!< the Coulomb limit was reached in this step
    TangentialBranch branch;   //!< the piece evaluated
    bool consistent = true;    //!< branch agrees with the data (always, when not forced)
};

//! The spring over the step, with cap = mu fN / kt, fN the step's algorithmic normal force:
//!   1. gT0' = clamp(gT0, -cap, cap) (the spring cannot hold more than the new limit: the
//!      excess (kt/2)(gT0^2 - gT0'^2) >= 0 is released by slip and dissipated);
//!   2. trial = gT0' + dgT, and the stick spring's mid-step value m = (gT0' + trial)/2;
//!   3. stick, |trial| <= cap: gT1 = trial, fT = kt m (the midpoint rule is the exact
//!      discrete gradient of a quadratic: fT dgT = energy1 - energy0);
//!      partial slip, |trial| > cap >= |m|: the spring ends at the cap, gT1 = sign(trial) cap,
//!      fT = kt m, dissipated (kt/2)(trial^2 - cap^2) >= 0;
//!      slip, |m| > cap: gT1 = sign(m) cap, fT = sign(m) mu fN, the Coulomb force of the step;
//!      dissipated = (kt/2)(3 cap - s gT0')(cap - s gT0') + kt cap s (dgT - 2 (gT1 - gT0'))
//!      >= 0, both parts non-negative on the branch (s = sign(m), |gT0'| <= cap).
//! So |fT| <= mu fN, and a sliding contact's force is mu fN_{n+1/2} whatever the spring held:
//! a slide is second order in dt also under a varying normal force (a force kt (gT0' + cap)/2
//! would lag the normal force by half a step while it grows: first order). fT is continuous
//! in dgT and fN (kinks only, at |gT0| = cap, |trial| = cap and |m| = cap), so Newton sees no
//! jump. mu < 0 means "no Coulomb limit" (pure spring); mu = 0 or fN = 0 gives fT = 0,
//! gT1 = 0.
TangentialStep tangentialStep(double kt, double mu, double fN, double gT0, double dgT);

//! The same law on a given branch (extended smoothly beyond its range). consistent tells
//! whether the data agree with the branch: the clamp and the slip need their inequalities to a
//! relative 1e-9 of cap (so that dissipated >= -1e-9 kt cap^2); stick (|trial|) and partial slip
//! (|m|) are accepted up to cap (1 + 1e-6) (the energy stays exact, the Coulomb limit is
//! exceeded by at most 1e-6 relative) -- this slack keeps a contact resting at the Coulomb
//! limit from cycling between stick and slip. With cap = 0 all slip states are consistent
//! (they are the same function).
TangentialStep tangentialStep(double kt, double mu, double fN, double gT0, double dgT,
                              const TangentialBranch& forced);

//! The branch to try after an inconsistent forced evaluation s: the clamp the data ask for,
//! then the free law's slip state, except that a slip whose direction would reverse sticks
//! (that is how a resting pile would cycle between the two slip directions); with cap = 0,
//! never stick.
TangentialBranch nextBranch(const TangentialStep& s);

// ---------------------------------------------------------------------------------------------
// Normal viscous damping, force on B = -c (o1 - o0)/dt w with o = min(g, 0) the overlap part
// of the gap: c times the mid-step normal relative velocity consistent with the discrete
// gradient (w . dx = dg) while the pair overlaps all the step, and continuous in g1 when the
// contact opens or closes within the step (no jump for Newton). Its work over the step is
// -c (o1 - o0)(g1 - g0)/dt <= 0 exactly (o is non-decreasing in g).

struct DampingStep
{
    double fD = 0.0;          //!< c (o1 - o0)/dt [N]; force on B = -fD w
    double dfD_dg1 = 0.0;     //!< c/dt while g1 < 0, else 0 [N/m]
    double dissipated = 0.0;  //!< c (o1 - o0)(g1 - g0)/dt [J] >= 0
};
DampingStep normalDampingStep(double c, double g0, double g1, double dt);

// ---------------------------------------------------------------------------------------------
// High-frequency dissipation of the penalty (Armero & Romero 2001, "On the formulation of
// high-frequency dissipative time-stepping algorithms for nonlinear dynamics. Part I: low-order
// methods for two model problems and nonlinear elastodynamics", Comput. Methods Appl. Mech.
// Engrg. 190, 2603-2649: the algorithmic stress of the energy-momentum scheme plus chi/2 times
// the jump of the stress over the step). Here it is done in the pair's strain, the gap: the
// normal force magnitude fN of the discrete gradient gets
//     fH = -(chi/2) (fN(g1) - fN(g0)) = (chi/2) kn (o1 - o0),   fN(g) = kn <-g>, o = min(g, 0),
// along w like the damping (force on B = -fH w), so that with R = 0 the pair's work is
// -(Pi(g1) - Pi(g0)) - fH (g1 - g0), and fH (g1 - g0) = (chi/2) kn (o1 - o0)(g1 - g0) >= 0 is
// dissipated (o is non-decreasing in g: never negative, whatever the geometry). It has the
// form of the damping with c = chi kn dt/2 (and like it can pull, on a pair that opens by more
// than its overlap times (1 - chi)/chi within one step). A contact mode of omega dt >> 1 whose
// pair stays closed is then multiplied by -(1 - chi)/(1 + chi) per step instead of -1 (the
// step's trapezoidal limit); a mode with omega dt << 1 loses a fraction of order
// chi (omega dt)^2 of its energy per step (first order in dt for chi > 0).

//! fD: fH [N] (force on B = -fH w), dfD_dg1: its derivative by g1 [N/m], dissipated: fH
//! (g1 - g0) [J] >= 0. All zero for chi = 0.
DampingStep highFrequencyStep(double chi, double kn, double g0, double g1);

// ---------------------------------------------------------------------------------------------
// One contact over a step, all parts together, with the derivative of its generalised forces
// by the step's increments: the pair's block of the Newton Jacobian, in closed form.
//
// Unknowns z = (dx_i, dy_i, dtheta_i, dx_k, dy_k, dtheta_k) [m, m, rad], the increments of
// the two bodies over the step (for a wall only the disc i moves: z[3..5] are ignored).
// The normal n, tangent t, lever arms and the gap all follow the increments, so the chain
// rule runs through every one of them:
//   X = x_{n+1} (x_k - x_i, or the disc's centre for a wall), A = fN - fD - fH (along w on "B"),
//   dA/dX = -(dPi'(g1) + dfD/dg1 + dfH/dg1) n1,          d(A w)/dX = w (x) dA/dX + A dW,
//   n = +-w/|w|:  dn/dX = +-(I - w w^T/|w|^2) dW/|w|,   t = perp(n),
//   lever arms: disc-disc l_i = r_i + gm/2, gm = |x_{n+1/2}| - (r_i + r_k), dl/dX = xm/(4|xm|);
//               wall l_i = r_i + (g0 + g1)/2, dl/dX = n1/2,
//   dgT = t . (dx_k - dx_i) - l_i dth_i - l_k dth_k,
//   on the step's tangential branch (tangentialStep): cap = mu max(A, 0)/kt,
//   g0' = c cap or gT0, fT = kt (2 g0' + dgT)/2 (stick, partial slip) or +-kt cap (slip),
//   Q_i = (-A w + fT t, fT l_i), Q_k = (A w - fT t, fT l_k)   (wall: Q_i = (A w + fT t, fT l_i)).
// At a kink of the law (the branch boundaries, a contact opening) it is the derivative of the
// branch the step is evaluated on: an element of the generalised (Clarke) Jacobian, which is
// what the semi-smooth Newton of the integrator needs.

struct ContactGeometry
{
    bool wall = false;
    P2 x0;                  //!< disc-disc: x_k - x_i at n [m] (k's periodic image); wall: c_i at n
    P2 a, b;                //!< the wall's end points [m]
    double ri = 0.0;        //!< radius of i [m]
    double rk = 0.0;        //!< radius of k [m] (0 for a wall)
};

struct ContactModel
{
    double kn = 0.0;          //!< [N/m]
    double kt = 0.0;          //!< [N/m]
    double mu = 0.0;          //!< [-]
    double c = 0.0;           //!< damping coefficient [N s/m] (0: none)
    bool friction = false;    //!< tangential spring and Coulomb limit
    double highFrequencyDissipation = 0.0;  //!< chi in [0, 1) of highFrequencyStep [-]
};

struct ContactStep
{
    double Q[6] = {0, 0, 0, 0, 0, 0};  //!< generalised forces (fx, fy, torque) on i, then on k
    double dQ[6][6] = {};              //!< dQ[r][c] = dQ_r/dz_c (filled when asked for)
    NormalStep normal;
    TangentialStep tangential;
    DampingStep damping;
    DampingStep highFrequency;         //!< highFrequencyStep (on the normal force like damping)
    P2 n;                              //!< unit mid-step normal from i to k (ContactLaw.hpp)
    double li = 0.0, lk = 0.0;         //!< mid-step lever arms [m]
};

//! The contact over a step of dt [s] with increments z (see above), tangential history gT0
//! [m]; on the branch forced when forced != nullptr, else on the free law's.
ContactStep contactStep(const ContactGeometry& g, const ContactModel& m, double gT0,
                        const double z[6], double dt, const TangentialBranch* forced,
                        bool withJacobian);

// ---------------------------------------------------------------------------------------------
// One contact point over a step: the same law at a point with lever arm vectors, for the
// contact points of a pair with a polygon (its manifold at mid-step, NarrowPhase.hpp). A disc
// pair is the special case r_i = l_i n, r_k = -l_k n, for which dgT below is
// tangentialIncrement's.
//
// The material points of i and k at the contact point p move over the step by
// dx + dtheta perp(r) (r = p - centre, perp(r) = (-r_y, r_x)); d = that of k minus that of i,
//     dgN = w . d = G . z,   dgT = t . d = T . z,
// G = (-w, -r_i x w, w, r_k x w), T the same with t = perp(n) (r x a = r_x a_y - r_y a_x),
// w the gap's gradient by d (ManifoldPoint::w: n, or along the incident edge's normal for a
// point that slides along that edge). The point
// carries, on k along +w and on i along -w, the elastic normal force fE >= 0 of the pair's
// discrete gradient (the integrator adds the pair's correction that makes it exact) minus the
// damping fD = clamp(c dgN/dt, -fE, fE) (continuous as a point appears or leaves, no tension),
// and the tangential force fT of tangentialStep on the cap mu (fE - fD): Q = (fE - fD) G - fT T,
// whose work is exactly Q . z = fE dgN - fD dgN - fT dgT. With n, r held at their mid-step
// values, dQ/dz is G dA^T - T dfT^T, dA the derivative of fE - fD (fE by dgN: dfE, -kn/2 for
// the midpoint gap of an overlapping point): exact for the point's law at fixed geometry; the
// turning of n and r with the bodies is left out (the Jacobian is Newton's, not the residual).

struct PointGeometry
{
    P2 n;        //!< unit normal from i to k at mid-step
    P2 w;        //!< the gap's gradient by d [-] (n for a vertex or a disc)
    P2 ri, rk;   //!< contact point minus the centres of i and k at mid-step [m] (rk: any for a wall)
    bool wall = false;   //!< k does not move (z[3..5] are ignored)
};

struct PointStep
{
    double Q[6] = {0, 0, 0, 0, 0, 0};  //!< generalised forces (fx, fy, torque) on i, then on k
    double dQ[6][6] = {};              //!< dQ[r][c] = dQ_r/dz_c (filled when asked for)
    double G[6] = {0, 0, 0, 0, 0, 0};  //!< dgN/dz
    double T[6] = {0, 0, 0, 0, 0, 0};  //!< dgT/dz
    double dgN = 0.0, dgT = 0.0;       //!< relative normal, tangential displacement [m]
    double fE = 0.0;                   //!< elastic normal force [N]
    double fD = 0.0;                   //!< damping force [N] (fE - fD the compression)
    double dampingDissipated = 0.0;    //!< fD dgN [J] >= 0
    TangentialStep tangential;
};

//! The point over a step of dt [s] with increments z, elastic normal force fE [N] and its
//! derivative dfE by dgN [N/m], tangential history gT0 [m]; on the branch forced when
//! forced != nullptr. m.c is the point's damping coefficient.
PointStep pointStep(const PointGeometry& g, const ContactModel& m, double fE, double dfE,
                    double gT0, const double z[6], double dt, const TangentialBranch* forced,
                    bool withJacobian);

} // namespace dg
} // namespace dda
