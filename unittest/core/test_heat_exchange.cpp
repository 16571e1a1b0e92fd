// Heat exchange of a pair, eqs. (39)-(46).
#include "core/heat_exchange.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace RiemannSPH;

namespace {
// Table I: aluminium and china
const ThermalParticle aluminium{1.0, 2700.0, 300.0, 209.0, 880.0};
const ThermalParticle china{0.9, 2500.0, 1000.0, 1.68, 920.0};
}    // namespace

// (43) makes the fluxes of the erf solution (42) equal at the contact:
// lambda_i (T* - T_i)/sqrt(a_i) = lambda_j (T_j - T*)/sqrt(a_j).
TEST(HeatExchange, BreakupContactTemperatureBalancesFluxes)
{
  const double t = contact_temperature_breakup(aluminium, china);
  const double flux_i = aluminium.conductivity * (t - aluminium.temperature) /
      std::sqrt(thermal_diffusivity(aluminium));
  const double flux_j =
      china.conductivity * (china.temperature - t) / std::sqrt(thermal_diffusivity(china));
  EXPECT_NEAR(flux_i, flux_j, 1e-12 * std::fabs(flux_i));
  EXPECT_GT(t, aluminium.temperature);
  EXPECT_LT(t, china.temperature);
}

// (39) balances the finite-difference fluxes (35)-(36) with dr_i = dr_j.
TEST(HeatExchange, ClearyContactTemperatureBalancesFluxes)
{
  const double t = contact_temperature_cleary(aluminium, china);
  EXPECT_NEAR(aluminium.conductivity * (t - aluminium.temperature),
              china.conductivity * (china.temperature - t), 1e-9);
}

// The pair exchange is symmetric in i, j: the terms of the pair (j, i) mirror
// those of (i, j), as the pair loop needs when it visits the pair from either
// side (newton off); so the heat that i gains is the heat that j loses, here
// computed from two separate evaluations (rounding of s vs 1/s in (46): 1e-14).
TEST(HeatExchange, ExchangeMirrorsUnderSwapAndConservesEnergy)
{
  const double h = 1e-3, dw = -0.5 / (1.5 * h), r = 1e-3;
  const HeatPairTerms cleary[2] = {heat_pair_terms<HeatModel::CLEARY>(aluminium, china, h, dw, r),
                                   heat_pair_terms<HeatModel::CLEARY>(china, aluminium, h, dw, r)};
  const HeatPairTerms contact[2] = {
      heat_pair_terms<HeatModel::CONTACT>(aluminium, china, h, dw, r),
      heat_pair_terms<HeatModel::CONTACT>(china, aluminium, h, dw, r)};
  for (const HeatPairTerms *terms : {cleary, contact}) {
    const HeatPairTerms &ij = terms[0], &ji = terms[1];
    EXPECT_NEAR(ji.de_i, ij.de_j, 1e-14 * std::fabs(ij.de_j));
    EXPECT_NEAR(ji.de_j, ij.de_i, 1e-14 * std::fabs(ij.de_i));
    // i's gain from the (i, j) visit against j's loss from the (j, i) visit
    EXPECT_NEAR(aluminium.mass * ij.de_i + china.mass * ji.de_i, 0.0,
                1e-14 * std::fabs(aluminium.mass * ij.de_i));
    EXPECT_GT(ij.de_i, 0.0);    // heat flows from hot china to cold aluminium
    EXPECT_LT(ji.de_i, 0.0);
  }
  // the two models differ for these materials (unequal diffusivities), so the
  // checks above saw two different conductances
  EXPECT_GT(std::fabs(cleary[0].de_i - contact[0].de_i), 1e-3 * std::fabs(cleary[0].de_i));
}

// With equal diffusivities (40) and (46) coincide (the paper, after (46)).
TEST(HeatExchange, ModelsCoincideForEqualDiffusivities)
{
  const ThermalParticle a{1.0, 1000.0, 300.0, 10.0, 500.0};
  const ThermalParticle b{1.0, 2000.0, 400.0, 40.0, 1000.0};    // same a = 2e-5
  EXPECT_NEAR(thermal_diffusivity(a), thermal_diffusivity(b), 1e-20);
  EXPECT_NEAR(pair_conductance<HeatModel::CLEARY>(a, b), pair_conductance<HeatModel::CONTACT>(a, b),
              1e-12);
  EXPECT_NEAR(contact_temperature_cleary(a, b), contact_temperature_breakup(a, b), 1e-12);
}

// Same material: the conductance is 2 lambda, and the 1D lattice sum of (40)
// is the centred second difference lambda/(rho Cv) (T_{i+1} - 2T_i + T_{i-1})/dx^2.
TEST(HeatExchange, LatticeSumIsTheHeatEquation1D)
{
  const double dx = 1e-3, rho = 2700.0, cv = 880.0, lambda = 209.0;
  const double m = rho * dx;
  const double dw = -0.75 / (1.5 * dx);    // W'(1) of the 1D kernel, h = dx
  ThermalParticle left{m, rho, 300.0, lambda, cv}, mid{m, rho, 310.0, lambda, cv},
      right{m, rho, 330.0, lambda, cv};
  const double rate = heat_pair_terms<HeatModel::CLEARY>(mid, left, dx, dw, dx).de_i +
      heat_pair_terms<HeatModel::CLEARY>(mid, right, dx, dw, dx).de_i;
  const double expected = lambda / rho * (330.0 - 2.0 * 310.0 + 300.0) / (dx * dx);
  EXPECT_NEAR(rate, expected, 1e-12 * std::fabs(expected));
}

TEST(HeatExchange, ThermalTimeStep)
{
  EXPECT_DOUBLE_EQ(thermal_time_step(0.15, 2700.0, 880.0, 1e-3, 209.0),
                   0.15 * 2700.0 * 880.0 * 1e-6 / 209.0);
  EXPECT_TRUE(std::isinf(thermal_time_step(0.15, 1.0, 1.0, 1.0, 0.0)));
}
