/* LIGGGHTS-ICE: the contact law of the seed's Eqs. 1-3 as the decks set it up
   (input/common/contact.in: pair_style gran/ice, or pair gran hooke/stiffness, with fix
   property/global kn and kt):
   its stiffnesses, the pairs of the pair style's neighbor list within reach, and the touching
   contacts with their springs. Shared by fix check/timestep/ice, compute ice/contacts and fix
   ice/contact/energy. */

#ifndef LMP_ICE_CONTACT_LAW_H
#define LMP_ICE_CONTACT_LAW_H

#include <cmath>
#include <vector>
#include "atom.h"
#include "error.h"
#include "fix_property_global.h"
#include "force.h"
#include "modify.h"
#include "neigh_list.h"
#include "pair_gran.h"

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

// The contact law's stiffnesses K^n, K^s per type pair, index (itype - 1) ntypes + jtype - 1,
// and the number of history values per contact (the tangential spring first), or stop naming
// what the caller (a style) needs.
struct IceContactLaw {
  std::vector<double> kn, kt;
  int dnum;
  void init(LAMMPS *lmp, const char *caller)
  {
    Force *force = lmp->force;
    Error *error = lmp->error;
    PairGran *pair = force->pair ? dynamic_cast<PairGran *>(force->pair) : NULL;
    if (!pair || !pair->is_history() || pair->dnum_pair() != 3) {
      const std::string msg = std::string(caller) + " requires the contact law of input/common/contact.in: "
                              "pair_style gran/ice (or gran model hooke/stiffness tangential history)";
      error->all(FLERR, msg.c_str());
    }
    dnum = pair->dnum();
    const int n = lmp->atom->ntypes;
    FixPropertyGlobal *fkn = ice_contact_stiffness(lmp->modify, n, "kn", caller);
    FixPropertyGlobal *fkt = ice_contact_stiffness(lmp->modify, n, "kt", caller);
    if (!fkn || !fkt) {
      const std::string msg = std::string(caller) + " requires the contact stiffnesses kn and kt "
                              "(fix property/global kn/kt peratomtypepair)";
      error->all(FLERR, msg.c_str());
    }
    kn.resize(n * n);
    kt.resize(n * n);
    for (int a = 0; a < n; a++)
      for (int b = 0; b < n; b++) {
        kn[a * n + b] = fkn->compute_array(a, b) / force->nktv2p;
        kt[a * n + b] = fkt->compute_array(a, b) / force->nktv2p;
      }
  }
};

// This rank's share of the elastic energy stored in the touching contacts of the pair style's
// list: out[0] the normal springs, sum of 1/2 K^n (u^n)^2 with u^n = r_i + r_j - d (Eq. 1),
// out[1] the tangential ones, 1/2 K^s |s|^2 with s the contact's spring (Eqs. 2-3, the pair
// style's history), out[2] the touching pairs. With newton off a pair of an atom and a ghost is
// held on both ranks (or both sides of a periodic boundary): it counts one half on each.
inline void ice_contact_energy(LAMMPS *lmp, const IceContactLaw &law, double out[3])
{
  out[0] = out[1] = out[2] = 0.0;
  const NeighList *list = lmp->force->pair->list;
  const NeighList *hist = lmp->force->pair->listgranhistory;
  if (!list) return;
  const int *type = lmp->atom->type, ntypes = lmp->atom->ntypes, nlocal = lmp->atom->nlocal;
  const double *radius = lmp->atom->radius;
  ice_for_pairs_within(list, lmp->atom->x, radius, 0.0, [&](int i, int j, int jj, double rsq) {
    const int t = (type[i] - 1) * ntypes + type[j] - 1;
    const double w = j < nlocal ? 1.0 : 0.5;
    const double un = radius[i] + radius[j] - std::sqrt(rsq);
    out[0] += w * 0.5 * law.kn[t] * un * un;
    if (hist) {
      const double *s = hist->firstdouble[i] + law.dnum * jj;
      out[1] += w * 0.5 * law.kt[t] * (s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
    }
    out[2] += w;
  });
}

}  // namespace LAMMPS_NS

#endif
