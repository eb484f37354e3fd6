/* LIGGGHTS-ICE: fix ice/servo (see fix_ice_servo.h).

   fix ID group ice/servo x|z sigma_target tau K [thickness D]

   Each step, for the servo's dimension d (x, or z of a 3D slab), sigma_dd = -W_dd / V (tension
   positive): W_dd the virial of every pair and bond force (compute pressure ... virial times the
   box volume), V = lx ly D, ly shrink-wrapped to the specimen, D the layer thickness for x (default
   the box's z length; for z the box's). The box's length in d then changes at the rate
       d(l_d)/dt / l_d = -(sigma_dd - sigma_target) / (K tau),
   i.e. a lateral stress relaxes to its target in about tau when the specimen's lateral
   stiffness is K; the atoms of the group are dilated with the box about its centre (affinely, as
   fix deform remap does). The fix's global vector: [1] sigma_dd [Pa], [2] l_d [m],
   [3] l_d / l_d0 - 1 (the lateral strain since the fix was defined). Two servos, x and z, hold
   a 3D slab at zero lateral stress in both directions. */

#include "fix_ice_servo.h"

#include <cmath>
#include <cstring>
#include <string>
#include "atom.h"
#include "compute.h"
#include "domain.h"
#include "error.h"
#include "ice_args.h"
#include "modify.h"
#include "update.h"

using namespace LAMMPS_NS;
using namespace FixConst;

namespace {
const char *const CMD = "fix ice/servo";
}

FixIceServo::FixIceServo(LAMMPS *lmp, int narg, char **arg) :
  Fix(lmp, narg, arg), thickness(0.0), sigma(0.0), id_temp(NULL), id_press(NULL), pressure(NULL)
{
  if (narg < 7)
    error->all(FLERR, "Illegal fix ice/servo command: expected 'fix ID group ice/servo x|z sigma_target tau K "
               "[thickness D]'");
  if (strcmp(arg[3], "x") != 0 && strcmp(arg[3], "z") != 0)
    error->all(FLERR, ("Illegal fix ice/servo command: the servo acts on 'x' (the periodic width of the "
                       "calibration specimen) or 'z' (a 3D slab's periodic depth), got '" + std::string(arg[3]) +
                       "'").c_str());
  dim = arg[3][0] == 'x' ? 0 : 2;
  target = ice_number(error, CMD, "sigma_target", arg[4]);
  tau = ice_number(error, CMD, "tau", arg[5]);
  modulus = ice_number(error, CMD, "K", arg[6]);
  if (tau <= 0.0 || modulus <= 0.0) error->all(FLERR, "Illegal fix ice/servo command: tau and K must be > 0");
  for (int iarg = 7; iarg < narg; iarg += 2) {
    if (strcmp(arg[iarg], "thickness") != 0) ice_unknown_keyword(error, CMD, arg[iarg], "thickness");
    ice_need_value(error, CMD, iarg, narg, arg);
    thickness = ice_number(error, CMD, "thickness", arg[iarg + 1]);
    if (thickness <= 0.0) error->all(FLERR, "Illegal fix ice/servo command: 'thickness' must be > 0");
    if (dim == 2)
      error->all(FLERR, "Illegal fix ice/servo command: 'thickness' is for the x servo of a layer; a z servo "
                 "acts on a 3D slab whose depth is the box's");
  }
  if (dim == 0 && !domain->xperiodic) error->all(FLERR, "Fix ice/servo needs a periodic x boundary (boundary p ...)");
  if (dim == 2 && (!domain->zperiodic || domain->dimension != 3))
    error->all(FLERR, "Fix ice/servo z needs a 3D slab with a periodic z boundary (boundary p m p)");
  box_change_size = 1;
  vector_flag = 1;
  size_vector = 3;
  global_freq = 1;
  extvector = 0;
  width0 = domain->prd[dim];

  // the virial: compute pressure (pair, bond and fix virial; the temperature it needs is unused)
  const std::string t = std::string(id) + "_temp", p = std::string(id) + "_press";
  id_temp = new char[t.size() + 1];
  strcpy(id_temp, t.c_str());
  id_press = new char[p.size() + 1];
  strcpy(id_press, p.c_str());
  char all[] = "all", temp[] = "temp", press[] = "pressure", virial[] = "virial";
  char *targ[3] = {id_temp, all, temp};
  modify->add_compute(3, targ);
  char *parg[5] = {id_press, all, press, id_temp, virial};
  modify->add_compute(5, parg);
}

FixIceServo::~FixIceServo()
{
  modify->delete_compute(id_press);
  modify->delete_compute(id_temp);
  delete[] id_press;
  delete[] id_temp;
}

int FixIceServo::setmask()
{
  return END_OF_STEP;
}

void FixIceServo::init()
{
  const int icompute = modify->find_compute(id_press);
  if (icompute < 0) error->all(FLERR, "Fix ice/servo: its compute pressure is gone (uncompute?)");
  pressure = modify->compute[icompute];
}

void FixIceServo::setup(int)
{
  sigma = normal_stress();
  pressure->addstep(update->ntimestep + 1);
}

void FixIceServo::end_of_step()
{
  sigma = normal_stress();
  dilate(1.0 - update->dt * (sigma - target) / (modulus * tau));
  pressure->addstep(update->ntimestep + 1);
}

// sigma_dd of the specimen, tension positive: -W_dd / (lx ly D)
double FixIceServo::normal_stress()
{
  if (pressure->invoked_vector != update->ntimestep) pressure->compute_vector();
  const double D = thickness > 0.0 ? thickness : domain->zprd;
  return -pressure->vector[dim] * domain->zprd / D;   // P_dd = W_dd / (lx ly lz)
}

// the box's length in d times factor, the group's coordinate d dilated about the box centre
void FixIceServo::dilate(double factor)
{
  double **x = atom->x;
  const int *mask = atom->mask, nlocal = atom->nlocal;
  const double centre = 0.5 * (domain->boxlo[dim] + domain->boxhi[dim]);
  for (int i = 0; i < nlocal; i++)
    if (mask[i] & groupbit) x[i][dim] = centre + factor * (x[i][dim] - centre);
  const double half = 0.5 * factor * domain->prd[dim];
  domain->boxlo[dim] = centre - half;
  domain->boxhi[dim] = centre + half;
  domain->set_global_box();
  domain->set_local_box();
}

double FixIceServo::compute_vector(int n)
{
  if (n == 0) return sigma;
  if (n == 1) return domain->prd[dim];
  return domain->prd[dim] / width0 - 1.0;
}
