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
   Global scalar: the wave time t (negative during the ramp); vector: [t, tau = 2 t/(2 pi/omega),
   W], W the work the imposed motion has done on the group since the fix started: at each
   imposition sum_i 1/2 m_i (v_new^2 - v_old^2) - f_y,i (v_old + v_new)/2 dt, the kinetic energy
   it sets less the work of the forces it cancels (trapezoidal in time), so that kinetic +
   elastic energy - W + energy released by broken bonds stays constant but for friction and the
   integration error (the wave deck's energy balance). */

#include "fix_wave_ice.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <cstring>
#include "atom.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "ice_args.h"
#include "ice_restart_section.h"
#include "ice_wave_phase.h"
#include "memory.h"
#include "update.h"

using namespace LAMMPS_NS;
using namespace FixConst;

FixWaveIce::FixWaveIce(LAMMPS *lmp, int narg, char **arg) :
  Fix(lmp, narg, arg), ramp(0.0), phase0(0.0), origin(update->ntimestep), work(0.0),
  work_ahead(0.0), phase_(NULL), last_imposed(-1)
{
  if (narg < 6) error->all(FLERR, "Illegal fix wave/ice command: expected 'fix ID group wave/ice A2 k2 omega [ramp T] [phase P]'");
  amplitude = ice_number(error, "fix wave/ice", "A2", arg[3]);
  k = ice_number(error, "fix wave/ice", "k2", arg[4]);
  omega = ice_number(error, "fix wave/ice", "omega", arg[5]);
  if (k <= 0.0 || omega <= 0.0) error->all(FLERR, "Illegal fix wave/ice command: k2 and omega must be > 0");
  for (int iarg = 6; iarg < narg; iarg += 2) {
    ice_need_value(error, "fix wave/ice", iarg, narg, arg);
    if (strcmp(arg[iarg], "ramp") == 0) {
      ramp = ice_number(error, "fix wave/ice", "ramp", arg[iarg + 1]);
      if (ramp < 0.0) error->all(FLERR, "Illegal fix wave/ice command: 'ramp' must be >= 0");
    } else if (strcmp(arg[iarg], "phase") == 0) {
      phase0 = ice_number(error, "fix wave/ice", "phase", arg[iarg + 1]);
    } else {
      ice_unknown_keyword(error, "fix wave/ice", arg[iarg], "ramp, phase");
    }
  }
  restart_global = 1;
  scalar_flag = 1;
  vector_flag = 1;
  size_vector = 3;
  global_freq = 1;
  extscalar = extvector = 0;
  time_integrate = 0;   // sets v_y only; the integrator (fix nve/sphere) moves the atoms
  restart_peratom = 1;
  create_attribute = 1;   // atoms created later get no phase (set_arrays)
  grow_arrays(atom->nmax);
  atom->add_callback(0);
  atom->add_callback(1);
  for (int i = 0; i < atom->nlocal; i++) set_arrays(i);
}

FixWaveIce::~FixWaveIce()
{
  atom->delete_callback(id, 0);
  atom->delete_callback(id, 1);
  memory->destroy(phase_);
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

// v_y of the group at wave time t, a trig(phi), phi = k x + b, the time factors once per call;
// sin and cos of each particle's phase are turned from its last imposition's
// (IceWavePhase::advance) and evaluated anew at every ANCHOR_EVERY-th step since the fix started,
// for an atom without a last phase and where the phase jumped by more than MAX_STEP; the work of
// the imposition (see the header) with the cancelled f_y kept by post_force()
void FixWaveIce::impose(double t, bool count_work)
{
  double **x = atom->x, **v = atom->v;
  int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  const bool ramping = t < 0.0;
  double a, b;   // v_y = a trig(k x + b)
  if (ramping) {   // the ramp: u = A2 cos(k x) r(s), s = t + ramp in [0, ramp)
    a = amplitude * 0.5 * M_PI / ramp * std::sin(M_PI * (t + ramp) / ramp);
    b = phase0;
  } else {
    a = amplitude * omega;
    b = phase0 - omega * t;
  }
  const bool anchor = (update->ntimestep - origin) % IceWavePhase::ANCHOR_EVERY == 0;
  const double half_dt = 0.5 * update->dt;
  for (int i = 0; i < nlocal; i++) {   // each atom's sine and cosine at its phase now
    if (!(mask[i] & groupbit)) continue;
    double *p = phase_[i];
    const double phi = k * x[i][0] + b, delta = phi - p[PHI];
    if (anchor || !(std::fabs(delta) <= IceWavePhase::MAX_STEP)) {   // NaN: no last phase
      p[SIN] = std::sin(phi);
      p[COS] = std::cos(phi);
    } else
      IceWavePhase::advance(p[SIN], p[COS], delta);
    p[PHI] = phi;
  }
  // v_y and its work in a loop of their own: without the calls above, the sums stay in registers
  const int trig = ramping ? COS : SIN;
  double dw = 0.0, ahead = 0.0;
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double vnew = a * phase_[i][trig];
    const double vold = v[i][1];
    dw += (0.5 * mass_of(i) * (vnew - vold) - fy_[i] * half_dt) * (vnew + vold);
    ahead += fy_[i] * vnew;
    v[i][1] = vnew;
  }
  if (count_work) work += dw;
  work_ahead = -ahead * half_dt;
  last_imposed = update->ntimestep;
}

double FixWaveIce::mass_of(int i) const
{
  return atom->rmass_flag ? atom->rmass[i] : atom->mass[atom->type[i]];
}

// A run that continues the last one at its last step finds v_y imposed already: its work
// was counted then.
void FixWaveIce::setup(int)
{
  post_force(0);
  impose(wave_time(update->ntimestep) + 0.5 * update->dt, update->ntimestep != last_imposed);
}

void FixWaveIce::post_force(int)
{
  double **f = atom->f;
  int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  fy_.resize(nlocal);   // until final_integrate of this step: no atom moves between ranks
  for (int i = 0; i < nlocal; i++) {
    fy_[i] = 0.0;
    if (mask[i] & groupbit) {
      fy_[i] = f[i][1];
      f[i][1] = 0.0;
    }
  }
}

void FixWaveIce::final_integrate()
{
  impose(wave_time(update->ntimestep) + 0.5 * update->dt, true);   // ready for the next step
}

double FixWaveIce::compute_scalar()
{
  return wave_time(update->ntimestep);
}

double FixWaveIce::compute_vector(int n)
{
  const double t = wave_time(update->ntimestep);
  if (n == 0) return t;
  if (n == 1) return 2.0 * t * omega / (2.0 * M_PI);
  return total_work(false);
}

// W at the state of the step's end: the forces' share of the half step ahead, counted with the
// velocity just imposed, is left out until the step is made
double FixWaveIce::total_work(bool with_ahead)
{
  double mine = with_ahead ? work : work - work_ahead, all = 0.0;
  MPI_Allreduce(&mine, &all, 1, MPI_DOUBLE, MPI_SUM, world);
  return all;
}

// {start step, W with the half step ahead, which the restarted run's setup does not count
// again} in a section with length and checksum (ice_restart_section.h); the layouts before it
// (no checksum) are refused
void FixWaveIce::write_restart(FILE *fp)
{
  double list[2] = {double(origin), total_work(true)};
  if (comm->me == 0) ice_restart_write(fp, list, 2);
}

void FixWaveIce::restart(char *buf)
{
  const double *list = ice_restart_read(buf, 2, "Fix wave/ice", id, error);
  origin = bigint(list[0]);
  work = comm->me == 0 ? list[1] : 0.0;   // summed over the ranks when asked for
  last_imposed = update->ntimestep;       // the file's v_y is imposed: setup counts no work
}

void FixWaveIce::grow_arrays(int nmax)
{
  memory->grow(phase_, nmax, NPHASE, "wave/ice:phase");
}

void FixWaveIce::copy_arrays(int i, int j, int)
{
  for (int q = 0; q < NPHASE; q++) phase_[j][q] = phase_[i][q];
}

void FixWaveIce::set_arrays(int i)
{
  phase_[i][SIN] = phase_[i][COS] = 0.0;
  phase_[i][PHI] = std::numeric_limits<double>::quiet_NaN();
}

int FixWaveIce::pack_exchange(int i, double *buf)
{
  for (int q = 0; q < NPHASE; q++) buf[q] = phase_[i][q];
  return NPHASE;
}

int FixWaveIce::unpack_exchange(int nlocal, double *buf)
{
  for (int q = 0; q < NPHASE; q++) phase_[nlocal][q] = buf[q];
  return NPHASE;
}

int FixWaveIce::pack_restart(int i, double *buf)
{
  buf[0] = NPHASE + 1;
  for (int q = 0; q < NPHASE; q++) buf[1 + q] = phase_[i][q];
  return NPHASE + 1;
}

void FixWaveIce::unpack_restart(int nlocal, int nth)
{
  const double *row = ice_restart_peratom(atom->extra, nlocal, nth, NPHASE, error,
      "Fix wave/ice: the per-atom restart data has another size than this version's phases");
  for (int q = 0; q < NPHASE; q++) phase_[nlocal][q] = row[q];
}

int FixWaveIce::size_restart(int) { return NPHASE + 1; }
int FixWaveIce::maxsize_restart() { return NPHASE + 1; }

double FixWaveIce::memory_usage()
{
  return double(atom->nmax) * NPHASE * sizeof(double) + fy_.capacity() * sizeof(double);
}
