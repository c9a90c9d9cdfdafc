#pragma once
// Settings of the penalty / Coulomb contact law (physics.md, "Contact"; paper section 4).
//
// For a contact between body i and body k (a disc or a wall) with unit normal n from i to k,
// tangent t = (-n_y, n_x), gap g_N (negative = overlap) and tangential spring elongation g_T:
//
//   normal    f_N = kn <-g_N> + f_D           compression positive, pushes i along -n, k along +n
//   damping   f_D = -c dg_N/dt,  c = 2 zeta sqrt(kn m_eff)    (only while in contact, g_N < 0)
//             m_eff = m_i m_k/(m_i + m_k) for two free discs, the free disc's mass for a wall
//             or a fixed disc. For this linear spring-dashpot the coefficient of restitution is
//                 e = exp(-pi zeta / sqrt(1 - zeta^2))
//             (contact ends when g_N returns to 0; f_D may then make f_N slightly tensile,
//             as in Cundall & Strack's model; the Coulomb cap below uses max(f_N, 0)).
//   tangent   f_T = kt g_T                    force on i along +t (on k along -t)
//             g_T accumulates the relative tangential displacement of the contact points,
//             dg_T = [(v_k - v_i).t - (l_i omega_i + l_k omega_k)] dt, with l the lever arms
//             (centre to contact point). Stored as a scalar along t, so it turns with the
//             tangent plane as the pair rolls.
//   Coulomb   |f_T| <= mu max(f_N, 0); when exceeded (slip) g_T is rescaled (return mapping)
//             so that kt |g_T| = mu max(f_N, 0). The energy kt/2 (g_T,trial^2 - g_T^2) >= 0
//             removed by the rescaling is the friction dissipation.
//
// Absent parts cost nothing: tangential work is done only when kt > 0 and mu > 0, damping
// only when normalDamping > 0.

#include <cmath>

namespace dda {

struct ContactSettings
{
    double kn = 1.0e7;          //!< normal penalty stiffness [N/m] (cylinder: [N/m per m]), > 0
    double kt = 1.0e7;          //!< tangential spring stiffness [N/m], >= 0
    double mu = 0.5;            //!< Coulomb friction coefficient [-], >= 0
    double normalDamping = 0.0; //!< damping ratio zeta of the normal spring [-], in [0, 1); 0 = elastic

    bool hasFriction() const { return kt > 0.0 && mu > 0.0; }
    bool hasDamping()  const { return normalDamping > 0.0; }
};

//! Coefficient of restitution of a linear spring-dashpot with damping ratio zeta in [0, 1).
inline double restitutionFromDamping(double zeta)
{
    return std::exp(-3.14159265358979323846*zeta/std::sqrt(1.0 - zeta*zeta));
}

//! Inverse of restitutionFromDamping, for e in (0, 1].
inline double dampingFromRestitution(double e)
{
    const double l = std::log(e);
    return -l/std::sqrt(3.14159265358979323846*3.14159265358979323846 + l*l);
}

} // namespace dda
