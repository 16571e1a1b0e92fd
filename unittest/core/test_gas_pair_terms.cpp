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

/* ----------------------------------------------------------------------
   work volume (method muscl's fluids): the number-density SPH force with the contact pressure
   and the work shared by the particles' own volume changes, with the switched contact flux
------------------------------------------------------------------------- */

namespace {
ContactState acoustic_star(const GasParticle &i, const GasParticle &j)
{
  return acoustic_contact({i.velocity_r, i.pressure, i.impedance},
                          {j.velocity_r, j.pressure, j.impedance});
}
}    // namespace

// Total energy is conserved for any pair: m_i dE_i + m_j dE_j = -force_r (U_i - U_j).
TEST(VolumeGasPairTerms, ConserveEnergy)
{
  const GasParticle i = particle(0.75, 1500.0, 3e4, 7.7, 0.3);
  const GasParticle j = particle(0.6, 1200.0, 1e4, 5.0, -0.1);
  const double h = 5e-4, dw = -0.4 / (1.5 * h);
  const GasPairTerms t = volume_gas_pair_terms(i, j, acoustic_star(i, j), h, dw);
  const double power = t.force_r * (i.velocity_r - j.velocity_r);
  EXPECT_NEAR(i.mass * t.de_i + j.mass * t.de_j + power, 0.0, 1e-12 * std::fabs(power));
}

// At equal pressures the force is P* (V_i^2 + V_j^2) W'/h with V = m / rho; on one lattice
// (equal volumes) it is the paper's 2 m_i m_j P* / (rho_i rho_j) W'/h at any pressures, so a
// lattice at rest feels the same forces; a pressure step blends in the paper's 2 P* V_i V_j
TEST(VolumeGasPairTerms, ForceOfTheNumberDensity)
{
  const double h = 0.9, dw = -0.4;
  const GasParticle i = particle(0.7, 1.4, 2.0, 1.1, 0.2);
  const GasParticle j = particle(0.5, 1.0, 1.0, 1.4, -0.1);    // V_j = V_i = 0.5
  const ContactState star = acoustic_star(i, j);
  const GasPairTerms v = volume_gas_pair_terms(i, j, star, h, dw);
  const GasPairTerms p = gas_pair_terms(i, j, star, h, dw);
  EXPECT_NEAR(v.force_r, star.pressure * (0.25 + 0.25) * dw / h, 1e-15);
  EXPECT_NEAR(v.force_r, p.force_r, 1e-14 * std::fabs(p.force_r));
  const GasParticle k = particle(0.5, 0.5, 2.0, 1.4, -0.1);    // V_k = 1, P_k = P_i
  EXPECT_EQ(contact_flux_weight(i, k), 0.0);
  EXPECT_NEAR(volume_gas_pair_terms(i, k, star, h, dw).force_r,
              star.pressure * (0.25 + 1.0) * dw / h, 1e-15);
  const GasParticle l = particle(0.5, 0.5, 1.0, 1.4, -0.1);    // V_l = 1, P_l < P_i
  const double phi = contact_flux_weight(i, l);
  EXPECT_GT(phi, 0.0);
  EXPECT_NEAR(volume_gas_pair_terms(i, l, star, h, dw).force_r,
              star.pressure * ((1.0 - phi) * 1.25 + phi * 2.0 * 0.5) * dw / h, 1e-15);
}

// At equal pressures the contact flux has no share: each particle's energy changes by P*
// times its own volume change, m_i dE_i = -P* V_i^2 (U_i - U_j) W'/h, whatever the
// densities (a contact discontinuity under compression)
TEST(VolumeGasPairTerms, EqualPressuresShareByOwnVolumeChange)
{
  const double h = 1.0, dw = -0.5;
  const GasParticle i = particle(8.0, 0.43, 0.3, 0.94, 0.2);     // dense side, V_i = 18.6
  const GasParticle j = particle(1.0, 0.27, 0.3, 1.18, -0.1);    // light side, V_j = 3.7
  EXPECT_EQ(contact_flux_weight(i, j), 0.0);
  const ContactState star = acoustic_star(i, j);
  const GasPairTerms t = volume_gas_pair_terms(i, j, star, h, dw);
  const double vi = i.mass / i.rho, vj = j.mass / j.rho, du = 0.2 - -0.1;
  EXPECT_NEAR(i.mass * t.de_i, -star.pressure * vi * vi * du * dw / h, 1e-13);
  EXPECT_NEAR(j.mass * t.de_j, -star.pressure * vj * vj * du * dw / h, 1e-13);
  // and nothing at all without relative motion: no exchange across a contact at rest
  GasParticle ir = i, jr = j;
  ir.velocity_r = jr.velocity_r = 0.3;
  const GasPairTerms r = volume_gas_pair_terms(ir, jr, acoustic_star(ir, jr), h, dw);
  EXPECT_EQ(r.de_i, 0.0);
  EXPECT_EQ(r.de_j, 0.0);
}

// A pressure step far above the softer side's stiffness rho C^2 (a cold gas: C = 0) takes
// the paper's energy shares, the contact's flux P* U*: the particles at rest on both sides of
// a blast's first step exchange energy before they move
TEST(VolumeGasPairTerms, StrongStepTakesTheContactFlux)
{
  const double h = 1.0, dw = -0.5;
  const GasParticle hot = particle(1.0, 1.0, 3e10, std::sqrt(1.4 * 3e10), 0.0);
  const GasParticle cold = particle(1.0, 1.0, 1e5, std::sqrt(1.4 * 1e5), 0.0);
  const double phi = contact_flux_weight(hot, cold);
  const double strength = (3e10 - 1e5) / (3e10 - 1e5 + 1.4e5);
  EXPECT_NEAR(phi, strength * strength, 1e-14);
  EXPECT_GT(phi, 0.9999);
  const ContactState star = acoustic_star(hot, cold);
  const GasPairTerms v = volume_gas_pair_terms(hot, cold, star, h, dw);
  const GasPairTerms p = gas_pair_terms(hot, cold, star, h, dw);
  // equal volumes: the force and, at phi -> 1, the energy shares are the paper's
  EXPECT_NEAR(v.de_i, p.de_i, 1e-4 * std::fabs(p.de_i));
  EXPECT_NEAR(v.de_j, p.de_j, 1e-4 * std::fabs(p.de_j));
  EXPECT_GT(v.de_j, 0.0);    // the cold side is heated by the flux
  // a cold gas has no stiffness: any step is strong
  const GasParticle cold_gas = particle(1.0, 1.0, 0.0, 0.0, 1.0);
  const GasParticle shocked = particle(1.0, 4.0, 4.0 / 3.0, std::sqrt(5.0 / 9.0), 0.0);
  EXPECT_EQ(contact_flux_weight(cold_gas, shocked), 1.0);
  EXPECT_EQ(contact_flux_weight(cold_gas, cold_gas), 0.0);
  // and there, across a density step (V_cold = 4 V_shocked), the paper's pair terms whole
  const ContactState s = acoustic_star(shocked, cold_gas);
  const GasPairTerms vs = volume_gas_pair_terms(shocked, cold_gas, s, h, dw);
  const GasPairTerms ps = gas_pair_terms(shocked, cold_gas, s, h, dw);
  EXPECT_NEAR(vs.force_r, ps.force_r, 1e-14 * std::fabs(ps.force_r));
  EXPECT_NEAR(vs.de_i, ps.de_i, 1e-14 * std::fabs(ps.de_i));
  EXPECT_NEAR(vs.de_j, ps.de_j, 1e-14 * std::fabs(ps.de_j));
}

// phi is the square of the step's strength against the softer side's rho C^2: small steps
// of smooth flow take a share second order in the step
TEST(VolumeGasPairTerms, WeakStepsTakeASecondOrderShare)
{
  const GasParticle i = particle(1.0, 1.0, 1.0 + 1e-3, std::sqrt(1.4), 0.0);
  const GasParticle j = particle(1.0, 1.0, 1.0, std::sqrt(1.4), 0.0);
  const double s = 1e-3 / (1e-3 + 1.4);
  EXPECT_NEAR(contact_flux_weight(i, j), s * s, 1e-18);
  EXPECT_LT(contact_flux_weight(i, j), 1e-6);
}

// The softer side is the one of lower rho C^2 = Z^2 / rho, whichever has the lower
// impedance or density: a dense cold gas against a light hot one, both ways round
TEST(VolumeGasPairTerms, FluxWeightTakesTheSofterSide)
{
  const GasParticle dense = particle(1.0, 8.0, 1.0, std::sqrt(1.4 / 8.0), 0.0);       // rho C^2 1.4
  const GasParticle light = particle(1.0, 0.125, 0.25, std::sqrt(1.4 * 2.0), 0.0);    // 0.35
  const double strength = 0.75 / (0.75 + 1.4 * 0.25);
  EXPECT_NEAR(contact_flux_weight(dense, light), strength * strength, 1e-15);
  EXPECT_NEAR(contact_flux_weight(light, dense), strength * strength, 1e-15);
}

// A uniform translation does no work and exchanges nothing
TEST(VolumeGasPairTerms, GalileanInvariant)
{
  const GasParticle i = particle(1.0, 1.0, 2.0, 1.0, 3.0);
  const GasParticle j = particle(2.0, 1.5, 1.0, 0.5, 3.0);
  const double h = 1.0, dw = -0.5;
  const GasPairTerms moving = volume_gas_pair_terms(i, j, acoustic_star(i, j), h, dw);
  GasParticle ir = i, jr = j;
  ir.velocity_r = jr.velocity_r = 0.0;
  const GasPairTerms rest = volume_gas_pair_terms(ir, jr, acoustic_star(ir, jr), h, dw);
  EXPECT_NEAR(moving.force_r, rest.force_r, 1e-14 * std::fabs(rest.force_r));
  EXPECT_NEAR(moving.de_i, rest.de_i, 1e-13);
  EXPECT_NEAR(moving.de_j, rest.de_j, 1e-13);
}
