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
inline ContactState acoustic_contact(const AcousticSide &left, const AcousticSide &right)
{
  const double zsum = left.impedance + right.impedance;
  if (!(zsum > 0.0))
    return {0.5 * (left.velocity + right.velocity), 0.5 * (left.pressure + right.pressure)};
  const double inv = 1.0 / zsum;
  const double u = (right.velocity * right.impedance + left.velocity * left.impedance -
                    right.pressure + left.pressure) *
      inv;
  const double p = (right.pressure * left.impedance + left.pressure * right.impedance -
                    left.impedance * right.impedance * (right.velocity - left.velocity)) *
      inv;
  return {u, p};
}

}    // namespace RiemannSPH

#endif
