// Unit tests of the Fox & Squire scattering solution (src/ice_wave_transmission.h).
#include <gtest/gtest.h>
#include <cmath>
#include "ice_wave_transmission.h"
#include "seed_sea.h"

using namespace IceWave;


TEST(IceWaveTransmission, ComplexRootSolvesTheDispersionRelation)
{
  const Sea s = seed_sea(6.28);
  const cplx p = complex_ice_root(s);
  const double D = s.flexural_rigidity(), w2 = s.omega * s.omega;
  const cplx f = (D * p * p * p * p + s.rho_w * GRAVITY - s.rho_i * s.h * w2) * p * std::tanh(p * s.H) - s.rho_w * w2;
  EXPECT_GT(p.real(), 0.0);
  EXPECT_GT(p.imag(), 0.0);
  EXPECT_LT(std::abs(f) / (s.rho_w * w2), 1e-10);
}

TEST(IceWaveTransmission, EnergyIsConservedAndConverges)
{
  for (double period : {3.14, 6.28}) {
    double previous_change = 1.0, previous_T = 0.0, previous_res = 1.0;
    for (int N : {25, 50, 100, 200, 400}) {
      const Scattering r = scatter(seed_sea(period), N);
      const double change = std::fabs(std::abs(r.T) - previous_T);
      if (N > 50) EXPECT_LT(change, previous_change);   // T settles as modes are added
      EXPECT_LT(std::fabs(r.energy_residual), previous_res * 1.01);
      previous_change = change;
      previous_T = std::abs(r.T);
      previous_res = std::fabs(r.energy_residual);
    }
    EXPECT_LT(previous_res, 1e-4);
  }
}

TEST(IceWaveTransmission, LongWavesPassUnchanged)
{
  const Scattering r = scatter(seed_sea(200.0), 100);
  EXPECT_NEAR(std::abs(r.T), 1.0, 1e-3);
  EXPECT_LT(std::abs(r.R), 1e-3);
}

TEST(IceWaveTransmission, SeedAnchors)
{
  // seed Sec. IV / Table 1 (h = 1 m, H = 100 m): T about 1/3 at 6.28 s, about 0.08 at 3.14 s
  EXPECT_NEAR(std::abs(scatter(seed_sea(6.28), 400).T), 1.0 / 3.0, 0.1 / 3.0);
  EXPECT_NEAR(std::abs(scatter(seed_sea(3.14), 400).T), 0.08, 0.008);
}
