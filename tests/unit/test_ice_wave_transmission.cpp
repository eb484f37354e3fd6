// Unit tests of the Fox & Squire scattering solution (src/ice_wave_transmission.h): the seed's
// anchors, energy conservation, and the closed forms of the long-wave, deep-water, thin-plate and
// soft-plate limits, at the extremes of period, depth, thickness and stiffness.
#include <gtest/gtest.h>
#include <cmath>
#include "ice_wave_transmission.h"
#include "seed_sea.h"

using namespace IceWave;

namespace {

// m omega^2 / (rho_w g): the plate's mass against the buoyancy, the size of its effect on a wave
double mass_ratio(const Sea &s) { return s.rho_i * s.h * s.omega * s.omega / (s.rho_w * GRAVITY); }

// The checks a sound solution passes: the roots to rounding, a backward-stable solve, energy to tol.
void expect_sound(const Scattering &r, double tol, const std::string &what)
{
  EXPECT_LT(r.root_error, 1e-12) << what;
  EXPECT_LT(r.solve_residual, 1e-12) << what;
  EXPECT_LT(std::fabs(r.energy_residual), tol) << what;
  EXPECT_GT(std::abs(r.T), 0.0) << what;
  EXPECT_LE(std::abs(r.R), 1.0) << what;
}

// int_{-H}^0 psi_k chi_p dz by Simpson's rule (h^4 error: 1e-14 with 20000 panels over kH <= 10)
cplx quadrature_overlap(cplx k, cplx p, double H)
{
  const int n = 20000;
  cplx sum = 0.0;
  for (int i = 0; i <= n; i++) {
    const double z = -H + H * i / n, w = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
    sum += w * std::cosh(k * (z + H)) / std::cosh(k * H) * std::cosh(p * (z + H)) / std::cosh(p * H);
  }
  return sum * H / (3.0 * n);
}

}  // namespace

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

TEST(IceWaveTransmission, ComplexRootOfThinSoftStiffAndHeavyPlates)
{
  // a plate 1 nm thick (l = (D / a0)^{1/4} = 4e-6 m), one of E = 1e-30 Pa (l = 2e-9 m), one of
  // 1e15 Pa, one at 1 + 1e-12 times the period where its inertia meets the buoyancy (a0 -> 0),
  // and long and shallow waves: the root in the open first quadrant, Newton step to rounding
  Sea cases[7] = {seed_sea(6.28, 100.0, 1e-9), seed_sea(6.28), seed_sea(6.28), seed_sea(1.0), seed_sea(1e9),
                  seed_sea(6.28, 1.5), seed_sea(6.28, 1e8)};
  cases[1].E = 1e-30;
  cases[2].E = 1e15;
  cases[3].omega = std::sqrt(cases[3].rho_w * GRAVITY / (cases[3].rho_i * cases[3].h)) / (1.0 + 1e-12);
  for (const Sea &s : cases) {
    const cplx p = complex_ice_root(s);
    EXPECT_GT(p.real(), 0.0) << s.E << " " << s.h << " " << s.omega << " " << s.H;
    EXPECT_GT(p.imag(), 0.0) << s.E << " " << s.h << " " << s.omega << " " << s.H;
    EXPECT_LT(std::abs(ice_newton_step(s, p) / p), 1e-13) << s.E << " " << s.h << " " << s.omega << " " << s.H;
  }
}

TEST(IceWaveTransmission, OverlapIsTheIntegralOfTheModes)
{
  // C(k, p) = int psi_k chi_p dz against quadrature, for real, complex and imaginary modes, two
  // that coincide to 1e-13 (where (K - lambda) / (k^2 - p^2) is 0 / 0 in double) and p = k
  const double H = 10.0;
  const cplx k0(0.3, 0.0), p0(0.2, 0.0), pc(0.35, 0.4), ik(0.0, 0.5), iq(0.0, 0.5 * (1.0 + 1e-13));
  const cplx pairs[][2] = {{k0, p0}, {k0, pc}, {k0, -std::conj(pc)}, {ik, iq}, {ik, cplx(0.0, 0.8)},
                           {ik, pc}, {k0, iq}, {pc, pc}, {k0, k0}, {ik, ik}};
  for (const auto &kp : pairs) {
    const cplx want = quadrature_overlap(kp[0], kp[1], H), got = overlap(kp[0], kp[1], H);
    EXPECT_LT(std::abs(got - want), 1e-12 * std::abs(want)) << kp[0] << " " << kp[1];
  }
  // A = (H sech^2 kH + tanh(kH) / k) / 2 at p = k; in deep water int e^{(k+p) z} dz = 1 / (k + p)
  EXPECT_NEAR(overlap(k0, k0, H).real(), 0.5 * (H / std::pow(std::cosh(0.3 * H), 2) + std::tanh(0.3 * H) / 0.3), 1e-15);
  for (const cplx p : {p0, pc, -std::conj(pc)}) {
    const cplx deep = overlap(k0, p, 1e8), want = 1.0 / (k0 + (p.real() < 0.0 ? -p : p));
    EXPECT_LT(std::abs(deep - want), 1e-15 * std::abs(want)) << p;
  }
}

TEST(IceWaveTransmission, EnergyIsConservedAndConverges)
{
  for (double period : {3.14, 6.28}) {
    double previous_change = 1.0, previous_T = 0.0, previous_res = 1.0;
    for (int N : {25, 50, 100, 200, 400}) {
      const Scattering r = scatter(seed_sea(period), N);
      const double change = std::fabs(std::abs(r.T) - previous_T);
      if (N > 50) { EXPECT_LT(change, previous_change); }   // T settles as modes are added
      EXPECT_LT(std::fabs(r.energy_residual), previous_res * 1.01);
      previous_change = change;
      previous_T = std::abs(r.T);
      previous_res = std::fabs(r.energy_residual);
    }
    EXPECT_LT(previous_res, 1e-4);
  }
}

TEST(IceWaveTransmission, EnergyIsConservedFromShortToVeryLongWavesAndDeepWater)
{
  // 400 modes: |R|^2 + (flux ratio)|T|^2 = 1 to 1e-3, with a sound solve and T != 0, from 2.5 s to
  // 1e9 s and from 10 m to 1e8 m of water (the limits where a failed solve gave T = 0, |R| = 1)
  for (double period : {2.5, 3.14, 6.28, 12.0, 30.0, 100.0, 1e3, 1e4, 1e6, 1e9})
    for (double H : {10.0, 100.0, 1e4, 1e8}) {
      const Scattering r = scatter(seed_sea(period, H), 400);
      expect_sound(r, 1e-3, std::to_string(period) + " s, " + std::to_string(H) + " m");
      EXPECT_LE(r.depth, H);
    }
}

TEST(IceWaveTransmission, LongWavesPassUnchanged)
{
  const Scattering r = scatter(seed_sea(200.0), 100);
  EXPECT_NEAR(std::abs(r.T), 1.0, 1e-3);
  EXPECT_LT(std::abs(r.R), 1e-3);
}

TEST(IceWaveTransmission, LongWaveClosedForm)
{
  // kH << 1: shallow-water matching of the potential (1 + R = T_0) and of the flux
  // (k1 (1 - R) = k2 T_0) gives R = (k1 - k2) / (k1 + k2), T_0 = 2 k1 / (k1 + k2), and the
  // displacement T = T_0 lambda_0 / K = T_0 rho_w g / (D k2^4 + a0): |T| -> 1, |R| -> 0
  for (double period : {1e4, 1e6, 1e9}) {
    const Sea s = seed_sea(period);
    const Scattering r = scatter(s, 400);
    const double k1 = r.k1, k2 = r.k2, D = s.flexural_rigidity();
    const double T = 2.0 * k1 / (k1 + k2) * s.rho_w * GRAVITY / (D * k2 * k2 * k2 * k2 + s.net_restoring());
    const double R = std::fabs(k1 - k2) / (k1 + k2);
    EXPECT_NEAR(std::abs(r.T), T, 1e-3 * (T - 1.0) + 1e-14) << period;
    EXPECT_NEAR(std::abs(r.R), R, 1e-3 * R + 1e-14) << period;
    expect_sound(r, 1e-14, std::to_string(period) + " s");
  }
}

TEST(IceWaveTransmission, DeepWaterIsAnyDeepEnoughWater)
{
  // H = 1e8 m: the modes are matched over DEEP / Re p1 (a few hundred metres), and R, T are those
  // of 400 m of water (bottom effect e^{-2 Re p1 H} = 3e-11) with 800 modes, to the truncation
  for (double period : {3.14, 6.28}) {
    const Scattering deep = scatter(seed_sea(period, 1e8), 400), finite = scatter(seed_sea(period, 400.0), 800);
    EXPECT_LT(deep.depth, 1e3) << period;
    EXPECT_NEAR(std::abs(deep.T), std::abs(finite.T), 5e-4 * std::abs(finite.T)) << period;
    EXPECT_NEAR(std::abs(deep.R), std::abs(finite.R), 5e-4 * std::abs(finite.R)) << period;
    expect_sound(deep, 1e-3, std::to_string(period) + " s");
  }
}

TEST(IceWaveTransmission, ThinPlateIsOpenWater)
{
  // 1 nm of ice, stiff or soft: open water loaded by a mass ratio m omega^2 / (rho_w g) = 9e-11
  for (double E : {6e9, 1e-30})
    for (double period : {3.14, 6.28}) {
      Sea s = seed_sea(period, 100.0, 1e-9);
      s.E = E;
      const Scattering r = scatter(s, 400);
      EXPECT_NEAR(std::abs(r.T), 1.0, 3.0 * mass_ratio(s)) << E << " " << period;
      EXPECT_LT(std::abs(r.R), mass_ratio(s)) << E << " " << period;
      EXPECT_NEAR(r.k2, r.k1, 2.0 * mass_ratio(s) * r.k1) << E << " " << period;
      expect_sound(r, 1e-12, "thin");
    }
}

TEST(IceWaveTransmission, SoftPlateTendsToAMassLoading)
{
  // E -> 0 with h = 1 m: the plate's edge layer l = (D / a0)^{1/4} shrinks (1e-6 m at 1e-20 Pa,
  // 2e-9 m at 1e-30 Pa) and R, T settle on those of a loose mass on the water
  Sea s = seed_sea(6.28);
  s.E = 1e-20;
  const Scattering a = scatter(s, 400);
  s.E = 1e-30;
  const Scattering b = scatter(s, 400);
  EXPECT_NEAR(std::abs(b.T), std::abs(a.T), 1e-6);
  EXPECT_NEAR(std::abs(b.R), std::abs(a.R), 1e-6);
  expect_sound(b, 1e-6, "soft");
}

TEST(IceWaveTransmission, SolveReportsItsBackwardError)
{
  // a sound system to rounding, a singular one (what the 1e8 m, 400-mode system was) at O(1)
  Eigen::MatrixXcd M(2, 2);
  Eigen::VectorXcd b(2);
  b << 1.0, 0.0;
  double backward;
  M << 2.0, 1.0, 1.0, 3.0;
  solve_equilibrated(M, b, backward);
  EXPECT_LT(backward, 1e-15);
  M << 1.0, 1.0, 1.0, 1.0;
  solve_equilibrated(M, b, backward);
  EXPECT_GT(backward, 0.1);
}

TEST(IceWaveTransmission, SeedAnchors)
{
  // seed Sec. IV / Table 1 (h = 1 m, H = 100 m): T about 1/3 at 6.28 s, about 0.08 at 3.14 s
  EXPECT_NEAR(std::abs(scatter(seed_sea(6.28), 400).T), 1.0 / 3.0, 0.1 / 3.0);
  EXPECT_NEAR(std::abs(scatter(seed_sea(3.14), 400).T), 0.08, 0.008);
}
