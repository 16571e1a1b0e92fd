/* -*- c++ -*- ----------------------------------------------------------
   Riemann SPH plugin for LAMMPS: physics core (no LAMMPS dependencies).

   Linearly consistent (renormalised) kernel gradients (Bonet & Lok,
   Comput. Methods Appl. Mech. Engrg. 180 (1999) 97; Spheral GSPH's M_i):
     M_i = sum_j V_j grad_i W_ij (x) (r_j - r_i),   L_i = M_i^-1
   The SPH gradient sum_j V_j (q_j - q_i) grad_i W_ij of a linear field q
   is M_i grad q, so L_i times it is exact for linear fields; the pair
   direction (L_i + L_j) e / 2 keeps the pair forces antisymmetric
   (momentum and energy conserved to round-off).

   Symmetric 3x3 matrices are stored as 6 entries (xx yy zz xy xz yz).
------------------------------------------------------------------------- */

#ifndef RIEMANN_SPH_CORE_GRADIENT_H
#define RIEMANN_SPH_CORE_GRADIENT_H

namespace RiemannSPH {

// Below this determinant of M (1 on a full lattice) a particle of a fluid is taken to sit at
// a free surface or among too few neighbours, and its correction is the identity.
constexpr double moment_determinant_floor = 0.7;
// Solids (method muscl) need the correction at their free surfaces, where the velocity
// gradient makes the stress: det M of a lattice's half-space is 0.29-0.43, of its corner
// 0.14 (2D) and 0.021 (3D, smoothing 1.3) (tools/kernel_moments.py); a particle whose
// neighbours lie nearly on a line or plane (det -> 0) keeps the identity.
constexpr double moment_determinant_floor_solid = 0.01;

// Makes a DIM-dimensional moment matrix a full 3x3 one (unit entries in the unused
// directions), then replaces it by its inverse; the identity (and false) where the
// determinant is below floor.
template <int DIM>
inline bool invert_moment_matrix(double *a, double floor = moment_determinant_floor)
{
  if constexpr (DIM < 3) a[2] = 1.0, a[4] = a[5] = 0.0;
  if constexpr (DIM < 2) a[1] = 1.0, a[3] = 0.0;
  const double det = a[0] * (a[1] * a[2] - a[5] * a[5]) - a[3] * (a[3] * a[2] - a[5] * a[4]) +
      a[4] * (a[3] * a[5] - a[1] * a[4]);
  if (!(det > floor)) {
    a[0] = a[1] = a[2] = 1.0;
    a[3] = a[4] = a[5] = 0.0;
    return false;
  }
  const double inv[6] = {(a[1] * a[2] - a[5] * a[5]) / det, (a[0] * a[2] - a[4] * a[4]) / det,
                         (a[0] * a[1] - a[3] * a[3]) / det, (a[4] * a[5] - a[3] * a[2]) / det,
                         (a[3] * a[5] - a[4] * a[1]) / det, (a[3] * a[4] - a[0] * a[5]) / det};
  for (int k = 0; k < 6; k++) a[k] = inv[k];
  return true;
}

// y = S x for a symmetric S in 6-entry form
inline void symmetric_times(const double *s, const double *x, double *y)
{
  y[0] = s[0] * x[0] + s[3] * x[1] + s[4] * x[2];
  y[1] = s[3] * x[0] + s[1] * x[1] + s[5] * x[2];
  y[2] = s[4] * x[0] + s[5] * x[1] + s[2] * x[2];
}

// e . (G d) for a velocity gradient G[a][b] = d v_a / d x_b in 9 entries (row a): the change
// of the velocity along e over the separation d, as that gradient estimates it
// (AXES 2: e and d in the plane z = 0, the in-plane entries of G only)
template <int AXES = 3>
[[gnu::always_inline]] inline double projected_change(const double *g, const double *e,
                                                      const double *d)
{
  double change = 0.0;
  for (int a = 0; a < AXES; a++) {
    double row = g[3 * a] * d[0] + g[3 * a + 1] * d[1];
    if constexpr (AXES == 3) row += g[3 * a + 2] * d[2];
    change += e[a] * row;
  }
  return change;
}

// The outer product d (x) d of a separation in 6-entry form (the pair's share of M / c)
inline void outer_self(const double *d, double *m)
{
  m[0] = d[0] * d[0];
  m[1] = d[1] * d[1];
  m[2] = d[2] * d[2];
  m[3] = d[0] * d[1];
  m[4] = d[0] * d[2];
  m[5] = d[1] * d[2];
}

}    // namespace RiemannSPH

#endif
