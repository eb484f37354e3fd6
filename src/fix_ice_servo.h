/* LIGGGHTS-ICE: fix ice/servo, a lateral stress servo for the calibration tests: the periodic
   box width in x follows sigma_xx to a target (0: the seed's free lateral boundary) by an affine
   dilation of the box and the atoms' x. Doc: docs/styles/fix_ice_servo.md */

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
  double target, tau, modulus, thickness;   // sigma_xx target [Pa], relaxation time [s], K [Pa], D [m]
  double width0;                             // lx when the fix was defined
  double sigma;                              // sigma_xx at the last step [Pa], tension positive
  char *id_temp, *id_press;
  class Compute *pressure;

  double sigma_xx();
  void dilate(double factor);
};

}

#endif
#endif

/* ERROR/WARNING messages:

E: Illegal fix ice/servo command: ...

The syntax is 'fix ID group ice/servo x sigma_target tau K [thickness D]'; the message names
the argument and what is allowed.

E: Fix ice/servo needs a periodic x boundary

The servo changes the periodic box width; use 'boundary p ...'.

*/
