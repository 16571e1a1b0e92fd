/* -*- c++ -*- ----------------------------------------------------------
   Riemann SPH plugin for LAMMPS: physics core (no LAMMPS dependencies).

   Whether a particle's kernel samples its neighbours in every direction,
   and the factor on its smoothing length that makes it do so
   (doc/theory.md section 15, 'Planar compression on a lattice';
   tools/planar_compression.py).

   A planar shock squeezes a lattice along the flow only, while the
   diameter D = (m/rho)^(1/d) of (B.1), and with it h = eta D, shrinks as
   the mean spacing does: past a compression of ~3 on a 2D lattice the
   support stops reaching the rows across, and the summed density reads the
   particle's own row (+29 % at compression 4, +94 % at 6 on the square
   lattice at eta 1.2).  The second moment of the neighbours' offsets,
     T_i = sum_j W_ij r_ij (x) r_ij   (j != i),
   tells it: its eigenvalue ratio lambda_min / lambda_max is 1 on the
   lattices at rest (their symmetry), 0.33 at compression 3 and 0 at 4 on
   the square lattice, 0.6 at a free surface or corner (where the first
   moment sum_j W_ij r_ij is not small against h sum_j W_ij: the support is
   lopsided, and no enlargement finds neighbours there).  Each particle
   carries a factor a >= 1 on its diameter in the kernel (h_ij = eta (a_i
   D_i + a_j D_j) / 2): where the ratio is below ratio_low and the support
   is not lopsided, a grows by up to growth_step per step; above ratio_high
   it shrinks by as much back towards 1; in between it stays; each step
   starts from the kernel-weighted mean of the neighbourhood's a, so that a
   stays a smooth field.  On the square lattice the sum is within 1-3 % of
   the true density where the ratio has risen to 0.7 (a = 1.3 at
   compression 4, 1.55 at 6).  A lattice stretched along one axis reads the
   same bias as one compressed across it (4x either way: +29 % on the
   square lattice), and a grows there too.  A smoothing tensor that
   follows the deformation (ASPH: Owen, Villumsen, Shapiro & Martel, ApJS
   116 (1998) 155) is the full form of the same idea.
------------------------------------------------------------------------- */

#ifndef RIEMANN_SPH_CORE_KERNEL_SAMPLING_H
#define RIEMANN_SPH_CORE_KERNEL_SAMPLING_H

#include <algorithm>
#include <cmath>

namespace RiemannSPH {

// the sums of one particle over its neighbours j != i in DIM dimensions (2 or 3), a row of
// sampling_columns<DIM>() doubles: sum W (0), sum W a_j (1, the neighbours' factors), sum W r
// (the first moment, DIM columns from 2), sum W r (x) r (the second moment, xx yy xy in 2D,
// xx yy zz xy xz yz in 3D), r = x_j - x_i; a 2D row has 7 columns, a 3D one 11
template <int DIM> constexpr int sampling_columns()
{
  return 2 + DIM + DIM * (DIM + 1) / 2;
}

// adds neighbour offset r (DIM components used) with weight w and factor a_j to the sums;
// sign -1 adds the pair seen from the other particle (-r)
template <int DIM>
inline void add_sample(double *sums, const double *r, double w, double a_j, double sign = 1.0)
{
  static_assert(DIM == 2 || DIM == 3, "kernel sampling is 2D or 3D");
  sums[0] += w;
  sums[1] += w * a_j;
  for (int k = 0; k < DIM; k++) sums[2 + k] += sign * w * r[k];
  double *second = sums + 2 + DIM;
  second[0] += w * r[0] * r[0];
  second[1] += w * r[1] * r[1];
  if constexpr (DIM == 2) {
    second[2] += w * r[0] * r[1];
  } else {
    second[2] += w * r[2] * r[2];
    second[3] += w * r[0] * r[1];
    second[4] += w * r[0] * r[2];
    second[5] += w * r[1] * r[2];
  }
}

// lambda_min / lambda_max of the second moment (a row as add_sample<DIM> fills it): 1 for
// isotropic sampling, 0 for neighbours on a line (2D) or in a plane (3D); 0 without neighbours
template <int DIM> inline double moment_ratio(const double *sums)
{
  const double *second = sums + 2 + DIM;
  if constexpr (DIM == 2) {
    const double xx = second[0], yy = second[1], xy = second[2];
    const double mean = 0.5 * (xx + yy);
    const double half = std::sqrt(0.25 * (xx - yy) * (xx - yy) + xy * xy);
    return mean + half > 0.0 ? std::max(0.0, mean - half) / (mean + half) : 0.0;
  } else {
    const double xx = second[0], yy = second[1], zz = second[2];
    const double xy = second[3], xz = second[4], yz = second[5];
    // symmetric 3x3: the trigonometric form of the eigenvalues (Smith, CACM 4 (1961) 168)
    const double q = (xx + yy + zz) / 3.0;
    const double off = xy * xy + xz * xz + yz * yz;
    const double p2 = (xx - q) * (xx - q) + (yy - q) * (yy - q) + (zz - q) * (zz - q) + 2.0 * off;
    if (!(q > 0.0)) return 0.0;
    if (p2 <= 1.0e-28 * q * q) return 1.0;
    const double p = std::sqrt(p2 / 6.0);
    const double b[6] = {(xx - q) / p, (yy - q) / p, (zz - q) / p, xy / p, xz / p, yz / p};
    const double det = b[0] * (b[1] * b[2] - b[5] * b[5]) - b[3] * (b[3] * b[2] - b[5] * b[4]) +
        b[4] * (b[3] * b[5] - b[1] * b[4]);
    const double phi = std::acos(std::clamp(0.5 * det, -1.0, 1.0)) / 3.0;
    const double largest = q + 2.0 * p * std::cos(phi);
    const double smallest = q + 2.0 * p * std::cos(phi + 2.0 * M_PI / 3.0);
    return largest > 0.0 ? std::max(0.0, smallest) / largest : 0.0;
  }
}

// |sum W r| / (h sum W): 0 for a symmetric neighbourhood, ~0.5 at a free surface
template <int DIM> inline double lopsidedness(const double *sums, double h)
{
  if (!(sums[0] > 0.0) || !(h > 0.0)) return 1.0;
  double f2 = 0.0;
  for (int k = 0; k < DIM; k++) f2 += sums[2 + k] * sums[2 + k];
  return std::sqrt(f2) / (h * sums[0]);
}

// the rule's constants: ratio_low from tools/planar_compression.py (on the square lattice the
// sum is within 1-3 % of the true density where the ratio has risen to 0.7; a free surface or
// corner of a lattice at rest has 0.6 but is lopsided, 0.28-0.81); ratio_high 0.95 leaves a
// band wide enough that the moment's fluctuation on a disordered row does not drive a up and
// down (0.9 gave the held hexagonal lattice's Noh plateau a 9 % scatter, 0.95 0.6 %); the step
// is the list allowance's margin of one step (core/neighbour_reach.h)
struct KernelSampling {
  double ratio_low = 0.7;       // grow a below this moment ratio
  double ratio_high = 0.95;     // shrink it above this one
  double lopsided = 0.2;        // a support this lopsided is at a surface: no growth
  double ramp = 0.05;           // the rates reach their full size this far past each bound
  double growth_step = 0.05;    // relative change of a per step, at full rate
  double largest = 2.0;         // a <= largest
};

// the kernel-weighted mean of a over the particle (self weight w_self, factor a_self) and its
// neighbours (the sums of add_sample): the factor the next one starts from, so that a is a
// smooth field (neighbours of unequal a would read unequal densities from one spacing)
inline double neighbourhood_factor(const double *sums, double w_self, double a_self)
{
  const double w = w_self + sums[0];
  return w > 0.0 ? (w_self * a_self + sums[1]) / w : a_self;
}

// the factor a of the next step from the neighbourhood's mean factor, this step's moment
// ratio and lopsidedness: a continuous function of them (the rates ramp in over RAMP past each
// bound), so that round-off in the sums (the order of a sum over ranks) changes a by round-off
// and not by a step's worth
inline double next_kernel_factor(double a_mean, double ratio, double lopsided,
                                 const KernelSampling &k = KernelSampling())
{
  const double grow = std::clamp((k.ratio_low - ratio) / k.ramp, 0.0, 1.0) *
      std::clamp((k.lopsided - lopsided) / k.ramp, 0.0, 1.0);
  const double shrink = std::clamp((ratio - k.ratio_high) / k.ramp, 0.0, 1.0);
  const double a = a_mean * (1.0 + k.growth_step * grow) / (1.0 + k.growth_step * shrink);
  return std::clamp(a, 1.0, k.largest);
}

}    // namespace RiemannSPH

#endif
