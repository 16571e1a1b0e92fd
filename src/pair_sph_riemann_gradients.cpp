/* ----------------------------------------------------------------------
   Riemann SPH plugin for LAMMPS.

   pair_style sph/riemann: the gradient pass, one neighbour loop before
   the pair loop with its own communication.  It sums, per particle,
     M_i = sum_j V_j |W'|/(h r) (r_j - r_i) (x) (r_j - r_i)
   (the correction matrix, core/gradient.h) and, with FIELDS, the SPH
   gradient sums sum_j V_j |W'|/(h r) (q_j - q_i) (r_j - r_i) of rho, P and
   each velocity component; then keeps L_i = M_i^-1 and the corrected
   gradients L_i times the sums, exact for linear fields.  The ghosts get
   the results by a forward communication (the reconstruction of a pair
   reads both particles' gradients).  In a solid (method muscl) a pair
   across a free-slip contact (55) joins two bodies whose tangential
   velocities need not be continuous: while the contact is closed (its
   normal traction compresses, core/solid_pair_terms.h) the pair counts in
   both particles' correction matrices with its relative velocity along e
   only, ((v_j - v_i) . e) e, so that the normal compression across the
   contact is seen as within one body and the sliding is not; an open
   contact is left out (each body's particles there are at a free
   surface).  A wall particle of solids (pair_style ... wall) is the mirror
   image of its body partner: the pair counts in the body particle's sums
   with twice its normal relative velocity, and the wall keeps no sums.  The
   determinant floor is that of solids (core/gradient.h).  For method muscl's fluids the pass keeps the
   pairs it found within their support, with their distance and kernel
   derivative, and the pair loop walks those (its supports are the same:
   the diameters do not change in between).
------------------------------------------------------------------------- */

#include "pair_sph_riemann.h"

#include "core/gradient.h"
#include "core/kernel.h"
#include "core/solid_pair_terms.h"

#include "atom.h"
#include "comm.h"
#include "force.h"
#include "neigh_list.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace RiemannSPH;

// PLANAR: a 2d simulation, a plane at z = 0 (LAMMPS's 2d model has no z motion): the pass
// sums the in-plane entries only, x and y of the separations and velocities; the z entries
// stay 0 (callgrind, shock2d: the full 3-axis sums cost this pass half its instructions)
// BODIES: method muscl's solids, whose slipping contacts and walls take part in the sums as
// below (compiled out of the fluids' pass)
template <int DIM, bool FIELDS, bool PLANAR, bool BODIES> void PairSPHRiemann::compute_gradients()
{
  const double *diameter = states->diameter;
  [[maybe_unused]] const double *pressure = states->pressure;
  constexpr int COLUMNS = FIELDS ? GRADIENT_COLUMNS : 6;
  constexpr int AXES = PLANAR ? 2 : 3;    // separation components that can be nonzero

  comm_payload = CommPayload::GRADIENTS;
  const int nlocal = atom->nlocal;
  const int nall = nlocal + atom->nghost;
  const int newton = force->newton_pair;
  const double *const *x = atom->x;
  const double *const *vest = atom->vest;
  const double *rmass = atom->rmass, *rho = atom->rho;
  const int *type = atom->type;
  const int ntypes = atom->ntypes;
  constexpr bool bodies = BODIES;
  const char *const solid_wall = BODIES && solid_walls() ? type_wall.data() : nullptr;
  const double floor = bodies ? moment_determinant_floor_solid : moment_determinant_floor;
  // solids use the velocity gradient only (their density and pressure are not reconstructed);
  // fluids reconstruct the density only for solver exact (its columns stay 0 otherwise)
  const int first_field = bodies ? 2 : (solver == EXACT ? 0 : 1);
  const KernelShape shape = kernel_shape;
  // the array has COLUMNS columns (grow_per_atom_arrays allocates by the same rule)
  if (nall > 0) memset(&gradients[0][0], 0, sizeof(double) * COLUMNS * nall);
  // the pairs within their support, for the pair loop (keep_supported_pairs)
  const bool keep = FIELDS && keep_supported_pairs();
  if (keep) {
    supported_pairs.clear();
    supported_begin.resize(list->inum + 1);
  }

  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    const int *jlist = list->firstneigh[i];
    double *gi = gradients[i];
    const double volume_i = rmass[i] / rho[i];    // V_i = m_i / rho_i, once per particle
    if (keep) supported_begin[ii] = static_cast<int>(supported_pairs.size());
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      // walls of solids (pair_style ... wall): mirrors of their body partners, no gradients
      // of their own
      bool wall_i = false, wall_j = false, slip = false;
      if constexpr (BODIES) {
        wall_i = solid_wall && solid_wall[type[i]];
        wall_j = solid_wall && solid_wall[type[j]];
        if (wall_i && wall_j) continue;
        slip = wall_i || wall_j || type_pair_slip[type[i] * (ntypes + 1) + type[j]];
      }
      const double d[3] = {x[j][0] - x[i][0], x[j][1] - x[i][1], PLANAR ? 0.0 : x[j][2] - x[i][2]};
      const double rsq = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
      const double h = smoothing * pair_smoothing_length(diameter[i], diameter[j]);
      if (rsq >= kernel_support * kernel_support * h * h) continue;
      if (keep && rsq < 1.0e-20 * h * h) coincident_atoms_error(i, j);
      if (rsq <= 0.0) continue;
      const double r = std::sqrt(rsq);
      // the pair direction, for a slipping pair only (fluids never form it here)
      Vec3 e{0.0, 0.0, 0.0};
      if (slip) {
        e = {d[0] / r, d[1] / r, d[2] / r};
        if (slip_contact_opens(i, j, wall_i, wall_j, e.x, e.y, e.z)) continue;
      }
      const double dw = kernel_derivative<DIM>(r, h, shape);
      if (keep) supported_pairs.push_back({j, r, dw});
      const double c = -dw / (h * r);    // |W'| / (h r)
      const double wi = rmass[j] / rho[j] * c, wj = volume_i * c;
      const bool i_sums = !wall_i;    // a wall keeps no sums
      const bool j_sums = (newton || j < nlocal) && !wall_j;
      double *gj = gradients[j];
      double m[6];
      outer_self(d, m);
      // the moment entries xx, yy, zz, xy, xz, yz; in a plane xx, yy and xy
      constexpr int MOMENT_ENTRIES[6] = {0, 1, 3, 2, 4, 5};
      constexpr int NMOMENTS = PLANAR ? 3 : 6;
      if (i_sums)
        for (int n = 0; n < NMOMENTS; n++) gi[MOMENT_ENTRIES[n]] += wi * m[MOMENT_ENTRIES[n]];
      if (j_sums)
        for (int n = 0; n < NMOMENTS; n++) gj[MOMENT_ENTRIES[n]] += wj * m[MOMENT_ENTRIES[n]];
      if constexpr (FIELDS) {
        // (q_j - q_i)(r_j - r_i) is the same seen from j: both sums take it with + sign
        auto add_field = [&](int q, double dq) {
          for (int b = 0; b < AXES; b++) {
            const double s = dq * d[b];
            if (i_sums) gi[6 + 3 * q + b] += wi * s;
            if (j_sums) gj[6 + 3 * q + b] += wj * s;
          }
        };
        if (first_field == 0) add_field(0, rho[j] - rho[i]);
        if (first_field <= 1) add_field(1, pressure[j] - pressure[i]);
        double dv[3] = {vest[j][0] - vest[i][0], vest[j][1] - vest[i][1],
                        PLANAR ? 0.0 : vest[j][2] - vest[i][2]};
        if (slip) {    // across a closed slipping contact: the normal part only; from a
                       // body particle to its mirror image in a wall twice that
          const double dvn =
              (wall_i || wall_j ? 2.0 : 1.0) * (dv[0] * e.x + dv[1] * e.y + dv[2] * e.z);
          dv[0] = dvn * e.x;
          dv[1] = dvn * e.y;
          dv[2] = dvn * e.z;
        }
        add_field(2, dv[0]);
        add_field(3, dv[1]);
        if constexpr (!PLANAR) add_field(4, dv[2]);
      }
    }
  }
  if (keep) supported_begin[list->inum] = static_cast<int>(supported_pairs.size());
  if (newton) comm->reverse_comm(this, COLUMNS);

  for (int i = 0; i < nlocal; i++) {
    double *g = gradients[i];
    invert_moment_matrix<DIM>(g, floor);
    if constexpr (FIELDS) {
      for (int q = first_field; q < 5; q++) {
        const double sum[3] = {g[6 + 3 * q], g[7 + 3 * q], g[8 + 3 * q]};
        symmetric_times(g, sum, g + 6 + 3 * q);
      }
    }
  }
  comm->forward_comm(this, COLUMNS);
}
template void PairSPHRiemann::compute_gradients<1, false, false, false>();
template void PairSPHRiemann::compute_gradients<1, true, false, false>();
template void PairSPHRiemann::compute_gradients<2, false, false, false>();
template void PairSPHRiemann::compute_gradients<2, false, true, false>();
template void PairSPHRiemann::compute_gradients<2, true, false, false>();
template void PairSPHRiemann::compute_gradients<2, true, true, false>();
template void PairSPHRiemann::compute_gradients<3, false, false, false>();
template void PairSPHRiemann::compute_gradients<3, true, false, false>();
template void PairSPHRiemann::compute_gradients<1, true, false, true>();
template void PairSPHRiemann::compute_gradients<2, true, false, true>();
template void PairSPHRiemann::compute_gradients<2, true, true, true>();
template void PairSPHRiemann::compute_gradients<3, true, false, true>();
