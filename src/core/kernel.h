/* -*- c++ -*- ----------------------------------------------------------
   Riemann SPH plugin for LAMMPS: physics core (no LAMMPS dependencies).

   Cubic spline smoothing kernel of Parshikov & Medin (2002), eq. (47),
   the Wendland (1995) C2 kernel of the same support 2h (an option,
   pair_style keyword kernel_shape), and the particle diameter /
   smoothing distance of eqs. (48), (B.1).
------------------------------------------------------------------------- */

#ifndef RIEMANN_SPH_CORE_KERNEL_H
#define RIEMANN_SPH_CORE_KERNEL_H

#include <cmath>

namespace RiemannSPH {

// The normalisation 1/N of a kernel from 1/h: inv_h^DIM c[DIM - 1], with c the kernel's
// constants in 1, 2 and 3 dimensions (the pair loops form 1/h once and take phi = r (1/h)
// and 1/N with multiplications: one division per kernel value instead of two)
template <int DIM> inline double inverse_norm_from_inverse(double inv_h, const double (&c)[3])
{
  static_assert(DIM >= 1 && DIM <= 3, "kernel dimension must be 1, 2 or 3");
  if constexpr (DIM == 1)
    return inv_h * c[0];
  else if constexpr (DIM == 2)
    return inv_h * inv_h * c[1];
  else
    return inv_h * inv_h * inv_h * c[2];
}

// 1/N of eq. (47): N = 1.5 h (1D), 0.7 pi h^2 (2D), pi h^3 (3D).
constexpr double cubic_norm_constants[3] = {1.0 / 1.5, 1.0 / (0.7 * 3.14159265358979323846),
                                            1.0 / 3.14159265358979323846};
template <int DIM> inline double kernel_inverse_norm_of_inverse(double inv_h)
{
  return inverse_norm_from_inverse<DIM>(inv_h, cubic_norm_constants);
}
template <int DIM> inline double kernel_inverse_norm(double h)
{
  return kernel_inverse_norm_of_inverse<DIM>(1.0 / h);
}

// Shape of eq. (47) without the normalisation: N * W(phi), phi = r/h.
inline double cubic_spline_shape(double phi)
{
  if (phi < 1.0) return 1.0 - 1.5 * phi * phi + 0.75 * phi * phi * phi;
  if (phi < 2.0) {
    const double s = 2.0 - phi;
    return 0.25 * s * s * s;
  }
  return 0.0;
}

// N * dW/dphi: derivative of the shape with respect to phi (<= 0).
inline double cubic_spline_shape_derivative(double phi)
{
  if (phi < 1.0) return (-3.0 + 2.25 * phi) * phi;
  if (phi < 2.0) {
    const double s = 2.0 - phi;
    return -0.75 * s * s;
  }
  return 0.0;
}

// Wendland C2 kernel (Wendland, Adv. Comput. Math. 4 (1995) 389; Dehnen & Aly, MNRAS 425
// (2012) 1068, table 1) with the support 2h of (47): q = r / (2h) = phi / 2,
// W = (1-q)^3 (1+3q) (1D), (1-q)^4 (1+4q) (2D, 3D), normalised to unit integral.  Its
// Fourier transform is non-negative, which in standard SPH rules out the pairing mode of a
// lattice at rest (Dehnen & Aly section 2.3); with method muscl's corrected gradients and
// contact forces lattice modes still grow outside windows of eta, shifted from those of
// (47) (doc/theory.md section 15, tools/lattice_stability.py).
enum class KernelShape { CUBIC = 0, WENDLAND = 1 };

// 1/N of the Wendland C2 kernel in terms of h (support H = 2h): 5/(4H) = 5/(8h) (1D),
// 7/(pi H^2) = 7/(4 pi h^2) (2D), 21/(2 pi H^3) = 21/(16 pi h^3) (3D).
constexpr double wendland_norm_constants[3] = {5.0 / 8.0, 7.0 / (4.0 * 3.14159265358979323846),
                                               21.0 / (16.0 * 3.14159265358979323846)};
template <int DIM> inline double wendland_inverse_norm_of_inverse(double inv_h)
{
  return inverse_norm_from_inverse<DIM>(inv_h, wendland_norm_constants);
}
template <int DIM> inline double wendland_inverse_norm(double h)
{
  return wendland_inverse_norm_of_inverse<DIM>(1.0 / h);
}

// Wendland C2 shape without its normalisation, as a function of phi = r/h (support 2).
template <int DIM> inline double wendland_shape(double phi)
{
  if (phi >= 2.0) return 0.0;
  const double q = 0.5 * phi, s = 1.0 - q;
  if constexpr (DIM == 1)
    return s * s * s * (1.0 + 3.0 * q);
  else
    return s * s * s * s * (1.0 + 4.0 * q);
}

// d/dphi of wendland_shape: -6 q (1-q)^2 (1D), -10 q (1-q)^3 (2D, 3D), <= 0.
template <int DIM> inline double wendland_shape_derivative(double phi)
{
  if (phi >= 2.0) return 0.0;
  const double q = 0.5 * phi, s = 1.0 - q;
  if constexpr (DIM == 1)
    return -6.0 * q * s * s;
  else
    return -10.0 * q * s * s * s;
}

// W and dW/dphi of the Wendland C2 kernel, out of line: inlined, their code in the pair
// loops made gcc stop inlining the contact solver there (callgrind: +7 % instructions of the
// cubic default on the 3D gas box); called, the cubic path keeps its code
template <int DIM> [[gnu::noinline]] double wendland_value(double r, double h)
{
  const double inv_h = 1.0 / h;
  return wendland_shape<DIM>(r * inv_h) * wendland_inverse_norm_of_inverse<DIM>(inv_h);
}

template <int DIM> [[gnu::noinline]] double wendland_derivative(double r, double h)
{
  const double inv_h = 1.0 / h;
  return wendland_shape_derivative<DIM>(r * inv_h) * wendland_inverse_norm_of_inverse<DIM>(inv_h);
}

// W_ij of eq. (47), or of the Wendland C2 kernel.
template <int DIM>
inline double kernel_value(double r, double h, KernelShape shape = KernelShape::CUBIC)
{
  if (shape == KernelShape::WENDLAND) return wendland_value<DIM>(r, h);
  const double inv_h = 1.0 / h;
  return cubic_spline_shape(r * inv_h) * kernel_inverse_norm_of_inverse<DIM>(inv_h);
}

// W'_ij = dW/dphi of eqs. (6)-(16); grad_i W_ij = W' (r_i - r_j) / (h |r_i - r_j|), eq. (5).
template <int DIM>
inline double kernel_derivative(double r, double h, KernelShape shape = KernelShape::CUBIC)
{
  if (shape == KernelShape::WENDLAND) return wendland_derivative<DIM>(r, h);
  const double inv_h = 1.0 / h;
  return cubic_spline_shape_derivative(r * inv_h) * kernel_inverse_norm_of_inverse<DIM>(inv_h);
}

// Support radius of the kernel in units of h.
constexpr double kernel_support = 2.0;

// Particle diameter, eq. (B.1): D = m/rho (1D), sqrt(m/rho) (2D), (m/rho)^(1/3) (3D).
// In 1D the mass is per unit cross-section area, in 2D per unit thickness.
template <int DIM> inline double particle_diameter(double mass, double rho)
{
  const double volume = mass / rho;
  if constexpr (DIM == 1)
    return volume;
  else if constexpr (DIM == 2)
    return std::sqrt(volume);
  else
    return std::cbrt(volume);
}

inline double particle_diameter(int dim, double mass, double rho)
{
  if (dim == 1) return particle_diameter<1>(mass, rho);
  if (dim == 2) return particle_diameter<2>(mass, rho);
  return particle_diameter<3>(mass, rho);
}

// Smoothing distance of a pair, eq. (48)/(B.2).
inline double pair_smoothing_length(double diameter_i, double diameter_j)
{
  return 0.5 * (diameter_i + diameter_j);
}

}    // namespace RiemannSPH

#endif
