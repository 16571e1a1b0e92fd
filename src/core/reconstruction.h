/* -*- c++ -*- ----------------------------------------------------------
   Riemann SPH plugin for LAMMPS: physics core (no LAMMPS dependencies).

   Limited linear (MUSCL) reconstruction of a pair's left and right states
   at the contact point (the pair midpoint), for second-order contact
   states (van Leer, J. Comput. Phys. 32 (1979) 101; pairwise SPH forms:
   Inutsuka, J. Comput. Phys. 179 (2002) 238; Spheral GSPH; SPHinXsys
   muscl_reconstruction.hpp).

   For a pair i -> j with separation dr = r_j - r_i and a field q with
   per-particle gradients grad q_i, grad q_j:
     Delta = q_j - q_i                        (the difference across the pair)
     delta_i = grad q_i . dr                  (i's central estimate of it)
     a_i = 2 delta_i - Delta                  (i's backward difference: the central
                                               estimate is the mean of the two)
     q_i^R = q_i + psi(a_i / Delta) Delta / 2              (left state)
   and j alike with its forward difference a_j = 2 grad q_j . dr - Delta:
     q_j^L = q_j - psi(a_j / Delta) Delta / 2              (right state)
   This is van Leer's MUSCL with the two one-sided differences of each
   particle (the backward one taken from the gradient, as the limiter of
   Iwasaki & Inutsuka, MNRAS 418 (2011) 1668), limited by a TVD limiter
   psi(r) (Sweby, SIAM J. Numer. Anal. 21 (1984) 995):
   psi(1) = 1 (a linear field is reconstructed exactly: both states are the
   midpoint value), psi(r <= 0) = 0 (at a step, a_i = 0, and at an extremum
   the state stays first order), 0 <= psi <= 2 (each state stays between
   q_i and q_j).

   A field that must stay above a floor (density > 0, pressure above the
   equation of state's floor) is reconstructed with a positivity bound on
   top (positive_pair_states): the linear profile of each particle must stay
   above the floor at the contact point and at its mirror image through the
   particle, |q_i^R - q_i| <= q_i - floor.  This is the cell-minimum bound of
   positivity-preserving limiters (Zhang & Shu, J. Comput. Phys. 229 (2010)
   8918; Barth & Jespersen, AIAA 89-0366 (1989) bound the profile by the
   neighbours' values) applied to the pair: a finite volume sees both faces
   of a cell, whose face values average to the cell value, so a positive
   cell average and a TVD limiter keep both positive; a particle at a free
   surface has no neighbour beyond it, its gradient is one-sided, its
   backward difference a_i equals Delta and the TVD limiter returns the full
   slope towards the neighbour (at the edge of a gas in vacuum that state is
   the pair mean, ten or more times the particle's own pressure, and its
   contact work drains the particle's energy below zero).  In smooth flow
   and at shocks, where the TVD limiter already takes the slope to zero, the
   bound is inactive.
------------------------------------------------------------------------- */

#ifndef RIEMANN_SPH_CORE_RECONSTRUCTION_H
#define RIEMANN_SPH_CORE_RECONSTRUCTION_H

#include <algorithm>
#include <cmath>

namespace RiemannSPH {

// NONE: first order (the particle values, the paper's scheme); UNLIMITED: the
// unlimited linear extrapolation (for tests of smooth fields only)
enum class Limiter { NONE, MINMOD, VAN_LEER, MC, UNLIMITED };

// psi(r) of the limiter for the ratio r of the gradient-projected difference
// to the pair difference
[[gnu::always_inline]] inline double limiter_function(Limiter limiter, double r)
{
  switch (limiter) {
    case Limiter::NONE:
      return 0.0;
    case Limiter::MINMOD:
      return std::max(0.0, std::min(1.0, r));
    case Limiter::VAN_LEER:
      return r > 0.0 ? 2.0 * r / (1.0 + r) : 0.0;
    case Limiter::MC:
      return std::max(0.0, std::min({2.0 * r, 0.5 * (1.0 + r), 2.0}));
    case Limiter::UNLIMITED:
      return r;
  }
  return 0.0;
}

// The limited half-step change psi(r) Delta / 2 that takes a particle's value to the
// contact point, r = a / Delta with a = 2 delta - Delta its backward difference (Delta = 0:
// no change).  delta = grad q . dr of that particle, Delta = q_j - q_i with the same
// orientation.  Where a and Delta have one sign (r > 0) each limiter's psi(r) Delta / 2
// is written in a and Delta without the ratio r: minmod's the one of a / 2 and Delta / 2
// nearer 0, van Leer's a Delta / (a + Delta), MC's the smallest in size of a, (a + Delta)
// / 4 and Delta; the same values as limiter_function (to round-off) with one division
// (van Leer) or none where r takes two (the pair loop calls this four times per pair).
[[gnu::always_inline]] inline double limited_half_slope(Limiter limiter, double delta,
                                                        double pair_difference)
{
  if (limiter == Limiter::UNLIMITED) return 0.5 * delta;
  const double backward = 2.0 * delta - pair_difference;
  if (limiter == Limiter::NONE || !(backward * pair_difference > 0.0)) return 0.0;
  switch (limiter) {
    case Limiter::MINMOD:
      return 0.5 * (std::fabs(backward) < std::fabs(pair_difference) ? backward : pair_difference);
    case Limiter::VAN_LEER:
      return backward * pair_difference / (backward + pair_difference);
    case Limiter::MC: {
      const double size =
          std::min({std::fabs(backward), 0.25 * std::fabs(backward + pair_difference),
                    std::fabs(pair_difference)});
      return pair_difference > 0.0 ? size : -size;
    }
    default:
      return 0.5 * limiter_function(limiter, backward / pair_difference) * pair_difference;
  }
}

struct PairStates {
  double left;     // q_i^R, on i's side of the contact
  double right;    // q_j^L, on j's side
};

// q_i^R and q_j^L of a pair (see the header)
[[gnu::always_inline]] inline PairStates reconstruct_pair(Limiter limiter, double qi, double qj,
                                                          double delta_i, double delta_j)
{
  const double difference = qj - qi;
  return {qi + limited_half_slope(limiter, delta_i, difference),
          qj - limited_half_slope(limiter, delta_j, difference)};
}

// The half-step change s of a particle clamped to |s| <= q - floor (0 where q is at or
// below the floor): the linear profile stays above the floor at the contact point and at
// its mirror image through the particle (see the header)
[[gnu::always_inline]] inline double positivity_bounded(double half_step, double q, double floor)
{
  const double room = q - floor;
  if (!(room > 0.0)) return 0.0;
  return std::max(-room, std::min(room, half_step));
}

// q_i^R and q_j^L of a pair for a field bounded below by floor_i and floor_j (density:
// 0; pressure: the equation of state's floor), the TVD states of reconstruct_pair within
// the positivity bound of the header
[[gnu::always_inline]] inline PairStates positive_pair_states(Limiter limiter, double qi, double qj,
                                                              double delta_i, double delta_j,
                                                              double floor_i, double floor_j)
{
  const double difference = qj - qi;
  return {qi + positivity_bounded(limited_half_slope(limiter, delta_i, difference), qi, floor_i),
          qj - positivity_bounded(limited_half_slope(limiter, delta_j, difference), qj, floor_j)};
}

}    // namespace RiemannSPH

#endif
