// Two-shock contact solver (core/riemann_two_shock.h) against closed forms and the exact
// ideal-gas solver.
#include "core/riemann_exact.h"
#include "core/riemann_two_shock.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace RiemannSPH;

static ShockSide gas(double rho, double u, double p, double gamma)
{
  const double a = 0.25 * (gamma + 1.0);
  return {rho, u, p, std::sqrt(gamma * p / rho), a, a, 0.0};
}

// Noh: cold gas (C = 0, P = 0) colliding at +-1: a strong shock, P* = rho (gamma+1)/2 u^2
// = 4/3 for gamma 5/3, U* = 0. The acoustic solution (10)-(11) has no impedance here.
TEST(TwoShock, ColdCollisionIsTheStrongShock)
{
  const ShockSide l{1.0, 1.0, 0.0, 0.0, 2.0 / 3.0, 2.0 / 3.0, 0.0};
  const ShockSide r{1.0, -1.0, 0.0, 0.0, 2.0 / 3.0, 2.0 / 3.0, 0.0};
  const ContactState s = two_shock_contact(l, r);
  EXPECT_NEAR(s.velocity, 0.0, 1e-15);
  EXPECT_NEAR(s.pressure, 4.0 / 3.0, 1e-14);
}

// Where both waves are shocks the ideal-gas impedance is the exact Rankine-Hugoniot one:
// the result is the exact solution (Toro's pressure function, riemann_exact.h), here for
// colliding streams of unequal gases and states.
TEST(TwoShock, ShockShockBreakupIsExact)
{
  const GasSide el{1.0, 2.0, 0.4, 1.4}, er{0.5, -1.5, 1.0, 5.0 / 3.0};
  const ExactContact exact = exact_contact(el, er, 1e-14);
  ASSERT_GT(exact.pressure, std::max(el.pressure, er.pressure));    // two shocks
  const ContactState s =
      two_shock_contact(gas(1.0, 2.0, 0.4, 1.4), gas(0.5, -1.5, 1.0, 5.0 / 3.0), 30, 1e-15);
  EXPECT_NEAR(s.pressure, exact.pressure, 1e-9 * exact.pressure);
  EXPECT_NEAR(s.velocity, exact.velocity, 1e-9);
}

// Mie-Gruneisen side (a = Sa, b = 0): a symmetric impact at +-Up of one material gives the
// Hugoniot P* = rho0 (Ca + Sa Up) Up (the linear Us-Up relation (A.12)).
TEST(TwoShock, SymmetricImpactFollowsTheLinearHugoniot)
{
  const double rho0 = 7900.0, ca = 4570.0, sa = 1.49, up = 500.0;
  const double inf = std::numeric_limits<double>::infinity();
  const ShockSide l{rho0, up, 0.0, ca, sa, 0.0, -inf}, r{rho0, -up, 0.0, ca, sa, 0.0, -inf};
  const ContactState s = two_shock_contact(l, r);
  EXPECT_NEAR(s.pressure, rho0 * (ca + sa * up) * up, 1e-9 * rho0 * ca * up);
  EXPECT_NEAR(s.velocity, 0.0, 1e-9);
}

// Weak waves: W = rho C + O(w), so P* and U* approach the acoustic solution with an error
// of second order in the jump: halving the jump quarters the difference.
TEST(TwoShock, WeakWavesReduceToTheAcousticSolution)
{
  double previous = 0.0;
  for (int k = 0; k < 4; k++) {
    const double eps = 1e-2 / std::pow(2.0, k);
    const ShockSide l = gas(1.0, eps, 1.0, 1.4), r = gas(1.0, -eps, 1.0, 1.4);
    const ContactState s = two_shock_contact(l, r);
    const ContactState a =
        acoustic_contact({eps, 1.0, l.rho * l.sound_speed}, {-eps, 1.0, r.rho * r.sound_speed});
    const double difference = std::fabs(s.pressure - a.pressure);
    EXPECT_LT(difference, eps * eps);
    if (k > 0) EXPECT_NEAR(previous / difference, 4.0, 0.05);
    previous = difference;
  }
}

// Exchange of i and j reverses the axis: U* changes sign, P* does not.
TEST(TwoShock, SymmetricUnderExchange)
{
  const ShockSide i = gas(1.0, 0.3, 2.0, 1.4), j = gas(0.2, -0.8, 0.1, 1.3);
  const ContactState a = two_shock_contact(i, j);
  ShockSide ri = i, rj = j;
  ri.velocity = -i.velocity;
  rj.velocity = -j.velocity;
  const ContactState b = two_shock_contact(rj, ri);
  EXPECT_NEAR(a.velocity, -b.velocity, 1e-13);
  EXPECT_NEAR(a.pressure, b.pressure, 1e-13);
}

// Two gases pulled apart fast enough to open a vacuum: a gas holds no tension, P* = 0
// (the linear rarefaction alone would give a negative pressure).
TEST(TwoShock, GasNeverPulls)
{
  const ShockSide l = gas(1.0, -5.0, 1.0, 1.4), r = gas(1.0, 5.0, 1.0, 1.4);
  const ContactState s = two_shock_contact(l, r);
  EXPECT_EQ(s.pressure, 0.0);
  EXPECT_NEAR(s.velocity, 0.0, 1e-14);
}

// Uniform state: no wave, the state itself.
TEST(TwoShock, UniformStateIsUnchanged)
{
  const ContactState s = two_shock_contact(gas(1.3, 0.7, 2.1, 1.4), gas(1.3, 0.7, 2.1, 1.4));
  EXPECT_DOUBLE_EQ(s.pressure, 2.1);
  EXPECT_DOUBLE_EQ(s.velocity, 0.7);
}
