/* LIGGGHTS-ICE: per-bond history of bond_style ice, kept with the atom that stores the bond.

   Internal fix, created by bond_style ice (ID ICE_BOND_HISTORY). Each atom carries slots of
   the bond style's values (BondIce::history_values()), slot m belonging to the atom's m-th
   bond, so the history migrates with the atom between MPI ranks and is written to restart
   files; as many slots as the most bonds an atom of the system holds (fit_slots: at the fix's
   creation, each run's setup, create_ice_bonds and read_restart), not the data file's 'extra
   bond per atom'. Each
   slot also keeps the ID of its bond's partner, and the atom its own ID: engine commands that
   remove or reorder an atom's bonds between runs (delete_bonds remove moves the last bond into
   the freed place) leave the slots behind, and the rows' next load (match_slots) gives each bond
   its own history again, a new bond an empty one, or stops if the atom IDs have changed.
   During a run the force loop works on a bond-ordered copy instead (rows()), where the atoms'
   slots lie hundreds of bytes apart: blocks of BLOCK bonds of the neighbor bond list, value q
   of entry n at (n / BLOCK) BLOCK nvalues + q BLOCK + n % BLOCK, so that the loop reads and
   writes memory in sequence and a block's values are the rows of a SIMD batch. The rows are loaded from the
   slots after each neighbor build and stored back before atoms move or are written
   (pre_exchange, the end of a run, restart files), as LAMMPS's fix bond/history does with its
   bond store.
   It also keeps the global bond counters (created, broken, tensile, shear breaks, the energy
   released by breaks), which survive restarts and a re-issued bond_style. */

#ifdef FIX_CLASS

FixStyle(ice/bond/history,FixIceBondHistory)

#else

#ifndef LMP_FIX_ICE_BOND_HISTORY_H
#define LMP_FIX_ICE_BOND_HISTORY_H

#include <vector>
#include "fix.h"
#include "lmptype.h"

namespace LAMMPS_NS {

class FixIceBondHistory : public Fix {
 public:
  FixIceBondHistory(class LAMMPS *, int, char **);
  ~FixIceBondHistory();
  int setmask();

  // the atoms' slots: current between runs (and whenever the rows are not loaded); per atom
  // {own ID, the slots' partner IDs (0: empty), the slots}
  double *slot(int i, int m) { return hist[i] + 1 + nslots + m * nvalues; }
  int slots() const { return nslots; }
  int values() const { return nvalues; }
  void change_values(int n, const int *from);   // value q of each slot from value from[q]
  void set_slot_zero(int i, int m);
  void forget_partner(int i, int partner);   // a bond with partner made anew: no old history
  void fit_slots();                          // collective: slots for the most bonds an atom has

  // the bond-ordered rows, loaded after a neighbor build; the caller that changes them says so
  enum { BLOCK = 32 };
  double *rows();
  double &value(int n, int q) { return rows_[offset(n, q)]; }
  const int *pair(int n) const { return &pairs_[2 * n]; }   // the bond's atoms, lower ID first
  void rows_changed() { changed_ = true; }
  void store_rows();                              // rows -> slots, if changed
  void remove_bonds(const std::vector<int> &n);   // these bond-list entries, everywhere

  // a run's setup: the rows are loaded anew after its neighbor build (the engine restarts
  // neighbor->ncalls there, so the rows' build stamp alone cannot tell them stale)
  void setup_pre_exchange() { store_rows(); loaded_ = false; fit_slots(); }
  void pre_exchange() { store_rows(); }
  void min_setup_pre_exchange() { setup_pre_exchange(); }
  void min_pre_exchange() { store_rows(); }
  void post_run();

  // global counters, identical on every rank
  bigint created, broken, tensile, shear;
  double released;   // elastic energy the broken bonds held when they broke [J]

  void grow_arrays(int);
  void copy_arrays(int, int, int);
  void set_arrays(int);
  int pack_exchange(int, double *);
  int unpack_exchange(int, double *);
  int pack_restart(int, double *);
  void unpack_restart(int, int);
  int size_restart(int);
  int maxsize_restart();
  void write_restart(FILE *);
  void restart(char *);
  double memory_usage();

 private:
  int nslots;     // slots per atom: the most bonds an atom has (fit_slots)
  int nvalues;    // doubles per slot
  int perAtom;    // 1 + nslots (IDs) + nslots * nvalues
  double **hist;
  std::vector<double> rows_;   // nvalues per bond-list entry, in blocks
  std::vector<int> slot_;      // bond-list entry -> slot on the atom storing the bond
  std::vector<int> pairs_;     // bond-list entry -> its two local atoms, the lower ID first
  bool loaded_, changed_;
  bigint loaded_build_;        // neighbor->ncalls when the rows were loaded
  size_t offset(int n, int q) const { return (size_t) (n / BLOCK) * BLOCK * nvalues + q * BLOCK + n % BLOCK; }
  size_t rows_size(int nbonds) const { return (size_t) ((nbonds + BLOCK - 1) / BLOCK) * BLOCK * nvalues; }
  int slot_of(int i, int partner) const;
  double &partner_of_slot(int i, int m) { return hist[i][1 + m]; }
  void match_slots(int i);
  void match_into(int i, const double *old, int old_slots, int old_values, const int *from);
  void relayout(int n_slots, int n_values, const int *from);
  void map_slots();
  void load_rows();
};

}

#endif
#endif

/* ERROR/WARNING messages:

E: Illegal fix ice/bond/history command

The fix is created by bond_style ice; it is not meant to be given in an input script.

E: Fix ice/bond/history: restart file holds N bond slots of M values, this run has ...

The restart was written with another 'extra bond per atom' or another version of the package.

*/
