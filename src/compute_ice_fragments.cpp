/* LIGGGHTS-ICE: compute ice/fragments (see compute_ice_fragments.h).

   compute ID group ice/fragments
   per-atom vector: the fragment ID of each atom, the lowest atom ID of the set of atoms joined
   to it by intact bonds (an atom without bonds is a fragment of its own);
   global vector: 1 number of fragments, 2 atoms in the largest, 3 mean atoms per fragment,
   4 fragments of more than one atom.
   Each rank joins its atoms and ghosts along the neighbor bond list (so through periodic
   images) by union-find, each local set labelled by its lowest atom ID. A ghost then learns the
   label of its atom's set on the owning rank (forward communication): the two labels name one
   fragment. These pairs, a few per rank (the sets that reach the subdomain's edge), are
   gathered on every rank, joined by a second union-find over the labels, and every atom takes
   its set's lowest label: one pass, however many ranks a fragment spans. The fragment sizes are summed without a
   gather: each rank counts its atoms per label and sends each count to the rank that owns
   the label (label modulo the number of ranks), which adds them up; the statistics are then
   reduced over the ranks. Memory and work per rank follow its own atoms. */

#include "compute_ice_fragments.h"

#include <algorithm>
#include <unordered_map>
#include <vector>
#include "atom.h"
#include "comm.h"
#include "error.h"
#include "memory.h"
#include "neighbor.h"
#include "update.h"

using namespace LAMMPS_NS;

// the root of i's set, halving the path on the way
static int find_root(std::vector<int> &parent, int i)
{
  while (parent[i] != i) {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}

// the lowest label equivalent to l in the forest `up` (label -> a lower equivalent one), halving
// the path on the way, as find_root does over indices
static int find_label(std::unordered_map<int, int> &up, int l)
{
  for (std::unordered_map<int, int>::iterator it = up.find(l); it != up.end(); it = up.find(l)) {
    std::unordered_map<int, int>::const_iterator next = up.find(it->second);
    if (next != up.end()) it->second = next->second;
    l = it->second;
  }
  return l;
}

ComputeIceFragments::ComputeIceFragments(LAMMPS *lmp, int &iarg, int narg, char **arg) :
  Compute(lmp, iarg, narg, arg), nmax(0), label(NULL)
{
  if (narg != iarg) error->all(FLERR, "Illegal compute ice/fragments command: it takes no arguments");
  peratom_flag = 1;
  size_peratom_cols = 0;
  vector_flag = 1;
  size_vector = 4;
  extvector = 0;
  vector = new double[size_vector];
  comm_forward = 1;
}

ComputeIceFragments::~ComputeIceFragments()
{
  memory->destroy(label);
  delete[] vector;
}

void ComputeIceFragments::init()
{
  if (!atom->molecular) error->all(FLERR, "Compute ice/fragments needs an atom style with bonds");
}

void ComputeIceFragments::compute_peratom()
{
  invoked_peratom = update->ntimestep;
  const int nlocal = atom->nlocal;
  if (atom->nmax > nmax) {
    nmax = atom->nmax;
    memory->grow(label, nmax, "ice/fragments:label");
    vector_atom = label;
  }
  int *tag = atom->tag;
  int **bondlist = neighbor->bondlist;
  const int nbondlist = neighbor->nbondlist;
  const int nall = nlocal + atom->nghost;
  // the local sets of atoms and ghosts joined by this rank's bonds, each with its lowest ID
  std::vector<int> parent(nall), lowest(nall);
  for (int i = 0; i < nall; i++) parent[i] = i;
  for (int n = 0; n < nbondlist; n++) {
    const int ra = find_root(parent, bondlist[n][0]), rb = find_root(parent, bondlist[n][1]);
    if (ra != rb) parent[std::max(ra, rb)] = std::min(ra, rb);
  }
  for (int i = 0; i < nall; i++) lowest[i] = tag[i];
  for (int i = 0; i < nall; i++) {
    const int r = find_root(parent, i);
    lowest[r] = std::min(lowest[r], tag[i]);
  }
  for (int i = 0; i < nall; i++) label[i] = lowest[find_root(parent, i)];
  // each ghost: its set's label here and its atom's set's label on the owner
  std::vector<double> here(label + nlocal, label + nall);
  comm->forward_comm_compute(this);
  std::vector<int> pairs;
  for (int g = nlocal; g < nall; g++) {
    const int a = static_cast<int>(here[g - nlocal]), b = static_cast<int>(label[g]);
    if (a != b) {
      pairs.push_back(a);
      pairs.push_back(b);
    }
  }
  // every rank's pairs, joined over the labels: each label's lowest equivalent
  const int nprocs = comm->nprocs;
  int mine = pairs.size();
  std::vector<int> counts(nprocs), at(nprocs);
  MPI_Allgather(&mine, 1, MPI_INT, &counts[0], 1, MPI_INT, world);
  for (int p = 0, n = 0; p < nprocs; n += counts[p], p++) at[p] = n;
  std::vector<int> all(at[nprocs - 1] + counts[nprocs - 1]);
  MPI_Allgatherv(pairs.empty() ? NULL : &pairs[0], mine, MPI_INT, all.empty() ? NULL : &all[0], &counts[0],
                 &at[0], MPI_INT, world);
  std::unordered_map<int, int> up;   // label -> a lower equivalent label (a forest)
  for (size_t k = 0; k < all.size(); k += 2) {
    const int a = find_label(up, all[k]), b = find_label(up, all[k + 1]);
    if (a != b) up[std::max(a, b)] = std::min(a, b);
  }
  for (int i = 0; i < nlocal; i++) label[i] = find_label(up, static_cast<int>(label[i]));
}

void ComputeIceFragments::compute_vector()
{
  invoked_vector = update->ntimestep;
  if (invoked_peratom != update->ntimestep) compute_peratom();
  const int nprocs = comm->nprocs;
  // this rank's atoms per label, as (label, count) pairs for the label's owner rank
  std::unordered_map<int, int> mine;
  mine.reserve(2 * atom->nlocal + 1);
  for (int i = 0; i < atom->nlocal; i++) mine[static_cast<int>(label[i])]++;
  std::vector<int> nsend(nprocs, 0), nrecv(nprocs), at_send(nprocs), at_recv(nprocs);
  for (std::unordered_map<int, int>::const_iterator it = mine.begin(); it != mine.end(); ++it)
    nsend[it->first % nprocs] += 2;
  for (int p = 0, at = 0; p < nprocs; at += nsend[p], p++) at_send[p] = at;
  std::vector<int> out(at_send[nprocs - 1] + nsend[nprocs - 1]), fill(at_send);
  for (std::unordered_map<int, int>::const_iterator it = mine.begin(); it != mine.end(); ++it) {
    int &at = fill[it->first % nprocs];
    out[at++] = it->first;
    out[at++] = it->second;
  }
  MPI_Alltoall(&nsend[0], 1, MPI_INT, &nrecv[0], 1, MPI_INT, world);
  for (int p = 0, at = 0; p < nprocs; at += nrecv[p], p++) at_recv[p] = at;
  std::vector<int> in(at_recv[nprocs - 1] + nrecv[nprocs - 1]);
  MPI_Alltoallv(out.empty() ? NULL : &out[0], &nsend[0], &at_send[0], MPI_INT, in.empty() ? NULL : &in[0],
                &nrecv[0], &at_recv[0], MPI_INT, world);
  // the labels this rank owns, summed; then the statistics over the ranks
  std::unordered_map<int, int> size;
  size.reserve(in.size() + 1);
  for (size_t k = 0; k < in.size(); k += 2) size[in[k]] += in[k + 1];
  double sums[3] = {double(size.size()), 0.0, double(atom->nlocal)}, totals[3];   // fragments, multi, atoms
  int largest = 0, all_largest = 0;
  for (std::unordered_map<int, int>::const_iterator it = size.begin(); it != size.end(); ++it) {
    largest = std::max(largest, it->second);
    if (it->second > 1) sums[1] += 1.0;
  }
  MPI_Allreduce(sums, totals, 3, MPI_DOUBLE, MPI_SUM, world);
  MPI_Allreduce(&largest, &all_largest, 1, MPI_INT, MPI_MAX, world);
  vector[0] = totals[0];
  vector[1] = all_largest;
  vector[2] = totals[0] > 0.0 ? totals[2] / totals[0] : 0.0;
  vector[3] = totals[1];
}

int ComputeIceFragments::pack_comm(int n, int *list, double *buf, int, int *)
{
  for (int k = 0; k < n; k++) buf[k] = label[list[k]];
  return 1;   // values per atom
}

void ComputeIceFragments::unpack_comm(int n, int first, double *buf)
{
  for (int k = 0; k < n; k++) label[first + k] = buf[k];
}

double ComputeIceFragments::memory_usage()
{
  return double(nmax) * sizeof(double);
}
