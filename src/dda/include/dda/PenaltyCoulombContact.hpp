#pragma once
// The penalty / Coulomb contact law of ContactLaw.hpp, evaluated for one pair, and the
// accumulation of contact forces onto the discs. Shared by the integrators.

#include "dda/Contact.hpp"
#include "dda/ContactLaw.hpp"
#include "dda/World.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace dda {

//! Result of evaluating the law for one active contact over one step.
struct ContactLawResult
{
    double fN = 0.0;                  //!< normal force [N], compression positive (incl. damping)
    double fT = 0.0;                  //!< tangential force on i along t [N]
    double gT = 0.0;                  //!< new tangential elongation [m] (after return mapping)
    bool   slipping = false;          //!< Coulomb cap active
    double frictionDissipation = 0.0; //!< kt/2 (gT_trial^2 - gT^2) [J], >= 0: the energy the
                                      //!< return mapping takes from the spring (the budget's
                                      //!< work-consistent value is in ContactPass)
    double dampingCoefficient = 0.0;  //!< c = 2 zeta sqrt(kn m_eff) [N s/m]
};

//! Damping coefficient c = 2 zeta sqrt(kn m_eff) [N s/m] of ContactLaw.hpp; 0 without damping.
inline double dampingCoefficient(const ContactSettings& law, const ActiveModels& models, double mEff)
{
    return models.damping ? 2.0*law.normalDamping*std::sqrt(law.kn*mEff) : 0.0;
}

//! THE CONTACT LAW (ContactLaw.hpp), for one active contact over one step, with the pair's
//! damping coefficient c given (dampingCoefficient). Inline: the explicit integrator calls it
//! from its fused loop over the pair list.
//!   gN    gap at the end of the step [m] (< 0)
//!   gTold elongation at the start of the step [m]
//!   dgT   relative tangential displacement of the contact points over the step [m]
//!   vn    normal relative velocity (v_k - v_i).n used for damping [m/s]
inline ContactLawResult penaltyCoulomb(const ContactSettings& law, const ActiveModels& models,
                                       double gN, double gTold, double dgT, double vn, double c)
{
    ContactLawResult r;
    r.fN = -law.kn*gN;                                   // kn <-g_N>, g_N < 0 here
    if (models.damping)
    {
        r.dampingCoefficient = c;
        r.fN -= c*vn;                                    // f_D = -c dg_N/dt, vn = dg_N/dt
    }
    if (models.friction)
    {
        const double trial = gTold + dgT;
        const double cap = law.mu*std::max(r.fN, 0.0);   // |f_T| <= mu f_N
        // slip: return mapping, g_T rescaled onto the Coulomb cone. (Written as selects, not
        // an if: slip comes and goes at random in a packing, and a mispredicted branch at the
        // end of the pair's chain of dependent operations costs more than the division.)
        r.slipping = law.kt*std::abs(trial) > cap;
        const double onCone = std::copysign(cap/law.kt, trial);
        r.gT = r.slipping ? onCone : trial;
        r.frictionDissipation = r.slipping ? 0.5*law.kt*(trial*trial - r.gT*r.gT) : 0.0;
        r.fT = law.kt*r.gT;
    }
    return r;
}

//! The same law with the effective mass for damping given instead of c:
//!   mEff  effective mass for damping [kg] (contactEffectiveMass)
inline ContactLawResult evaluatePenaltyCoulomb(const ContactSettings& law, const ActiveModels& models,
                                               double gN, double gTold, double dgT, double vn,
                                               double mEff)
{
    return penaltyCoulomb(law, models, gN, gTold, dgT, vn, dampingCoefficient(law, models, mEff));
}

//! m_i m_k/(m_i + m_k) for two free discs; the free one's mass if the other is fixed or a
//! wall (k == nullptr).
double contactEffectiveMass(const Disc& i, const Disc* k);

//! Net force and torque on every disc [N], [N m].
struct DiscForces
{
    std::vector<double> fx, fy, torque;
    void resize(std::size_t n) { fx.assign(n, 0.0); fy.assign(n, 0.0); torque.assign(n, 0.0); }
};

//! forces = contact forces of world.contacts (from their stored fN, fT, n, lever arms)
//! + effective weight + external loads, summed in contact-key order (deterministic).
void accumulateForces(const World& world, DiscForces& forces);

//! The same for every body: discForces as above plus the reactions of the contacts with a
//! polygon; polygonForces the polygons' (contacts at their points, weights, external loads).
void accumulateForces(const World& world, DiscForces& discForces, DiscForces& polygonForces);

} // namespace dda
