/* ----------------------------------------------------------------------
   Riemann SPH plugin for LAMMPS.

   pair_style sph/riemann wall TYPES with fluids: the wall pass, one
   neighbour loop after the particle states with its own communication.
   (With solids a wall particle is the mirror image of the body particle in
   each of its pairs, core/solid_pair_terms.h: no wall pass.)  The pressure of
   each particle of a wall type is extrapolated from the fluid particles
   (those of the other types) within its support, eq. (27) of Adami, Hu &
   Adams (2012) (core/wall_pressure.h), with the acceleration of the
   fluid's fix gravity, and the normal axis of the wall from the wall's own
   particles; the contact
   problems of the fluid-wall pairs then see that pressure on the wall's
   side and the fluid particle's velocity mirrored in the wall (the pair
   loop, pair_sph_riemann_eval.cpp).  Wall particles stay outside fix sph/riemann's group (at rest,
   or moved by a fix of their own).
------------------------------------------------------------------------- */

#include "pair_sph_riemann.h"

#include "atom_vec_sph_riemann.h"
#include "core/kernel.h"
#include "core/solid_pair_terms.h"
#include "core/wall_pressure.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "utils.h"

#include <algorithm>
#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace RiemannSPH;

/* ----------------------------------------------------------------------
   the wall types of the keyword and the fluid's gravity, for this run
------------------------------------------------------------------------- */

void PairSPHRiemann::resolve_walls()
{
  const int ntypes = atom->ntypes;
  type_wall.assign(ntypes + 1, 0);
  fluid_gravity = nullptr;
  if (!walls_on()) return;
  int lo = -1, hi = -1;
  if (utils::strmatch(wall_types, "^\\d+$") || utils::strmatch(wall_types, "^\\d*\\*\\d*$"))
    utils::bounds(FLERR, wall_types, 1, ntypes, lo, hi, nullptr);
  if (lo < 1 || hi > ntypes || lo > hi)
    error->all(FLERR, "Pair style sph/riemann: wall {}: not a range of the atom types 1-{}",
               wall_types, ntypes);
  for (int itype = lo; itype <= hi; itype++) type_wall[itype] = 1;
  if (hi - lo + 1 == ntypes)
    error->all(FLERR,
               "Pair style sph/riemann: wall {} makes every atom type a wall: no fluid or body is "
               "left for the walls to hold",
               wall_types);
  // with solids the walls are mirrors (pair_sph_riemann_eval.cpp): no pressure to extrapolate
  if (strength_on) return;
  const auto gravities = modify->get_fix_by_style("^gravity");
  if (gravities.size() > 1)
    error->all(FLERR,
               "Pair style sph/riemann: wall {} takes the fluid's acceleration from its fix "
               "gravity; there are {} fix gravity (combine them into one)",
               wall_types, gravities.size());
  if (!gravities.empty()) {
    int dim = 0;
    fluid_gravity = static_cast<const double *>(gravities[0]->extract("gvec", dim));
    if (!fluid_gravity || dim != 1)
      error->all(FLERR, "Pair style sph/riemann: wall {}: fix {} gives no acceleration vector",
                 wall_types, gravities[0]->id);
  }
}

/* ----------------------------------------------------------------------
   (27) for every owned wall particle; ghosts get the result by forward
   communication.  The half list holds each pair once: a pair of a wall and
   a fluid particle adds to the wall's sums, on whichever side the wall is
   (ghost sums return to their owners with newton on).
------------------------------------------------------------------------- */

template <int DIM> void PairSPHRiemann::extrapolate_wall_pressures()
{
  const double *diameter = states->diameter;
  double *pressure = states->pressure;
  const int nlocal = atom->nlocal;
  const int nall = nlocal + atom->nghost;
  const int newton = force->newton_pair;
  const double *const *x = atom->x;
  const double *rho = atom->rho;
  const int *type = atom->type;
  // gvec is a force per mass; the acceleration in distance/time^2 (the same in si and cgs)
  double acceleration[3] = {0.0, 0.0, 0.0};
  if (fluid_gravity)
    for (int k = 0; k < 3; k++) acceleration[k] = fluid_gravity[k] * force->ftm2v;
  const KernelShape shape = kernel_shape;
  if (nall > 0) memset(&wall_sums[0][0], 0, sizeof(double) * WALL_COLUMNS * nall);

  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    const bool wall_i = type_wall[type[i]];
    if (wall_i) wall_sums[i][MOMENTS] += kernel_value<DIM>(0.0, smoothing * diameter[i], shape);
    const int *jlist = list->firstneigh[i];
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const bool wall_j = type_wall[type[j]];
      if (!wall_i && !wall_j) continue;
      const bool j_owned_here = newton || j < nlocal;
      const double rij[3] = {x[i][0] - x[j][0], x[i][1] - x[j][1], x[i][2] - x[j][2]};
      const double rsq = rij[0] * rij[0] + rij[1] * rij[1] + rij[2] * rij[2];
      const double h = smoothing * pair_smoothing_length(diameter[i], diameter[j]);
      if (rsq >= kernel_support * kernel_support * h * h) continue;
      const double w = kernel_value<DIM>(std::sqrt(rsq), h, shape);
      if (wall_i && wall_j) {    // the wall's geometry: its normal axis
        const double rji[3] = {-rij[0], -rij[1], -rij[2]};
        add_wall_neighbour(wall_sums[i] + MOMENTS, w, rji);
        if (j_owned_here) add_wall_neighbour(wall_sums[j] + MOMENTS, w, rij);
        continue;
      }
      if (wall_j && !j_owned_here) continue;
      // the fluid's pressure carried to the wall, r_w - r_f: rij where i is the wall
      const double s = wall_i ? 1.0 : -1.0;
      const double wall_minus_fluid[3] = {s * rij[0], s * rij[1], s * rij[2]};
      const int wall = wall_i ? i : j, fluid = wall_i ? j : i;
      wall_sums[wall][0] += w;
      wall_sums[wall][1] +=
          w * fluid_pressure_at_wall(pressure[fluid], rho[fluid], wall_minus_fluid, acceleration);
    }
  }
  comm_payload = CommPayload::WALL_PRESSURE;
  if (newton) comm->reverse_comm(this, WALL_COLUMNS);
  for (int i = 0; i < nlocal; i++) {
    if (!type_wall[type[i]]) continue;
    double *state = wall_sums[i];
    pressure[i] =
        std::max(wall_pressure(state[0], state[1], pressure[i]), type_pressure_floor[type[i]]);
    wall_normal_axis<DIM>(state + MOMENTS, state + 2);
  }
  comm->forward_comm(this, 4);    // the pressure and the normal
}

/* ----------------------------------------------------------------------
   solids: the open test of a slipping pair, a wall particle being the
   mirror image of its body partner (the gradient pass asks it of every
   slipping pair by index; the pair loop, which has built both sides
   already, with those sides: the same states in both)
------------------------------------------------------------------------- */

bool PairSPHRiemann::slip_contact_opens(const SolidParticle &side_i, const SolidParticle &side_j,
                                        const Vec3 &e) const
{
  return slip_contact_open(side_i, side_j, e);
}

bool PairSPHRiemann::slip_contact_opens(int i, int j, bool wall_i, bool wall_j, double ex,
                                        double ey, double ez) const
{
  const double *const *sdev = AtomVecSPHRiemann::instance(lmp)->sdev;
  const double *const *vest = atom->vest;
  auto particle = [&](int k) -> SolidParticle {
    return {atom->rmass[k],
            atom->rho[k],
            states->pressure[k],
            from_voigt(sdev[k]),
            {vest[k][0], vest[k][1], vest[k][2]},
            states->impedance[k],
            states->impedance_t[k]};
  };
  const Vec3 e{ex, ey, ez};
  SolidParticle si = particle(i), sj = particle(j);
  if (wall_j) sj = mirror_image(si, sj, e);
  if (wall_i) si = mirror_image(sj, si, e);
  return slip_contact_opens(si, sj, e);
}

template void PairSPHRiemann::extrapolate_wall_pressures<1>();
template void PairSPHRiemann::extrapolate_wall_pressures<2>();
template void PairSPHRiemann::extrapolate_wall_pressures<3>();
