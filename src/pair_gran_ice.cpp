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
// Plane: touch_plane, the force's z and the torques' x and y left out (0).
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
      p.radj = radius[j];
      p.vj = v[j];
      p.wj = omega[j];
      const int t = it + type[j] - 1;
      const IceContact::Law law = {kn_[t], kt_[t], mu_[t]};
      double fi[3] = {0.0, 0.0, 0.0}, ti[3] = {0.0, 0.0, 0.0}, tj[3] = {0.0, 0.0, 0.0};
      if (Plane)
        IceContact::touch_plane(law, p, dt, update_history, shear, fi, ti[2], tj[2]);
      else
        IceContact::touch(law, p, dt, update_history, shear, fi, ti, tj);
      if (compute) {
        for (int k = 0; k < (Plane ? 2 : 3); k++) f[i][k] += fi[k];
        for (int k = Plane ? 2 : 0; k < 3; k++) torque[i][k] += ti[k];
        if (newton || j < nlocal) {
          for (int k = 0; k < (Plane ? 2 : 3); k++) f[j][k] -= fi[k];
          for (int k = Plane ? 2 : 0; k < 3; k++) torque[j][k] += tj[k];
        }
      }
      if (Tally) {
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
        if (evflag) ev_tally_xyz(i, j, nlocal, newton, 0.0, 0.0, fi[0], fi[1], fi[2], p.del[0], p.del[1], p.del[2]);
      }
    }
  }
}
