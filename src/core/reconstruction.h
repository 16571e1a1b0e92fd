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

   A gas pair that separates across a pressure ratio far beyond any
   resolved wave falls back to first-order states (expansion_fallback).
   Number-density SPH lets a particle's volume grow with its neighbours',
   whatever its pressure: a particle of low entropy among hotter ones in an
   expanding gas (a free expansion into vacuum) takes P* dV for its volume
   work, and the reconstructed states put P* near the pair's mean while the
   contact's velocity jump, which in first order brakes the separation and
   heats the particle, is gone (the flow is smooth).  Its energy then falls
   faster than adiabatically, its pressure with it, the ratio grows, and the
   particle's energy passes zero (measured, 2026-12-25: hot blocks of gas
   expanding into vacuum, 3D simple cubic and fcc and 2D square and
   hexagonal, all stop with a negative energy within 100-200 steps, the
   lowest particle's entropy falling from 0.9 to 0.02 of the median, while
   limiter none keeps it at 0.4).  The fallback ramps in with ln(P_high /
   P_low) from 1 to 3 (ratios 2.7 to 20) and with the separation speed
   over 1 % of the pair's sound speeds: in resolved waves neighbours differ
   by far less (Sod at N = 400: below 1.1 in the fan), and a compressing
   pair (a shock) never takes it.  The start-up jumps of Sod (10x), LAMMPS's
   shock tube (4x) and the paper's blast (1e5x) do: their L1(rho) moves by
   +0.4 %, +0.1 % and +0.6 %, the Sedov blasts' (a hot centre) by -2 % to
   +1.5 %; Fig. 3, Noh and Toro's 123 problem by under 0.1 %.  A start at ratio 7.4 left the 2D blocks' lowest entropy falling
   to 0.23 of its value after the start-up (the drain acts below the
   band, until the particle's neighbours are that much hotter); from 2.7 it
   stays above 0.74, and in 3D every particle's entropy rises.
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

// the weight of first-order states in a gas pair's contact (the header): 0 where the pair
// closes or its pressures are within 2.7x, 1 where it separates by more than 1 % of the sum of
// the sound speeds and the pressures differ by more than 20x; continuous in both
struct ExpansionFallback {
  double log_ratio_start = 1.0;         // ln(P_high / P_low) where the fallback starts
  double log_ratio_width = 2.0;         // and the width over which it reaches full weight
  double separation_fraction = 0.01;    // separation speed of full weight / (C_i + C_j)
};

inline double expansion_fallback(double p_i, double p_j, double separation, double sound_i,
                                 double sound_j, const ExpansionFallback &k = ExpansionFallback())
{
  if (!(separation > 0.0) || !(p_i > 0.0) || !(p_j > 0.0)) return 0.0;
  const double ratio = p_i > p_j ? p_i / p_j : p_j / p_i;
  const double start = std::exp(k.log_ratio_start);    // folded to a constant
  if (!(ratio > start)) return 0.0;
  const double sounds = sound_i + sound_j;
  const double gate = sounds > 0.0 ? std::min(1.0, separation / (k.separation_fraction * sounds))
                                   : 1.0;
  return gate * std::min(1.0, std::log(ratio / start) / k.log_ratio_width);
}

// q moved back towards the particle's own value by the weight of first-order states
[[gnu::always_inline]] inline double towards_first_order(double state, double own, double weight)
{
  return state + weight * (own - state);
}

}    // namespace RiemannSPH

#endif
