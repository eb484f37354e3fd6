/* LIGGGHTS-ICE: fix wave/ice, the transmitted flexural-gravity wave imposed on an ice floe
   (seed Sec. IV). Doc: docs/styles/fix_wave_ice.md */

#ifdef FIX_CLASS

FixStyle(wave/ice,FixWaveIce)

#else

#ifndef LMP_FIX_WAVE_ICE_H
#define LMP_FIX_WAVE_ICE_H

#include <vector>
#include "fix.h"

namespace LAMMPS_NS {

class FixWaveIce : public Fix {
 public:
  FixWaveIce(class LAMMPS *, int, char **);
  ~FixWaveIce();
  int setmask();
  void init();
  void setup(int);
  void post_force(int);
  void final_integrate();
  double compute_scalar();
  double compute_vector(int);
  void write_restart(FILE *);
  void restart(char *);
  void grow_arrays(int);
  void copy_arrays(int, int, int);
  void set_arrays(int);
  int pack_exchange(int, double *);
  int unpack_exchange(int, double *);
  int pack_restart(int, double *);
  void unpack_restart(int, int);
  int size_restart(int);
  int maxsize_restart();
  double memory_usage();

 private:
  double amplitude, k, omega, ramp, phase0;
  bigint origin;   // step at which the fix started (ramp begins)
  double work;     // this rank's share of the work of the imposed motion
  double work_ahead; // its part for the half step after the last imposition
  std::vector<double> fy_;   // the f_y that post_force cancelled, for the work
  // per atom: sin phi, cos phi and phi of its last imposition (ice_wave_phase.h; phi NaN: none
  // yet), kept with the atom (migration, sorting, restart files), so that the sines go on
  // alike whether a run is split, restarted or neither
  enum { SIN, COS, PHI, NPHASE };
  double **phase_;
  bigint last_imposed;       // step of the last imposition

  double mass_of(int i) const;
  double total_work(bool with_ahead);

  double wave_time(bigint step) const;   // time since the ramp ended
  void impose(double t, bool count_work);   // v_y of the group at wave time t
};

}

#endif
#endif

/* ERROR/WARNING messages:

E: Illegal fix wave/ice command: ...

The message names the keyword or value that is wrong and what is allowed.

*/
