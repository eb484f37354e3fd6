/* LIGGGHTS-ICE: fix ice/water, linear water of finite depth under a floe that is periodic in x:
   buoyancy and the water's inertia (added mass, solved implicitly) on columns of the floe, so
   that waves are carried by the floe rather than imposed. Doc: docs/styles/fix_ice_water.md */

#ifdef FIX_CLASS

FixStyle(ice/water,FixIceWater)

#else

#ifndef LMP_FIX_ICE_WATER_H
#define LMP_FIX_ICE_WATER_H

#include <memory>
#include <vector>
#include "fix.h"

namespace IceWater { class Columns; class Exchange; }

namespace LAMMPS_NS {

class FixIceWater : public Fix {
 public:
  FixIceWater(class LAMMPS *, int, char **);
  ~FixIceWater();
  void post_create();
  int setmask();
  void init();
  void setup(int);
  void post_force(int);
  void post_run() { located_build = -1; }   // commands between runs may move atoms between ranks
  double compute_scalar();
  double compute_vector(int);
  void write_restart(FILE *);
  void restart(char *);

 private:
  double depth, density, gravity, thickness, slack, tolerance;   // slack: of the springs, in diameters
  int ncolumns_asked;            // 0: 2 mean diameters wide
  struct Mode { double A, k, omega, phase; };   // A cos(k x - omega (s - T) + phase)
  std::vector<Mode> modes;       // the start's waves (none: no start)
  double start_T;                // its duration
  std::vector<double> mode_cos, mode_sin;   // per mode and column: cos, sin (k x_c + phase)
  bigint origin;                 // step at which the fix was defined (the start begins)
  char *id_ref;                  // fix store/state with the reference x y (the water at rest)
  bool own_ref;                  // made by this fix
  class FixStoreState *ref;
  std::unique_ptr<IceWater::Columns> columns;
  double length, xlo, width;     // the periodic length, its start, a column's width
  std::vector<double> mass;      // per column
  std::vector<double> accel;     // the columns' accelerations of the last solve (the next start)
  // per column (post_force), of the columns this rank holds: F and sum m u (this rank's part, then
  // all ranks'), its owner's F - G W, the springs' reactions (the group's: then all ranks');
  // of every column: F - G W + the riders' reaction; the messages (their layout: exchange)
  std::vector<double> sums, own_rhs, group_reaction, rider_reaction, work, rhs, send, recv;
  std::vector<double> ulo, uhi;  // per column this rank holds: the least and the largest u of its group's atoms
  std::unique_ptr<IceWater::Exchange> exchange;
  // local atoms by column (locate_atoms): those of column c are list[first[c]] .. list[first[c+1]-1],
  // with, in that order, their m, y_ref, slack s d and u = y - y_ref (post_force); per column the
  // least slack of its atoms here
  struct Binned {
    std::vector<int> first, list;
    std::vector<double> mass, yref, gap, u, least_gap;
  };
  Binned carried;                // the group's atoms
  int rider_bit;                 // keyword riders: the group whose other atoms float on the columns (0: none)
  Binned riding;                 // the riders
  int nlocated;                  // atom->nlocal then
  bigint located_build;          // neighbor->ncalls then
  int iterations;                // of the last solve
  bigint energy_step;            // step of the cached energies
  double energy[3];              // potential, kinetic, drift / width

  int column_of(double xref) const;
  void locate_atoms();
  void plan_exchange();
  void bin_atoms(bool riders, Binned &b) const;
  static double spring(double **f, const Binned &b, int c, double W, double g);
  bool is_rider(int mask) const { return (mask & rider_bit) && !(mask & groupbit); }
  bool driving() const;
  void read_modes(const char *file);
  void driven_accel(std::vector<double> &a) const;
  void build_columns();
  void energies();
};

}

#endif
#endif

/* ERROR/WARNING messages:

E: Illegal fix ice/water command: ...

The syntax is 'fix ID group ice/water H rho_w [keyword value ...]'; the message names the
argument and what is allowed.

E: Fix ice/water: ...

E: Illegal fix ice/water command: ... start ...

'start travelling|standing A k omega T' (A > 0, k > 0, omega >= 0, T > 0) or 'start modes FILE T'
(FILE: lines 'A k omega phase', k a multiple of 2 pi / L).

E: Fix ice/water: ...

The floe does not fit the model (a column without atoms, no periodic x, fix wave/ice acting
on the same atoms, a solve that did not converge); the message says which and what to do.

*/
