/* LIGGGHTS-ICE: compute ice/bond/local (see compute_ice_bond_local.h).

   compute ID group ice/bond/local value ...
   one row per intact bond (each bond once, on the rank that computes it); values:
   id1 id2 (lower, higher atom ID), type, length, strain ((length - r0)/r0), fn (F_b^n,
   compression positive), fs (|F_b^s|), mb (|M_b^s|), mt (M_b^n), sigma, tau (Eqs. 9-10).
   A bond is listed when either of its atoms is in the group. */

#include "compute_ice_bond_local.h"

#include <cstring>
#include <string>
#include "atom.h"
#include "bond_ice.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "neighbor.h"
#include "update.h"

using namespace LAMMPS_NS;

namespace {
const char *const NAMES[] = {"id1", "id2", "type", "length", "strain", "fn", "fs", "mb", "mt",
                             "sigma", "tau"};
const int NNAMES = sizeof(NAMES) / sizeof(NAMES[0]);

double pick(const IceBondValues &v, int c)
{
  switch (c) {
    case 0: return v.tag_i;
    case 1: return v.tag_j;
    case 2: return v.type;
    case 3: return v.length;
    case 4: return v.strain;
    case 5: return v.fn;
    case 6: return v.fs;
    case 7: return v.mb;
    case 8: return v.mt;
    case 9: return v.sigma;
    default: return v.tau;
  }
}
}  // namespace

ComputeIceBondLocal::ComputeIceBondLocal(LAMMPS *lmp, int &iarg, int narg, char **arg) :
  Compute(lmp, iarg, narg, arg), bond(NULL), nmax(0), vector(NULL), array(NULL)
{
  if (iarg >= narg) error->all(FLERR, "Illegal compute ice/bond/local command: give one or more of "
                               "id1 id2 type length strain fn fs mb mt sigma tau");
  for (; iarg < narg; iarg++) {
    int c = 0;
    while (c < NNAMES && strcmp(arg[iarg], NAMES[c]) != 0) c++;
    if (c == NNAMES) {
      std::string msg = std::string("Illegal compute ice/bond/local command: unknown value '") + arg[iarg] +
                        "' (allowed: id1 id2 type length strain fn fs mb mt sigma tau)";
      error->all(FLERR, msg.c_str());
    }
    columns.push_back(c);
  }
  local_flag = 1;
  size_local_cols = columns.size() == 1 ? 0 : columns.size();
}

ComputeIceBondLocal::~ComputeIceBondLocal()
{
  memory->destroy(vector);
  memory->destroy(array);
}

void ComputeIceBondLocal::init()
{
  bond = force->bond ? dynamic_cast<BondIce *>(force->bond) : NULL;
  if (!bond) error->all(FLERR, "Compute ice/bond/local requires bond_style ice");
}

void ComputeIceBondLocal::compute_local()
{
  if (!bond) init();   // write_dump between runs invokes a compute defined after the last run, not init()ed
  invoked_local = update->ntimestep;
  int **bondlist = neighbor->bondlist;
  const int nbondlist = neighbor->nbondlist;
  int *mask = atom->mask;
  if (nbondlist > nmax) {
    nmax = nbondlist;
    if (size_local_cols) memory->grow(array, nmax, size_local_cols, "ice/bond/local:array");
    else memory->grow(vector, nmax, "ice/bond/local:vector");
    vector_local = vector;
    array_local = array;
  }
  int rows = 0;
  IceBondValues v;
  for (int n = 0; n < nbondlist; n++) {
    if (!(mask[bondlist[n][0]] & groupbit) && !(mask[bondlist[n][1]] & groupbit)) continue;
    bond->bond_values(n, v);
    if (size_local_cols)
      for (size_t c = 0; c < columns.size(); c++) array[rows][c] = pick(v, columns[c]);
    else
      vector[rows] = pick(v, columns[0]);
    rows++;
  }
  size_local_rows = rows;
}

double ComputeIceBondLocal::memory_usage()
{
  return double(nmax) * (size_local_cols ? size_local_cols : 1) * sizeof(double);
}
