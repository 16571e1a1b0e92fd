/* -*- c++ -*- ----------------------------------------------------------
   Riemann SPH plugin for LAMMPS: physics core (no LAMMPS dependencies).

   Entropy-weighted particle volumes for the summed density of method
   muscl (pair_style sph/riemann ... volume entropy; doc/theory.md
   section 15).  The number density rho_i = m_i sum_j W_ij gives each
   particle the volume 1/sum_j W_ij of its neighbours' spacing; at a contact
   discontinuity between particles of unequal masses (equal pressures,
   unequal spacings) the particles next to it take in the other side's
   spacing and keep a density spike and dip.  Hopkins's general form
   (MNRAS 428 (2013) 2840, eqs. (7)-(13)) weights each neighbour by a
   per-particle x:
     rho_i = m_i sum_j (x_j / x_i) W_ij,
   and with the pressure-entropy weight x = m A^(1/gamma) (A = P / rho^gamma,
   the particle's entropy function) the ratio x_j / x_i is the ratio of the
   two particles' volumes at a common pressure: at a contact the sum counts
   each neighbour by its own volume.  Where the pressure jumps (a shock, a
   diaphragm at the start) the entropy weights are not the volume ratio,
   and a particle next to a much colder one would take its density from the
   weights alone (DISPH's start-up spikes; Saitoh & Makino, ApJ 768 (2013)
   44), so the pair's weight is blended back to the number density's 1 by
   the pressure step against the softer side's stiffness,
     phi = (|P_i - P_j| / (|P_i - P_j| + kappa min(rho_i C_i^2, rho_j C_j^2)))^2,
     w_ij = (1 - phi) q + phi,   q = min(q_max, max(1/q_max, x_j / x_i)),
   (phi = 0 at a contact, 1 for a step far above the stiffness and for any
   step into cold gas) and the ratio is bounded by q_max.  The pair force
   and the work shares that conserve energy with this volume are those of
   gas_pair_terms.h with V_i^2 w_ij and V_j^2 w_ji in place of V_i^2 and
   V_j^2 (w_ii = 1).
------------------------------------------------------------------------- */

#ifndef RIEMANN_SPH_CORE_VOLUME_WEIGHTS_H
#define RIEMANN_SPH_CORE_VOLUME_WEIGHTS_H

#include <algorithm>
#include <cmath>

namespace RiemannSPH {

// a particle as its neighbours' summed densities weight it
struct WeightedParticle {
  double x;            // m A^(1/gamma); 0: not weighted (not an ideal gas, or A unset)
  double pressure;     // P of its last density
  double stiffness;    // rho C^2 of its last density (gamma P for an ideal gas)
};

// the blend's stiffness share kappa and the ratio bound q_max (measured, theory section 15)
constexpr double volume_weight_kappa = 0.1;
constexpr double volume_weight_ratio_max = 4.0;

// the weights of a pair: of j in i's summed density and of i in j's (1 where either particle
// is not weighted); the blend phi is the pair's, computed once
struct PairVolumeWeights {
  double of_j_in_i, of_i_in_j;
};

inline PairVolumeWeights volume_weights(const WeightedParticle &i, const WeightedParticle &j)
{
  if (!(i.x > 0.0) || !(j.x > 0.0)) return {1.0, 1.0};
  auto bounded = [](double q) {
    return std::min(volume_weight_ratio_max, std::max(1.0 / volume_weight_ratio_max, q));
  };
  const double step = std::fabs(i.pressure - j.pressure);
  const double sum = step + volume_weight_kappa * std::min(i.stiffness, j.stiffness);
  double phi = sum > 0.0 ? step / sum : 0.0;
  phi *= phi;
  return {(1.0 - phi) * bounded(j.x / i.x) + phi, (1.0 - phi) * bounded(i.x / j.x) + phi};
}

// the weight of j in i's summed density
inline double volume_weight(const WeightedParticle &i, const WeightedParticle &j)
{
  return volume_weights(i, j).of_j_in_i;
}

// the entropy weight of an ideal gas: x = m A^(1/gamma), A = (gamma - 1) e / rho^(gamma - 1)
inline double entropy_function(double gamma, double rho, double e)
{
  return (gamma - 1.0) * e / std::pow(rho, gamma - 1.0);
}

// dA/dE at fixed density, (gamma - 1) / rho^(gamma - 1): the entropy rate of an energy rate
inline double entropy_per_energy(double gamma, double rho)
{
  return (gamma - 1.0) / std::pow(rho, gamma - 1.0);
}

// the weight state of a particle from its entropy function A, its density and energy
inline WeightedParticle weighted_particle(double mass, double gamma, double entropy, double rho,
                                          double e)
{
  if (!(entropy > 0.0)) return {0.0, 0.0, 0.0};
  const double pressure = (gamma - 1.0) * rho * e;
  return {mass * std::pow(entropy, 1.0 / gamma), pressure, gamma * pressure};
}

}    // namespace RiemannSPH

#endif
