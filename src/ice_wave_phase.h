/* LIGGGHTS-ICE: the imposed wave's sine without a libm call per particle and step.

   fix wave/ice sets v_y = a sin(phi) (or a cos(phi) in its preparation), phi = k2 x + b(t), for
   every particle at every step. Between two steps a particle's phase moves by
   delta = k2 dx - omega dt, of order 1e-5 to 1e-3, so (sin phi, cos phi) is turned by delta, with
   sin delta and cos delta from their Taylor series:
     cos delta = 1 - delta^2/2 + delta^4/24     remainder below delta^6/720
     sin delta = delta - delta^3/6 + delta^5/120   remainder below delta^7/5040
   Up to MAX_STEP both remainders stay below 1e-17 (6e-18 and 3e-21), far below the rounding
   of a double; a larger step is evaluated exactly. What is left is the rounding of the turn
   itself, a few units in the last place per step, which adds up: the fix therefore evaluates
   sin and cos exactly again every ANCHOR_EVERY steps (and whenever the atoms have been
   reordered). tests/unit/test_ice_wave_phase.cpp bounds the error after ANCHOR_EVERY steps. */

#ifndef LMP_ICE_WAVE_PHASE_H
#define LMP_ICE_WAVE_PHASE_H

namespace LAMMPS_NS {
namespace IceWavePhase {

const double MAX_STEP = 4e-3;     // the largest |delta| the series take
const int ANCHOR_EVERY = 1000;    // steps between exact evaluations

// (s, c) = (sin phi, cos phi) turned to phi + delta, |delta| <= MAX_STEP
inline void advance(double &s, double &c, double delta)
{
  const double d2 = delta * delta;
  const double cd = 1.0 - d2 * (0.5 - d2 * (1.0 / 24.0));
  const double sd = delta * (1.0 - d2 * ((1.0 / 6.0) - d2 * (1.0 / 120.0)));
  const double s_new = s * cd + c * sd;
  c = c * cd - s * sd;
  s = s_new;
}

}  // namespace IceWavePhase
}  // namespace LAMMPS_NS

#endif
