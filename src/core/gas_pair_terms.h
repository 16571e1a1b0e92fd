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

#include <algorithm>
#include <cmath>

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

// The density rates of a pair into T: (14) with the contact velocity U* (CONTACT), or (6)
// with the pair means (MEAN); dw_h = W'/h.  The pair terms of both work forms use them.
// (inv_rho_i, inv_rho_j: 1/rho of both, which the callers need too)
template <ContinuityForm FORM = ContinuityForm::CONTACT>
inline void set_density_rates(const GasParticle &pi, const GasParticle &pj,
                              const ContactState &star, double dw_h, double continuity_factor,
                              double inv_rho_i, double inv_rho_j, GasPairTerms &t)
{
  if constexpr (FORM == ContinuityForm::MEAN) {
    const double half_factor = 0.5 * continuity_factor;    // (6) is (14) with U* -> mean U
    const double du = pi.velocity_r - pj.velocity_r;
    t.drho_i = -half_factor * pj.mass * pi.rho * inv_rho_j * dw_h * du;
    t.drho_j = -half_factor * pi.mass * pj.rho * inv_rho_i * dw_h * du;
  } else {
    t.drho_i =
        -continuity_factor * pj.mass * pi.rho * inv_rho_j * dw_h * (pi.velocity_r - star.velocity);
    t.drho_j =
        continuity_factor * pi.mass * pj.rho * inv_rho_i * dw_h * (pj.velocity_r - star.velocity);
  }
}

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
  const double rel_i = pi.velocity_r - star.velocity;    // U_i^R - U*^R
  const double rel_j = pj.velocity_r - star.velocity;    // -(U_j^R' - U*^R') in j's frame

  GasPairTerms t;
  t.contact = star;
  const double inv_rho_i = 1.0 / pi.rho;
  const double inv_rho_j = 1.0 / pj.rho;
  t.force_r = 2.0 * pi.mass * pj.mass * star.pressure * inv_rho_i * inv_rho_j * dw_h;
  set_density_rates<FORM>(pi, pj, star, dw_h, continuity_factor, inv_rho_i, inv_rho_j, t);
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

/* ----------------------------------------------------------------------
   Method muscl's pair work for fluids (pair_style ... work volume; our
   extension, doc/theory.md section 15).  Its density is the number-density
   sum rho_i = m_i sum_j W_ij, so a particle's volume V_i = m_i / rho_i
   changes at the rate of the particles' own motion,
     m_i d e_i/dt |reversible = P_i V_i^2 sum_j (U_i^R - U_j^R) (-W'/h),
   and the momentum equation of that density (the Lagrangian one of
   number-density SPH: Hopkins, MNRAS 428 (2013) 2840, his general form with
   unit particle weights; Saitoh & Makino, ApJ 768 (2013) 44; with a Riemann
   solver in it: Yuasa & Mori, arXiv:2312.03224) is
     m_i d U_i/dt = sum_j (P_i V_i^2 + P_j V_j^2) W'/h e_R.
   Here the pair pressure is the contact solution P*:
     force_r = P* (V_i^2 + V_j^2) W'/h,
   which on one lattice (V_i = V_j) is the paper's 2 m_i m_j P* / (rho_i
   rho_j) W'/h = 2 P* V_i V_j W'/h of (15).  Its work on the pair's relative motion,
   -force_r (U_i - U_j), is shared as
     m_i d E_i/dt = -force_r (U_i - U_s),  m_j d E_j/dt = force_r (U_j - U_s)
   (total energy conserved for any U_s), with U_s between
     U_v = theta_j U_i + theta_i U_j,  theta_i = V_i^2 / (V_i^2 + V_j^2),
   where each particle's energy changes by P* times its own volume change
   (the share that follows the summed density), and the contact velocity
   U* of the paper's (16), where each particle's energy changes by the
   contact's energy flux P* U* (Godunov's flux, Inutsuka, J. Comput. Phys.
   179 (2002) 238): U_s = U_v + phi (U* - U_v).  The flux part moves energy
   between particles that have not moved yet (the two sides of a pressure
   step at rest: F (U* - U_v)), which the summed volume cannot follow: at a
   contact discontinuity it heats the light side and cools the dense one
   by tens of per cent in entropy (doc/validation.md section 0).  But a
   particle swept by a wave much stronger than its own stiffness (a blast's
   first step, a shock into cold gas) gets its shock heating only through
   that flux: its own volume share is P* dV with P* far above its pressure,
   and in an expanding pair that would drain its energy below zero.  So
     phi = (|P_i - P_j| / (|P_i - P_j| + min(rho_i C_i^2, rho_j C_j^2)))^2,
   the strength of the pair's pressure step against the softer side's
   stiffness, squared: 0 at a contact (equal pressures) and for the weak
   waves of smooth flow (second order in the step), 1 where the step
   dwarfs the stiffness (a cold gas: C = 0).  The force takes the same
   weight, force_r = P* ((1 - phi) (V_i^2 + V_j^2) + phi 2 V_i V_j) W'/h, so
   that a strong step gets the paper's pair terms (15)-(16) whole: across a
   strong shock into cold gas (V_j = 4 V_i) the number-density force is 2x
   the paper's and pushes the cold particles ahead of the shock (measured:
   the Noh and Sedov fronts run ahead, doc/theory.md section 15).
------------------------------------------------------------------------- */

// phi of the header: the share of the contact flux in a gas pair's work
// (the softer side's rho C^2 = Z^2 / rho found by comparing Z_i^2 rho_j with Z_j^2 rho_i,
// and step / (step + Z^2 / rho) taken as step rho / (step rho + Z^2): one division, not three)
inline double contact_flux_weight(const GasParticle &pi, const GasParticle &pj)
{
  const double step = std::fabs(pi.pressure - pj.pressure);
  const double zi2 = pi.impedance * pi.impedance, zj2 = pj.impedance * pj.impedance;
  const bool i_softer = zi2 * pj.rho <= zj2 * pi.rho;
  const double scaled_step = step * (i_softer ? pi.rho : pj.rho);
  const double sum = scaled_step + (i_softer ? zi2 : zj2);
  if (!(sum > 0.0)) return 0.0;
  const double strength = scaled_step / sum;
  return strength * strength;
}

// The pair terms of work volume (the header): force and energy shares as above, the
// density rates of set_density_rates<FORM> (method muscl sums its density instead)
// (volume entropy, core/volume_weights.h: w_ij the weight of j in i's summed density and w_ji
// that of i in j's; V_i^2 w_ij and V_j^2 w_ji take the place of V_i^2 and V_j^2)
template <ContinuityForm FORM = ContinuityForm::MEAN>
inline GasPairTerms volume_gas_pair_terms(const GasParticle &pi, const GasParticle &pj,
                                          const ContactState &star, double h, double dw,
                                          double continuity_factor = 2.0, double w_ij = 1.0,
                                          double w_ji = 1.0)
{
  GasPairTerms t;
  t.contact = star;
  const double inv_rho_i = 1.0 / pi.rho, inv_rho_j = 1.0 / pj.rho, dw_h = dw / h;
  set_density_rates<FORM>(pi, pj, star, dw_h, continuity_factor, inv_rho_i, inv_rho_j, t);
  const double vi = pi.mass * inv_rho_i, vj = pj.mass * inv_rho_j;
  const double vi2 = vi * vi * w_ij, vj2 = vj * vj * w_ji;
  const double phi = contact_flux_weight(pi, pj);
  t.force_r = star.pressure * ((1.0 - phi) * (vi2 + vj2) + phi * 2.0 * vi * vj) * dw_h;
  const double theta_i = vi2 / (vi2 + vj2);
  const double u_volume = (1.0 - theta_i) * pi.velocity_r + theta_i * pj.velocity_r;
  const double u_split = u_volume + phi * (star.velocity - u_volume);
  t.de_i = -t.force_r * (pi.velocity_r - u_split) / pi.mass;
  t.de_j = t.force_r * (pj.velocity_r - u_split) / pj.mass;
  return t;
}

}    // namespace RiemannSPH

#endif
