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
   + D p0^3 omega |zeta_t|^2 (fluid and plate-bending fluxes), checked as energy_residual. */

#ifndef LMP_ICE_WAVE_TRANSMISSION_H
#define LMP_ICE_WAVE_TRANSMISSION_H

#include <Eigen/Dense>
#include <complex>
#include <vector>
#include "ice_wave_dispersion.h"

namespace IceWave {

typedef std::complex<double> cplx;

struct Scattering {
  double k1, k2;       // open-water and ice-covered wavenumbers
  cplx R, T;           // reflection and transmission of the surface displacement
  double flux_ratio;   // F_t / (F_i |T|^2): |R|^2 + flux_ratio |T|^2 = 1
  double energy_residual;
  int modes;
};

// The n-th root (n >= 1) of q tan(qH) = -c(q) in ((n - 1/2) pi/H, n pi/H), c > 0, by bisection.
template <class C>
double imaginary_root(double H, int n, C c)
{
  double lo = (n - 0.5) * M_PI / H * (1.0 + 1e-14), hi = n * M_PI / H;
  for (int it = 0; it < 200 && hi - lo > 1e-16 * hi; it++) {
    const double q = 0.5 * (lo + hi);
    if (q * std::tan(q * H) + c(q) < 0.0) lo = q;
    else hi = q;
  }
  return 0.5 * (lo + hi);
}

// The complex root of the ice dispersion relation with Re p > 0, Im p > 0: from the deep-water
// quintic D p^5 + a0 p - rho_w omega^2 = 0 (companion matrix), refined by Newton with tanh.
inline cplx complex_ice_root(const Sea &s)
{
  const double D = s.flexural_rigidity(), w2 = s.omega * s.omega;
  const double a0 = s.rho_w * GRAVITY - s.rho_i * s.h * w2;
  Eigen::Matrix<double, 5, 5> comp = Eigen::Matrix<double, 5, 5>::Zero();
  for (int i = 1; i < 5; i++) comp(i, i - 1) = 1.0;
  // p^5 = -(a0/D) p + (rho_w w2 / D)
  comp(0, 4) = s.rho_w * w2 / D;
  comp(1, 4) = -a0 / D;
  Eigen::EigenSolver<Eigen::Matrix<double, 5, 5> > es(comp);
  cplx p(0.0, 0.0);
  for (int i = 0; i < 5; i++) {
    const cplx r = es.eigenvalues()[i];
    if (r.real() > 0.0 && r.imag() > 1e-12 * std::abs(r)) p = r;
  }
  for (int it = 0; it < 100; it++) {
    const cplx t = std::tanh(p * s.H);
    const cplx a = D * p * p * p * p + a0;
    const cplx f = a * p * t - s.rho_w * w2;
    const cplx df = 4.0 * D * p * p * p * p * t + a * (t + p * s.H * (1.0 - t * t));
    const cplx step = f / df;
    p -= step;
    if (std::abs(step) < 1e-15 * std::abs(p)) break;
  }
  return p;
}

inline Scattering scatter(const Sea &s, int N)
{
  const double K = s.omega * s.omega / GRAVITY, H = s.H;
  const double D = s.flexural_rigidity(), w2 = s.omega * s.omega;
  const double a0 = s.rho_w * GRAVITY - s.rho_i * s.h * w2;
  Scattering out;
  out.modes = N;
  out.k1 = k_open(s);
  out.k2 = k_ice(s);

  // open-water modes k_j (j = 0..N) with A_j; ice modes p_m (m = 0..N+2) with lambda_m
  std::vector<cplx> k(N + 1), A(N + 1), p(N + 3), lam(N + 3);
  k[0] = out.k1;
  for (int j = 1; j <= N; j++)
    k[j] = cplx(0.0, imaginary_root(H, j, [K](double) { return K; }));
  for (int j = 0; j <= N; j++) {
    const cplx t = std::tanh(k[j] * H);
    A[j] = 0.5 * (H * (1.0 - t * t) + t / k[j]);
  }
  const cplx pc = complex_ice_root(s);
  p[0] = out.k2;
  p[1] = pc;
  p[2] = -std::conj(pc);
  for (int m = 3; m < N + 3; m++)
    p[m] = cplx(0.0, imaginary_root(H, m - 2, [&](double q) {
      return s.rho_w * w2 / (D * q * q * q * q + a0);
    }));
  for (int m = 0; m < N + 3; m++) lam[m] = s.rho_w * w2 / (D * p[m] * p[m] * p[m] * p[m] + a0);

  const int n = N + 3;
  Eigen::MatrixXcd M(n, n);
  Eigen::VectorXcd rhs = Eigen::VectorXcd::Zero(n);
  for (int j = 0; j <= N; j++)
    for (int m = 0; m < n; m++) M(j, m) = (p[m] + k[j]) * (K - lam[m]) / (k[j] * k[j] - p[m] * p[m]);
  for (int m = 0; m < n; m++) {
    M(N + 1, m) = lam[m] * p[m] * p[m];          // no bending moment at the edge
    M(N + 2, m) = lam[m] * p[m] * p[m] * p[m];   // no shear force at the edge
  }
  rhs(0) = 2.0 * k[0] * A[0];
  const Eigen::VectorXcd Tm = M.fullPivLu().solve(rhs);

  cplx c0 = 0.0;
  for (int m = 0; m < n; m++) c0 += Tm(m) * (K - lam[m]) / (k[0] * k[0] - p[m] * p[m]);
  out.R = c0 / A[0] - 1.0;
  out.T = Tm(0) * lam[0] / K;

  const double t2 = std::tanh(out.k2 * H);
  const double A2 = 0.5 * (H * (1.0 - t2 * t2) + t2 / out.k2);
  const double Fi = 0.5 * s.rho_w * s.omega * out.k1 * A[0].real();
  const double zeta2 = std::norm(Tm(0)) * lam[0].real() * lam[0].real() / w2;   // |zeta_t|^2
  const double Ft = 0.5 * s.rho_w * s.omega * out.k2 * A2 * std::norm(Tm(0)) +
                    D * out.k2 * out.k2 * out.k2 * s.omega * zeta2;
  const double T2 = std::norm(out.T);
  out.flux_ratio = T2 > 0.0 ? Ft / Fi / T2 : 0.0;
  out.energy_residual = std::norm(out.R) + Ft / Fi - 1.0;
  return out;
}

}  // namespace IceWave

#endif
