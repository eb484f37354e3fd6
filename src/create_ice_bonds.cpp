/* LIGGGHTS-ICE: create_ice_bonds (see create_ice_bonds.h).

   create_ice_bonds group-ID btype tol [bonded group-ID] [diameter D]
   bonds each pair i, j of the group whose gap d - (r_i + r_j) is at most tol * min(r_i, r_j).
   The bond is stored on the atom with the lower ID; its rest length is taken at the first step
   (bond_style ice), so a new bond carries no load. `bonded ID` adds every atom that has such a
   partner (a bond now, made or found) to group ID: the rest of the group are the packing's
   rattlers, which no bond holds. `diameter D` stops, before any bond is made, if the group's
   mean diameter is more than 10 % from D: the deck's D that sets the stiffnesses (Eqs. 11-12)
   and a layer's depth must be the packing's. */

#include "create_ice_bonds.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <algorithm>
#include <string>
#include <vector>
#include "atom.h"
#include "bond_ice.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_ice_bond_history.h"
#include "force.h"
#include "group.h"
#include "ice_args.h"
#include "neigh_list.h"
#include "neigh_request.h"
#include "neighbor.h"
#include "pair.h"

using namespace LAMMPS_NS;

// The list holds the pairs of types a, b within the neighbor cutoff c_ab (the pair style's cutoff
// plus the skin): every pair the tolerance takes, r_i + r_j + tol min(r_i, r_j) <= c_ab, is
// found if it holds for the largest radii of the group's atoms of each type. Otherwise stop,
// naming the largest tolerance the lists reach.
void CreateIceBonds::check_reach(int groupbit, double tol)
{
  const int ntypes = atom->ntypes;
  std::vector<double> local(ntypes + 1, 0.0), rmax(ntypes + 1, 0.0);
  for (int i = 0; i < atom->nlocal; i++)
    if ((atom->mask[i] & groupbit) && atom->radius[i] > local[atom->type[i]]) local[atom->type[i]] = atom->radius[i];
  MPI_Allreduce(&local[0], &rmax[0], ntypes + 1, MPI_DOUBLE, MPI_MAX, world);
  double reach = 1.0;   // the largest tolerance the lists reach (the command takes at most 1)
  for (int a = 1; a <= ntypes; a++)
    for (int b = a; b <= ntypes; b++) {
      if (rmax[a] <= 0.0 || rmax[b] <= 0.0) continue;
      const double cut = std::sqrt(force->pair->cutsq[a][b]) + neighbor->skin;   // as Neighbor::init
      reach = std::min(reach, (cut - rmax[a] - rmax[b]) / std::min(rmax[a], rmax[b]));
    }
  if (tol > reach) {
    char str[512];
    snprintf(str, sizeof(str), "Illegal create_ice_bonds command: tol %g reaches beyond the neighbor lists "
             "(the pair cutoff plus the skin, %g): the largest tol they reach is %g; lower tol, or raise the skin "
             "('neighbor SKIN bin') by %g", tol, neighbor->skin, std::max(reach, 0.0),
             (tol - reach) * *std::max_element(rmax.begin(), rmax.end()));
    error->all(FLERR, str);
  }
}

// With `diameter D`: the group's mean diameter 2 sum(r_i)/N within 10 % of D, or stop naming both.
void CreateIceBonds::check_diameter(int groupbit, double D)
{
  double local[2] = {0.0, 0.0}, all[2];
  for (int i = 0; i < atom->nlocal; i++)
    if (atom->mask[i] & groupbit) local[0] += 2.0 * atom->radius[i], local[1] += 1.0;
  MPI_Allreduce(local, all, 2, MPI_DOUBLE, MPI_SUM, world);
  if (all[1] == 0.0) return;   // an empty group has no diameter to compare (and gets no bonds)
  const double mean = all[0] / all[1];
  if (std::fabs(mean / D - 1.0) <= MAX_DIAMETER_GAP) return;
  char str[512];
  snprintf(str, sizeof(str), "create_ice_bonds: the group's spheres have a mean diameter of %g m, %+.0f %% from "
           "'diameter %g' (the deck's D: it sets the stiffnesses K^n = E D, k^n = E/D of Eqs. 11-12 and a layer's "
           "depth; within 10 %% allowed): run the deck with -var D %.3g, or a packing made for D", mean,
           100.0 * (mean / D - 1.0), D, mean);
  error->all(FLERR, str);
}

void CreateIceBonds::command(int narg, char **arg)
{
  if (narg < 3)
    error->all(FLERR, "Illegal create_ice_bonds command: expected 'create_ice_bonds group-ID btype tol "
               "[bonded group-ID] [diameter D]'");
  const char *bonded_id = NULL;
  double diameter = 0.0;
  for (int iarg = 3; iarg < narg; iarg += 2) {
    const char *key = arg[iarg];
    if (strcmp(key, "bonded") && strcmp(key, "diameter")) ice_unknown_keyword(error, "create_ice_bonds", key, "bonded, diameter");
    ice_need_value(error, "create_ice_bonds", iarg, narg, arg);
    if ((key[0] == 'b' && bonded_id) || (key[0] == 'd' && diameter > 0.0))
      error->all(FLERR, (std::string("Illegal create_ice_bonds command: keyword '") + key + "' given twice").c_str());
    if (key[0] == 'b') bonded_id = arg[iarg + 1];
    else {
      diameter = ice_number(error, "create_ice_bonds", "diameter", arg[iarg + 1]);
      if (diameter <= 0.0) error->all(FLERR, "Illegal create_ice_bonds command: diameter must be > 0 [m]");
    }
  }
  const int igroup = group->find(arg[0]);
  if (igroup < 0) {
    char str[256];
    snprintf(str, sizeof(str), "Illegal create_ice_bonds command: group '%s' does not exist", arg[0]);
    error->all(FLERR, str);
  }
  const int groupbit = group->bitmask[igroup];
  const int btype = ice_integer(error, "create_ice_bonds", "btype", arg[1]);
  const double tol = ice_number(error, "create_ice_bonds", "tol", arg[2]);
  if (domain->box_exist == 0) error->all(FLERR, "Illegal create_ice_bonds command: no simulation box yet");
  if (!atom->molecular) error->all(FLERR, "Illegal create_ice_bonds command: atom style has no bonds "
                                   "(use atom_style hybrid granular molecular)");
  if (btype < 1 || btype > atom->nbondtypes) {
    char str[256];
    snprintf(str, sizeof(str), "Illegal create_ice_bonds command: bond type %d is not in 1..%d", btype,
             atom->nbondtypes);
    error->all(FLERR, str);
  }
  if (tol < 0.0 || tol > 1.0) error->all(FLERR, "Illegal create_ice_bonds command: tol must lie in [0, 1]");
  BondIce *bond = force->bond ? dynamic_cast<BondIce *>(force->bond) : NULL;
  if (!bond && force->bond && strncmp(force->bond_style, "hybrid", 6) == 0)
    error->all(FLERR, "Illegal create_ice_bonds command: bond_style hybrid is not supported with ice (bond_style ice "
               "takes the whole bond list): use bond_style ice alone");
  if (!bond) error->all(FLERR, "Illegal create_ice_bonds command: define 'bond_style ice' first");
  if (!force->pair) error->all(FLERR, "Illegal create_ice_bonds command: define a pair style first");
  if (diameter > 0.0) check_diameter(groupbit, diameter);
  int bondedbit = 0;   // keyword bonded: the group (made if new, as the group command makes one) of bonded atoms
  if (bonded_id) {
    if (strcmp(bonded_id, "all") == 0) error->all(FLERR, "Illegal create_ice_bonds command: bonded group-ID cannot be 'all'");
    char *empty[4] = {(char *) bonded_id, (char *) "subtract", (char *) "all", (char *) "all"};   // adds no atom
    FILE *to_screen = screen, *to_log = logfile;   // its "0 atoms in group" would mislead: the count follows below
    screen = logfile = NULL;
    group->assign(4, empty);
    screen = to_screen;
    logfile = to_log;
    bondedbit = group->bitmask[group->find(bonded_id)];
  }

  // an occasional full neighbor list, as delete_atoms overlap builds one
  const int irequest = neighbor->request((void *) this);
  neighbor->requests[irequest]->pair = 0;
  neighbor->requests[irequest]->command = 1;
  neighbor->requests[irequest]->half = 0;
  neighbor->requests[irequest]->full = 1;
  neighbor->requests[irequest]->occasional = 1;
  lmp->init();
  FixIceBondHistory *hist = bond->history();

  domain->pbc();
  domain->reset_box();
  comm->setup();
  if (neighbor->style) neighbor->setup_bins();
  comm->exchange();
  comm->borders();
  NeighList *list = neighbor->lists[irequest];
  check_reach(groupbit, tol);
  neighbor->build_one(irequest);

  double **x = atom->x;
  double *radius = atom->radius;
  int *tag = atom->tag, *mask = atom->mask;
  int *num_bond = atom->num_bond;
  int **bond_atom = atom->bond_atom, **bond_type = atom->bond_type;
  const int maxbond = atom->bond_per_atom;
  double rmax_local = 0.0;
  bigint nadded = 0;

  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    if (!(mask[i] & groupbit)) continue;
    const int *jlist = list->firstneigh[i];
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      if (!(mask[j] & groupbit) || (tag[j] <= tag[i] && !bondedbit)) continue;
      const double dx = x[i][0] - x[j][0], dy = x[i][1] - x[j][1], dz = x[i][2] - x[j][2];
      const double d = std::sqrt(dx * dx + dy * dy + dz * dz);
      const double rmin = radius[i] < radius[j] ? radius[i] : radius[j];
      if (d - radius[i] - radius[j] > tol * rmin) continue;
      mask[i] |= bondedbit;   // the full list: every local atom sees each of its partners
      if (tag[j] <= tag[i]) continue;   // store on the lower ID
      bool have = false;   // periodic images of one partner, or bonds from an earlier call
      for (int m = 0; m < num_bond[i] && !have; m++) have = bond_atom[i][m] == tag[j];
      if (have) continue;
      if (num_bond[i] == maxbond) {
        char str[256];
        snprintf(str, sizeof(str), "create_ice_bonds: atom %d would get more than %d bonds; raise "
                 "'extra bond per atom' in the data file header or lower tol", tag[i], maxbond);
        error->one(FLERR, str);
      }
      bond_atom[i][num_bond[i]] = tag[j];
      bond_type[i][num_bond[i]] = btype;
      hist->forget_partner(i, tag[j]);   // an earlier bond's history, if delete_bonds left one
      num_bond[i]++;
      nadded++;
      if (d > rmax_local) rmax_local = d;
    }
  }

  bigint nall, nbonded_local = 0, nbonded = 0;
  double rmax;
  for (int i = 0; i < atom->nlocal; i++) nbonded_local += (mask[i] & groupbit) && (mask[i] & bondedbit);
  MPI_Allreduce(&nbonded_local, &nbonded, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  const bigint ngroup = group->count(igroup);   // collective: on every rank
  MPI_Allreduce(&nadded, &nall, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  MPI_Allreduce(&rmax_local, &rmax, 1, MPI_DOUBLE, MPI_MAX, world);
  atom->nbonds += nall;
  hist->created += nall;
  hist->fit_slots();

  if (comm->me == 0) {
    char str[256];
    snprintf(str, sizeof(str), "create_ice_bonds: %lld bonds created (%lld in all), longest %g\n",
             (long long) nall, (long long) atom->nbonds, rmax);
    if (screen) fputs(str, screen);
    if (logfile) fputs(str, logfile);
    if (bondedbit) {
      snprintf(str, sizeof(str), "create_ice_bonds: %lld of the group's %lld atoms bonded (group %s), %lld without a "
               "bond\n", (long long) nbonded, (long long) ngroup, bonded_id,
               (long long) (ngroup - nbonded));
      if (screen) fputs(str, screen);
      if (logfile) fputs(str, logfile);
    }
  }
}
