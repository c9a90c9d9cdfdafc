#pragma once
// How the friction velocity varies over a bedform under the upstream u*_0 (LandformThreshold.hpp,
// "The prescribed shear"). The library's profiles implement it (uniform, crestSpeedUp,
// wallShear); a user's profile derives from it and is set in PrescribedShear::law, which then
// replaces PrescribedShear::profile for every exposed grain of every run.

namespace dda {

//! Where a grain sits on the heap
struct ShearPoint
{
    double x = 0.0;     //!< its centre from the crest along the flow [m]; x > 0: the lee face
    double zeta = 0.0;  //!< its height, 0 toe .. 1 crest [-] (centres; not clipped)
    double d = 0.0;     //!< its diameter [m]
};

class ShearProfileLaw
{
public:
    virtual ~ShearProfileLaw() = default;

    //! The profile's name in tables and messages
    virtual const char* name() const = 0;

    //! The friction velocity [m/s] of a grain at p under the upstream uStar0 [m/s, >= 0], with
    //! leeFactor [-] applied on the lee face (x > 0); negative where the near-bed flow runs
    //! upstream (the drag then points upstream).
    virtual double uStar(double uStar0, const ShearPoint& p, double leeFactor) const = 0;

    //! The largest |u*|/u*_0 [-] on the heap (theta_max of the tables)
    virtual double largestFactor(double leeFactor) const = 0;
};

} // namespace dda
