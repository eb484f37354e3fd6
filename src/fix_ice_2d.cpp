/* LIGGGHTS-ICE: fix ice/2d (see fix_ice_2d.h).

   fix ID group ice/2d
   after the forces of every step, zeroes v_z, f_z, omega_x, omega_y, torque_x and torque_y of
   the group, so a single layer of spheres (with 3D masses and inertias) moves in the x-y plane.
   Stock fix enforce2d needs 'dimension 2', which gives the spheres disc masses. */

#include "fix_ice_2d.h"

#include "atom.h"
#include "error.h"

using namespace LAMMPS_NS;
using namespace FixConst;

FixIce2D::FixIce2D(LAMMPS *lmp, int narg, char **arg) : Fix(lmp, narg, arg)
{
  if (narg != 3) error->all(FLERR, "Illegal fix ice/2d command: it takes no arguments");
}

int FixIce2D::setmask()
{
  return POST_FORCE;
}

void FixIce2D::init()
{
  if (!atom->omega_flag || !atom->torque_flag)
    error->all(FLERR, "Fix ice/2d needs atoms with omega and torque (atom_style hybrid granular molecular)");
}

void FixIce2D::setup(int vflag)
{
  post_force(vflag);
}

void FixIce2D::post_force(int)
{
  double **v = atom->v, **f = atom->f, **omega = atom->omega, **torque = atom->torque;
  int *mask = atom->mask;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    v[i][2] = f[i][2] = 0.0;
    omega[i][0] = omega[i][1] = 0.0;
    torque[i][0] = torque[i][1] = 0.0;
  }
}
