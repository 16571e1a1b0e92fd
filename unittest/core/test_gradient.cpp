// Correction matrices (core/gradient.h): the inverse of the first-moment matrix.
#include "core/gradient.h"

#include <gtest/gtest.h>

using namespace RiemannSPH;

// M times its inverse is the identity (a full 3x3 case with off-diagonal entries).
TEST(Gradient, InverseOfAMomentMatrix)
{
  const double m[6] = {1.2, 0.9, 1.1, 0.1, -0.05, 0.2};
  double l[6];
  for (int k = 0; k < 6; k++) l[k] = m[k];
  ASSERT_TRUE(invert_moment_matrix<3>(l));
  const double cols[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (const auto &e : cols) {
    double le[3], mle[3];
    symmetric_times(l, e, le);
    symmetric_times(m, le, mle);
    for (int a = 0; a < 3; a++) EXPECT_NEAR(mle[a], e[a], 1e-14);
  }
}

// A 1D moment 0.8 (a stretched lattice, tools/kernel_moments.py) becomes 1/0.8; the unused
// directions are the identity.
TEST(Gradient, LowerDimensionsPadWithTheIdentity)
{
  double a[6] = {0.8, 0.0, 0.0, 0.0, 0.0, 0.0};
  ASSERT_TRUE(invert_moment_matrix<1>(a));
  EXPECT_DOUBLE_EQ(a[0], 1.25);
  EXPECT_DOUBLE_EQ(a[1], 1.0);
  EXPECT_DOUBLE_EQ(a[2], 1.0);
}

// A particle with too few neighbours (det M below the floor) keeps the plain kernel gradient.
TEST(Gradient, DegenerateMomentsFallBackToTheIdentity)
{
  double a[6] = {0.5, 0.9, 1.0, 0.0, 0.0, 0.0};
  EXPECT_FALSE(invert_moment_matrix<3>(a));
  for (int k = 0; k < 3; k++) EXPECT_EQ(a[k], 1.0);
  for (int k = 3; k < 6; k++) EXPECT_EQ(a[k], 0.0);
}

// e . (G d) of a rigid rotation about z is zero for e along d (the rotation moves the ends
// of d apart tangentially only); of a uniaxial strain rate along x it is the rate d_x e_x.
TEST(Gradient, ProjectedChangeOfAVelocityGradient)
{
  const double rotation[9] = {0, -2, 0, 2, 0, 0, 0, 0, 0};
  const double e[3] = {0.5, 0.5, 0.0}, d[3] = {2.0, 2.0, 0.0};
  EXPECT_DOUBLE_EQ(projected_change(rotation, e, d), 0.0);
  const double stretch[9] = {3, 0, 0, 0, 0, 0, 0, 0, 0};
  EXPECT_DOUBLE_EQ(projected_change(stretch, e, d), 3.0 * 2.0 * 0.5);
}

// In the plane z = 0 (a 2d simulation) the in-plane form reads the xx, xy, yx, yy entries only
// and gives e . (G d) of the full form, whatever the z row and column hold.
TEST(Gradient, InPlaneProjectedChangeIsTheFullOneForPlanarVectors)
{
  const double g[9] = {1.5, -0.7, 9.0, 0.3, 2.2, -8.0, 7.0, 6.0, 5.0};
  const double e[3] = {0.6, 0.8, 0.0}, d[3] = {-1.2, 0.4, 0.0};
  const double expected = 0.6 * (1.5 * -1.2 + -0.7 * 0.4) + 0.8 * (0.3 * -1.2 + 2.2 * 0.4);
  EXPECT_DOUBLE_EQ(projected_change<2>(g, e, d), expected);
  EXPECT_DOUBLE_EQ(projected_change<3>(g, e, d), expected);
}
