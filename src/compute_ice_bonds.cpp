/* LIGGGHTS-ICE: compute ice/bonds (see compute_ice_bonds.h).

   Global vector: 1 intact bonds (counted from the atoms' bond lists), 2 broken, 3 created,
   4 broken fraction alpha = broken/created (seed Eq. 15), 5 tensile breaks, 6 shear breaks,
   7 intact + broken - created (0 unless a bond was lost), 8 elastic energy the broken bonds
   held when they broke [J]. */

#include "compute_ice_bonds.h"

#include "atom.h"
#include "bond_ice.h"
#include "error.h"
#include "fix_ice_bond_history.h"
#include "force.h"
#include "update.h"

using namespace LAMMPS_NS;

ComputeIceBonds::ComputeIceBonds(LAMMPS *lmp, int &iarg, int narg, char **arg) :
  Compute(lmp, iarg, narg, arg), bond(NULL)
{
  if (narg != iarg) error->all(FLERR, "Illegal compute ice/bonds command: it takes no arguments");
  vector_flag = 1;
  size_vector = 8;
  extvector = 0;
  vector = new double[size_vector];
}

ComputeIceBonds::~ComputeIceBonds()
{
  delete[] vector;
}

void ComputeIceBonds::init()
{
  bond = force->bond ? dynamic_cast<BondIce *>(force->bond) : NULL;
  if (!bond) error->all(FLERR, "Compute ice/bonds requires bond_style ice");
}

void ComputeIceBonds::compute_vector()
{
  if (!bond) init();   // as compute ice/bond/local: never called uninitialized through a null bond style
  invoked_vector = update->ntimestep;
  bigint local = 0, intact = 0;
  for (int i = 0; i < atom->nlocal; i++) local += atom->num_bond[i];
  MPI_Allreduce(&local, &intact, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  const FixIceBondHistory *h = bond->history();
  vector[0] = intact;
  vector[1] = h->broken;
  vector[2] = h->created;
  vector[3] = h->created > 0 ? double(h->broken) / double(h->created) : 0.0;
  vector[4] = h->tensile;
  vector[5] = h->shear;
  vector[6] = double(intact + h->broken - h->created);
  vector[7] = h->released;
}
