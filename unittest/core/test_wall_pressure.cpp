// Wall pressure of Adami, Hu & Adams (2012), eq. (27): a Shepard interpolation of the fluid
// pressures carried along the hydrostatic gradient reproduces a hydrostatic field exactly.
#include "core/wall_pressure.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace RiemannSPH;

namespace {
struct Sums {
  double weight = 0.0, pressure = 0.0;
  void add(double w, double p_f, double rho_f, const double *r_w, const double *r_f,
           const double *a)
  {
    const double d[3] = {r_w[0] - r_f[0], r_w[1] - r_f[1], r_w[2] - r_f[2]};
    weight += w;
    pressure += w * fluid_pressure_at_wall(p_f, rho_f, d, a);
  }
};
}    // namespace

TEST(WallPressure, ReproducesAHydrostaticFieldWithAnyWeights)
{
  // P(r) = P_ref + rho a . (r - r_ref): every fluid particle carried to the wall gives P(r_w)
  const double rho = 1000.0, p_ref = 2.0e3;
  const double a[3] = {0.3, -9.81, 0.1}, r_ref[3] = {0.0, 0.2, 0.0};
  auto exact = [&](const double *r) {
    return p_ref +
        rho * (a[0] * (r[0] - r_ref[0]) + a[1] * (r[1] - r_ref[1]) + a[2] * (r[2] - r_ref[2]));
  };
  const double r_w[3] = {0.05, -0.01, 0.0};
  const double fluid[4][3] = {
      {0.04, 0.005, 0.0}, {0.06, 0.004, 0.01}, {0.05, 0.02, -0.01}, {0.03, 0.011, 0.0}};
  const double weights[4] = {0.7, 0.05, 1.3, 0.2};
  Sums sums;
  for (int f = 0; f < 4; f++) sums.add(weights[f], exact(fluid[f]), rho, r_w, fluid[f], a);
  EXPECT_NEAR(wall_pressure(sums.weight, sums.pressure, -1.0), exact(r_w), 1e-12 * exact(r_w));
}

TEST(WallPressure, WithoutAccelerationIsTheShepardMean)
{
  const double a[3] = {0.0, 0.0, 0.0}, r_w[3] = {0.0, 0.0, 0.0}, r_f[3] = {1.0, 2.0, 3.0};
  Sums sums;
  sums.add(1.0, 10.0, 1.0, r_w, r_f, a);
  sums.add(3.0, 20.0, 5.0, r_w, r_f, a);
  EXPECT_DOUBLE_EQ(wall_pressure(sums.weight, sums.pressure, -1.0), (10.0 + 3.0 * 20.0) / 4.0);
}

TEST(WallPressure, AWallParticleNoFluidReachesKeepsItsPressure)
{
  EXPECT_DOUBLE_EQ(wall_pressure(0.0, 0.0, 123.0), 123.0);
}

namespace {
// the moments of wall particle (0, row) of a slab of ROWS layers (y = 0, -1, ...) on a square
// lattice of unit spacing, over the disc of radius SUPPORT, in 2D, turned by ANGLE
void slab_moments(int rows, int row, double support, double angle, double *moments)
{
  for (int k = 0; k < 10; k++) moments[k] = 0.0;
  const double c = std::cos(angle), s = std::sin(angle);
  for (int ix = -10; ix <= 10; ix++)
    for (int iy = 0; iy > -rows; iy--) {
      const double dx = ix, dy = iy + row;    // r_w' - r_w before the turn
      const double r = std::hypot(dx, dy);
      if (r >= support) continue;
      const double d[3] = {c * dx - s * dy, s * dx + c * dy, 0.0};
      add_wall_neighbour(moments, 1.0 - r / support, d);
    }
}
}    // namespace

TEST(WallPressure, NormalAxisOfASlabIsAcrossItInEveryLayer)
{
  // a wall of three layers seen with a support of 2.5 spacings (the default eta = 1.25), and
  // the two layers of a thick wall that a fluid one spacing above its surface reaches (deeper
  // layers see the wall on all sides, and no fluid): the axis is across the slab in each
  // layer, turned with it
  for (int rows : {3, 8})
    for (int row = 0; row < (rows == 3 ? 3 : 2); row++)
      for (double angle : {0.0, 0.5, 1.2}) {
        double moments[10], n[3];
        slab_moments(rows, row, 2.5, angle, moments);
        wall_normal_axis<2>(moments, n);
        const double across[2] = {-std::sin(angle), std::cos(angle)};
        EXPECT_NEAR(std::fabs(n[0] * across[0] + n[1] * across[1]), 1.0, 1e-12)
            << rows << " rows, layer " << row << ", angle " << angle;
        EXPECT_EQ(n[2], 0.0);
      }
}

TEST(WallPressure, MirroredVelocityKeepsTheTangentialFlowAndReversesTheNormal)
{
  const double n[3] = {0.0, 1.0, 0.0}, wall[3] = {0.5, 0.0, 0.0};
  const double fluid[3] = {3.0, -2.0, 0.25};
  double m[3];
  mirrored_wall_velocity(fluid, wall, n, m);
  EXPECT_DOUBLE_EQ(m[0], 3.0);
  EXPECT_DOUBLE_EQ(m[1], 2.0);
  EXPECT_DOUBLE_EQ(m[2], 0.25);
  // a pair along the wall sees no jump, one across it twice the normal approach speed
  const double zero[3] = {0.0, 0.0, 0.0};
  mirrored_wall_velocity(fluid, wall, zero, m);    // no normal: the fluid's own velocity
  EXPECT_DOUBLE_EQ(m[1], -2.0);
}
