// Courant limit of the paper's 1D scheme: the von Neumann amplification matrix of
// core/courant_limit.h has spectral radius <= 1 over all modes exactly up to
// beta = rho C^2 / (2 P) (gamma / 2 for an ideal gas), and above it a mode grows.
#include "core/courant_limit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>

using namespace RiemannSPH;

namespace {
using C = std::complex<double>;

// eigenvalues of a 3x3 matrix: the roots of its characteristic polynomial (Durand-Kerner)
double spectral_radius(const Amplification &m)
{
  const C tr = m[0][0] + m[1][1] + m[2][2];
  const C minors = m[0][0] * m[1][1] - m[0][1] * m[1][0] + m[0][0] * m[2][2] - m[0][2] * m[2][0] +
      m[1][1] * m[2][2] - m[1][2] * m[2][1];
  const C det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
      m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
      m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  auto p = [&](C z) {
    return ((z - tr) * z + minors) * z - det;
  };
  C z[3] = {C(0.4, 0.9), C(0.4, 0.9) * C(0.4, 0.9), C(0.4, 0.9) * C(0.4, 0.9) * C(0.4, 0.9)};
  for (int it = 0; it < 500; it++)
    for (int k = 0; k < 3; k++) {
      C denominator = 1.0;
      for (int l = 0; l < 3; l++)
        if (l != k) denominator *= z[k] - z[l];
      z[k] -= p(z[k]) / denominator;
    }
  return std::max({std::abs(z[0]), std::abs(z[1]), std::abs(z[2])});
}

double largest_growth(double beta, double p_over_rho_c2)
{
  double g = 0.0;
  const double pi = 3.14159265358979323846;
  for (int k = 1; k <= 400; k++)
    g = std::max(
        g, spectral_radius(paper_euler_amplification_1d(beta, pi * k / 400.0, p_over_rho_c2)));
  return g;
}
}    // namespace

TEST(CourantLimit, ClosedFormOfTheIdealGas)
{
  for (double gamma : {1.1, 1.4, 5.0 / 3.0, 3.0}) {
    const double rho = 1.3, p = 2.0, c = std::sqrt(gamma * p / rho);
    EXPECT_NEAR(paper_euler_courant_limit_1d(p, rho, c), std::min(1.0, 0.5 * gamma), 1e-14);
    EXPECT_NEAR(paper_euler_courant_limit_1d(gamma), std::min(1.0, 0.5 * gamma), 1e-14);
  }
  EXPECT_EQ(paper_euler_courant_limit_1d(0.0, 1000.0, 1500.0), 1.0);    // a liquid at rest
}

TEST(CourantLimit, AmplificationIsStableUpToTheLimitAndGrowsBeyond)
{
  for (double gamma : {1.1, 1.4, 5.0 / 3.0}) {
    const double limit = 0.5 * gamma;
    EXPECT_LE(largest_growth(0.98 * limit, 1.0 / gamma), 1.0 + 1e-9) << gamma;
    EXPECT_GT(largest_growth(1.02 * limit, 1.0 / gamma), 1.0 + 1e-4) << gamma;
  }
  // the acoustic terms alone (no pressure at rest) are stable up to beta = 1
  EXPECT_LE(largest_growth(1.0, 0.0), 1.0 + 1e-9);
}
