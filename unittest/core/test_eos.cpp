// Equations of state (49), (50), (54) and their sound speeds.
#include "core/eos.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace RiemannSPH;

namespace {
Material gas(double gamma)
{
  Material m;
  m.eos = EosKind::IDEAL_GAS;
  m.gamma = gamma;
  return m;
}

// dP/drho along the isentrope dE = (P/rho^2) drho, by a central difference
double isentropic_dp_drho(const Material &m, double rho, double e)
{
  const double drho = 1e-6 * rho;
  const double p = eos_state(m, rho, e).pressure;
  const double de = p / (rho * rho) * drho;
  const double pp = eos_state(m, rho + drho, e + de).pressure;
  const double pm = eos_state(m, rho - drho, e - de).pressure;
  return (pp - pm) / (2.0 * drho);
}
}    // namespace

TEST(Eos, IdealGasPressureAndSoundSpeed)
{
  const Material m = gas(3.0);
  const double rho = 1500.0, p = 3e4;
  const double e = ideal_gas_energy(3.0, rho, p);
  const EosState s = eos_state(m, rho, e);
  EXPECT_NEAR(s.pressure, p, 1e-9 * p);
  EXPECT_NEAR(s.sound_speed, std::sqrt(3.0 * p / rho), 1e-12);
  // central difference with relative step 1e-6: error ~ 1e-12 relative
  EXPECT_NEAR(s.sound_speed * s.sound_speed, isentropic_dp_drho(m, rho, e), 1e-6 * p / rho);
}

TEST(Eos, LinearBulkModulus)
{
  Material m;
  m.eos = EosKind::LINEAR;
  m.rho0 = 2700.0;
  m.bulk_modulus = 73e9;
  const EosState s = eos_state(m, 2727.0, 123.0);
  EXPECT_NEAR(s.pressure, 73e9 * 0.01, 1e-3);
  EXPECT_DOUBLE_EQ(s.sound_speed, std::sqrt(73e9 / 2700.0));
  EXPECT_NEAR(s.sound_speed * s.sound_speed, isentropic_dp_drho(m, 2727.0, 123.0), 1e-3);
}

TEST(Eos, LinearSoundSpeed)
{
  Material m;
  m.eos = EosKind::LINEAR_C0;
  m.rho0 = 1200.0;
  m.sound_speed0 = 850.0;
  const EosState s = eos_state(m, 1188.0, 0.0);
  EXPECT_NEAR(s.pressure, -12.0 * 850.0 * 850.0, 1e-6);
  EXPECT_DOUBLE_EQ(s.sound_speed, 850.0);
}

TEST(Eos, NegativeGasEnergyHasNoSoundSpeed)
{
  const EosState s = eos_state(gas(1.4), 1.0, -1.0);
  EXPECT_LT(s.pressure, 0.0);
  EXPECT_EQ(s.sound_speed, 0.0);
}

namespace {
Material steel()
{
  // paper Figs. 13-15: rho0 7900, K 176 GPa, Gamma 2; Hugoniot of steel
  // (Ca = 4570 m/s, Sa = 1.49, the values of Marsh's LASL Shock Hugoniot Data for iron-based steels)
  Material m;
  m.eos = EosKind::MIE_GRUNEISEN;
  m.rho0 = 7900.0;
  m.bulk_modulus = 176e9;
  m.gruneisen = 2.0;
  m.hugoniot_c = 4570.0;
  m.hugoniot_s = 1.49;
  return m;
}
}    // namespace

// On the Hugoniot (E = E_H) the pressure is P_H = rho0 Us Up with Us = Ca + Sa Up
// and the compression eta = Up/Us (mass conservation across the shock).
TEST(Eos, MieGruneisenOnItsHugoniot)
{
  const Material m = steel();
  for (double up : {100.0, 500.0, 1000.0}) {
    const double us = m.hugoniot_c + m.hugoniot_s * up;
    const double eta = up / us;
    const double rho = m.rho0 / (1.0 - eta);
    const double p_h = m.rho0 * us * up;
    const double e_h = 0.5 * up * up;    // Rankine-Hugoniot energy: E_H = P_H eta/(2 rho0) = Up^2/2
    EXPECT_NEAR(eos_state(m, rho, e_h).pressure, p_h, 1e-9 * p_h);
  }
}

TEST(Eos, MieGruneisenSoundSpeedIsIsentropic)
{
  const Material m = steel();
  for (double rho : {7000.0, 7900.0 * 0.999, 8500.0, 9500.0}) {
    const double e = 2e5;
    const double c = eos_state(m, rho, e).sound_speed;
    // finite differences of a smooth branch: relative accuracy ~1e-8
    EXPECT_NEAR(c * c, isentropic_dp_drho(m, rho, e), 1e-6 * c * c) << rho;
  }
  // continuous pressure at the reference density: the two branches 2e-12 rho0 apart
  // differ by the slope, dP/drho ~ K/rho0, times that step: ~0.35 Pa of 1.6e7 Pa
  const double p_plus = eos_state(m, 7900.0 * (1 + 1e-12), 1e3).pressure;
  const double p_minus = eos_state(m, 7900.0 * (1 - 1e-12), 1e3).pressure;
  EXPECT_NEAR(p_plus, p_minus, 2.0 * 176e9 / 7900.0 * 2e-12 * 7900.0);
}
