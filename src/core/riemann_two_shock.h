/* -*- c++ -*- ----------------------------------------------------------
   Riemann SPH plugin for LAMMPS: physics core (no LAMMPS dependencies).

   Two-shock approximate solution of the discontinuity breakup at a
   contact: the acoustic relations (10)-(11) with each side's Lagrangian
   shock impedance W(w) in place of rho C, W depending on the velocity jump
   w = |U_k - U*| that the side's wave carries (Dukowicz, J. Comput. Phys.
   61 (1985) 119; Colella & Glaz, J. Comput. Phys. 59 (1985) 264):
     P* - P_i = W_i (U_i - U*),   P* - P_j = W_j (U* - U_j)
     W_k = rho_k (a_k w_k + sqrt(C_k^2 + (b_k w_k)^2)),  w_k = max(0, jump)
   The shock speed relative to the upstream gas is W/rho:
     ideal gas  a = b = (gamma + 1)/4: the exact Rankine-Hugoniot speed for
                the velocity jump w (Toro (2009) eq. 3.49 solved for the
                speed), so a shock-shock breakup is solved exactly;
     Us = Ca + Sa Up (Mie-Gruneisen)  a = Sa, b = 0;
     otherwise  a = b = 0: the acoustic solution (10)-(11).
   A rarefaction side (U* moving away from it) keeps the acoustic relation
   with rho C.  Unlike
   (10)-(11) this stays accurate for strong shocks into cold gas (C -> 0:
   the Noh problem), where rho C vanishes.  P* is bounded below by each
   side's pressure floor (0 for a gas: vacuum forms instead of tension).
------------------------------------------------------------------------- */

#ifndef RIEMANN_SPH_CORE_RIEMANN_TWO_SHOCK_H
#define RIEMANN_SPH_CORE_RIEMANN_TWO_SHOCK_H

#include "riemann_acoustic.h"

#include <algorithm>
#include <cmath>

namespace RiemannSPH {

struct ShockSide {
  double rho;
  double velocity;    // normal velocity U^R (along e_R, from i to j)
  double pressure;
  double sound_speed;    // C
  double shock_a;        // a and b of W(w) above
  double shock_b;
  double pressure_floor;    // lowest P* this side can hold (0 for a gas, -inf for a liquid)
};

// Lagrangian wave impedance W(w) of one side for a velocity jump w >= 0
inline double shock_impedance(const ShockSide &s, double w)
{
  const double bw = s.shock_b * w;
  return s.rho * (s.shock_a * w + std::sqrt(s.sound_speed * s.sound_speed + bw * bw));
}

namespace detail {
  // P* - P_k = Phi_k(w) of one side for the jump w it carries (w < 0: the linear
  // rarefaction of (10)-(11)), and dPhi/dw
  inline double wave_pressure_change(const ShockSide &s, double w, double &slope)
  {
    if (!(w > 0.0)) {
      slope = s.rho * s.sound_speed;
      return slope * w;
    }
    const double bw = s.shock_b * w;
    const double root = std::sqrt(s.sound_speed * s.sound_speed + bw * bw);
    const double impedance = s.rho * (s.shock_a * w + root);
    slope = impedance + s.rho * w * (s.shock_a + (root > 0.0 ? s.shock_b * bw / root : 0.0));
    return impedance * w;
  }
}    // namespace detail

// U* solves P_i + Phi_i(U_i - U*) = P_j + Phi_j(U* - U_j) (both sides monotone in U*), by
// Newton's iteration from the acoustic solution.  Each step linearises both sides' P about
// the last U*; its root U* + dU carries the linearised pressure
// (slope_j P_i' + slope_i P_j') / (slope_i + slope_j), equal on both sides there.  The
// iteration converges quadratically (the error after a step is of order |dU|^2 / scale):
// it stops at |dU| <= tolerance * scale, so the default 1e-8 leaves an error at round-off
// (1e-16 of the scale); one to three steps for weak waves, up to five for strong shocks.
// Where neither side has an impedance (cold gas at rest or separating) the pair means are
// returned.
inline ContactState two_shock_contact(const ShockSide &left, const ShockSide &right,
                                      int max_iterations = 12, double tolerance = 1.0e-8)
{
  ContactState s =
      acoustic_contact({left.velocity, left.pressure, left.rho * left.sound_speed},
                       {right.velocity, right.pressure, right.rho * right.sound_speed});
  const double scale =
      std::fabs(left.velocity) + std::fabs(right.velocity) + left.sound_speed + right.sound_speed;
  double u = s.velocity, pressure = s.pressure;
  bool solved = false;
  for (int it = 0; it < max_iterations; it++) {
    double slope_l, slope_r;
    const double pl =
        left.pressure + detail::wave_pressure_change(left, left.velocity - u, slope_l);
    const double pr =
        right.pressure + detail::wave_pressure_change(right, u - right.velocity, slope_r);
    const double slope = slope_l + slope_r;
    if (!(slope > 0.0)) break;    // no impedance on either side
    solved = true;
    const double inv_slope = 1.0 / slope;
    const double du = (pl - pr) * inv_slope;
    u += du;
    pressure = (slope_r * pl + slope_l * pr) * inv_slope;
    if (std::fabs(du) <= tolerance * scale) break;
  }
  if (solved) {
    s.velocity = u;
    s.pressure = pressure;
  }
  s.pressure = std::max(s.pressure, std::max(left.pressure_floor, right.pressure_floor));
  return s;
}

}    // namespace RiemannSPH

#endif
