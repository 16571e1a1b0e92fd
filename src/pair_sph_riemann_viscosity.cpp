/* ----------------------------------------------------------------------
   Riemann SPH plugin for LAMMPS.

   pair_style sph/riemann, solver mean: the strain-rate pass of the
   artificial viscosity (53) of standard SPH, with its own communication.
------------------------------------------------------------------------- */

#include "pair_sph_riemann.h"

#include "core/kernel.h"

#include "atom.h"
#include "comm.h"
#include "force.h"
#include "neigh_list.h"

#include <algorithm>
#include <cmath>

using namespace LAMMPS_NS;
using namespace RiemannSPH;

/* ----------------------------------------------------------------------
   solver mean: the artificial viscosity (53) of standard SPH,
     pi_i = A rho_i D_i^2 eps_i |eps_i| + B rho_i D_i C_i eps_i,
   with eps_i = (1/rho_i) d rho_i/dt of the standard continuity equation
   (6) at the current state (a first pass over the pairs), added to the
   pressure of each particle as a "friction momentum flux density"
------------------------------------------------------------------------- */

template <int DIM> void PairSPHRiemann::add_artificial_viscosity()
{
  const double *diameter = states->diameter;
  const double *impedance = states->impedance;
  double *pressure = states->pressure;
  comm_payload = CommPayload::VISCOUS_PRESSURE;
  const int nlocal = atom->nlocal;
  const int nall = nlocal + atom->nghost;
  for (int i = 0; i < nall; i++) strain_rate[i] = 0.0;
  if (force->newton_pair) {
    strain_rate_pass<DIM, 1>();
    comm->reverse_comm(this, 1);
  } else {
    strain_rate_pass<DIM, 0>();
  }
  const double *rho = atom->rho;
  for (int i = 0; i < nlocal; i++) {
    // compression only (eps > 0): (53) as printed keeps the sign of eps, and
    // in expansion it lowers the pressure until the run blows up (measured:
    // doc/validation.md); like von Neumann-Richtmyer viscosity, it acts in
    // compression
    const double eps = std::max(strain_rate[i], 0.0);
    const double d = diameter[i];
    const double c = impedance[i] / rho[i];
    // the viscous pressure replaces the strain rate, for the ghosts' copy
    strain_rate[i] =
        viscosity_quadratic * rho[i] * d * d * eps * eps + viscosity_linear * rho[i] * d * c * eps;
  }
  comm->forward_comm(this, 1);
  for (int i = 0; i < nall; i++) pressure[i] += strain_rate[i];
}

template <int DIM, int NEWTON_PAIR> void PairSPHRiemann::strain_rate_pass()
{
  const double *diameter = states->diameter;
  const double *const *const x = atom->x;
  const double *const *const vest = atom->vest;
  const double *rmass = atom->rmass;
  const double *rho = atom->rho;
  const int nlocal = atom->nlocal;
  const KernelShape shape = kernel_shape;
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    const int *jlist = list->firstneigh[i];
    double epsi = 0.0;
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const double dx = x[j][0] - x[i][0], dy = x[j][1] - x[i][1], dz = x[j][2] - x[i][2];
      const double rsq = dx * dx + dy * dy + dz * dz;
      const double h = smoothing * pair_smoothing_length(diameter[i], diameter[j]);
      if (rsq >= kernel_support * kernel_support * h * h || rsq == 0.0) continue;
      const double r = std::sqrt(rsq);
      // eq. (6) divided by rho_i: -m_j/(rho_j h) W' (U_i^R - U_j^R), e_R from i to j
      const double du_r = ((vest[i][0] - vest[j][0]) * dx + (vest[i][1] - vest[j][1]) * dy +
                           (vest[i][2] - vest[j][2]) * dz) /
          r;
      const double g = -kernel_derivative<DIM>(r, h, shape) / h * du_r;
      epsi += rmass[j] / rho[j] * g;
      if (NEWTON_PAIR || j < nlocal) strain_rate[j] += rmass[i] / rho[i] * g;
    }
    strain_rate[i] += epsi;
  }
}

template void PairSPHRiemann::add_artificial_viscosity<1>();
template void PairSPHRiemann::add_artificial_viscosity<2>();
template void PairSPHRiemann::add_artificial_viscosity<3>();
