// Kernel (47): normalisation, derivative, support; diameters (B.1).
#include "core/kernel.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace RiemannSPH;

namespace {
constexpr double pi = 3.14159265358979323846;

// integral of W over its support in DIM dimensions by the midpoint rule in r
template <int DIM> double kernel_integral(double h, int n)
{
  const double rmax = kernel_support * h;
  const double dr = rmax / n;
  double sum = 0.0;
  for (int k = 0; k < n; k++) {
    const double r = (k + 0.5) * dr;
    double measure = 2.0;    // 1D: both sides
    if (DIM == 2) measure = 2.0 * pi * r;
    if (DIM == 3) measure = 4.0 * pi * r * r;
    sum += kernel_value<DIM>(r, h) * measure * dr;
  }
  return sum;
}
}    // namespace

TEST(Kernel, NormalisedToOneIn1D2D3D)
{
  // midpoint rule on a piecewise cubic: error O(n^-2) ~ 1e-8 at n = 20000
  for (double h : {0.3, 1.0, 2.5}) {
    EXPECT_NEAR(kernel_integral<1>(h, 20000), 1.0, 1e-8);
    EXPECT_NEAR(kernel_integral<2>(h, 20000), 1.0, 1e-8);
    EXPECT_NEAR(kernel_integral<3>(h, 20000), 1.0, 1e-8);
  }
}

TEST(Kernel, DerivativeMatchesFiniteDifference)
{
  const double eps = 1e-6;
  for (double phi = 0.05; phi < 2.0; phi += 0.0731) {
    const double fd = (cubic_spline_shape(phi + eps) - cubic_spline_shape(phi - eps)) / (2.0 * eps);
    // central difference error ~ eps^2 * W''' ~ 1e-12
    EXPECT_NEAR(cubic_spline_shape_derivative(phi), fd, 1e-9) << "phi = " << phi;
  }
}

TEST(Kernel, ContinuousAtKnotsAndVanishesAtSupport)
{
  EXPECT_NEAR(cubic_spline_shape(1.0 - 1e-14), cubic_spline_shape(1.0), 1e-12);
  EXPECT_NEAR(cubic_spline_shape_derivative(1.0 - 1e-14), cubic_spline_shape_derivative(1.0),
              1e-12);
  EXPECT_DOUBLE_EQ(cubic_spline_shape(1.0), 0.25);
  EXPECT_DOUBLE_EQ(cubic_spline_shape(2.0), 0.0);
  EXPECT_DOUBLE_EQ(cubic_spline_shape_derivative(2.0), 0.0);
  EXPECT_DOUBLE_EQ(cubic_spline_shape_derivative(0.0), 0.0);
  for (double phi = 0.0; phi < 2.0; phi += 0.01) EXPECT_LE(cubic_spline_shape_derivative(phi), 0.0);
}

TEST(Kernel, NormMatchesPaper)
{
  const double h = 0.7;
  EXPECT_DOUBLE_EQ(kernel_inverse_norm<1>(h), 1.0 / (1.5 * h));
  EXPECT_DOUBLE_EQ(kernel_inverse_norm<2>(h), 1.0 / (0.7 * pi * h * h));
  EXPECT_DOUBLE_EQ(kernel_inverse_norm<3>(h), 1.0 / (pi * h * h * h));
}

TEST(Kernel, DiameterFromMassAndDensity)
{
  EXPECT_DOUBLE_EQ(particle_diameter<1>(3.0, 1.5), 2.0);
  EXPECT_DOUBLE_EQ(particle_diameter<2>(8.0, 2.0), 2.0);
  EXPECT_NEAR(particle_diameter<3>(16.0, 2.0), 2.0, 1e-15);
  EXPECT_DOUBLE_EQ(pair_smoothing_length(1.0, 3.0), 2.0);
}

// On a uniform 1D lattice with D = h = dx the kernel (47) is the cubic B-spline
// on its own knots, which reproduces constants and linear functions exactly at
// every point x, on or between the lattice sites: sum m/rho W = 1, the sum of
// m/rho grad W vanishes (it is the gradient of that constant), and the
// gradient of the linear field, sum m/rho (x_k - x) dW/dx, is 1 (to round-off).
TEST(Kernel, LatticePartitionOfUnity1D)
{
  const double dx = 0.01;
  for (double offset : {0.0, 0.1, 0.37, 0.5, 0.83}) {
    const double x = offset * dx;
    double sum = 0.0, gradient = 0.0, linear_gradient = 0.0;
    for (int k = -5; k <= 5; k++) {
      const double d = x - k * dx, r = std::fabs(d);
      sum += dx * kernel_value<1>(r, dx);
      // grad W(x - x_k) = W' (x - x_k) / (h r), eq. (5)
      const double dwdx = r > 0.0 ? kernel_derivative<1>(r, dx) * d / (dx * r) : 0.0;
      gradient += dx * dwdx;
      linear_gradient += dx * (k * dx - x) * dwdx;
    }
    EXPECT_NEAR(sum, 1.0, 1e-12) << "offset " << offset;
    EXPECT_NEAR(gradient, 0.0, 1e-12 / dx) << "offset " << offset;
    EXPECT_NEAR(linear_gradient, 1.0, 1e-12) << "offset " << offset;
  }
}
