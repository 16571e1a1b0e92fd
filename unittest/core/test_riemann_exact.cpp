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

namespace {
// Checks a returned star state (p*, u*) against the wave relations of one side,
// each side with its own gamma, written out from first principles (not from the
// solver's pressure function):
// - shock (p* > p_K): the momentum jump gives the mass flux m = (p* - p_K)/(u_K - u*),
//   mass gives the shock speed S = u_K - m/rho_K and rho* = m/(u* - S); the energy
//   jump (enthalpy + kinetic energy in the shock frame) must then balance;
// - rarefaction: the isentrope rho* = rho_K (p*/p_K)^(1/gamma) and the Riemann
//   invariant u -/+ 2c/(gamma - 1) carried through the fan.
// sign = -1 for the left wave, +1 for the right one.
void expect_wave_relations(const GasSide &k, double p, double u, double sign)
{
  const double g = k.gamma, c = std::sqrt(g * k.pressure / k.rho);
  if (p > k.pressure) {
    const double m = (p - k.pressure) / (k.velocity - u);
    const double s = k.velocity - m / k.rho;
    const double rho = m / (u - s);
    EXPECT_GT(rho, k.rho);                      // compressive
    EXPECT_GT(sign * (s - k.velocity), 0.0);    // runs into side K
    const double wk = k.velocity - s, w = u - s;
    const double ahead = g / (g - 1.0) * k.pressure / k.rho + 0.5 * wk * wk;
    const double behind = g / (g - 1.0) * p / rho + 0.5 * w * w;
    // a converged p* (relative change below 1e-10, quadratic: far below) moves
    // the residual by ~1e-10 at most
    EXPECT_NEAR(behind, ahead, 1e-9 * ahead) << "shock energy jump, gamma " << g;
  } else {
    const double rho = k.rho * std::pow(p / k.pressure, 1.0 / g);
    const double cs = std::sqrt(g * p / rho);
    EXPECT_NEAR(u - sign * 2.0 * cs / (g - 1.0), k.velocity - sign * 2.0 * c / (g - 1.0),
                1e-9 * (c + std::fabs(k.velocity)))
        << "rarefaction invariant, gamma " << g;
  }
}

void expect_independent_star(const GasSide &l, const GasSide &r)
{
  const ExactContact s = exact_contact(l, r);
  ASSERT_FALSE(s.vacuum);
  expect_wave_relations(l, s.pressure, s.velocity, -1.0);
  expect_wave_relations(r, s.pressure, s.velocity, +1.0);
}
}    // namespace

// Unequal gammas and gamma 3 (the paper's shock tube): the returned star state
// satisfies the Rankine-Hugoniot or isentropic relations on each side with that
// side's own gamma, for every combination of shocks and rarefactions.
TEST(ExactContact, StarStateSatisfiesEachSidesWaveRelations)
{
  // paper's blast wave, gamma 1.3 | 1.4: rarefaction | shock
  expect_independent_star({1.0, 0.0, 3.0e10, 1.3}, {1.0, 0.0, 1.0e5, 1.4});
  // paper's shock tube, gamma 3: rarefaction | shock
  expect_independent_star({1500.0, 0.0, 3.0e4, 3.0}, {1200.0, 0.0, 1.0e4, 3.0});
  // colliding gamma 3 | 1.4: shock | shock
  expect_independent_star({1.0, 2.0, 1.0, 3.0}, {0.5, -1.0, 2.0, 1.4});
  // separating gamma 1.3 | 3: rarefaction | rarefaction
  expect_independent_star({1.0, -0.5, 1.0, 1.3}, {1.0, 0.5, 0.5, 3.0});
  // gamma 1.4 | 1.3, strong shock into the low-gamma side
  expect_independent_star({1.0, 0.0, 1000.0, 1.4}, {1.0, 0.0, 0.01, 1.3});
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

// The Newton iteration converges quadratically: against the fully converged root
// p* (not a rounded published value), the relative error after k + 1 iterations is
// at most C e_k^2 with Newton's constant C = p* |f''(p*)| / (2 f'(p*)) of the pressure
// function f = f_l + f_r + du (f'' by a central difference of f'); a factor 2 allows
// f''/f' to vary between the iterate and the root.  Checked while e_k^2 C is above
// round-off (1e-14), and the error must reach round-off within the 40 iterations.
namespace {
// the number of quadratic steps seen (the checks run inside)
int expect_quadratic_convergence(const GasSide &l, const GasSide &r)
{
  const double p_star = exact_contact(l, r, 0.0, 60).pressure;
  auto derivative = [&](double p) {
    double fl, dfl, fr, dfr;
    detail::pressure_function(l, detail::sound_speed(l), p, fl, dfl);
    detail::pressure_function(r, detail::sound_speed(r), p, fr, dfr);
    return dfl + dfr;
  };
  const double dp = 1e-4 * p_star;
  const double second = (derivative(p_star + dp) - derivative(p_star - dp)) / (2.0 * dp);
  const double newton = p_star * std::fabs(second) / (2.0 * derivative(p_star));
  double previous = std::fabs(exact_contact(l, r, 0.0, 1).pressure - p_star) / p_star;
  int quadratic_steps = 0;
  for (int k = 2; k <= 40 && newton * previous * previous > 1e-14; ++k) {
    const double error = std::fabs(exact_contact(l, r, 0.0, k).pressure - p_star) / p_star;
    EXPECT_LE(error, previous) << "iteration " << k;    // monotone
    if (previous < 0.1 / newton) {                      // inside the quadratic basin
      EXPECT_LE(error, 2.0 * newton * previous * previous) << "iteration " << k;
      ++quadratic_steps;
    }
    previous = error;
  }
  // with the default tolerance the solver stops at round-off
  EXPECT_LT(std::fabs(exact_contact(l, r).pressure - p_star) / p_star, 1e-14);
  return quadratic_steps;
}
}    // namespace

TEST(ExactContact, IterationConvergesQuadratically)
{
  // Toro's test 3: the adaptive guess starts 2e-5 off, one quadratic step to 1e-10
  EXPECT_GE(expect_quadratic_convergence({1.0, 0.0, 1000.0, 1.4}, {1.0, 0.0, 0.01, 1.4}), 1);
  // two strong shocks (Mach ~ 17): the guess starts 30 % off, so the quadratic
  // phase is seen over three steps (errors 0.3, 2e-2, 1e-4, 4e-9)
  EXPECT_GE(expect_quadratic_convergence({1.0, 20.0, 1.0, 1.4}, {1.0, -20.0, 1.0, 1.4}), 3);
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
