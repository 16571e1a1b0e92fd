/* ----------------------------------------------------------------------
   Riemann SPH plugin for LAMMPS.

   pair_style sph/riemann: its own communication, by payload (enum CommPayload):
   forward copies an owner's values to its ghosts, reverse adds the
   ghosts' sums to their owners.
------------------------------------------------------------------------- */

#include "pair_sph_riemann.h"

#include "core/kernel_sampling.h"
#include "sph_riemann_gather.h"

#include "atom.h"
#include "atom_vec_sph_riemann.h"
#include "comm.h"
#include "fix_store_atom.h"

#include <unordered_map>
#include <vector>

using namespace LAMMPS_NS;
using namespace RiemannSPH;

/* ----------------------------------------------------------------------
   the pair's own communication, by payload (enum CommPayload): forward
   copies an owner's values to its ghosts, reverse adds the ghosts' sums
   into the owner
------------------------------------------------------------------------- */

double **PairSPHRiemann::comm_array(int &columns) const
{
  switch (comm_payload) {
    case CommPayload::DEVIATORIC_STRESS:
      columns = 6;    // forward: S; reverse: the rates, see below
      return AtomVecSPHRiemann::instance(lmp)->sdev;
    case CommPayload::TRANSPORT_SUMS:
      columns = 4;
      return transport_sums;
    case CommPayload::TENSILE_STRESS:
      columns = 6;
      return tensile_stress;
    case CommPayload::ENTROPY:    // forward: A and the density of the weights
      columns = 2;
      return entropy_states;
    case CommPayload::GRADIENTS:
      columns = gradient_columns;
      return gradients;
    case CommPayload::DENSITY:    // forward: rho; reverse: the sums, see below
      columns = 1;
      return nullptr;
    case CommPayload::WALL_PRESSURE:    // reverse: the sums; forward: see below
      columns = WALL_COLUMNS;
      return wall_sums;
    case CommPayload::SAMPLING:
      columns = sampling_row_columns();
      return sampling_sums;
    default:
      columns = 1;
      return nullptr;
  }
}

// the reverse payloads of one value per atom: the density sums, the strain rate of solver
// mean, volume entropy's dA/dt (nullptr: another payload)
double *PairSPHRiemann::one_column_sums() const
{
  switch (comm_payload) {
    case CommPayload::DENSITY:
      return density_sums;
    case CommPayload::VISCOUS_PRESSURE:
      return strain_rate;
    case CommPayload::ENTROPY_RATE:
      return entropy_rate;
    default:
      return nullptr;
  }
}

int PairSPHRiemann::pack_forward_comm(int n, int *list_, double *buf, int /*pbc_flag*/,
                                      int * /*pbc*/)
{
  double *pressure = states->pressure;
  if (comm_payload == CommPayload::VISCOUS_PRESSURE) {
    for (int k = 0; k < n; k++) buf[k] = strain_rate[list_[k]];
    return n;
  }
  if (comm_payload == CommPayload::DENSITY) {
    for (int k = 0; k < n; k++) buf[k] = atom->rho[list_[k]];
    return n;
  }
  if (comm_payload == CommPayload::KERNEL_FACTOR) {
    for (int k = 0; k < n; k++) buf[k] = kernel_factors[list_[k]];
    return n;
  }
  if (comm_payload == CommPayload::WALL_PRESSURE) {
    int m = 0;
    for (int k = 0; k < n; k++) {
      buf[m++] = pressure[list_[k]];
      for (int c = 2; c < MOMENTS; c++) buf[m++] = wall_sums[list_[k]][c];
    }
    return m;
  }
  int columns;
  double **src = comm_array(columns);
  int m = 0;
  for (int k = 0; k < n; k++)
    for (int c = 0; c < columns; c++) buf[m++] = src[list_[k]][c];
  return m;
}

void PairSPHRiemann::unpack_forward_comm(int n, int first, double *buf)
{
  double *pressure = states->pressure;
  if (comm_payload == CommPayload::VISCOUS_PRESSURE) {
    for (int k = 0; k < n; k++) strain_rate[first + k] = buf[k];
    return;
  }
  if (comm_payload == CommPayload::DENSITY) {
    for (int k = 0; k < n; k++) atom->rho[first + k] = buf[k];
    return;
  }
  if (comm_payload == CommPayload::KERNEL_FACTOR) {
    for (int k = 0; k < n; k++) kernel_factors[first + k] = buf[k];
    return;
  }
  if (comm_payload == CommPayload::WALL_PRESSURE) {
    int m = 0;
    for (int k = first; k < first + n; k++) {
      pressure[k] = buf[m++];
      for (int c = 2; c < MOMENTS; c++) wall_sums[k][c] = buf[m++];
    }
    return;
  }
  int columns;
  double **dst = comm_array(columns);
  int m = 0;
  for (int k = first; k < first + n; k++)
    for (int c = 0; c < columns; c++) dst[k][c] = buf[m++];
}

int PairSPHRiemann::pack_reverse_comm(int n, int first, double *buf)
{
  if (const double *src = one_column_sums()) {
    for (int k = 0; k < n; k++) buf[k] = src[first + k];
    return n;
  }
  int columns;
  double **src = comm_array(columns);
  if (comm_payload == CommPayload::DEVIATORIC_STRESS) {    // the stress and rotation rates
    src = stress_rates;
    columns = STRESS_RATE_COLUMNS;
  }
  int m = 0;
  for (int k = first; k < first + n; k++)
    for (int c = 0; c < columns; c++) buf[m++] = src[k][c];
  return m;
}

void PairSPHRiemann::unpack_reverse_comm(int n, int *list_, double *buf)
{
  if (double *dst = one_column_sums()) {
    for (int k = 0; k < n; k++) dst[list_[k]] += buf[k];
    return;
  }
  int columns;
  double **dst = comm_array(columns);
  if (comm_payload == CommPayload::DEVIATORIC_STRESS) {
    dst = stress_rates;
    columns = STRESS_RATE_COLUMNS;
  }
  int m = 0;
  for (int k = 0; k < n; k++)
    for (int c = 0; c < columns; c++) dst[list_[k]][c] += buf[m++];
}

/* ----------------------------------------------------------------------
   the per-particle values that read_data found in the data file's
   '# sph/riemann' tails (atom_vec_sph_riemann.cpp) go to the particles,
   wherever they are now (a command after read_data may have moved them to
   another rank): every rank's are gathered on all ranks, once; volume
   entropy's entropy functions and spacing sparsest's kernel factors
------------------------------------------------------------------------- */

static std::unordered_map<tagint, double> gather_stashed(MPI_Comm world,
                                                         std::unordered_map<tagint, double> &found)
{
  std::vector<double> mine;
  mine.reserve(2 * found.size());
  for (const auto &entry : found) {
    mine.push_back(ubuf(entry.first).d);
    mine.push_back(entry.second);
  }
  found.clear();
  const std::vector<double> all =
      RiemannSPHGather::gather_values(world, mine, RiemannSPHGather::ALL_RANKS);
  std::unordered_map<tagint, double> values;
  for (std::size_t n = 0; n < all.size(); n += 2)
    values[static_cast<tagint>(ubuf(all[n]).i)] = all[n + 1];
  return values;
}

void PairSPHRiemann::take_data_entropies()
{
  const auto entropy = gather_stashed(world, AtomVecSPHRiemann::instance(lmp)->data_entropy);
  if (entropy.empty()) return;
  double **store = entropy_store->astore;
  for (int i = 0; i < atom->nlocal; i++) {
    const auto it = entropy.find(atom->tag[i]);
    if (it == entropy.end()) continue;
    store[i][0] = it->second;    // A; its rate comes with the next force call
    store[i][1] = 0.0;
    store[i][2] = atom->rho[i];
  }
}

void PairSPHRiemann::take_data_kernel_factors()
{
  const auto factor = gather_stashed(world, AtomVecSPHRiemann::instance(lmp)->data_kernel_factor);
  if (factor.empty()) return;
  double *store = factor_store->vstore;
  for (int i = 0; i < atom->nlocal; i++) {
    const auto it = factor.find(atom->tag[i]);
    if (it != factor.end()) store[i] = it->second;
  }
}
