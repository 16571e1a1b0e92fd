// Elastic-plastic medium: contact solution (23)-(28), stress and rotation
// rates (A.4), (A.6), rotation correction (B.14)-(B.15)/(A.8), von Mises (A.10).
#include "core/kernel.h"
#include "core/riemann_acoustic.h"
#include "core/strength.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace RiemannSPH;

namespace {
const Vec3 e_axis{0.36, -0.48, 0.8};    // a unit vector, |e| = 1

void expect_vec_near(const Vec3 &a, const Vec3 &b, double tol)
{
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

SolidSide side(Vec3 u, double p, SymTensor s, double zl, double zt, const Vec3 &e)
{
  return {u, stress_vector(p, s, e), zl, zt};
}
}    // namespace

// With no deviator and no shear impedance the normal part is the fluid solution (10)-(11).
TEST(SolidContact, FluidLimitIsTheAcousticSolution)
{
  const SymTensor zero{0, 0, 0, 0, 0, 0};
  const SolidSide i = side({1.0, 2.0, 0.5}, 3e5, zero, 2e6, 0.0, e_axis);
  const SolidSide j = side({-0.5, 1.0, 0.2}, 1e5, zero, 3e6, 0.0, e_axis);
  const SolidContact c = solid_contact(i, j, e_axis);
  const ContactState a =
      acoustic_contact({dot(i.velocity, e_axis), 3e5, 2e6}, {dot(j.velocity, e_axis), 1e5, 3e6});
  EXPECT_NEAR(dot(c.velocity, e_axis), a.velocity, 1e-12);
  EXPECT_NEAR(-dot(c.traction, e_axis), a.pressure, 1e-6);
  const Vec3 shear = c.traction - dot(c.traction, e_axis) * e_axis;
  EXPECT_NEAR(std::sqrt(dot(shear, shear)), 0.0, 1e-15 * 3e5);    // round-off of the projection
}

// Characteristic relations of both wave families on both sides:
// sigma* - sigma_i = Z_i (U* - U_i) (waves into i), sigma* - sigma_j = -Z_j (U* - U_j).
TEST(SolidContact, SatisfiesLongitudinalAndTransverseCharacteristics)
{
  const SymTensor si{1e8, -2e8, 5e7, 3e7, -4e7, 2e7}, sj{-5e7, 1e8, 0.0, -1e7, 6e7, 1e7};
  const SolidSide i = side({10.0, -3.0, 4.0}, 2e9, si, 1.7e7, 8.0e6, e_axis);
  const SolidSide j = side({-6.0, 5.0, 1.0}, 1e9, sj, 4.6e7, 2.5e7, e_axis);
  const SolidContact c = solid_contact(i, j, e_axis);
  auto normal = [&](const Vec3 &v) {
    return dot(v, e_axis);
  };
  auto tangential = [&](const Vec3 &v) {
    return v - dot(v, e_axis) * e_axis;
  };
  const double scale = 1e-9 * 2e9;
  EXPECT_NEAR(normal(c.traction) - normal(i.traction),
              i.impedance_l * (normal(c.velocity) - normal(i.velocity)), scale);
  EXPECT_NEAR(normal(c.traction) - normal(j.traction),
              -j.impedance_l * (normal(c.velocity) - normal(j.velocity)), scale);
  expect_vec_near(tangential(c.traction) - tangential(i.traction),
                  i.impedance_t * (tangential(c.velocity) - tangential(i.velocity)), scale);
  expect_vec_near(tangential(c.traction) - tangential(j.traction),
                  -j.impedance_t * (tangential(c.velocity) - tangential(j.velocity)), scale);
}

// Seen from j (axis -e) the contact velocity is the same vector and the stress
// vector on the plane with normal -e is its negative.
TEST(SolidContact, SymmetricUnderExchange)
{
  const SymTensor si{1e8, -2e8, 5e7, 3e7, -4e7, 2e7}, sj{-5e7, 1e8, 0.0, -1e7, 6e7, 1e7};
  const Vec3 minus_e = -1.0 * e_axis;
  const SolidSide i = side({10.0, -3.0, 4.0}, 2e9, si, 1.7e7, 8.0e6, e_axis);
  const SolidSide j = side({-6.0, 5.0, 1.0}, 1e9, sj, 4.6e7, 2.5e7, e_axis);
  const SolidContact a = solid_contact(i, j, e_axis);
  const SolidContact b =
      solid_contact(side({-6.0, 5.0, 1.0}, 1e9, sj, 4.6e7, 2.5e7, minus_e),
                    side({10.0, -3.0, 4.0}, 2e9, si, 1.7e7, 8.0e6, minus_e), minus_e);
  expect_vec_near(a.velocity, b.velocity, 1e-9);
  expect_vec_near(a.traction, -1.0 * b.traction, 1e-9 * 2e9);
}

// The paper's RST frame (B.5) from spherical angles, with (23)-(28) per
// component and (B.9)-(B.10) back to xyz, gives the same contact state as the
// frame-free vector form.
TEST(SolidContact, IndependentOfTheTangentialFrame)
{
  const double theta = std::acos(e_axis.z), phi = std::atan2(e_axis.y, e_axis.x);
  const Vec3 eR{std::cos(phi) * std::sin(theta), std::sin(phi) * std::sin(theta), std::cos(theta)};
  const Vec3 eS{std::cos(phi) * std::cos(theta), std::sin(phi) * std::cos(theta), -std::sin(theta)};
  const Vec3 eT{-std::sin(phi), std::cos(phi), 0.0};
  const SymTensor si{1e8, -2e8, 5e7, 3e7, -4e7, 2e7}, sj{-5e7, 1e8, 0.0, -1e7, 6e7, 1e7};
  const SolidSide i = side({10.0, -3.0, 4.0}, 2e9, si, 1.7e7, 8.0e6, eR);
  const SolidSide j = side({-6.0, 5.0, 1.0}, 1e9, sj, 4.6e7, 2.5e7, eR);
  // component-wise (23)-(28)
  auto breakup = [](double ui, double si_, double zi, double uj, double sj_, double zj) {
    return std::pair<double, double>{(uj * zj + ui * zi + sj_ - si_) / (zi + zj),
                                     (sj_ * zi + si_ * zj + zi * zj * (uj - ui)) / (zi + zj)};
  };
  Vec3 u{0, 0, 0}, t{0, 0, 0};
  int axis = 0;
  for (const Vec3 &e : {eR, eS, eT}) {
    const double zi = axis == 0 ? i.impedance_l : i.impedance_t;
    const double zj = axis == 0 ? j.impedance_l : j.impedance_t;
    const auto [us, ss] = breakup(dot(i.velocity, e), dot(i.traction, e), zi, dot(j.velocity, e),
                                  dot(j.traction, e), zj);
    u = u + us * e;
    t = t + ss * e;
    ++axis;
  }
  const SolidContact c = solid_contact(i, j, eR);
  expect_vec_near(c.velocity, u, 1e-9);
  expect_vec_near(c.traction, t, 1e-9 * 2e9);
}

namespace {
// Sum (A.4)/(2G) and (A.6) over a 3D simple cubic lattice with h = dx for a
// linear velocity field U = A r, with the contact velocity the pair mean (the
// acoustic solution for uniform stress).  Also returns the lattice moment
// m = sum_j V_j |W'| x_j^2 / (h r) (the SPH normalisation, 1 in the continuum).
struct LatticeSums {
  SymTensor strain_rate;
  Vec3 rotation;
  double moment;
};

LatticeSums lattice_sums(const double a[3][3])
{
  const double dx = 1.0, h = 1.0, volume = 1.0;
  LatticeSums out{{0, 0, 0, 0, 0, 0}, {0, 0, 0}, 0.0};
  for (int p = -2; p <= 2; p++)
    for (int q = -2; q <= 2; q++)
      for (int s = -2; s <= 2; s++) {
        const Vec3 dr{p * dx, q * dx, s * dx};
        const double r = std::sqrt(dot(dr, dr));
        if (r == 0.0 || r >= 2.0 * h) continue;
        const double dw = kernel_derivative<3>(r, h);
        const Vec3 adr{a[0][0] * dr.x + a[0][1] * dr.y + a[0][2] * dr.z,
                       a[1][0] * dr.x + a[1][1] * dr.y + a[1][2] * dr.z,
                       a[2][0] * dr.x + a[2][1] * dr.y + a[2][2] * dr.z};
        const Vec3 du = -0.5 * adr;    // U_i - (U_i + U_j)/2 with U_i = 0 at the origin
        const double coefficient = volume * dw / h;
        const SymTensor term = deviatoric_strain_rate_term(coefficient, du, dr, r);
        out.strain_rate = {out.strain_rate.xx + term.xx, out.strain_rate.yy + term.yy,
                           out.strain_rate.zz + term.zz, out.strain_rate.xy + term.xy,
                           out.strain_rate.xz + term.xz, out.strain_rate.yz + term.yz};
        out.rotation = out.rotation + rotation_rate_term(coefficient, du, dr, r);
        out.moment += volume * std::fabs(dw) * dr.x * dr.x / (h * r);
      }
  return out;
}
}    // namespace

// (A.4) reproduces the deviatoric strain rate (A.3) of a linear field, times the
// lattice moment m (2 % off 1 for this lattice), exactly.
TEST(StressRate, DeviatoricStrainRateOfALinearField)
{
  const double a[3][3] = {{0.3, 0.2, -0.1}, {0.05, -0.4, 0.25}, {0.15, -0.3, 0.6}};
  const LatticeSums sums = lattice_sums(a);
  EXPECT_NEAR(sums.moment, 1.0, 0.03);
  const double trace = (a[0][0] + a[1][1] + a[2][2]) / 3.0;
  const double m = sums.moment;
  EXPECT_NEAR(sums.strain_rate.xx, m * (a[0][0] - trace), 1e-12);
  EXPECT_NEAR(sums.strain_rate.yy, m * (a[1][1] - trace), 1e-12);
  EXPECT_NEAR(sums.strain_rate.zz, m * (a[2][2] - trace), 1e-12);
  EXPECT_NEAR(sums.strain_rate.xy, m * 0.5 * (a[0][1] + a[1][0]), 1e-12);
  EXPECT_NEAR(sums.strain_rate.xz, m * 0.5 * (a[0][2] + a[2][0]), 1e-12);
  EXPECT_NEAR(sums.strain_rate.yz, m * 0.5 * (a[1][2] + a[2][1]), 1e-12);
}

// (A.6) of a rigid rotation U = Omega x r is Omega (A.5), times the lattice moment.
TEST(StressRate, RotationRateOfARigidRotation)
{
  const Vec3 omega{0.7, -0.2, 1.3};
  const double a[3][3] = {{0, -omega.z, omega.y}, {omega.z, 0, -omega.x}, {-omega.y, omega.x, 0}};
  const LatticeSums sums = lattice_sums(a);
  expect_vec_near(sums.rotation, sums.moment * omega, 1e-12);
  // a rigid rotation has no strain rate
  EXPECT_NEAR(double_dot(sums.strain_rate), 0.0, 1e-24);
}

// A uniaxial deviator turned by a small angle about z follows the body:
// S_xy = (S_xx - S_yy) theta for a rotation by +theta.
TEST(RotateDeviator, FollowsTheBody)
{
  const SymTensor s{2e8, -1e8, -1e8, 0, 0, 0};
  const double dt = 1e-6, wz = 1e3;    // theta = 1e-3
  const SymTensor r = rotate_deviator(s, {0, 0, wz}, dt);
  EXPECT_NEAR(r.xy, (s.xx - s.yy) * wz * dt, 1e-6 * 3e8 * 1e-3);
}

// Rigid rotation leaves the invariants unchanged to second order in the angle
// ((B.14) is first order, not exactly orthogonal).
TEST(RotateDeviator, PreservesInvariantsToSecondOrder)
{
  const SymTensor s{1e8, -3e7, -7e7, 4e7, -2e7, 5e7};
  for (double angle : {1e-2, 1e-3}) {
    const SymTensor r = rotate_deviator(s, {0.3, -0.5, 0.8}, angle);
    const double before = double_dot(s), after = double_dot(r);
    EXPECT_LT(std::fabs(after - before) / before, 3.0 * angle * angle);
    EXPECT_NEAR(r.xx + r.yy + r.zz, s.xx + s.yy + s.zz, 1e-6 + 4.0 * angle * angle * 1e8);
  }
}

// (A.9)-(A.10): inside the yield surface nothing changes; outside, S is scaled
// onto sqrt(3/2 S:S) = Y0; in uniaxial strain the bound is |S_xx| <= 2 Y0/3.
TEST(VonMises, ReturnsToTheYieldSurface)
{
  const double y0 = 0.3e9;
  const SymTensor inside{0.1e9, -0.05e9, -0.05e9, 0, 0, 0};
  const SymTensor same = von_mises_return(inside, y0);
  EXPECT_EQ(same.xx, inside.xx);
  const SymTensor outside{1e9, -0.2e9, -0.8e9, 0.3e9, -0.1e9, 0.2e9};
  const SymTensor back = von_mises_return(outside, y0);
  EXPECT_NEAR(std::sqrt(1.5 * double_dot(back)), y0, 1e-6 * y0);
  EXPECT_NEAR(back.xy / back.xx, outside.xy / outside.xx, 1e-12);    // radial return
  const SymTensor uniaxial{1e9, -0.5e9, -0.5e9, 0, 0, 0};
  EXPECT_NEAR(von_mises_return(uniaxial, y0).xx, 2.0 * y0 / 3.0, 1e-3);
}

TEST(WaveSpeeds, LongitudinalAndTransverse)
{
  const double rho = 2700, k = 73e9, g = 23e9;
  EXPECT_NEAR(longitudinal_speed(std::sqrt(k / rho), g, rho), std::sqrt((k + 4.0 * g / 3.0) / rho),
              1e-9);
  EXPECT_NEAR(transverse_speed(g, rho), std::sqrt(g / rho), 1e-12);
}

// The plane-strain rate of an in-plane velocity gradient (what the 2D pair
// loop gives), 2 G times the deviator of eps with eps_zz = 0.
static SymTensor plane_strain_deviator_rate(double exx, double eyy, double exy, double g)
{
  const double e = exx + eyy;
  return {2 * g * (exx - e / 3), 2 * g * (eyy - e / 3), 2 * g * (-e / 3), 2 * g * exy, 0, 0};
}

TEST(PlaneStress, KeepsSigmaZzZero)
{
  // with P = S^zz, the rate of sigma^zz = -P + S^zz is zero by construction;
  // the physical check is that the pressure rate -K (e + eps_zz) of the
  // thinning plate equals the rate of S^zz
  const double k = 73e9, g = 23e9;
  const double exx = 3.0e3, eyy = -1.2e3, exy = 0.7e3;
  const SymTensor r = plane_stress_rate(plane_strain_deviator_rate(exx, eyy, exy, g), k, g);
  const double e = exx + eyy;
  const double eps_zz = (3 * r.zz / (2 * g) + e) / 2;    // from S^zz rate = 2G (2 eps_zz - e)/3
  const double pressure_rate = -k * (e + eps_zz);
  EXPECT_NEAR(pressure_rate, r.zz, 1e-9 * std::fabs(r.zz));
  EXPECT_NEAR(r.xx + r.yy + r.zz, 0.0, 1e-6);    // still a deviator
  EXPECT_DOUBLE_EQ(r.xy, 2 * g * exy);           // shear unchanged
}

TEST(PlaneStress, PlateModulusAndPoissonContraction)
{
  // uniaxial in-plane strain: sigma_xx rate = E/(1 - nu^2) eps_xx, sigma_yy rate =
  // nu E/(1 - nu^2) eps_xx (closed forms of plane-stress elasticity)
  const double k = 73e9, g = 23e9, exx = 1.0e3;
  const double young = 9 * k * g / (3 * k + g), nu = (3 * k - 2 * g) / (2 * (3 * k + g));
  const SymTensor r = plane_stress_rate(plane_strain_deviator_rate(exx, 0, 0, g), k, g);
  const double p_rate = r.zz;    // P = S^zz
  EXPECT_NEAR(-p_rate + r.xx, young / (1 - nu * nu) * exx, 1e-9 * young * exx);
  EXPECT_NEAR(-p_rate + r.yy, nu * young / (1 - nu * nu) * exx, 1e-9 * young * exx);
  const double rho = 2700;
  EXPECT_NEAR(plate_speed(std::sqrt(k / rho), g, rho), std::sqrt(young / (rho * (1 - nu * nu))),
              1e-9);
}
