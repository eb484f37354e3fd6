/* LIGGGHTS-ICE: compute ice/fragments (see compute_ice_fragments.h).

   compute ID group ice/fragments
   per-atom vector: the fragment ID of each atom, the lowest atom ID of the set of atoms joined
   to it by intact bonds (an atom without bonds is a fragment of its own);
   global vector: 1 number of fragments, 2 atoms in the largest, 3 mean atoms per fragment,
   4 fragments of more than one atom.
   Each rank joins its atoms and ghosts along the neighbor bond list (so through periodic
   images) by union-find; owned atoms and their ghosts exchange labels by forward and reverse
   communication until no label changes anywhere. */

#include "compute_ice_fragments.h"

#include <algorithm>
#include <map>
#include <vector>
#include "atom.h"
#include "comm.h"
#include "error.h"
#include "ice_gather.h"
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
  comm_forward = comm_reverse = 1;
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
  for (int i = 0; i < nlocal; i++) label[i] = tag[i];
  int **bondlist = neighbor->bondlist;
  const int nbondlist = neighbor->nbondlist;
  const int nall = nlocal + atom->nghost;
  std::vector<int> parent(nall);
  int any = 1;
  while (any) {
    comm->forward_comm_compute(this);
    // the local bonds' sets (union-find), each labelled by its lowest label
    for (int i = 0; i < nall; i++) parent[i] = i;
    for (int n = 0; n < nbondlist; n++) {
      const int ra = find_root(parent, bondlist[n][0]), rb = find_root(parent, bondlist[n][1]);
      if (ra == rb) continue;
      if (label[ra] < label[rb]) parent[rb] = ra;
      else parent[ra] = rb;
    }
    int changed = 0;
    for (int i = 0; i < nall; i++) {
      const double lowest = label[find_root(parent, i)];
      if (lowest < label[i]) {
        label[i] = lowest;
        changed = 1;
      }
    }
    comm->reverse_comm_compute(this);
    MPI_Allreduce(&changed, &any, 1, MPI_INT, MPI_MAX, world);
  }
}

void ComputeIceFragments::compute_vector()
{
  invoked_vector = update->ntimestep;
  if (invoked_peratom != update->ntimestep) compute_peratom();
  std::vector<int> mine(atom->nlocal), all;
  for (int i = 0; i < atom->nlocal; i++) mine[i] = static_cast<int>(label[i]);
  ice_gather_to_root(world, mine, 0, all);
  double v[4] = {0.0, 0.0, 0.0, 0.0};
  if (comm->me == 0) {
    std::map<int, int> size;
    for (size_t k = 0; k < all.size(); k++) size[all[k]]++;
    int largest = 0, multi = 0;
    for (std::map<int, int>::const_iterator it = size.begin(); it != size.end(); ++it) {
      largest = std::max(largest, it->second);
      if (it->second > 1) multi++;
    }
    v[0] = size.size();
    v[1] = largest;
    v[2] = size.empty() ? 0.0 : double(all.size()) / size.size();
    v[3] = multi;
  }
  MPI_Bcast(v, 4, MPI_DOUBLE, 0, world);
  for (int k = 0; k < 4; k++) vector[k] = v[k];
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

int ComputeIceFragments::pack_reverse_comm(int n, int first, double *buf)
{
  for (int k = 0; k < n; k++) buf[k] = label[first + k];
  return 1;
}

void ComputeIceFragments::unpack_reverse_comm(int n, int *list, double *buf)
{
  for (int k = 0; k < n; k++) label[list[k]] = std::min(label[list[k]], buf[k]);
}

double ComputeIceFragments::memory_usage()
{
  return double(nmax) * sizeof(double);
}
