/* LIGGGHTS-ICE: pair_style gran/ice (see pair_gran_ice.h).

   pair_style gran/ice [plane yes|no]
   pair_coeff * *
   The seed's Eqs. 1-3 (IceContact::touch) with K^n, K^s and mu from fix property/global kn, kt
   and coefficientFriction (peratomtypepair), as pair gran model hooke/stiffness tangential
   history reads them; no damping. The engine's granular machinery does the rest: its neighbor
   list with the contact history (fix contacthistory, 3 values a contact: the tangential
   spring, under the names shearx, sheary, shearz that pair gran's history model uses), restart,
   and compute pair/gran/local. A pair that stops touching keeps its spring while it stays in the
   neighbor list, as pair gran's does (it is reset only within neigh_modify contactDistanceFactor
   > 1, as there). plane yes: a layer in the x-y plane (every atom in a fix ice/2d of group
   all), stepped by IceContact::touch_plane: the same numbers without the terms that are 0. */

#include "pair_gran_ice.h"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <string>
#include "atom.h"
#include "contact_interface.h"
#include "contact_model_constants.h"
#include "domain.h"
#include "error.h"
#include "fix_property_global.h"
#include "force.h"
#include "ice_atom_records.h"
#include "ice_contact_kernel.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "update.h"

using namespace LAMMPS_NS;
using namespace LIGGGHTS::ContactModels;

// distinct from the hash codes of pair gran's model combinations (which fit in 30 bits)
static const int64_t HASHCODE = (int64_t) 0x1CE << 32;

namespace {
using IceSimd::LANES;
using IceSimd::Pack;

// Up to BATCH touching pairs of a layer: their atoms (pairs[2 l] = i, pairs[2 l + 1] = j),
// springs and, with more than one atom type, coefficients; the kernel reads the atoms from the
// step's records (ice_atom_records.h) and leaves its results by component. The batch is several
// Packs long, so that the lanes' scalar stores are in the cache by the time they are loaded.
enum { BATCH = 8 * LANES };
struct PlaneLanes {
  int pairs[2 * BATCH];
  double *shear[BATCH];
  double spare[2];   // the spare lanes' spring: a copy of lane 0's, which they step and leave
  alignas(32) double kn[BATCH], kt[BATCH], mu[BATCH];          // per lane: more than one type
  alignas(32) double fx[BATCH], fy[BATCH], tiz[BATCH], tjz[BATCH], dx[BATCH], dy[BATCH];
};

inline Pack load(const double *a) { return Pack(*reinterpret_cast<const IceSimd::Doubles *>(a)); }
inline void store(const Pack &p, double *a) { *reinterpret_cast<IceSimd::Doubles *>(a) = p.v; }

// touch_plane on the batch's first n pairs (n a multiple of LANES), LANES at once (a lane's
// numbers are the scalar kernel's, bit for bit: del_z = 0 and the same products and sums);
// uniform: the one law of every lane (one atom type), else the lanes' own
ICE_SIMD_TARGETS void touch_plane_lanes(PlaneLanes &b, const double *records, const IceContact::Law *uniform, int n,
                                        double dt, bool update)
{
  typedef IceRecords::Record<true> R;
  for (int g = 0; g < n; g += LANES) {
    Pack ri[R::SIZE], rj[R::SIZE];
    IceRecords::load<R::SIZE>(records, b.pairs + 2 * g, 2, ri);
    IceRecords::load<R::SIZE>(records, b.pairs + 2 * g + 1, 2, rj);
    const IceContact::LawT<Pack> law = uniform ? IceContact::LawT<Pack>{Pack(uniform->kn), Pack(uniform->kt), Pack(uniform->mu)}
                                               : IceContact::LawT<Pack>{load(b.kn + g), load(b.kt + g), load(b.mu + g)};
    IceContact::PlanePairT<Pack> p;
    p.dx = ri[R::X] - rj[R::X];
    p.dy = ri[R::X + 1] - rj[R::X + 1];
    p.rsq = p.dx * p.dx + p.dy * p.dy;   // the scalar loop's + del_z^2 = + 0 changes no bit
    p.radi = ri[R::R];
    p.radj = rj[R::R];
    p.vix = ri[R::V];
    p.viy = ri[R::V + 1];
    p.vjx = rj[R::V];
    p.vjy = rj[R::V + 1];
    p.wiz = ri[R::SPIN];
    p.wjz = rj[R::SPIN];
    double *const *spring = b.shear + g;
    static_assert(LANES == 4, "a spring per lane");
    Pack shear[2] = {Pack(IceSimd::Doubles{spring[0][0], spring[1][0], spring[2][0], spring[3][0]}),
                     Pack(IceSimd::Doubles{spring[0][1], spring[1][1], spring[2][1], spring[3][1]})};
    Pack fi[2], tiz, tjz;
    IceContact::touch_plane(law, p, dt, update, shear, fi, tiz, tjz);
    for (int l = 0; l < LANES; l++) {
      spring[l][0] = shear[0].v[l];
      spring[l][1] = shear[1].v[l];
    }
    store(fi[0], b.fx + g);
    store(fi[1], b.fy + g);
    store(tiz, b.tiz + g);
    store(tjz, b.tjz + g);
    store(p.dx, b.dx + g);
    store(p.dy, b.dy + g);
  }
}

// The touching pairs of a layer, gathered BATCH at a time and stepped together
class PlaneBatch {
 public:
  bool full() const { return n_ == BATCH; }
  void add(int i, int j, double *shear) { add(i, j, shear, 0.0, 0.0, 0.0); }
  void add(int i, int j, double *shear, double kn, double kt, double mu)
  {
    PlaneLanes &b = lanes_;
    b.pairs[2 * n_] = i;
    b.pairs[2 * n_ + 1] = j;
    b.shear[n_] = shear;
    b.kn[n_] = kn;
    b.kt[n_] = kt;
    b.mu[n_] = mu;
    n_++;
  }
  // steps the pairs gathered (their springs in place) and hands each, in order, to
  // apply(i, j, fi, tiz, tjz, del, shear)
  template <class Apply>
  void step(const double *records, const IceContact::Law *uniform, double dt, bool update, Apply &apply)
  {
    if (n_ == 0) return;
    PlaneLanes &b = lanes_;
    const int lanes = (n_ + LANES - 1) / LANES * LANES;
    b.spare[0] = b.shear[0][0];
    b.spare[1] = b.shear[0][1];
    for (int l = n_; l < lanes; l++) {   // spare lanes: lane 0's pair on a copy of its spring (not used)
      b.pairs[2 * l] = b.pairs[0];
      b.pairs[2 * l + 1] = b.pairs[1];
      b.shear[l] = b.spare;
      b.kn[l] = b.kn[0];
      b.kt[l] = b.kt[0];
      b.mu[l] = b.mu[0];
    }
    touch_plane_lanes(b, records, uniform, lanes, dt, update);
    for (int l = 0; l < n_; l++) {
      const double fi[2] = {b.fx[l], b.fy[l]}, del[2] = {b.dx[l], b.dy[l]};
      apply(b.pairs[2 * l], b.pairs[2 * l + 1], fi, b.tiz[l], b.tjz[l], del, b.shear[l]);
    }
    n_ = 0;
  }

 private:
  PlaneLanes lanes_;
  int n_ = 0;
};
}  // namespace

PairGranIce::PairGranIce(LAMMPS *lmp) : PairGran(lmp), plane_(false), records_fresh_(-1), records_step_(-1) {}

double PairGranIce::memory_usage()
{
  return PairGran::memory_usage() + records_.memory();
}

const double *PairGranIce::take_plane_records(int n)
{
  const bool fresh = records_fresh_ == n && records_step_ == update->ntimestep;
  records_fresh_ = -1;
  return fresh ? records_.at() : NULL;
}

void PairGranIce::register_history()
{
  if (dnum_pair() > 0) return;
  add_history_value("shearx", "1");
  add_history_value("sheary", "1");
  add_history_value("shearz", "1");
}

void PairGranIce::settings(int narg, char **arg)
{
  if (narg != 0 && narg != 2)
    error->all(FLERR, "Illegal pair_style gran/ice command: 'pair_style gran/ice [plane yes|no]' (the stiffnesses "
               "and friction come from fix property/global kn, kt and coefficientFriction)");
  if (narg == 2) {
    if (strcmp(arg[0], "plane") != 0)
      error->all(FLERR, ("Illegal pair_style gran/ice command: unknown keyword '" + std::string(arg[0]) +
                         "' (allowed: plane)").c_str());
    if (strcmp(arg[1], "yes") && strcmp(arg[1], "no"))
      error->all(FLERR, ("Illegal pair_style gran/ice command: 'plane' must be yes or no, not '" +
                         std::string(arg[1]) + "'").c_str());
    plane_ = strcmp(arg[1], "yes") == 0;
  }
  register_history();
}

void PairGranIce::read_restart_settings(FILE *, const int, const int)
{
  register_history();
}

void PairGranIce::init_style()
{
  PairGran::init_style();
  const char *what = NULL;
  if (storeContactForces() || storeContactForcesStress()) what = "store contact forces";
  else if (storeSumDelta()) what = "do multicontact";
  else if (store_sum_normal_force()) what = "sum the normal forces";
  else if (modify->n_fixes_style("relax/contacts")) what = "relax contacts (fix relax/contacts)";
  if (what) {
    const std::string msg = std::string("Pair style gran/ice does not ") + what + ": use pair_style gran";
    error->all(FLERR, msg.c_str());
  }
  bool kept = false;   // plane: every atom kept in the x-y plane
  for (int k = 0; plane_ && k < modify->n_fixes_style_strict("ice/2d"); k++)
    kept = kept || modify->find_fix_style_strict("ice/2d", k)->igroup == 0;
  if (plane_ && update->whichflag && !kept)   // checked for runs (create_ice_bonds inits before the fixes)
    error->all(FLERR, "Pair style gran/ice plane yes needs every atom in the x-y plane: 'fix ID all ice/2d' "
               "(or pair_style gran/ice plane no)");
}

// plane: at a run's setup, every atom at one z (the layer's plane), and no image of it in z
// within the neighbor cutoff (the plane form's distances leave del_z out)
void PairGranIce::check_plane()
{
  if (domain->zperiodic && domain->zprd <= neighbor->cutneighmax) {
    char str[256];
    snprintf(str, sizeof(str), "Pair style gran/ice plane yes: the box is periodic in z and %g deep, within the "
             "neighbor cutoff %g, so the layer's images in z would be its neighbors; make z non-periodic "
             "(e.g. boundary p m f) or use plane no", domain->zprd, neighbor->cutneighmax);
    error->all(FLERR, str);
  }
  double mine[2] = {-1e300, -1e300}, all[2];   // -min z, max z
  for (int i = 0; i < atom->nlocal; i++) {
    mine[0] = std::max(mine[0], -atom->x[i][2]);
    mine[1] = std::max(mine[1], atom->x[i][2]);
  }
  MPI_Allreduce(mine, all, 2, MPI_DOUBLE, MPI_MAX, world);
  if (all[1] > -all[0]) {
    char str[200];
    snprintf(str, sizeof(str), "Pair style gran/ice plane yes: the atoms are not in one x-y plane (z from %g to %g); "
             "use plane no for a 3D packing", -all[0], all[1]);
    error->all(FLERR, str);
  }
}

void PairGranIce::init_granular()
{
  const int n = atom->ntypes;
  const char *names[3] = {"kn", "kt", "coefficientFriction"};
  std::vector<double> *into[3] = {&kn_, &kt_, &mu_};
  for (int k = 0; k < 3; k++) {
    FixPropertyGlobal *fix = static_cast<FixPropertyGlobal *>(
        modify->find_fix_property(names[k], "property/global", "peratomtypepair", n, n, "pair gran/ice", false));
    if (!fix) {
      const std::string msg = std::string("Pair style gran/ice needs fix property/global ") + names[k] +
                              " peratomtypepair " + std::to_string(n) + " ... (input/common/contact.in)";
      error->all(FLERR, msg.c_str());
    }
    into[k]->assign(n * n, 0.0);
    for (int i = 0; i < n; i++)
      for (int j = 0; j < n; j++) (*into[k])[i * n + j] = fix->compute_array(i, j);
  }
  for (int t = 0; t < n * n; t++) {   // the engine's units factor (1 in si), as hooke/stiffness applies it
    kn_[t] /= force->nktv2p;
    kt_[t] /= force->nktv2p;
  }
}

bool PairGranIce::contact_match(const std::string mtype, const std::string model)
{
  return (mtype == "normal" && model == "hooke/stiffness") || (mtype == "tangential" && model == "history") ||
         (mtype == "surface" && model == "default") || (mtype == "cohesion" && model == "off") ||
         (mtype == "rolling_friction" && model == "off");
}

int64_t PairGranIce::hashcode()
{
  return HASHCODE;
}

void PairGranIce::compute_force(int eflag, int vflag, int addflag)
{
  if (eflag || vflag) ev_setup(eflag, vflag);
  else evflag = vflag_fdotr = 0;
  if (plane_ && update->setupflag) check_plane();
  const bool tally = evflag || (cpl() && addflag);
  if (plane_) {
    if (tally) plane_loop<true>(addflag);
    else plane_loop<false>(addflag);
  } else {
    if (tally) space_loop<true>(addflag);
    else space_loop<false>(addflag);
  }
  if (cpl() && addflag) cpl_pair_finalize();
}

// What a force loop reads of the pair style and the engine once
PairGranIce::Settings PairGranIce::settings_now()
{
  Settings on;
  on.newton = force->newton_pair;
  on.compute = computeflag();
  on.update = on.compute && shearupdate();
  on.dt = update->dt;
  on.close2 = neighbor->contactDistanceFactor * neighbor->contactDistanceFactor;
  on.dnum = dnum();
  on.flags = listgranhistory->firstneigh;
  on.hist = listgranhistory->firstdouble;
  return on;
}

// Whether a listed pair touches (rsq < (r_i + r_j)^2, its flags set for the contact models);
// a pair close but not touching (within neigh_modify contactDistanceFactor > 1: pair gran's
// surfacesClose) gets its spring reset, as in pair gran
static inline bool touching(double rsq, double radsum, double close2, int &flags, double *shear)
{
  if (rsq < radsum * radsum) {
    flags |= CONTACT_NORMAL_MODEL | CONTACT_TANGENTIAL_MODEL;
    return true;
  }
  if (rsq < close2 * radsum * radsum) {
    flags = (flags | CONTACT_NORMAL_MODEL) & ~CONTACT_TANGENTIAL_MODEL;
    shear[0] = shear[1] = shear[2] = 0.0;
  }
  return false;
}

// visit(i, j, flags, spring) for each pair of the neighbor list, in the list's order: its contact
// flags and its history (the tangential spring)
template <class Visit> void PairGranIce::each_listed(const Settings &on, Visit visit)
{
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    const int *jlist = list->firstneigh[i];
    const int jnum = list->numneigh[i];   // (locals: the visit's stores could alias the list's arrays)
    int *flags = on.flags[i];
    double *hist = on.hist[i];
    for (int jj = 0; jj < jnum; jj++) visit(i, jlist[jj] & NEIGHMASK, flags[jj], hist + on.dnum * jj);
  }
}

// The force loop in space; Tally: the virial and compute pair/gran/local, which the plain steps skip.
template <bool Tally>
void PairGranIce::space_loop(int addflag)
{
  double **x = atom->x, **v = atom->v, **f = atom->f, **omega = atom->omega, **torque = atom->torque;
  const double *radius = atom->radius;
  const int *type = atom->type;
  const int nlocal = atom->nlocal, ntypes = atom->ntypes;
  const Settings on = settings_now();
  IceContact::Pair p;
  each_listed(on, [&](int i, int j, int &flags, double *shear) {
    p.del[0] = x[i][0] - x[j][0];
    p.del[1] = x[i][1] - x[j][1];
    p.del[2] = x[i][2] - x[j][2];
    p.rsq = p.del[0] * p.del[0] + p.del[1] * p.del[1] + p.del[2] * p.del[2];
    p.radi = radius[i];
    if (!touching(p.rsq, p.radi + radius[j], on.close2, flags, shear)) return;
    const int t = (type[i] - 1) * ntypes + type[j] - 1;
    p.radj = radius[j];
    p.vi = v[i];
    p.vj = v[j];
    p.wi = omega[i];
    p.wj = omega[j];
    const IceContact::Law law = {kn_[t], kt_[t], mu_[t]};
    double fi[3], ti[3], tj[3];
    IceContact::touch(law, p, on.dt, on.update, shear, fi, ti, tj);
    if (on.compute) {
      for (int k = 0; k < 3; k++) {
        f[i][k] += fi[k];
        torque[i][k] += ti[k];
      }
      if (on.newton || j < nlocal)
        for (int k = 0; k < 3; k++) {
          f[j][k] -= fi[k];
          torque[j][k] += tj[k];
        }
    }
    if (Tally) tally(addflag, i, j, shear, fi, ti, p.del);
  });
}

// The force loop of a layer (plane yes): touch_plane, the force's z and the torques' x and y
// left out (0), on batches of LANES touching pairs at once (PlaneBatch), the atoms read from the
// step's records (their x, y and radius for the distance test too: del_z = 0 in a layer).
template <bool Tally>
void PairGranIce::plane_loop(int addflag)
{
  double **f = atom->f, **torque = atom->torque;
  const int *type = atom->type;
  const int nlocal = atom->nlocal, ntypes = atom->ntypes;
  const Settings on = settings_now();
  typedef IceRecords::Record<true> R;
  const double *records = records_.pack<true>(atom->x, atom->v, atom->omega, atom->radius, nlocal + atom->nghost);
  // for the bonds of this force evaluation only: the engine's (not compute pair/gran/local's,
  // addflag), and not under rRESPA, whose inner levels compute the bonds without the pair
  const bool shared = !addflag && strncmp(update->integrate_style, "respa", 5) != 0;
  records_fresh_ = shared ? nlocal + atom->nghost : -1;
  records_step_ = update->ntimestep;
  const IceContact::Law one = {kn_[0], kt_[0], mu_[0]};
  const IceContact::Law *uniform = ntypes == 1 ? &one : NULL;
  PlaneBatch batch;
  // the batch's pairs, in the order they came: forces, torques and springs, as the scalar loop
  // adds them (the same sums in the same order)
  auto apply = [&](int i, int j, const double *fi, double tiz, double tjz, const double *del, double *shear) {
    if (on.compute) {
      f[i][0] += fi[0];
      f[i][1] += fi[1];
      torque[i][2] += tiz;
      if (on.newton || j < nlocal) {
        f[j][0] -= fi[0];
        f[j][1] -= fi[1];
        torque[j][2] += tjz;
      }
    }
    if (Tally) {
      const double fi3[3] = {fi[0], fi[1], 0.0}, ti3[3] = {0.0, 0.0, tiz}, del3[3] = {del[0], del[1], 0.0};
      tally(addflag, i, j, shear, fi3, ti3, del3);
    }
  };
  each_listed(on, [&](int i, int j, int &flags, double *shear) {
    const double *ri = records + R::SIZE * (size_t) i, *rj = records + R::SIZE * (size_t) j;
    const double dx = ri[R::X] - rj[R::X], dy = ri[R::X + 1] - rj[R::X + 1];
    if (!touching(dx * dx + dy * dy, ri[R::R] + rj[R::R], on.close2, flags, shear)) return;
    if (uniform) batch.add(i, j, shear);
    else {
      const int t = (type[i] - 1) * ntypes + type[j] - 1;
      batch.add(i, j, shear, kn_[t], kt_[t], mu_[t]);
    }
    if (batch.full()) batch.step(records, uniform, on.dt, on.update, apply);
  });
  batch.step(records, uniform, on.dt, on.update, apply);   // the last pairs
}

// compute pair/gran/local's record and the virial of one pair (force fi on i, torque ti on i)
void PairGranIce::tally(int addflag, int i, int j, double *shear, const double fi[3], const double ti[3],
                        const double del[3])
{
  if (cpl() && addflag) {
    SurfacesIntersectData sidata;
    sidata.i = i;
    sidata.j = j;
    sidata.contact_history = shear;
    ForceData forces;
    for (int k = 0; k < 3; k++) {
      forces.delta_F[k] = fi[k];
      forces.delta_torque[k] = ti[k];
    }
    cpl_add_pair(sidata, forces);
  }
  if (evflag) ev_tally_xyz(i, j, atom->nlocal, force->newton_pair, 0.0, 0.0, fi[0], fi[1], fi[2], del[0], del[1], del[2]);
}
