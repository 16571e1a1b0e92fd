/* -*- c++ -*- ----------------------------------------------------------
   Riemann SPH plugin for LAMMPS: physics core (no LAMMPS dependencies).

   Equations of state of Parshikov & Medin (2002) and their sound speeds:
     ideal_gas  P = (gamma - 1) rho E                 eq. (49)
     linear     P = K (rho - rho0) / rho0              eq. (50)
     linear_c0  P = (rho - rho0) C0^2                  eq. (54)
     mie_gruneisen  P = P_H + Gamma rho (E - E_H) (rho > rho0),
                    P = Gamma rho E + K (rho - rho0)/rho0 (rho <= rho0)      eq. (A.11)
     none       no mechanical response (heat conduction alone)
------------------------------------------------------------------------- */

#ifndef RIEMANN_SPH_CORE_EOS_H
#define RIEMANN_SPH_CORE_EOS_H

#include <cmath>
#include <string>

namespace RiemannSPH {

enum class EosKind { IDEAL_GAS, LINEAR, LINEAR_C0, MIE_GRUNEISEN, NONE };

// A named material as read from a potentials/ materials file.
struct Material {
  std::string name;
  EosKind eos = EosKind::IDEAL_GAS;
  double gamma = 0.0;            // ideal_gas: ratio of specific heats
  double rho0 = 0.0;             // linear, linear_c0: reference density
  double bulk_modulus = 0.0;     // linear: K
  double sound_speed0 = 0.0;     // linear_c0: C0
  double gruneisen = 0.0;        // mie_gruneisen: Gamma
  double hugoniot_c = 0.0;       // mie_gruneisen: Ca of Us = Ca + Sa Up (A.12)
  double hugoniot_s = 0.0;       // mie_gruneisen: Sa
  double heat_capacity = 0.0;    // Cv, optional for every EOS (heat conduction)
  double conductivity = 0.0;     // lambda, optional for every EOS (heat conduction)
  double shear_modulus = 0.0;    // G, optional for solid EOS (strength); 0: a fluid
  double yield_stress = 0.0;     // Y0, optional with G; 0: no yield limit (elastic)
  bool has_thermal() const { return heat_capacity > 0.0 && conductivity > 0.0; }
  bool has_strength() const { return shear_modulus > 0.0; }
};

struct EosState {
  double pressure;
  double sound_speed;
};

// Mie-Gruneisen (A.11) with the Hugoniot (A.12) as reference in compression.
// eta = (rho - rho0)/rho, P_H = rho0 Ca^2 eta/(1 - Sa eta)^2, E_H = P_H eta/(2 rho0).
// Sound speed C^2 = dP/drho|_E + (P/rho^2) dP/dE|_rho (isentropic, dE = P/rho^2 drho).
inline EosState mie_gruneisen_state(const Material &mat, double rho, double energy)
{
  const double rho0 = mat.rho0, g = mat.gruneisen;
  double p, dp_drho, dp_de = g * rho;
  if (rho > rho0) {
    const double eta = (rho - rho0) / rho;
    const double deta_drho = rho0 / (rho * rho);
    const double denom = 1.0 - mat.hugoniot_s * eta;
    const double c2 = mat.hugoniot_c * mat.hugoniot_c;
    const double ph = rho0 * c2 * eta / (denom * denom);
    const double dph_deta = rho0 * c2 * (1.0 + mat.hugoniot_s * eta) / (denom * denom * denom);
    const double eh = ph * eta / (2.0 * rho0);
    const double deh_deta = (dph_deta * eta + ph) / (2.0 * rho0);
    p = ph + g * rho * (energy - eh);
    dp_drho = dph_deta * deta_drho + g * (energy - eh) - g * rho * deh_deta * deta_drho;
  } else {
    p = g * rho * energy + mat.bulk_modulus * (rho - rho0) / rho0;
    dp_drho = g * energy + mat.bulk_modulus / rho0;
  }
  const double c2 = dp_drho + p / (rho * rho) * dp_de;
  return {p, c2 > 0.0 ? std::sqrt(c2) : 0.0};
}

// Pressure and adiabatic sound speed C = sqrt(dP/drho at constant entropy).
//   ideal gas: dP/drho|_s = gamma P / rho = gamma (gamma - 1) E
//   linear:    dP/drho = K / rho0 (E does not enter)
//   linear_c0: dP/drho = C0^2
// A negative energy of a gas gives a negative pressure; its sound speed is
// then taken as zero (no real acoustic wave exists).
inline EosState eos_state(const Material &mat, double rho, double energy)
{
  switch (mat.eos) {
    case EosKind::IDEAL_GAS: {
      const double p = (mat.gamma - 1.0) * rho * energy;
      const double c2 = mat.gamma * (mat.gamma - 1.0) * energy;
      return {p, c2 > 0.0 ? std::sqrt(c2) : 0.0};
    }
    case EosKind::LINEAR:
      return {mat.bulk_modulus * (rho - mat.rho0) / mat.rho0,
              std::sqrt(mat.bulk_modulus / mat.rho0)};
    case EosKind::LINEAR_C0:
      return {(rho - mat.rho0) * mat.sound_speed0 * mat.sound_speed0, mat.sound_speed0};
    case EosKind::MIE_GRUNEISEN:
      return mie_gruneisen_state(mat, rho, energy);
    case EosKind::NONE:
      return {0.0, 0.0};
  }
  return {0.0, 0.0};
}

// Specific internal energy of an ideal gas at given pressure and density (inverse of (49)).
inline double ideal_gas_energy(double gamma, double rho, double pressure)
{
  return pressure / ((gamma - 1.0) * rho);
}

}    // namespace RiemannSPH

#endif
