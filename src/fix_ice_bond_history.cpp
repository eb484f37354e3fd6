/* LIGGGHTS-ICE: per-bond history of bond_style ice (see fix_ice_bond_history.h). */

#include "fix_ice_bond_history.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>
#include "atom.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "ice_restart_section.h"   // the restart sections (global: length and checksum; per atom)
#include "memory.h"
#include "neighbor.h"

using namespace LAMMPS_NS;
using namespace FixConst;

// fix ID all ice/bond/history nvalues (created collectively: by bond_style ice's init, a compute
// or create_ice_bonds)
FixIceBondHistory::FixIceBondHistory(LAMMPS *lmp, int narg, char **arg) :
  Fix(lmp, narg, arg), created(0), broken(0), tensile(0), shear(0), released(0.0), nslots(1), hist(NULL),
  loaded_(false), changed_(false), loaded_build_(-1)
{
  if (narg != 4) error->all(FLERR, "Illegal fix ice/bond/history command: "
                            "it is created by bond_style ice, not by an input script");
  nvalues = force->inumeric(FLERR, arg[3]);
  if (nvalues < 1) error->all(FLERR, "Illegal fix ice/bond/history command: values must be >= 1");
  perAtom = 1 + nslots + nslots * nvalues;

  restart_global = 1;
  restart_peratom = 1;
  grow_arrays(atom->nmax);
  atom->add_callback(0);
  atom->add_callback(1);
  for (int i = 0; i < atom->nlocal; i++) set_arrays(i);
  fit_slots();
}

FixIceBondHistory::~FixIceBondHistory()
{
  atom->delete_callback(id, 0);
  atom->delete_callback(id, 1);
  memory->destroy(hist);
}

int FixIceBondHistory::setmask()
{
  return PRE_EXCHANGE | MIN_PRE_EXCHANGE;
}

// the slot of atom i's bond with the atom of ID partner
int FixIceBondHistory::slot_of(int i, int partner) const
{
  int m = 0;
  while (m < atom->num_bond[i] && atom->bond_atom[i][m] != partner) m++;
  if (m == atom->num_bond[i]) error->one(FLERR, "Bond style ice: bond list and atom bonds disagree");
  return m;
}

// bond-list entry n -> slot of the bond on its storing atom (bondlist[n][0], newton_bond on),
// and its atoms in the order of their IDs
void FixIceBondHistory::map_slots()
{
  int **bondlist = neighbor->bondlist;
  const int nbondlist = neighbor->nbondlist;
  int *tag = atom->tag;
  slot_.resize(nbondlist);
  pairs_.resize(2 * nbondlist);
  for (int n = 0; n < nbondlist; n++) {
    const int i1 = bondlist[n][0], i2 = bondlist[n][1], partner = tag[i2];
    slot_[n] = slot_of(i1, partner);
    const bool lower_first = tag[i1] < partner;
    pairs_[2 * n] = lower_first ? i1 : i2;
    pairs_[2 * n + 1] = lower_first ? i2 : i1;
  }
}

// Give each of atom i's bonds the slot that holds its history (by partner ID), a bond without
// one an empty slot, and clear the slots of bonds that are gone. Slots and bonds agree after
// every run; engine commands between runs (delete_bonds remove, create_ice_bonds) may have
// moved, removed or added bonds.
void FixIceBondHistory::match_slots(int i)
{
  const int *partner = atom->bond_atom[i], nbond = atom->num_bond[i];
  bool same = hist[i][0] == double(atom->tag[i]) && nbond <= nslots;
  for (int m = 0; m < nslots && same; m++) same = partner_of_slot(i, m) == (m < nbond ? double(partner[m]) : 0.0);
  if (same) return;
  const std::vector<double> old(hist[i], hist[i] + perAtom);
  match_into(i, old.data(), nslots, nvalues, NULL);
}

// atom i's row from its row old, laid out with old_slots slots of old_values values (the IDs,
// then the values); value q of a slot is the old slot's value from[q] (-1: 0; from NULL: the
// same value, 0 beyond old_values)
void FixIceBondHistory::match_into(int i, const double *old, int old_slots, int old_values, const int *from)
{
  const int *partner = atom->bond_atom[i], nbond = atom->num_bond[i];
  if (old[0] != 0.0 && old[0] != double(atom->tag[i])) {
    char str[256];
    snprintf(str, sizeof(str), "Bond style ice: atom %d carries the bond history of atom ID %.0f: atom IDs "
             "changed since the bonds were made, and the history cannot follow them", atom->tag[i], old[0]);
    error->one(FLERR, str);
  }
  if (nbond > nslots) {
    char str[256];
    snprintf(str, sizeof(str), "Bond style ice: atom %d has %d bonds, its history %d slots: bonds were added "
             "during a run by a command other than create_ice_bonds", atom->tag[i], nbond, nslots);
    error->one(FLERR, str);
  }
  hist[i][0] = atom->tag[i];
  std::vector<bool> taken(old_slots, false);
  for (int m = 0; m < nslots; m++) {
    int k = 0;   // the old slot of the m-th bond's partner, if it has one
    while (m < nbond && k < old_slots && (taken[k] || old[1 + k] != double(partner[m]))) k++;
    double *h = slot(i, m);
    if (m < nbond && k < old_slots) {
      taken[k] = true;
      const double *o = &old[1 + old_slots + k * old_values];
      for (int q = 0; q < nvalues; q++) {
        const int p = from ? from[q] : (q < old_values ? q : -1);
        h[q] = p >= 0 ? o[p] : 0.0;
      }
    } else {
      memset(h, 0, nvalues * sizeof(double));   // a new bond, or no bond
    }
    partner_of_slot(i, m) = m < nbond ? partner[m] : 0;
  }
}

// The slots per atom: as many as the most bonds an atom holds (at least 1), the same on every
// rank; collective (the fix's creation, each run's setup, create_ice_bonds, read_restart).
void FixIceBondHistory::fit_slots()
{
  int most = 1, all;
  for (int i = 0; i < atom->nlocal; i++) most = std::max(most, atom->num_bond[i]);
  MPI_Allreduce(&most, &all, 1, MPI_INT, MPI_MAX, world);
  if (all != nslots) relayout(all, nvalues, NULL);
}

// values per slot: n, value q of each slot from its value from[q] (-1: 0), e.g. when the bond
// style changes between its plane and its space form
void FixIceBondHistory::change_values(int n, const int *from)
{
  if (n != nvalues) relayout(nslots, n, from);
}

// the atoms' rows laid out anew with n_slots slots of n_values values (match_into)
void FixIceBondHistory::relayout(int n_slots, int n_values, const int *from)
{
  store_rows();
  double **old = hist;
  const int old_slots = nslots, old_values = nvalues;
  hist = NULL;
  nslots = n_slots;
  nvalues = n_values;
  perAtom = 1 + nslots + nslots * nvalues;
  grow_arrays(atom->nmax);
  for (int i = 0; i < atom->nlocal; i++) match_into(i, old[i], old_slots, old_values, from);
  memory->destroy(old);
  loaded_ = false;   // the rows are of the old layout
}

// a bond (re)made with partner: whatever history atom i's slots keep of an earlier bond with it
// is not this bond's
void FixIceBondHistory::forget_partner(int i, int partner)
{
  for (int m = 0; m < nslots; m++)
    if (partner_of_slot(i, m) == double(partner)) set_slot_zero(i, m);
}

void FixIceBondHistory::load_rows()
{
  for (int i = 0; i < atom->nlocal; i++) match_slots(i);
  map_slots();
  int **bondlist = neighbor->bondlist;
  const int nbonds = slot_.size();
  rows_.assign(rows_size(nbonds), 0.0);
  for (int n = 0; n < nbonds; n++) {
    const double *h = slot(bondlist[n][0], slot_[n]);
    for (int q = 0; q < nvalues; q++) value(n, q) = h[q];
  }
  loaded_ = true;
  changed_ = false;
  loaded_build_ = neighbor->ncalls;
}

double *FixIceBondHistory::rows()
{
  if (loaded_ && changed_ && loaded_build_ != neighbor->ncalls)   // the rows would be lost
    error->one(FLERR, "Bond style ice: the neighbor lists were rebuilt without the bond history "
               "being stored first (a neighbor build outside a run's pre_exchange)");
  if (!loaded_ || loaded_build_ != neighbor->ncalls) load_rows();
  else if ((int) slot_.size() != neighbor->nbondlist)
    error->one(FLERR, "Bond style ice: the bond list changed without a neighbor build");
  return rows_.empty() ? NULL : &rows_[0];
}

void FixIceBondHistory::store_rows()
{
  if (!loaded_ || !changed_) return;
  int **bondlist = neighbor->bondlist;
  int *tag = atom->tag;
  for (int n = 0; n < (int) slot_.size(); n++) {
    double *h = slot(bondlist[n][0], slot_[n]);
    for (int q = 0; q < nvalues; q++) h[q] = value(n, q);
    partner_of_slot(bondlist[n][0], slot_[n]) = tag[bondlist[n][1]];
  }
  changed_ = false;
}

// Between runs the slots are the history (commands may change bonds or move atoms).
void FixIceBondHistory::post_run()
{
  store_rows();
  loaded_ = false;
}

// Take entries n (ascending) out of their atoms' bond lists, the neighbor bond list and the
// rows (which stay the history: the slots follow at the next store_rows()). An atom's last bond
// moves into the freed slot.
void FixIceBondHistory::remove_bonds(const std::vector<int> &gone)
{
  int **bondlist = neighbor->bondlist;
  int *tag = atom->tag, *num_bond = atom->num_bond;
  int **bond_atom = atom->bond_atom, **bond_type = atom->bond_type;
  for (size_t k = 0; k < gone.size(); k++) {
    const int n = gone[k], i1 = bondlist[n][0];
    const int last = num_bond[i1] - 1, m = slot_of(i1, tag[bondlist[n][1]]);
    bond_atom[i1][m] = bond_atom[i1][last];
    bond_type[i1][m] = bond_type[i1][last];
    set_slot_zero(i1, last);
    num_bond[i1] = last;
    bondlist[n][2] = -1;   // marked; compacted below
  }
  int kept = 0;
  for (int n = 0; n < neighbor->nbondlist; n++) {
    if (bondlist[n][2] < 0) continue;
    if (kept != n) {
      for (int c = 0; c < 4; c++) bondlist[kept][c] = bondlist[n][c];
      for (int q = 0; q < nvalues; q++) value(kept, q) = value(n, q);
    }
    kept++;
  }
  for (int n = kept; n < neighbor->nbondlist && offset(n, 0) < rows_size(kept); n++)
    for (int q = 0; q < nvalues; q++) value(n, q) = 0.0;   // the last block's unused lanes
  neighbor->nbondlist = kept;
  rows_.resize(rows_size(kept));
  map_slots();
  changed_ = true;
}

void FixIceBondHistory::set_slot_zero(int i, int m)
{
  memset(slot(i, m), 0, nvalues * sizeof(double));
  partner_of_slot(i, m) = 0.0;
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
  const double *row = ice_restart_peratom(atom->extra, nlocal, nth, perAtom, error,
      "Fix ice/bond/history: per-atom restart data has another size than the bond slots x history values "
      "of the file's global section (or the restart file was written by an earlier version of the package, "
      "whose bond history had no partner IDs)");
  memcpy(hist[nlocal], row, perAtom * sizeof(double));
}

int FixIceBondHistory::size_restart(int) { return perAtom + 1; }
int FixIceBondHistory::maxsize_restart() { return perAtom + 1; }

// {slots, values, created, broken, tensile, shear, released} in a section with length and
// checksum (ice_restart_section.h); the layouts before it (no checksum) are refused
void FixIceBondHistory::write_restart(FILE *fp)
{
  store_rows();   // before the atoms' slots are packed
  double list[7] = {double(nslots), double(nvalues), double(created), double(broken),
                    double(tensile), double(shear), released};
  if (comm->me == 0) ice_restart_write(fp, list, 7);
}

void FixIceBondHistory::restart(char *buf)
{
  const double *list = ice_restart_read(buf, 7, "Fix ice/bond/history", id, error);
  if (int(list[1]) < 1 || int(list[0]) < 1 || int(list[0]) > atom->bond_per_atom) {
    char str[256];
    snprintf(str, sizeof(str), "Fix ice/bond/history: restart file holds %d bond slots of %d values; this system "
             "has room for %d bonds per atom", int(list[0]), int(list[1]), atom->bond_per_atom);
    error->all(FLERR, str);
  }
  relayout(int(list[0]), int(list[1]), NULL);   // the layout of the atoms' rows in the file
  created = bigint(list[2]);
  broken = bigint(list[3]);
  tensile = bigint(list[4]);
  shear = bigint(list[5]);
  released = list[6];
}

double FixIceBondHistory::memory_usage()
{
  return double(atom->nmax) * perAtom * sizeof(double) + rows_.capacity() * sizeof(double) +
         (slot_.capacity() + pairs_.capacity()) * sizeof(int);
}
