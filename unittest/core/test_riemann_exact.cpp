// Exact ideal-gas contact solver against published star states
// (E.F. Toro, Riemann Solvers and Numerical Methods for Fluid Dynamics,
// Table 4.3, quoted to 5-6 digits) and closed-form limits.
#include "core/riemann_exact.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace RiemannSPH;

namespace {
void expect_star(const GasSide &l, const GasSide &r, double p, double u, double rel)
{
  const ExactContact s = exact_contact(l, r);
  EXPECT_FALSE(s.vacuum);
  EXPECT_NEAR(s.pressure, p, rel * std::fabs(p));
  EXPECT_NEAR(s.velocity, u, rel * std::max(std::fabs(u), 1e-3));
}
}    // namespace

TEST(ExactContact, ToroTest1Sod)
{
  expect_star({1.0, 0.0, 1.0, 1.4}, {0.125, 0.0, 0.1, 1.4}, 0.30313, 0.92745, 2e-5);
}

TEST(ExactContact, ToroTest2Problem123)
{
  // two strong rarefactions: p* = 0.00189, u* = 0 (Toro quotes 3 digits)
  expect_star({1.0, -2.0, 0.4, 1.4}, {1.0, 2.0, 0.4, 1.4}, 0.00189, 0.0, 3e-3);
}

// tolerances: half a unit in the last digit Toro quotes
TEST(ExactContact, ToroTest3StrongBlast)
{
  expect_star({1.0, 0.0, 1000.0, 1.4}, {1.0, 0.0, 0.01, 1.4}, 460.894, 19.5975, 3e-6);
}

TEST(ExactContact, ToroTest5CollidingShocks)
{
  // the inputs are themselves rounded to 6 digits, which moves the star state by ~5e-6
  expect_star({5.99924, 19.5975, 460.894, 1.4}, {5.99242, -6.19633, 46.0950, 1.4}, 1691.64, 8.68975,
              1e-5);
}

// Unequal gammas: the star state satisfies f_l(p*) + f_r(p*) + du = 0 and both
// sides give the same u* (checked by evaluating the pressure function).
TEST(ExactContact, UnequalGammasSatisfyThePressureEquation)
{
  const GasSide l{1.0, 0.0, 3.0e10, 1.3}, r{1.0, 0.0, 1.0e5, 1.4};    // paper's blast wave
  const ExactContact s = exact_contact(l, r);
  double fl, dfl, fr, dfr;
  detail::pressure_function(l, detail::sound_speed(l), s.pressure, fl, dfl);
  detail::pressure_function(r, detail::sound_speed(r), s.pressure, fr, dfr);
  EXPECT_NEAR(l.velocity - fl, s.velocity, 1e-9 * std::fabs(s.velocity));
  EXPECT_NEAR(r.velocity + fr, s.velocity, 1e-9 * std::fabs(s.velocity));
  EXPECT_GT(s.pressure, r.pressure);
  EXPECT_LT(s.pressure, l.pressure);
  EXPECT_LE(s.iterations, 40);
}

TEST(ExactContact, MirrorSymmetry)
{
  const GasSide l{1.3, 0.7, 2.0, 1.4}, r{0.4, -0.2, 0.3, 1.67};
  const ExactContact a = exact_contact(l, r);
  const ExactContact b = exact_contact({r.rho, -r.velocity, r.pressure, r.gamma},
                                       {l.rho, -l.velocity, l.pressure, l.gamma});
  EXPECT_NEAR(a.pressure, b.pressure, 1e-10 * a.pressure);
  EXPECT_NEAR(a.velocity, -b.velocity, 1e-10 * std::fabs(a.velocity));
}

TEST(ExactContact, ContactDiscontinuityIsExact)
{
  const ExactContact s = exact_contact({1.0, 0.3, 2.0, 1.4}, {0.1, 0.3, 2.0, 1.2});
  EXPECT_NEAR(s.pressure, 2.0, 1e-12);
  EXPECT_NEAR(s.velocity, 0.3, 1e-12);
}

// Weak jumps: the exact solution reduces to the acoustic one (10)-(11), with a
// relative difference of the order of the jump dP/(gamma P).
TEST(ExactContact, ReducesToAcousticForWeakJumps)
{
  for (double dp : {1e-2, 1e-3, 1e-4}) {
    const GasSide l{1.2, 0.0, 1e5 * (1 + dp), 1.4}, r{1.0, 0.0, 1e5, 1.4};
    const ExactContact e = exact_contact(l, r);
    const ContactState a =
        acoustic_contact({l.velocity, l.pressure, l.rho * detail::sound_speed(l)},
                         {r.velocity, r.pressure, r.rho * detail::sound_speed(r)});
    EXPECT_NEAR(e.velocity, a.velocity, dp * std::fabs(e.velocity));
    EXPECT_NEAR(e.pressure, a.pressure, dp * dp * 1e5);
  }
}

// The Newton iteration converges monotonically (quadratically near the root):
// the residual after k iterations falls with k.
TEST(ExactContact, IterationConvergesMonotonically)
{
  const GasSide l{1.0, 0.0, 1000.0, 1.4}, r{1.0, 0.0, 0.01, 1.4};
  double previous = 1e300;
  for (int k = 1; k <= 8; ++k) {
    const ExactContact s = exact_contact(l, r, 0.0, k);
    const double error = std::fabs(s.pressure - 460.894) / 460.894;
    EXPECT_LE(error, previous * 1.000001 + 1e-6);
    previous = error;
  }
  EXPECT_LT(previous, 1e-5);
}

TEST(ExactContact, VacuumGivesZeroPressureAndNoNaN)
{
  const ExactContact s = exact_contact({1.0, -20.0, 0.4, 1.4}, {1.0, 20.0, 0.4, 1.4});
  EXPECT_TRUE(s.vacuum);
  EXPECT_EQ(s.pressure, 0.0);
  EXPECT_NEAR(s.velocity, 0.0, 1e-12);
  EXPECT_TRUE(std::isfinite(s.velocity));
}

TEST(ExactContact, NearVacuumStaysPositive)
{
  // just short of vacuum generation: 2c/(gamma-1) = 5 * sqrt(1.4 * 0.4) = 3.742
  const ExactContact s = exact_contact({1.0, -3.7, 0.4, 1.4}, {1.0, 3.7, 0.4, 1.4});
  EXPECT_FALSE(s.vacuum);
  EXPECT_GT(s.pressure, 0.0);
  EXPECT_LT(s.pressure, 1e-6);
  EXPECT_TRUE(std::isfinite(s.velocity));
}
