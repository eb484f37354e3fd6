// Unit tests of the dispersion relations (src/ice_wave_dispersion.h), against the closed forms
// of their deep-water (kH >> 1) and long-wave (kH << 1) limits and of a thin plate.
#include <gtest/gtest.h>
#include <cmath>
#include "ice_wave_dispersion.h"
#include "seed_sea.h"

using namespace IceWave;

namespace {

// The root of f (f < 0 below it, f > 0 above) on k > 0 by bisection to rounding: the tests' own
// solver, independent of the package's Newton iteration.
template <class F>
double bisect(F f)
{
  double lo = 0.0, hi = 1.0;
  while (f(hi) < 0.0) hi *= 2.0;
  for (double k = 0.5 * hi; k > lo && k < hi; k = 0.5 * (lo + hi)) (f(k) < 0.0 ? lo : hi) = k;
  return lo;
}

// The relative shift k2 / k1 - 1 of the wavenumber under a light, soft plate, to first order in
// (m omega^2 - D k^4) / (rho_w g): omega^2 = g k tanh(kH) (1 + D k^4 / (rho_w g)) / (1 + m k tanh(kH) / rho_w)
// moves k tanh(kH) by that fraction, and d ln(k tanh kH) / d ln k = 1 + 2kH / sinh(2kH).
double thin_plate_shift(const Sea &s, double k1)
{
  const double x = 2.0 * k1 * s.H, k4 = k1 * k1 * k1 * k1;
  const double slope = 1.0 + (x > 700.0 ? 0.0 : x / std::sinh(x));
  return (s.rho_i * s.h * s.omega * s.omega - s.flexural_rigidity() * k4) / (s.rho_w * GRAVITY) / slope;
}

}  // namespace

TEST(IceWaveDispersion, RootsSatisfyTheirEquations)
{
  for (double period : {2.0, 3.14, 6.28, 12.0, 30.0}) {
    Sea s = seed_sea(period);
    double d;
    const double k1 = k_open(s), k2 = k_ice(s);
    EXPECT_LT(std::fabs(open_water(s, k1, d)) / (s.omega * s.omega), 1e-10);
    EXPECT_LT(std::fabs(ice_covered(s, k2, d)) / (s.rho_w * s.omega * s.omega), 1e-10);
    EXPECT_LT(root_error(s, open_water, k1), 1e-14);
    EXPECT_LT(root_error(s, ice_covered, k2), 1e-14);
    EXPECT_GT(k1, 0.0);
    EXPECT_GT(k2, 0.0);
  }
}

TEST(IceWaveDispersion, DeepWaterClosedForms)
{
  // kH >> 1 (H = 1e8 m): tanh kH = 1, omega^2 = g k and omega^2 (rho_w + rho_i h k) = k (D k^4 + rho_w g)
  for (double period : {2.0, 3.14, 6.28, 12.0, 30.0}) {
    const Sea s = seed_sea(period, 1e8);
    const double w2 = s.omega * s.omega, D = s.flexural_rigidity();
    EXPECT_NEAR(k_open(s), w2 / GRAVITY, 1e-12 * w2 / GRAVITY) << period;
    const double k2 = bisect([&](double k) { return k * (D * k * k * k * k + s.rho_w * GRAVITY) - w2 * (s.rho_w + s.rho_i * s.h * k); });
    EXPECT_NEAR(k_ice(s), k2, 1e-12 * k2) << period;
  }
}

TEST(IceWaveDispersion, LongWaveClosedForms)
{
  // kH << 1: omega / k -> sqrt(g H); from tanh x = x - x^3/3 + ..., k1 = k0 (1 + (k0 H)^2 / 6 + O(k0 H)^4),
  // k0 = omega / sqrt(g H); under the ice the same speed, shifted by the thin-plate term
  for (double period : {1e4, 1e6, 1e9}) {
    const Sea s = seed_sea(period);
    const double k0 = s.omega / std::sqrt(GRAVITY * s.H), x = k0 * s.H;
    const double k1 = k0 * (1.0 + x * x / 6.0);
    EXPECT_NEAR(k_open(s), k1, 1e-12 * k1) << period;
    const double shift = thin_plate_shift(s, k1);
    EXPECT_NEAR(k_ice(s) / k_open(s) - 1.0, shift, 1e-3 * shift + 1e-15) << period;
    EXPECT_NEAR(s.omega / k_ice(s), std::sqrt(GRAVITY * s.H), 1e-6 * std::sqrt(GRAVITY * s.H)) << period;
  }
}

TEST(IceWaveDispersion, ThinIceShiftsTheWaveByItsMass)
{
  // a thin plate is open water loaded by its mass: k2 / k1 - 1 = rho_i h omega^2 / (rho_w g) / (1 + 2kH / sinh 2kH)
  for (double h : {1e-3, 1e-6, 1e-9})
    for (double H : {10.0, 100.0, 1e8}) {
      const Sea s = seed_sea(6.28, H, h);
      const double shift = thin_plate_shift(s, k_open(s));
      EXPECT_NEAR(k_ice(s) / k_open(s) - 1.0, shift, 1e-3 * shift + 1e-15) << h << " " << H;
    }
}

TEST(IceWaveDispersion, IceLengthensTheWave)
{
  // flexural rigidity: the transmitted wave is longer than the open-water one (seed Sec. IV)
  for (double period : {3.14, 6.28}) {
    Sea s = seed_sea(period);
    EXPECT_LT(k_ice(s), k_open(s));
  }
}
