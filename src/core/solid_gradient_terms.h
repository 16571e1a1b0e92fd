/* -*- c++ -*- ----------------------------------------------------------
   Riemann SPH plugin for LAMMPS: physics core (no LAMMPS dependencies).

   The elastic terms of pair_style sph/riemann method muscl for materials
   with a shear modulus.  They are built from the corrected velocity
   gradient of each particle, grad v_i = L_i sum_j V_j (v_j - v_i) (x)
   grad_i W_ij (core/gradient.h), which is exact for linear velocity
   fields: a rigid rotation has no strain rate, only its rotation rate.

   Momentum, the corrected form of Bonet & Lok, Comput. Methods Appl.
   Mech. Engrg. 180 (1999) 97:
     m_i dU_i/dt = sum_j V_i V_j (sigma_i L_i + sigma_j L_j) grad_i W_ij
   conserves linear momentum (the pair terms are antisymmetric) and angular
   momentum (sum_j V_j (x_j - x_i) (x) L_i grad_i W_ij = I and sigma_i is
   symmetric), and the internal energy that makes kinetic plus internal
   energy exact is
     dE_i/dt = sigma_i : grad v_i / rho_i
   the continuum's stress power with the same gradient.  The density
   follows d rho_i/dt = -rho_i div v_i, the deviatoric stress the Jaumann
   form of (A.4), (A.6): dS/dt = 2 G dev(sym grad v), rotated with
   w = curl v / 2 as in (B.14).

   Dissipation comes from the contact problem: the acoustic breakup
   (23)-(24) of the reconstructed normal velocities U^L, U^R at the pair
   midpoint gives the normal contact stress the mean plus
     Z_i Z_j / (Z_i + Z_j) (U^R - U^L)
   (Z = rho C^l), the upwind part that the central term above lacks.  It
   acts along the pair axis (a central force: angular momentum stays
   exact) and vanishes where the reconstruction is exact (linear
   velocity fields); the limiter brings it back where the field is not
   smooth (impacts, and the particle-scale modes that a collocated
   gradient cannot see).  So does the low-dissipation Riemann SPH of
   Zhang, Hu & Adams, J. Comput. Phys. 335 (2017) 605 (P* = P_mean +
   Z_mean (U^L - U^R)/2 on a central stress force); here the jump is that
   of the limited reconstruction and the impedances those of (23)-(24).
------------------------------------------------------------------------- */

#ifndef RIEMANN_SPH_CORE_SOLID_GRADIENT_TERMS_H
#define RIEMANN_SPH_CORE_SOLID_GRADIENT_TERMS_H

#include "core/gradient.h"
#include "core/strength.h"

namespace RiemannSPH {

// A velocity gradient as the gradient pass stores it: g[3 a + b] = d v_a / d x_b.

// div v
inline double velocity_divergence(const double *g)
{
  return g[0] + g[4] + g[8];
}

// dev(sym grad v), the deviatoric strain rate of (A.4)
inline SymTensor deviatoric_strain_rate(const double *g)
{
  const double third = velocity_divergence(g) / 3.0;
  return {g[0] - third,        g[4] - third,        g[8] - third,
          0.5 * (g[1] + g[3]), 0.5 * (g[2] + g[6]), 0.5 * (g[5] + g[7])};
}

// w = curl v / 2, the rotation rate of (A.6) that (B.14) turns the deviator with
inline Vec3 rotation_rate(const double *g)
{
  return {0.5 * (g[7] - g[5]), 0.5 * (g[2] - g[6]), 0.5 * (g[3] - g[1])};
}

// sigma : grad v with sigma = -P I + S (tension positive)
inline double stress_power(double pressure, const SymTensor &s, const double *g)
{
  return -pressure * velocity_divergence(g) + s.xx * g[0] + s.yy * g[4] + s.zz * g[8] +
      s.xy * (g[1] + g[3]) + s.xz * (g[2] + g[6]) + s.yz * (g[5] + g[7]);
}

// sigma_i (L_i d): one particle's share of the Bonet-Lok pair force, per V_i V_j |W'|/(h r),
// for the separation d = x_j - x_i and L_i in 6-entry form
inline Vec3 corrected_stress_vector(double pressure, const SymTensor &s, const double *l,
                                    const Vec3 &d)
{
  const double dd[3] = {d.x, d.y, d.z};
  double ld[3];
  symmetric_times(l, dd, ld);
  return stress_vector(pressure, s, {ld[0], ld[1], ld[2]});
}

// The upwind part of the acoustic normal contact stress (23)-(24) for the normal velocities
// u_l (i side) and u_r (j side): negative (compression) where the two sides approach
inline double normal_contact_dissipation(double impedance_i, double impedance_j, double u_l,
                                         double u_r)
{
  const double z = impedance_i + impedance_j;
  return z > 0.0 ? impedance_i * impedance_j / z * (u_r - u_l) : 0.0;
}

}    // namespace RiemannSPH

#endif
