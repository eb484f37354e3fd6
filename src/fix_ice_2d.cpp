/* LIGGGHTS-ICE: fix ice/2d (see fix_ice_2d.h).
   fix ID group ice/2d [integrate yes|no]
   after the forces of every step, zeroes v_z, f_z, omega_x, omega_y, torque_x and torque_y of
   the group, so a single layer of spheres (with 3D masses and inertias) moves in the x-y plane.
   Stock fix enforce2d needs 'dimension 2', which gives the spheres disc masses.
   integrate yes: the fix is also the group's integrator, in place of fix nve/sphere: the same
   velocity Verlet, term by term, for x, y, v_x, v_y and omega_z only (the other components stay
   zero, x_z fixed), and the zeroing done in its final half step, one pass over the atoms
   fewer. */

#include "fix_ice_2d.h"

#include <cstdio>
#include <cstring>
#include "atom.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "modify.h"
#include "update.h"

using namespace LAMMPS_NS;
using namespace FixConst;

static const double INERTIA = 0.4;   // a sphere's moment of inertia / (m r^2), as fix nve/sphere

FixIce2D::FixIce2D(LAMMPS *lmp, int narg, char **arg) : Fix(lmp, narg, arg), integrate(false), dtv(0.0), dtf(0.0)
{
  if (narg != 3 && narg != 5)
    error->all(FLERR, "Illegal fix ice/2d command: 'fix ID group ice/2d [integrate yes|no]'");
  if (narg == 5) {
    if (strcmp(arg[3], "integrate") != 0) {
      char str[160];
      snprintf(str, sizeof(str), "Illegal fix ice/2d command: unknown keyword '%s' (allowed: integrate)", arg[3]);
      error->all(FLERR, str);
    }
    if (strcmp(arg[4], "yes") && strcmp(arg[4], "no")) {
      char str[160];
      snprintf(str, sizeof(str), "Illegal fix ice/2d command: 'integrate' must be yes or no, not '%s'", arg[4]);
      error->all(FLERR, str);
    }
    integrate = strcmp(arg[4], "yes") == 0;
  }
  time_integrate = integrate ? 1 : 0;
}

int FixIce2D::setmask()
{
  return integrate ? INITIAL_INTEGRATE | FINAL_INTEGRATE : POST_FORCE;
}

void FixIce2D::init()
{
  if (!atom->omega_flag || !atom->torque_flag)
    error->all(FLERR, "Fix ice/2d needs atoms with omega and torque (atom_style hybrid granular molecular)");
  if (!integrate) return;
  if (domain->dimension != 3)
    error->all(FLERR, "Fix ice/2d integrate yes: it integrates spheres (3D masses and inertias), so it needs "
               "dimension 3");
  if (!atom->radius_flag || !atom->rmass_flag)
    error->all(FLERR, "Fix ice/2d integrate yes needs atoms with radius and per-atom mass (atom_style granular)");
  reset_dt();
  check_single_integrator();
}

void FixIce2D::reset_dt()
{
  dtv = update->dt;
  dtf = 0.5 * update->dt * force->ftm2v;
}

// no other fix may move the atoms this one integrates
void FixIce2D::check_single_integrator()
{
  int *mask = atom->mask;
  for (int k = 0; k < modify->nfix; k++) {
    Fix *other = modify->fix[k];
    if (other == this || !other->time_integrate) continue;
    int both = 0, all;
    for (int i = 0; i < atom->nlocal && !both; i++) both = (mask[i] & groupbit) && (mask[i] & other->groupbit);
    MPI_Allreduce(&both, &all, 1, MPI_INT, MPI_MAX, world);
    if (all) {
      char str[256];
      snprintf(str, sizeof(str), "Fix ice/2d integrate yes: fix %s (%s) also integrates atoms of group %s; "
               "remove it (fix ice/2d is then their integrator)", other->id, other->style, group->names[igroup]);
      error->all(FLERR, str);
    }
  }
}

void FixIce2D::setup(int)
{
  zero_out_of_plane();
}

void FixIce2D::post_force(int)
{
  zero_out_of_plane();
}

// atom i's velocity, force, spin and torque components out of the plane set to 0
static inline void zero_atom_out_of_plane(int i, double **v, double **f, double **omega, double **torque)
{
  v[i][2] = f[i][2] = 0.0;
  omega[i][0] = omega[i][1] = 0.0;
  torque[i][0] = torque[i][1] = 0.0;
}

void FixIce2D::zero_out_of_plane()
{
  int *mask = atom->mask;
  for (int i = 0; i < atom->nlocal; i++)
    if (mask[i] & groupbit) zero_atom_out_of_plane(i, atom->v, atom->f, atom->omega, atom->torque);
}

// for each atom of the group: v_x, v_y and omega_z by half a step of its force and torque, as
// fix nve/sphere, then then(i)
template <class Then>
static void half_kick_group(Atom *atom, int groupbit, double dtf, Then then)
{
  double **v = atom->v, **f = atom->f, **omega = atom->omega, **torque = atom->torque;
  const double *radius = atom->radius, *rmass = atom->rmass;
  const int *mask = atom->mask;
  const double dtfrotate = dtf / INERTIA;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double dtfm = dtf / rmass[i];
    v[i][0] += dtfm * f[i][0];
    v[i][1] += dtfm * f[i][1];
    omega[i][2] += dtfrotate / (radius[i] * radius[i] * rmass[i]) * torque[i][2];
    then(i);
  }
}

// fix nve/sphere's first half step and drift, in the plane
void FixIce2D::initial_integrate(int)
{
  double **x = atom->x, **v = atom->v;
  half_kick_group(atom, groupbit, dtf, [&](int i) {
    x[i][0] += dtv * v[i][0];
    x[i][1] += dtv * v[i][1];
  });
}

// its second half step, with the out-of-plane components zeroed
void FixIce2D::final_integrate()
{
  double **v = atom->v, **f = atom->f, **omega = atom->omega, **torque = atom->torque;
  half_kick_group(atom, groupbit, dtf, [&](int i) { zero_atom_out_of_plane(i, v, f, omega, torque); });
}
