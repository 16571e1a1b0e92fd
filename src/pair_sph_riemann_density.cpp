/* ----------------------------------------------------------------------
   Riemann SPH plugin for LAMMPS.

   pair_style sph/riemann, method muscl: the density pass, one neighbour
   loop before the gradient pass with its own communication.  The density
   is tied to where the particles are, the number density summed over the
   neighbours and the particle itself (kernel summation, as Godunov SPH:
   Inutsuka, J. Comput. Phys. 179 (2002) 238; Spheral GSPH):
     rho_i = m_i sum_j W(r_ij, h_ij),   h_ij = eta (D_i + D_j)/2, h_ii = eta D_i,
   with the diameters D of the last density.  Kernel (47) sums to 1 on the
   lattices (1D 1, square 1.0009, cubic 1.0001 at eta = 1, 1D 1.004 at 1.5),
   so a lattice keeps the density it was given to that accuracy; particles
   of unequal masses on one lattice keep their density steps (a contact
   discontinuity stays sharp); through a shock the density follows the
   particle spacing, where a continuity equation integrated with SPH
   divergences drifts from it (doc/theory.md section 15).  At a free surface the sum
   loses part of its support: the density of the outermost particles is
   low (about 0.75 of the bulk in 1D at eta = 1).  With volume entropy the
   sum weights each neighbour by core/volume_weights.h, from each particle's
   entropy function, which the functions at the end of this file keep.
------------------------------------------------------------------------- */

#include "pair_sph_riemann.h"

#include "core/kernel.h"
#include "core/kernel_sampling.h"

#include "atom.h"
#include "comm.h"
#include "fix_store_atom.h"
#include "force.h"
#include "neigh_list.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <type_traits>

using namespace LAMMPS_NS;
using namespace RiemannSPH;

// returns the largest relative change of an owned density (over all ranks); PLANAR: a 2d
// simulation (z = 0), the distances from x and y; WEIGHTED: volume entropy, each neighbour
// counted by its weight (core/volume_weights.h) instead of 1
template <int DIM, bool PLANAR, bool WEIGHTED> double PairSPHRiemann::sum_density(bool sampled)
{
  const double *diameter = states->diameter;
  const int nlocal = atom->nlocal;
  const int nall = nlocal + atom->nghost;
  const int newton = force->newton_pair;
  const double *const *x = atom->x;
  const double *rmass = atom->rmass;
  double *rho = atom->rho;    // the diameters of the last density are set already
  if (nall > 0) memset(density_sums, 0, sizeof(double) * nall);
  // spacing sparsest: the sampling sums of each particle's neighbours (core/kernel_sampling.h),
  // rows of the kernel's dimensions (7 columns in 2D, 11 in 3D)
  constexpr int sampling_dim = DIM == 3 ? 3 : 2;
  constexpr int columns = sampling_columns<sampling_dim>();
  if (sampled && nall > 0) memset(&sampling_sums[0][0], 0, sizeof(double) * columns * nall);

  // the kernel shape and whether the pass samples constants of the loop (callgrind: the
  // run-time choice of the shape inside it cost the cubic default 4 % of this pass)
  auto sum_pairs = [&](auto shape_constant, auto sampled_constant) {
    constexpr KernelShape shape = decltype(shape_constant)::value;
    constexpr bool SAMPLED = decltype(sampled_constant)::value;
    double **sampling = sampling_sums;
    const double *factors = kernel_factors;
    // what i's neighbours share, held in locals: the stores to the sums of j could alias
    // them, and the compiler would load them again for every pair
    const double eta = smoothing, support_sq = kernel_support * kernel_support;
    for (int ii = 0; ii < list->inum; ii++) {
      const int i = list->ilist[ii];
      const int *jlist = list->firstneigh[i];
      const int jnum = list->numneigh[i];
      const double xi = x[i][0], yi = x[i][1], zi = x[i][2], di = diameter[i];
      const double ai = SAMPLED ? factors[i] : 1.0;
      double ni = kernel_value<DIM>(0.0, eta * di, shape);
      double sampled_i[columns] = {};    // i's row, added once after its neighbours
      for (int jj = 0; jj < jnum; jj++) {
        const int j = jlist[jj] & NEIGHMASK;
        const double dx = x[j][0] - xi, dy = x[j][1] - yi;
        const double dz = PLANAR ? 0.0 : x[j][2] - zi;
        const double rsq = dx * dx + dy * dy + dz * dz;
        const double h = eta * pair_smoothing_length(di, diameter[j]);
        if (rsq >= support_sq * h * h) continue;
        const double w = kernel_value<DIM>(std::sqrt(rsq), h, shape);
        if constexpr (SAMPLED) {
          const double r[3] = {dx, dy, dz};
          add_sample<sampling_dim>(sampled_i, r, w, factors[j]);
          if (newton || j < nlocal) add_sample<sampling_dim>(sampling[j], r, w, ai, -1.0);
        }
        if constexpr (WEIGHTED) {
          const PairVolumeWeights v = volume_weights_of(i, j);
          ni += v.of_j_in_i * w;
          if (newton || j < nlocal) density_sums[j] += v.of_i_in_j * w;
        } else {
          ni += w;
          if (newton || j < nlocal) density_sums[j] += w;
        }
      }
      density_sums[i] += ni;
      if constexpr (SAMPLED)
        for (int k = 0; k < columns; k++) sampling[i][k] += sampled_i[k];
    }
  };
  auto with_shape = [&](auto shape_constant) {
    if (sampled)
      sum_pairs(shape_constant, std::true_type{});
    else
      sum_pairs(shape_constant, std::false_type{});
  };
  if (kernel_shape == KernelShape::WENDLAND)
    with_shape(std::integral_constant<KernelShape, KernelShape::WENDLAND>{});
  else
    with_shape(std::integral_constant<KernelShape, KernelShape::CUBIC>{});
  comm_payload = CommPayload::DENSITY;
  if (newton) comm->reverse_comm(this, 1);
  if (sampled && newton) {
    comm_payload = CommPayload::SAMPLING;
    comm->reverse_comm(this, columns);
    comm_payload = CommPayload::DENSITY;
  }
  double change = 0.0;
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    const double summed = rmass[i] * density_sums[i];
    change = std::max(change, std::fabs(summed - rho[i]) / summed);
    rho[i] = summed;
  }
  comm->forward_comm(this, 1);
  double change_all = 0.0;
  MPI_Allreduce(&change, &change_all, 1, MPI_DOUBLE, MPI_MAX, world);
  return change_all;
}

template double PairSPHRiemann::sum_density<1, false, false>(bool);
template double PairSPHRiemann::sum_density<2, false, false>(bool);
template double PairSPHRiemann::sum_density<2, true, false>(bool);
template double PairSPHRiemann::sum_density<3, false, false>(bool);
template double PairSPHRiemann::sum_density<1, false, true>(bool);
template double PairSPHRiemann::sum_density<2, false, true>(bool);
template double PairSPHRiemann::sum_density<2, true, true>(bool);
template double PairSPHRiemann::sum_density<3, false, true>(bool);

/* ----------------------------------------------------------------------
   spacing sparsest (core/kernel_sampling.h): each particle's factor a on
   its diameter in the kernel, of owned particles from the store, of ghosts
   by forward communication; after the density passes of a step, the next
   step's a from the sampling sums of the last pass
------------------------------------------------------------------------- */

int PairSPHRiemann::sampling_row_columns() const
{
  return kernel_dim == 3 ? sampling_columns<3>() : sampling_columns<2>();
}

void PairSPHRiemann::share_kernel_factors(int nall)
{
  for (int i = 0; i < atom->nlocal; i++) kernel_factors[i] = kernel_factor_of(i);
  for (int i = atom->nlocal; i < nall; i++) kernel_factors[i] = 1.0;
  comm_payload = CommPayload::KERNEL_FACTOR;
  comm->forward_comm(this, 1);
}

template <int DIM> void PairSPHRiemann::update_kernel_factors()
{
  const double *diameter = states->diameter;    // the kernel's, a D
  double *store = factor_store->vstore;
  // no kernel larger than the largest particle's D: the one reach of bins and ghosts, which
  // follows the largest kernel, stays what it would be without the factors
  // (the particle's D is the kernel's a D over its a, this step's: share_kernel_factors)
  double largest = 0.0, largest_all = 0.0;
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    largest = std::max(largest, diameter[i] / kernel_factors[i]);
  }
  MPI_Allreduce(&largest, &largest_all, 1, MPI_DOUBLE, MPI_MAX, world);
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    const double a = kernel_factors[i];
    const double *sums = sampling_sums[i];
    const double h = smoothing * diameter[i];
    const double next =
        next_kernel_factor(neighbourhood_factor(sums, kernel_value<DIM>(0.0, h, kernel_shape), a),
                           moment_ratio<DIM>(sums), lopsidedness<DIM>(sums, h));
    // >= 1 (to round-off): i is no larger than the largest
    store[i] = std::max(1.0, std::min(next, largest_all * a / diameter[i]));
  }
}

template void PairSPHRiemann::update_kernel_factors<2>();
template void PairSPHRiemann::update_kernel_factors<3>();

/* ----------------------------------------------------------------------
   volume entropy (core/volume_weights.h): the weights of this force call,
   from each particle's entropy function A and its last density and energy
   (kept: the setup of a run that continues one weighs as the last step did).
   A follows the particle's dissipation: the rate the last force call
   found (keep_entropy_rates) over the step taken since, A decreasing by at
   most half in a step (the dissipation of one particle is negative where
   the contact flux moves energy to its neighbour).  An ideal-gas particle
   without A (a new simulation, new atoms, a data file) takes
   A = (gamma - 1) e / rho^(gamma - 1) of the density it has; the ghosts
   get A by a forward communication.  A setup advances nothing: run N then
   run M is run N + M.  A particle that fix sph/riemann does not integrate
   (a wall, a piston of fix move) has no A and is not weighted: its energy
   does not take the dissipation that A would follow
------------------------------------------------------------------------- */

void PairSPHRiemann::prepare_volume_weights(int nall)
{
  const int nlocal = atom->nlocal;
  const int *type = atom->type, *mask = atom->mask;
  const double *rho = atom->rho, *esph = atom->esph, *rmass = atom->rmass;
  double **store = entropy_store->astore;
  const double dt = update->dt;
  const bool advance = !update->setupflag || setup_at_start();
  for (int i = 0; i < nlocal; i++) {
    entropy_states[i][0] = entropy_states[i][1] = 0.0;
    if (material_of_type(type[i]).eos != EosKind::IDEAL_GAS) continue;
    if (!(mask[i] & integrated_groupbit)) continue;
    if (!(store[i][0] > 0.0)) {
      store[i][1] = 0.0;
      store[i][2] = rho[i];
      if (esph[i] > 0.0) store[i][0] = entropy_function(type_gamma[type[i]], rho[i], esph[i]);
    } else if (advance) {
      if (!update->setupflag)
        store[i][0] = std::max(store[i][0] + dt * store[i][1], 0.5 * store[i][0]);
      store[i][2] = rho[i];
    }
    entropy_states[i][0] = store[i][0];
    entropy_states[i][1] = store[i][2];
  }
  comm_payload = CommPayload::ENTROPY;
  comm->forward_comm(this, 2);
  // (a particle without A, every one that is not an ideal gas, is not weighted)
  weighted.resize(nall);
  for (int i = 0; i < nall; i++)
    weighted[i] = weighted_particle(rmass[i], type_gamma[type[i]], entropy_states[i][0],
                                    entropy_states[i][1], esph[i]);
}

// dA/dt = (gamma - 1) rho^(1 - gamma) times the dissipation of the pair loop, of the density
// just summed
void PairSPHRiemann::prepare_entropy_rates(int nall)
{
  const int *type = atom->type;
  for (int i = 0; i < nall; i++) {
    entropy_rate[i] = 0.0;
    entropy_factor[i] = material_of_type(type[i]).eos == EosKind::IDEAL_GAS
        ? entropy_per_energy(type_gamma[type[i]], atom->rho[i])
        : 0.0;
  }
}

// the rates of the owned particles, complete after the ghosts' sums, kept with the atoms for
// the next force call (a setup that continues a run keeps the last step's)
void PairSPHRiemann::keep_entropy_rates()
{
  if (force->newton_pair) {
    comm_payload = CommPayload::ENTROPY_RATE;
    comm->reverse_comm(this, 1);
  }
  if (update->setupflag && !setup_at_start()) return;
  double **store = entropy_store->astore;
  for (int i = 0; i < atom->nlocal; i++) store[i][1] = entropy_rate[i];
}
