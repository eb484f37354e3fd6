/* LIGGGHTS-ICE: dispersion relations of water waves, open and ice-covered (thin elastic plate
   floating on water of finite depth), for the transmitted wave of the seed's Sec. IV.

     open water:      omega^2 = g k tanh(k H)
     ice-covered:     (D k^4 + rho_w g - m omega^2) k tanh(k H) = rho_w omega^2,
                      D = E h^3 / (12 (1 - nu^2)) (flexural rigidity), m = rho_i h (mass per area)

   Real positive roots (the propagating waves k1 and k2) by safeguarded Newton iteration. In deep
   water (kH large) tanh(kH) is exactly 1 and the relations become omega^2 = g k and
   (D k^4 + rho_w g - m omega^2) k = rho_w omega^2; in the long-wave limit (kH small) both give
   omega / k -> sqrt(g H). The model needs m omega^2 < rho_w g (Sea::net_restoring() > 0): the
   modes of src/ice_wave_transmission.h are those of Fox & Squire (1990) for that case. */

#ifndef LMP_ICE_WAVE_DISPERSION_H
#define LMP_ICE_WAVE_DISPERSION_H

#include <cmath>
#include <stdexcept>

namespace IceWave {

const double GRAVITY = 9.81;

struct Sea {
  double omega;   // angular frequency [1/s]
  double H;       // water depth [m]
  double h;       // ice thickness [m]
  double E, nu;   // ice Young's modulus [Pa], Poisson ratio
  double rho_i, rho_w;
  double flexural_rigidity() const { return E * h * h * h / (12.0 * (1.0 - nu * nu)); }
  // rho_w g - m omega^2: buoyancy less the plate's inertia, the k^0 term of the ice relation
  double net_restoring() const { return rho_w * GRAVITY - rho_i * h * omega * omega; }
};

// f(k) and f'(k) of a dispersion relation written as f(k) = 0.
inline double open_water(const Sea &s, double k, double &dfdk)
{
  const double t = std::tanh(k * s.H);
  dfdk = GRAVITY * (t + k * s.H * (1.0 - t * t));
  return GRAVITY * k * t - s.omega * s.omega;
}

inline double ice_covered(const Sea &s, double k, double &dfdk)
{
  const double D = s.flexural_rigidity(), w2 = s.omega * s.omega;
  const double t = std::tanh(k * s.H);
  const double a = D * k * k * k * k + s.net_restoring();
  const double g = k * t;
  dfdk = 4.0 * D * k * k * k * g + a * (t + k * s.H * (1.0 - t * t));
  return a * g - s.rho_w * w2;
}

// The positive real root of f, which rises monotonically from f(0) < 0: bracket, then Newton
// steps kept inside the bracket (bisection where a step would leave it), to a relative 1e-15.
template <class F>
double positive_root(const Sea &s, F f)
{
  double d;
  if (f(s, 0.0, d) >= 0.0) throw std::runtime_error("dispersion relation has no positive root");
  double lo = 0.0, hi = s.omega * s.omega / GRAVITY + 1.0 / s.H;
  while (f(s, hi, d) < 0.0) {
    lo = hi;
    hi *= 2.0;
  }
  double k = 0.5 * (lo + hi);
  for (int it = 0; it < 200; it++) {
    const double v = f(s, k, d);
    if (v < 0.0) lo = k;
    else hi = k;
    double next = k - v / d;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::fabs(next - k) <= 1e-15 * k) return next;
    k = next;
  }
  return k;
}

inline double k_open(const Sea &s) { return positive_root(s, open_water); }
inline double k_ice(const Sea &s) { return positive_root(s, ice_covered); }

// |f / (k f')|: the relative size of the Newton step left at k, the relative error of a root.
template <class F>
double root_error(const Sea &s, F f, double k)
{
  double d;
  const double v = f(s, k, d);
  return std::fabs(v / (k * d));
}

}  // namespace IceWave

#endif
