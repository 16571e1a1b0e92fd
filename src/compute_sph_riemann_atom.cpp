/* ----------------------------------------------------------------------
   Riemann SPH plugin for LAMMPS.
   compute ID group sph/riemann/atom: columns pressure, sound speed, diameter.
------------------------------------------------------------------------- */

#include "compute_sph_riemann_atom.h"

#include "atom.h"
#include "atom_vec_sph_riemann.h"
#include "core/eos.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "pair_sph_riemann.h"
#include "update.h"

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

ComputeSPHRiemannAtom::ComputeSPHRiemannAtom(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), nmax(0), values(nullptr), pair(nullptr)
{
  if (narg != 3) error->all(FLERR, "Compute sph/riemann/atom takes no arguments, got {}", narg - 3);
  if (!AtomVecSPHRiemann::instance(lmp))
    error->all(FLERR, "Compute sph/riemann/atom requires atom_style sph/riemann");
  peratom_flag = 1;
  size_peratom_cols = 4;
}

ComputeSPHRiemannAtom::~ComputeSPHRiemannAtom()
{
  memory->destroy(values);
}

void ComputeSPHRiemannAtom::init()
{
  pair = dynamic_cast<PairSPHRiemann *>(force->pair_match("^sph/riemann", 0));
  if (!pair) error->all(FLERR, "Compute sph/riemann/atom requires pair_style sph/riemann");
}

/* ---------------------------------------------------------------------- */

void ComputeSPHRiemannAtom::compute_peratom()
{
  invoked_peratom = update->ntimestep;
  if (atom->nmax > nmax) {
    nmax = atom->nmax;
    memory->destroy(values);
    memory->create(values, nmax, size_peratom_cols, "sph/riemann/atom:values");
    array_atom = values;
  }
  const int nlocal = atom->nlocal;
  const int *mask = atom->mask;
  for (int i = 0; i < nlocal; i++) {
    if (mask[i] & groupbit) {
      const auto state =
          RiemannSPH::eos_state(pair->material_of_type(atom->type[i]), atom->rho[i], atom->esph[i]);
      values[i][0] = pair->particle_pressure(i);
      values[i][1] = state.sound_speed;
      values[i][2] = pair->particle_diameter(i);
      values[i][3] = pair->kernel_factor_of(i);
    } else {
      values[i][0] = values[i][1] = values[i][2] = values[i][3] = 0.0;
    }
  }
}

double ComputeSPHRiemannAtom::memory_usage()
{
  return 3.0 * nmax * sizeof(double);
}
