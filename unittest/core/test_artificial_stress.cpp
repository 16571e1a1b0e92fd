// The artificial stress of core/artificial_stress.h against its closed forms: R of a
// uniaxial tension in any frame, nothing under compression, the tensile part alone of a
// mixed state, the weight (f^n - 1 of GMS 4.9 for close pairs), and the pair term: a central repulsion whose work the
// internal energies take exactly.
#include "core/artificial_stress.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace RiemannSPH;

namespace {

constexpr double kEpsilon = 0.3;

// the stress s n n (uniaxial along the unit vector n) as pressure and deviator
void uniaxial(double s, const Vec3 &n, double &pressure, SymTensor &deviator)
{
  pressure = -s / 3.0;
  deviator = {s * n.x * n.x + pressure,
              s * n.y * n.y + pressure,
              s * n.z * n.z + pressure,
              s * n.x * n.y,
              s * n.x * n.z,
              s * n.y * n.z};
}

void expect_tensor_near(const SymTensor &a, const SymTensor &b, double tol)
{
  EXPECT_NEAR(a.xx, b.xx, tol);
  EXPECT_NEAR(a.yy, b.yy, tol);
  EXPECT_NEAR(a.zz, b.zz, tol);
  EXPECT_NEAR(a.xy, b.xy, tol);
  EXPECT_NEAR(a.xz, b.xz, tol);
  EXPECT_NEAR(a.yz, b.yz, tol);
}

}    // namespace

TEST(ArtificialStress, UniaxialTensionInAnyFrame)
{
  const double s = 2.0e6, rho = 1000.0;
  const double c = std::cos(0.7), sn = std::sin(0.7);
  for (const Vec3 &n : {Vec3{1.0, 0.0, 0.0}, Vec3{c, sn, 0.0}, Vec3{c * 0.6, sn * 0.6, 0.8}}) {
    double p;
    SymTensor dev;
    uniaxial(s, n, p, dev);
    const double k = -kEpsilon * s / (rho * rho);    // R = -epsilon s / rho^2 n n
    const SymTensor expected{k * n.x * n.x, k * n.y * n.y, k * n.z * n.z,
                             k * n.x * n.y, k * n.x * n.z, k * n.y * n.z};
    expect_tensor_near(artificial_stress(p, dev, rho, kEpsilon), expected, 1e-12 * std::fabs(k));
  }
}

TEST(ArtificialStress, NoneUnderCompression)
{
  // hydrostatic compression, and a uniaxial compression with a deviator
  const SymTensor zero{0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  const SymTensor r = artificial_stress(5.0e6, zero, 1000.0, kEpsilon);
  EXPECT_EQ(r.xx, 0.0);
  EXPECT_EQ(r.yy, 0.0);
  EXPECT_EQ(r.zz, 0.0);
  double p;
  SymTensor dev;
  uniaxial(-3.0e6, {0.6, 0.8, 0.0}, p, dev);
  expect_tensor_near(artificial_stress(p, dev, 1000.0, kEpsilon), zero, 0.0);
}

// Pressure with shear that keeps every principal stress compressive: the Gershgorin bound
// (each diagonal stress plus its row's shears <= 0) decides without the decomposition, and
// its answer is the decomposition's (largest principal stress < 0)
TEST(ArtificialStress, NoneUnderPressureWithShear)
{
  const double p = 5.0e6;
  const SymTensor dev{1.0e6, -0.4e6, -0.6e6, 1.5e6, 0.8e6, -1.2e6};
  Eigen::Matrix3d sigma;
  sigma << dev.xx - p, dev.xy, dev.xz, dev.xy, dev.yy - p, dev.yz, dev.xz, dev.yz, dev.zz - p;
  ASSERT_LT(Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(sigma).eigenvalues()(2), 0.0);
  const SymTensor zero{0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  expect_tensor_near(artificial_stress(p, dev, 1000.0, kEpsilon), zero, 0.0);
  // the same shears under a lower pressure: one principal stress turns tensile
  const SymTensor r = artificial_stress(0.5e6, dev, 1000.0, kEpsilon);
  EXPECT_LT(r.xx + r.yy + r.zz, 0.0);    // R = -epsilon sigma_t / rho^2 n n^T
}

TEST(ArtificialStress, TensilePartOfAMixedState)
{
  // principal stresses +2, -5, -1 (MPa) along axes turned by 30 degrees about z: only the
  // tensile one enters
  const double a = 3.14159265358979323846 / 6.0;
  const Vec3 n1{std::cos(a), std::sin(a), 0.0}, n2{-std::sin(a), std::cos(a), 0.0};
  const double s1 = 2.0e6, s2 = -5.0e6, s3 = -1.0e6, rho = 2700.0;
  const double sxx = s1 * n1.x * n1.x + s2 * n2.x * n2.x;
  const double syy = s1 * n1.y * n1.y + s2 * n2.y * n2.y;
  const double sxy = s1 * n1.x * n1.y + s2 * n2.x * n2.y;
  const double p = -(sxx + syy + s3) / 3.0;
  const SymTensor dev{sxx + p, syy + p, s3 + p, sxy, 0.0, 0.0};
  const double k = -kEpsilon * s1 / (rho * rho);
  const SymTensor expected{k * n1.x * n1.x, k * n1.y * n1.y, 0.0, k * n1.x * n1.y, 0.0, 0.0};
  expect_tensor_near(artificial_stress(p, dev, rho, kEpsilon), expected, 1e-12 * std::fabs(k));
}

TEST(ArtificialStress, WeightActsOnlyOnPairsCloserThanTheSpacing)
{
  const double h = 1.5, dp = 1.0;
  // zero at and beyond the spacing: a smooth field's pairs carry no artificial stress
  EXPECT_EQ(artificial_stress_weight(dp, h, dp), 0.0);
  EXPECT_EQ(artificial_stress_weight(1.3, h, dp), 0.0);
  EXPECT_EQ(artificial_stress_weight(2.0 * h, h, dp), 0.0);
  // closer: (W(r) / W(dp))^4 - 1 with the shape of (47), growing as the pair closes
  const double ratio = cubic_spline_shape(0.5 / h) / cubic_spline_shape(dp / h);
  EXPECT_NEAR(artificial_stress_weight(0.5, h, dp), std::pow(ratio, 4) - 1.0, 1e-14);
  EXPECT_GT(artificial_stress_weight(0.5, h, dp), artificial_stress_weight(0.8, h, dp));
  // near the spacing it starts with GMS's slope n W'/W (W' < 0 at dp: the weight rises as
  // r falls)
  const double dr = 1e-6;
  const double slope = -artificial_stress_weight(dp - dr, h, dp) / dr;
  const double expected =
      4.0 * cubic_spline_shape_derivative(dp / h) / (h * cubic_spline_shape(dp / h));
  EXPECT_NEAR(slope, expected, 1e-4 * std::fabs(expected));
}

TEST(ArtificialStress, PairTermIsACentralRepulsionThatConservesEnergy)
{
  double p;
  SymTensor dev;
  uniaxial(1.0e6, {0.8, 0.6, 0.0}, p, dev);
  const SymTensor ri = artificial_stress(p, dev, 1000.0, kEpsilon);
  uniaxial(4.0e5, {0.0, 1.0, 0.0}, p, dev);
  const SymTensor rj = artificial_stress(p, dev, 1100.0, kEpsilon);
  const Vec3 dr{0.3, 0.4, 0.1};
  const double r = std::sqrt(dot(dr, dr));
  const Vec3 e = (1.0 / r) * dr;
  const double mi = 2.0, mj = 3.0, h = 0.5, dw = -0.8, w = 1.7;
  const Vec3 vi{0.2, -0.1, 0.3}, vj{-0.4, 0.5, 0.0};
  const ArtificialStressTerms t =
      artificial_stress_pair_terms(mi, mj, ri, rj, e, h, dw, w, dot(vi, e), dot(vj, e));
  // along -e (away from j), of magnitude m_i m_j f^n |e.(R_i + R_j).e| |W'| / h
  const double along = dot(e, apply(ri, e)) + dot(e, apply(rj, e));
  const double magnitude = mi * mj * w * std::fabs(along) * (-dw) / h;
  EXPECT_LT(along, 0.0);
  EXPECT_NEAR(dot(t.force, e), -magnitude, 1e-12 * magnitude);
  const Vec3 c = cross(t.force, e);
  EXPECT_NEAR(std::sqrt(dot(c, c)), 0.0, 1e-12 * magnitude);    // central: no torque
  // m_i dE_i + m_j dE_j = -F_i . (v_i - v_j)
  EXPECT_NEAR(mi * t.de_i + mj * t.de_j, -dot(t.force, vi - vj), 1e-12 * magnitude);
  // no tension: no term
  const SymTensor zero{0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  const ArtificialStressTerms none =
      artificial_stress_pair_terms(mi, mj, zero, zero, e, h, dw, w, dot(vi, e), dot(vj, e));
  EXPECT_EQ(none.force.x, 0.0);
  EXPECT_EQ(none.de_i, 0.0);
}
