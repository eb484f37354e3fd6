/* LIGGGHTS-ICE: fix ice/2d, quasi-2D motion of a single layer of spheres: translation in x-y,
   rotation about z only. Doc: docs/styles/fix_ice_2d.md */

#ifdef FIX_CLASS

FixStyle(ice/2d,FixIce2D)

#else

#ifndef LMP_FIX_ICE_2D_H
#define LMP_FIX_ICE_2D_H

#include "fix.h"

namespace LAMMPS_NS {

class FixIce2D : public Fix {
 public:
  FixIce2D(class LAMMPS *, int, char **);
  int setmask();
  void init();
  void setup(int);
  void post_force(int);
};

}

#endif
#endif

/* ERROR/WARNING messages:

E: Illegal fix ice/2d command: ...

The fix takes no arguments: 'fix ID group ice/2d'.

E: Fix ice/2d needs atoms with omega and torque

Use atom_style hybrid granular molecular (or granular).

*/
