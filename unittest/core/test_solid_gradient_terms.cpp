// The elastic terms of method muscl from the corrected velocity gradient
// (core/solid_gradient_terms.h), against closed forms.
#include "core/solid_gradient_terms.h"

#include <gtest/gtest.h>

using namespace RiemannSPH;

// g[3 a + b] = d v_a / d x_b of the rigid rotation v = Omega x r
static void rigid_rotation(const Vec3 &omega, double *g)
{
  const double w[9] = {0.0, -omega.z, omega.y, omega.z, 0.0, -omega.x, -omega.y, omega.x, 0.0};
  for (int k = 0; k < 9; k++) g[k] = w[k];
}

// A rigid rotation strains nothing and turns the deviator at its angular velocity.
TEST(SolidGradientTerms, RigidRotationHasNoStrainRate)
{
  const Vec3 omega{0.3, -1.2, 2.5};
  double g[9];
  rigid_rotation(omega, g);
  const SymTensor d = deviatoric_strain_rate(g);
  for (double v : {d.xx, d.yy, d.zz, d.xy, d.xz, d.yz}) EXPECT_EQ(v, 0.0);
  EXPECT_EQ(velocity_divergence(g), 0.0);
  const Vec3 w = rotation_rate(g);
  EXPECT_DOUBLE_EQ(w.x, omega.x);
  EXPECT_DOUBLE_EQ(w.y, omega.y);
  EXPECT_DOUBLE_EQ(w.z, omega.z);
  // and does no work against any stress
  EXPECT_DOUBLE_EQ(stress_power(2.0, {1.0, -0.4, -0.6, 0.7, -0.2, 0.3}, g), 0.0);
}

// Uniaxial strain rate e along x: dev = e (2/3, -1/3, -1/3), div = e; the stress power of
// sigma_xx = -P + S_xx is sigma_xx e.
TEST(SolidGradientTerms, UniaxialStrainRate)
{
  const double e = 0.7;
  const double g[9] = {e, 0, 0, 0, 0, 0, 0, 0, 0};
  const SymTensor d = deviatoric_strain_rate(g);
  EXPECT_DOUBLE_EQ(d.xx, 2.0 * e / 3.0);
  EXPECT_DOUBLE_EQ(d.yy, -e / 3.0);
  EXPECT_DOUBLE_EQ(d.zz, -e / 3.0);
  EXPECT_DOUBLE_EQ(velocity_divergence(g), e);
  const SymTensor s{1.5, -0.5, -1.0, 0.2, 0.1, 0.0};
  EXPECT_DOUBLE_EQ(stress_power(3.0, s, g), (-3.0 + 1.5) * e);
}

// Simple shear v_x = k y: strain rate k/2 in xy, rotation rate -k/2 about z, and the
// stress power 2 S_xy (k/2) = S_xy k.
TEST(SolidGradientTerms, SimpleShearSplitsIntoStrainAndRotation)
{
  const double k = 4.0;
  const double g[9] = {0, k, 0, 0, 0, 0, 0, 0, 0};
  const SymTensor d = deviatoric_strain_rate(g);
  EXPECT_DOUBLE_EQ(d.xy, 0.5 * k);
  EXPECT_DOUBLE_EQ(d.xx, 0.0);
  EXPECT_DOUBLE_EQ(rotation_rate(g).z, -0.5 * k);
  EXPECT_DOUBLE_EQ(stress_power(1.0, {0, 0, 0, 0.25, 0, 0}, g), 0.25 * k);
}

// With L = I the Bonet-Lok share is the stress vector on the plane of d, times |d|.
TEST(SolidGradientTerms, CorrectedStressVectorWithoutCorrection)
{
  const double identity[6] = {1, 1, 1, 0, 0, 0};
  const SymTensor s{1.0, -0.5, -0.5, 0.3, 0.0, 0.2};
  const Vec3 d{2.0, 0.0, 0.0};
  const Vec3 t = corrected_stress_vector(4.0, s, identity, d);
  EXPECT_DOUBLE_EQ(t.x, 2.0 * (1.0 - 4.0));
  EXPECT_DOUBLE_EQ(t.y, 2.0 * 0.3);
  EXPECT_DOUBLE_EQ(t.z, 0.0);
}

// The upwind part of (23)-(24): for equal impedances Z (U^R - U^L) / 2, compressive (< 0)
// where the sides approach, and nothing across a void (Z = 0).
TEST(SolidGradientTerms, NormalDissipationIsTheAcousticUpwindPart)
{
  EXPECT_DOUBLE_EQ(normal_contact_dissipation(2.0, 2.0, 1.0, -1.0), -2.0);
  EXPECT_DOUBLE_EQ(normal_contact_dissipation(1.0, 3.0, 0.0, 2.0), 0.75 * 2.0);
  EXPECT_EQ(normal_contact_dissipation(0.0, 0.0, 1.0, -1.0), 0.0);
}
