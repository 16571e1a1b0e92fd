// Size-based neighbour reach: half-supports sum to the pair support of (47)-(48);
// the rebuild rule keeps a growing particle inside its listed radius.
#include "core/neighbour_reach.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace RiemannSPH;

TEST(NeighbourReach, HalfSupportsSumToThePairSupport)
{
  // r < kernel_support h_ij with h_ij = eta (D_i + D_j)/2, for unequal particles
  for (double eta : {1.0, 1.3, 1.5})
    for (double di : {0.5, 1.0, 3.0})
      for (double dj : {0.25, 1.0, 7.0}) {
        const double pair_support = kernel_support * eta * pair_smoothing_length(di, dj);
        EXPECT_NEAR(half_support(eta, di) + half_support(eta, dj), pair_support,
                    1e-15 * pair_support);
      }
}

TEST(NeighbourReach, ListedRadiusHoldsTheAllowance)
{
  EXPECT_DOUBLE_EQ(list_radius(2.0), 2.0 * (1.0 + list_allowance));
  EXPECT_FALSE(list_outgrown(2.0, list_radius(2.0)));
  EXPECT_TRUE(list_outgrown(list_radius(2.0) * (1.0 + 1e-12), list_radius(2.0)));
}

TEST(NeighbourReach, PredictedGrowthFollowsTheDiameterOfB1)
{
  // D ~ rho^(-1/d): a density falling at rate r grows D by r dt / d to first order
  for (int dim = 1; dim <= 3; dim++) {
    const double rho = 2.0, drho = -0.1, dt = 0.01;
    const double d0 = particle_diameter(dim, 1.0, rho);
    const double d1 = particle_diameter(dim, 1.0, rho + drho * dt);
    EXPECT_NEAR(predicted_growth(dim, rho, drho, dt), d1 / d0 - 1.0, 1e-6);
  }
  EXPECT_EQ(predicted_growth(3, 1.0, +5.0, 0.1), 0.0);    // compression: no growth
}

TEST(NeighbourReach, RebuildIsAskedOneStepBeforeTheParticleOutgrowsItsRadius)
{
  const double listed = list_radius(1.0);
  // at rest a rebuild comes at half the allowance
  EXPECT_FALSE(list_rebuild_needed(1.0, listed, 0.0));
  EXPECT_FALSE(list_rebuild_needed(1.04, listed, 0.0));
  EXPECT_TRUE(list_rebuild_needed(1.05, listed, 0.0));
  // growing at g per step: every step that passes is followed by one that stays inside
  for (double g : {0.001, 0.01, 0.03, 0.1, 0.3}) {
    double s = 1.0;
    int steps = 0;
    while (!list_rebuild_needed(s, listed, g) && steps < 100000) {
      s *= 1.0 + g;
      steps++;
      ASSERT_FALSE(list_outgrown(s, listed)) << "g " << g << " step " << steps;
    }
    EXPECT_LT(steps, 100000);
  }
}

TEST(NeighbourReach, SkinSlackCoversWhatTheParticlesHaveNotMoved)
{
  // a particle at rest may outgrow R by half the skin; one that moved the half skin by nothing
  const double listed = list_radius(1.0), skin = 0.3;
  EXPECT_FALSE(list_outgrown(listed + 0.14, listed, list_slack(skin, 0.0)));
  EXPECT_TRUE(list_outgrown(listed + 0.16, listed, list_slack(skin, 0.0)));
  EXPECT_TRUE(list_outgrown(listed + 0.01, listed, list_slack(skin, 0.15)));
  EXPECT_FALSE(list_outgrown(listed, listed, list_slack(skin, 0.2)));    // negative slack: 0
  // the rule: two particles within it, a pair left out (r > R_i + R_j + skin at the build)
  // that came closer by their displacements does not interact
  const double ri = 1.1, rj = 2.2, di = 0.05, dj = 0.1;
  const double r_now = (ri + rj + skin) - di - dj + 1e-12;
  const double si = ri + list_slack(skin, di), sj = rj + list_slack(skin, dj);
  EXPECT_LE(si + sj, r_now);
}

// The rebuild request uses the same slack as the check: a particle growing at g per step
// whose slack the skin leaves (half the skin less its displacement, growing by u per step)
// is asked to rebuild before any step at which the check would find it outgrown, and later
// than without the slack
TEST(NeighbourReach, RebuildRequestCountsTheSkinSlack)
{
  const double listed = list_radius(1.0), skin = 0.3;
  for (double g : {0.001, 0.01, 0.03, 0.1}) {
    for (double u : {0.0, 0.002, 0.02}) {
      double s = 1.0, moved = 0.0;
      int steps = 0, steps_without_slack = -1;
      while (steps < 100000) {
        if (steps_without_slack < 0 && list_rebuild_needed(s, listed, g))
          steps_without_slack = steps;
        // the request looks one step ahead: its displacement then, with twice the step's
        if (list_rebuild_needed(s, listed, g, list_slack(skin, moved + 2.0 * u))) break;
        s *= 1.0 + g;
        moved += u;
        steps++;
        ASSERT_FALSE(list_outgrown(s, listed, list_slack(skin, moved)))
            << "g " << g << " u " << u << " step " << steps;
      }
      EXPECT_LT(steps, 100000);
      EXPECT_GE(steps, steps_without_slack);
    }
  }
}

TEST(NeighbourReach, CutoffIsEnlargedOneStepBeforeTheLargestParticleOutgrowsIt)
{
  // the foreseen diameter carries the rebuild rule's margin: half the allowance at rest,
  // twice the growth of one step beyond it
  EXPECT_DOUBLE_EQ(foreseen_diameter(2.0, 0.0), 2.0 * (1.0 + 0.5 * list_allowance));
  EXPECT_DOUBLE_EQ(foreseen_diameter(2.0, 0.1), 2.0 * 1.2);
  // a particle growing by g per step and enlarged for when its foreseen diameter passes the
  // limit never reaches the limit at the next step: D (1 + g) < D (1 + 2 g)
  for (double g : {0.0, 0.01, 0.1, 0.5}) {
    const double limit = 1.0;
    double d = 0.5;
    int steps = 0;
    while (foreseen_diameter(d, g) <= limit && steps < 100000) {
      d *= 1.0 + g;
      steps++;
      ASSERT_LE(d, limit) << "g " << g;
    }
    if (g > 0.0) EXPECT_LT(d * (1.0 + g), limit * (1.0 + 2.0 * g));
  }
}

TEST(NeighbourReach, HeldKernelReachesNoFurtherThanItsList)
{
  // a kernel whose density fell too fast is held to the listed reach: its half-support is then
  // that reach exactly, which list_outgrown accepts; one within the reach is left alone
  const double listed = list_radius(1.0), skin = 0.3, moved = 0.05;
  const double reach = listed_reach(listed, list_slack(skin, moved));
  EXPECT_DOUBLE_EQ(reach, listed + 0.5 * skin - moved);
  EXPECT_DOUBLE_EQ(listed_reach(listed, list_slack(skin, 0.2)), listed);    // no negative slack
  const double eta = 1.2, diameter = 2.0;    // half-support 2.4, past the reach 1.2
  const double s = half_support(eta, diameter);
  const double held = held_diameter(diameter, s, reach);
  EXPECT_NEAR(half_support(eta, held), reach, 1e-14);
  EXPECT_FALSE(
      list_outgrown(half_support(eta, held) * (1.0 - 1e-15), listed, list_slack(skin, moved)));
  EXPECT_EQ(held_diameter(0.5, half_support(eta, 0.5), reach), 0.5);
}
