/* -*- c++ -*- ----------------------------------------------------------
   Riemann SPH plugin for LAMMPS: physics core (no LAMMPS dependencies).

   How far each particle reaches, for size-based neighbour lists (the
   mechanism of LAMMPS's granular and finite-size pair styles: a pair is
   listed when r < R_i + R_j + skin).  Particles i and j interact while
   r < 2 h_ij with h_ij = eta (D_i + D_j) / 2, eqs. (47)-(48): the pair's
   support is the sum of the two half-supports s = eta D (kernel support
   2, one half each), so a list
   built with R = s finds every interacting pair of that moment, and each
   pair pays for its own particles' sizes, not for the largest particle of
   the scene.

   Between list builds the particles change size (a rarefaction grows
   them, eq. (B.1): D = (m / rho)^(1/d)).  The list is built with an
   allowance, R = (1 + a) s, and a rebuild is asked for one step before a
   particle could outgrow it: when its half-support, grown by the larger of
   half the allowance and twice the growth its strain rate predicts for
   the next step, would pass R and the slack the skin leaves it (where the
   density is summed rather than integrated, the growth of the last step
   predicts it as well).  A
   particle that still outgrows R by more than the skin's slack within a
   step has its kernel held to that reach for the step (held_diameter).

   The list's bins and the ghost shell are sized by one cutoff for all,
   2 eta D_max g (g: pair_style growth): room for the largest particle to
   grow by g.  One step before some particle could pass it (its diameter
   grown by the same margin as above), the cutoff is enlarged to give the
   largest particle that room again, so that a rarefaction to near vacuum
   runs in one run.
------------------------------------------------------------------------- */

#ifndef RIEMANN_SPH_CORE_NEIGHBOUR_REACH_H
#define RIEMANN_SPH_CORE_NEIGHBOUR_REACH_H

#include "kernel.h"

#include <algorithm>

namespace RiemannSPH {

// relative room for growth between list builds: R = (1 + a) s
constexpr double list_allowance = 0.1;
// at a run's setup, R = 2 s: the density sums of the setup may still lower the density of
// particles at free surfaces and corners (to 1/2, 1/4, 1/8 in 1D, 2D, 3D before they outgrow
// it); the list is rebuilt with R = (1 + a) s at the first step
constexpr double setup_list_factor = 2.0;

// half of the pair support 2 h_ij of (47)-(48): s_i + s_j = kernel_support eta (D_i + D_j)/2
inline double half_support(double smoothing, double diameter)
{
  return 0.5 * kernel_support * smoothing * diameter;
}

// the radius a particle is listed with: its half-support and the allowance
inline double list_radius(double half_support_now)
{
  return (1.0 + list_allowance) * half_support_now;
}

// relative growth of the diameter in one step dt of a particle whose density changes at
// d rho/dt (B.1): D ~ rho^(-1/d), so dD/D = -(1/d) d rho / rho; 0 while it is compressed
inline double predicted_growth(int dimension, double rho, double drho, double dt)
{
  return std::max(0.0, -drho / rho * dt / dimension);
}

// the list should be rebuilt before the next step: the half-support, grown by the larger of
// half the allowance and twice the predicted growth of one step, would pass the listed radius
// and the slack the skin will leave the particle then (list_slack of its displacement at the
// next force call; 0 where unknown)
inline bool list_rebuild_needed(double half_support_now, double listed_radius, double growth,
                                double slack = 0.0)
{
  const double margin = std::max(0.5 * list_allowance, 2.0 * growth);
  return half_support_now * (1.0 + margin) > listed_radius + std::max(0.0, slack);
}

// the diameter a particle may reach by the next force call, for the one cutoff of the bins and
// ghosts: grown by the margin of list_rebuild_needed
inline double foreseen_diameter(double diameter, double growth)
{
  return diameter * (1.0 + std::max(0.5 * list_allowance, 2.0 * growth));
}

// the largest half-support the list holds for a particle listed with this radius: the radius
// and the slack (list_outgrown)
inline double listed_reach(double listed_radius, double slack = 0.0)
{
  return listed_radius + std::max(0.0, slack);
}

// the list may miss pairs of this particle: it outgrew the radius it was listed with by more
// than the slack the skin leaves it, skin/2 less how far it has moved since the build.  (A pair
// left out had r > R_i + R_j + skin at the build and is now at r > R_i + R_j + skin - d_i - d_j;
// it interacts only if s_i + s_j > r, which s <= R + skin/2 - d for both rules out.)
inline bool list_outgrown(double half_support_now, double listed_radius, double slack = 0.0)
{
  return half_support_now > listed_reach(listed_radius, slack);
}

// the diameter of a particle's kernel within a step, held to the reach its list was built for
// (listed_reach): a particle whose density falls faster than the rebuild rule foresaw (one
// leaving its neighbours at a free surface that expands into vacuum: with few neighbours in
// its support its summed density falls with its own kernel, eta D / W(0)^(1/d) ~ 1.6 D per
// pass in 3D alone) keeps the largest kernel the list holds and grows on at the next step,
// after the rebuild it asks for; as the limits on the change of h of Spheral and GADGET do,
// the kernel lags the density by a step instead of the run stopping
inline double held_diameter(double diameter, double half_support_now, double reach)
{
  return half_support_now > reach ? diameter * (reach / half_support_now) : diameter;
}

// the slack of a particle that moved DISPLACEMENT since the build of a list with this skin
inline double list_slack(double skin, double displacement)
{
  return 0.5 * skin - displacement;
}

}    // namespace RiemannSPH

#endif
