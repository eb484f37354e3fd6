// Unit tests of the dispersion relations (src/ice_wave_dispersion.h).
#include <gtest/gtest.h>
#include <cmath>
#include "ice_wave_dispersion.h"
#include "seed_sea.h"

using namespace IceWave;


TEST(IceWaveDispersion, RootsSatisfyTheirEquations)
{
  for (double period : {2.0, 3.14, 6.28, 12.0, 30.0}) {
    Sea s = seed_sea(period);
    double d;
    const double k1 = k_open(s), k2 = k_ice(s);
    EXPECT_LT(std::fabs(open_water(s, k1, d)) / (s.omega * s.omega), 1e-10);
    EXPECT_LT(std::fabs(ice_covered(s, k2, d)) / (s.rho_w * s.omega * s.omega), 1e-10);
    EXPECT_GT(k1, 0.0);
    EXPECT_GT(k2, 0.0);
  }
}

TEST(IceWaveDispersion, OpenWaterLimits)
{
  Sea s = seed_sea(3.0);
  s.H = 1e4;   // deep water: omega^2 = g k
  EXPECT_NEAR(k_open(s), s.omega * s.omega / GRAVITY, 1e-12 * k_open(s));
  s = seed_sea(300.0);
  s.H = 10.0;  // shallow water: omega = k sqrt(g H)
  EXPECT_NEAR(k_open(s), s.omega / std::sqrt(GRAVITY * s.H), 1e-3 * k_open(s));
}

TEST(IceWaveDispersion, VanishingIceGivesOpenWater)
{
  Sea s = seed_sea(6.28);
  s.h = 1e-6;   // the ice's mass shifts k by about rho_i h omega^2 / (rho_w g) = 1e-7
  EXPECT_NEAR(k_ice(s), k_open(s), 1e-6 * k_open(s));
}

TEST(IceWaveDispersion, IceLengthensTheWave)
{
  // flexural rigidity: the transmitted wave is longer than the open-water one (seed Sec. IV)
  for (double period : {3.14, 6.28}) {
    Sea s = seed_sea(period);
    EXPECT_LT(k_ice(s), k_open(s));
  }
}
