// Acoustic contact solution (10)-(11).
#include "core/riemann_acoustic.h"

#include <gtest/gtest.h>

using namespace RiemannSPH;

// Characteristic relations of linear acoustics: across the left-going wave
// P* - P_i = -Z_i (U* - U_i), across the right-going one P* - P_j = Z_j (U* - U_j).
TEST(AcousticContact, SatisfiesBothCharacteristicRelations)
{
  const AcousticSide l{12.0, 3e4, 1500.0 * 7.7}, r{-3.0, 1e4, 1200.0 * 5.0};
  const ContactState s = acoustic_contact(l, r);
  const double scale = 3e4;
  EXPECT_NEAR(s.pressure - l.pressure, -l.impedance * (s.velocity - l.velocity), 1e-12 * scale);
  EXPECT_NEAR(s.pressure - r.pressure, r.impedance * (s.velocity - r.velocity), 1e-12 * scale);
}

// Swapping i and j reverses the R axis: velocities change sign, P* does not.
TEST(AcousticContact, SymmetricUnderExchange)
{
  const AcousticSide i{2.5, 7e5, 3.1e6}, j{-1.5, 2e5, 1.7e6};
  const ContactState a = acoustic_contact(i, j);
  const ContactState b = acoustic_contact({-j.velocity, j.pressure, j.impedance},
                                          {-i.velocity, i.pressure, i.impedance});
  EXPECT_NEAR(a.velocity, -b.velocity, 1e-14 * 3.0);
  EXPECT_NEAR(a.pressure, b.pressure, 1e-14 * 7e5);
}

// Equal impedances: U* = mean U + (P_i - P_j)/(2Z), P* = mean P - Z (U_j - U_i)/2.
TEST(AcousticContact, EqualImpedanceClosedForm)
{
  const double z = 4.0e6;
  const ContactState s = acoustic_contact({1.0, 5e5, z}, {3.0, 1e5, z});
  EXPECT_NEAR(s.velocity, 2.0 + 4e5 / (2.0 * z), 1e-14);
  EXPECT_NEAR(s.pressure, 3e5 - z * 2.0 / 2.0, 1e-9);
}

TEST(AcousticContact, UniformStateIsUnchanged)
{
  const ContactState s = acoustic_contact({4.0, 1e5, 2e6}, {4.0, 1e5, 5e6});
  EXPECT_NEAR(s.velocity, 4.0, 1e-14);
  EXPECT_NEAR(s.pressure, 1e5, 1e-9);
}

TEST(AcousticContact, ZeroImpedanceFallsBackToMeans)
{
  const ContactState s = acoustic_contact({1.0, 0.0, 0.0}, {3.0, 0.0, 0.0});
  EXPECT_DOUBLE_EQ(s.velocity, 2.0);
  EXPECT_DOUBLE_EQ(s.pressure, 0.0);
}

// The exact contact velocity of a weak pressure step (|dP| << rho C^2):
// the acoustic solution is the first-order limit of the exact Riemann
// solution, U* = (P_i - P_j)/(Z_i + Z_j) for fluids initially at rest.
TEST(AcousticContact, PressureStepAtRest)
{
  const double zi = 1500.0 * 7.746, zj = 1200.0 * 5.0;
  const ContactState s = acoustic_contact({0.0, 3e4, zi}, {0.0, 1e4, zj});
  EXPECT_NEAR(s.velocity, 2e4 / (zi + zj), 1e-14);
  EXPECT_NEAR(s.pressure, (1e4 * zi + 3e4 * zj) / (zi + zj), 1e-9);
}
