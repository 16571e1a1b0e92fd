/* -*- c++ -*- ----------------------------------------------------------
   Riemann SPH plugin for LAMMPS: physics core (no LAMMPS dependencies).

   Acoustic (linearised) solution of the discontinuity breakup at the
   contact point of two particles, Parshikov & Medin (2002) eqs. (10)-(11)
   (and, with stresses, (23)-(28)).  Particle i is the left state, j the
   right state along the axis R from i to j.
------------------------------------------------------------------------- */

#ifndef RIEMANN_SPH_CORE_RIEMANN_ACOUSTIC_H
#define RIEMANN_SPH_CORE_RIEMANN_ACOUSTIC_H

namespace RiemannSPH {

// One side of a contact in the acoustic approximation.
struct AcousticSide {
  double velocity;     // normal velocity U^R (along e_R, from i to j)
  double pressure;     // P (compression positive)
  double impedance;    // rho * C
};

struct ContactState {
  double velocity;    // U*^R
  double pressure;    // P*
};

// Eqs. (10)-(11).  Impedances must be >= 0.  Where both vanish (cold gas at
// zero pressure) no wave can carry information and the pair means are used.
// DAMPING scales the damping term Z_L Z_R (U_R - U_L) / (Z_L + Z_R) of P* (1: the paper;
// the low-dissipation contact below passes its factor eta).
inline ContactState acoustic_contact(const AcousticSide &left, const AcousticSide &right,
                                     double damping = 1.0)
{
  const double zsum = left.impedance + right.impedance;
  if (!(zsum > 0.0))
    return {0.5 * (left.velocity + right.velocity), 0.5 * (left.pressure + right.pressure)};
  const double inv = 1.0 / zsum;
  const double u = (right.velocity * right.impedance + left.velocity * left.impedance -
                    right.pressure + left.pressure) *
      inv;
  const double p = (right.pressure * left.impedance + left.pressure * right.impedance -
                    damping * left.impedance * right.impedance * (right.velocity - left.velocity)) *
      inv;
  return {u, p};
}

// The low-dissipation contact of Zhang, Hu & Adams, J. Comput. Phys. 335 (2017) 605 (the
// weakly compressible SPH of SPHinXsys): the acoustic solution (10)-(11) whose dissipative part of
// P*, Z_L Z_R (U_L - U_R) / (Z_L + Z_R), is scaled by
//   eta = min(KAPPA max(U_L - U_R, 0) / c_bar, 1),   1 / c_bar = (rho_L + rho_R) (Z_L + Z_R) /
//                                                              (2 (Z_L^2 + Z_R^2)),
// full in a compression of c_bar / KAPPA or more, none in an expansion; U* keeps its pressure
// term (P_L - P_R) / (Z_L + Z_R).  Their KAPPA is 3.
inline constexpr double LOW_DISSIPATION_KAPPA = 3.0;

inline double low_dissipation_factor(const AcousticSide &left, const AcousticSide &right,
                                     double left_density, double right_density, double kappa)
{
  const double compression = left.velocity - right.velocity;
  if (!(compression > 0.0)) return 0.0;
  const double zl = left.impedance, zr = right.impedance;
  const double mean_sound_speed =
      2.0 * (zl * zl + zr * zr) / ((left_density + right_density) * (zl + zr));
  return kappa * compression >= mean_sound_speed ? 1.0 : kappa * compression / mean_sound_speed;
}

inline ContactState low_dissipation_contact(const AcousticSide &left, const AcousticSide &right,
                                            double left_density, double right_density,
                                            double kappa = LOW_DISSIPATION_KAPPA)
{
  if (!(left.impedance + right.impedance > 0.0)) return acoustic_contact(left, right);
  return acoustic_contact(left, right,
                          low_dissipation_factor(left, right, left_density, right_density, kappa));
}

}    // namespace RiemannSPH

#endif
