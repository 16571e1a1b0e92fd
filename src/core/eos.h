/* -*- c++ -*- ----------------------------------------------------------
   Riemann SPH plugin for LAMMPS: physics core (no LAMMPS dependencies).

   Equations of state of Parshikov & Medin (2002) and their sound speeds:
     ideal_gas  P = (gamma - 1) rho E                 eq. (49)
     linear     P = K (rho - rho0) / rho0              eq. (50)
     linear_c0  P = (rho - rho0) C0^2                  eq. (54)
     none       no mechanical response (heat conduction alone)
------------------------------------------------------------------------- */

#ifndef RIEMANN_SPH_CORE_EOS_H
#define RIEMANN_SPH_CORE_EOS_H

#include <cmath>
#include <string>

namespace RiemannSPH {

enum class EosKind { IDEAL_GAS, LINEAR, LINEAR_C0, NONE };

// A named material as read from a potentials/ materials file.
struct Material {
  std::string name;
  EosKind eos = EosKind::IDEAL_GAS;
  double gamma = 0.0;            // ideal_gas: ratio of specific heats
  double rho0 = 0.0;             // linear, linear_c0: reference density
  double bulk_modulus = 0.0;     // linear: K
  double sound_speed0 = 0.0;     // linear_c0: C0
  double heat_capacity = 0.0;    // Cv, optional for every EOS (heat conduction)
  double conductivity = 0.0;     // lambda, optional for every EOS (heat conduction)
  bool has_thermal() const { return heat_capacity > 0.0 && conductivity > 0.0; }
};

struct EosState {
  double pressure;
  double sound_speed;
};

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
