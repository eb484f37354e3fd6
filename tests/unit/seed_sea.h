// The seed's sea for the wave tests: h = 1 m of ice (E = 6 GPa, nu = 0.3, rho_i = 922.5) on
// water 100 m deep (rho_w = 1025), at a given wave period; depth and thickness may be changed.
#ifndef ICE_TEST_SEED_SEA_H
#define ICE_TEST_SEED_SEA_H

#include <cmath>
#include "ice_wave_dispersion.h"

inline IceWave::Sea seed_sea(double period, double H = 100.0, double h = 1.0)
{
  IceWave::Sea s;
  s.omega = 2.0 * M_PI / period;
  s.H = H;
  s.h = h;
  s.E = 6.0e9;
  s.nu = 0.3;
  s.rho_i = 922.5;
  s.rho_w = 1025.0;
  return s;
}

#endif
