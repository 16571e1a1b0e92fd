/* -*- c++ -*- ----------------------------------------------------------
   Riemann SPH plugin for LAMMPS.

   The per-atom work arrays of pair sph/riemann and its particle states:
   each exists only while the scene's physics needs it (freed otherwise),
   grows with atom->nmax (LAMMPS's Memory::grow keeps its rows) and is
   allocated when first needed.
------------------------------------------------------------------------- */

#ifndef LMP_SPH_RIEMANN_PER_ATOM_H
#define LMP_SPH_RIEMANN_PER_ATOM_H

#include "memory.h"

namespace RiemannSPHPerAtom {

// one value per atom; grow: the atoms outgrew the array's nmax rows
inline void keep(LAMMPS_NS::Memory *memory, double *&array, bool needed, bool grow, int nmax,
                 const char *name)
{
  if (!needed)
    memory->destroy(array);
  else if (grow || !array)
    memory->grow(array, nmax, name);
}

// COLUMNS values per atom
inline void keep(LAMMPS_NS::Memory *memory, double **&array, int columns, bool needed, bool grow,
                 int nmax, const char *name)
{
  if (!needed)
    memory->destroy(array);
  else if (grow || !array)
    memory->grow(array, nmax, columns, name);
}

}    // namespace RiemannSPHPerAtom

#endif
