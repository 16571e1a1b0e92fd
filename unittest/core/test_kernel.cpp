// Kernel (47) and the Wendland C2 kernel: normalisation, derivative, support, Fourier
// transform; diameters (B.1).
#include "core/kernel.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace RiemannSPH;

namespace {
constexpr double pi = 3.14159265358979323846;

// integral of W over its support in DIM dimensions by the midpoint rule in r
template <int DIM> double kernel_integral(double h, int n, KernelShape shape = KernelShape::CUBIC)
{
  const double rmax = kernel_support * h;
  const double dr = rmax / n;
  double sum = 0.0;
  for (int k = 0; k < n; k++) {
    const double r = (k + 0.5) * dr;
    double measure = 2.0;    // 1D: both sides
    if (DIM == 2) measure = 2.0 * pi * r;
    if (DIM == 3) measure = 4.0 * pi * r * r;
    sum += kernel_value<DIM>(r, h, shape) * measure * dr;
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

TEST(Kernel, WendlandNormalisedToOneIn1D2D3D)
{
  // the norms 5/(8h), 7/(4 pi h^2), 21/(16 pi h^3) of kernel.h, by quadrature (the midpoint
  // rule on a polynomial: error O(n^-2))
  for (double h : {0.3, 1.0, 2.5}) {
    EXPECT_NEAR(kernel_integral<1>(h, 20000, KernelShape::WENDLAND), 1.0, 1e-8);
    EXPECT_NEAR(kernel_integral<2>(h, 20000, KernelShape::WENDLAND), 1.0, 1e-8);
    EXPECT_NEAR(kernel_integral<3>(h, 20000, KernelShape::WENDLAND), 1.0, 1e-8);
  }
}

template <int DIM> void expect_wendland_derivative()
{
  const double eps = 1e-6;
  for (double phi = 0.0; phi < 2.0; phi += 0.0731) {
    const double fd = (wendland_shape<DIM>(phi + eps) - wendland_shape<DIM>(std::fabs(phi - eps))) /
        (phi > eps ? 2.0 * eps : phi + eps);
    EXPECT_NEAR(wendland_shape_derivative<DIM>(phi), fd, 1e-9) << DIM << "D, phi = " << phi;
    EXPECT_LE(wendland_shape_derivative<DIM>(phi), 0.0);
    const double h = 0.8, r = phi * h;
    const double fdw = (kernel_value<DIM>(r + eps * h, h, KernelShape::WENDLAND) -
                        kernel_value<DIM>(std::fabs(r - eps * h), h, KernelShape::WENDLAND)) /
        (phi > eps ? 2.0 * eps : phi + eps);
    EXPECT_NEAR(kernel_derivative<DIM>(r, h, KernelShape::WENDLAND), fdw, 1e-8);
  }
}

TEST(Kernel, WendlandDerivativeMatchesFiniteDifference)
{
  expect_wendland_derivative<1>();
  expect_wendland_derivative<2>();
  expect_wendland_derivative<3>();
}

TEST(Kernel, WendlandShapeAndSupport)
{
  EXPECT_DOUBLE_EQ(wendland_shape<1>(0.0), 1.0);
  EXPECT_DOUBLE_EQ(wendland_shape<2>(0.0), 1.0);
  EXPECT_DOUBLE_EQ(wendland_shape<3>(0.0), 1.0);
  EXPECT_DOUBLE_EQ(wendland_shape<2>(1.0), 0.0625 * 3.0);    // q = 1/2: (1/2)^4 (1 + 2)
  EXPECT_DOUBLE_EQ(wendland_shape<1>(1.0), 0.125 * 2.5);     // (1/2)^3 (1 + 3/2)
  for (double phi : {2.0, 2.5}) {
    EXPECT_DOUBLE_EQ(wendland_shape<2>(phi), 0.0);
    EXPECT_DOUBLE_EQ(wendland_shape_derivative<2>(phi), 0.0);
    EXPECT_DOUBLE_EQ(kernel_value<3>(phi, 1.0, KernelShape::WENDLAND), 0.0);
  }
  EXPECT_DOUBLE_EQ(wendland_shape_derivative<3>(0.0), 0.0);
  // C2 at the support: value and slope vanish
  EXPECT_NEAR(wendland_shape<3>(2.0 - 1e-4), 0.0, 1e-14);
  EXPECT_NEAR(wendland_shape_derivative<3>(2.0 - 1e-4), 0.0, 1e-10);
  // the default shape is the cubic spline (47)
  EXPECT_DOUBLE_EQ(kernel_value<2>(0.7, 1.1),
                   cubic_spline_shape(0.7 / 1.1) * kernel_inverse_norm<2>(1.1));
}

// Fourier transform of the radial kernel (h = 1) in 3D, 4 pi int r^2 W sin(kr)/(kr) dr, and in
// 2D, 2 pi int r W J0(kr) dr, by the midpoint rule
template <int DIM> double kernel_fourier(double k, KernelShape shape)
{
  const int n = 1000;
  const double dr = kernel_support / n;
  double sum = 0.0;
  for (int m = 0; m < n; m++) {
    const double r = (m + 0.5) * dr;
    const double w = kernel_value<DIM>(r, 1.0, shape);
    if (DIM == 3)
      sum += 4.0 * pi * r * r * w * std::sin(k * r) / (k * r) * dr;
    else
      sum += 2.0 * pi * r * w * std::cyl_bessel_j(0.0, k * r) * dr;
  }
  return sum;
}

TEST(Kernel, WendlandFourierTransformIsNonNegative)
{
  // Dehnen & Aly (2012) section 2.3: in standard SPH a kernel whose Fourier transform is
  // negative for some k lets a lattice pair (the pairing instability); the Wendland C2
  // transform is positive in 2D and 3D, that of the cubic spline (47) has negative lobes
  double wendland_min2 = 1.0, wendland_min3 = 1.0, cubic_min2 = 1.0, cubic_min3 = 1.0;
  for (double k = 0.1; k < 30.0; k += 0.1) {
    wendland_min2 = std::min(wendland_min2, kernel_fourier<2>(k, KernelShape::WENDLAND));
    wendland_min3 = std::min(wendland_min3, kernel_fourier<3>(k, KernelShape::WENDLAND));
    cubic_min2 = std::min(cubic_min2, kernel_fourier<2>(k, KernelShape::CUBIC));
    cubic_min3 = std::min(cubic_min3, kernel_fourier<3>(k, KernelShape::CUBIC));
  }
  EXPECT_GT(wendland_min2, -1e-7);
  EXPECT_GT(wendland_min3, -1e-7);
  EXPECT_LT(cubic_min2, -3e-4);
  EXPECT_LT(cubic_min3, -3e-4);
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

// The norms from 1/h (the pair loops' one division per kernel value) are the closed forms
// of (47) and of the Wendland C2 kernel, over nine decades of h
TEST(Kernel, NormsFromTheInverseSmoothingLength)
{
  for (double h : {1e-6, 0.37, 1.0, 2.5e3}) {
    const double cubic[3] = {1.0 / (1.5 * h), 1.0 / (0.7 * pi * h * h), 1.0 / (pi * h * h * h)};
    const double wendland[3] = {5.0 / (8.0 * h), 7.0 / (4.0 * pi * h * h),
                                21.0 / (16.0 * pi * h * h * h)};
    const double got_cubic[3] = {kernel_inverse_norm_of_inverse<1>(1.0 / h),
                                 kernel_inverse_norm_of_inverse<2>(1.0 / h),
                                 kernel_inverse_norm_of_inverse<3>(1.0 / h)};
    const double got_wendland[3] = {wendland_inverse_norm_of_inverse<1>(1.0 / h),
                                    wendland_inverse_norm_of_inverse<2>(1.0 / h),
                                    wendland_inverse_norm_of_inverse<3>(1.0 / h)};
    for (int d = 0; d < 3; d++) {
      EXPECT_NEAR(got_cubic[d], cubic[d], 1e-15 * cubic[d]) << "dimension " << d + 1;
      EXPECT_NEAR(got_wendland[d], wendland[d], 1e-15 * wendland[d]) << "dimension " << d + 1;
    }
  }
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
