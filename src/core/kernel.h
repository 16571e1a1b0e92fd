/* -*- c++ -*- ----------------------------------------------------------
   Riemann SPH plugin for LAMMPS: physics core (no LAMMPS dependencies).

   Cubic spline smoothing kernel of Parshikov & Medin (2002), eq. (47),
   and the particle diameter / smoothing distance of eqs. (48), (B.1).
------------------------------------------------------------------------- */

#ifndef RIEMANN_SPH_CORE_KERNEL_H
#define RIEMANN_SPH_CORE_KERNEL_H

#include <cmath>

namespace RiemannSPH {

// 1/N of eq. (47): N = 1.5 h (1D), 0.7 pi h^2 (2D), pi h^3 (3D).
template <int DIM> inline double kernel_inverse_norm(double h)
{
  static_assert(DIM >= 1 && DIM <= 3, "kernel dimension must be 1, 2 or 3");
  constexpr double pi = 3.14159265358979323846;
  if constexpr (DIM == 1)
    return 1.0 / (1.5 * h);
  else if constexpr (DIM == 2)
    return 1.0 / (0.7 * pi * h * h);
  else
    return 1.0 / (pi * h * h * h);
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

// W_ij of eq. (47).
template <int DIM> inline double kernel_value(double r, double h)
{
  return cubic_spline_shape(r / h) * kernel_inverse_norm<DIM>(h);
}

// W'_ij = dW/dphi of eqs. (6)-(16); grad_i W_ij = W' (r_i - r_j) / (h |r_i - r_j|), eq. (5).
template <int DIM> inline double kernel_derivative(double r, double h)
{
  return cubic_spline_shape_derivative(r / h) * kernel_inverse_norm<DIM>(h);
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
