/* LIGGGHTS-ICE: fix check/timestep/ice (see fix_check_timestep_ice.h).

   fix ID group check/timestep/ice [fraction f] [action warn|error] [every N]
                                   [contact Kn Ks] [iterations N] [closed f|none]
   Velocity Verlet is stable while dt < 2 / omega_max, omega_max^2 the largest eigenvalue of
   M^-1/2 K M^-1/2: K the stiffness of all intact bonds (normal, shear at the contact point,
   bending, twisting; IceBond::linear_response) plus the contact springs Kn, Ks of every pair
   that touches, bonded or not, M the masses and moments of inertia (2/5 m r^2). The eigenvalue
   is found by power iteration over the bond network, on any number of ranks. A sphere without
   bonds (a rattler) is free to close a contact it does not touch yet: each one's stiffest
   contact within the neighbor skin gives a second bound, the two-body oscillation of that
   spring. A bonded pair closes its contact as soon as its bond is compressed by the gap it was
   created across, so a vibrating floe keeps switching contact springs on and off in parallel
   with its bonds: the same eigenvalue with the contacts of every pair closer than the largest
   such gap gives dt_closed, the bound of the compressed packing. Reported at setup (and every N
   steps): dt, dt_crit, dt/dt_crit, dt_closed; global vector [dt_crit, dt/dt_crit, dt_closed,
   dt/dt_closed]. */

#include "fix_check_timestep_ice.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include "atom.h"
#include "bond_ice.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "ice_args.h"
#include "ice_contact_law.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "pair.h"
#include "update.h"

using namespace LAMMPS_NS;
using namespace FixConst;
using namespace IceBond;

// the largest share of the critical step a stop or warning suggests
static const double SAFE_FRACTION = 0.8;

FixCheckTimestepIce::FixCheckTimestepIce(LAMMPS *lmp, int narg, char **arg) :
  Fix(lmp, narg, arg), fraction(1.0), closed(0.0), stop(false), every(0), maxiter(200), bond(NULL),
  kcn(-1.0), kcs(-1.0), dt_crit(0.0), lambda(0.0), dt_closed(0.0), closing_gap(0.0), nmax(0), s(NULL), u(NULL), y(NULL), comm_src(NULL)
{
  for (int iarg = 3; iarg < narg; iarg += 2) {
    const char *key = arg[iarg];
    ice_need_value(error, "fix check/timestep/ice", iarg, narg, arg);
    if (strcmp(key, "fraction") == 0) {
      fraction = ice_number(error, "fix check/timestep/ice", "fraction", arg[iarg + 1]);
      if (fraction <= 0.0 || fraction > 1.0)
        error->all(FLERR, "Illegal fix check/timestep/ice command: 'fraction' must lie in (0, 1]");
    } else if (strcmp(key, "action") == 0) {
      if (strcmp(arg[iarg + 1], "warn") == 0) stop = false;
      else if (strcmp(arg[iarg + 1], "error") == 0) stop = true;
      else error->all(FLERR, "Illegal fix check/timestep/ice command: 'action' must be 'warn' or 'error'");
    } else if (strcmp(key, "every") == 0) {
      every = ice_integer(error, "fix check/timestep/ice", "every", arg[iarg + 1]);
      if (every < 0) error->all(FLERR, "Illegal fix check/timestep/ice command: 'every' must be >= 0");
    } else if (strcmp(key, "iterations") == 0) {
      maxiter = ice_integer(error, "fix check/timestep/ice", "iterations", arg[iarg + 1]);
      if (maxiter < 10) error->all(FLERR, "Illegal fix check/timestep/ice command: 'iterations' must be >= 10");
    } else if (strcmp(key, "closed") == 0) {
      if (strcmp(arg[iarg + 1], "none") == 0) closed = 0.0;
      else {
        closed = ice_number(error, "fix check/timestep/ice", "closed", arg[iarg + 1]);
        if (closed <= 0.0 || closed > 1.0)
          error->all(FLERR, "Illegal fix check/timestep/ice command: 'closed' must be 'none' or lie in (0, 1]");
      }
    } else if (strcmp(key, "contact") == 0) {
      if (iarg + 2 >= narg) error->all(FLERR, "Illegal fix check/timestep/ice command: 'contact' needs Kn and Ks");
      kcn = ice_number(error, "fix check/timestep/ice", "contact Kn", arg[iarg + 1]);
      kcs = ice_number(error, "fix check/timestep/ice", "contact Ks", arg[iarg + 2]);
      if (kcn < 0.0 || kcs < 0.0)
        error->all(FLERR, "Illegal fix check/timestep/ice command: contact stiffnesses must be >= 0");
      iarg++;
    } else {
      ice_unknown_keyword(error, "fix check/timestep/ice", key, "fraction, action, every, contact, iterations, closed");
    }
  }
  vector_flag = 1;
  size_vector = 4;
  global_freq = 1;
  extvector = 0;
  comm_forward = comm_reverse = 6;
  if (every) nevery = every;
}

FixCheckTimestepIce::~FixCheckTimestepIce()
{
  memory->destroy(s);
  memory->destroy(u);
  memory->destroy(y);
}

int FixCheckTimestepIce::setmask()
{
  return every ? END_OF_STEP : 0;
}

void FixCheckTimestepIce::init()
{
  bond = force->bond ? dynamic_cast<BondIce *>(force->bond) : NULL;
  if (!bond) error->all(FLERR, "Fix check/timestep/ice requires bond_style ice");
  if (kcn < 0.0) {
    // the contact law's stiffness, if the deck uses pair gran/ice or gran hooke/stiffness (one atom type)
    kcn = kcs = 0.0;
    FixPropertyGlobal *fkn = ice_contact_stiffness(modify, atom->ntypes, "kn", style);
    FixPropertyGlobal *fkt = ice_contact_stiffness(modify, atom->ntypes, "kt", style);
    if (fkn) kcn = fkn->compute_array(0, 0);
    if (fkt) kcs = fkt->compute_array(0, 0);
  }
}

void FixCheckTimestepIce::setup(int)
{
  check();
}

void FixCheckTimestepIce::end_of_step()
{
  check();
}

void FixCheckTimestepIce::check()
{
  lambda = estimate(0.0);
  const double lambda_free = estimate_unbonded();
  const bool free_binds = lambda_free > lambda;
  const double lam = free_binds ? lambda_free : lambda;
  dt_crit = lam > 0.0 ? 2.0 / std::sqrt(lam) : 0.0;
  const double ratio = dt_crit > 0.0 ? update->dt / dt_crit : 0.0;
  closing_gap = find_closing_gap();
  // with no gap (or no contact law) the closed packing is the one just estimated
  const double lam_closed =
      closing_gap > 0.0 && (kcn > 0.0 || kcs > 0.0) ? std::max(lam, estimate(closing_gap)) : lam;
  dt_closed = lam_closed > 0.0 ? 2.0 / std::sqrt(lam_closed) : 0.0;
  const double ratio_closed = dt_closed > 0.0 ? update->dt / dt_closed : 0.0;
  const char *cause = free_binds ? "the stiffest contact an unbonded sphere can close within the neighbor skin"
                      : (kcn > 0.0 ? "bonds and contacts of touching spheres" : "bonds");
  if (comm->me == 0) {
    char str[1024];
    if (dt_crit == 0.0)
      snprintf(str, sizeof(str), "check/timestep/ice: dt = %g s; nothing limits it yet: no intact bond, no "
               "touching contact and no contact within the neighbor skin (critical dt reported as 0)\n", update->dt);
    else   // velocity Verlet on a mode of frequency w: E between H and H / (1 - (w dt / 2)^2)
      snprintf(str, sizeof(str), "check/timestep/ice: dt = %g s, critical dt = %g s (%s), dt/dt_crit = %.3f%s; "
               "the stiffest mode's energy is off by up to %.2g (1 %% needs dt/dt_crit < 0.0995); with the "
               "contacts closed that a compression of the bonds by their creation gap (up to %.3g m) closes: "
               "dt_closed = %g s, dt/dt_closed = %.3f (%s; docs/stability.md)\n",
               update->dt, dt_crit, cause, ratio, ratio > fraction ? ": too large" : ": stable",
               ratio < 1.0 ? ratio * ratio / (1.0 - ratio * ratio) : INFINITY, closing_gap, dt_closed, ratio_closed,
               ratio_closed > 1.0 ? "above 1: unstable where the packing is compressed; a long run heats above about 0.3"
               : (ratio_closed > 0.3 ? "a long run heats above about 0.3" : "no heating seen below 0.3"));
    if (screen) fputs(str, screen);
    if (logfile) fputs(str, logfile);
  }
  char str[512];
  if (ratio > fraction) {
    // the critical step shifts as the packing deforms and bonds break (a wave floe's falls by
    // about 12 % over its preparation): the suggested step keeps a margin (docs/stability.md)
    snprintf(str, sizeof(str), "Fix check/timestep/ice: time step %g s is %.3g times the critical "
             "time step %g s of %s (allowed: fraction %g); a safe time step is %g s", update->dt, ratio, dt_crit,
             cause, fraction, std::min(fraction, SAFE_FRACTION) * dt_crit);
  } else if (closed > 0.0 && ratio_closed > closed) {
    snprintf(str, sizeof(str), "Fix check/timestep/ice: time step %g s is %.3g times the critical time step "
             "%g s with the bonded pairs' contacts closed (allowed: closed %g); a safe time step is %g s", update->dt,
             ratio_closed, dt_closed, closed, closed * dt_closed);
  } else return;
  if (stop) error->all(FLERR, str);
  else error->warning(FLERR, str);
}

// The largest gap an intact bond was created across, r0 - r_i - r_j (0 if none): a compression
// of the bonds by it closes the contact of every bonded pair.
double FixCheckTimestepIce::find_closing_gap()
{
  double gap = 0.0, all = 0.0;
  IceBondValues v;
  for (int n = 0; n < neighbor->nbondlist; n++) {
    bond->bond_values(n, v);
    const int a = neighbor->bondlist[n][0], b = neighbor->bondlist[n][1];
    gap = std::max(gap, v.length / (1.0 + v.strain) - atom->radius[a] - atom->radius[b]);
  }
  MPI_Allreduce(&gap, &all, 1, MPI_DOUBLE, MPI_MAX, world);
  return all;
}

// Largest eigenvalue of M^-1/2 K M^-1/2 by power iteration (Rayleigh quotient), with the contact
// springs of the pairs closer than gap.
double FixCheckTimestepIce::estimate(double gap)
{
  const int nlocal = atom->nlocal;
  if (atom->nmax > nmax) {
    nmax = atom->nmax;
    memory->grow(s, nmax, 6, "check/timestep/ice:s");
    memory->grow(u, nmax, 6, "check/timestep/ice:u");
    memory->grow(y, nmax, 6, "check/timestep/ice:y");
  }
  int *tag = atom->tag;
  // a start vector with a component along every mode: a fixed pseudo-random field of the IDs
  double norm2 = 0.0, sum = 0.0;
  for (int i = 0; i < nlocal; i++)
    for (int k = 0; k < 6; k++) {
      s[i][k] = std::sin(12.9898 * tag[i] + 78.233 * (k + 1)) + 0.01 * (k + 1);
      norm2 += s[i][k] * s[i][k];
    }
  MPI_Allreduce(&norm2, &sum, 1, MPI_DOUBLE, MPI_SUM, world);
  double lam = 0.0;
  for (int it = 0; it < maxiter; it++) {
    const double inv = 1.0 / std::sqrt(sum);
    for (int i = 0; i < nlocal; i++)
      for (int k = 0; k < 6; k++) s[i][k] *= inv;
    apply_stiffness(gap);   // y = M^-1/2 K M^-1/2 s
    double dots[2] = {0.0, 0.0}, tot[2];
    for (int i = 0; i < nlocal; i++)
      for (int k = 0; k < 6; k++) {
        dots[0] += s[i][k] * y[i][k];
        dots[1] += y[i][k] * y[i][k];
      }
    MPI_Allreduce(dots, tot, 2, MPI_DOUBLE, MPI_SUM, world);
    const double prev = lam;
    lam = tot[0];
    for (int i = 0; i < nlocal; i++)
      for (int k = 0; k < 6; k++) s[i][k] = y[i][k];
    sum = tot[1];
    if (sum == 0.0) return 0.0;   // no bonds
    if (it > 10 && std::fabs(lam - prev) < 1e-6 * lam) break;
  }
  return lam;
}

// unbonded[i] for local and ghost atoms: no intact bond, stored on it or on a partner (counts
// of the bond list summed onto the owners by the reverse communication, then sent to the ghosts)
void FixCheckTimestepIce::find_unbonded()
{
  const int nall = atom->nlocal + atom->nghost;
  for (int i = 0; i < nall; i++)
    for (int k = 0; k < 6; k++) y[i][k] = 0.0;
  int **bondlist = neighbor->bondlist;
  for (int n = 0; n < neighbor->nbondlist; n++) {
    y[bondlist[n][0]][0] += 1.0;
    y[bondlist[n][1]][0] += 1.0;
  }
  comm_src = y;
  comm->reverse_comm_fix(this);
  comm->forward_comm_fix(this);
  unbonded.resize(nall);
  for (int i = 0; i < nall; i++) unbonded[i] = y[i][0] == 0.0;
}

// Largest omega^2 of an unbonded sphere on one contact spring to a neighbor within the skin,
// touching or not: the two-body eigenvalue k (1/m_i + r_i^2/I_i + 1/m_j + r_j^2/I_j) of the shear
// spring at the contact point (r^2/I = 2.5/m) or k (1/m_i + 1/m_j) of the normal one. Every pair
// of a local atom is in this rank's list (newton_pair off, as pair gran with history requires).
double FixCheckTimestepIce::estimate_unbonded()
{
  NeighList *list = force->pair ? force->pair->list : NULL;
  if (!list || (kcn <= 0.0 && kcs <= 0.0)) return 0.0;
  find_unbonded();
  const int nlocal = atom->nlocal;
  const double *rmass = atom->rmass;
  const double k = std::max(kcn, 3.5 * kcs);
  double lam = 0.0;
  ice_for_pairs_within(list, atom->x, atom->radius, neighbor->skin, [&](int i, int j, int, double) {
    if (unbonded[i] || (unbonded[j] && j < nlocal)) lam = std::max(lam, k * (1.0 / rmass[i] + 1.0 / rmass[j]));
  });
  double all = 0.0;
  MPI_Allreduce(&lam, &all, 1, MPI_DOUBLE, MPI_MAX, world);
  return all;
}

void FixCheckTimestepIce::apply_stiffness(double gap)
{
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  double **x = atom->x;
  double *radius = atom->radius;
  int *tag = atom->tag;
  scale_by_inverse_root_mass(s, u);   // u = M^-1/2 s on local atoms, shared with the ghosts
  comm_src = u;
  comm->forward_comm_fix(this);
  for (int i = 0; i < nall; i++)
    for (int k = 0; k < 6; k++) y[i][k] = 0.0;

  // the bonds (newton_bond: each once, ghost shares summed by the reverse communication)
  int **bondlist = neighbor->bondlist;
  for (int n = 0; n < neighbor->nbondlist; n++) {
    int a = bondlist[n][0], b = bondlist[n][1];
    if (tag[a] > tag[b]) std::swap(a, b);
    add_response(bond->bond_coeffs(n), a, b, 0.0, 0.0, true);
  }
  // the contact springs of every pair closer than gap (0: touching), bonded or not, from the pair
  // style's list (contacts that have not closed yet: estimate_unbonded(); with newton_pair off a
  // pair with a ghost is on both ranks, and each adds its own atom's share)
  NeighList *list = force->pair ? force->pair->list : NULL;
  if (list && (kcn > 0.0 || kcs > 0.0)) {
    const Coeffs none = {0.0, 0.0, 0.0, 0.0};
    ice_for_pairs_within(list, x, radius, gap, [&](int i, int j, int, double) {
      add_response(none, i, j, kcn, kcs, force->newton_pair || j < nlocal);
    });
  }
  comm_src = y;
  comm->reverse_comm_fix(this);
  scale_by_inverse_root_mass(y, y);
}

// y += K u for the springs between atoms a and b: a bond's (coefficients c) and contact springs
// kcn, kcs at the contact point; b's share only if to_b (else its own rank adds it).
void FixCheckTimestepIce::add_response(const Coeffs &c, int a, int b, double kn_contact, double ks_contact,
                                       bool to_b)
{
  double **x = atom->x;
  double *radius = atom->radius;
  const Vec xi(x[a][0], x[a][1], x[a][2]), xj(x[b][0], x[b][1], x[b][2]);
  const double d = (xj - xi).norm();
  const Vec nn = (xj - xi) / d;
  const double ci = contact_offset(d, radius[a], radius[b]);
  Vec fi, ti, tj;
  linear_response(c, bond->pairing(), Section(radius[a], radius[b]), nn, ci, d - ci, kn_contact, ks_contact,
                  Vec(u[a][0], u[a][1], u[a][2]), Vec(u[a][3], u[a][4], u[a][5]), Vec(u[b][0], u[b][1], u[b][2]),
                  Vec(u[b][3], u[b][4], u[b][5]), fi, ti, tj);
  for (int k = 0; k < 3; k++) {   // K u = - generalized force
    y[a][k] -= fi[k];
    y[a][k + 3] -= ti[k];
    if (to_b) {
      y[b][k] += fi[k];
      y[b][k + 3] -= tj[k];
    }
  }
}

// dst = M^-1/2 src on local atoms: 1/sqrt(m) for the translations, 1/sqrt(2/5 m r^2) for the
// rotations
void FixCheckTimestepIce::scale_by_inverse_root_mass(double **src, double **dst)
{
  double *radius = atom->radius, *rmass = atom->rmass;
  for (int i = 0; i < atom->nlocal; i++) {
    const double sm = 1.0 / std::sqrt(rmass[i]);
    const double si = 1.0 / std::sqrt(0.4 * rmass[i] * radius[i] * radius[i]);
    for (int k = 0; k < 3; k++) {
      dst[i][k] = src[i][k] * sm;
      dst[i][k + 3] = src[i][k + 3] * si;
    }
  }
}

int FixCheckTimestepIce::pack_comm(int n, int *list, double *buf, int, int *)
{
  int m = 0;
  for (int k = 0; k < n; k++)
    for (int c = 0; c < 6; c++) buf[m++] = comm_src[list[k]][c];
  return 6;   // values per atom (this engine's Comm multiplies by the atom count)
}

void FixCheckTimestepIce::unpack_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; i++)
    for (int c = 0; c < 6; c++) comm_src[i][c] = buf[m++];
}

int FixCheckTimestepIce::pack_reverse_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; i++)
    for (int c = 0; c < 6; c++) buf[m++] = comm_src[i][c];
  return 6;   // values per atom
}

void FixCheckTimestepIce::unpack_reverse_comm(int n, int *list, double *buf)
{
  int m = 0;
  for (int k = 0; k < n; k++)
    for (int c = 0; c < 6; c++) comm_src[list[k]][c] += buf[m++];
}

double FixCheckTimestepIce::compute_vector(int n)
{
  const double t = n < 2 ? dt_crit : dt_closed;
  return n % 2 == 0 ? t : (t > 0.0 ? update->dt / t : 0.0);
}
