// Kernel sampling (spacing sparsest): the eigenvalue ratio of the neighbours' second moment,
// the lopsidedness of the support, and the rule for the factor a on the kernel's diameter.
#include "core/kernel_sampling.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace RiemannSPH;

namespace {
template <int DIM>
std::vector<double> sums_of(const std::vector<std::vector<double>> &offsets, double a_j = 1.0)
{
  std::vector<double> sums(sampling_columns<DIM>(), 0.0);
  for (const auto &r : offsets) add_sample<DIM>(sums.data(), r.data(), 1.0, a_j);
  return sums;
}
}    // namespace

TEST(KernelSampling, SquareAndCubicShellsSampleEveryDirection)
{
  // the nearest shells of the square and simple cubic lattices: T is a multiple of I
  const auto square = sums_of<2>({{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}});
  EXPECT_NEAR(moment_ratio<2>(square.data()), 1.0, 1e-15);
  EXPECT_NEAR(lopsidedness<2>(square.data(), 1.0), 0.0, 1e-15);
  const auto cubic =
      sums_of<3>({{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}});
  EXPECT_NEAR(moment_ratio<3>(cubic.data()), 1.0, 1e-15);
  EXPECT_NEAR(lopsidedness<3>(cubic.data(), 1.0), 0.0, 1e-15);
}

TEST(KernelSampling, NeighboursOnALineOrInAPlaneSampleNoDirectionAcross)
{
  // a compressed row (2D) or plane (3D) alone: the smallest eigenvalue is 0
  const auto row = sums_of<2>({{0.25, 0, 0}, {-0.25, 0, 0}, {0.5, 0, 0}, {-0.5, 0, 0}});
  EXPECT_NEAR(moment_ratio<2>(row.data()), 0.0, 1e-15);
  const auto plane = sums_of<3>({{0.3, 0.2, 0}, {-0.3, 0.1, 0}, {0.1, -0.4, 0}, {0, 0.5, 0}});
  EXPECT_NEAR(moment_ratio<3>(plane.data()), 0.0, 1e-14);
}

TEST(KernelSampling, RatioOfATiltedAnisotropicMomentIsItsEigenvalueRatio)
{
  // the 3D eigenvalues of T = R diag(4, 2, 1) R^T for a rotation R about z by 30 degrees,
  // built from three pairs of offsets along R's columns with weights 2, 1, 0.5
  const double c = std::cos(M_PI / 6.0), s = std::sin(M_PI / 6.0);
  std::vector<double> sums(sampling_columns<3>(), 0.0), planar(sampling_columns<2>(), 0.0);
  const double axes[3][3] = {{c, s, 0}, {-s, c, 0}, {0, 0, 1}};
  const double weight[3] = {2.0, 1.0, 0.5};
  for (int k = 0; k < 3; k++)
    for (double sign : {1.0, -1.0}) {
      const double r[3] = {sign * axes[k][0], sign * axes[k][1], sign * axes[k][2]};
      add_sample<3>(sums.data(), r, weight[k], 1.0);
      add_sample<2>(planar.data(), r, weight[k], 1.0);    // x and y only
    }
  EXPECT_NEAR(moment_ratio<3>(sums.data()), 0.5 / 2.0, 1e-12);
  EXPECT_NEAR(moment_ratio<2>(planar.data()), 1.0 / 2.0, 1e-12);    // the x-y block: 2 and 1
}

TEST(KernelSampling, AFreeSurfaceIsLopsided)
{
  // a half-space's neighbours: the first moment points inward, about half h per weight
  const auto half = sums_of<2>({{-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {-1, 1, 0}, {-1, -1, 0}});
  EXPECT_NEAR(lopsidedness<2>(half.data(), 1.0), 3.0 / 5.0, 1e-15);
  const auto half3 = sums_of<3>({{-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {-1, 1, 0}, {-1, -1, 0}});
  EXPECT_NEAR(lopsidedness<3>(half3.data(), 1.0), 3.0 / 5.0, 1e-15);
  EXPECT_EQ(lopsidedness<2>(std::vector<double>(sampling_columns<2>(), 0.0).data(), 1.0), 1.0);
}

TEST(KernelSampling, FactorGrowsWhereTheSupportMissesADirectionAndReturnsToOne)
{
  const KernelSampling k;
  const double full = 1.0 + k.growth_step;
  EXPECT_DOUBLE_EQ(next_kernel_factor(1.0, 0.0, 0.0, k), full);
  EXPECT_DOUBLE_EQ(next_kernel_factor(1.0, 0.0, 0.5, k), 1.0);    // lopsided: no growth
  EXPECT_DOUBLE_EQ(next_kernel_factor(1.3, 0.8, 0.0, k), 1.3);    // in the band: stays
  EXPECT_DOUBLE_EQ(next_kernel_factor(1.3, 1.0, 0.0, k), 1.3 / full);
  EXPECT_DOUBLE_EQ(next_kernel_factor(1.01, 1.0, 0.0, k), 1.0);    // never below 1
  EXPECT_DOUBLE_EQ(next_kernel_factor(k.largest, 0.0, 0.0, k), k.largest);
  // half-way into the ramp below ratio_low: half the rate
  EXPECT_DOUBLE_EQ(next_kernel_factor(1.0, k.ratio_low - 0.5 * k.ramp, 0.0, k),
                   1.0 + 0.5 * k.growth_step);
}

TEST(KernelSampling, FactorIsContinuousInTheRatioAndTheLopsidedness)
{
  // round-off in the sums moves a by round-off: no jump anywhere, in particular at the bounds
  const KernelSampling k;
  for (double ratio = 0.0; ratio <= 1.0; ratio += 0.01)
    for (double lop = 0.0; lop <= 0.5; lop += 0.01) {
      const double a = next_kernel_factor(1.2, ratio, lop, k);
      EXPECT_NEAR(next_kernel_factor(1.2, ratio + 1e-12, lop, k), a, 1e-9);
      EXPECT_NEAR(next_kernel_factor(1.2, ratio, lop + 1e-12, k), a, 1e-9);
    }
}

TEST(KernelSampling, NeighbourhoodFactorIsTheKernelWeightedMean)
{
  // self weight 2 at a = 1, neighbours of total weight 4 at a = 1.5: (2 + 6) / 6
  const auto sums = sums_of<2>({{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}}, 1.5);
  EXPECT_NEAR(neighbourhood_factor(sums.data(), 2.0, 1.0), 8.0 / 6.0, 1e-15);
}
