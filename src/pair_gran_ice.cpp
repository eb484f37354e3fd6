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
#include "error.h"
#include "fix_property_global.h"
#include "force.h"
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

// Up to BATCH touching pairs of a layer, by component (the kernel's inputs and outputs). The
// batch is several Packs long, so that its lanes, stored one by one, are in the cache by the time
// the kernel loads them as vectors (a load right after the stores would wait for them).
enum { BATCH = 8 * LANES };
struct PlaneLanes {
  alignas(32) double dx[BATCH], dy[BATCH], rsq[BATCH], radi[BATCH], radj[BATCH];
  alignas(32) double vix[BATCH], viy[BATCH], vjx[BATCH], vjy[BATCH], wiz[BATCH], wjz[BATCH];
  alignas(32) double kn[BATCH], kt[BATCH], mu[BATCH], shear0[BATCH], shear1[BATCH];
  alignas(32) double fx[BATCH], fy[BATCH], tiz[BATCH], tjz[BATCH];
};

inline Pack load(const double *a) { return Pack(*reinterpret_cast<const IceSimd::Doubles *>(a)); }
inline void store(const Pack &p, double *a) { *reinterpret_cast<IceSimd::Doubles *>(a) = p.v; }

// touch_plane on the batch's first n pairs (n a multiple of LANES), LANES at once (a lane's
// numbers are the scalar kernel's, bit for bit)
ICE_SIMD_TARGETS void touch_plane_lanes(PlaneLanes &b, int n, double dt, bool update)
{
  for (int g = 0; g < n; g += LANES) {
    const IceContact::LawT<Pack> law = {load(b.kn + g), load(b.kt + g), load(b.mu + g)};
    const IceContact::PlanePairT<Pack> p = {load(b.dx + g), load(b.dy + g), load(b.rsq + g), load(b.radi + g),
                                            load(b.radj + g), load(b.vix + g), load(b.viy + g), load(b.vjx + g),
                                            load(b.vjy + g), load(b.wiz + g), load(b.wjz + g)};
    Pack shear[2] = {load(b.shear0 + g), load(b.shear1 + g)}, fi[2], tiz, tjz;
    IceContact::touch_plane(law, p, dt, update, shear, fi, tiz, tjz);
    store(shear[0], b.shear0 + g);
    store(shear[1], b.shear1 + g);
    store(fi[0], b.fx + g);
    store(fi[1], b.fy + g);
    store(tiz, b.tiz + g);
    store(tjz, b.tjz + g);
  }
}

// The touching pairs of a layer, gathered BATCH at a time and stepped together
class PlaneBatch {
 public:
  bool full() const { return n_ == BATCH; }
  void add(int i, int j, const IceContact::Pair &p, double radj, const double *vj, double wjz, double kn, double kt,
           double mu, double *shear)
  {
    PlaneLanes &b = lanes_;
    i_[n_] = i;
    j_[n_] = j;
    shear_[n_] = shear;
    b.dx[n_] = p.del[0];
    b.dy[n_] = p.del[1];
    b.rsq[n_] = p.rsq;
    b.radi[n_] = p.radi;
    b.radj[n_] = radj;
    b.vix[n_] = p.vi[0];
    b.viy[n_] = p.vi[1];
    b.vjx[n_] = vj[0];
    b.vjy[n_] = vj[1];
    b.wiz[n_] = p.wi[2];
    b.wjz[n_] = wjz;
    b.kn[n_] = kn;
    b.kt[n_] = kt;
    b.mu[n_] = mu;
    b.shear0[n_] = shear[0];
    b.shear1[n_] = shear[1];
    n_++;
  }
  // steps the pairs gathered, stores their springs and hands each, in order, to
  // apply(i, j, fi, tiz, tjz, del, shear)
  template <class Apply> void step(double dt, bool update, Apply &apply)
  {
    if (n_ == 0) return;
    PlaneLanes &b = lanes_;
    const int lanes = (n_ + LANES - 1) / LANES * LANES;
    for (int l = n_; l < lanes; l++) copy_lane(0, l);   // spare lanes: a pair's numbers, not used
    touch_plane_lanes(b, lanes, dt, update);
    for (int l = 0; l < n_; l++) {
      shear_[l][0] = b.shear0[l];
      shear_[l][1] = b.shear1[l];
      const double fi[2] = {b.fx[l], b.fy[l]}, del[2] = {b.dx[l], b.dy[l]};
      apply(i_[l], j_[l], fi, b.tiz[l], b.tjz[l], del, shear_[l]);
    }
    n_ = 0;
  }

 private:
  PlaneLanes lanes_;
  int n_ = 0, i_[BATCH], j_[BATCH];
  double *shear_[BATCH];
  void copy_lane(int from, int to)
  {
    PlaneLanes &b = lanes_;
    for (double *a : {b.dx, b.dy, b.rsq, b.radi, b.radj, b.vix, b.viy, b.vjx, b.vjy, b.wiz, b.wjz, b.kn, b.kt, b.mu,
                      b.shear0, b.shear1})
      a[to] = a[from];
  }
};
}  // namespace

PairGranIce::PairGranIce(LAMMPS *lmp) : PairGran(lmp), plane_(false) {}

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

// plane: at a run's setup, every atom at one z (the layer's plane)
void PairGranIce::check_plane()
{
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
    if (tally) loop<true, true>(addflag);
    else loop<false, true>(addflag);
  } else {
    if (tally) loop<true, false>(addflag);
    else loop<false, false>(addflag);
  }
  if (cpl() && addflag) cpl_pair_finalize();
}

// The force loop; Tally: the virial and compute pair/gran/local, which the plain steps skip;
// Plane: touch_plane, the force's z and the torques' x and y left out (0), on batches of LANES
// touching pairs at once (PlaneBatch).
template <bool Tally, bool Plane>
void PairGranIce::loop(int addflag)
{
  double **x = atom->x, **v = atom->v, **f = atom->f, **omega = atom->omega, **torque = atom->torque;
  const double *radius = atom->radius;
  const int *type = atom->type;
  const int nlocal = atom->nlocal, ntypes = atom->ntypes;
  const bool newton = force->newton_pair;
  const bool compute = computeflag(), update_history = computeflag() && shearupdate();
  const double dt = update->dt;
  const int dnum_all = dnum();
  const double close2 = neighbor->contactDistanceFactor * neighbor->contactDistanceFactor;
  int **first_flag = listgranhistory->firstneigh;
  double **first_hist = listgranhistory->firstdouble;
  IceContact::Pair p;
  PlaneBatch batch;
  // the batch's pairs, in the order they came: forces, torques and springs, as the scalar loop
  // adds them (the same sums in the same order)
  auto apply = [&](int i, int j, const double *fi, double tiz, double tjz, const double *del, double *shear) {
    if (compute) {
      f[i][0] += fi[0];
      f[i][1] += fi[1];
      torque[i][2] += tiz;
      if (newton || j < nlocal) {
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
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    const int *jlist = list->firstneigh[i];
    const int jnum = list->numneigh[i];
    int *flags = first_flag[i];
    double *hist = first_hist[i];
    p.radi = radius[i];
    p.vi = v[i];
    p.wi = omega[i];
    const int it = (type[i] - 1) * ntypes;
    for (int jj = 0; jj < jnum; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      p.del[0] = x[i][0] - x[j][0];
      p.del[1] = x[i][1] - x[j][1];
      p.del[2] = x[i][2] - x[j][2];
      p.rsq = p.del[0] * p.del[0] + p.del[1] * p.del[1] + p.del[2] * p.del[2];
      const double radsum = p.radi + radius[j];
      double *shear = hist + dnum_all * jj;
      if (p.rsq >= radsum * radsum) {
        if (p.rsq < close2 * radsum * radsum) {   // close, not touching: pair gran's surfacesClose
          flags[jj] = (flags[jj] | CONTACT_NORMAL_MODEL) & ~CONTACT_TANGENTIAL_MODEL;
          shear[0] = shear[1] = shear[2] = 0.0;
        }
        continue;
      }
      flags[jj] |= CONTACT_NORMAL_MODEL | CONTACT_TANGENTIAL_MODEL;
      const int t = it + type[j] - 1;
      if (Plane) {
        batch.add(i, j, p, radius[j], v[j], omega[j][2], kn_[t], kt_[t], mu_[t], shear);
        if (batch.full()) batch.step(dt, update_history, apply);
        continue;
      }
      p.radj = radius[j];
      p.vj = v[j];
      p.wj = omega[j];
      const IceContact::Law law = {kn_[t], kt_[t], mu_[t]};
      double fi[3], ti[3], tj[3];
      IceContact::touch(law, p, dt, update_history, shear, fi, ti, tj);
      if (compute) {
        for (int k = 0; k < 3; k++) {
          f[i][k] += fi[k];
          torque[i][k] += ti[k];
        }
        if (newton || j < nlocal)
          for (int k = 0; k < 3; k++) {
            f[j][k] -= fi[k];
            torque[j][k] += tj[k];
          }
      }
      if (Tally) tally(addflag, i, j, shear, fi, ti, p.del);
    }
  }
  if (Plane) batch.step(dt, update_history, apply);   // the last pairs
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
