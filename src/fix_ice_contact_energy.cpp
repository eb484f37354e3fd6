/* LIGGGHTS-ICE: fix ice/contact/energy (see fix_ice_contact_energy.h).

   fix ID group ice/contact/energy
   The work W_c of the contact forces and torques on the atoms, trapezoidal in time as velocity
   Verlet moves them: over the step from n to n + 1, 1/2 dt (F^n + F^{n+1}) . v^{n+1/2} (and
   the torques with the spins), v^{n+1/2} the velocities at the force evaluation, which moved
   the atoms by dt v^{n+1/2}. The contacts' energy ledger then gives what they dissipated:
   D = -W_c - (U_c - U_c0), U_c their elastic energy (compute ice/contacts), U_c0 when the fix
   started: Coulomb slip (Eq. 3's limit), the tangential springs of contacts that part, and any
   damping. The contact forces are those of the contact law from the pair style's state:
   F^n = K^n u^n e along e = (x_i - x_j)/d, F^s = -K^s s (the spring after this step's slip),
   torques -c_i e x F^s on i and -c_j e x F^s on j, c = r - u^n/2 (the engine's contact radius).
   Global vector: 1 W_c, 2 D, 3 U_c. */

#include "fix_ice_contact_energy.h"

#include <cmath>
#include <cstring>
#include "atom.h"
#include "comm.h"
#include "error.h"
#include "ice_restart_section.h"
#include "memory.h"
#include "update.h"

using namespace LAMMPS_NS;
using namespace FixConst;

FixIceContactEnergy::FixIceContactEnergy(LAMMPS *lmp, int narg, char **arg) :
  Fix(lmp, narg, arg), work_(0.0), stored0_(0.0), prev_(NULL), moved_(NULL), last_(-1)
{
  if (narg != 3) error->all(FLERR, "Illegal fix ice/contact/energy command: it takes no arguments");
  vector_flag = 1;
  size_vector = 3;
  global_freq = 1;
  extvector = 1;
  restart_global = 1;
  stored0_ = NAN;   // taken at the first setup (or read from a restart file)
  grow_arrays(atom->nmax);
  atom->add_callback(0);
  for (int i = 0; i < atom->nlocal; i++) set_arrays(i);
}

FixIceContactEnergy::~FixIceContactEnergy()
{
  atom->delete_callback(id, 0);
  memory->destroy(prev_);
  memory->destroy(moved_);
}

int FixIceContactEnergy::setmask()
{
  return PRE_FORCE | POST_FORCE;
}

void FixIceContactEnergy::init()
{
  law_.init(lmp, "Fix ice/contact/energy");
}

// The contact force and torque on each local atom, and this rank's share of U_c.
void FixIceContactEnergy::contact_forces(double **out, double &stored)
{
  const int nlocal = atom->nlocal;
  double **x = atom->x, *radius = atom->radius;
  for (int i = 0; i < nlocal; i++)
    for (int k = 0; k < 6; k++) out[i][k] = 0.0;
  stored = 0.0;
  ice_for_contacts(lmp, law_, [&](int i, int j, int t, double un, double d, const double *s) {
    double e[3], fs[3] = {0.0, 0.0, 0.0};
    for (int k = 0; k < 3; k++) e[k] = (x[i][k] - x[j][k]) / d;
    if (s)
      for (int k = 0; k < 3; k++) fs[k] = -law_.kt[t] * s[k];
    const double fn = law_.kn[t] * un;
    const double exf[3] = {e[1] * fs[2] - e[2] * fs[1], e[2] * fs[0] - e[0] * fs[2], e[0] * fs[1] - e[1] * fs[0]};
    const double ci = radius[i] - 0.5 * un, cj = radius[j] - 0.5 * un;
    for (int k = 0; k < 3; k++) {
      out[i][k] += fn * e[k] + fs[k];
      out[i][3 + k] -= ci * exf[k];
      if (j < nlocal) {
        out[j][k] -= fn * e[k] + fs[k];
        out[j][3 + k] -= cj * exf[k];
      }
    }
    const double w = j < nlocal ? 1.0 : 0.5;
    stored += w * (0.5 * law_.kn[t] * un * un +
                   (s ? 0.5 * law_.kt[t] * (s[0] * s[0] + s[1] * s[1] + s[2] * s[2]) : 0.0));
  });
}

double FixIceContactEnergy::stored_now()
{
  double mine, all;
  contact_forces(prev_, mine);
  MPI_Allreduce(&mine, &all, 1, MPI_DOUBLE, MPI_SUM, world);
  return all;
}

// The forces at the run's start (the contacts' state is the pair style's, as after the last
// step or a restart): the first half of the first step's trapezoid.
void FixIceContactEnergy::setup(int)
{
  const double u = stored_now();
  if (std::isnan(stored0_)) stored0_ = u;
  last_ = update->ntimestep;
}

// v^{n+1/2}, before any fix changes the velocities after the forces
void FixIceContactEnergy::pre_force(int)
{
  double **v = atom->v, **omega = atom->omega;
  for (int i = 0; i < atom->nlocal; i++)
    for (int k = 0; k < 3; k++) {
      moved_[i][k] = v[i][k];
      moved_[i][3 + k] = omega[i][k];
    }
}

void FixIceContactEnergy::post_force(int)
{
  const int nlocal = atom->nlocal;
  const double half_dt = 0.5 * update->dt;
  double dw = 0.0, stored;
  for (int i = 0; i < nlocal; i++)   // F^n . v^{n+1/2}
    for (int k = 0; k < 6; k++) dw += prev_[i][k] * moved_[i][k];
  contact_forces(prev_, stored);
  for (int i = 0; i < nlocal; i++)   // F^{n+1} . v^{n+1/2}
    for (int k = 0; k < 6; k++) dw += prev_[i][k] * moved_[i][k];
  work_ += half_dt * dw;
  last_ = update->ntimestep;
}

double FixIceContactEnergy::compute_vector(int n)
{
  double mine[2] = {work_, 0.0}, all[2];
  if (n > 0) contact_forces(moved_, mine[1]);   // moved_ is free between steps
  MPI_Allreduce(mine, all, 2, MPI_DOUBLE, MPI_SUM, world);
  if (n == 0) return all[0];
  if (n == 1) return -all[0] - (all[1] - stored0_);
  return all[1];
}

// {W_c, U_c0} in a section with length and checksum (ice_restart_section.h)
void FixIceContactEnergy::write_restart(FILE *fp)
{
  double mine = work_, all = 0.0;
  MPI_Allreduce(&mine, &all, 1, MPI_DOUBLE, MPI_SUM, world);
  double list[2] = {all, stored0_};
  if (comm->me == 0) ice_restart_write(fp, list, 2);
}

void FixIceContactEnergy::restart(char *buf)
{
  const double *list = ice_restart_read(buf, 2, "Fix ice/contact/energy", id, error);
  work_ = comm->me == 0 ? list[0] : 0.0;   // summed over the ranks when asked for
  stored0_ = list[1];
}

void FixIceContactEnergy::grow_arrays(int nmax)
{
  memory->grow(prev_, nmax, 6, "ice/contact/energy:prev");
  memory->grow(moved_, nmax, 6, "ice/contact/energy:moved");
}

void FixIceContactEnergy::copy_arrays(int i, int j, int)
{
  memcpy(prev_[j], prev_[i], 6 * sizeof(double));
}

void FixIceContactEnergy::set_arrays(int i)
{
  for (int k = 0; k < 6; k++) prev_[i][k] = moved_[i][k] = 0.0;
}

int FixIceContactEnergy::pack_exchange(int i, double *buf)
{
  memcpy(buf, prev_[i], 6 * sizeof(double));
  return 6;
}

int FixIceContactEnergy::unpack_exchange(int nlocal, double *buf)
{
  memcpy(prev_[nlocal], buf, 6 * sizeof(double));
  return 6;
}

double FixIceContactEnergy::memory_usage()
{
  return 12.0 * atom->nmax * sizeof(double);
}
