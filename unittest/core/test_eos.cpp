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
