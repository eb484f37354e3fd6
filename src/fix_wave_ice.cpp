/* LIGGGHTS-ICE: fix wave/ice (see fix_wave_ice.h).

   fix ID group wave/ice A2 k2 omega [ramp T] [phase P]
   Seed Sec. IV: every particle of the group moves vertically with
     v_y = A2 omega sin(k2 x_i - omega t)          (the transmitted wave, u = A2 cos(k2 x - omega t))
   after a preparation of duration T (default 0) in which the floe is deformed slowly to
   u(x) = A2 cos(k2 x): v_y = A2 cos(k2 x_i) dr/dt, r = (1 - cos(pi s/T))/2, s the time since
   the fix started. x motion and rotations stay free; f_y of the group is zeroed so that the
   integrator does not alter the imposed v_y. The velocity of the coming half step is set at
   setup and at the end of each step, after the integrator's final half step whichever fix
   comes first, so y advances by dt times the velocity at the half step (the midpoint rule).
   Global scalar: the wave time t (negative during the ramp); vector: [t, tau = 2 t/(2 pi/omega)]. */

#include "fix_wave_ice.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include "atom.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "ice_args.h"
#include "update.h"

using namespace LAMMPS_NS;
using namespace FixConst;

FixWaveIce::FixWaveIce(LAMMPS *lmp, int narg, char **arg) :
  Fix(lmp, narg, arg), ramp(0.0), phase0(0.0), origin(update->ntimestep)
{
  if (narg < 6) error->all(FLERR, "Illegal fix wave/ice command: expected 'fix ID group wave/ice A2 k2 omega [ramp T] [phase P]'");
  amplitude = force->numeric(FLERR, arg[3]);
  k = force->numeric(FLERR, arg[4]);
  omega = force->numeric(FLERR, arg[5]);
  if (k <= 0.0 || omega <= 0.0) error->all(FLERR, "Illegal fix wave/ice command: k2 and omega must be > 0");
  for (int iarg = 6; iarg < narg; iarg += 2) {
    ice_need_value(error, "fix wave/ice", iarg, narg, arg);
    if (strcmp(arg[iarg], "ramp") == 0) {
      ramp = force->numeric(FLERR, arg[iarg + 1]);
      if (ramp < 0.0) error->all(FLERR, "Illegal fix wave/ice command: 'ramp' must be >= 0");
    } else if (strcmp(arg[iarg], "phase") == 0) {
      phase0 = force->numeric(FLERR, arg[iarg + 1]);
    } else {
      ice_unknown_keyword(error, "fix wave/ice", arg[iarg], "ramp, phase");
    }
  }
  restart_global = 1;
  scalar_flag = 1;
  vector_flag = 1;
  size_vector = 2;
  global_freq = 1;
  extscalar = extvector = 0;
  time_integrate = 0;   // sets v_y only; the integrator (fix nve/sphere) moves the atoms
}

int FixWaveIce::setmask()
{
  return POST_FORCE | FINAL_INTEGRATE;
}

void FixWaveIce::init()
{
  if (!atom->rmass_flag && !atom->mass) error->all(FLERR, "Fix wave/ice needs atoms with mass");
}

double FixWaveIce::wave_time(bigint step) const
{
  return (step - origin) * update->dt - ramp;
}

// v_y of the group at wave time t: one trigonometric function per particle, the time factors
// once per call
void FixWaveIce::impose(double t)
{
  double **x = atom->x, **v = atom->v;
  int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  if (t < 0.0) {   // the ramp: u = A2 cos(k x) r(s), s = t + ramp in [0, ramp)
    const double rate = amplitude * 0.5 * M_PI / ramp * std::sin(M_PI * (t + ramp) / ramp);
    for (int i = 0; i < nlocal; i++)
      if (mask[i] & groupbit) v[i][1] = rate * std::cos(k * x[i][0] + phase0);
    return;
  }
  const double speed = amplitude * omega, shift = phase0 - omega * t;
  for (int i = 0; i < nlocal; i++)
    if (mask[i] & groupbit) v[i][1] = speed * std::sin(k * x[i][0] + shift);
}

void FixWaveIce::setup(int)
{
  post_force(0);
  impose(wave_time(update->ntimestep) + 0.5 * update->dt);
}

void FixWaveIce::post_force(int)
{
  double **f = atom->f;
  int *mask = atom->mask;
  for (int i = 0; i < atom->nlocal; i++)
    if (mask[i] & groupbit) f[i][1] = 0.0;
}

void FixWaveIce::final_integrate()
{
  impose(wave_time(update->ntimestep) + 0.5 * update->dt);   // ready for the next step
}

double FixWaveIce::compute_scalar()
{
  return wave_time(update->ntimestep);
}

double FixWaveIce::compute_vector(int n)
{
  const double t = wave_time(update->ntimestep);
  return n == 0 ? t : 2.0 * t * omega / (2.0 * M_PI);
}

void FixWaveIce::write_restart(FILE *fp)
{
  double list[1] = {double(origin)};
  if (comm->me == 0) {
    int size = sizeof(list);
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(list, sizeof(double), 1, fp);
  }
}

void FixWaveIce::restart(char *buf)
{
  origin = bigint(((double *) buf)[0]);
}
