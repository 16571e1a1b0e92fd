// The pair terms of solids (core/solid_pair_terms.h): energy balance of each pair against
// the work of its force, the free-slip contact, and the limits the header states.
#include "core/solid_pair_terms.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace RiemannSPH;

namespace {

const double kLIdentity[6] = {1.0, 1.0, 1.0, 0.0, 0.0, 0.0};
const double kNoGradient[9] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};

SolidParticle particle(double mass, double rho, double p, Vec3 u, double sxy = 0.0)
{
  return {mass, rho, p, {0.1 * p, -0.05 * p, -0.05 * p, sxy, 0.0, 0.0}, u, 3.0 * rho, 1.5 * rho};
}

PairGeometry geometry(Vec3 dr, double h = 1.2)
{
  const double r = std::sqrt(dot(dr, dr));
  return {dr, r, (1.0 / r) * dr, h, -0.7};
}

// m_i dE_i/dt + m_j dE_j/dt + F_i . (U_i - U_j) = 0: the internal energy takes exactly the
// work the pair force does on the relative motion (kinetic plus internal energy exact)
double energy_residual(const SolidParticle &i, const SolidParticle &j, const SolidPairTerms &t)
{
  return i.mass * t.de_i + j.mass * t.de_j + dot(t.force, i.velocity - j.velocity);
}

}    // namespace

TEST(SolidPairTerms, BondedContactConservesEnergy)
{
  const SolidParticle i = particle(1.0, 2.0, 3.0, {0.4, -0.2, 0.1}, 0.7);
  const SolidParticle j = particle(1.5, 2.5, 1.0, {-0.3, 0.5, 0.2}, -0.2);
  const SolidPairTerms t = solid_contact_pair_terms(i, j, geometry({0.6, 0.3, -0.2}), false);
  EXPECT_FALSE(t.open);
  EXPECT_NEAR(energy_residual(i, j, t), 0.0, 1e-13);
  // U_i - U* and U_j - U* differ by U_i - U_j
  const Vec3 d = (t.du_i - t.du_j) - (i.velocity - j.velocity);
  EXPECT_NEAR(std::sqrt(dot(d, d)), 0.0, 1e-14);
}

// Free slip (55): no shear across the contact, the force is along e, each side keeps its
// tangential velocity (du along e), and energy still balances
TEST(SolidPairTerms, SlipContactIsNormalAndConservesEnergy)
{
  const SolidParticle i = particle(1.0, 2.0, 3.0, {0.4, -0.2, 0.1}, 0.7);
  const SolidParticle j = particle(1.5, 2.5, 1.0, {-0.3, 0.5, 0.2}, -0.2);
  const PairGeometry g = geometry({0.6, 0.3, -0.2});
  const SolidPairTerms t = solid_contact_pair_terms(i, j, g, true);
  ASSERT_FALSE(t.open);
  const Vec3 across = t.force - dot(t.force, g.e) * g.e;
  EXPECT_NEAR(std::sqrt(dot(across, across)), 0.0, 1e-14);
  const Vec3 du = t.du_i - dot(t.du_i, g.e) * g.e;
  EXPECT_NEAR(std::sqrt(dot(du, du)), 0.0, 1e-15);
  EXPECT_NEAR(energy_residual(i, j, t), 0.0, 1e-13);
}

// A slipping contact in tension (the two sides pulled apart, no pressure) opens
TEST(SolidPairTerms, SlipContactInTensionOpens)
{
  SolidParticle i = particle(1.0, 2.0, 0.0, {-1.0, 0.0, 0.0});
  SolidParticle j = particle(1.0, 2.0, 0.0, {1.0, 0.0, 0.0});
  i.deviator = j.deviator = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  EXPECT_TRUE(solid_contact_pair_terms(i, j, geometry({1.0, 0.0, 0.0}), true).open);
  EXPECT_FALSE(solid_contact_pair_terms(i, j, geometry({1.0, 0.0, 0.0}), false).open);
}

// Method muscl: the dissipative part's work is the pair's heat; with equal normal velocities
// (a rigid translation) only the central Bonet-Lok force remains, and no heat
TEST(SolidPairTerms, GradientFormHeatIsTheWorkOfItsDissipativePart)
{
  const SolidParticle i = particle(1.0, 2.0, 3.0, {0.4, -0.2, 0.1}, 0.7);
  const SolidParticle j = particle(1.5, 2.5, 1.0, {-0.3, 0.5, 0.2}, -0.2);
  const PairGeometry g = geometry({0.6, 0.3, -0.2});
  const SolidPairTerms t = solid_gradient_pair_terms(i, j, g, kLIdentity, kLIdentity, kNoGradient,
                                                     kNoGradient, Limiter::VAN_LEER);
  SolidParticle i0 = i, j0 = j;
  i0.velocity = j0.velocity = {0.2, 0.1, -0.4};
  const SolidPairTerms central = solid_gradient_pair_terms(
      i0, j0, g, kLIdentity, kLIdentity, kNoGradient, kNoGradient, Limiter::VAN_LEER);
  EXPECT_EQ(central.de_i, 0.0);
  EXPECT_EQ(central.de_j, 0.0);
  // the dissipative part is along e: t.force - central.force (the stresses are the same)
  const Vec3 dissipative = t.force - central.force;
  const Vec3 across = dissipative - dot(dissipative, g.e) * g.e;
  EXPECT_NEAR(std::sqrt(dot(across, across)), 0.0, 1e-14);
  EXPECT_NEAR(i.mass * t.de_i + j.mass * t.de_j + dot(dissipative, i.velocity - j.velocity), 0.0,
              1e-13);
  // approaching particles heat
  EXPECT_GT(i.mass * t.de_i + j.mass * t.de_j, 0.0);
}

// A linear velocity field reconstructed exactly (each particle's gradient gives the pair
// difference) leaves no jump at the contact: no dissipation, no heat
TEST(SolidPairTerms, GradientFormLinearFieldHasNoDissipation)
{
  const PairGeometry g = geometry({1.0, 0.0, 0.0});
  const SolidParticle i = particle(1.0, 2.0, 3.0, {0.0, 0.0, 0.0});
  const SolidParticle j = particle(1.0, 2.0, 3.0, {-0.5, 0.0, 0.0});
  const double grad[9] = {-0.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};    // d vx / dx
  const SolidPairTerms t =
      solid_gradient_pair_terms(i, j, g, kLIdentity, kLIdentity, grad, grad, Limiter::VAN_LEER);
  EXPECT_EQ(t.de_i, 0.0);
  EXPECT_EQ(t.de_j, 0.0);
}

// The open test of a slipping contact is the one its contact terms make: open in tension,
// closed where the sides approach
TEST(SolidPairTerms, SlipContactOpenIsTheContactTermsTest)
{
  SolidParticle i = particle(1.0, 2.0, 0.0, {-1.0, 0.0, 0.0});
  SolidParticle j = particle(1.0, 2.0, 0.0, {1.0, 0.0, 0.0});
  i.deviator = j.deviator = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  const PairGeometry g = geometry({1.0, 0.0, 0.0});
  EXPECT_TRUE(slip_contact_open(i, j, g.e));
  std::swap(i.velocity, j.velocity);
  EXPECT_FALSE(slip_contact_open(i, j, g.e));
  const SolidParticle a = particle(1.0, 2.0, 3.0, {0.4, -0.2, 0.1}, 0.7);
  const SolidParticle b = particle(1.5, 2.5, 1.0, {-0.3, 0.5, 0.2}, -0.2);
  const PairGeometry o = geometry({0.6, 0.3, -0.2});
  EXPECT_EQ(slip_contact_open(a, b, o.e), solid_contact_pair_terms(a, b, o, true).open);
}

// Method muscl across a closed slipping contact: the central force is the bonded one
// projected on e (no shear crosses), and its work on the relative velocity is its work on
// the relative velocity along e, the share of the two stress powers that the gradient pass
// takes with ((v_j - v_i) . e) e
TEST(SolidPairTerms, SlipGradientFormIsTheNormalPartOfTheBondedForce)
{
  SolidParticle i = particle(1.0, 2.0, 3.0, {0.2, 0.1, -0.4}, 0.7);
  SolidParticle j = particle(1.5, 2.5, 1.0, {0.2, 0.1, -0.4}, -0.2);
  const PairGeometry g = geometry({0.6, 0.3, -0.2});
  const double l_i[6] = {1.2, 0.9, 1.1, 0.05, -0.02, 0.03};
  const double l_j[6] = {0.95, 1.3, 1.0, -0.04, 0.01, 0.02};
  // equal velocities: no dissipation, the central parts alone
  const SolidPairTerms bonded = solid_gradient_pair_terms(i, j, g, l_i, l_j, kNoGradient,
                                                          kNoGradient, Limiter::VAN_LEER, false);
  const SolidPairTerms slip = solid_gradient_pair_terms(i, j, g, l_i, l_j, kNoGradient, kNoGradient,
                                                        Limiter::VAN_LEER, true);
  const Vec3 expected = dot(bonded.force, g.e) * g.e;
  const Vec3 d = slip.force - expected;
  EXPECT_NEAR(std::sqrt(dot(d, d)), 0.0, 1e-14);
  const Vec3 across = bonded.force - expected;
  EXPECT_GT(std::sqrt(dot(across, across)), 1e-3);                // the bonded force has shear here
  const Vec3 du = Vec3{0.4, -0.2, 0.1} - Vec3{-0.3, 0.5, 0.2};    // v_i - v_j
  const Vec3 du_normal = dot(du, g.e) * g.e;
  EXPECT_NEAR(dot(slip.force, du), dot(bonded.force, du_normal), 1e-14);
}

// A rigid wall's mirror image: the contact of a body particle and its image moves with the
// wall along e (U*_n = u_n,wall, the acoustic solution of equal impedances), the image keeps
// the body's tangential velocity, stress and impedances and the wall particle's volume
TEST(SolidPairTerms, MirrorImageMakesTheContactOfARigidWall)
{
  const SolidParticle body = particle(1.0, 2.0, 3.0, {0.4, -0.2, 0.1}, 0.7);
  const SolidParticle wall = particle(1.3, 2.6, 0.0, {0.05, 0.3, -0.1});
  const PairGeometry g = geometry({0.6, 0.3, -0.2});
  const SolidParticle image = mirror_image(body, wall, g.e);
  EXPECT_EQ(image.mass, wall.mass);
  EXPECT_EQ(image.rho, wall.rho);
  EXPECT_EQ(image.pressure, body.pressure);
  EXPECT_EQ(image.deviator.xy, body.deviator.xy);
  EXPECT_EQ(image.impedance_l, body.impedance_l);
  const Vec3 tangential =
      (image.velocity - body.velocity) - dot(image.velocity - body.velocity, g.e) * g.e;
  EXPECT_NEAR(std::sqrt(dot(tangential, tangential)), 0.0, 1e-15);
  const SolidContact c = slip_contact(body, image, g.e);
  EXPECT_NEAR(dot(c.velocity, g.e), dot(wall.velocity, g.e), 1e-15);
}
