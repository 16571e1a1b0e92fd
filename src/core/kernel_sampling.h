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

// the sums of one particle over its neighbours j != i, a row of SAMPLING_COLUMNS doubles:
// sum W (0), sum W r (the first moment, 1-3), sum W r (x) r (the second moment, xx yy zz xy
// xz yz, 4-9), r = x_j - x_i, and sum W a_j (10, the neighbours' factors)
constexpr int SAMPLING_COLUMNS = 11;

// adds neighbour offset r with weight w and factor a_j to the sums; sign -1 adds the pair
// seen from the other particle (-r)
inline void add_sample(double *sums, const double *r, double w, double a_j, double sign = 1.0)
{
  sums[10] += w * a_j;
  sums[0] += w;
  for (int k = 0; k < 3; k++) sums[1 + k] += sign * w * r[k];
  sums[4] += w * r[0] * r[0];
  sums[5] += w * r[1] * r[1];
  sums[6] += w * r[2] * r[2];
  sums[7] += w * r[0] * r[1];
  sums[8] += w * r[0] * r[2];
  sums[9] += w * r[1] * r[2];
}

// lambda_min / lambda_max of the second moment (a row as add_sample fills it) in DIM
// dimensions (2: x, y; 3: x, y, z): 1 for isotropic sampling, 0 for neighbours on a line
// (2D) or in a plane (3D); 0 without neighbours
inline double moment_ratio(const double *sums, int dim)
{
  const double xx = sums[4], yy = sums[5], zz = sums[6], xy = sums[7], xz = sums[8], yz = sums[9];
  if (dim == 2) {
    const double mean = 0.5 * (xx + yy);
    const double half = std::sqrt(0.25 * (xx - yy) * (xx - yy) + xy * xy);
    return mean + half > 0.0 ? std::max(0.0, mean - half) / (mean + half) : 0.0;
  }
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

// |sum W r| / (h sum W): 0 for a symmetric neighbourhood, ~0.5 at a free surface
inline double lopsidedness(const double *sums, double h)
{
  if (!(sums[0] > 0.0) || !(h > 0.0)) return 1.0;
  const double f = std::sqrt(sums[1] * sums[1] + sums[2] * sums[2] + sums[3] * sums[3]);
  return f / (h * sums[0]);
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
  return w > 0.0 ? (w_self * a_self + sums[10]) / w : a_self;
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
