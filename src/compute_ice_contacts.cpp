/* LIGGGHTS-ICE: compute ice/contacts (see compute_ice_contacts.h).

   compute ID group ice/contacts
   Global vector: 1 normal elastic energy, sum of 1/2 K^n (u^n)^2 over touching pairs (Eq. 1),
   2 tangential elastic energy, sum of 1/2 |F^s|^2 / K^s = 1/2 K^s |s|^2 with s the contact's
   tangential spring (Eqs. 2-3, the pair style's history), 3 touching pairs.
   The pair style's list holds a pair between an atom and a ghost on each of the two ranks (or
   on both sides of a periodic boundary): such pairs count one half on each. */

#include "compute_ice_contacts.h"

#include <cmath>
#include "atom.h"
#include "error.h"
#include "fix_property_global.h"
#include "force.h"
#include "modify.h"
#include "neigh_list.h"
#include "pair_gran.h"
#include "update.h"

using namespace LAMMPS_NS;

ComputeIceContacts::ComputeIceContacts(LAMMPS *lmp, int &iarg, int narg, char **arg) :
  Compute(lmp, iarg, narg, arg), dnum_(0)
{
  if (narg != iarg) error->all(FLERR, "Illegal compute ice/contacts command: it takes no arguments");
  vector_flag = 1;
  size_vector = 3;
  extvector = 0;
  vector = new double[size_vector];
}

ComputeIceContacts::~ComputeIceContacts()
{
  delete[] vector;
}

void ComputeIceContacts::init()
{
  PairGran *pair = force->pair ? dynamic_cast<PairGran *>(force->pair) : NULL;
  if (!pair || !pair->is_history() || pair->dnum_pair() != 3)
    error->all(FLERR, "Compute ice/contacts requires the contact law of input/common/contact.in: "
               "pair_style gran model hooke/stiffness tangential history");
  dnum_ = pair->dnum();   // history values per contact: the tangential spring first
  const int n = atom->ntypes;
  Fix *fkn = modify->find_fix_property("kn", "property/global", "peratomtypepair", n, n, style, false);
  Fix *fkt = modify->find_fix_property("kt", "property/global", "peratomtypepair", n, n, style, false);
  if (!fkn || !fkt)
    error->all(FLERR, "Compute ice/contacts requires the contact stiffnesses kn and kt "
               "(fix property/global kn/kt peratomtypepair)");
  kn_.resize(n * n);
  kt_.resize(n * n);
  for (int a = 0; a < n; a++)
    for (int b = 0; b < n; b++) {
      kn_[a * n + b] = static_cast<FixPropertyGlobal *>(fkn)->compute_array(a, b) / force->nktv2p;
      kt_[a * n + b] = static_cast<FixPropertyGlobal *>(fkt)->compute_array(a, b) / force->nktv2p;
    }
}

void ComputeIceContacts::compute_vector()
{
  invoked_vector = update->ntimestep;
  const NeighList *list = force->pair->list;
  const NeighList *hist = force->pair->listgranhistory;
  double **x = atom->x;
  double *radius = atom->radius;
  int *type = atom->type;
  const int nlocal = atom->nlocal, ntypes = atom->ntypes;
  double mine[3] = {0.0, 0.0, 0.0};
  for (int ii = 0; list && ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    const int *jlist = list->firstneigh[i];
    const double *shear = hist ? hist->firstdouble[i] : NULL;
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const double dx = x[j][0] - x[i][0], dy = x[j][1] - x[i][1], dz = x[j][2] - x[i][2];
      const double reach = radius[i] + radius[j];
      const double r2 = dx * dx + dy * dy + dz * dz;
      if (r2 >= reach * reach) continue;
      const int t = (type[i] - 1) * ntypes + type[j] - 1;
      const double w = j < nlocal ? 1.0 : 0.5;
      const double un = reach - std::sqrt(r2);
      mine[0] += w * 0.5 * kn_[t] * un * un;
      if (shear) {
        const double *s = shear + dnum_ * jj;
        mine[1] += w * 0.5 * kt_[t] * (s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
      }
      mine[2] += w;
    }
  }
  MPI_Allreduce(mine, vector, 3, MPI_DOUBLE, MPI_SUM, world);
}
