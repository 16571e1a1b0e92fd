/* -*- c++ -*- ----------------------------------------------------------
   Riemann SPH plugin for LAMMPS: physics core (no LAMMPS dependencies).

   How much a particle's correction matrix stiffens it, for the time step
   (B.17) of method muscl's solids (doc/theory.md section 17).  The
   elastic terms (core/solid_gradient_terms.h) take the velocity gradient
   L_i sum_j V_j (v_j - v_i) (x) grad_i W_ij and the force
   V_i V_j (sigma_i L_i + sigma_j L_j) grad_i W_ij with L_i = M_i^-1: a
   particle whose neighbours lie on one side (a free face, an edge, a
   corner) has an M with small eigenvalues along the open directions and
   an L that much larger there, so its stress answers its own displacement
   more steeply than in the bulk (L = I) and the modes that live on the
   particle oscillate faster.  The time step takes the sound speed C_i as
   C_i sqrt(lambda_max(L_i)), the frequency of a mode whose stiffness
   scales with L.  Measured (bodies of aluminium at rest, noise of 1 mm/s,
   theory section 17): faces have lambda_max = 2, the corners of a square
   lattice 4.3 and of a simple cubic one 5.7, and the bodies' stable
   Courant factors fall with it (3D: 1.085 in the bulk, 0.60-0.65 at a
   face, 0.45-0.5 at a corner).
------------------------------------------------------------------------- */

#ifndef RIEMANN_SPH_CORE_CORRECTION_STIFFNESS_H
#define RIEMANN_SPH_CORE_CORRECTION_STIFFNESS_H

#include <algorithm>
#include <cmath>

namespace RiemannSPH {

// The largest eigenvalue of a symmetric 3x3 matrix in 6-entry form (xx, yy, zz, xy, xz, yz),
// by the trigonometric solution of its characteristic cubic (Smith, Commun. ACM 4 (1961) 168)
inline double largest_symmetric_eigenvalue(const double *s)
{
  const double off = s[3] * s[3] + s[4] * s[4] + s[5] * s[5];
  const double q = (s[0] + s[1] + s[2]) / 3.0;
  if (off == 0.0) return std::max({s[0], s[1], s[2]});
  const double a = s[0] - q, b = s[1] - q, c = s[2] - q;
  const double p = std::sqrt((a * a + b * b + c * c + 2.0 * off) / 6.0);
  // det((S - q I) / p) / 2, the cosine of three times the angle of the largest root
  const double det =
      a * (b * c - s[5] * s[5]) - s[3] * (s[3] * c - s[5] * s[4]) + s[4] * (s[3] * s[5] - b * s[4]);
  const double r = std::clamp(det / (2.0 * p * p * p), -1.0, 1.0);
  return q + 2.0 * p * std::cos(std::acos(r) / 3.0);
}

// the factor on a particle's sound speed in (B.17): sqrt(lambda_max(L)), 1 in the bulk of a
// lattice (L = I) and for a correction kept as the identity (det M below the floor)
inline double correction_speed_factor(const double *correction)
{
  return std::sqrt(std::max(1.0, largest_symmetric_eigenvalue(correction)));
}

}    // namespace RiemannSPH

#endif
