/* LIGGGHTS-ICE: fix ice/water (see fix_ice_water.h and src/ice_water_columns.h).

   fix ID group ice/water H rho_w [gravity g] [columns N|auto] [thickness W] [reference FIXID]
                                  [tolerance t] [start travelling|standing A k omega T | start modes FILE T]
                                  [riders GROUP] [slack s]

   The floe (x along it, periodic with length L; y up) is cut into N columns of width L/N by
   the atoms' reference x (their x when the water was at rest, kept by a fix store/state), so a
   column is a fixed set of atoms. Its vertical displacement is the mass-weighted mean
       W_c = sum_i m_i (y_i - y_ref,i) / M_c
   and the water's force on it, P_c = -G W_c - (K a)_c (buoyancy and added mass, on the bottom
   area S = (L/N) W, W the floe's width in z: the layer's thickness or the slab's lz), is
   shared among its atoms by mass, f_y,i += m_i P_c / M_c: the generalized force of the water's
   energy on the atoms (thin-plate view: how the load is spread through the thickness does not
   matter for waves much longer than the floe is thick). The columns' accelerations a solve
       (diag(M) + K) a = F - G W + R,   F_c = sum of the atoms' f_y, R_c the riders' springs' reaction (below)
   each step, with every other force already in f (so the fix belongs after the force fixes),
   which makes the velocity-Verlet step that of the floe with the water's mass added: the
   energy ice + water is conserved but for the integration error.

   A sphere that has left its place in the floe floats by itself: beyond a slack of s times its
   diameter d_i (keyword 'slack', default s = 1) from its column's displacement a spring
   pulls it back,
       f_y,i -= kappa_i stretch(u_i - W_c),   stretch(delta) = delta -+ s d_i beyond +-s d_i, else 0,
   kappa_i = G m_i / M_c (its share of the column's waterplane: kappa_i / m_i = rho_w g / (M_c / S),
   the heave of the floe's mass per area), energy kappa_i stretch^2 / 2, part of the water's. Its
   reaction is spread over the column by mass (the derivative of that energy through W_c), so it
   adds no vertical force to a column and leaves the solve alone. Within the slack (an intact
   floe: u_i - W_c is its slope across the column, 6 mm in Case 1-1 against d = 0.1 m) nothing
   acts but the column's force. With s = 0 the spring acts everywhere: buoyancy on each atom's
   own displacement, sum_i kappa_i u_i^2 / 2, the column form G W_c^2 / 2 plus the spring's energy
   (it stiffens the floe's shapes near the heave frequency: docs/styles/fix_ice_water.md).
   'riders GROUP': the atoms of GROUP outside the fix's group (a packing's rattlers, which no bond
   holds and which the water does not carry) float by the same spring toward their column's W_c,
   kappa_r = G m_r / M_c; its reaction is a force on the column and joins F in the solve: a
   rattler that leaves the floe floats too.

   'start': for the first T seconds the columns' mean displacements are driven along
       W_c(s) = A r(s) cos(k x_c - omega (s - T))   (standing: A r(s) cos(k x_c)),
       r(s) = (1 - cos(pi s / T)) / 2,
   (their accelerations prescribed: the same sharing, with a_c = W_c''(s)) while the atoms move
   freely about their column's mean, so the floe takes its own bent shape; at s = T the columns
   hold u = A cos(k x) and v = A omega sin(k x) (standing: 0) and the water takes over.
   'start modes FILE T' drives a sum of such travelling waves, A_n cos(k_n x - omega_n (s - T)
   + phase_n), one per line 'A k omega phase' of FILE (an irregular sea: scripts/jonswap). */

#include "fix_ice_water.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>
#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_store_state.h"
#include "group.h"
#include "ice_args.h"
#include "ice_restart_section.h"
#include "ice_water_columns.h"
#include "ice_water_exchange.h"
#include "modify.h"
#include "neighbor.h"
#include "update.h"

using namespace LAMMPS_NS;
using namespace FixConst;

namespace {
const char *const CMD = "fix ice/water";
const int MAX_ITER = 200;

// the 5-smooth number (2^a 3^b 5^c) nearest to n: a size FFTW transforms fast (a large prime
// factor, e.g. 524 = 4 x 131, costs it several times as much)
int smooth_size(int n)
{
  auto smooth = [](int m) {
    for (int p : {2, 3, 5})
      while (m % p == 0) m /= p;
    return m == 1;
  };
  for (int d = 0;; d++) {
    if (n - d >= 2 && smooth(n - d)) return n - d;
    if (smooth(n + d)) return n + d;
  }
}
}

FixIceWater::FixIceWater(LAMMPS *lmp, int narg, char **arg) :
  Fix(lmp, narg, arg), gravity(9.81), thickness(0.0), slack(1.0), tolerance(1e-12), ncolumns_asked(0), start_T(0.0),
  origin(update->ntimestep), id_ref(NULL), own_ref(false), ref(NULL), length(0.0), xlo(0.0), width(0.0), rider_bit(0), nlocated(0), located_build(-1), iterations(0), energy_step(-1)
{
  if (narg < 5)
    error->all(FLERR, "Illegal fix ice/water command: expected 'fix ID group ice/water H rho_w [gravity g] "
               "[columns N|auto] [thickness W] [reference FIXID] [tolerance t] [start travelling|standing A k "
               "omega T | start modes FILE T] [riders GROUP] [slack s]'");
  depth = ice_number(error, CMD, "H", arg[3]);
  density = ice_number(error, CMD, "rho_w", arg[4]);
  if (depth <= 0.0 || density <= 0.0)
    error->all(FLERR, "Illegal fix ice/water command: the depth H and the density rho_w must be > 0");
  std::string reference;
  for (int iarg = 5; iarg < narg; iarg += 2) {
    const char *key = arg[iarg];
    if (strcmp(key, "gravity") && strcmp(key, "columns") && strcmp(key, "thickness") && strcmp(key, "reference") &&
        strcmp(key, "tolerance") && strcmp(key, "start") && strcmp(key, "riders") && strcmp(key, "slack"))
      ice_unknown_keyword(error, CMD, key, "gravity, columns, thickness, reference, tolerance, start, riders, slack");
    ice_need_value(error, CMD, iarg, narg, arg);
    const char *value = arg[iarg + 1];
    if (!strcmp(key, "start") && !strcmp(value, "modes")) {
      if (iarg + 3 >= narg)
        error->all(FLERR, "Illegal fix ice/water command: 'start modes' needs 2 values: FILE T");
      start_T = ice_number(error, CMD, "start T", arg[iarg + 3]);
      if (start_T <= 0.0) error->all(FLERR, "Illegal fix ice/water command: 'start' needs T > 0");
      read_modes(arg[iarg + 2]);
      iarg += 2;
      continue;
    }
    if (!strcmp(key, "start")) {
      if (strcmp(value, "travelling") && strcmp(value, "standing"))
        error->all(FLERR, ("Illegal fix ice/water command: 'start' takes travelling, standing or modes, got '" +
                           std::string(value) + "'").c_str());
      if (iarg + 5 >= narg)
        error->all(FLERR, "Illegal fix ice/water command: 'start' needs 5 values: travelling|standing A k omega T");
      Mode m = {ice_number(error, CMD, "start A", arg[iarg + 2]), ice_number(error, CMD, "start k", arg[iarg + 3]),
                ice_number(error, CMD, "start omega", arg[iarg + 4]), 0.0};
      start_T = ice_number(error, CMD, "start T", arg[iarg + 5]);
      if (m.A <= 0.0 || m.k <= 0.0 || m.omega < 0.0 || start_T <= 0.0)
        error->all(FLERR, "Illegal fix ice/water command: 'start' needs A > 0, k > 0, omega >= 0 and T > 0");
      if (!strcmp(value, "standing")) m.omega = 0.0;   // no travel: u = A r(s) cos(k x)
      modes.assign(1, m);
      iarg += 4;
      continue;
    }
    if (!strcmp(key, "gravity")) {
      gravity = ice_number(error, CMD, "gravity", value);
      if (gravity < 0.0) error->all(FLERR, "Illegal fix ice/water command: 'gravity' must be >= 0");
    } else if (!strcmp(key, "columns")) {
      ncolumns_asked = strcmp(value, "auto") == 0 ? 0 : ice_integer(error, CMD, "columns", value);
      if (strcmp(value, "auto") && ncolumns_asked < 2)
        error->all(FLERR, "Illegal fix ice/water command: 'columns' must be an integer >= 2 or 'auto'");
    } else if (!strcmp(key, "thickness")) {
      thickness = ice_number(error, CMD, "thickness", value);
      if (thickness <= 0.0) error->all(FLERR, "Illegal fix ice/water command: 'thickness' must be > 0");
    } else if (!strcmp(key, "riders")) {
      const int rider_group = group->find(value);
      if (rider_group < 0)
        error->all(FLERR, ("Illegal fix ice/water command: riders group '" + std::string(value) + "' does not exist")
                   .c_str());
      rider_bit = group->bitmask[rider_group];   // its atoms outside the fix's group ride (is_rider)
    } else if (!strcmp(key, "slack")) {
      slack = ice_number(error, CMD, "slack", value);
      if (slack < 0.0) error->all(FLERR, "Illegal fix ice/water command: 'slack' must be >= 0 (diameters)");
    } else if (!strcmp(key, "tolerance")) {
      tolerance = ice_number(error, CMD, "tolerance", value);
      if (tolerance <= 0.0 || tolerance >= 1e-3)
        error->all(FLERR, "Illegal fix ice/water command: 'tolerance' must be > 0 and < 1e-3");
    } else {
      reference = value;
    }
  }
  if (!domain->xperiodic)
    error->all(FLERR, "Fix ice/water needs a periodic x boundary (boundary p ...): the floe is periodic in x");
  if (domain->dimension != 3) error->all(FLERR, "Fix ice/water needs dimension 3 (a layer or a slab of spheres)");
  if (!atom->rmass_flag || !atom->radius_flag) error->all(FLERR, "Fix ice/water needs spheres (atom style granular)");

  // the reference: the atoms' x y with the water at rest (now, by post_create(), unless a fix
  // store/state is named)
  own_ref = reference.empty();
  if (own_ref) reference = std::string(id) + "_ref";
  id_ref = new char[reference.size() + 1];
  strcpy(id_ref, reference.c_str());

  restart_global = 1;
  scalar_flag = 1;
  vector_flag = 1;
  size_vector = 4;
  global_freq = 1;
  extscalar = 1;
  extvector = -1;
  extlist = new int[4]{1, 1, 0, 0};
  energy[0] = energy[1] = energy[2] = 0.0;
}

FixIceWater::~FixIceWater()
{
  if (own_ref && modify->find_fix(id_ref) >= 0) modify->delete_fix(id_ref);
  delete[] id_ref;
  delete[] extlist;
}

// the fix's own reference, once it is in the engine's list of fixes (a fix added from a
// constructor would take the slot the engine is filling)
void FixIceWater::post_create()
{
  if (!own_ref || modify->find_fix(id_ref) >= 0) return;
  char zero[] = "0", xs[] = "x", ys[] = "y", store[] = "store/state";
  char all[] = "all";   // with riders the reference holds theirs too
  char *rarg[6] = {id_ref, rider_bit ? all : group->names[igroup], store, zero, xs, ys};
  modify->add_fix(6, rarg);
}

int FixIceWater::setmask()
{
  return POST_FORCE;
}

void FixIceWater::init()
{
  const int ifix = modify->find_fix(id_ref);
  if (ifix < 0)
    error->all(FLERR, ("Fix ice/water: the reference fix '" + std::string(id_ref) + "' does not exist").c_str());
  Fix *f = modify->fix[ifix];
  if (strcmp(f->style, "store/state") != 0 || !f->peratom_flag || f->size_peratom_cols < 2)
    error->all(FLERR, ("Fix ice/water: the reference '" + std::string(id_ref) + "' must be a fix store/state "
                       "whose first two values are x y (e.g. 'fix ref all store/state 0 x y')").c_str());
  if (f->nevery != 0)
    error->all(FLERR, ("Fix ice/water: the reference '" + std::string(id_ref) + "' must hold the positions at rest "
                       "('fix ID group store/state 0 x y'), not refresh them every " + std::to_string(f->nevery) +
                       " steps").c_str());
  ref = static_cast<FixStoreState *>(f);
  for (int i = 0; i < modify->nfix; i++)
    if (strcmp(modify->fix[i]->style, "wave/ice") == 0 && (group->bitmask[modify->fix[i]->igroup] & groupbit))
      error->all(FLERR, ("Fix ice/water: fix wave/ice '" + std::string(modify->fix[i]->id) + "' imposes the "
                         "vertical motion of the same atoms; the water cannot act with it (unfix it first)").c_str());
}

int FixIceWater::column_of(double xref) const
{
  int c = static_cast<int>(std::floor((xref - xlo) / width));
  c %= columns->size();
  return c < 0 ? c + columns->size() : c;
}

// the columns over the box's periodic length, their masses from the reference x
void FixIceWater::build_columns()
{
  double *radius = atom->radius;
  int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  double local[2] = {0.0, 0.0}, total[2];
  for (int i = 0; i < nlocal; i++)
    if (mask[i] & groupbit) {
      if (!(mask[i] & ref->groupbit))
        error->one(FLERR, ("Fix ice/water: an atom of the group is not in the group of the reference fix '" +
                           std::string(id_ref) + "'").c_str());
      local[0] += 1.0;
      local[1] += 2.0 * radius[i];
    }
  MPI_Allreduce(local, total, 2, MPI_DOUBLE, MPI_SUM, world);
  for (int i = 0; i < nlocal; i++)
    if (is_rider(mask[i]) && !(mask[i] & ref->groupbit))
      error->one(FLERR, ("Fix ice/water: a rider is not in the group of the reference fix '" + std::string(id_ref) +
                         "' (give it the riders too, e.g. 'fix ref all store/state 0 x y')").c_str());
  if (total[0] == 0.0) error->all(FLERR, "Fix ice/water: its group has no atoms");
  const int n = ncolumns_asked ? ncolumns_asked : smooth_size(static_cast<int>(domain->xprd / (2.0 * total[1] / total[0])));
  if (n < 2) error->all(FLERR, "Fix ice/water: the floe is shorter than 2 columns of 2 mean diameters; set 'columns'");
  const double area = domain->xprd / n * (thickness > 0.0 ? thickness : domain->zprd);
  if (!columns || columns->size() != n || length != domain->xprd) {
    const IceWater::Water water = {depth, density, gravity};
    columns.reset(new IceWater::Columns(n, domain->xprd, area, water));
    if (int(accel.size()) != n) accel.assign(n, 0.0);
  }
  length = domain->xprd;
  xlo = domain->boxlo[0];
  width = length / n;
  std::vector<double> mine(n, 0.0);
  mass.assign(n, 0.0);
  located_build = -1;   // the columns may have changed
  locate_atoms();
  for (int c = 0; c < n; c++)
    for (int j = carried.first[c]; j < carried.first[c + 1]; j++) mine[c] += carried.mass[j];
  MPI_Allreduce(mine.data(), mass.data(), n, MPI_DOUBLE, MPI_SUM, world);
  for (int c = 0; c < n; c++)
    if (mass[c] == 0.0) {
      char msg[256];
      snprintf(msg, sizeof(msg), "Fix ice/water: column %d (x from %g to %g) holds no atom of the group; use fewer "
               "columns (keyword 'columns', now %d)", c + 1, xlo + c * width, xlo + (c + 1) * width, n);
      error->all(FLERR, msg);
    }
  columns->set_masses(mass);
  sums.assign(2 * n, 0.0);
  own_rhs.assign(n, 0.0);
  group_reaction.assign(n, 0.0);
  rider_reaction.assign(n, 0.0);
  work.assign(n, 0.0);
  ulo.assign(n, 0.0);
  uhi.assign(n, 0.0);
  rhs.assign(n, 0.0);
  mode_cos.resize(modes.size() * n);
  mode_sin.resize(modes.size() * n);
  for (size_t j = 0; j < modes.size(); j++)
    for (int c = 0; c < n; c++) {
      const double phase = modes[j].k * (xlo + (c + 0.5) * width) + modes[j].phase;
      mode_cos[j * n + c] = std::cos(phase);
      mode_sin[j * n + c] = std::sin(phase);
    }
}

void FixIceWater::setup(int vflag)
{
  build_columns();
  energy_step = -1;   // a command between runs (velocity, set) may have moved the atoms
  post_force(vflag);
}

// The group's local atoms and the riders by column (bin_atoms), each column's in increasing index
// (so its sums add in the atoms' order). Atoms change rank or order
// only at neighbor builds (exchange, sort), so this is found again only after one, or after
// build_columns (each run's setup).
void FixIceWater::locate_atoms()
{
  const int nlocal = atom->nlocal;
  if (located_build == neighbor->ncalls) {   // the same decision on every rank
    if (nlocated != nlocal)
      error->one(FLERR, "Fix ice/water: the atoms changed without a neighbor build (a fix that adds or removes "
                 "atoms without reneighboring?)");
    return;
  }
  bin_atoms(false, carried);
  bin_atoms(true, riding);
  exchange.reset();   // planned again (post_force) once the columns' masses are checked
  nlocated = nlocal;
  located_build = neighbor->ncalls;
}

// The local atoms of the group (riders: the riders outside it) by column, in increasing index,
// with their masses, reference y and slack.
void FixIceWater::bin_atoms(bool riders, Binned &b) const
{
  std::vector<int> &first = b.first, &list = b.list;
  const int nlocal = atom->nlocal, n = columns->size();
  double **xref = ref->array_atom;
  int *mask = atom->mask;
  std::vector<int> column(nlocal, -1);   // -1: not binned
  first.assign(n + 1, 0);
  for (int i = 0; i < nlocal; i++)
    if (riders ? is_rider(mask[i]) : (mask[i] & groupbit) != 0) first[(column[i] = column_of(xref[i][0])) + 1]++;
  for (int c = 0; c < n; c++) first[c + 1] += first[c];
  std::vector<int> next(first.begin(), first.end() - 1);
  list.resize(first[n]);
  for (int i = 0; i < nlocal; i++)
    if (column[i] >= 0) list[next[column[i]]++] = i;
  b.mass.resize(first[n]);
  b.yref.resize(first[n]);
  b.gap.resize(first[n]);
  b.u.resize(first[n]);
  for (int j = 0; j < first[n]; j++) {
    b.mass[j] = atom->rmass[list[j]];
    b.yref[j] = xref[list[j]][1];
    b.gap[j] = slack * 2.0 * atom->radius[list[j]];
  }
  b.least_gap.assign(n, 0.0);
  for (int c = 0; c < n; c++)
    if (first[c + 1] > first[c]) b.least_gap[c] = *std::min_element(b.gap.begin() + first[c], b.gap.begin() + first[c + 1]);
}

// The columns' sums go to every rank in two messages (src/ice_water_exchange.h): the sums F and
// sum m u (W_c) of the columns that several ranks hold atoms of, then, with W_c known, each
// column's F - G W from its owner and the springs' reactions (the riders', which join F in the
// solve, and the group's, spread over their column).
void FixIceWater::post_force(int)
{
  locate_atoms();
  if (!exchange) plan_exchange();
  double **x = atom->x, **f = atom->f;
  // the per-atom rows as the one block they are (atom i's y at 3 i + 1): one load fewer per use
  const double *xy = atom->nmax ? x[0] + 1 : nullptr;
  double *fy = atom->nmax ? f[0] + 1 : nullptr;
  const int n = columns->size();
  const double G = columns->stiffness();
  double *F = sums.data(), *mu = F + n;
  // this rank's part of F and sum m u per column, in registers (no chain of stores and loads per
  // column); each atom's u = y - y_ref kept in its binned order, for the springs
  for (int c : exchange->held()) {
    double force = 0.0, moment = 0.0, lo = INFINITY, hi = -INFINITY;
    for (int j = carried.first[c]; j < carried.first[c + 1]; j++) {
      const int i3 = 3 * carried.list[j];
      force += fy[i3];
      const double u = carried.u[j] = xy[i3] - carried.yref[j];
      moment += carried.mass[j] * u;
      lo = u < lo ? u : lo;
      hi = u > hi ? u : hi;
    }
    F[c] = force;
    mu[c] = moment;
    ulo[c] = lo;
    uhi[c] = hi;
  }
  for (size_t j = 0; j < riding.list.size(); j++) riding.u[j] = xy[3 * riding.list[j]] - riding.yref[j];
  exchange->pack1(F, mu, send);
  recv.resize(exchange->total1());
  MPI_Allgatherv(send.data(), int(send.size()), MPI_DOUBLE, recv.data(), exchange->count1().data(),
                 exchange->disp1().data(), MPI_DOUBLE, world);
  exchange->unpack1(recv.data(), F, mu);
  // F - G W, the springs beyond the slack, -kappa_i stretch(u_i - W_c), and this rank's part of
  // their reactions; the riders' joins the right-hand side (F - G W + R)
  for (int c : exchange->held()) {
    const double W = mu[c] / mass[c], g = G / mass[c];
    own_rhs[c] = F[c] - G * W;
    // no atom beyond its slack if the column's range of u is within its least slack of W (an
    // intact column; a difference is monotonic in its operand, so this holds for each atom)
    const bool within = uhi[c] - W <= carried.least_gap[c] && W - ulo[c] <= carried.least_gap[c];
    group_reaction[c] = within ? 0.0 : spring(f, carried, c, W, g);
    rider_reaction[c] = spring(f, riding, c, W, g);
  }
  exchange->pack2(own_rhs.data(), rider_reaction.data(), group_reaction.data(), send);
  recv.resize(exchange->total2());
  MPI_Allgatherv(send.data(), int(send.size()), MPI_DOUBLE, recv.data(), exchange->count2().data(),
                 exchange->disp2().data(), MPI_DOUBLE, world);
  exchange->unpack2(recv.data(), rhs.data(), group_reaction.data(), work.data());
  if (driving()) {   // the start: the columns' accelerations are prescribed
    driven_accel(accel);
    iterations = 0;
  } else {
    iterations = columns->solve(rhs, accel, tolerance, MAX_ITER);
  }
  if (iterations < 0) {
    char msg[192];
    snprintf(msg, sizeof(msg), "Fix ice/water: the added-mass solve did not converge in %d iterations (the columns' "
             "masses differ too much: use fewer columns)", MAX_ITER);
    error->all(FLERR, msg);
  }
  // each atom's share of its column's water force P_c = M_c a_c - F_c (with the riders' reaction R_r:
  // P_c + R_r, as a_c solves for F_c + R_r) and of the group's springs' reaction
  for (int c : exchange->held()) {
    const double share = accel[c] - (F[c] - group_reaction[c]) / mass[c];
    for (int j = carried.first[c]; j < carried.first[c + 1]; j++) fy[3 * carried.list[j]] += carried.mass[j] * share;
  }
}

// which columns this rank holds atoms of, told to every rank (after each binning): the layout
// of post_force's messages; a list of (column, what it holds) a rank, not a flag per column
void FixIceWater::plan_exchange()
{
  const int n = columns->size(), ranks = comm->nprocs;
  std::vector<int> mine;
  for (int c = 0; c < n; c++) {
    const int bits = (carried.first[c + 1] > carried.first[c] ? IceWater::CARRIED : 0) |
                     (riding.first[c + 1] > riding.first[c] ? IceWater::RIDING : 0);
    if (bits) mine.insert(mine.end(), {c, bits});
  }
  std::vector<int> count(ranks), offset(ranks, 0);
  const int size = mine.size();
  MPI_Allgather(&size, 1, MPI_INT, count.data(), 1, MPI_INT, world);
  for (int r = 1; r < ranks; r++) offset[r] = offset[r - 1] + count[r - 1];
  std::vector<int> entries(offset[ranks - 1] + count[ranks - 1]);
  MPI_Allgatherv(mine.data(), size, MPI_INT, entries.data(), count.data(), offset.data(), MPI_INT, world);
  for (int &c : count) c /= 2;   // pairs
  try {
    exchange.reset(new IceWater::Exchange(count, entries, n, comm->me));
  } catch (const std::invalid_argument &) {   // the same on every rank: they all hold `entries`
    error->all(FLERR, "Fix ice/water: a column holds no atom of the group (atoms deleted?); use fewer columns");
  }
}

// the springs of column c's atoms of b toward the column's W beyond their slack, added to f (an
// intact floe's atoms are all within it: f is touched only where one pulls); returns their sum of
// kappa stretch (kappa = g m)
double FixIceWater::spring(double **f, const Binned &b, int c, double W, double g)
{
  double reaction = 0.0;
  for (int j = b.first[c]; j < b.first[c + 1]; j++) {
    const double stretch = IceWater::slack_stretch(b.u[j] - W, b.gap[j]);
    if (stretch != 0.0) {
      const double pull = g * b.mass[j] * stretch;
      f[b.list[j]][1] -= pull;
      reaction += pull;
    }
  }
  return reaction;
}

bool FixIceWater::driving() const
{
  return !modes.empty() && (update->ntimestep - origin) * update->dt < start_T;
}

// W_c''(s) of the start (see the top of the file), s the time since the fix was defined: per mode
// A [(r'' - r w^2) cos(p - w tau) + 2 r' w sin(p - w tau)], p = k x_c + phase, tau = s - T, with
// cos(p - w tau) and sin(p - w tau) from the columns' cos p, sin p and two values per mode
void FixIceWater::driven_accel(std::vector<double> &a) const
{
  const int n = columns->size();
  const double s = (update->ntimestep - origin) * update->dt, q = M_PI / start_T;
  const double r = 0.5 * (1.0 - std::cos(q * s)), dr = 0.5 * q * std::sin(q * s), ddr = 0.5 * q * q * std::cos(q * s);
  std::fill(a.begin(), a.end(), 0.0);
  for (size_t j = 0; j < modes.size(); j++) {
    const Mode &m = modes[j];
    const double ct = std::cos(m.omega * (s - start_T)), st = std::sin(m.omega * (s - start_T));
    const double ac = m.A * (ddr - r * m.omega * m.omega), as = 2.0 * m.A * dr * m.omega;
    const double *C = &mode_cos[j * n], *S = &mode_sin[j * n];
    for (int c = 0; c < n; c++) {
      const double cosine = C[c] * ct + S[c] * st, sine = S[c] * ct - C[c] * st;   // of p - omega tau
      a[c] += ac * cosine + as * sine;
    }
  }
}

// the start's waves from FILE, one 'A k omega phase' per line ('#' comments), read on rank 0;
// each k a multiple of 2 pi / L so that the wave is periodic on the floe
void FixIceWater::read_modes(const char *file)
{
  std::vector<double> values;
  std::string problem;
  if (comm->me == 0) {
    FILE *fp = fopen(file, "r");
    if (!fp) problem = "cannot open it";
    char line[1024];
    for (int lineno = 1; fp && problem.empty() && fgets(line, sizeof(line), fp); lineno++) {
      char *hash = strchr(line, '#');
      if (hash) *hash = '\0';
      double v[4];
      char extra;
      const int got = sscanf(line, "%lf %lf %lf %lf %c", &v[0], &v[1], &v[2], &v[3], &extra);
      if (got == EOF || got == -1) continue;
      const double turns = v[1] * domain->xprd / (2.0 * M_PI);
      if (got != 4 || !(v[0] >= 0.0) || !(v[1] > 0.0) || !(v[2] >= 0.0) || !std::isfinite(v[3]))
        problem = "line " + std::to_string(lineno) + " is not 'A k omega phase' with A >= 0, k > 0, omega >= 0";
      else if (std::fabs(turns - std::round(turns)) > 1e-6 * std::fmax(1.0, turns))
        problem = "line " + std::to_string(lineno) + ": k is not a multiple of 2 pi / L (L = the box's x length)";
      else
        values.insert(values.end(), v, v + 4);
    }
    if (fp) fclose(fp);
    if (problem.empty() && values.empty()) problem = "it holds no mode";
  }
  int bad = !problem.empty(), count = values.size();
  MPI_Bcast(&bad, 1, MPI_INT, 0, world);
  if (bad) {
    if (comm->me == 0)
      error->one(FLERR, ("Illegal fix ice/water command: start modes file '" + std::string(file) + "': " + problem).c_str());
    MPI_Barrier(world);
  }
  MPI_Bcast(&count, 1, MPI_INT, 0, world);
  values.resize(count);
  MPI_Bcast(values.data(), count, MPI_DOUBLE, 0, world);
  modes.clear();
  for (int i = 0; i < count; i += 4) modes.push_back({values[i], values[i + 1], values[i + 2], values[i + 3]});
}

// the water's energies and the largest horizontal drift from the reference, once per step
void FixIceWater::energies()
{
  if (energy_step == update->ntimestep) return;
  energy_step = update->ntimestep;
  double **x = atom->x, **v = atom->v, *rmass = atom->rmass, *radius = atom->radius, **xref = ref->array_atom;
  int *mask = atom->mask;
  const int nlocal = atom->nlocal, n = columns->size();
  // from the atoms as they are (not post_force's grouping, which a command between runs may
  // have made stale on some ranks only): per column m u and m v_y of the group (u = y - y_ref)
  std::vector<double> mine(2 * n, 0.0), all(2 * n);
  double drift = 0.0, drift_all;
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const int c = column_of(xref[i][0]);
    mine[c] += rmass[i] * (x[i][1] - xref[i][1]);
    mine[n + c] += rmass[i] * v[i][1];
    double dx = std::fabs(x[i][0] - xref[i][0]);
    dx = std::fmod(dx, length);
    drift = std::fmax(drift, std::fmin(dx, length - dx));
  }
  MPI_Allreduce(mine.data(), all.data(), 2 * n, MPI_DOUBLE, MPI_SUM, world);
  MPI_Allreduce(&drift, &drift_all, 1, MPI_DOUBLE, MPI_MAX, world);
  std::vector<double> W(n), V(n);
  for (int c = 0; c < n; c++) {
    W[c] = all[c] / mass[c];
    V[c] = all[n + c] / mass[c];
  }
  // the springs' energy, sum_i kappa_i stretch(u_i - W_c)^2 / 2, kappa_i = G m_i / M_c, group and riders
  double springs = 0.0, springs_all;
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit) && !is_rider(mask[i])) continue;
    const int c = column_of(xref[i][0]);
    springs += columns->stiffness() / mass[c] * rmass[i] *
               IceWater::slack_energy(x[i][1] - xref[i][1] - W[c], slack * 2.0 * radius[i]);
  }
  MPI_Allreduce(&springs, &springs_all, 1, MPI_DOUBLE, MPI_SUM, world);
  energy[0] = columns->potential(W) + springs_all;
  energy[1] = columns->kinetic(V);
  energy[2] = drift_all / width;
}

double FixIceWater::compute_scalar()
{
  if (!columns) return 0.0;
  energies();
  return energy[0] + energy[1];
}

// [1] buoyancy energy, [2] kinetic energy of the added mass [J], [3] iterations of the last
// solve, [4] the largest horizontal drift of an atom from its reference x, in column widths
double FixIceWater::compute_vector(int m)
{
  if (!columns) return 0.0;
  if (m == 2) return iterations;
  energies();
  return m == 3 ? energy[2] : energy[m];
}

// {N, the step the fix was defined at, the columns' last accelerations}: the start and the next
// solve go on where an uninterrupted run would
void FixIceWater::write_restart(FILE *fp)
{
  std::vector<double> list = {double(accel.size()), double(origin)};
  list.insert(list.end(), accel.begin(), accel.end());
  list.push_back(own_ref && rider_bit ? 1.0 : 0.0);   // the own reference holds every atom (riders)
  if (comm->me == 0) ice_restart_write(fp, list.data(), list.size());
}

void FixIceWater::restart(char *buf)
{
  int32_t count = 1;   // the section's length, checked again with the magic and checksum below
  if (memcmp(buf, IceRestartSection::MAGIC, 8) == 0) memcpy(&count, buf + 8, 4);
  if (count < 2) count = 2;
  const double *list = ice_restart_read(buf, count, "Fix ice/water", id, error);
  origin = bigint(list[1]);
  const int n = int(list[0]);
  // {N, origin, N accelerations, whether the own reference holds every atom}; files written before
  // riders end with the accelerations (their reference held the group's atoms only)
  const bool all_referenced = count == n + 3 && list[n + 2] == 1.0;
  accel.assign(list + 2, list + 2 + std::min(n, int(count) - 2));
  if (own_ref && rider_bit && !all_referenced)
    error->all(FLERR, "Fix ice/water: the restart file's reference fix holds the rest positions of the fix's group "
               "only (it was written without 'riders'), so the riders have none: continue without 'riders', or "
               "start the run with them from a data file");
  if (ncolumns_asked && int(accel.size()) != ncolumns_asked)
    error->all(FLERR, "Fix ice/water: the restart file's column count differs from 'columns'");
}
