/* LIGGGHTS-ICE: fix ice/contact/energy, the energy the contacts of Eqs. 1-3 take out of the
   system (slip, and the springs of contacts that part), for the energy balance.
   Doc: docs/styles/fix_ice_contact_energy.md */

#ifdef FIX_CLASS

FixStyle(ice/contact/energy,FixIceContactEnergy)

#else

#ifndef LMP_FIX_ICE_CONTACT_ENERGY_H
#define LMP_FIX_ICE_CONTACT_ENERGY_H

#include "fix.h"
#include "ice_contact_law.h"

namespace LAMMPS_NS {

class FixIceContactEnergy : public Fix {
 public:
  FixIceContactEnergy(class LAMMPS *, int, char **);
  ~FixIceContactEnergy();
  int setmask();
  void init();
  void setup(int);
  double compute_vector(int);
  void tally();   // called by bond_style ice where its compute starts
  void write_restart(FILE *);
  void restart(char *);

  void grow_arrays(int);
  void copy_arrays(int, int, int);
  void set_arrays(int);
  int pack_exchange(int, double *);
  int unpack_exchange(int, double *);
  double memory_usage();

 private:
  IceContactLaw law_;
  class BondIce *bond_;
  double work_;      // this rank's share of the work of the contact forces on the atoms [J]
  double stored0_;   // the contacts' elastic energy when the fix started [J]
  double **prev_;    // per atom: contact force and torque at the last force evaluation
  int width_;        // prev_'s values per atom: 6 (f, torque), or 3 (f_x, f_y, torque_z) where
                     // the contacts are a layer's (pair_style gran/ice plane yes)
  double stored_now();
};

}

#endif
#endif

/* ERROR/WARNING messages:

E: Illegal fix ice/contact/energy command: ...

The fix takes no arguments beyond 'fix ID group ice/contact/energy'.

E: Fix ice/contact/energy requires ...

The contact law of input/common/contact.in is needed (see compute ice/contacts), and
bond_style ice, which hands the fix the pair style's forces.

*/
