/* LIGGGHTS-ICE: fix ice/breaks, a text log of the break events of bond_style ice.
   Doc: docs/styles/fix_ice_breaks.md */

#ifdef FIX_CLASS

FixStyle(ice/breaks,FixIceBreaks)

#else

#ifndef LMP_FIX_ICE_BREAKS_H
#define LMP_FIX_ICE_BREAKS_H

#include <cstdio>
#include <string>
#include "fix.h"
#include "lmptype.h"

namespace LAMMPS_NS {

class FixIceBreaks : public Fix {
 public:
  FixIceBreaks(class LAMMPS *, int, char **);
  ~FixIceBreaks();
  int setmask();
  void init();
  void setup(int);
  void min_setup(int);
  void min_post_force(int);
  void end_of_step();

 private:
  FILE *fp;
  std::string name;   // the file's
  class BondIce *bond;
  void write_new();   // the lines of the breaks since the last, if any rank has one
  size_t cursor;   // events of this rank's log already written
  bigint counted;  // the bonds' global count of breaks when they were written
};

}

#endif
#endif

/* ERROR/WARNING messages:

E: Illegal fix ice/breaks command: ...

The syntax is 'fix ID group ice/breaks file NAME'.

E: Fix ice/breaks requires bond_style ice

Define bond_style ice before the run that uses the fix.

E: Fix ice/breaks: cannot write FILE: ...

The log could not be written (e.g. the disk is full); the run stops.

*/
