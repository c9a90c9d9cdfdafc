#pragma once
// Experimental fits of the Shields curve, for the Shields-diagram plots
// (physics.md, "Experimental Shields curve"). Each fit is coded in its own variable; a fit in
// D* or Re_p is put on Re* axes parametrically in d (shieldsFitPoint). Below Re* ~ 1 the
// fits disagree by a factor of several: plot them all, each labelled with shieldsFitSource.

namespace dda {

enum class ShieldsFit
{
    paphitis2001,           //!< in Re*; the default "experimental" curve
    soulsbyWhitehouse1997,  //!< in D*
    brownlie1981            //!< in Re_p = sqrt((s-1) g d) d/nu
};

//! Source for plot legends: "Paphitis (2001)", "Soulsby & Whitehouse (1997)", "Brownlie (1981)".
const char* shieldsFitSource(ShieldsFit fit);

//! Paphitis (2001) mean curve, valid 0.01 < Re* < 1e4:
//! theta_cr = 0.188/(1 + Re*) + 0.0475 (1 - 0.699 exp(-0.015 Re*)).
double paphitisTheta(double ReStar);

//! Soulsby & Whitehouse (1997): theta_cr = 0.30/(1 + 1.2 D*) + 0.055 (1 - exp(-0.020 D*)).
double soulsbyWhitehouseTheta(double Dstar);

//! Brownlie (1981): theta_cr = 0.22 Re_p^-0.6 + 0.06 10^(-7.7 Re_p^-0.6), Re_p > 0.
double brownlieTheta(double Rep);

//! Dimensionless grain size D* = d ((s-1) g/nu^2)^(1/3) [-]; d [m], s = rho_s/rho_f [-],
//! g [m/s^2], nu [m^2/s].
double dimensionlessGrainSize(double d, double s, double g, double nu);

//! Grain (Brownlie) Reynolds number Re_p = sqrt((s-1) g d) d/nu [-] (not Re*).
double grainReynolds(double d, double s, double g, double nu);

//! A point of a fit on the Shields diagram.
struct ShieldsPoint
{
    double ReStar;  //!< Re* = u*_cr d/nu [-]
    double theta;   //!< theta_cr [-]
    double uStar;   //!< u*_cr = sqrt(theta_cr (s-1) g d) [m/s]
};

//! The fit's threshold for a grain of diameter d [m]. Fits in D* or Re_p are explicit in d;
//! Paphitis, written in Re* = Re_p sqrt(theta_cr(Re*)), is solved for Re* by bisection.
ShieldsPoint shieldsFitPoint(ShieldsFit fit, double d, double s, double g, double nu);

} // namespace dda
