/* -*- c++ -*- ----------------------------------------------------------
   Riemann SPH plugin for LAMMPS: physics core (no LAMMPS dependencies).

   The stable Courant factor beta of the time step (B.17) for the paper's
   scheme (method paper, the explicit update (B.11)-(B.16)) with the 1D
   kernel, from a von Neumann analysis of the scheme linearised about a
   lattice at rest (doc/theory.md section 17).  With h = D each particle
   has two neighbours; a Fourier mode of the density, the velocity and the
   particle positions grows by the spectral radius of a 3x3 amplification
   matrix per step.  The acoustic contact terms alone are stable up to
   beta = 1; the pressure P0 acting through the position-dependent kernel
   gradient (the 1/(rho_i rho_j) factor and W'' of (15)) adds a mode that
   grows once
       beta > rho C^2 / (2 P0)   (gamma / 2 for an ideal gas),
   so the paper's 0.8 is unstable for gamma < 1.6 (air: 0.7).  The
   fix's default takes a margin below this limit.
------------------------------------------------------------------------- */

#ifndef RIEMANN_SPH_CORE_COURANT_LIMIT_H
#define RIEMANN_SPH_CORE_COURANT_LIMIT_H

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>

namespace RiemannSPH {

// the limit beta_max = min(1, rho C^2 / (2 P)) of the paper's scheme with the 1D kernel at a
// state of pressure P, density rho and sound speed C (no limit from P <= 0: 1)
inline double paper_euler_courant_limit_1d(double pressure, double rho, double sound_speed)
{
  if (!(pressure > 0.0)) return 1.0;
  return std::min(1.0, rho * sound_speed * sound_speed / (2.0 * pressure));
}

// the same for an ideal gas, whatever its state: rho C^2 / P = gamma, so min(1, gamma / 2)
inline double paper_euler_courant_limit_1d(double gamma)
{
  return std::min(1.0, 0.5 * gamma);
}

// the amplification matrix of one euler step (B.11)-(B.16) of the linearised 1D scheme, kernel
// (47) with h = D, for the Fourier mode of phase theta per spacing, in units D = C = rho = 1,
// P = p_over_rho_c2, dt = beta; the state is (density, velocity, position) of the mode
using Amplification = std::array<std::array<std::complex<double>, 3>, 3>;

inline Amplification paper_euler_amplification_1d(double beta, double theta, double p_over_rho_c2)
{
  using C = std::complex<double>;
  const double s2 = std::sin(0.5 * theta) * std::sin(0.5 * theta);
  const C central(0.0, std::sin(theta));    // (f_{i+1} - f_{i-1}) / 2
  const double second = -4.0 * s2;          // f_{i+1} - 2 f_i + f_{i-1}
  const double p0 = p_over_rho_c2;
  // rates: (14) with the acoustic U*, (15) with the acoustic P* and the kernel at r = h = D:
  // dW/dr = -1/(2 D^2), d2W/dr2 = 1/D^3, dW'/dh = 0
  C rate[3][3] = {};
  rate[0][0] = 0.5 * second;    // the pressure diffusion of U*: (rho/D) (C^2/(2Z)) d2 rho
  rate[0][1] = -central;        // the central divergence
  rate[1][0] = -central + 2.0 * p0 * central;    // -C^2 d rho / rho and P0 d(1/(rho_i rho_j))
  rate[1][1] = -0.5 * -second;                   // the acoustic damping of P*: (Z/2) d2 U
  rate[1][2] = 2.0 * p0 * second;                // P0 W'' d2 x
  Amplification m{};
  for (int r = 0; r < 2; r++)
    for (int c = 0; c < 3; c++) m[r][c] = (r == c ? 1.0 : 0.0) + beta * rate[r][c];
  // (B.16): x += dt (U^n + U^{n+1}) / 2
  for (int c = 0; c < 3; c++)
    m[2][c] = (c == 2 ? 1.0 : 0.0) + 0.5 * beta * ((c == 1 ? 1.0 : 0.0) + m[1][c]);
  return m;
}

}    // namespace RiemannSPH

#endif
