/* LIGGGHTS-ICE: fix wave/ice, the transmitted flexural-gravity wave imposed on an ice floe
   (seed Sec. IV). Doc: docs/styles/fix_wave_ice.md */

#ifdef FIX_CLASS

FixStyle(wave/ice,FixWaveIce)

#else

#ifndef LMP_FIX_WAVE_ICE_H
#define LMP_FIX_WAVE_ICE_H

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

  double wave_time(bigint step) const;   // time since the ramp ended
  void impose(double t);                 // v_y of the group at wave time t
};

}

#endif
#endif

/* ERROR/WARNING messages:

E: Illegal fix wave/ice command: ...

The message names the keyword or value that is wrong and what is allowed.

*/
