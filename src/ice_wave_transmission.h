/* LIGGGHTS-ICE: reflection and transmission of a water wave at the edge of a semi-infinite
   thin elastic plate (sea ice) with a free edge, on water of finite depth: the matched
   eigenfunction expansion of Fox & Squire (1990), as used in the seed's Sec. IV.

   Time factor e^{-i omega t}; open water x < 0, ice x > 0; z in [-H, 0]; the draft is
   neglected. Open water: phi1 = e^{i k0 x} psi_0 + sum_n R_n e^{-i k_n x} psi_n, with
   k tanh(kH) = K = omega^2/g (k0 real, k_n = i kappa_n). Ice: phi2 = sum_m T_m e^{i p_m x} chi_m,
   with (D p^4 + rho_w g - rho_i h omega^2) p tanh(pH) = rho_w omega^2 (p0 real, two complex
   roots with Im p > 0, the rest p_m = i q_m). psi, chi = cosh(k (z+H))/cosh(kH).
   Continuity of phi and phi_x at x = 0, projected on psi_j (j = 0..N), gives
     sum_m (p_m + k_j) C_jm T_m = 2 k0 A_0 delta_j0,   C_jm = (K - lambda_m)/(k_j^2 - p_m^2),
   lambda_m = p_m tanh(p_m H), A_j = int psi_j^2 dz; the free edge (no bending moment, no shear
   force) adds sum_m T_m lambda_m p_m^2 = 0 and sum_m T_m lambda_m p_m^3 = 0.
   Displacement amplitudes: R = (sum_m T_m C_0m)/A_0 - 1, T = T_0 lambda_0 / K.
   Energy: |R|^2 + F_t/F_i = 1, F_i = rho_w omega k0 A_0 / 2, F_t = rho_w omega p0 A'_0 |T_0|^2/2
   + D p0^3 omega |zeta_t|^2 (fluid and plate-bending fluxes), checked as energy_residual.

   Numerics, for any depth and period:
   - C_jm = int psi_j chi_m dz is evaluated as a divided difference (overlap()), finite when
     two modes coincide to rounding (long waves, thin or soft ice: K - lambda_m and
     k_j^2 - p_m^2 are then both 0 in double), with sech from e^{-2kH} (no overflow in deep
     water; the C library's complex tanh has no overflow either); A_j = C(k_j, k_j).
   - Below DEEP / (the smallest of k1, k2, Re p1) the bottom changes the waves by e^{-2 DEEP}
     = 4e-11, far below the truncation error of the modes: the modes are matched over that
     depth (Scattering::depth), where N of them resolve the edge (over the full depth they would
     not: 400 modes over 1e8 m of water are 2.5e5 m apart, the edge's scale is 10 m).
   - The complex root starts from the deep- or shallow-water polynomial in a scaled wavenumber
     (coefficients at most 1: the unscaled companion matrix of a thin or soft plate, entries
     1e22, has no such eigenvalue); lambda of the complex pair is p tanh(pH) (the other side,
     rho_w omega^2 / (D p^4 + a0), cancels).
   - The system is equilibrated before it is solved; its backward error, the roots'
     Newton steps and the energy residual are returned for the caller to check. */

#ifndef LMP_ICE_WAVE_TRANSMISSION_H
#define LMP_ICE_WAVE_TRANSMISSION_H

#include <Eigen/Dense>
#include <algorithm>
#include <complex>
#include <limits>
#include <vector>
#include "ice_wave_dispersion.h"

namespace IceWave {

typedef std::complex<double> cplx;

// Water deeper than DEEP over the slowest decay rate of the waves with depth acts as infinitely
// deep (to e^{-2 DEEP} = 4e-11).
const double DEEP = 12.0;

struct Scattering {
  double k1, k2;            // open-water and ice-covered wavenumbers (at the full depth)
  cplx R, T;                // reflection and transmission of the surface displacement
  double flux_ratio;        // F_t / (F_i |T|^2), from the two propagating modes alone
  double energy_residual;   // |R|^2 + flux_ratio |T|^2 - 1
  double solve_residual;    // normwise backward error of the (equilibrated) matching system
  double root_error;        // largest relative Newton step left at k1, k2 and the complex root
  double depth;             // the depth the modes are matched over: min(H, DEEP / decay rate)
  int modes;
};

// sinh(z) / z, 1 at z = 0.
inline cplx sinhc(cplx z) { return z == 0.0 ? cplx(1.0) : std::sinh(z) / z; }

// (tanh a - tanh b) / (a - b) = 4 e^{-(a+b)} sinhc(a - b) / ((1 + e^{-2a})(1 + e^{-2b})) for
// Re a, Re b >= 0: sech^2 a at b = a, without cancellation as b -> a, without overflow.
inline cplx tanh_slope(cplx a, cplx b)
{
  const cplx ea = std::exp(-2.0 * a), eb = std::exp(-2.0 * b), d = a - b;
  const cplx den = (1.0 + ea) * (1.0 + eb);
  if (std::abs(d) < 1.0) return 4.0 * std::exp(-(a + b)) * sinhc(d) / den;
  return 2.0 * (eb - ea) / (d * den);
}

// C(k, p) = int_{-H}^0 psi_k chi_p dz = (k tanh kH - p tanh pH) / (k^2 - p^2), even in k and in
// p, as the divided difference [tanh kH + pH tanh_slope(kH, pH)] / (k + p) with k, p turned
// into the right half-plane; at p = k it is A = (H sech^2 kH + tanh(kH) / k) / 2.
inline cplx overlap(cplx k, cplx p, double H)
{
  if (k.real() < 0.0) k = -k;
  if (p.real() < 0.0) p = -p;
  return (std::tanh(k * H) + p * H * tanh_slope(k * H, p * H)) / (k + p);
}

// The n-th root (n >= 1) of q sin(qH) + c(q) cos(qH) = 0 (q tan(qH) = -c(q), without the poles)
// in ((n - 1/2) pi/H, n pi/H), c > 0, where the left side changes sign: bisection to rounding.
template <class C>
double imaginary_root(double H, int n, C c)
{
  double lo = (n - 0.5) * M_PI / H, hi = n * M_PI / H;
  const bool lo_positive = n % 2 == 1;   // sin((n - 1/2) pi) = (-1)^(n-1)
  for (double q = 0.5 * (lo + hi); q > lo && q < hi; q = 0.5 * (lo + hi)) {
    if ((q * std::sin(q * H) + c(q) * std::cos(q * H) > 0.0) == lo_positive) lo = q;
    else hi = q;
  }
  return 0.5 * (lo + hi);
}

// The Newton step f / f' of f(p) = (D p^4 + a0) p tanh(pH) - rho_w omega^2 at Re p >= 0.
inline cplx ice_newton_step(const Sea &s, cplx p)
{
  const double D = s.flexural_rigidity();
  const cplx t = std::tanh(p * s.H), p4 = p * p * p * p, a = D * p4 + s.net_restoring();
  const cplx f = a * p * t - s.rho_w * s.omega * s.omega;
  const cplx df = 4.0 * D * p4 * t + a * (t + p * s.H * tanh_slope(p * s.H, p * s.H));
  return f / df;
}

// A root r of xi^n + c1 xi - c0 = 0 (c0, c1 in [0, 1]: a scaled wavenumber's polynomial), by
// its companion matrix, with Im r > 0 and Re r > 0, or, if squared (the polynomial is in p^2),
// with Im r > 0, returned as sqrt(r); 0 if none.
template <int n>
cplx first_quadrant_root(double c0, double c1, bool squared)
{
  Eigen::Matrix<double, n, n> comp = Eigen::Matrix<double, n, n>::Zero();
  for (int i = 1; i < n; i++) comp(i, i - 1) = 1.0;
  comp(0, n - 1) = c0;
  comp(1, n - 1) = -c1;
  const Eigen::EigenSolver<Eigen::Matrix<double, n, n> > es(comp);
  for (int i = 0; i < n; i++) {
    const cplx r = es.eigenvalues()[i];
    if (r.imag() > 1e-12 * std::abs(r) && (squared || r.real() > 0.0)) return squared ? std::sqrt(r) : r;
  }
  return 0.0;
}

// The complex root of the ice dispersion relation with Re p > 0, Im p > 0 (Fox & Squire: one
// such root, and -conj(p)). Guesses: deep water (tanh = 1), D p^5 + a0 p = rho_w omega^2, and
// shallow (tanh = pH), D H u^3 + a0 H u = rho_w omega^2 in u = p^2, each in the wavenumber
// scaled by the larger of the two balances, (a0 / D)^{1/4} and (rho_w omega^2 / D)^{1/5} (deep)
// or (rho_w omega^2 / (D H))^{1/6} (shallow), so that its coefficients are at most 1 however soft,
// stiff or heavy the plate. Newton with tanh from the guess whose regime it is in (Re p H above
// or below 1), then from the other; NaN if neither ends in the open first quadrant.
inline cplx complex_ice_root(const Sea &s)
{
  const double D = s.flexural_rigidity(), a0 = s.net_restoring(), c = s.rho_w * s.omega * s.omega / D;
  const double bend = std::pow(a0 / D, 0.25);
  const double pd = std::max(bend, std::pow(c, 0.2)), ph = std::max(bend, std::pow(c / s.H, 1.0 / 6.0));
  cplx guess[2] = {pd * first_quadrant_root<5>(c / std::pow(pd, 5), a0 / D / std::pow(pd, 4), false),
                   ph * first_quadrant_root<3>(c / s.H / std::pow(ph, 6), a0 / D / std::pow(ph, 4), true)};
  if (guess[0].real() * s.H < 1.0) std::swap(guess[0], guess[1]);
  for (cplx p : guess) {
    for (int it = 0; it < 100 && p.real() > 0.0; it++) {
      const cplx step = ice_newton_step(s, p);
      p -= step;
      if (std::abs(step) <= 1e-15 * std::abs(p)) break;
    }
    if (p.real() > 1e-8 * std::abs(p) && p.imag() > 1e-8 * std::abs(p) &&
        std::abs(ice_newton_step(s, p)) <= 1e-12 * std::abs(p))
      return p;
  }
  return cplx(std::numeric_limits<double>::quiet_NaN(), 0.0);
}

// The sea over the depth the modes are matched on: the bottom raised to DEEP / the slowest decay
// rate with depth (k1, k2, Re p1) where it is deeper, since below that it does not matter.
inline Sea matched_sea(const Sea &s)
{
  Sea m = s;
  const double decay = std::min(std::min(k_open(s), k_ice(s)), complex_ice_root(s).real());
  if (decay * s.H > DEEP) m.H = DEEP / decay;
  return m;
}

// The larger of a and b, NaN if either is (std::max and std::fmax drop a NaN).
inline double worst(double a, double b) { return std::isnan(a) || a > b ? a : b; }

// Solves M x = b with the rows, then the columns, scaled to a largest entry of 1 (the modes'
// normalisation at the surface spreads them over many decades), full pivoting and one step of
// refinement; backward: the normwise backward error of the scaled system,
// |M y - b| / (|M| |y| + |b|) in the infinity norm (rounding for a sound solve, O(1) for a
// singular or non-finite one).
inline Eigen::VectorXcd solve_equilibrated(Eigen::MatrixXcd M, Eigen::VectorXcd b, double &backward)
{
  const Eigen::VectorXd r = M.cwiseAbs().rowwise().maxCoeff().cwiseInverse();
  M = r.asDiagonal() * M;
  b = r.asDiagonal() * b;
  const Eigen::VectorXd c = M.cwiseAbs().colwise().maxCoeff().cwiseInverse().transpose();
  M = M * c.asDiagonal();
  const Eigen::FullPivLU<Eigen::MatrixXcd> lu(M);
  Eigen::VectorXcd y = lu.solve(b);
  y += lu.solve(b - M * y);
  const double norm_M = M.cwiseAbs().rowwise().sum().maxCoeff();
  backward = (M * y - b).cwiseAbs().maxCoeff() / (norm_M * y.cwiseAbs().maxCoeff() + b.cwiseAbs().maxCoeff());
  return c.asDiagonal() * y;
}

inline Scattering scatter(const Sea &sea, int N)
{
  const Sea s = matched_sea(sea);
  const double K = s.omega * s.omega / GRAVITY, H = s.H;
  const double D = s.flexural_rigidity(), w2 = s.omega * s.omega, a0 = s.net_restoring();
  Scattering out;
  out.modes = N;
  out.depth = H;
  out.k1 = k_open(sea);
  out.k2 = k_ice(sea);
  const double k1 = k_open(s), k2 = k_ice(s);
  const cplx pc = complex_ice_root(s);
  out.root_error = worst(worst(root_error(s, open_water, k1), root_error(s, ice_covered, k2)),
                         std::abs(ice_newton_step(s, pc) / pc));

  // open-water modes k_j (j = 0..N), lambda = K; ice modes p_m (m = 0..N+2) with lambda_m from
  // the side of the relation that does not cancel: rho_w omega^2 / (D p^4 + a0) for the real and
  // imaginary ones (D p^4 > 0), p tanh(pH) for the complex pair
  const auto c_ice = [&](double q) { return s.rho_w * w2 / (D * q * q * q * q + a0); };
  std::vector<cplx> k(N + 1), p(N + 3), lam(N + 3);
  k[0] = k1;
  for (int j = 1; j <= N; j++) k[j] = cplx(0.0, imaginary_root(H, j, [K](double) { return K; }));
  p[0] = k2;
  p[1] = pc;
  p[2] = -std::conj(pc);
  lam[0] = c_ice(k2);
  lam[1] = pc * std::tanh(pc * H);
  lam[2] = std::conj(lam[1]);
  for (int m = 3; m < N + 3; m++) {
    p[m] = cplx(0.0, imaginary_root(H, m - 2, c_ice));
    lam[m] = c_ice(p[m].imag());
  }

  const int n = N + 3;
  Eigen::MatrixXcd M(n, n);
  Eigen::VectorXcd rhs = Eigen::VectorXcd::Zero(n);
  for (int j = 0; j <= N; j++)
    for (int m = 0; m < n; m++) M(j, m) = (p[m] + k[j]) * overlap(k[j], p[m], H);
  for (int m = 0; m < n; m++) {
    M(N + 1, m) = lam[m] * p[m] * p[m];          // no bending moment at the edge
    M(N + 2, m) = lam[m] * p[m] * p[m] * p[m];   // no shear force at the edge
  }
  const double A0 = overlap(k[0], k[0], H).real();
  rhs(0) = 2.0 * k[0] * A0;
  const Eigen::VectorXcd Tm = solve_equilibrated(M, rhs, out.solve_residual);

  cplx c0 = 0.0;
  for (int m = 0; m < n; m++) c0 += Tm(m) * overlap(k[0], p[m], H);
  out.R = c0 / A0 - 1.0;
  out.T = Tm(0) * lam[0] / K;

  // F_t / (F_i |T|^2) with zeta_t = T_0 lambda_0 / omega and T = T_0 lambda_0 / K
  const double A2 = overlap(p[0], p[0], H).real(), l0 = lam[0].real();
  out.flux_ratio = K * K / (l0 * l0) * (k2 * A2 + 2.0 * D * k2 * k2 * k2 * l0 * l0 / (s.rho_w * w2)) / (k1 * A0);
  out.energy_residual = std::norm(out.R) + out.flux_ratio * std::norm(out.T) - 1.0;
  return out;
}

}  // namespace IceWave

#endif
