/* -*- c++ -*- ----------------------------------------------------------
   Riemann SPH plugin for LAMMPS: physics core (no LAMMPS dependencies).

   Heat conduction between two particles, Parshikov & Medin (2002)
   section 3.  The SPH energy equation (34) with the finite-difference
   fluxes (35)-(36) across the contact at temperature T*:

   Cleary & Monaghan, eqs. (37)-(40): equal fluxes and
     dr_i = dr_j = r/2  ->  T* = (l_i T_i + l_j T_j)/(l_i + l_j)       (39)
     dE_i/dt = -sum_j m_j W'/(rho_j rho_i h) 4 l_i l_j/(l_i + l_j) (T_j - T_i)/r    (40)

   Contact temperature of a thermal discontinuity breakup, eqs. (42)-(46):
     T* = (l_i T_i + l_j T_j s)/(l_i + l_j s),  s = sqrt(a_i/a_j)      (43)
     dr_i + dr_j = r, dr_i/dr_j = s                                    (45)
     dE_i/dt = -sum_j m_j W'/(rho_j rho_i h) 2 l_i l_j (1 + s)/(l_i + l_j s) (T_j - T_i)/r  (46)

   with a = l/(rho Cv) the thermal diffusivity (44).  Both conductances are
   symmetric in i, j, so the pair exchange conserves energy exactly.
------------------------------------------------------------------------- */

#ifndef RIEMANN_SPH_CORE_HEAT_EXCHANGE_H
#define RIEMANN_SPH_CORE_HEAT_EXCHANGE_H

#include <cmath>

namespace RiemannSPH {

enum class HeatModel { NONE = 0, CLEARY = 1, CONTACT = 2 };

struct ThermalParticle {
  double mass;
  double rho;
  double temperature;
  double conductivity;     // lambda
  double heat_capacity;    // Cv (per unit mass)
};

inline double thermal_diffusivity(const ThermalParticle &p)
{
  return p.conductivity / (p.rho * p.heat_capacity);    // (44)
}

// Contact temperature of Cleary & Monaghan, eq. (39).
inline double contact_temperature_cleary(const ThermalParticle &i, const ThermalParticle &j)
{
  return (i.conductivity * i.temperature + j.conductivity * j.temperature) /
      (i.conductivity + j.conductivity);
}

// Contact temperature of the thermal discontinuity breakup, eq. (43).
inline double contact_temperature_breakup(const ThermalParticle &i, const ThermalParticle &j)
{
  const double s = std::sqrt(thermal_diffusivity(i) / thermal_diffusivity(j));
  return (i.conductivity * i.temperature + j.conductivity * j.temperature * s) /
      (i.conductivity + j.conductivity * s);
}

// The pair conductance K of (40) or (46): dE_i/dt = -sum m_j W'/(rho_j rho_i h) K (T_j - T_i)/r.
template <HeatModel MODEL>
inline double pair_conductance(const ThermalParticle &i, const ThermalParticle &j)
{
  static_assert(MODEL != HeatModel::NONE, "no conductance without a heat model");
  const double li = i.conductivity, lj = j.conductivity;
  if (!(li > 0.0 && lj > 0.0)) return 0.0;
  if constexpr (MODEL == HeatModel::CLEARY) {
    return 4.0 * li * lj / (li + lj);
  } else {
    const double s = std::sqrt(thermal_diffusivity(i) / thermal_diffusivity(j));
    return 2.0 * li * lj * (1.0 + s) / (li + lj * s);
  }
}

struct HeatPairTerms {
  double de_i;    // contribution to dE_i/dt
  double de_j;    // contribution to dE_j/dt (m_i de_i + m_j de_j = 0)
};

// dw = W'(r/h) with its normalisation, h the pair smoothing length, r = |r_j - r_i|.
template <HeatModel MODEL>
inline HeatPairTerms heat_pair_terms(const ThermalParticle &i, const ThermalParticle &j, double h,
                                     double dw, double r)
{
  // heat flowing into i: m_i dE_i/dt = -m_i m_j W' K (T_j - T_i) / (rho_i rho_j h r)
  const double q = -i.mass * j.mass * dw * pair_conductance<MODEL>(i, j) *
      (j.temperature - i.temperature) / (i.rho * j.rho * h * r);
  return {q / i.mass, -q / j.mass};
}

// Thermal time step of one particle, eq. (41): dt = beta rho Cv h^2 / lambda.
inline double thermal_time_step(double beta, double rho, double heat_capacity, double h,
                                double conductivity)
{
  return conductivity > 0.0 ? beta * rho * heat_capacity * h * h / conductivity : HUGE_VAL;
}

}    // namespace RiemannSPH

#endif
