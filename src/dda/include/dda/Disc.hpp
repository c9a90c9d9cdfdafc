#pragma once
// A rigid disc (physics.md, "Grain shape in a 2D model"). Plain data; the World owns
// them in a std::vector<Disc>, and a disc's index there is its id.
//
// Sign conventions: x to the right, y up, angles and angular velocities counter-clockwise
// positive. For particleShape cylinder, mass, inertia and forces are per metre of depth.

namespace dda {

struct Disc
{
    // --- state ------------------------------------------------------------------------
    double x     = 0.0;  //!< centre [m]
    double y     = 0.0;  //!< centre [m]
    double theta = 0.0;  //!< rotation angle [rad], ccw positive (accumulated, not wrapped)
    double vx    = 0.0;  //!< velocity [m/s]
    double vy    = 0.0;  //!< velocity [m/s]
    double omega = 0.0;  //!< angular velocity [rad/s], ccw positive

    // --- properties -------------------------------------------------------------------
    double d     = 0.0;     //!< diameter [m], > 0
    double rho   = 2650.0;  //!< density [kg/m^3], > 0
    bool   fixed = false;   //!< fixed discs never move (their velocity is ignored)
    //! A copy of a disc that another process advances (a halo disc of a decomposed scene):
    //! the explicit integrator kicks it with extFx, extFy, extTorque as its whole load (the
    //! owner's weight + loads + contact forces) and leaves it out of the energy budget: its
    //! kinetic energy, its work, and the dissipation of the pairs it is the first disc of.
    bool   halo  = false;

    // --- derived at set-up (World constructor) from ParticleShape ---------------------
    double mass    = 0.0;  //!< [kg] (sphere) or [kg/m] (cylinder); also stored for fixed discs
    double inertia = 0.0;  //!< about the centre [kg m^2] (or [kg m^2/m])
    double volume  = 0.0;  //!< [m^3] (sphere) or [m^2] (cylinder); for buoyancy

    // --- external loads (fluid forces, ...), held constant over a step ----------------
    double extFx     = 0.0;  //!< [N] (or [N/m])
    double extFy     = 0.0;  //!< [N] (or [N/m])
    double extTorque = 0.0;  //!< [N m] (or [N m/m]), ccw positive

    double radius() const { return 0.5*d; }  //!< [m]
};

} // namespace dda
