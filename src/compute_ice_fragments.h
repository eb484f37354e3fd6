/* LIGGGHTS-ICE: compute ice/fragments, the ice fragments: connected components of intact
   bond_style ice bonds. Doc: docs/styles/compute_ice_fragments.md */

#ifdef COMPUTE_CLASS

ComputeStyle(ice/fragments,ComputeIceFragments)

#else

#ifndef LMP_COMPUTE_ICE_FRAGMENTS_H
#define LMP_COMPUTE_ICE_FRAGMENTS_H

#include "compute.h"

namespace LAMMPS_NS {

class ComputeIceFragments : public Compute {
 public:
  ComputeIceFragments(class LAMMPS *, int &, int, char **);
  ~ComputeIceFragments();
  void init();
  void compute_peratom();
  void compute_vector();
  int pack_comm(int, int *, double *, int, int *);
  void unpack_comm(int, int, double *);
  double memory_usage();

 private:
  int nmax;
  double *label;   // per atom: the lowest atom ID of its fragment
};

}

#endif
#endif

/* ERROR/WARNING messages:

E: Illegal compute ice/fragments command: ...

The compute takes no arguments beyond 'compute ID group ice/fragments'.

*/
