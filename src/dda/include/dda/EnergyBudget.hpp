#pragma once
// The energy budget of a World.
//
//   total = kinetic + gravitational + elastic + dissipatedFriction + dissipatedDamping
//           - externalWork
//
// is conserved in exact arithmetic. State terms (kinetic, gravitational, elastic) are
// evaluated at the end of each step; the cumulative terms are accumulated by the integrator
// over each step, as the work the contact forces do over the step (the average of their
// start- and end-of-step values times the step's relative displacement: the work of velocity
// Verlet; an implicit midpoint scheme uses its mid-step force instead) less what the springs
// store:
//   dissipatedFriction += sum over contacts of (f_T,n + f_T,n+1)/2 dg_T - kt/2 (g_T,n+1^2 - g_T,n^2)
//                         (+ kt/2 g_T^2 of contacts that opened)                (~ slip work >= 0)
//   dissipatedDamping  += sum over contacts of -(f_D,n + f_D,n+1)/2 (g_N,n+1 - g_N,n)
//                         (~ c (dg_N/dt)^2 dt >= 0), plus the energy-consistent step's
//                         high-frequency dissipation when it is asked for (DiscreteGradient.hpp,
//                         highFrequencyStep: chi/2 kn (o_n+1 - o_n)(g_N,n+1 - g_N,n) >= 0), of
//                         which dissipatedHighFrequency says how much (not a term of total)
//   externalWork       += sum over free discs of F_ext . (x_{n+1} - x_n)
//                         + T_ext (theta_{n+1} - theta_n)  (loads constant over the step)
// Gravitational energy is the potential of the effective weight (m - rho_f V) g (buoyancy
// included when the World has a fluid): -(m - rho_f V) (g_x x + g_y y), free discs only.
// All energies in [J] (cylinder: [J/m]).

namespace dda {

struct EnergyBudget
{
    double kinetic            = 0.0;  //!< sum 1/2 m |v|^2 + 1/2 I omega^2 over free discs
    double gravitational      = 0.0;  //!< potential of the effective weight (see above)
    double elasticNormal      = 0.0;  //!< sum kn/2 g_N^2 over active contacts
    double elasticTangential  = 0.0;  //!< sum kt/2 g_T^2 over active contacts
    double dissipatedFriction = 0.0;  //!< cumulative, >= 0
    double dissipatedDamping  = 0.0;  //!< cumulative, >= 0
    double externalWork       = 0.0;  //!< cumulative work of the external loads
    //! cumulative, >= 0: the numerical part of dissipatedDamping (already in it), since the
    //! World was built or its accumulators reset (a restart file does not keep it)
    double dissipatedHighFrequency = 0.0;

    double elastic() const { return elasticNormal + elasticTangential; }
    double total() const
    {
        return kinetic + gravitational + elastic() + dissipatedFriction + dissipatedDamping
             - externalWork;
    }
};

} // namespace dda
