// The entropy-weighted volumes of core/volume_weights.h against their closed forms.
#include "core/volume_weights.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace RiemannSPH;

namespace {
constexpr double GAMMA = 1.4;
WeightedParticle gas(double mass, double rho, double pressure)
{
  const double e = pressure / ((GAMMA - 1.0) * rho);
  return weighted_particle(mass, GAMMA, entropy_function(GAMMA, rho, e), rho, e);
}
}    // namespace

// A = P / rho^gamma of an ideal gas, x = m A^(1/gamma) = (m / rho) P^(1/gamma)
TEST(VolumeWeights, EntropyFunctionAndWeightOfAnIdealGas)
{
  const double rho = 0.3964, p = 0.4821, e = p / ((GAMMA - 1.0) * rho);
  EXPECT_NEAR(entropy_function(GAMMA, rho, e), p / std::pow(rho, GAMMA), 1e-14);
  // dA/dE at fixed density
  EXPECT_NEAR(entropy_per_energy(GAMMA, rho) * e, entropy_function(GAMMA, rho, e), 1e-14);
  const WeightedParticle w = gas(0.25, rho, p);
  EXPECT_NEAR(w.x, 0.25 / rho * std::pow(p, 1.0 / GAMMA), 1e-14);
  EXPECT_NEAR(w.pressure, p, 1e-13);
  EXPECT_NEAR(w.stiffness, GAMMA * p, 1e-13);
}

// at a contact (equal pressures) the weight is the ratio of the two volumes: LAMMPS's
// shock2d contact, masses 1 | 0.25, densities 0.5939 | 0.3964 at P* = 0.4821
TEST(VolumeWeights, ContactWeighsByVolume)
{
  const WeightedParticle heavy = gas(1.0, 0.5939, 0.4821), light = gas(0.25, 0.3964, 0.4821);
  const double volume_ratio = (0.25 / 0.3964) / (1.0 / 0.5939);
  EXPECT_NEAR(volume_weight(heavy, light), volume_ratio, 1e-12);
  EXPECT_NEAR(volume_weight(light, heavy), 1.0 / volume_ratio, 1e-12);
}

// equal particles, and particles that are not weighted (no entropy: not a gas, or A unset),
// count 1 as in the number density
TEST(VolumeWeights, NumberDensityWhereNothingDiffers)
{
  const WeightedParticle a = gas(1.0, 1.0, 1.0);
  EXPECT_DOUBLE_EQ(volume_weight(a, a), 1.0);
  const WeightedParticle none{0.0, 1.0, 1.4};
  EXPECT_DOUBLE_EQ(volume_weight(a, none), 1.0);
  EXPECT_DOUBLE_EQ(volume_weight(none, a), 1.0);
}

// a pressure step far above the softer side's stiffness (a shock into cold gas) blends the
// weight back to 1; the blend is phi = (dP / (dP + kappa min(rho C^2)))^2
TEST(VolumeWeights, StrongStepsBlendToOne)
{
  const WeightedParticle hot = gas(1.0, 4.0, 4.0 / 3.0), cold = gas(1.0, 1.0, 1e-9);
  EXPECT_NEAR(volume_weight(hot, cold), 1.0, 1e-6);
  EXPECT_NEAR(volume_weight(cold, hot), 1.0, 1e-6);
  // a moderate step: the closed form
  const WeightedParticle a = gas(1.0, 1.0, 1.0), b = gas(0.25, 0.25, 0.25);
  const double step = 0.75, soft = volume_weight_kappa * GAMMA * 0.25;
  const double phi = std::pow(step / (step + soft), 2);
  const double q = b.x / a.x;
  EXPECT_NEAR(volume_weight(a, b), (1.0 - phi) * q + phi, 1e-14);
}

// the ratio is bounded: a neighbour never counts more than q_max times or less than 1/q_max
TEST(VolumeWeights, RatioIsBounded)
{
  const WeightedParticle big = gas(100.0, 1.0, 1.0), small = gas(1.0, 1.0, 1.0);
  EXPECT_DOUBLE_EQ(volume_weight(small, big), volume_weight_ratio_max);
  EXPECT_DOUBLE_EQ(volume_weight(big, small), 1.0 / volume_weight_ratio_max);
}
