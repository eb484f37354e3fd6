/* LIGGGHTS-ICE: compute ice/contacts (see compute_ice_contacts.h).

   compute ID group ice/contacts
   Global vector: 1 normal elastic energy, sum of 1/2 K^n (u^n)^2 over touching pairs (Eq. 1),
   2 tangential elastic energy, sum of 1/2 |F^s|^2 / K^s = 1/2 K^s |s|^2 with s the contact's
   tangential spring (Eqs. 2-3, the pair style's history), 3 touching pairs.
   The pair style's list holds a pair between an atom and a ghost on each of the two ranks (or
   on both sides of a periodic boundary): such pairs count one half on each. */

#include "compute_ice_contacts.h"

#include "atom.h"
#include "error.h"
#include "force.h"
#include "ice_contact_law.h"
#include "update.h"

using namespace LAMMPS_NS;

ComputeIceContacts::ComputeIceContacts(LAMMPS *lmp, int &iarg, int narg, char **arg) :
  Compute(lmp, iarg, narg, arg)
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
  law_.init(lmp, "Compute ice/contacts");
}

void ComputeIceContacts::compute_vector()
{
  invoked_vector = update->ntimestep;
  double mine[3];
  ice_contact_energy(lmp, law_, mine);
  MPI_Allreduce(mine, vector, 3, MPI_DOUBLE, MPI_SUM, world);
}
