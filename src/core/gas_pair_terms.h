/* -*- c++ -*- ----------------------------------------------------------
   Riemann SPH plugin for LAMMPS: physics core (no LAMMPS dependencies).

   Pair rates of the contact-Riemann SPH equations for an ideal
   (strengthless) fluid, Parshikov & Medin (2002) eqs. (14)-(16):

     d rho_i/dt = -2 sum_j m_j rho_i / (rho_j h) (U_i^R - U*^R) W'        (14)
     d U_i/dt   =  2 sum_j m_j P* / (rho_j rho_i h) W' e_R                 (15)
     d E_i/dt   = -2 sum_j m_j P* / (rho_j rho_i h) (U_i^R - U*^R) W'      (16)

   with e_R = (r_j - r_i)/|r_j - r_i|, W' = dW/dphi <= 0 and (U*, P*) the
   contact solution.  For the neighbour j the axis is reversed (e_R -> -e_R,
   U^R -> -U^R, U*^R -> -U*^R), which gives the j terms below.  The factor 2
   of (14) is a parameter (the paper uses 1.75 for the blast wave).

   ContinuityForm::MEAN replaces (14) by the standard SPH continuity
   equation (6), d rho_i/dt = -sum_j m_j rho_i/(rho_j h) W' (U_i^R - U_j^R),
   which keeps the density consistent with the particle spacing through a
   shock (see doc/theory.md); momentum and energy keep the contact solution.
------------------------------------------------------------------------- */

#ifndef RIEMANN_SPH_CORE_GAS_PAIR_TERMS_H
#define RIEMANN_SPH_CORE_GAS_PAIR_TERMS_H

#include "riemann_acoustic.h"

namespace RiemannSPH {

// CONTACT: (14) with U*; MEAN: (6) with the pair means; CONTACT_TRANSPORT: (14) for
// particles that move with the mean of their contact velocities (pair_style ... transport
// contact: the pair terms are CONTACT's, the motion is the integrator's)
enum class ContinuityForm { CONTACT, MEAN, CONTACT_TRANSPORT };

struct GasParticle {
  double mass;
  double rho;
  double pressure;
  double impedance;     // rho C
  double velocity_r;    // U . e_R with e_R from i to j
};

struct GasPairTerms {
  double force_r;    // force on i along e_R (force on j is -force_r e_R), (15) times m_i
  double drho_i;     // contribution to d rho_i/dt, (14)
  double drho_j;     // contribution to d rho_j/dt
  double de_i;       // contribution to d E_i/dt, (16)
  double de_j;       // contribution to d E_j/dt
  ContactState contact;
};

// Pair terms for a given contact state (U*, P*) along e_R.  dw = W'(r/h)
// including the normalisation, h = pair smoothing length.  With the pair
// means as contact state, (U*, P*) = ((U_i + U_j)/2, (P_i + P_j)/2), these
// are the standard SPH equations (6)-(8).
template <ContinuityForm FORM = ContinuityForm::CONTACT>
inline GasPairTerms gas_pair_terms(const GasParticle &pi, const GasParticle &pj,
                                   const ContactState &star, double h, double dw,
                                   double continuity_factor = 2.0)
{
  const double dw_h = dw / h;
  const double inv_rho_i = 1.0 / pi.rho;
  const double inv_rho_j = 1.0 / pj.rho;
  const double rel_i = pi.velocity_r - star.velocity;    // U_i^R - U*^R
  const double rel_j = pj.velocity_r - star.velocity;    // -(U_j^R' - U*^R') in j's frame

  GasPairTerms t;
  t.contact = star;
  t.force_r = 2.0 * pi.mass * pj.mass * star.pressure * inv_rho_i * inv_rho_j * dw_h;
  if constexpr (FORM == ContinuityForm::MEAN) {
    const double half_factor = 0.5 * continuity_factor;    // (6) is (14) with U* -> mean U
    const double du = pi.velocity_r - pj.velocity_r;
    t.drho_i = -half_factor * pj.mass * pi.rho * inv_rho_j * dw_h * du;
    t.drho_j = -half_factor * pi.mass * pj.rho * inv_rho_i * dw_h * du;
  } else {
    t.drho_i = -continuity_factor * pj.mass * pi.rho * inv_rho_j * dw_h * rel_i;
    t.drho_j = continuity_factor * pi.mass * pj.rho * inv_rho_i * dw_h * rel_j;
  }
  t.de_i = -t.force_r * rel_i / pi.mass;
  t.de_j = t.force_r * rel_j / pj.mass;
  return t;
}

// The paper's pair terms (14)-(16) with the acoustic contact solution (10)-(11).
template <ContinuityForm FORM = ContinuityForm::CONTACT>
inline GasPairTerms gas_pair_terms(const GasParticle &pi, const GasParticle &pj, double h,
                                   double dw, double continuity_factor = 2.0)
{
  const ContactState star = acoustic_contact({pi.velocity_r, pi.pressure, pi.impedance},
                                             {pj.velocity_r, pj.pressure, pj.impedance});
  return gas_pair_terms<FORM>(pi, pj, star, h, dw, continuity_factor);
}

// Pair means: standard SPH, eqs. (6)-(8).
inline ContactState mean_contact(const GasParticle &pi, const GasParticle &pj)
{
  return {0.5 * (pi.velocity_r + pj.velocity_r), 0.5 * (pi.pressure + pj.pressure)};
}

}    // namespace RiemannSPH

#endif
