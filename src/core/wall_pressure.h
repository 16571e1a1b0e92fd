/* -*- c++ -*- ----------------------------------------------------------
   Riemann SPH plugin for LAMMPS: physics core (no LAMMPS dependencies).

   Pressure of a wall particle extrapolated from the fluid around it
   (Adami, Hu & Adams, J. Comput. Phys. 231 (2012) 7057, eq. (27)):
     P_w = sum_f W_wf [P_f + rho_f (g - a_w) . (r_w - r_f)] / sum_f W_wf,
   the sums over the fluid particles f within the wall particle's support,
   g the body-force acceleration of the fluid and a_w that of the wall.  The
   second term carries each fluid pressure along the hydrostatic gradient
   grad P = rho (g - a_w) of a fluid that moves with the wall, so a fluid at
   rest under gravity sees in the wall the pressure it has itself at the
   wall particle's place: a linear hydrostatic field is reproduced exactly,
   whatever the weights and however few fluid particles the support holds
   (the sum is a Shepard interpolation).

   Here the wall particle's state enters the contact (Riemann) problem of
   each fluid-wall pair as the other side, instead of being set once by
   hand: the pressure follows the flow (a dam-break front reaching a dry
   floor, a column draining).  Its velocity is the fluid particle's own
   mirrored in the wall, v_f - 2 ((v_f - v_w) . n) n with n the wall's
   normal and v_w the wall particle's velocity (at rest, or what its own fix
   gives it): the pair then sees the jump 2 ((v_f - v_w) . n)(n . e) along
   its axis e, the flow into the wall meets the impedance term of (10)-(11)
   as at a mirror image, and flow along the wall none (a free-slip wall, the
   inviscid boundary of the Riemann-based walls of Zhang, Hu & Adams, J.
   Comput. Phys. 335 (2017) 605).  With the wall particle's own velocity
   instead, a pair at an angle to the wall sees the tangential flow as a
   jump and its contact dissipation brakes the layer next to the wall (a
   dam-break front 19 % slow at 20 particles across the column, 12 % at 40:
   doc/validation.md section 14).

   n comes from the wall's own particles, not from the fluid: the axis along
   which the wall particles within the support spread least, the eigenvector
   of the smallest eigenvalue of their kernel-weighted covariance
     C = sum_w' W (r_w' - r_w)(r_w' - r_w)^T / sum W - c c^T,
     c = sum_w' W (r_w' - r_w) / sum W
   (the particle itself included), in the simulation's dimensions.  A wall
   a few layers thick spreads along itself over the whole support and across
   only over its thickness; at the surface of a thick wall the support holds
   a half-space, whose spread across its face is the smaller (a half-disc of
   radius R: R^2/4 along, 0.07 R^2 across).  Only the axis matters (the
   mirror is the same for n and -n).  The direction towards the fluid would
   tilt where the fluid lies to one side (a front running over a dry floor),
   and the tangential flow would brake the front again (at T = 3 and 40
   particles across, 15 % behind Martin & Moyce's measured front against 6 %
   with the wall's axis).
------------------------------------------------------------------------- */

#ifndef RIEMANN_SPH_CORE_WALL_PRESSURE_H
#define RIEMANN_SPH_CORE_WALL_PRESSURE_H

#include <Eigen/Eigenvalues>

namespace RiemannSPH {

// the bracket of (27): the pressure of fluid particle f carried to the wall particle w along
// the hydrostatic gradient, r_w - r_f (three components), acceleration = g - a_w
inline double fluid_pressure_at_wall(double fluid_pressure, double fluid_rho,
                                     const double *wall_minus_fluid, const double *acceleration)
{
  const double head = acceleration[0] * wall_minus_fluid[0] +
      acceleration[1] * wall_minus_fluid[1] + acceleration[2] * wall_minus_fluid[2];
  return fluid_pressure + fluid_rho * head;
}

// P_w of (27) from the sums sum_f W_wf and sum_f W_wf [...]; a wall particle that no fluid
// particle reaches keeps its own pressure (no fluid particle sees it either: the pair
// supports are symmetric)
inline double wall_pressure(double weight_sum, double pressure_sum, double own_pressure)
{
  return weight_sum > 0.0 ? pressure_sum / weight_sum : own_pressure;
}

// adds wall neighbour w' at d = r_w' - r_w, of kernel weight W, to the moments of wall
// particle w (10 doubles: sum W, sum W d, sum W d d^T as xx, yy, zz, xy, xz, yz)
inline void add_wall_neighbour(double *moments, double weight, const double *d)
{
  moments[0] += weight;
  for (int k = 0; k < 3; k++) moments[1 + k] += weight * d[k];
  moments[4] += weight * d[0] * d[0];
  moments[5] += weight * d[1] * d[1];
  moments[6] += weight * d[2] * d[2];
  moments[7] += weight * d[0] * d[1];
  moments[8] += weight * d[0] * d[2];
  moments[9] += weight * d[1] * d[2];
}

// the unit normal axis of the wall at a particle from its moments (10 doubles: sum W,
// sum W d, sum W d d^T as in add_wall_neighbour), in the first DIM dimensions
template <int DIM> inline void wall_normal_axis(const double *moments, double *normal)
{
  normal[0] = normal[1] = normal[2] = 0.0;
  if (!(moments[0] > 0.0)) return;
  if constexpr (DIM == 1) {
    normal[0] = 1.0;
    return;
  }
  const double inv = 1.0 / moments[0];
  const double c[3] = {moments[1] * inv, moments[2] * inv, moments[3] * inv};
  Eigen::Matrix3d cov;
  cov << moments[4], moments[7], moments[8], moments[7], moments[5], moments[9], moments[8],
      moments[9], moments[6];
  cov *= inv;
  for (int a = 0; a < 3; a++)
    for (int b = 0; b < 3; b++) cov(a, b) -= c[a] * c[b];
  Eigen::Matrix<double, DIM, DIM> m = cov.topLeftCorner<DIM, DIM>();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, DIM, DIM>> axes(m);
  const auto axis = axes.eigenvectors().col(0);    // the smallest eigenvalue
  for (int k = 0; k < DIM; k++) normal[k] = axis(k);
}

// the velocity of the wall's side of a fluid-wall pair: the fluid's own, v_f, mirrored in
// the wall of unit normal n (or zero: then v_f) moving at v_w
inline void mirrored_wall_velocity(const double *fluid_velocity, const double *wall_velocity,
                                   const double *normal, double *mirrored)
{
  const double un = (fluid_velocity[0] - wall_velocity[0]) * normal[0] +
      (fluid_velocity[1] - wall_velocity[1]) * normal[1] +
      (fluid_velocity[2] - wall_velocity[2]) * normal[2];
  for (int k = 0; k < 3; k++) mirrored[k] = fluid_velocity[k] - 2.0 * un * normal[k];
}

}    // namespace RiemannSPH

#endif
