// The stiffening of a corrected-gradient particle (core/correction_stiffness.h): the largest
// eigenvalue of a symmetric matrix against closed forms, and the factor of a lattice's free face
// against its bulk: the face's first-moment matrix loses exactly the half-space of neighbours
// across it (the row in its plane has no normal moment), so its normal moment is half the
// bulk's and sqrt(lambda_max(L)) sqrt(2) times larger.
#include "core/correction_stiffness.h"
#include "core/gradient.h"
#include "core/kernel.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace RiemannSPH;

TEST(CorrectionStiffness, LargestEigenvalueOfDiagonalAndRotatedMatrices)
{
  const double diagonal[6] = {0.5, 3.0, 2.0, 0.0, 0.0, 0.0};
  EXPECT_DOUBLE_EQ(largest_symmetric_eigenvalue(diagonal), 3.0);
  // diag(1, 4) in the xy plane turned by 30 degrees, 2 along z: eigenvalues 1, 4, 2
  const double c = std::cos(M_PI / 6.0), s = std::sin(M_PI / 6.0);
  const double turned[6] = {c * c + 4.0 * s * s, s * s + 4.0 * c * c, 2.0, 3.0 * c * s, 0.0, 0.0};
  EXPECT_NEAR(largest_symmetric_eigenvalue(turned), 4.0, 1e-13);
  // the all-ones matrix: eigenvalues 3, 0, 0
  const double ones[6] = {1.0, 1.0, 1.0, 1.0, 1.0, 1.0};
  EXPECT_NEAR(largest_symmetric_eigenvalue(ones), 3.0, 1e-13);
  // a repeated largest root: I + (1, 1, 0)(1, 1, 0)^T / 2 has eigenvalues 2, 1, 1
  const double rank_one[6] = {1.5, 1.5, 1.0, 0.5, 0.0, 0.0};
  EXPECT_NEAR(largest_symmetric_eigenvalue(rank_one), 2.0, 1e-13);
}

TEST(CorrectionStiffness, BulkAndIdentityKeepTheSoundSpeed)
{
  const double identity[6] = {1.0, 1.0, 1.0, 0.0, 0.0, 0.0};
  EXPECT_DOUBLE_EQ(correction_speed_factor(identity), 1.0);
  // a compressed neighbourhood (M > I, L < I) does not lengthen the step
  const double compressed[6] = {0.8, 0.9, 0.95, 0.0, 0.0, 0.0};
  EXPECT_DOUBLE_EQ(correction_speed_factor(compressed), 1.0);
}

// M = sum_j V_j |W'|/(h r) d (x) d over a square lattice of spacing 1 with the cubic spline at
// h = 1.5 (method muscl's 2D smoothing), for the particle at the origin, keeping the neighbours
// with x >= x_min
static void square_lattice_moments(int x_min, double *m)
{
  const double h = 1.5;
  for (int k = 0; k < 6; k++) m[k] = 0.0;
  for (int ix = x_min; ix <= 3; ix++)
    for (int iy = -3; iy <= 3; iy++) {
      const double r = std::hypot(ix, iy);
      if (r == 0.0 || r >= 2.0 * h) continue;
      const double w = std::fabs(kernel_derivative<2>(r, h)) / (h * r);
      const double d[3] = {double(ix), double(iy), 0.0};
      double dd[6];
      outer_self(d, dd);
      for (int k = 0; k < 6; k++) m[k] += w * dd[k];
    }
}

TEST(CorrectionStiffness, AFreeFaceIsSqrtTwoStifferThanTheBulk)
{
  double bulk[6], face[6];
  square_lattice_moments(-3, bulk);
  square_lattice_moments(0, face);
  ASSERT_TRUE(invert_moment_matrix<2>(bulk, 0.01));
  ASSERT_TRUE(invert_moment_matrix<2>(face, 0.01));
  EXPECT_NEAR(bulk[0], bulk[1], 1e-14);    // the bulk's L is isotropic
  EXPECT_NEAR(face[0], 2.0 * bulk[0], 1e-13);
  // the normal is the face's stiffest direction: its factor is sqrt(2) times that of the bulk's
  // in-plane directions (L_xx of the bulk is 1/1.0067: the lattice sum of the spline at 1.5)
  EXPECT_NEAR(largest_symmetric_eigenvalue(face), face[0], 1e-13);
  EXPECT_NEAR(correction_speed_factor(face), std::sqrt(2.0 * bulk[0]), 1e-13);
}
