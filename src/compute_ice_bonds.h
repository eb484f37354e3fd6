/* LIGGGHTS-ICE: compute ice/bonds, bond counts of bond_style ice for thermo output.
   Doc: docs/styles/compute_ice_bonds.md */

#ifdef COMPUTE_CLASS

ComputeStyle(ice/bonds,ComputeIceBonds)

#else

#ifndef LMP_COMPUTE_ICE_BONDS_H
#define LMP_COMPUTE_ICE_BONDS_H

#include "compute.h"

namespace LAMMPS_NS {

class ComputeIceBonds : public Compute {
 public:
  ComputeIceBonds(class LAMMPS *, int &, int, char **);
  ~ComputeIceBonds();
  void init();
  void compute_vector();

 private:
  class BondIce *bond;
};

}

#endif
#endif

/* ERROR/WARNING messages:

E: Illegal compute ice/bonds command: ...

The compute takes no arguments beyond 'compute ID group ice/bonds'.

E: Compute ice/bonds requires bond_style ice

Define bond_style ice before the run that uses the compute.

*/
