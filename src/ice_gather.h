/* LIGGGHTS-ICE: gather plain records from every rank onto rank 0 (for file output). */

#ifndef LMP_ICE_GATHER_H
#define LMP_ICE_GATHER_H

#include <mpi.h>
#include <vector>

namespace LAMMPS_NS {

// Rank 0 receives every rank's records mine[first..] (T a plain struct), in rank order; the
// other ranks get none.
template <class T>
void ice_gather_to_root(MPI_Comm world, const std::vector<T> &mine, size_t first, std::vector<T> &all)
{
  const int n = mine.size() > first ? int(mine.size() - first) : 0;
  int me, nprocs;
  MPI_Comm_rank(world, &me);
  MPI_Comm_size(world, &nprocs);
  const int bytes = n * (int) sizeof(T);
  std::vector<int> counts(nprocs), displs(nprocs);
  MPI_Gather(&bytes, 1, MPI_INT, &counts[0], 1, MPI_INT, 0, world);
  int total = 0;
  if (me == 0)
    for (int p = 0; p < nprocs; p++) {
      displs[p] = total;
      total += counts[p];
    }
  all.resize(me == 0 ? total / sizeof(T) : 0);
  MPI_Gatherv(n ? (void *) &mine[first] : NULL, bytes, MPI_BYTE, all.empty() ? NULL : (void *) &all[0], &counts[0],
              &displs[0], MPI_BYTE, 0, world);
}

}

#endif
