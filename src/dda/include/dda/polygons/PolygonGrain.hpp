#pragma once
// The single-grain threshold of an angular grain: the experiment of
// SingleGrainThreshold.hpp (paper 7.1, Fig. 1) with grain 3 a convex polygon, run by
// SingleGrainThreshold's polygon constructor (defined in libdda_polygons: its set-up asks the
// polygon narrow phase, libccd).
//
// Set-up, for an equivalent diameter d (flow along +x, bed normal +y, gravity along -y):
//   grains 1 and 2: fixed discs of diameter d at (-d/2, 0) and (+d/2, 0) (they touch);
//   grain 3: a polygon of the area of the disc of diameter d, A = pi d^2/4, so that its
//   equivalent diameter d_eq = sqrt(4 A/pi) = d is the d of the sphere rule of PolygonBody.hpp
//   (sphere: V = pi d^3/6, the sphere of the same cross-section). Shapes (PolygonGrainShape):
//     regular n-gon, a face down (horizontal), circumradius R: A = (n/2) R^2 sin(2 pi/n);
//     rectangle of aspect ratio a = width/height (the width along the flow), h = d sqrt(pi/(4a)).
//   Grain 3 sits at x = 0 (the shapes are symmetric about the y axis) at the height where its
//   contact forces carry its submerged weight W exactly (bisection on y, the penalty overlap
//   included), so the run starts at equilibrium, as the disc experiment does.
//
// Fluid forces: Ling's drag and lift of a sphere of diameter d_eq (LingFluidForces.hpp,
// GrainFluidForces.hpp: the same unit conventions, a cylinder carries the sphere's force per
// unit volume), sampled at z = d_eq/2, acting at the centroid, no torque (paper 5). The
// polygon's own exposure, drag coefficient and lift of a non-round body are not modelled: what
// changes against the disc is the geometry of the pocket and the contact (pivot, friction).
// theta = rho_f u*^2/((rho_s - rho_f) g d_eq).
//
// Runs and searches: SingleGrainThreshold's (the same settings, runs and bisection: ramp over
// rampTime t_g, window t_g, motion when the centroid moves more than motionTolerance d; the
// bisection in log u* from theta 0.3x .. 3x of an estimate). The mode at motion: lifting (no
// contact), rolling (|rotation| d/2 > displacement/2: tipping over the downstream grain),
// sliding otherwise. Integrator explicit (ExplicitIntegrator) or energyConsistent
// (EnergyConsistentIntegrator).
//
// Statics estimate (tippingTheta): at the threshold of tipping over the downstream grain, the
// upstream contact has unloaded and the whole load passes through the downstream contact point
// P; moments about P of W, F_l (at the centroid G) and F_d give
//     F_l + F_d tan(beta) = W,   tan(beta) = (y_G - y_P)/(x_P - x_G),
// the disc rule with the compacity angle 60 deg replaced by beta, the angle of the line P -> G
// (LingCriterion.hpp with compacityAngle = beta). For a square face down on two discs the
// corners rest on the discs: x_P - x_G = y_G - y_P = s/2 (s the side), beta = 45 deg, so
// F_l + F_d = W. The estimate holds when friction keeps P from slipping: the contact force at
// P, (-F_d, W - F_l), must lie in the friction cone about the contact normal n_P;
// tippingFriction() is the mu it needs, |F.t|/|F.n|. Below it the grain slides over the
// downstream grain at a lower shear. (SingleGrainThreshold::tippingTheta, tippingFriction,
// tippingAngle.)

#include "dda/PolygonBody.hpp"
#include "dda/SingleGrainThreshold.hpp"

#include <string>

namespace dda {

struct PolygonGrainShape
{
    enum class Kind { regular, rectangle };
    Kind   kind = Kind::regular;
    int    sides = 6;            //!< regular: n >= 3
    double aspectRatio = 2.0;    //!< rectangle: width/height [-], > 0
};

//! "regular n-gon (n = 6)" / "rectangle (aspect ratio 2)"
std::string describe(const PolygonGrainShape& shape);

//! The grain polygon of equivalent diameter dEq [m] (A = pi dEq^2/4), centroid (x, y),
//! oriented as described above. Throws dda::Error for sides < 3, aspectRatio <= 0, dEq <= 0.
PolygonBody makeGrainPolygon(const PolygonGrainShape& shape, double dEq, double x, double y,
                             double rho, bool fixed);

} // namespace dda
