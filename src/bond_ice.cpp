/* LIGGGHTS-ICE: bond_style ice (see bond_ice.h and docs/styles/bond_ice.md). */

#include "bond_ice.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstdint>
#include <cstring>
#include <string>
#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_ice_bond_history.h"
#include "fix_ice_contact_energy.h"
#include "fix_property_atom.h"
#include "ice_args.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neighbor.h"
#include "pair_gran_ice.h"
#include "update.h"

using namespace LAMMPS_NS;
using namespace IceBond;

static const char HISTORY_ID[] = "ICE_BOND_HISTORY";

// A bond's history rows: in space IceBond::NHISTORY values (r0, fs[3], mb[3], mt, strength, as
// unpack_history reads them); in the plane (quasi2d) the five a layer can have nonzero.
enum { P_R0 = 0, P_FS = 1, P_MB = 3, P_STRENGTH = 4 };   // the plane's rows: fs x y, mb z
static const int PLANE_FROM_SPACE[NHISTORY_PLANE] = {0, 1, 2, 6, 8};   // plane value q: space value
static const int SPACE_FROM_PLANE[NHISTORY] = {0, 1, 2, -1, -1, -1, 3, -1, 4};   // -1: zero

// The force loop: each step the atoms' kinematics are copied into records of a few doubles
// (IceRecords::Records: one cache line in the plane), then the bonds run in batches of W, one block of
// the history's rows each, in three passes: the lanes' atoms and coefficients (gather), the
// lanes stepped LANES at a time with their atoms' records transposed into Packs (IceBond::step
// or step_plane on IceSimd::Pack: SIMD) on the block's history in place, the forces scattered.
// The passes also keep the chains of dependent roots and divisions of one bond from stalling
// the loads of the next.
namespace LAMMPS_NS {
namespace IceBond {
enum { W = FixIceBondHistory::BLOCK };   // a multiple of LANES
using IceRecords::Record;   // an atom's record (ice_atom_records.h)
enum { FI = 0, TI = 3, TJ = 6, AXIS = 9, LENGTH = 12, FN = 13, SIGMA = 14, TAU = 15, MODE = 16,
       NRES = 17 };   // result rows
struct Batch {
  const int *pairs;   // lane l's atoms i (lower ID) and j: pairs[2 l], pairs[2 l + 1]
  int padded[2 * W];  // the last batch's pairs, padded to whole packs
  double coef[4][W], res[NRES][W];
};
}
}

namespace {
using IceSimd::Pack;
using IceSimd::LANES;
static_assert(W % LANES == 0, "a history block holds whole packs of bonds");

inline Pack load(const double *p)
{
  Pack r;
  __builtin_memcpy(&r.v, p, sizeof(r.v));
  return r;
}

inline void store(const Pack &v, double *p) { __builtin_memcpy(p, &v.v, sizeof(v.v)); }

inline Vec3<Pack> load_vec(const double (*rows)[W], int row, int g)
{
  return Vec3<Pack>(load(rows[row] + g), load(rows[row + 1] + g), load(rows[row + 2] + g));
}

inline void store_vec(const Vec3<Pack> &v, double (*rows)[W], int row, int g)
{
  for (int k = 0; k < 3; k++) store(v[k], rows[row + k] + g);
}

// The lanes up to the next multiple of LANES repeat lane 0's atoms and coefficients.
void pad_lanes(Batch &B, int nlanes)
{
  if (nlanes % LANES == 0) return;
  for (int l = 0; l < nlanes; l++) B.padded[2 * l] = B.pairs[2 * l], B.padded[2 * l + 1] = B.pairs[2 * l + 1];
  for (int l = nlanes; l % LANES; l++) {
    B.padded[2 * l] = B.pairs[0];
    B.padded[2 * l + 1] = B.pairs[1];
    for (int q = 0; q < 4; q++) B.coef[q][l] = B.coef[q][0];
  }
  B.pairs = B.padded;
}

// Coefficients of lanes [g, g + LANES): the batch's rows, or `uniform` for every lane.
inline CoeffsT<Pack> lane_coeffs(const Batch &B, const Coeffs *uniform, int g)
{
  if (uniform) return {Pack(uniform->kn), Pack(uniform->ks), Pack(uniform->sigma_max), Pack(uniform->tau_max)};
  return {load(B.coef[0] + g), load(B.coef[1] + g), load(B.coef[2] + g), load(B.coef[3] + g)};
}

inline void store_common(const Pack &d, const Pack &fn, const Pack &sigma, const Pack &tau, const Pack &mode,
                         Batch &B, int g)
{
  store(d, B.res[LENGTH] + g);
  store(fn, B.res[FN] + g);
  store(sigma, B.res[SIGMA] + g);
  store(tau, B.res[TAU] + g);
  store(mode, B.res[MODE] + g);
}

// The kernel's state of lanes [g, g + LANES) in space and in the plane: from the atoms' records
// and the history rows, and back (the plane leaves the z components of the force and the axis 0).
inline void store_vec2(const Vec2<Pack> &v, double (*rows)[W], int row, int g)
{
  store(v[0], rows[row] + g);
  store(v[1], rows[row + 1] + g);
  store(Pack(0.0), rows[row + 2] + g);
}

inline Vec3<Pack> record_vec(const Pack *r, int q) { return Vec3<Pack>(r[q], r[q + 1], r[q + 2]); }

inline void load_state(const Pack *ri, const Pack *rj, const double (*hist)[W], int g, KinematicsT<Pack> &p,
                       HistoryT<Pack> &h)
{
  typedef Record<false> R;
  p.xi = record_vec(ri, R::X);
  p.xj = record_vec(rj, R::X);
  p.vi = record_vec(ri, R::V);
  p.vj = record_vec(rj, R::V);
  p.wi = record_vec(ri, R::SPIN);
  p.wj = record_vec(rj, R::SPIN);
  p.ri = ri[R::R];
  p.rj = rj[R::R];
  h.r0 = load(hist[0] + g);
  h.fs = load_vec(hist, 1, g);
  h.mb = load_vec(hist, 4, g);
  h.mt = load(hist[7] + g);
  h.strength = load(hist[8] + g);
}

inline void load_state(const Pack *ri, const Pack *rj, const double (*hist)[W], int g, PlaneKinematicsT<Pack> &p,
                       PlaneHistoryT<Pack> &h)
{
  typedef Record<true> R;
  p.xi = Vec2<Pack>(ri[R::X], ri[R::X + 1]);
  p.xj = Vec2<Pack>(rj[R::X], rj[R::X + 1]);
  p.vi = Vec2<Pack>(ri[R::V], ri[R::V + 1]);
  p.vj = Vec2<Pack>(rj[R::V], rj[R::V + 1]);
  p.wi = ri[R::SPIN];
  p.wj = rj[R::SPIN];
  p.ri = ri[R::R];
  p.rj = rj[R::R];
  h.r0 = load(hist[P_R0] + g);
  h.fs = Vec2<Pack>(load(hist[P_FS] + g), load(hist[P_FS + 1] + g));
  h.mb = load(hist[P_MB] + g);
  h.strength = load(hist[P_STRENGTH] + g);
}

inline void store_state(const HistoryT<Pack> &h, const ResultT<Pack> &r, double (*hist)[W], Batch &B, int g)
{
  store(h.r0, hist[0] + g);
  store_vec(h.fs, hist, 1, g);
  store_vec(h.mb, hist, 4, g);
  store(h.mt, hist[7] + g);
  store_vec(r.fi, B.res, FI, g);
  store_vec(r.ti, B.res, TI, g);
  store_vec(r.tj, B.res, TJ, g);
  store_vec(r.n, B.res, AXIS, g);
}

inline void store_state(const PlaneHistoryT<Pack> &h, const PlaneResultT<Pack> &r, double (*hist)[W], Batch &B,
                        int g)
{
  store(h.r0, hist[P_R0] + g);
  store(h.fs[0], hist[P_FS] + g);
  store(h.fs[1], hist[P_FS + 1] + g);
  store(h.mb, hist[P_MB] + g);
  store_vec2(r.fi, B.res, FI, g);
  store(r.ti, B.res[TI + 2] + g);
  store(r.tj, B.res[TJ + 2] + g);
  store_vec2(r.n, B.res, AXIS, g);
}

template <bool Breakable>
inline void kernel(const CoeffsT<Pack> &c, int pairing, const KinematicsT<Pack> &p, double dt, HistoryT<Pack> &h,
                   ResultT<Pack> &r)
{
  step<Breakable>(c, pairing, p, dt, h, r);
}

template <bool Breakable>
inline void kernel(const CoeffsT<Pack> &c, int pairing, const PlaneKinematicsT<Pack> &p, double dt,
                   PlaneHistoryT<Pack> &h, PlaneResultT<Pack> &r)
{
  step_plane<Breakable>(c, pairing, p, dt, h, r);
}

template <bool Plane> struct KernelTypes;
template <> struct KernelTypes<false> {
  typedef KinematicsT<Pack> Kinematics;
  typedef HistoryT<Pack> History;
  typedef ResultT<Pack> Result;
};
template <> struct KernelTypes<true> {
  typedef PlaneKinematicsT<Pack> Kinematics;
  typedef PlaneHistoryT<Pack> History;
  typedef PlaneResultT<Pack> Result;
};

// One step of lanes [0, nlanes) of the batch on its block of history rows: IceBond::step, or
// step_plane for a layer in the x-y plane (ICE_SIMD_TARGETS: for the baseline and for AVX2).
template <bool Plane, bool Breakable>
ICE_SIMD_TARGETS void step_batch(Batch &B, const double *records, double (*hist)[W], int nlanes,
                                 const Coeffs *uniform, int pairing, double dt)
{
  typedef Record<Plane> R;
  typedef KernelTypes<Plane> K;
  pad_lanes(B, nlanes);
  for (int g = 0; g < nlanes; g += LANES) {
    Pack ri[R::SIZE], rj[R::SIZE];
    IceRecords::load<R::SIZE>(records, B.pairs + 2 * g, 2, ri);
    IceRecords::load<R::SIZE>(records, B.pairs + 2 * g + 1, 2, rj);
    typename K::Kinematics p;
    typename K::History h;
    typename K::Result r;
    load_state(ri, rj, hist, g, p, h);
    kernel<Breakable>(lane_coeffs(B, uniform, g), pairing, p, dt, h, r);
    store_state(h, r, hist, B, g);
    store_common(r.d, r.fn, r.sigma, r.tau, r.mode, B, g);
  }
}

inline Vec atom_vec(double **array, int i) { return Vec(array[i][0], array[i][1], array[i][2]); }
}  // namespace

BondIce::BondIce(LAMMPS *lmp) :
  Bond(lmp), pairing_(SEED), quasi2d_(false), plane_groupbits_(0), contact_ledger_(NULL), breakable_(true),
  seed_(12345), hist_(NULL),
  log_events_(false), batch_(new Batch())
{
  scale_fix_[0] = scale_fix_[1] = NULL;
  writedata = 0;   // coefficients come from the deck: a data file with 'Bond Coeffs' would need
                   // bond_style before read_data
}

BondIce::~BondIce()
{
  delete batch_;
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

/* bond_style ice [moments seed|potyondy] [quasi2d yes|no] [breakage yes|no] [seed N]
                 [stiffness_scale NAME|none] [strength_scale NAME|none] */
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
      seed_ = ice_integer(error, "bond_style ice", "seed", val);
      if (seed_ <= 0) error->all(FLERR, "Illegal bond_style ice command: 'seed' must be a positive integer");
    } else if (strcmp(key, "stiffness_scale") == 0 || strcmp(key, "strength_scale") == 0) {
      scale_name_[strcmp(key, "strength_scale") == 0 ? 1 : 0] = strcmp(val, "none") == 0 ? "" : val;
    } else {
      ice_unknown_keyword(error, "bond_style ice", key,
                          "moments, quasi2d, breakage, seed, stiffness_scale, strength_scale");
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
  char *end = NULL;
  const long type = strtol(arg[0], &end, 10);
  if (*end == '\0' && (type < 1 || type > atom->nbondtypes)) {
    char str[256];
    snprintf(str, sizeof(str), "Incorrect args for bond coefficients: bond type %s is not in 1..%d (the data "
             "file's 'N bond types')", arg[0], atom->nbondtypes);
    error->all(FLERR, str);
  }
  int ilo, ihi;
  force->bounds(arg[0], atom->nbondtypes, ilo, ihi);

  Coeffs c;
  double weibull = 0.0;
  int iarg;
  if (strcmp(arg[1], "youngs") == 0) {
    if (narg < 4) error->all(FLERR, "Incorrect args for bond coefficients: bond_coeff N youngs E D [poisson nu] "
                             "[strength f] [weibull m]");
    const double E = ice_number(error, "bond_coeff", "E", arg[2]);
    const double D = ice_number(error, "bond_coeff", "D", arg[3]);
    if (E <= 0.0 || D <= 0.0) error->all(FLERR, "Incorrect args for bond coefficients: youngs E D needs E > 0 and D > 0");
    double nu = 0.25, f = 0.001;
    for (iarg = 4; iarg < narg; iarg += 2) {
      if (iarg + 1 >= narg) break;
      if (strcmp(arg[iarg], "poisson") == 0) nu = ice_number(error, "bond_coeff", "poisson", arg[iarg + 1]);
      else if (strcmp(arg[iarg], "strength") == 0) f = ice_number(error, "bond_coeff", "strength", arg[iarg + 1]);
      else if (strcmp(arg[iarg], "weibull") == 0) weibull = ice_number(error, "bond_coeff", "weibull", arg[iarg + 1]);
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
    c.kn = ice_number(error, "bond_coeff", "kn", arg[1]);
    c.ks = ice_number(error, "bond_coeff", "ks", arg[2]);
    c.sigma_max = ice_number(error, "bond_coeff", "sigma_max", arg[3]);
    c.tau_max = ice_number(error, "bond_coeff", "tau_max", arg[4]);
    if (c.kn <= 0.0 || c.ks <= 0.0) error->all(FLERR, "Incorrect args for bond coefficients: kn and ks must be > 0");
    if (c.sigma_max <= 0.0 || c.tau_max <= 0.0)
      error->all(FLERR, "Incorrect args for bond coefficients: sigma_max and tau_max must be > 0 "
                 "(use 'bond_style ice breakage no' for unbreakable bonds)");
    for (iarg = 5; iarg + 1 < narg && strcmp(arg[iarg], "weibull") == 0; iarg += 2)
      weibull = ice_number(error, "bond_coeff", "weibull", arg[iarg + 1]);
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
  if (ifix < 0 && atom->bond_per_atom < 1)
    error->all(FLERR, "Bond style ice needs room for bonds on each atom: give the data file's header "
               "'N extra bond per atom' with N >= 1 (input/common/empty_box.data has 16)");
  if (ifix < 0) {
    char nvals[32];
    snprintf(nvals, sizeof(nvals), "%d", history_values());
    char *args[4] = {(char *) HISTORY_ID, (char *) "all", (char *) "ice/bond/history", nvals};
    modify->add_fix(4, args);
    ifix = modify->find_fix(HISTORY_ID);
  }
  hist_ = static_cast<FixIceBondHistory *>(modify->fix[ifix]);
  // a history of the other form: bond_style re-issued with the other quasi2d, or a restart file
  // of it or of a version that kept every bond in the space form
  if (hist_->values() == NHISTORY && quasi2d_) hist_->change_values(NHISTORY_PLANE, PLANE_FROM_SPACE);
  if (hist_->values() == NHISTORY_PLANE && !quasi2d_) hist_->change_values(NHISTORY, SPACE_FROM_PLANE);
  if (hist_->values() != history_values()) {
    char str[160];
    snprintf(str, sizeof(str), "Bond style ice: the bond history holds %d values per bond, neither %d (space) "
             "nor %d (quasi2d)", hist_->values(), int(NHISTORY), int(NHISTORY_PLANE));
    error->all(FLERR, str);
  }
  return hist_;
}

void BondIce::init_style()
{
  if (force->bond != this)
    error->all(FLERR, "Bond style ice cannot be a sub-style of bond_style hybrid: its per-bond history and "
               "force loop take the whole bond list; use bond_style ice alone (bond types with their own "
               "bond_coeff for different ice)");
  if (!atom->molecular || !atom->radius_flag || !atom->omega_flag || !atom->torque_flag)
    error->all(FLERR, "Bond style ice requires atoms with bonds, radius, omega and torque: "
               "use 'atom_style hybrid granular molecular'");
  if (!force->newton_bond)
    error->all(FLERR, "Bond style ice requires newton_bond on: use 'newton off on' with pair gran");
  if (!comm->ghost_velocity)
    error->all(FLERR, "Bond style ice requires ghost velocities: use 'communicate single vel yes'");
  plane_groupbits_ = 0;   // the atoms that fixes ice/2d keep in the plane
  for (int k = 0; quasi2d_ && k < modify->n_fixes_style_strict("ice/2d"); k++)
    plane_groupbits_ |= modify->find_fix_style_strict("ice/2d", k)->groupbit;
  if (quasi2d_ && update->whichflag && !plane_groupbits_)   // checked for runs
    error->all(FLERR, "Bond style ice quasi2d yes leaves out the twisting moment: it needs "
               "'fix ID all ice/2d' to keep the layer in the x-y plane");
  for (int k = 0; k < 2; k++) {   // the per-atom factors (fix property/atom scalars, with ghosts)
    scale_fix_[k] = NULL;
    if (scale_name_[k].empty()) continue;
    const char *key = k ? "strength_scale" : "stiffness_scale";
    Fix *f = modify->find_fix_property(scale_name_[k].c_str(), "property/atom", "scalar", 0, 0, "bond_style ice", false);
    if (!f) {
      const std::string msg = std::string("Bond style ice: ") + key + " '" + scale_name_[k] + "' is no per-atom scalar: "
                              "define it first, e.g. 'fix " + scale_name_[k] + " all property/atom " + scale_name_[k] +
                              " scalar yes yes no 1.0' (ghost values on), then 'set ... property/atom " +
                              scale_name_[k] + " VALUE'";
      error->all(FLERR, msg.c_str());
    }
    if (!f->comm_forward) {
      const std::string msg = std::string("Bond style ice: the fix property/atom of ") + key + " '" + scale_name_[k] +
                              "' does not send its values to ghost atoms: give it 'yes' as its comm_ghost value";
      error->all(FLERR, msg.c_str());
    }
    scale_fix_[k] = static_cast<FixPropertyAtom *>(f);
  }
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

void BondIce::compute(int eflag, int vflag)
{
  if (contact_ledger_) contact_ledger_->tally();
  if (eflag || vflag) ev_setup(eflag, vflag);
  else evflag = 0;
  if (update->setupflag) {
    hist_->rows();
    setup_bonds();
  }
  if (quasi2d_) {
    if (breakable_) compute_bonds<true, true>();
    else compute_bonds<true, false>();
  } else {
    if (breakable_) compute_bonds<false, true>();
    else compute_bonds<false, false>();
  }
  if (breakable_) remove_broken();
}

// The atoms' records of this force evaluation, if needed: the contact loop's (pair_style gran/ice
// plane yes packs the same ones just before), or packed here.
template <bool Plane>
const double *BondIce::atom_records(bool needed)
{
  const int n = atom->nlocal + atom->nghost;
  PairGranIce *pair = Plane && force->pair ? dynamic_cast<PairGranIce *>(force->pair) : NULL;
  const double *shared = pair ? pair->take_plane_records(n) : NULL;   // taken in any case: once
  if (!needed) return NULL;
  return shared ? shared : records_.pack<Plane>(atom->x, atom->v, atom->omega, atom->radius, n);
}

// Bonds first, ..., first + nlanes - 1 of the neighbor list into lanes 0, ...: i = the atom
// with the lower ID, j the other (so results do not depend on which atom stores the bond), and
// with more than one bond type the bonds' coefficients.
void BondIce::gather(int first, int nlanes)
{
  Batch &B = *batch_;
  B.pairs = hist_->pair(first);
  if (atom->nbondtypes == 1 && !scaled()) return;   // the batch takes the one type's coefficients
  for (int l = 0; l < nlanes; l++) {
    const Coeffs c = bond_coeffs(first + l);
    B.coef[0][l] = c.kn;
    B.coef[1][l] = c.ks;
    B.coef[2][l] = c.sigma_max;
    B.coef[3][l] = c.tau_max;
  }
}

// Bond n's coefficients: its type's, scaled by the mean of its atoms' factors.
Coeffs BondIce::bond_coeffs(int n) const
{
  Coeffs c = coeffs_[neighbor->bondlist[n][2]];
  if (!scaled()) return c;
  const int a = neighbor->bondlist[n][0], b = neighbor->bondlist[n][1];
  if (scale_fix_[0]) {
    const double *s = scale_fix_[0]->vector_atom, f = 0.5 * (s[a] + s[b]);
    c.kn *= f;
    c.ks *= f;
  }
  if (scale_fix_[1]) {
    const double *s = scale_fix_[1]->vector_atom, f = 0.5 * (s[a] + s[b]);
    c.sigma_max *= f;
    c.tau_max *= f;
  }
  return c;
}

// At the start of a run: new bonds get their strength factors, and with quasi2d every bond
// must lie in the x-y plane, its atoms kept there by a fix ice/2d.
void BondIce::setup_bonds()
{
  double **x = atom->x;
  const int *mask = atom->mask;
  for (int n = 0; n < neighbor->nbondlist; n++) {
    const int a = hist_->pair(n)[0], b = hist_->pair(n)[1];
    double &strength = hist_->value(n, quasi2d_ ? int(P_STRENGTH) : 8);
    if (strength == 0.0) strength = strength_factor(neighbor->bondlist[n][2], atom->tag[a], atom->tag[b]);
    if (!quasi2d_) continue;
    const double dz = x[b][2] - x[a][2];
    char msg[256];
    if (std::fabs(dz) > 1e-9 * (atom->radius[a] + atom->radius[b])) {
      snprintf(msg, sizeof(msg), "Bond style ice quasi2d yes: the bond of atoms %d and %d is not in the x-y plane "
               "(dz = %g); quasi2d needs a single layer of equal z", atom->tag[a], atom->tag[b], dz);
      error->one(FLERR, msg);
    }
    if (update->whichflag && !((mask[a] & plane_groupbits_) && (mask[b] & plane_groupbits_))) {
      snprintf(msg, sizeof(msg), "Bond style ice quasi2d yes: bonded atom %d is in no fix ice/2d group, so nothing "
               "keeps it in the x-y plane; give fix ice/2d a group with every bonded atom (e.g. all)",
               atom->tag[(mask[a] & plane_groupbits_) ? b : a]);
      error->one(FLERR, msg);
    }
  }
}

template <bool Plane, bool Breakable>
void BondIce::compute_bonds()
{
  double *f = atom->f[0], *torque = atom->torque[0];   // the engine's arrays: f[i] = f[0] + 3 i
  const int nbondlist = neighbor->nbondlist;
  // setup() re-evaluates forces at an unchanged state: no increment then, so a run split in
  // two (or continued from a restart) follows the same path as one run
  const double dt = update->setupflag ? 0.0 : update->dt;
  broken_.clear();
  nbroken_mode_[TENSILE] = nbroken_mode_[SHEAR] = 0;
  released_ = 0.0;
  const Coeffs *uniform = atom->nbondtypes == 1 && !scaled() ? &coeffs_[1] : NULL;
  for (int k = 0; k < 2; k++)   // the ghosts' factors as their owners have them now
    if (scale_fix_[k]) scale_fix_[k]->do_forward_comm();

  Batch &B = *batch_;
  double *rows = hist_->rows();
  hist_->rows_changed();
  const double *records = atom_records<Plane>(nbondlist > 0);
  for (int first = 0; first < nbondlist; first += W) {
    const int nlanes = std::min(int(W), nbondlist - first);
    double (*hist)[W] = reinterpret_cast<double (*)[W]>(rows + (size_t) first * (Plane ? NHISTORY_PLANE : NHISTORY));
    gather(first, nlanes);
    step_batch<Plane, Breakable>(B, records, hist, nlanes, uniform, pairing_, dt);
    for (int l = 0; l < nlanes; l++) {
      const int n = first + l, a = B.pairs[2 * l], b = B.pairs[2 * l + 1];
      const int mode = int(B.res[MODE][l]);
      if (Breakable && mode != INTACT) {
        broken_.push_back(n);
        nbroken_mode_[mode]++;
        released_ += lane_energy(n, l) + 0.5 * dt * lane_power<Plane>(l, a, b);
        if (log_events_) log_event(l);
        continue;   // removed with all its forces and moments in the step it breaks
      }
      for (int k = 0; k < (Plane ? 2 : 3); k++) {
        f[3 * a + k] += B.res[FI + k][l];
        f[3 * b + k] -= B.res[FI + k][l];
      }
      for (int k = Plane ? 2 : 0; k < 3; k++) {
        torque[3 * a + k] += B.res[TI + k][l];
        torque[3 * b + k] += B.res[TJ + k][l];
      }
      if (evflag) {
        const double d = B.res[LENGTH][l];
        const double del[3] = {-d * B.res[AXIS][l], -d * B.res[AXIS + 1][l], -d * B.res[AXIS + 2][l]};   // x_i - x_j
        const double fi[3] = {B.res[FI][l], B.res[FI + 1][l], B.res[FI + 2][l]};
        ev_tally_xyz(a, b, eflag_either ? lane_energy(n, l) : 0.0, fi, del);
      }
    }
  }
}

// The history of bond n, from the rows.
History BondIce::row_history(int n) const
{
  double v[NHISTORY];
  for (int q = 0; q < NHISTORY; q++) {
    const int p = quasi2d_ ? SPACE_FROM_PLANE[q] : q;
    v[q] = p >= 0 ? hist_->value(n, p) : 0.0;
  }
  History h;
  unpack_history(v, h);
  return h;
}

// Elastic energy of bond n, in lane l of the batch, after its step.
double BondIce::lane_energy(int n, int l) const
{
  const Batch &B = *batch_;
  const History h = row_history(n);
  return IceBond::energy(bond_coeffs(n), pairing_,
                         Section(atom->radius[hist_->pair(n)[0]], atom->radius[hist_->pair(n)[1]]), B.res[FN][l], h);
}

// The power of the forces and torques of the bond in lane l on its atoms a, b. A bond that breaks
// at a step has been stepped to it but no longer acts: velocity Verlet's second half kick of the
// step leaves its force out, so the energy it releases is its elastic energy then plus the work
// that half kick would have done, 1/2 dt P (the balance of kinetic and bond energy then holds to
// second order in dt across a break, as it does for an intact bond).
template <bool Plane>
double BondIce::lane_power(int l, int a, int b) const
{
  const Batch &B = *batch_;
  double **v = atom->v, **omega = atom->omega, p = 0.0;
  for (int k = 0; k < (Plane ? 2 : 3); k++) p += B.res[FI + k][l] * (v[a][k] - v[b][k]);
  for (int k = Plane ? 2 : 0; k < 3; k++) p += B.res[TI + k][l] * omega[a][k] + B.res[TJ + k][l] * omega[b][k];
  return p;
}

// The break of the bond in lane l, for fix ice/breaks and dump ice/vtk.
void BondIce::log_event(int l)
{
  const Batch &B = *batch_;
  IceBreakEvent e;
  e.step = update->ntimestep;
  e.time = update->get_cur_time();
  const int a = B.pairs[2 * l], b = B.pairs[2 * l + 1];
  e.tag_i = atom->tag[a];
  e.tag_j = atom->tag[b];
  const double ci = contact_offset(B.res[LENGTH][l], atom->radius[a], atom->radius[b]);
  for (int k = 0; k < 3; k++) {
    e.n[k] = B.res[AXIS + k][l];
    e.xi[k] = atom->x[a][k];
    e.xj[k] = atom->x[b][k];
    e.x[k] = e.xi[k] + ci * e.n[k];
  }
  e.mode = int(B.res[MODE][l]);
  e.sigma = B.res[SIGMA][l];
  e.tau = B.res[TAU][l];
  event_log_.push_back(e);
}

void BondIce::bond_values(int n, IceBondValues &out)
{
  hist_->rows();
  const int a = hist_->pair(n)[0], b = hist_->pair(n)[1];
  Kinematics p;
  p.xi = atom_vec(atom->x, a);
  p.xj = atom_vec(atom->x, b);
  p.vi = atom_vec(atom->v, a);
  p.vj = atom_vec(atom->v, b);
  p.wi = atom_vec(atom->omega, a);
  p.wj = atom_vec(atom->omega, b);
  p.ri = atom->radius[a];
  p.rj = atom->radius[b];
  History h = row_history(n);
  const int type = neighbor->bondlist[n][2];
  const Coeffs c = bond_coeffs(n);
  Result r;
  step<false>(c, pairing_, p, 0.0, h, r);   // no increment: the state now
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
  stresses(Section(p.ri, p.rj), r.fn, h, out.sigma, out.tau);
  const double w = h.strength > 0.0 ? h.strength : 1.0;   // 0: before the run gave the bond its factor
  out.strength_used = std::max(out.sigma / (c.sigma_max * w), out.tau / (c.tau_max * w));
}

// Take this step's broken bonds out of the atoms' bond lists, their history slots and the
// neighbor bond list, and update the global counters.
void BondIce::remove_broken()
{
  int local[3] = {(int) broken_.size(), nbroken_mode_[TENSILE], nbroken_mode_[SHEAR]};
  int global[3];
  MPI_Allreduce(local, global, 3, MPI_INT, MPI_SUM, world);
  if (global[0] == 0) return;
  if (!broken_.empty()) hist_->remove_bonds(broken_);
  double released = 0.0;
  MPI_Allreduce(&released_, &released, 1, MPI_DOUBLE, MPI_SUM, world);
  hist_->released += released;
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
  for (int k = 0; k < 2; k++) {   // the names of the per-atom scale factors ("" for none)
    const int len = scale_name_[k].size();
    fwrite(&len, sizeof(int), 1, fp);
    fwrite(scale_name_[k].data(), 1, len, fp);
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
  char names[2][256];
  for (int k = 0; k < 2; k++) {
    int len = 0;
    if (comm->me == 0 && (fread(&len, sizeof(int), 1, fp) != 1 || len < 0 || len > 255 ||
                          fread(names[k], 1, len, fp) != (size_t) len))
      error->one(FLERR, "Bond style ice: restart file is truncated (or of a version without the scale factors)");
    names[k][comm->me == 0 ? len : 0] = '\0';
    MPI_Bcast(names[k], 256, MPI_CHAR, 0, world);
    scale_name_[k] = names[k];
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
  return Bond::memory_usage() + sizeof(Batch) + records_.memory();
}
