/* LIGGGHTS-ICE: the contact law of the seed's Eqs. 1-3 as the decks set it up
   (input/common/contact.in: pair gran hooke/stiffness with fix property/global kn and kt):
   its stiffnesses, and the pairs of the pair style's neighbor list within reach. Shared by
   fix check/timestep/ice and compute ice/contacts. */

#ifndef LMP_ICE_CONTACT_LAW_H
#define LMP_ICE_CONTACT_LAW_H

#include "fix_property_global.h"
#include "modify.h"
#include "neigh_list.h"

namespace LAMMPS_NS {

// fix property/global `name` ("kn" or "kt", per atom-type pair), or NULL if the deck has none
inline FixPropertyGlobal *ice_contact_stiffness(Modify *modify, int ntypes, const char *name, const char *caller)
{
  return static_cast<FixPropertyGlobal *>(
      modify->find_fix_property(name, "property/global", "peratomtypepair", ntypes, ntypes, caller, false));
}

// f(i, j, jj, rsq) for every pair (i, its jj-th neighbor j) of the neighbor list whose centres
// are closer than r_i + r_j + gap, rsq the squared distance
template <class F>
void ice_for_pairs_within(const NeighList *list, double **x, const double *radius, double gap, F f)
{
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    const int *jlist = list->firstneigh[i];
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const double dx = x[j][0] - x[i][0], dy = x[j][1] - x[i][1], dz = x[j][2] - x[i][2];
      const double reach = radius[i] + radius[j] + gap, rsq = dx * dx + dy * dy + dz * dz;
      if (rsq < reach * reach) f(i, j, jj, rsq);
    }
  }
}

}  // namespace LAMMPS_NS

#endif
