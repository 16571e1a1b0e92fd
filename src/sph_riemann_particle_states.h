/* -*- c++ -*- ----------------------------------------------------------
   Riemann SPH plugin for LAMMPS.

   The per-particle state that pair sph/riemann and fix sph/riemann both
   read, of owned and ghost particles: the pressure of (22), the sound
   speed that limits the step (B.17) (C, or the longitudinal C^l of
   (23)-(24) for a solid), the impedances rho C^l and rho C^t of the contact
   solution (10)-(11), (23)-(28), the temperature E/Cv of the heat exchange
   and the diameter D of (48).  The pair fills it at each force call for the
   density of that call; the fix refreshes the entries of its own particles
   at the end of a step, after its update (the pair owns the arrays, which
   grow with atom->nmax).
------------------------------------------------------------------------- */

#ifndef LMP_SPH_RIEMANN_PARTICLE_STATES_H
#define LMP_SPH_RIEMANN_PARTICLE_STATES_H

#include "pointers.h"

#include "core/eos.h"

#include <vector>

namespace LAMMPS_NS {

class SPHRiemannParticleStates : protected Pointers {
 public:
  explicit SPHRiemannParticleStates(class LAMMPS *);
  ~SPHRiemannParticleStates() override;

  // what the states are made of in this run: the material of each atom type (1-based),
  // the kernel dimension of D, whether some material has strength, plane stress (P =
  // S^zz) and heat (the temperature array)
  struct Model {
    std::vector<RiemannSPH::Material> type_material;
    int kernel_dim = 3;
    bool strength = false;
    bool plane_stress = false;
    bool heat = false;
  };
  void configure(const Model &);
  void grow();    // arrays for atom->nmax particles (those of the model)

  // the EOS state of particles [0, n): pressure, sound speed, impedances, temperature;
  // with mask, only the particles of groupbit (an error names a particle whose density or
  // energy gives no state, as COMMAND)
  void update_eos(int n, const char *command, const int *mask = nullptr, int groupbit = 0);
  // D of particles [0, n) from their mass and density (48)
  template <int DIM> void update_diameters(int n);
  void update_diameters(int n, const int *mask, int groupbit);
  // D of particle i from its current mass and density, without storing it
  double diameter_of(int i) const;

  double *pressure;       // (22), or S^zz in plane stress
  double *sound_speed;    // the step's (B.17): C, or C^l of a material with strength
  double *impedance;      // rho C (fluids) or rho C^l (a scene with strength)
  double *impedance_t;    // strength: rho C^t
  double *temperature;    // heat: E / Cv
  double *diameter;       // D of (48)
  double memory_usage() const;

 private:
  Model model;
  int nmax;
  double longitudinal_wave_speed(double bulk_speed, double shear_modulus, double rho) const;
};

}    // namespace LAMMPS_NS

#endif
