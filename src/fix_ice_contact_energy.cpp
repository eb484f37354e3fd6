/* LIGGGHTS-ICE: fix ice/contact/energy (see fix_ice_contact_energy.h).

   fix ID group ice/contact/energy
   The work W_c of the contact forces and torques on the atoms, trapezoidal in time as velocity
   Verlet moves them: over the step from n to n + 1, 1/2 dt (F^n + F^{n+1}) . v^{n+1/2} (and
   the torques with the spins), v^{n+1/2} the velocities at the force evaluation, which moved
   the atoms by dt v^{n+1/2}. The contact forces are the pair style's own, on the atoms where
   bond_style ice's compute starts (it calls tally() there: the engine has cleared the forces
   before the pair style and adds the bonds' after it, and no fix has changed the velocities
   since they moved the atoms). The contacts' energy ledger then gives what they dissipated: D = -W_c - (U_c - U_c0), U_c their elastic
   energy (as compute ice/contacts), U_c0 when the fix started: Coulomb slip (Eq. 3's limit),
   the tangential springs of contacts that part, and any damping.
   Global vector: 1 W_c, 2 D, 3 U_c. */

#include "fix_ice_contact_energy.h"

#include <cmath>
#include <cstring>
#include "atom.h"
#include "bond_ice.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "ice_restart_section.h"
#include "memory.h"
#include "pair_gran_ice.h"
#include "update.h"

using namespace LAMMPS_NS;
using namespace FixConst;

FixIceContactEnergy::FixIceContactEnergy(LAMMPS *lmp, int narg, char **arg) :
  Fix(lmp, narg, arg), bond_(NULL), work_(0.0), stored0_(NAN), prev_(NULL), width_(6)
{
  if (narg != 3) error->all(FLERR, "Illegal fix ice/contact/energy command: it takes no arguments");
  vector_flag = 1;
  size_vector = 3;
  global_freq = 1;
  extvector = 1;
  restart_global = 1;   // stored0_: taken at the first setup, or read from a restart file
  grow_arrays(atom->nmax);
  atom->add_callback(0);
  for (int i = 0; i < atom->nlocal; i++) set_arrays(i);
}

FixIceContactEnergy::~FixIceContactEnergy()
{
  atom->delete_callback(id, 0);
  memory->destroy(prev_);
  if (bond_ && force->bond == bond_) bond_->tally_contacts_with(NULL);
}

int FixIceContactEnergy::setmask()
{
  return 0;   // bond_style ice calls tally() at each force evaluation
}

void FixIceContactEnergy::init()
{
  law_.init(lmp, "Fix ice/contact/energy");
  bond_ = force->bond ? dynamic_cast<BondIce *>(force->bond) : NULL;
  if (!bond_) error->all(FLERR, "Fix ice/contact/energy requires bond_style ice (which hands it the contact forces)");
  bond_->tally_contacts_with(this);
  // A layer's contacts (pair_style gran/ice plane yes) give f_z = 0 and no torques about x and y,
  // so only f_x, f_y and torque_z do work: 3 values a step per atom. The forces kept need not
  // survive a change of width, since every run's setup evaluates the forces and keeps them
  // before any work is added (tally() with setupflag).
  PairGranIce *pair = force->pair ? dynamic_cast<PairGranIce *>(force->pair) : NULL;
  const int width = pair && pair->plane() ? 3 : 6;
  if (width != width_) {
    memory->destroy(prev_);   // (the engine's destroy leaves the pointer as it was)
    prev_ = NULL;
    width_ = width;
    grow_arrays(atom->nmax);
    for (int i = 0; i < atom->nlocal; i++) set_arrays(i);
  }
}

// The contacts' elastic energy (as compute ice/contacts), all ranks.
double FixIceContactEnergy::stored_now()
{
  double parts[3], all = 0.0;
  ice_contact_energy(lmp, law_, parts);
  const double mine = parts[0] + parts[1];
  MPI_Allreduce(&mine, &all, 1, MPI_DOUBLE, MPI_SUM, world);
  return all;
}

// The run's setup: U_c0 if the fix is new (the setup's force evaluation has called tally(),
// which keeps its forces for the first step's trapezoid and adds no work).
void FixIceContactEnergy::setup(int)
{
  if (std::isnan(stored0_)) stored0_ = stored_now();
}

// At each force evaluation: the step's work 1/2 dt (F^n + F^{n+1}) . v^{n+1/2}, with the torques.
void FixIceContactEnergy::tally()
{
  if (atom->nlocal == 0) return;
  // the engine's per-atom arrays are contiguous: f[i] = f[0] + 3 i (prev_: width_ i)
  const double *f = atom->f[0], *torque = atom->torque[0], *v = atom->v[0], *omega = atom->omega[0];
  double *p = prev_[0], dw = 0.0;
  if (width_ == 3)   // a layer: the terms the general loop adds as exact zeros left out (the same sum)
    for (int i = 0; i < atom->nlocal; i++, p += 3, f += 3, torque += 3, v += 3, omega += 3) {
      dw += (p[0] + f[0]) * v[0];
      dw += (p[1] + f[1]) * v[1];
      dw += (p[2] + torque[2]) * omega[2];
      p[0] = f[0];
      p[1] = f[1];
      p[2] = torque[2];
    }
  else
    for (int i = 0; i < atom->nlocal; i++, p += 6, f += 3, torque += 3, v += 3, omega += 3)
      for (int k = 0; k < 3; k++) {
        dw += (p[k] + f[k]) * v[k] + (p[3 + k] + torque[k]) * omega[k];
        p[k] = f[k];
        p[3 + k] = torque[k];
      }
  if (!update->setupflag) work_ += 0.5 * update->dt * dw;
}

double FixIceContactEnergy::compute_vector(int n)
{
  double work = 0.0;
  MPI_Allreduce(&work_, &work, 1, MPI_DOUBLE, MPI_SUM, world);
  if (n == 0) return work;
  const double stored = stored_now();
  return n == 1 ? -work - (stored - stored0_) : stored;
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
  memory->grow(prev_, nmax, width_, "ice/contact/energy:prev");
}

void FixIceContactEnergy::copy_arrays(int i, int j, int)
{
  memcpy(prev_[j], prev_[i], width_ * sizeof(double));
}

void FixIceContactEnergy::set_arrays(int i)
{
  for (int k = 0; k < width_; k++) prev_[i][k] = 0.0;
}

int FixIceContactEnergy::pack_exchange(int i, double *buf)
{
  memcpy(buf, prev_[i], width_ * sizeof(double));
  return width_;
}

int FixIceContactEnergy::unpack_exchange(int nlocal, double *buf)
{
  memcpy(prev_[nlocal], buf, width_ * sizeof(double));
  return width_;
}

double FixIceContactEnergy::memory_usage()
{
  return (double) width_ * atom->nmax * sizeof(double);
}
