/* LIGGGHTS-ICE: bond_style ice (see bond_ice.h and docs/styles/bond_ice.md). */

#include "bond_ice.h"

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <string>
#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_ice_bond_history.h"
#include "ice_args.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neighbor.h"
#include "update.h"

using namespace LAMMPS_NS;
using namespace IceBond;

static const char HISTORY_ID[] = "ICE_BOND_HISTORY";
// bonds ahead whose history slot and partner atom the force loop asks the cache for: the slots
// lie 1 kB apart in the atoms' rows and the partners are scattered, which hardware prefetch
// does not follow
static const int PREFETCH = 8;

BondIce::BondIce(LAMMPS *lmp) :
  Bond(lmp), pairing_(SEED), quasi2d_(false), breakable_(true), seed_(12345), hist_(NULL),
  log_events_(false)
{
  writedata = 0;   // coefficients come from the deck: a data file with 'Bond Coeffs' would need
                   // bond_style before read_data
}

BondIce::~BondIce()
{
  if (allocated) memory->destroy(setflag);
}

void BondIce::allocate()
{
  allocated = 1;
  const int n = atom->nbondtypes;
  memory->create(setflag, n + 1, "bond:setflag");
  for (int i = 1; i <= n; i++) setflag[i] = 0;
  Coeffs zero = {0.0, 0.0, 0.0, 0.0};
  coeffs_.assign(n + 1, zero);
  weibull_.assign(n + 1, 0.0);
}

/* bond_style ice [moments seed|potyondy] [quasi2d yes|no] [breakage yes|no] [seed N] */
void BondIce::settings(int narg, char **arg)
{
  for (int iarg = 0; iarg < narg; iarg += 2) {
    ice_need_value(error, "bond_style ice", iarg, narg, arg);
    const char *key = arg[iarg], *val = arg[iarg + 1];
    if (strcmp(key, "moments") == 0) {
      if (strcmp(val, "seed") == 0) pairing_ = SEED;
      else if (strcmp(val, "potyondy") == 0) pairing_ = POTYONDY;
      else error->all(FLERR, "Illegal bond_style ice command: 'moments' must be 'seed' or 'potyondy'");
    } else if (strcmp(key, "quasi2d") == 0 || strcmp(key, "breakage") == 0) {
      bool on = false;
      if (strcmp(val, "yes") == 0) on = true;
      else if (strcmp(val, "no") == 0) on = false;
      else {
        std::string msg = std::string("Illegal bond_style ice command: '") + key + "' must be 'yes' or 'no'";
        error->all(FLERR, msg.c_str());
      }
      if (key[0] == 'q') quasi2d_ = on;
      else breakable_ = on;
    } else if (strcmp(key, "seed") == 0) {
      seed_ = force->inumeric(FLERR, val);
      if (seed_ <= 0) error->all(FLERR, "Illegal bond_style ice command: 'seed' must be a positive integer");
    } else {
      ice_unknown_keyword(error, "bond_style ice", key, "moments, quasi2d, breakage, seed");
    }
  }
}

/* bond_coeff N kn ks sigma_max tau_max [weibull m]
   bond_coeff N youngs E D [poisson nu] [strength f] [weibull m]   (seed Eqs. 12-13) */
void BondIce::coeff(int narg, char **arg)
{
  if (narg < 2) error->all(FLERR, "Incorrect args for bond coefficients: bond_coeff N kn ks sigma_max tau_max, "
                           "or bond_coeff N youngs E D");
  if (!allocated) allocate();
  int ilo, ihi;
  force->bounds(arg[0], atom->nbondtypes, ilo, ihi);

  Coeffs c;
  double weibull = 0.0;
  int iarg;
  if (strcmp(arg[1], "youngs") == 0) {
    if (narg < 4) error->all(FLERR, "Incorrect args for bond coefficients: bond_coeff N youngs E D [poisson nu] "
                             "[strength f] [weibull m]");
    const double E = force->numeric(FLERR, arg[2]);
    const double D = force->numeric(FLERR, arg[3]);
    if (E <= 0.0 || D <= 0.0) error->all(FLERR, "Incorrect args for bond coefficients: youngs E D needs E > 0 and D > 0");
    double nu = 0.25, f = 0.001;
    for (iarg = 4; iarg < narg; iarg += 2) {
      if (iarg + 1 >= narg) break;
      if (strcmp(arg[iarg], "poisson") == 0) nu = force->numeric(FLERR, arg[iarg + 1]);
      else if (strcmp(arg[iarg], "strength") == 0) f = force->numeric(FLERR, arg[iarg + 1]);
      else if (strcmp(arg[iarg], "weibull") == 0) weibull = force->numeric(FLERR, arg[iarg + 1]);
      else break;
    }
    if (nu <= -1.0 || nu >= 0.5) error->all(FLERR, "Incorrect args for bond coefficients: poisson must lie in (-1, 0.5)");
    if (f <= 0.0) error->all(FLERR, "Incorrect args for bond coefficients: strength must be > 0");
    c.kn = E / D;                       // Eq. 12
    c.ks = c.kn / (2.0 * (1.0 + nu));   // k^s = k^n / 2(1+nu): 0.4 k^n for nu = 0.25
    c.sigma_max = c.tau_max = f * E;    // Eq. 13
  } else {
    if (narg < 5) error->all(FLERR, "Incorrect args for bond coefficients: bond_coeff N kn ks sigma_max tau_max "
                             "[weibull m]");
    c.kn = force->numeric(FLERR, arg[1]);
    c.ks = force->numeric(FLERR, arg[2]);
    c.sigma_max = force->numeric(FLERR, arg[3]);
    c.tau_max = force->numeric(FLERR, arg[4]);
    if (c.kn <= 0.0 || c.ks <= 0.0) error->all(FLERR, "Incorrect args for bond coefficients: kn and ks must be > 0");
    if (c.sigma_max <= 0.0 || c.tau_max <= 0.0)
      error->all(FLERR, "Incorrect args for bond coefficients: sigma_max and tau_max must be > 0 "
                 "(use 'bond_style ice breakage no' for unbreakable bonds)");
    for (iarg = 5; iarg + 1 < narg && strcmp(arg[iarg], "weibull") == 0; iarg += 2)
      weibull = force->numeric(FLERR, arg[iarg + 1]);
  }
  if (iarg < narg) {
    std::string msg = std::string("Incorrect args for bond coefficients: unexpected '") + arg[iarg] +
                      "' (optional keywords: poisson, strength, weibull, each with a value)";
    error->all(FLERR, msg.c_str());
  }
  if (weibull < 0.0) error->all(FLERR, "Incorrect args for bond coefficients: weibull modulus must be > 0");

  for (int i = ilo; i <= ihi; i++) {
    coeffs_[i] = c;
    weibull_[i] = weibull;
    setflag[i] = 1;
  }
}

FixIceBondHistory *BondIce::history()
{
  if (hist_) return hist_;
  int ifix = modify->find_fix(HISTORY_ID);
  if (ifix < 0) {
    char nslots[32], nvals[32];
    snprintf(nslots, sizeof(nslots), "%d", atom->bond_per_atom);
    snprintf(nvals, sizeof(nvals), "%d", int(NHISTORY));
    char *args[5] = {(char *) HISTORY_ID, (char *) "all", (char *) "ice/bond/history", nslots, nvals};
    modify->add_fix(5, args);
    ifix = modify->find_fix(HISTORY_ID);
  }
  hist_ = static_cast<FixIceBondHistory *>(modify->fix[ifix]);
  if (hist_->slots() != atom->bond_per_atom)
    error->all(FLERR, "Bond style ice: the bond history has another number of bond slots per atom "
               "than this system ('extra bond per atom' changed)");
  return hist_;
}

void BondIce::init_style()
{
  if (!atom->molecular || !atom->radius_flag || !atom->omega_flag || !atom->torque_flag)
    error->all(FLERR, "Bond style ice requires atoms with bonds, radius, omega and torque: "
               "use 'atom_style hybrid granular molecular'");
  if (!force->newton_bond)
    error->all(FLERR, "Bond style ice requires newton_bond on: use 'newton off on' with pair gran");
  if (!comm->ghost_velocity)
    error->all(FLERR, "Bond style ice requires ghost velocities: use 'communicate single vel yes'");
  if (quasi2d_ && update->whichflag && !modify->find_fix_style("ice/2d", 0))   // checked for runs
    error->all(FLERR, "Bond style ice quasi2d yes leaves out the twisting moment: it needs "
               "'fix ID all ice/2d' to keep the layer in the x-y plane");
  hist_ = NULL;  // the fix may have been re-created (e.g. by read_restart)
  FixIceBondHistory *h = history();
  // bonds read from a data file count as created
  if (h->created < atom->nbonds + h->broken) h->created = atom->nbonds + h->broken;
}

// Strength factor of one bond: 1, or a Weibull variate of modulus m and mean 1, drawn from the
// bond's two IDs and the seed, so it does not depend on ranks or on the order of creation.
double BondIce::strength_factor(int type, int tag_lo, int tag_hi) const
{
  const double m = weibull_[type];
  if (m <= 0.0) return 1.0;
  unsigned long long z = (unsigned long long) seed_ * 0x9E3779B97F4A7C15ULL ^
                         ((unsigned long long) tag_lo << 32 | (unsigned) tag_hi);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;   // splitmix64 finaliser
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  z ^= z >> 31;
  const double u = ((z >> 11) + 0.5) * (1.0 / 9007199254740992.0);   // in (0, 1)
  return std::pow(-std::log(u), 1.0 / m) / std::tgamma(1.0 + 1.0 / m);
}

// bondlist entry -> slot of the bond on its storing atom (bondlist[n][0], newton_bond on)
void BondIce::map_slots()
{
  int **bondlist = neighbor->bondlist;
  const int nbondlist = neighbor->nbondlist;
  int *tag = atom->tag;
  int *num_bond = atom->num_bond;
  int **bond_atom = atom->bond_atom;
  slot_.resize(nbondlist);
  for (int n = 0; n < nbondlist; n++) {
    const int i1 = bondlist[n][0], partner = tag[bondlist[n][1]];
    int m = 0;
    while (m < num_bond[i1] && bond_atom[i1][m] != partner) m++;
    if (m == num_bond[i1]) error->one(FLERR, "Bond style ice: bond list and atom bonds disagree");
    slot_[n] = m;
  }
}

void BondIce::compute(int eflag, int vflag)
{
  if (eflag || vflag) ev_setup(eflag, vflag);
  else evflag = 0;
  if (neighbor->ago == 0 || (int) slot_.size() != neighbor->nbondlist) map_slots();
  if (quasi2d_) {
    if (breakable_) compute_bonds<false, true>();
    else compute_bonds<false, false>();
  } else {
    if (breakable_) compute_bonds<true, true>();
    else compute_bonds<true, false>();
  }
  if (breakable_) remove_broken();
}

// Bond n of the neighbor list: i = the atom with the lower ID (a), j the other (b), their
// kinematics and the bond's history, so results do not depend on which atom stores the bond.
void BondIce::pair_state(int n, int &a, int &b, Kinematics &p, History &h)
{
  double **x = atom->x, **v = atom->v, **omega = atom->omega;
  double *radius = atom->radius;
  int *tag = atom->tag;
  int **bondlist = neighbor->bondlist;
  a = bondlist[n][0];
  b = bondlist[n][1];
  unpack_history(hist_->slot(a, slot_[n]), h);
  if (tag[a] > tag[b]) std::swap(a, b);
  p.xi = Vec(x[a][0], x[a][1], x[a][2]);
  p.xj = Vec(x[b][0], x[b][1], x[b][2]);
  p.vi = Vec(v[a][0], v[a][1], v[a][2]);
  p.vj = Vec(v[b][0], v[b][1], v[b][2]);
  p.wi = Vec(omega[a][0], omega[a][1], omega[a][2]);
  p.wj = Vec(omega[b][0], omega[b][1], omega[b][2]);
  p.ri = radius[a];
  p.rj = radius[b];
  if (h.strength == 0.0) h.strength = strength_factor(bondlist[n][2], tag[a], tag[b]);
}

template <bool Twist, bool Breakable>
void BondIce::compute_bonds()
{
  double **f = atom->f, **torque = atom->torque;
  int *tag = atom->tag;
  int **bondlist = neighbor->bondlist;
  const int nbondlist = neighbor->nbondlist;
  // setup() re-evaluates forces at an unchanged state: no increment then, so a run split in
  // two (or continued from a restart) follows the same path as one run
  const double dt = update->setupflag ? 0.0 : update->dt;
  broken_.clear();
  nbroken_mode_[TENSILE] = nbroken_mode_[SHEAR] = 0;

  int a, b;
  Kinematics p;
  History h;
  Result r;
  double **x = atom->x, **v = atom->v, **omega = atom->omega;
  for (int n = 0; n < nbondlist; n++) {
    if (n + PREFETCH < nbondlist) {   // the history slot and the partner of a bond ahead
      const int *ahead = bondlist[n + PREFETCH];
      const double *slot = hist_->slot(ahead[0], slot_[n + PREFETCH]);
      __builtin_prefetch(slot, 1);
      __builtin_prefetch(slot + NHISTORY - 1, 1);
      __builtin_prefetch(x[ahead[1]]);
      __builtin_prefetch(v[ahead[1]]);
      __builtin_prefetch(omega[ahead[1]]);
      __builtin_prefetch(f[ahead[1]], 1);
      __builtin_prefetch(torque[ahead[1]], 1);
    }
    pair_state(n, a, b, p, h);
    step<Twist, Breakable>(coeffs_[bondlist[n][2]], pairing_, p, dt, h, r);

    if (Breakable && r.mode != INTACT) {
      broken_.push_back(n);
      nbroken_mode_[r.mode]++;
      if (log_events_) {
        IceBreakEvent e;
        e.step = update->ntimestep;
        e.time = update->get_cur_time();
        e.tag_i = tag[a];
        e.tag_j = tag[b];
        const Vec c = p.xi + contact_offset(r.d, p.ri, p.rj) * r.n;
        for (int k = 0; k < 3; k++) {
          e.x[k] = c[k];
          e.n[k] = r.n[k];
          e.xi[k] = p.xi[k];
          e.xj[k] = p.xj[k];
        }
        e.mode = r.mode;
        e.sigma = r.sigma;
        e.tau = r.tau;
        event_log_.push_back(e);
      }
      continue;   // removed with all its forces and moments in the step it breaks
    }
    pack_history(h, hist_->slot(bondlist[n][0], slot_[n]));
    for (int k = 0; k < 3; k++) {
      f[a][k] += r.fi[k];
      f[b][k] -= r.fi[k];
      torque[a][k] += r.ti[k];
      torque[b][k] += r.tj[k];
    }
    if (evflag) {
      const double del[3] = {-r.d * r.n[0], -r.d * r.n[1], -r.d * r.n[2]};   // x_i - x_j
      const double fi[3] = {r.fi[0], r.fi[1], r.fi[2]};
      const double e = eflag_either ? IceBond::energy(coeffs_[bondlist[n][2]], pairing_, Section(p.ri, p.rj), r.fn, h) : 0.0;
      ev_tally_xyz(a, b, e, fi, del);
    }
  }
}

void BondIce::bond_values(int n, IceBondValues &out)
{
  if ((int) slot_.size() != neighbor->nbondlist) map_slots();
  int a, b;
  Kinematics p;
  History h;
  Result r;
  pair_state(n, a, b, p, h);
  const int type = neighbor->bondlist[n][2];
  step<true, false>(coeffs_[type], pairing_, p, 0.0, h, r);   // no increment: the state now
  const Section sec(p.ri, p.rj);
  out.tag_i = atom->tag[a];
  out.tag_j = atom->tag[b];
  out.type = type;
  for (int k = 0; k < 3; k++) {
    out.xi[k] = p.xi[k];
    out.xj[k] = p.xj[k];
  }
  out.length = r.d;
  out.strain = (r.d - h.r0) / h.r0;
  out.fn = r.fn;
  out.fs = h.fs.norm();
  out.mb = h.mb.norm();
  out.mt = h.mt;
  stresses(sec, r.fn, h, out.sigma, out.tau);
}

// Take this step's broken bonds out of the atoms' bond lists, their history slots and the
// neighbor bond list, and update the global counters.
void BondIce::remove_broken()
{
  int **bondlist = neighbor->bondlist;
  int *num_bond = atom->num_bond;
  int **bond_atom = atom->bond_atom;
  int **bond_type = atom->bond_type;
  int *tag = atom->tag;

  int local[3] = {(int) broken_.size(), nbroken_mode_[TENSILE], nbroken_mode_[SHEAR]};
  int global[3];
  MPI_Allreduce(local, global, 3, MPI_INT, MPI_SUM, world);
  if (global[0] == 0) return;

  for (size_t k = 0; k < broken_.size(); k++) {
    const int n = broken_[k];
    const int i1 = bondlist[n][0], partner = tag[bondlist[n][1]];
    int m = 0;
    while (bond_atom[i1][m] != partner) m++;
    hist_->remove_slot(i1, m);
    const int last = num_bond[i1] - 1;
    bond_atom[i1][m] = bond_atom[i1][last];
    bond_type[i1][m] = bond_type[i1][last];
    num_bond[i1] = last;
    bondlist[n][2] = -1;   // marked; compacted below
  }
  int kept = 0;
  for (int n = 0; n < neighbor->nbondlist; n++) {
    if (bondlist[n][2] < 0) continue;
    if (kept != n) for (int c = 0; c < 4; c++) bondlist[kept][c] = bondlist[n][c];
    kept++;
  }
  neighbor->nbondlist = kept;
  map_slots();

  atom->nbonds -= global[0];
  hist_->broken += global[0];
  hist_->tensile += global[1];
  hist_->shear += global[2];
}

// Energy and virial of a non-central bond: F_i on i, -F_i on j, del = x_i - x_j.
void BondIce::ev_tally_xyz(int i, int j, double ebond, const double *fi, const double *del)
{
  if (eflag_either) {
    if (eflag_global) energy += ebond;
    if (eflag_atom) {
      eatom[i] += 0.5 * ebond;
      eatom[j] += 0.5 * ebond;
    }
  }
  if (vflag_either) {
    double v[6];
    v[0] = del[0] * fi[0];
    v[1] = del[1] * fi[1];
    v[2] = del[2] * fi[2];
    v[3] = 0.5 * (del[0] * fi[1] + del[1] * fi[0]);
    v[4] = 0.5 * (del[0] * fi[2] + del[2] * fi[0]);
    v[5] = 0.5 * (del[1] * fi[2] + del[2] * fi[1]);
    if (vflag_global)
      for (int k = 0; k < 6; k++) virial[k] += v[k];
    if (vflag_atom)
      for (int k = 0; k < 6; k++) {
        vatom[i][k] += 0.5 * v[k];
        vatom[j][k] += 0.5 * v[k];
      }
  }
}

double BondIce::equilibrium_distance(int)
{
  return 0.0;   // each bond has its own rest length, taken when it is created
}

// Settings and coefficients go into the restart file, so read_restart needs no bond_style line.
void BondIce::write_restart(FILE *fp)
{
  int settings[4] = {pairing_, quasi2d_ ? 1 : 0, breakable_ ? 1 : 0, seed_};
  fwrite(settings, sizeof(int), 4, fp);
  const int n = atom->nbondtypes;
  for (int i = 1; i <= n; i++) {
    double c[5] = {coeffs_[i].kn, coeffs_[i].ks, coeffs_[i].sigma_max, coeffs_[i].tau_max, weibull_[i]};
    fwrite(c, sizeof(double), 5, fp);
  }
}

void BondIce::read_restart(FILE *fp)
{
  allocate();
  const int n = atom->nbondtypes;
  int settings[4];
  std::vector<double> c(5 * (n + 1));
  if (comm->me == 0) {
    if (fread(settings, sizeof(int), 4, fp) != 4 ||
        fread(&c[5], sizeof(double), 5 * n, fp) != (size_t) 5 * n)
      error->one(FLERR, "Bond style ice: restart file is truncated");
  }
  MPI_Bcast(settings, 4, MPI_INT, 0, world);
  MPI_Bcast(&c[0], 5 * (n + 1), MPI_DOUBLE, 0, world);
  pairing_ = settings[0];
  quasi2d_ = settings[1] != 0;
  breakable_ = settings[2] != 0;
  seed_ = settings[3];
  for (int i = 1; i <= n; i++) {
    Coeffs k = {c[5 * i], c[5 * i + 1], c[5 * i + 2], c[5 * i + 3]};
    coeffs_[i] = k;
    weibull_[i] = c[5 * i + 4];
    setflag[i] = 1;
  }
}

double BondIce::single(int, double, int, int, double &)
{
  error->all(FLERR, "Bond style ice keeps per-bond history: it has no single(); "
             "use compute ice/bond/local for per-bond values");
  return 0.0;
}

double BondIce::memory_usage()
{
  return Bond::memory_usage() + slot_.capacity() * sizeof(int);
}
