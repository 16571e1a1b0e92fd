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

// The low-dissipation contact (Zhang, Hu & Adams 2017): a compression of c_bar / kappa or
// more is the acoustic solution; an expansion keeps only the impedance-weighted mean pressure;
// in between the dissipative part of P* scales linearly.  U* is that of (10)-(11) throughout.
TEST(LowDissipationContact, FullInStrongCompression)
{
  const double rho = 1000.0, c = 20.0, z = rho * c;
  const AcousticSide l{10.0, 2e3, z}, r{-5.0, 1e3, z};    // closing at 15 > c / 3
  const ContactState a = acoustic_contact(l, r), s = low_dissipation_contact(l, r, rho, rho);
  EXPECT_DOUBLE_EQ(s.velocity, a.velocity);
  EXPECT_NEAR(s.pressure, a.pressure, 1e-12 * a.pressure);
}

TEST(LowDissipationContact, NoDissipationInExpansion)
{
  const double zl = 1000.0 * 20.0, zr = 1100.0 * 25.0;
  const AcousticSide l{-2.0, 2e3, zl}, r{3.0, 1e3, zr};    // opening
  const ContactState a = acoustic_contact(l, r);
  const ContactState s = low_dissipation_contact(l, r, 1000.0, 1100.0);
  EXPECT_DOUBLE_EQ(s.velocity, a.velocity);
  EXPECT_NEAR(s.pressure, (1e3 * zl + 2e3 * zr) / (zl + zr), 1e-12 * 2e3);
}

TEST(LowDissipationContact, LinearInWeakCompression)
{
  // equal states: c_bar = C, eta = kappa dU / C
  const double rho = 2700.0, c = 5200.0, z = rho * c, du = 100.0;
  const AcousticSide l{0.5 * du, 1e6, z}, r{-0.5 * du, 1e6, z};
  const double eta = LOW_DISSIPATION_KAPPA * du / c;
  EXPECT_NEAR(low_dissipation_factor(l, r, rho, rho, LOW_DISSIPATION_KAPPA), eta, 1e-15);
  const ContactState s = low_dissipation_contact(l, r, rho, rho);
  EXPECT_NEAR(s.pressure, 1e6 + eta * z * du / 2.0, 1e-9 * 1e6);
  EXPECT_NEAR(s.velocity, 0.0, 1e-14);
}

// Zhang, Hu & Adams's mean sound speed of two materials:
// 1 / c_bar = (rho_L + rho_R) (Z_L + Z_R) / (2 (Z_L^2 + Z_R^2))
TEST(LowDissipationContact, MeanSoundSpeedOfTwoMaterials)
{
  const double rl = 1000.0, cl = 20.0, rr = 3000.0, cr = 60.0;
  const double zl = rl * cl, zr = rr * cr;
  const double cbar = 2.0 * (zl * zl + zr * zr) / ((rl + rr) * (zl + zr));
  const double du = 0.1 * cbar;    // eta = 0.3
  const AcousticSide l{du, 0.0, zl}, r{0.0, 0.0, zr};
  EXPECT_NEAR(low_dissipation_factor(l, r, rl, rr, 3.0), 0.3, 1e-14);
}
