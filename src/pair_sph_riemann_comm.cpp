/* ----------------------------------------------------------------------
   Riemann SPH plugin for LAMMPS.

   pair_style sph/riemann: its own communication, by payload (enum CommPayload):
   forward copies an owner's values to its ghosts, reverse adds the
   ghosts' sums to their owners.
------------------------------------------------------------------------- */

#include "pair_sph_riemann.h"

#include "atom.h"
#include "atom_vec_sph_riemann.h"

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
