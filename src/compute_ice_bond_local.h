/* LIGGGHTS-ICE: compute ice/bond/local, per-bond values of bond_style ice for dump local.
   Doc: docs/styles/compute_ice_bond_local.md */

#ifdef COMPUTE_CLASS

ComputeStyle(ice/bond/local,ComputeIceBondLocal)

#else

#ifndef LMP_COMPUTE_ICE_BOND_LOCAL_H
#define LMP_COMPUTE_ICE_BOND_LOCAL_H

#include <vector>
#include "compute.h"

namespace LAMMPS_NS {

class ComputeIceBondLocal : public Compute {
 public:
  ComputeIceBondLocal(class LAMMPS *, int &, int, char **);
  ~ComputeIceBondLocal();
  void init();
  void compute_local();
  double memory_usage();

 private:
  std::vector<int> columns;
  class BondIce *bond;
  int nmax;
  double *vector;
  double **array;
};

}

#endif
#endif

/* ERROR/WARNING messages:

E: Illegal compute ice/bond/local command: ...

Give one or more of: id1 id2 type length strain fn fs mb mt sigma tau.

E: Compute ice/bond/local requires bond_style ice

Define bond_style ice before the run that uses the compute.

*/
