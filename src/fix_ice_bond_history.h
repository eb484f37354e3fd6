/* LIGGGHTS-ICE: per-bond history of bond_style ice, kept with the atom that stores the bond.

   Internal fix, created by bond_style ice (ID ICE_BOND_HISTORY). Each atom carries
   bond_per_atom slots of IceBond::NHISTORY doubles, slot m belonging to the atom's m-th bond, so
   the history migrates with the atom between MPI ranks and is written to restart files.
   It also keeps the global bond counters (created, broken, tensile, shear breaks), which survive
   restarts and a re-issued bond_style. */

#ifdef FIX_CLASS

FixStyle(ice/bond/history,FixIceBondHistory)

#else

#ifndef LMP_FIX_ICE_BOND_HISTORY_H
#define LMP_FIX_ICE_BOND_HISTORY_H

#include "fix.h"
#include "lmptype.h"

namespace LAMMPS_NS {

class FixIceBondHistory : public Fix {
 public:
  FixIceBondHistory(class LAMMPS *, int, char **);
  ~FixIceBondHistory();
  int setmask() { return 0; }

  double *slot(int i, int m) { return hist[i] + m * nvalues; }
  int slots() const { return maxbond; }
  void remove_slot(int i, int m);   // the atom's last bond moves into slot m
  void set_slot_zero(int i, int m);

  // global counters, identical on every rank
  bigint created, broken, tensile, shear;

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
  int maxbond;    // slots per atom
  int nvalues;    // doubles per slot
  int perAtom;    // maxbond * nvalues
  double **hist;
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
