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
  int setmask();
  void init();
  void setup(int);
  void post_force(int);
  void final_integrate();
  double compute_scalar();
  double compute_vector(int);
  void write_restart(FILE *);
  void restart(char *);

 private:
  double amplitude, k, omega, ramp, phase0;
  bigint origin;   // step at which the fix started (ramp begins)
  double work;     // this rank's share of the work of the imposed motion
  double work_ahead; // its part for the half step after the last imposition
  std::vector<double> fy_;   // the f_y that post_force cancelled, for the work
  std::vector<double> sin_, cos_, phi_;   // per local atom: sin and cos of its phase phi (ice_wave_phase.h)
  bigint anchored_;          // the step of the last exact evaluation (-1: none)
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
