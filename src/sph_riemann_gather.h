/* -*- c++ -*- ----------------------------------------------------------
   Riemann SPH plugin for LAMMPS.

   Every rank's list of values, concatenated in rank order, on one rank
   (write_data's tails, gathered on the rank that writes the file) or on
   all ranks (the entropy functions read_data found, taken by whichever
   rank now owns each atom).
------------------------------------------------------------------------- */

#ifndef LMP_SPH_RIEMANN_GATHER_H
#define LMP_SPH_RIEMANN_GATHER_H

#include <mpi.h>

#include <algorithm>
#include <vector>

namespace RiemannSPHGather {

inline constexpr int ALL_RANKS = -1;

// the values of every rank of WORLD, rank 0's first; on rank ROOT only (elsewhere empty), or on
// every rank with ROOT = ALL_RANKS
inline std::vector<double> gather_values(MPI_Comm world, const std::vector<double> &mine, int root)
{
  int me = 0, nprocs = 1;
  MPI_Comm_rank(world, &me);
  MPI_Comm_size(world, &nprocs);
  const int count = static_cast<int>(mine.size());
  std::vector<int> counts(nprocs), displs(nprocs);
  if (root == ALL_RANKS)
    MPI_Allgather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, world);
  else
    MPI_Gather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, root, world);
  int total = 0;
  for (int p = 0; p < nprocs; p++) {
    displs[p] = total;
    total += counts[p];
  }
  const bool receives = root == ALL_RANKS || me == root;
  // at least one value, so that data() is a valid address where nothing arrives
  std::vector<double> all(receives ? std::max(total, 1) : 1);
  if (root == ALL_RANKS)
    MPI_Allgatherv(mine.data(), count, MPI_DOUBLE, all.data(), counts.data(), displs.data(),
                   MPI_DOUBLE, world);
  else
    MPI_Gatherv(mine.data(), count, MPI_DOUBLE, all.data(), counts.data(), displs.data(),
                MPI_DOUBLE, root, world);
  all.resize(receives ? total : 0);
  return all;
}

}    // namespace RiemannSPHGather

#endif
