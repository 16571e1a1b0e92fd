/* ----------------------------------------------------------------------
   Riemann SPH plugin for LAMMPS.

   The per-particle state that pair and fix sph/riemann share (see the
   header): the EOS (core/eos.h), the wave speeds of core/strength.h and
   the diameter of core/kernel.h, per owned and ghost particle.
------------------------------------------------------------------------- */

#include "sph_riemann_particle_states.h"

#include "sph_riemann_per_atom.h"

#include "atom_vec_sph_riemann.h"
#include "core/kernel.h"
#include "core/strength.h"

#include "atom.h"
#include "error.h"
#include "memory.h"
#include "update.h"

#include <cmath>

using namespace LAMMPS_NS;
using namespace RiemannSPH;

SPHRiemannParticleStates::SPHRiemannParticleStates(LAMMPS *lmp) :
    Pointers(lmp), pressure(nullptr), sound_speed(nullptr), impedance(nullptr),
    impedance_t(nullptr), temperature(nullptr), diameter(nullptr), nmax(0)
{
}

SPHRiemannParticleStates::~SPHRiemannParticleStates()
{
  memory->destroy(pressure);
  memory->destroy(sound_speed);
  memory->destroy(impedance);
  memory->destroy(impedance_t);
  memory->destroy(temperature);
  memory->destroy(diameter);
}

void SPHRiemannParticleStates::configure(const Model &m)
{
  model = m;
  nmax = 0;    // the next grow() sizes the arrays of this model
  grow();
}

void SPHRiemannParticleStates::grow()
{
  using RiemannSPHPerAtom::keep;
  const bool grow = atom->nmax > nmax;
  if (grow) nmax = atom->nmax;
  keep(memory, pressure, true, grow, nmax, "sph/riemann:pressure");
  keep(memory, sound_speed, true, grow, nmax, "sph/riemann:sound_speed");
  keep(memory, impedance, true, grow, nmax, "sph/riemann:impedance");
  keep(memory, impedance_t, model.strength, grow, nmax, "sph/riemann:impedance_t");
  keep(memory, temperature, model.heat, grow, nmax, "sph/riemann:temperature");
  keep(memory, diameter, true, grow, nmax, "sph/riemann:diameter");
}

double SPHRiemannParticleStates::memory_usage() const
{
  const int columns = 4 + (impedance_t ? 1 : 0) + (temperature ? 1 : 0);
  return static_cast<double>(columns) * nmax * sizeof(double);
}

// C^l of (23)-(24), or the plate speed where plane stress holds sigma^zz = 0
double SPHRiemannParticleStates::longitudinal_wave_speed(double bulk_speed, double shear_modulus,
                                                         double rho) const
{
  return model.plane_stress ? plate_speed(bulk_speed, shear_modulus, rho)
                            : longitudinal_speed(bulk_speed, shear_modulus, rho);
}

void SPHRiemannParticleStates::update_eos(int n, const char *command, const int *mask, int groupbit)
{
  const double *rho = atom->rho;
  const double *esph = atom->esph;
  const int *type = atom->type;
  const double *const *sdev = AtomVecSPHRiemann::instance(lmp)->sdev;
  for (int i = 0; i < n; i++) {
    if (mask && !(mask[i] & groupbit)) continue;
    if (!(rho[i] > 0.0) || !std::isfinite(esph[i]))
      error->one(FLERR, "{}: atom {} has density {} and energy {} at step {}", command,
                 atom->tag[i], rho[i], esph[i], update->ntimestep);
    const Material &mat = model.type_material[type[i]];
    const EosState s = eos_state(mat, rho[i], esph[i]);
    pressure[i] = s.pressure;
    sound_speed[i] = s.sound_speed;
    if (model.strength) {    // longitudinal and transverse impedances of (23)-(28)
      const double g = mat.shear_modulus;
      if (model.plane_stress) pressure[i] = sdev[i][2];    // the thin plate: -P + S^zz = 0
      const double cl = longitudinal_wave_speed(s.sound_speed, g, rho[i]);
      impedance[i] = rho[i] * cl;
      impedance_t[i] = rho[i] * transverse_speed(g, rho[i]);
      if (mat.has_strength()) sound_speed[i] = cl;    // a solid's step: its fastest wave
    } else {
      impedance[i] = rho[i] * s.sound_speed;
    }
    if (model.heat) temperature[i] = esph[i] / mat.heat_capacity;
  }
}

template <int DIM> void SPHRiemannParticleStates::update_diameters(int n)
{
  const double *rmass = atom->rmass;
  const double *rho = atom->rho;
  for (int i = 0; i < n; i++) diameter[i] = particle_diameter<DIM>(rmass[i], rho[i]);
}

void SPHRiemannParticleStates::update_diameters(int n, const int *mask, int groupbit)
{
  for (int i = 0; i < n; i++)
    if (mask[i] & groupbit) diameter[i] = diameter_of(i);
}

double SPHRiemannParticleStates::diameter_of(int i) const
{
  return particle_diameter(model.kernel_dim, atom->rmass[i], atom->rho[i]);
}

template void SPHRiemannParticleStates::update_diameters<1>(int);
template void SPHRiemannParticleStates::update_diameters<2>(int);
template void SPHRiemannParticleStates::update_diameters<3>(int);
