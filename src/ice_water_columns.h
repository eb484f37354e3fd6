/* LIGGGHTS-ICE: linear water of depth H under a periodic floe cut into N columns of equal width
   (fix ice/water; docs/styles/fix_ice_water.md). Free of the engine, so that it can be tested
   alone (tests/unit/test_ice_water_columns.cpp).

   Linear potential flow under an ice cover, periodic in x with length L: for a Fourier mode
   k = 2 pi n / L (n >= 1) of the cover's vertical displacement w, the pressure on the bottom is
       p_k = rho_w g w_k + rho_w w''_k / (k tanh kH)                       (buoyancy + added mass)
   which with a thin plate gives the dispersion relation of src/ice_wave_dispersion.h,
   omega^2 (rho_w + rho_i h k tanh kH) = k tanh kH (B k^4 + rho_w g). The mean (n = 0) feels the
   buoyancy only: uniform heave of a periodic cover would need water to leave the domain.

   On the columns (area S each, bottom displacements W_c, accelerations a_c) the water's force is
       P = -G W - K a,   G = rho_w g S,   K = rho_w S C,
   C the circulant operator of symbol 1/(k tanh kH) (0 for n = 0), applied with a real FFT
   (FFTW). The water's energy is G |W|^2 / 2 + V.K V / 2 (V the columns' vertical velocities).
   The added mass is 10-20 times the ice's for the seed's waves, so the columns' accelerations
   are solved implicitly with their masses M_c and forces F_c:
       (diag(M) + K) a = F - G W
   by conjugate gradients preconditioned with (M_mean + K)^-1 (diagonal in Fourier space, exact
   for equal masses), started from the last solution, two transforms an iteration. */

#ifndef LMP_ICE_WATER_COLUMNS_H
#define LMP_ICE_WATER_COLUMNS_H

#include <fftw3.h>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <vector>

namespace IceWater {

// The hydrostatic spring of a sphere toward its column's displacement (fix ice/water): its
// stretch, delta beyond the slack +-gap (0 within it), and its energy per unit stiffness,
// stretch^2 / 2, of which -stretch is the derivative in delta (force continuous at the gap).
inline double slack_stretch(double delta, double gap)
{
  return delta > gap ? delta - gap : (delta < -gap ? delta + gap : 0.0);
}
inline double slack_energy(double delta, double gap)
{
  const double s = slack_stretch(delta, gap);
  return 0.5 * s * s;
}

struct Water {
  double depth;     // H [m]
  double density;   // rho_w [kg/m^3]
  double gravity;   // g [m/s^2]
};

class Columns {
 public:
  // n columns over the periodic length L, each with bottom area S [m^2]
  Columns(int n, double length, double area, const Water &water) :
    n_(checked(n, length, area, water)), modes_(n / 2 + 1), stiffness_(water.density * water.gravity * area), symbol_(modes_, 0.0),
    mass_(n, 0.0), symbol2_(2 * modes_), precond2_(2 * modes_), weight2_(2 * modes_), p_(n), q_(n),
    r_hat_(2 * modes_), p_hat_(2 * modes_),
    real_(fftw_alloc_real(n)), spectrum_(fftw_alloc_complex(modes_))
  {
    forward_ = fftw_plan_dft_r2c_1d(n, real_, spectrum_, FFTW_ESTIMATE);
    backward_ = fftw_plan_dft_c2r_1d(n, spectrum_, real_, FFTW_ESTIMATE);
    for (int m = 1; m < modes_; m++) {
      const double k = 2.0 * M_PI * m / length;
      symbol_[m] = water.density * area / (k * std::tanh(k * water.depth));   // K's eigenvalue
    }
    for (int j = 0; j < 2 * modes_; j++) {
      symbol2_[j] = symbol_[j / 2];
      const bool alone = j / 2 == 0 || j / 2 * 2 == n;   // mode 0 and, n even, mode n/2: real
      weight2_[j] = (alone ? (j % 2 ? 0.0 : 1.0) : 2.0) / n;   // their imaginary parts count for nothing
    }
  }
  ~Columns()
  {
    fftw_destroy_plan(forward_);
    fftw_destroy_plan(backward_);
    fftw_free(real_);
    fftw_free(spectrum_);
  }
  Columns(const Columns &) = delete;
  Columns &operator=(const Columns &) = delete;

  int size() const { return n_; }
  double stiffness() const { return stiffness_; }   // G = rho_w g S [N/m]
  double added_mass(int mode) const { return symbol_[mode]; }   // K's eigenvalue of mode n [kg]

  // the columns' masses (each > 0); the preconditioner takes their mean
  void set_masses(const std::vector<double> &mass)
  {
    double mean = 0.0;
    for (int c = 0; c < n_; c++) {
      if (!(mass[c] > 0.0)) throw std::invalid_argument("every column needs a mass > 0");
      mean += mass[c];
    }
    mass_ = mass;
    mean /= n_;
    for (int j = 0; j < 2 * modes_; j++) precond2_[j] = weight2_[j] == 0.0 ? 0.0 : 1.0 / (mean + symbol_[j / 2]);
  }

  // out = K v (the added mass's force per unit acceleration)
  void apply_added_mass(const double *v, double *out) { filter(v, out, symbol_); }

  // a: solves (diag(M) + K) a = rhs to |residual| <= tol |rhs|, starting from a's values;
  // returns the iterations taken, or -1 if max_iter did not reach tol.
  // Preconditioned conjugate gradients with the residual r and the direction p kept as spectra
  // (their dot products by Parseval), so that an iteration transforms twice: M p forward, the
  // new direction back (the textbook form, in real space, transforms four times). A spectrum is
  // 2 (n/2 + 1) values, FFTW's (re, im) per mode; the FFT's buffers hold what is being
  // transformed: real_ = M p, spectrum_ = its transform, then the new direction's spectrum.
  // An iteration passes over the spectra twice and over the columns once, each pass forming the
  // dot products it can (sums(): two values at a time, the same bits as one at a time).
  int solve(const std::vector<double> &rhs, std::vector<double> &a, double tol, int max_iter)
  {
    const int ns = 2 * modes_;
    double *r = r_hat_.data(), *p = p_hat_.data(), *s = &spectrum_[0][0];
    const double *K = symbol2_.data(), *P = precond2_.data(), *w = weight2_.data();
    const double bound = tol * norm(rhs);
    if (bound == 0.0) {   // rhs = 0: the answer is a = 0 (from any other start the bound 0 would never be met)
      std::fill(a.begin(), a.end(), 0.0);
      return 0;
    }
    apply(a, q_);
    for (int c = 0; c < n_; c++) real_[c] = rhs[c] - q_[c];
    if (std::sqrt(sums(n_, Product{real_, real_, nullptr})[0]) <= bound) return 0;
    fftw_execute(forward_);
    for (int j = 0; j < ns; j++) p[j] = P[j] * (r[j] = s[j]);   // p = z = P r
    double rz = sums(ns, Product{w, r, p})[0];                          // r.z
    double pk = sums(ns, Direction{P, r, p, s, K, w, 0.0, false})[0];   // p.K p; p to the transform's input
    double pmp = to_real(nullptr, 0.0);                                 // p.M p
    for (int it = 1; it <= max_iter; it++) {
      const double alpha = rz / (pk + pmp);   // / p.(M + K) p
      fftw_execute(forward_);   // spectrum_ = the transform of M p
      const std::array<double, 2> rr = sums(ns, Residual{r, s, K, p, w, P, alpha});   // r.r, and r.z of the new r
      if (std::sqrt(rr[0]) <= bound) {
        for (int c = 0; c < n_; c++) a[c] += alpha * p_[c];
        return it;
      }
      const double beta = rr[1] / rz;
      rz = rr[1];
      pk = sums(ns, Direction{P, r, p, s, K, w, beta, true})[0];
      pmp = to_real(a.data(), alpha);
    }
    return -1;
  }

  // the water's energy: buoyancy G |W|^2 / 2 and the added mass's kinetic energy V.K V / 2
  double potential(const std::vector<double> &W) const { return 0.5 * stiffness_ * dot(W, W); }
  double kinetic(const std::vector<double> &V)
  {
    std::vector<double> KV(n_);
    apply_added_mass(V.data(), KV.data());
    return 0.5 * dot(V, KV);
  }

 private:
  int n_, modes_;
  double stiffness_;
  std::vector<double> symbol_, mass_;   // K's symbol per mode 0..n/2; the columns' masses
  // per value of a spectrum (re and im of each mode): K's symbol, the preconditioner's, and the
  // weight of the value in a dot product (Parseval: 2/n, as a mode's conjugate twin counts too,
  // but 1/n for mode 0 and, n even, mode n/2, whose imaginary parts, 0 for a real vector, get
  // weight and preconditioner 0, so that nothing there can enter the iteration)
  std::vector<double> symbol2_, precond2_, weight2_;
  std::vector<double> p_, q_;                    // the solver's work vectors in real space
  std::vector<double> r_hat_, p_hat_;           // and as spectra
  double *real_;
  fftw_complex *spectrum_;
  fftw_plan forward_, backward_;

  static int checked(int n, double length, double area, const Water &water)
  {
    if (n < 2) throw std::invalid_argument("at least 2 columns");
    if (!(length > 0.0 && area > 0.0 && water.depth > 0.0 && water.density > 0.0 && water.gravity >= 0.0))
      throw std::invalid_argument("length, area, depth and density must be > 0, gravity >= 0");
    return n;
  }

  // out = the circulant operator of the given real symbol (per mode 0..n/2) applied to in
  void filter(const double *in, double *out, const std::vector<double> &symbol)
  {
    for (int c = 0; c < n_; c++) real_[c] = in[c];
    fftw_execute(forward_);
    for (int m = 0; m < modes_; m++) {
      const double s = symbol[m] / n_;   // FFTW's transforms are unnormalised
      spectrum_[m][0] *= s;
      spectrum_[m][1] *= s;
    }
    fftw_execute(backward_);
    for (int c = 0; c < n_; c++) out[c] = real_[c];
  }
  // the new direction back in real space: its spectrum (in spectrum_, which FFTW's c2r
  // overwrites; the solve keeps its copy in p_hat_) transformed, then the pass over the columns
  // (Back); returns p.M p
  double to_real(double *a, double alpha)
  {
    fftw_execute(backward_);
    return sums(n_, Back{p_.data(), real_, mass_.data(), 1.0 / n_, a, alpha})[0];
  }

  // The solve's dot products: sums(count, term) adds the terms term(at) returns (an array of
  // one or two) for j = 0 .. count - 1 as four running sums would: term j of 4 i .. 4 i + 3 to
  // sum j - 4 i, the last count % 4 terms to the first, the total (s0 + s1) + (s2 + s3). at(v)
  // is v[j] (At1) or the pair v[j], v[j + 1] (At2): the terms are formed and added two at a time
  // (s0 and s1, s2 and s3 as the halves of a vector of two doubles), each half with the scalar
  // sum's own products and additions, so the bits are the same. A term may store through at.put.
  typedef double Two __attribute__((vector_size(16)));
  struct At1 {
    int j;
    double operator()(const double *v) const { return v[j]; }
    void put(double *v, double x) const { v[j] = x; }
  };
  struct At2 {
    int j;
    Two operator()(const double *v) const
    {
      Two x;
      std::memcpy(&x, v + j, sizeof x);
      return x;
    }
    void put(double *v, Two x) const { std::memcpy(v + j, &x, sizeof x); }
  };
  template <class Term>
  static auto sums(int count, Term term) -> decltype(term(At1{0}))
  {
    typedef decltype(term(At1{0})) Scalars;
    typedef decltype(term(At2{0})) Pairs;
    Pairs low, high;   // (s0, s1) and (s2, s3) of each sum
    const int N = low.size();
    for (int k = 0; k < N; k++) low[k] = high[k] = Two{0.0, 0.0};
    int j = 0;
    for (; j + 4 <= count; j += 4) {
      const Pairs t = term(At2{j}), u = term(At2{j + 2});
      for (int k = 0; k < N; k++) {
        low[k] += t[k];
        high[k] += u[k];
      }
    }
    Scalars first, total;
    for (int k = 0; k < N; k++) first[k] = low[k][0];
    for (; j < count; j++) {
      const Scalars t = term(At1{j});
      for (int k = 0; k < N; k++) first[k] += t[k];
    }
    for (int k = 0; k < N; k++) total[k] = (first[k] + low[k][1]) + (high[k][0] + high[k][1]);
    return total;
  }
  // the term u v (z: u v z)
  struct Product {
    const double *u, *v, *z;
    template <class At>
    auto operator()(At at) const -> std::array<decltype(at(u)), 1>
    {
      return {{z ? at(u) * at(v) * at(z) : at(u) * at(v)}};
    }
  };
  // the direction p = P r + beta p (update; else p as it is), also to the backward transform's
  // input s; the term p.K p (K w p p)
  struct Direction {
    const double *P, *r;
    double *p, *s;
    const double *K, *w;
    double beta;
    bool update;
    template <class At>
    auto operator()(At at) const -> std::array<decltype(at(p)), 1>
    {
      const decltype(at(p)) pj = update ? at(P) * at(r) + beta * at(p) : at(p);
      at.put(p, pj);
      at.put(s, pj);
      return {{at(K) * at(w) * pj * pj}};
    }
  };
  // the residual r -= alpha (s + K p), s the transform of M p; the terms r.r (w r r) and r.z (P w r r)
  struct Residual {
    double *r;
    const double *s, *K, *p, *w, *P;
    double alpha;
    template <class At>
    auto operator()(At at) const -> std::array<decltype(at(r)), 2>
    {
      const decltype(at(r)) rj = at(r) - alpha * (at(s) + at(K) * at(p));
      at.put(r, rj);
      return {{at(w) * rj * rj, at(P) * at(w) * rj * rj}};
    }
  };
  // per column: a += alpha p (the old p; no a: no update), p = the transform back / n, and the
  // next forward transform's input M p; the term p.M p
  struct Back {
    double *p, *real;
    const double *mass;
    double inverse;   // FFTW's transforms are unnormalised
    double *a;
    double alpha;
    template <class At>
    auto operator()(At at) const -> std::array<decltype(at(p)), 1>
    {
      if (a) at.put(a, at(a) + alpha * at(p));
      const decltype(at(p)) pc = at(real) * inverse;
      at.put(p, pc);
      at.put(real, at(mass) * pc);
      return {{pc * (at(mass) * pc)}};
    }
  };
  void apply(const std::vector<double> &v, std::vector<double> &out)   // (diag(M) + K) v
  {
    filter(v.data(), out.data(), symbol_);
    for (int c = 0; c < n_; c++) out[c] += mass_[c] * v[c];
  }
  static double dot(const std::vector<double> &u, const std::vector<double> &v)
  {
    double s = 0.0;
    for (size_t c = 0; c < u.size(); c++) s += u[c] * v[c];
    return s;
  }
  static double norm(const std::vector<double> &u) { return std::sqrt(dot(u, u)); }
};

}  // namespace IceWater

#endif
