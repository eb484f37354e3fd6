// IceWavePhase::advance (src/ice_wave_phase.h) against libm: the turned sine and cosine after
// ANCHOR_EVERY steps of the sizes fix wave/ice meets stay within 1e-13 of sin and cos of the
// phase, for steps from the seed's (omega dt = 1.2e-5) to MAX_STEP, of one sign or random.
#include <gtest/gtest.h>
#include <cmath>
#include <random>
#include "ice_wave_phase.h"

using namespace LAMMPS_NS;

static double worst_after_anchor(double phi0, double lo, double hi, unsigned seed)
{
  std::mt19937_64 gen(seed);
  std::uniform_real_distribution<double> step(lo, hi);
  double phi = phi0, s = std::sin(phi), c = std::cos(phi), worst = 0.0;
  for (int n = 0; n < IceWavePhase::ANCHOR_EVERY; n++) {
    const double next = phi + step(gen);
    IceWavePhase::advance(s, c, next - phi);   // the fix takes the difference of two phases
    phi = next;
    worst = std::max(worst, std::max(std::fabs(s - std::sin(phi)), std::fabs(c - std::cos(phi))));
  }
  return worst;
}

TEST(WavePhase, SeedStepsOneSign)
{
  for (unsigned seed = 1; seed <= 20; seed++)
    EXPECT_LT(worst_after_anchor(0.1 * seed, -1.3e-5, -1.1e-5, seed), 1e-13);
}

TEST(WavePhase, LargestStepsBothSigns)
{
  const double m = IceWavePhase::MAX_STEP;
  for (unsigned seed = 1; seed <= 20; seed++) {
    EXPECT_LT(worst_after_anchor(-3.0 + 0.3 * seed, -m, m, seed), 1e-13);
    EXPECT_LT(worst_after_anchor(0.7 * seed, 0.9 * m, m, seed + 100), 1e-13);
  }
}

TEST(WavePhase, SeriesRemainderBelowRounding)
{
  // one turn by MAX_STEP from phi = 0: the series' sine and cosine of the step itself
  double s = 0.0, c = 1.0;
  IceWavePhase::advance(s, c, IceWavePhase::MAX_STEP);
  EXPECT_LE(std::fabs(s - std::sin(IceWavePhase::MAX_STEP)), 1e-18);
  EXPECT_LE(std::fabs(c - std::cos(IceWavePhase::MAX_STEP)), 2.3e-16);   // one ulp of 1
}
