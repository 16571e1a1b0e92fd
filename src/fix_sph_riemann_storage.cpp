/* ----------------------------------------------------------------------
   Riemann SPH plugin for LAMMPS.

   fix sph/riemann: the per-atom state of scheme kdk (the half-step or
   predicted density, energy and deviatoric stress, STORED_COLUMNS per
   atom): its allocation, the exchange of the prediction with the atoms'
   state, migration with the atoms and restart files.
------------------------------------------------------------------------- */

#include "fix_sph_riemann.h"

#include "atom.h"
#include "atom_vec_sph_riemann.h"
#include "comm.h"
#include "memory.h"
#include "pair_sph_riemann.h"

#include <cstdio>
#include <utility>

using namespace LAMMPS_NS;

void FixSPHRiemann::allocate_kdk_storage()
{
  if (kdk_storage) return;
  kdk_storage = 1;
  restart_peratom = 1;
  FixSPHRiemann::grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
}

void FixSPHRiemann::free_kdk_storage()
{
  if (!kdk_storage) return;
  kdk_storage = 0;
  restart_peratom = 0;
  atom->delete_callback(id, Atom::GROW);
  atom->delete_callback(id, Atom::RESTART);
  memory->destroy(stored);
}

/* ---------------------------------------------------------------------- */

void FixSPHRiemann::swap_stored()
{
  for (int i = 0; i < atom->nlocal; i++) swap_stored(i);
}

// the atom's state (rho, E, S) into the stored one
void FixSPHRiemann::store_state(int i)
{
  stored[i][0] = atom->rho[i];
  stored[i][1] = atom->esph[i];
  for (int k = 0; k < 6; k++) stored[i][2 + k] = avec->sdev[i][k];
}

// the atom's state and the stored one exchanged (a summed density is not integrated)
void FixSPHRiemann::swap_stored(int i)
{
  if (!pair->density_summation()) std::swap(atom->rho[i], stored[i][0]);
  std::swap(atom->esph[i], stored[i][1]);
  if (pair->strength())
    for (int k = 0; k < 6; k++) std::swap(avec->sdev[i][k], stored[i][2 + k]);
}

/* ---------------------------------------------------------------------- */

void FixSPHRiemann::write_restart(FILE *fp)
{
  if (comm->me == 0) {
    double list[2] = {static_cast<double>(scheme), static_cast<double>(have_prediction)};
    int size = sizeof(list);
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(list, sizeof(double), 2, fp);
  }
}

void FixSPHRiemann::restart(char *buf)
{
  auto list = reinterpret_cast<double *>(buf);
  const int saved_scheme = static_cast<int>(list[0]);
  have_prediction = (saved_scheme == scheme) ? static_cast<int>(list[1]) : 0;
}

/* ---------------------------------------------------------------------- */

double FixSPHRiemann::memory_usage()
{
  return kdk_storage ? double(STORED_COLUMNS) * atom->nmax * sizeof(double) : 0.0;
}

void FixSPHRiemann::grow_arrays(int nmax)
{
  memory->grow(stored, nmax, STORED_COLUMNS, "fix_sph_riemann:stored");
}

void FixSPHRiemann::copy_arrays(int i, int j, int /*delflag*/)
{
  for (int k = 0; k < STORED_COLUMNS; k++) stored[j][k] = stored[i][k];
}

int FixSPHRiemann::pack_exchange(int i, double *buf)
{
  for (int k = 0; k < STORED_COLUMNS; k++) buf[k] = stored[i][k];
  return STORED_COLUMNS;
}

int FixSPHRiemann::unpack_exchange(int nlocal, double *buf)
{
  for (int k = 0; k < STORED_COLUMNS; k++) stored[nlocal][k] = buf[k];
  return STORED_COLUMNS;
}

int FixSPHRiemann::pack_restart(int i, double *buf)
{
  buf[0] = STORED_COLUMNS + 1;    // number of values including this count
  for (int k = 0; k < STORED_COLUMNS; k++) buf[1 + k] = stored[i][k];
  return STORED_COLUMNS + 1;
}

void FixSPHRiemann::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int i = 0; i < nth; i++) m += static_cast<int>(extra[nlocal][m]);
  m++;
  for (int k = 0; k < STORED_COLUMNS; k++) stored[nlocal][k] = extra[nlocal][m++];
}

int FixSPHRiemann::size_restart(int /*nlocal*/)
{
  return STORED_COLUMNS + 1;
}

int FixSPHRiemann::maxsize_restart()
{
  return STORED_COLUMNS + 1;
}
