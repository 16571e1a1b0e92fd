/* -*- c++ -*- ----------------------------------------------------------
   Riemann SPH plugin for LAMMPS.

   compute sph/riemann/atom: per-particle pressure, sound speed and
   diameter from the materials of pair sph/riemann.
   See doc/compute_sph_riemann_atom.md.
------------------------------------------------------------------------- */

#ifndef LMP_COMPUTE_SPH_RIEMANN_ATOM_H
#define LMP_COMPUTE_SPH_RIEMANN_ATOM_H

#include "compute.h"

namespace LAMMPS_NS {

class ComputeSPHRiemannAtom : public Compute {
 public:
  ComputeSPHRiemannAtom(class LAMMPS *, int, char **);
  ~ComputeSPHRiemannAtom() override;
  void init() override;
  void compute_peratom() override;
  double memory_usage() override;

 private:
  int nmax;
  double **values;
  class PairSPHRiemann *pair;
};

}    // namespace LAMMPS_NS

#endif
