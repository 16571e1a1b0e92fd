// Conservation identities of the pair terms (14)-(16).
#include "core/gas_pair_terms.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace RiemannSPH;

namespace {
GasParticle particle(double m, double rho, double p, double c, double u)
{
  return {m, rho, p, rho * c, u};
}
}    // namespace

// Kinetic plus internal energy change of the pair vanishes:
// m_i dE_i + m_j dE_j + U_i . F_i + U_j . F_j = 0 with F_j = -F_i.
TEST(GasPairTerms, ConserveEnergy)
{
  const GasParticle i = particle(0.75, 1500.0, 3e4, 7.7, 0.3);
  const GasParticle j = particle(0.6, 1200.0, 1e4, 5.0, -0.1);
  const double h = 5e-4, dw = -0.4 / (1.5 * h);
  const GasPairTerms t = gas_pair_terms(i, j, h, dw);
  const double power = t.force_r * i.velocity_r - t.force_r * j.velocity_r;
  const double internal = i.mass * t.de_i + j.mass * t.de_j;
  EXPECT_NEAR(internal + power, 0.0, 1e-12 * std::fabs(power));
}

// Evaluated from j's side (axis reversed) the terms are the mirror image.
TEST(GasPairTerms, SymmetricUnderExchange)
{
  const GasParticle i = particle(0.75, 1500.0, 3e4, 7.7, 0.3);
  const GasParticle j = particle(0.6, 1200.0, 1e4, 5.0, -0.1);
  const double h = 5e-4, dw = -0.3 / (1.5 * h);
  const GasPairTerms a = gas_pair_terms(i, j, h, dw);
  GasParticle jr = j, ir = i;
  jr.velocity_r = -j.velocity_r;
  ir.velocity_r = -i.velocity_r;
  const GasPairTerms b = gas_pair_terms(jr, ir, h, dw);
  EXPECT_NEAR(a.force_r, b.force_r, 1e-13 * std::fabs(a.force_r));    // force on j along -e_R
  EXPECT_NEAR(a.drho_i, b.drho_j, 1e-13 * std::fabs(a.drho_i));
  EXPECT_NEAR(a.drho_j, b.drho_i, 1e-13 * std::fabs(a.drho_j));
  EXPECT_NEAR(a.de_i, b.de_j, 1e-13 * std::fabs(a.de_i));
  EXPECT_NEAR(a.de_j, b.de_i, 1e-13 * std::fabs(a.de_j));
}

// Compression raises the density of both particles and the energy of a gas
// under positive pressure; a uniform pressure pushes the particles apart.
TEST(GasPairTerms, SignsUnderCompression)
{
  const GasParticle i = particle(1.0, 1.0, 1.0, 1.0, 0.5);     // moving towards j
  const GasParticle j = particle(1.0, 1.0, 1.0, 1.0, -0.5);    // moving towards i
  const double h = 1.0, dw = -0.5;
  const GasPairTerms t = gas_pair_terms(i, j, h, dw);
  EXPECT_GT(t.drho_i, 0.0);
  EXPECT_GT(t.drho_j, 0.0);
  EXPECT_GT(t.de_i, 0.0);
  EXPECT_GT(t.de_j, 0.0);
  EXPECT_LT(t.force_r, 0.0);    // on i, away from j
  EXPECT_GT(t.contact.pressure, 1.0);
}

TEST(GasPairTerms, ContinuityFactorScalesDensityRateOnly)
{
  const GasParticle i = particle(1.0, 1.0, 2.0, 1.0, 0.2);
  const GasParticle j = particle(1.0, 1.0, 1.0, 1.0, -0.1);
  const GasPairTerms a = gas_pair_terms(i, j, 1.0, -0.5, 2.0);
  const GasPairTerms b = gas_pair_terms(i, j, 1.0, -0.5, 1.75);
  EXPECT_NEAR(b.drho_i, a.drho_i * 1.75 / 2.0, 1e-15);
  EXPECT_DOUBLE_EQ(a.force_r, b.force_r);
  EXPECT_DOUBLE_EQ(a.de_i, b.de_i);
}

// The mean form is the standard SPH continuity equation (6).
TEST(GasPairTerms, MeanContinuityIsStandardSPH)
{
  const GasParticle i = particle(0.7, 1.3, 2.0, 1.1, 0.2);
  const GasParticle j = particle(0.9, 0.8, 1.0, 1.4, -0.1);
  const double h = 0.9, dw = -0.4;
  const GasPairTerms t = gas_pair_terms<ContinuityForm::MEAN>(i, j, h, dw);
  EXPECT_NEAR(t.drho_i, -j.mass * i.rho / (j.rho * h) * dw * (0.2 - -0.1), 1e-15);
  EXPECT_NEAR(t.drho_j, -i.mass * j.rho / (i.rho * h) * dw * (0.2 - -0.1), 1e-15);
  // momentum and energy terms are those of the contact form
  const GasPairTerms c = gas_pair_terms(i, j, h, dw);
  EXPECT_DOUBLE_EQ(t.force_r, c.force_r);
  EXPECT_DOUBLE_EQ(t.de_i, c.de_i);
}

// A uniform translation changes no density in either form.
TEST(GasPairTerms, GalileanInvariantDensityRate)
{
  const GasParticle i = particle(1.0, 1.0, 1.0, 1.0, 3.0);
  const GasParticle j = particle(2.0, 1.5, 1.0, 0.5, 3.0);
  EXPECT_NEAR(gas_pair_terms(i, j, 1.0, -0.5).drho_i, 0.0, 1e-15);
  EXPECT_NEAR(gas_pair_terms<ContinuityForm::MEAN>(i, j, 1.0, -0.5).drho_j, 0.0, 1e-15);
}

// With the pair means as contact state the terms are standard SPH (6)-(8).
TEST(GasPairTerms, MeanContactIsStandardSPH)
{
  const GasParticle i = particle(0.7, 1.3, 2.0, 1.1, 0.2);
  const GasParticle j = particle(0.9, 0.8, 1.0, 1.4, -0.1);
  const double h = 0.9, dw = -0.4, du = 0.2 - -0.1;
  const GasPairTerms t = gas_pair_terms(i, j, mean_contact(i, j), h, dw);
  EXPECT_NEAR(t.drho_i, -j.mass * i.rho / (j.rho * h) * dw * du, 1e-15);                      // (6)
  EXPECT_NEAR(t.force_r / i.mass, j.mass * (2.0 + 1.0) / (j.rho * i.rho * h) * dw, 1e-15);    // (7)
  EXPECT_NEAR(t.de_i, -j.mass * (2.0 + 1.0) / (2.0 * j.rho * i.rho * h) * dw * du, 1e-15);    // (8)
}
