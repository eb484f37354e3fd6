/* LIGGGHTS-ICE: fix ice/2d, quasi-2D motion of a single layer of spheres: translation in x-y,
   rotation about z only; with 'integrate yes' also the layer's integrator (nve/sphere's velocity
   Verlet for the in-plane components only). Doc: docs/styles/fix_ice_2d.md */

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
  void initial_integrate(int);
  void final_integrate();
  void reset_dt();

 private:
  bool integrate;     // also the group's integrator
  double dtv, dtf;    // full and half step (velocity Verlet, as fix nve)
  void zero_out_of_plane();
  void check_single_integrator();
};

}

#endif
#endif

/* ERROR/WARNING messages:

E: Illegal fix ice/2d command: ...

The only keyword is 'integrate yes|no': 'fix ID group ice/2d [integrate yes|no]'.

E: Fix ice/2d needs atoms with omega and torque

Use atom_style hybrid granular molecular (or granular).

E: Fix ice/2d integrate yes: ...

It integrates spheres (3D masses and inertias: dimension 3) with radius and per-atom mass, and
must be the only integrator of its atoms (remove their fix nve/sphere).

*/
