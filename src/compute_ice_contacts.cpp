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
#include "force.h"
#include "ice_contact_law.h"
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
  FixPropertyGlobal *fkn = ice_contact_stiffness(modify, n, "kn", style);
  FixPropertyGlobal *fkt = ice_contact_stiffness(modify, n, "kt", style);
  if (!fkn || !fkt)
    error->all(FLERR, "Compute ice/contacts requires the contact stiffnesses kn and kt "
               "(fix property/global kn/kt peratomtypepair)");
  kn_.resize(n * n);
  kt_.resize(n * n);
  for (int a = 0; a < n; a++)
    for (int b = 0; b < n; b++) {
      kn_[a * n + b] = fkn->compute_array(a, b) / force->nktv2p;
      kt_[a * n + b] = fkt->compute_array(a, b) / force->nktv2p;
    }
}

void ComputeIceContacts::compute_vector()
{
  invoked_vector = update->ntimestep;
  const NeighList *list = force->pair->list;
  const NeighList *hist = force->pair->listgranhistory;
  int *type = atom->type;
  const int nlocal = atom->nlocal, ntypes = atom->ntypes;
  double mine[3] = {0.0, 0.0, 0.0};
  if (list)
    ice_for_pairs_within(list, atom->x, atom->radius, 0.0, [&](int i, int j, int jj, double rsq) {
      const int t = (type[i] - 1) * ntypes + type[j] - 1;
      const double w = j < nlocal ? 1.0 : 0.5;
      const double un = atom->radius[i] + atom->radius[j] - std::sqrt(rsq);
      mine[0] += w * 0.5 * kn_[t] * un * un;
      if (hist) {
        const double *s = hist->firstdouble[i] + dnum_ * jj;
        mine[1] += w * 0.5 * kt_[t] * (s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
      }
      mine[2] += w;
    });
  MPI_Allreduce(mine, vector, 3, MPI_DOUBLE, MPI_SUM, world);
}
