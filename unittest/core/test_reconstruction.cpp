// Limited linear reconstruction of the contact states (core/reconstruction.h).
#include "core/reconstruction.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <tuple>

using namespace RiemannSPH;

static const Limiter limited[] = {Limiter::MINMOD, Limiter::VAN_LEER, Limiter::MC};

// A linear field: both particles' gradients give delta = Delta, and every limiter keeps
// psi(1) = 1, so both states are the midpoint value (second order).
TEST(Reconstruction, LinearFieldGivesTheMidpointOnBothSides)
{
  for (Limiter lim : {Limiter::MINMOD, Limiter::VAN_LEER, Limiter::MC, Limiter::UNLIMITED}) {
    const PairStates s = reconstruct_pair(lim, 2.0, 5.0, 3.0, 3.0);
    EXPECT_DOUBLE_EQ(s.left, 3.5);
    EXPECT_DOUBLE_EQ(s.right, 3.5);
  }
}

TEST(Reconstruction, NoLimiterIsFirstOrder)
{
  const PairStates s = reconstruct_pair(Limiter::NONE, 2.0, 5.0, 3.0, 3.0);
  EXPECT_EQ(s.left, 2.0);
  EXPECT_EQ(s.right, 5.0);
}

// The pair loop's half slopes (minmod and MC without a division, van Leer with one) are
// psi(r) Delta / 2 of Sweby's functions, r = (2 delta - Delta) / Delta, to round-off, over
// both signs and twelve decades of the ratio
TEST(Reconstruction, HalfSlopesAreTheLimiterFunctions)
{
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> exponent(-6.0, 6.0), sign(-1.0, 1.0);
  for (Limiter lim : limited) {
    for (int k = 0; k < 2000; k++) {
      const double difference = (sign(rng) < 0.0 ? -1.0 : 1.0) * std::pow(10.0, exponent(rng));
      const double ratio = (sign(rng) < 0.0 ? -1.0 : 1.0) * std::pow(10.0, exponent(rng));
      const double delta = 0.5 * (ratio + 1.0) * difference;    // backward = ratio Delta
      const double r = (2.0 * delta - difference) / difference;
      const double expected = 0.5 * limiter_function(lim, r) * difference;
      EXPECT_NEAR(limited_half_slope(lim, delta, difference), expected,
                  1e-14 * std::fabs(difference))
          << "limiter " << static_cast<int>(lim) << " r " << r;
    }
  }
}

// Sweby's closed forms: minmod max(0, min(1, r)), van Leer 2r/(1 + r), MC
// max(0, min(2r, (1 + r)/2, 2)), all zero for r <= 0 (an extremum).
TEST(Reconstruction, LimiterFunctionsClosedForms)
{
  EXPECT_DOUBLE_EQ(limiter_function(Limiter::MINMOD, 0.4), 0.4);
  EXPECT_DOUBLE_EQ(limiter_function(Limiter::MINMOD, 3.0), 1.0);
  EXPECT_DOUBLE_EQ(limiter_function(Limiter::VAN_LEER, 3.0), 1.5);
  EXPECT_DOUBLE_EQ(limiter_function(Limiter::MC, 0.2), 0.4);
  EXPECT_DOUBLE_EQ(limiter_function(Limiter::MC, 2.0), 1.5);
  EXPECT_DOUBLE_EQ(limiter_function(Limiter::MC, 5.0), 2.0);
  for (Limiter lim : limited) {
    EXPECT_EQ(limiter_function(lim, -0.5), 0.0);
    EXPECT_EQ(limiter_function(lim, 0.0), 0.0);
  }
}

// Symmetric limiters treat forward and backward slopes alike: psi(r)/r = psi(1/r).
TEST(Reconstruction, LimitersAreSymmetric)
{
  for (Limiter lim : limited)
    for (double r : {0.1, 0.5, 0.9, 1.7, 4.0, 30.0})
      EXPECT_NEAR(limiter_function(lim, r) / r, limiter_function(lim, 1.0 / r), 1e-14);
}

// At an extremum of the pair (the gradient points against the pair difference) that side
// stays first order: no new extremum is created.  The other side (r = 2 0.7 - 1 = 0.4)
// moves towards the first by psi(0.4)/2 of the difference.
TEST(Reconstruction, ExtremumKeepsFirstOrder)
{
  for (Limiter lim : limited) {
    const PairStates s = reconstruct_pair(lim, 1.0, 2.0, -0.5, 0.7);
    EXPECT_EQ(s.left, 1.0);
    EXPECT_NEAR(s.right, 2.0 - 0.5 * limiter_function(lim, 0.4), 1e-15);
  }
}

// A step: i's backward difference is zero (its central gradient is half the jump), so
// the state at the step stays first order, as MUSCL's one-sided limiters give; a
// reconstruction from the central gradient alone would smear the jump over more pairs.
TEST(Reconstruction, StepKeepsFirstOrder)
{
  for (Limiter lim : limited) {
    const PairStates s = reconstruct_pair(lim, 0.0, 1.0, 0.5, 0.5);
    EXPECT_EQ(s.left, 0.0);
    EXPECT_EQ(s.right, 1.0);
  }
}

// TVD bound 0 <= psi <= 2: each reconstructed state lies between the two particle values,
// whatever the gradients; minmod (psi <= 1) keeps the two states on their own halves.
TEST(Reconstruction, StatesStayBetweenTheParticleValues)
{
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int k = 0; k < 2000; k++) {
    const double qi = u(gen), qj = u(gen), di = 4.0 * u(gen), dj = 4.0 * u(gen);
    const double lo = std::min(qi, qj), hi = std::max(qi, qj), mid = 0.5 * (qi + qj);
    for (Limiter lim : limited) {
      const PairStates s = reconstruct_pair(lim, qi, qj, di, dj);
      EXPECT_GE(s.left, lo - 1e-15);
      EXPECT_LE(s.left, hi + 1e-15);
      EXPECT_GE(s.right, lo - 1e-15);
      EXPECT_LE(s.right, hi + 1e-15);
      if (lim == Limiter::MINMOD) {
        EXPECT_LE(std::fabs(s.left - qi), std::fabs(mid - qi) + 1e-15);
        EXPECT_LE(std::fabs(s.right - qj), std::fabs(mid - qj) + 1e-15);
      }
    }
  }
}

// Equal values: no slope (Delta = 0), whatever the gradients.
TEST(Reconstruction, UniformPairIsUnchanged)
{
  for (Limiter lim : limited) {
    const PairStates s = reconstruct_pair(lim, 4.0, 4.0, 1.0, -2.0);
    EXPECT_EQ(s.left, 4.0);
    EXPECT_EQ(s.right, 4.0);
  }
}

// The positivity bound: a particle at a free surface (q_i = 1 beside q_j = 35, its
// one-sided gradient giving delta_i = Delta) gets the pair mean 18 from the TVD limiter and
// 2 q_i = 2 with the bound, the largest state whose mirror image 2 q_i - q_i^R stays >= 0.
TEST(Reconstruction, PositivityBoundCapsAFreeSurfaceState)
{
  for (Limiter lim : limited) {
    const PairStates tvd = reconstruct_pair(lim, 1.0, 35.0, 34.0, 34.0);
    EXPECT_DOUBLE_EQ(tvd.left, 18.0);
    const PairStates s = positive_pair_states(lim, 1.0, 35.0, 34.0, 34.0, 0.0, 0.0);
    EXPECT_DOUBLE_EQ(s.left, 2.0);
    EXPECT_DOUBLE_EQ(s.right, 18.0);    // 35 - 17: within the bound of q_j = 35
  }
}

// Within the bound the TVD states come back unchanged, and every state with its mirror
// image stays above the floor for random pairs above it (floors 0 and -1).
TEST(Reconstruction, PositivityBoundKeepsTheProfileAboveTheFloor)
{
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> u(0.0, 10.0), g(-30.0, 30.0);
  for (double floor : {0.0, -1.0}) {
    for (Limiter lim : {Limiter::MINMOD, Limiter::VAN_LEER, Limiter::MC, Limiter::UNLIMITED}) {
      for (int n = 0; n < 2000; n++) {
        const double qi = floor + u(gen), qj = floor + u(gen), di = g(gen), dj = g(gen);
        const PairStates tvd = reconstruct_pair(lim, qi, qj, di, dj);
        const PairStates s = positive_pair_states(lim, qi, qj, di, dj, floor, floor);
        for (auto [q, state, plain] :
             {std::tuple{qi, s.left, tvd.left}, std::tuple{qj, s.right, tvd.right}}) {
          EXPECT_GE(state, floor - 1e-12);
          EXPECT_GE(2.0 * q - state, floor - 1e-12);
          if (std::fabs(plain - q) <= q - floor) EXPECT_EQ(state, plain);
        }
      }
    }
  }
}

// A particle at (or below) its floor keeps its own value.
TEST(Reconstruction, PositivityBoundAtTheFloorIsFirstOrder)
{
  const PairStates s = positive_pair_states(Limiter::VAN_LEER, 0.0, 2.0, 2.0, 2.0, 0.0, 0.0);
  EXPECT_EQ(s.left, 0.0);
  EXPECT_DOUBLE_EQ(s.right, 1.0);
}

TEST(Reconstruction, ExpansionFallbackOnlyWhereAPairSeparatesAcrossAnUnresolvedRatio)
{
  const ExpansionFallback k;
  const double c = 1.0, fast = 10.0 * k.separation_fraction * 2.0 * c;
  // a closing pair (a shock) and a pair at rest never fall back, whatever the ratio
  EXPECT_EQ(expansion_fallback(1.0, 1.0e5, -fast, c, c), 0.0);
  EXPECT_EQ(expansion_fallback(1.0, 1.0e5, 0.0, c, c), 0.0);
  // a separating pair within 2.7x (every resolved wave): none; past 20x: whole
  EXPECT_EQ(expansion_fallback(1.0, 2.7, fast, c, c), 0.0);
  EXPECT_EQ(expansion_fallback(21.0, 1.0, fast, c, c), 1.0);
  // half-way in ln(ratio) between e and e^3, and half-way into the separation ramp
  EXPECT_NEAR(expansion_fallback(1.0, std::exp(2.0), fast, c, c), 0.5, 1e-14);
  EXPECT_NEAR(expansion_fallback(1.0, 100.0, 0.5 * k.separation_fraction * 2.0 * c, c, c), 0.5,
              1e-14);
  // no pressure (vacuum, a cold gas): no ratio to take, first order comes from elsewhere
  EXPECT_EQ(expansion_fallback(0.0, 1.0, fast, c, c), 0.0);
  // continuous at both bounds
  for (double lr : {1.0, 3.0}) {
    const double r = std::exp(lr);
    EXPECT_NEAR(expansion_fallback(1.0, r * (1.0 + 1e-12), fast, c, c),
                expansion_fallback(1.0, r * (1.0 - 1e-12), fast, c, c), 1e-9);
  }
  // the states move to the particles' own values by the weight
  EXPECT_DOUBLE_EQ(towards_first_order(3.0, 1.0, 0.25), 2.5);
  EXPECT_DOUBLE_EQ(towards_first_order(3.0, 1.0, 0.0), 3.0);
}
