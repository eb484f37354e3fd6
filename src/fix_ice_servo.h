/* LIGGGHTS-ICE: fix ice/servo, a lateral stress servo for the calibration tests: the periodic
   box width in x (or a 3D slab's depth in z) follows sigma_xx (sigma_zz) to a target (0: the
   seed's free lateral boundary) by an affine dilation of the box and the atoms' x (z).
   Doc: docs/styles/fix_ice_servo.md */

#ifdef FIX_CLASS

FixStyle(ice/servo,FixIceServo)

#else

#ifndef LMP_FIX_ICE_SERVO_H
#define LMP_FIX_ICE_SERVO_H

#include "fix.h"

namespace LAMMPS_NS {

class FixIceServo : public Fix {
 public:
  FixIceServo(class LAMMPS *, int, char **);
  ~FixIceServo();
  int setmask();
  void init();
  void setup(int);
  void end_of_step();
  double compute_vector(int);

 private:
  int dim;                                   // 0: x, 2: z
  double target, tau, modulus, thickness;   // sigma_dd target [Pa], relaxation time [s], K [Pa], D [m]
  double width0;                             // the box's length in d when the fix was defined
  double sigma;                              // sigma_dd at the last step [Pa], tension positive
  char *id_temp, *id_press;
  class Compute *pressure;

  double normal_stress();
  void dilate(double factor);
};

}

#endif
#endif

/* ERROR/WARNING messages:

E: Illegal fix ice/servo command: ...

The syntax is 'fix ID group ice/servo x|z sigma_target tau K [thickness D]'; the message names
the argument and what is allowed.

E: Fix ice/servo needs a periodic x boundary

The servo changes the periodic box width; use 'boundary p ...'.

E: Fix ice/servo z needs a 3D slab with a periodic z boundary

The z servo changes the periodic box depth of a 3D slab; use 'boundary p m p'.

*/
