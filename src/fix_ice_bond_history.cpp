/* LIGGGHTS-ICE: per-bond history of bond_style ice (see fix_ice_bond_history.h). */

#include "fix_ice_bond_history.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include "atom.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "memory.h"

using namespace LAMMPS_NS;

// fix ID all ice/bond/history maxbond nvalues
FixIceBondHistory::FixIceBondHistory(LAMMPS *lmp, int narg, char **arg) :
  Fix(lmp, narg, arg), created(0), broken(0), tensile(0), shear(0), hist(NULL)
{
  if (narg != 5) error->all(FLERR, "Illegal fix ice/bond/history command: "
                            "it is created by bond_style ice, not by an input script");
  maxbond = force->inumeric(FLERR, arg[3]);
  nvalues = force->inumeric(FLERR, arg[4]);
  if (maxbond < 1 || nvalues < 1)
    error->all(FLERR, "Illegal fix ice/bond/history command: slots and values must be >= 1");
  perAtom = maxbond * nvalues;

  restart_global = 1;
  restart_peratom = 1;
  grow_arrays(atom->nmax);
  atom->add_callback(0);
  atom->add_callback(1);
  for (int i = 0; i < atom->nlocal; i++) set_arrays(i);
}

FixIceBondHistory::~FixIceBondHistory()
{
  atom->delete_callback(id, 0);
  atom->delete_callback(id, 1);
  memory->destroy(hist);
}

void FixIceBondHistory::remove_slot(int i, int m)
{
  const int last = atom->num_bond[i] - 1;
  if (m != last) memcpy(slot(i, m), slot(i, last), nvalues * sizeof(double));
  set_slot_zero(i, last);
}

void FixIceBondHistory::set_slot_zero(int i, int m)
{
  memset(slot(i, m), 0, nvalues * sizeof(double));
}

void FixIceBondHistory::grow_arrays(int nmax)
{
  memory->grow(hist, nmax, perAtom, "ice/bond/history:hist");
}

void FixIceBondHistory::copy_arrays(int i, int j, int delflag)
{
  memcpy(hist[j], hist[i], perAtom * sizeof(double));
}

void FixIceBondHistory::set_arrays(int i)
{
  memset(hist[i], 0, perAtom * sizeof(double));
}

int FixIceBondHistory::pack_exchange(int i, double *buf)
{
  memcpy(buf, hist[i], perAtom * sizeof(double));
  return perAtom;
}

int FixIceBondHistory::unpack_exchange(int nlocal, double *buf)
{
  memcpy(hist[nlocal], buf, perAtom * sizeof(double));
  return perAtom;
}

int FixIceBondHistory::pack_restart(int i, double *buf)
{
  buf[0] = perAtom + 1;
  memcpy(buf + 1, hist[i], perAtom * sizeof(double));
  return perAtom + 1;
}

void FixIceBondHistory::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int k = 0; k < nth; k++) m += static_cast<int>(extra[nlocal][m]);
  if (static_cast<int>(extra[nlocal][m]) != perAtom + 1)
    error->one(FLERR, "Fix ice/bond/history: per-atom restart data has another size than "
               "'extra bond per atom' x history values of this run");
  memcpy(hist[nlocal], &extra[nlocal][m + 1], perAtom * sizeof(double));
}

int FixIceBondHistory::size_restart(int) { return perAtom + 1; }
int FixIceBondHistory::maxsize_restart() { return perAtom + 1; }

void FixIceBondHistory::write_restart(FILE *fp)
{
  double list[6] = {double(maxbond), double(nvalues), double(created), double(broken),
                    double(tensile), double(shear)};
  if (comm->me == 0) {
    int size = sizeof(list);
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(list, sizeof(double), 6, fp);
  }
}

void FixIceBondHistory::restart(char *buf)
{
  double *list = (double *) buf;
  if (int(list[0]) != maxbond || int(list[1]) != nvalues) {
    char str[256];
    snprintf(str, sizeof(str), "Fix ice/bond/history: restart file holds %d bond slots of %d "
             "values, this run has %d of %d", int(list[0]), int(list[1]), maxbond, nvalues);
    error->all(FLERR, str);
  }
  created = bigint(list[2]);
  broken = bigint(list[3]);
  tensile = bigint(list[4]);
  shear = bigint(list[5]);
}

double FixIceBondHistory::memory_usage()
{
  return double(atom->nmax) * perAtom * sizeof(double);
}
