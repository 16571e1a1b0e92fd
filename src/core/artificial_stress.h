/* -*- c++ -*- ----------------------------------------------------------
   Riemann SPH plugin for LAMMPS: physics core (no LAMMPS dependencies).

   Artificial stress against the tensile instability of SPH solids
   (Monaghan, J. Comput. Phys. 159 (2000) 290; Gray, Monaghan & Swift,
   Comput. Methods Appl. Mech. Engrg. 190 (2001) 6641, sec. 4).  Under
   tension the SPH pair force attracts neighbours more the closer they are
   (Swegle et al. 1995): particles pair up and open gaps.  Each particle
   carries the stress
     R_i = -epsilon sum_a max(sigma_a, 0) / rho_i^2 n_a n_a,          (GMS 4.11)
   sigma_a, n_a the principal stresses and axes of sigma = -P I + S (tension
   positive), and a pair adds the repulsion
     F_i = m_i m_j f^n (R_i + R_j) grad_i W_ij,   f = W(r_ij) / W(dp)    (GMS 4.9)
   which grows as a pair closes below the particle spacing dp; n = 4 and
   epsilon = 0.3 are GMS's values from the dispersion analysis of Monaghan
   (2000), used there for every solid test.

   Here two changes keep the stress of smooth fields as it is:
   - the weight is f^n - 1 for pairs closer than dp and 0 otherwise.  With
     GMS's f^n a nearest-neighbour pair at the spacing carries -epsilon
     sigma/rho^2 of extra stress, which for any non-uniform tension changes
     the body's response by O(epsilon): a rotating disc then balances its
     centripetal load with a 7 % lower hoop stress (test_plane_stress.py),
     a bent beam swings 2 % slower (doc/validation.md section 13).  A smooth
     deformation keeps its pairs at the spacing dp = (D_i + D_j)/2 to within
     its strain, where f^n - 1 is of the order of the strain; a pair that
     closes as the instability begins meets the slope n W'/W of GMS's term,
     the part that stabilises in Monaghan's (2000) analysis;
   - the pair term is taken along the pair: F_i = -m_i m_j w |e.(R_i + R_j).e|
     |W'|/h e, e = (r_j - r_i)/r, a central force, so that a free body keeps
     its angular momentum exactly, as the rest of method muscl does.
   Its work goes to the internal energy, shared at the pair's mean normal
   velocity as in (32): m_i dE_i/dt + m_j dE_j/dt = -F_i . (v_i - v_j), so
   kinetic plus internal energy stays exact.
------------------------------------------------------------------------- */

#ifndef RIEMANN_SPH_CORE_ARTIFICIAL_STRESS_H
#define RIEMANN_SPH_CORE_ARTIFICIAL_STRESS_H

#include "core/kernel.h"
#include "core/strength.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

namespace RiemannSPH {

// R of (GMS 4.11) for the stress -P I + S of a particle of density rho: zero where no
// principal stress is tensile
inline SymTensor artificial_stress(double pressure, const SymTensor &deviator, double rho,
                                   double epsilon)
{
  const double sxx = deviator.xx - pressure, syy = deviator.yy - pressure,
               szz = deviator.zz - pressure;
  const double axy = std::fabs(deviator.xy), axz = std::fabs(deviator.xz),
               ayz = std::fabs(deviator.yz);
  // no principal stress is tensile where each Gershgorin disc of sigma lies at or below 0
  // (the largest eigenvalue is at most max_a sigma_aa + sum_b |sigma_ab|): most particles
  // of a body under pressure, which need no decomposition
  if (sxx + axy + axz <= 0.0 && syy + axy + ayz <= 0.0 && szz + axz + ayz <= 0.0)
    return {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  Eigen::Matrix3d sigma;
  sigma << sxx, deviator.xy, deviator.xz, deviator.xy, syy, deviator.yz, deviator.xz, deviator.yz,
      szz;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> principal;
  principal.computeDirect(sigma);
  const Eigen::Vector3d &values = principal.eigenvalues();    // ascending
  // a principal stress within the decomposition's round-off of zero is not a tension
  const double zero = 1.0e-12 * std::max(std::fabs(values(0)), std::fabs(values(2)));
  if (!(values(2) > zero)) return {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  const double scale = -epsilon / (rho * rho);
  Eigen::Matrix3d r = Eigen::Matrix3d::Zero();
  for (int a = 0; a < 3; a++)
    if (values(a) > zero) {
      const Eigen::Vector3d n = principal.eigenvectors().col(a);
      r += (scale * values(a)) * n * n.transpose();
    }
  return {r(0, 0), r(1, 1), r(2, 2), r(0, 1), r(0, 2), r(1, 2)};
}

// The weight of a pair at distance r with smoothing length h and particle spacing dp:
// f^n - 1 (GMS's n = 4) of f = W(r)/W(dp) where the pair is closer than dp, else 0
inline double artificial_stress_weight(double r, double h, double spacing)
{
  if (r >= spacing) return 0.0;    // most pairs: no kernel evaluation
  const double reference = cubic_spline_shape(spacing / h);
  if (!(reference > 0.0)) return 0.0;
  const double f = cubic_spline_shape(r / h) / reference;
  const double f2 = f * f;
  return f2 * f2 - 1.0;
}

struct ArtificialStressTerms {
  Vec3 force{0.0, 0.0, 0.0};        // on i; on j it is -force
  double de_i = 0.0, de_j = 0.0;    // dE/dt of each (specific internal energy)
};

// The pair's central repulsion and its work.  e: unit vector from i to j; dw = W'(r/h) with
// its normalisation (<= 0); u_i, u_j: the normal velocities v . e
inline ArtificialStressTerms artificial_stress_pair_terms(double mass_i, double mass_j,
                                                          const SymTensor &r_i,
                                                          const SymTensor &r_j, const Vec3 &e,
                                                          double h, double dw, double weight,
                                                          double u_i, double u_j)
{
  const double along = dot(e, apply(r_i, e)) + dot(e, apply(r_j, e));    // <= 0
  ArtificialStressTerms t;
  const double magnitude = mass_i * mass_j * weight * along * (-dw) / h;    // <= 0: repulsion
  t.force = magnitude * e;
  const double umean = 0.5 * (u_i + u_j);
  t.de_i = -magnitude * (u_i - umean) / mass_i;
  t.de_j = magnitude * (u_j - umean) / mass_j;
  return t;
}

}    // namespace RiemannSPH

#endif
