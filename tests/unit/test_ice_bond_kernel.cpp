// Unit tests of the ice bond kernel (src/ice_bond_kernel.h), free of the engine.
#include <gtest/gtest.h>
#include <algorithm>
#include <random>
#include <vector>
#include "ice_bond_kernel.h"

using namespace LAMMPS_NS::IceBond;

namespace {

const Coeffs kSeed = {6.0e10, 2.4e10, 6.0e6, 6.0e6};   // seed Eqs. 12-13, E = 6 GPa, D = 0.1 m

Kinematics touching_pair()
{
  Kinematics p;
  p.xi = Vec(0.0, 0.0, 0.0);
  p.xj = Vec(0.1, 0.0, 0.0);
  p.vi = p.vj = p.wi = p.wj = Vec::Zero();
  p.ri = p.rj = 0.05;
  return p;
}

History fresh()
{
  History h;
  h.r0 = 0.0;
  h.fs = h.mb = Vec::Zero();
  h.mt = 0.0;
  h.strength = 1.0;
  return h;
}

}  // namespace

TEST(IceBondKernel, NewBondCarriesNoLoad)
{
  Kinematics p = touching_pair();
  p.xj = Vec(0.0731, 0.02, -0.01);
  History h = fresh();
  Result r;
  step<true>(kSeed, SEED, p, 1e-5, h, r);
  EXPECT_DOUBLE_EQ(h.r0, p.xj.norm());
  EXPECT_EQ(r.fi.norm(), 0.0);
  EXPECT_EQ(r.mode, INTACT);
}

TEST(IceBondKernel, SectionOfUnequalSpheres)
{
  Section s(0.06, 0.04);
  EXPECT_DOUBLE_EQ(s.R, 0.04);
  EXPECT_DOUBLE_EQ(s.A, M_PI * 0.04 * 0.04);
  EXPECT_DOUBLE_EQ(s.J, 2.0 * s.I);
}

namespace {

// A rigid motion x(t) = c0 + u t + R(t) s of a body that tumbles: R(t) = Rot(a t) Rot(b t), whose
// spin a + Rot(a t) b turns in space (b = 0: a steady rotation about a).
struct RigidMotion {
  Vec a, b, u;
  static Eigen::Matrix3d rot(const Vec &theta)
  {
    const double phi = theta.norm();
    return phi > 0.0 ? Eigen::AngleAxisd(phi, theta / phi).toRotationMatrix() : Eigen::Matrix3d::Identity();
  }
  Eigen::Matrix3d R(double t) const { return rot(a * t) * rot(b * t); }
  Vec spin(double t) const { return a + rot(a * t) * b; }
  Vec x(const Vec &s, double t) const { return u * t + R(t) * s; }
};

// The pair of body points si, sj (sphere radii ri, rj) under the motion as velocity Verlet sees
// it at step k of dt: the atoms at t_k, having moved by dt v, spinning at mid-step.
Kinematics verlet_state(const RigidMotion &m, const Vec &si, const Vec &sj, double ri, double rj, int k, double dt)
{
  Kinematics p;
  const double t = k * dt;
  p.xi = m.x(si, t);
  p.xj = m.x(sj, t);
  p.vi = (p.xi - m.x(si, t - dt)) / dt;
  p.vj = (p.xj - m.x(sj, t - dt)) / dt;
  p.wi = p.wj = m.spin(t - 0.5 * dt);
  p.ri = ri;
  p.rj = rj;
  return p;
}

// The bond's loads after the motion has run to time T in steps of dt, in the body's frame,
// minus the loads it had at the start (h0, taken along the axis at t = 0), relative to the
// loads of a strain of 1e-6 (a force kn A r0 1e-6, a moment that force times R).
double spurious_load(const RigidMotion &m, const Vec &si, const Vec &sj, double ri, double rj, double T,
                     double dt, const History &h0)
{
  History h = h0;
  Result r;
  const int steps = int(std::lround(T / dt));
  for (int k = 0; k <= steps; k++) step<true>(kSeed, SEED, verlet_state(m, si, sj, ri, rj, k, dt), k ? dt : 0.0, h, r);
  const Eigen::Matrix3d Rt = m.R(steps * dt).transpose();
  const Section sec(ri, rj);
  const double F = kSeed.kn * sec.A * h.r0 * 1e-6, M = F * sec.R;
  return std::max({(Rt * h.fs - h0.fs).norm() / F, (Rt * h.mb - h0.mb).norm() / M,
                   std::fabs(h.mt - h0.mt) / M});
}

}  // namespace

TEST(IceBondKernel, RigidMotionLeavesTheBondUnloaded)
{
  // one step of a translating, turning pair, as the integrator moves it: no load beyond O(dt^2)
  const RigidMotion m = {Vec(0.3, -0.2, 0.5), Vec::Zero(), Vec(1.0, 2.0, -1.0)};
  const Vec si(0.0, 0.0, 0.0), sj(0.08, 0.05, 0.03);
  History h = fresh();
  h.r0 = sj.norm();
  Result r;
  step<true>(kSeed, SEED, verlet_state(m, si, sj, 0.045, 0.055, 1, 1e-5), 1e-5, h, r);
  const double F = kSeed.kn * Section(0.045, 0.055).A * h.r0 * 1e-6;
  EXPECT_LT(h.fs.norm(), 1e-8 * F);   // round-off: 1e-11 F (the first-order error was 3e-6 F)
  EXPECT_EQ(h.mb.norm(), 0.0);
  EXPECT_EQ(h.mt, 0.0);
}

TEST(IceBondKernel, RigidRotationAboutAnyAxisIsObjective)
{
  // Bonds of a triangle of unequal spheres (oblique to every axis below) carried through a
  // quarter turn at 2 rad/s, or tumbling, from rest or loaded: the loads turn with the body and
  // nothing builds up. The error is second order: halving dt divides it by about four.
  const Vec s[3] = {Vec(0.0, 0.0, 0.0), Vec(0.104, 0.0, 0.0), Vec(0.047, 0.088, 0.0)};
  const double rad[3] = {0.05, 0.054, 0.046};
  const Vec axes[4] = {Vec(1.0, 0.0, 0.0),                        // along the first bond
                       Vec(0.0, 0.0, 1.0),                        // normal to all of them
                       Vec(0.7071, 0.7071, 0.0),                  // in the plane, oblique
                       Vec(1.0, 2.0, 3.0) / std::sqrt(14.0)};
  const double T = 0.25 * M_PI / 2.0;   // a quarter turn at 2 rad/s
  std::vector<RigidMotion> motions;
  for (const Vec &a : axes) motions.push_back({2.0 * a.normalized(), Vec::Zero(), Vec(0.3, -0.1, 0.2)});
  motions.push_back({Vec(0.6, -1.2, 0.8), Vec(1.5, 0.4, -0.9), Vec(0.0, 0.2, 0.0)});   // tumbling
  for (const RigidMotion &m : motions)
    for (int b = 0; b < 3; b++) {
      const int i = b, j = (b + 1) % 3;
      const Vec n = (s[j] - s[i]).normalized();
      for (int loaded = 0; loaded < 2; loaded++) {
        History h0 = fresh();
        h0.r0 = (s[j] - s[i]).norm();
        if (loaded) {   // a shear force, a bending moment and a twist, normal to / along the axis
          h0.fs = Vec(3.0e3, -2.0e3, 4.0e3);
          h0.fs -= h0.fs.dot(n) * n;
          h0.mb = Vec(-20.0, 50.0, 30.0);
          h0.mb -= h0.mb.dot(n) * n;
          h0.mt = 15.0;
        }
        const double e1 = spurious_load(m, s[i], s[j], rad[i], rad[j], T, 1e-4, h0);
        const double e2 = spurious_load(m, s[i], s[j], rad[i], rad[j], T, 5e-5, h0);
        EXPECT_LT(e1, 1e-2) << "bond " << b << " loaded " << loaded << " spin " << m.a.transpose();
        if (e1 > 1e-9)   // above round-off (a bond along the spin stays exactly unloaded)
          EXPECT_GT(e1 / e2, 3.0) << "bond " << b << " loaded " << loaded << " e1 " << e1 << " e2 " << e2;
      }
    }
}

TEST(IceBondKernel, FrameTurnIsACayleyRotation)
{
  // rotate() keeps lengths, turns by 2 atan(|theta| / 2) about theta, and carries the old axis of
  // a pair whose ends move apart normal to it onto the new axis exactly
  Vec v(0.3, -1.2, 2.0);
  const Vec theta(0.02, -0.05, 0.01);
  Vec w = v;
  rotate(w, theta);
  EXPECT_NEAR(w.norm(), v.norm(), 1e-15 * v.norm());
  const double phi = 2.0 * std::atan(0.5 * theta.norm());
  EXPECT_NEAR((w - Eigen::AngleAxisd(phi, theta.normalized()) * v).norm(), 0.0, 1e-15 * v.norm());
  const Vec D(0.1, 0.02, -0.03), half_dv = Vec(0.0, 0.004, 0.001).cross(D);   // normal to D
  Vec n_old = (D - half_dv).normalized();
  rotate(n_old, Vec(2.0 * D.cross(half_dv) / D.squaredNorm()));
  EXPECT_NEAR((n_old - (D + half_dv).normalized()).norm(), 0.0, 1e-15);
}

TEST(IceBondKernel, ForcesAndTorquesBalance)
{
  // arbitrary loading: total force and total moment about the origin vanish
  Kinematics p = touching_pair();
  p.xj = Vec(0.095, 0.012, -0.02);
  p.vi = Vec(0.1, -0.3, 0.2);
  p.vj = Vec(-0.2, 0.4, 0.1);
  p.wi = Vec(1.0, 2.0, -3.0);
  p.wj = Vec(-2.0, 0.5, 1.5);
  p.rj = 0.06;
  History h = fresh();
  h.r0 = 0.1;
  Result r;
  for (int k = 0; k < 5; k++) step<false>(kSeed, SEED, p, 1e-5, h, r);
  const Vec fj = -r.fi;
  const Vec moment = p.xi.cross(r.fi) + p.xj.cross(fj) + r.ti + r.tj;
  EXPECT_LT(moment.norm(), 1e-9 * r.fi.norm());
  EXPECT_GT(r.fi.norm(), 0.0);
}

TEST(IceBondKernel, CompressionIsNotTension)
{
  // Eq. 9 keeps the sign of F^n: a bond squeezed past sigma_max / k^n does not break
  Kinematics p = touching_pair();
  History h = fresh();
  h.r0 = 0.1;
  p.xj = Vec(0.1 - 2.0 * kSeed.sigma_max / kSeed.kn, 0.0, 0.0);
  Result r;
  step<true>(kSeed, SEED, p, 1e-5, h, r);
  EXPECT_LT(r.sigma, 0.0);
  EXPECT_EQ(r.mode, INTACT);
  p.xj = Vec(0.1 + 2.0 * kSeed.sigma_max / kSeed.kn, 0.0, 0.0);
  step<true>(kSeed, SEED, p, 1e-5, h, r);
  EXPECT_EQ(r.mode, TENSILE);
  EXPECT_NEAR(r.sigma, 2.0 * kSeed.sigma_max, 1e-6 * kSeed.sigma_max);
}

TEST(IceBondKernel, ElasticEnergyOfEachMode)
{
  Kinematics p = touching_pair();
  History h = fresh();
  h.r0 = 0.1;
  const Section s(0.05, 0.05);
  h.fs = Vec(0.0, 100.0, 0.0);
  h.mb = Vec(0.0, 0.0, 2.0);
  h.mt = 3.0;
  p.xj = Vec(0.1 + 1e-6, 0.0, 0.0);
  Result r;
  step<false>(kSeed, SEED, p, 0.0, h, r);
  const double fn = kSeed.kn * s.A * 1e-6;
  EXPECT_NEAR(r.fn, -fn, 1e-9 * fn);
  const double e = 0.5 * fn * fn / (kSeed.kn * s.A) + 0.5 * 1e4 / (kSeed.ks * s.A) +
                   0.5 * 4.0 / (kSeed.ks * s.I) + 0.5 * 9.0 / (kSeed.kn * s.J);
  EXPECT_NEAR(energy(kSeed, SEED, s, r.fn, h), e, 1e-10 * e);   // round-off of the axis re-projection
}

namespace {

// a random pair in the x-y plane, moving in it and spinning about z, loaded in shear and bending
PlaneKinematics planar_pair(std::mt19937 &gen, PlaneHistory &h)
{
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  PlaneKinematics p;
  p.xi = Eigen::Vector2d(u(gen), u(gen)) * 0.01;
  const double phi = M_PI * u(gen), d = 0.1 + 0.005 * u(gen);
  p.xj = p.xi + d * Eigen::Vector2d(std::cos(phi), std::sin(phi));
  p.vi = Eigen::Vector2d(u(gen), u(gen)) * 0.1;
  p.vj = Eigen::Vector2d(u(gen), u(gen)) * 0.1;
  p.wi = u(gen);
  p.wj = u(gen);
  p.ri = 0.05 + 0.01 * u(gen);
  p.rj = 0.05 + 0.01 * u(gen);
  h.r0 = d * (1.0 + 1e-5 * u(gen));
  h.fs = Eigen::Vector2d(-std::sin(phi), std::cos(phi)) * 1e4 * u(gen);   // normal to the axis
  h.mb = 100.0 * u(gen);
  h.strength = 1.0 + 0.5 * u(gen);
  return p;
}

Vec in_space(const Eigen::Vector2d &v) { return Vec(v[0], v[1], 0.0); }

}  // namespace

TEST(IceBondKernel, PlaneStepIsTheStepOfAPlanarState)
{
  // step_plane (quasi2d) against the full step on the same state embedded in 3D, over steps
  // that move and turn the pair (its shear force normal to its axis before the first): equal to
  // round-off, and the full step leaves no twist and no
  // out-of-plane force, torque or history
  std::mt19937 gen(7);
  const Coeffs c = {kSeed.kn, kSeed.ks, 1e6, 1e6};   // weak: some bonds break
  int broken = 0;
  for (int trial = 0; trial < 200; trial++) {
    PlaneHistory h2;
    PlaneKinematics p2 = planar_pair(gen, h2);
    History h3 = fresh();
    h3.r0 = h2.r0;
    h3.fs = in_space(h2.fs);
    h3.mb = Vec(0.0, 0.0, h2.mb);
    h3.strength = h2.strength;
    const double dt = 1e-5;
    for (int k = 0; k < 20; k++) {
      p2.xi += dt * p2.vi;   // move and turn the pair, as the integrator does before the forces
      p2.xj += dt * p2.vj;
      Kinematics p3;
      p3.xi = in_space(p2.xi);
      p3.xj = in_space(p2.xj);
      p3.vi = in_space(p2.vi);
      p3.vj = in_space(p2.vj);
      p3.wi = Vec(0.0, 0.0, p2.wi);
      p3.wj = Vec(0.0, 0.0, p2.wj);
      p3.ri = p2.ri;
      p3.rj = p2.rj;
      PlaneResult r2;
      Result r3;
      step_plane<true>(c, SEED, p2, dt, h2, r2);
      step<true>(c, SEED, p3, dt, h3, r3);
      const double fscale = 1e-12 * (std::fabs(r3.fn) + h3.fs.norm() + 1.0);
      const double tscale = 1e-12 * (0.1 * h3.fs.norm() + h3.mb.norm() + 1.0);
      ASSERT_NEAR((in_space(r2.fi) - r3.fi).norm(), 0.0, fscale);
      ASSERT_NEAR((in_space(h2.fs) - h3.fs).norm(), 0.0, fscale);
      ASSERT_NEAR(r2.ti, r3.ti[2], tscale);
      ASSERT_NEAR(r2.tj, r3.tj[2], tscale);
      ASSERT_NEAR(h2.mb, h3.mb[2], tscale);
      ASSERT_EQ(h3.mt, 0.0);
      ASSERT_EQ(r3.fi[2], 0.0);
      ASSERT_EQ(r3.ti[0], 0.0);
      ASSERT_EQ(r3.tj[1], 0.0);
      ASSERT_NEAR(r2.sigma, r3.sigma, 1e-12 * std::fabs(r3.sigma) + 1e-6);
      ASSERT_NEAR(r2.tau, r3.tau, 1e-12 * std::fabs(r3.tau) + 1e-6);
      ASSERT_EQ(r2.mode, r3.mode);
      if (r3.mode != INTACT) {
        broken++;
        break;
      }
    }
  }
  EXPECT_GT(broken, 0);
  EXPECT_LT(broken, 200);
}

TEST(IceBondKernel, LinearResponseIsSymmetricAndMatchesTheStep)
{
  // the stiffness matrix behind the critical time step is symmetric (a . K b = b . K a), and
  // for a rotation-free shear increment it equals what step() builds incrementally
  const Section sec(0.05, 0.06);
  const Vec n = Vec(0.3, 0.9, -0.2).normalized();
  const double ci = 0.11 * 0.05 / 0.11, cj = 0.11 - ci;
  Vec a[4] = {Vec(1, 2, 3), Vec(-1, 0.5, 2), Vec(0.3, -2, 1), Vec(2, 1, -1)};
  Vec b[4] = {Vec(-2, 1, 0.5), Vec(1, 1, 1), Vec(0, -1, 3), Vec(0.5, 2, -2)};
  Vec fa, tia, tja, fb, tib, tjb;
  linear_response(kSeed, SEED, sec, n, ci, cj, 6e8, 2.4e8, a[0], a[1], a[2], a[3], fa, tia, tja);
  linear_response(kSeed, SEED, sec, n, ci, cj, 6e8, 2.4e8, b[0], b[1], b[2], b[3], fb, tib, tjb);
  // generalized forces are -K x: (f_i, t_i, f_j, t_j)
  const double aKb = -(a[0].dot(fb) + a[1].dot(tib) - a[2].dot(fb) + a[3].dot(tjb));
  const double bKa = -(b[0].dot(fa) + b[1].dot(tia) - b[2].dot(fa) + b[3].dot(tja));
  EXPECT_NEAR(aKb, bKa, 1e-9 * std::fabs(aKb));

  Kinematics p = touching_pair();
  p.rj = 0.06;
  p.xj = p.xi + 0.11 * n;
  p.vj = Vec(0.2, -0.1, 0.4);
  p.vj -= p.vj.dot(n) * n;   // pure shear rate
  History h = fresh();
  h.r0 = 0.11;
  Result r;
  step<false>(kSeed, SEED, p, 1e-6, h, r);
  Vec f, ti, tj;
  linear_response(kSeed, SEED, sec, n, ci, cj, 0.0, 0.0, Vec::Zero(), Vec::Zero(), 1e-6 * p.vj,
                  Vec::Zero(), f, ti, tj);
  EXPECT_NEAR((f - r.fi).norm(), 0.0, 1e-9 * r.fi.norm());
}

namespace {

using LAMMPS_NS::IceSimd::Pack;
using LAMMPS_NS::IceSimd::LANES;

// lane l of a pack, or of each component of a vector of packs: set from one bond's value, or
// compared with it bit for bit
void set_lane(Pack &P, int l, double v) { P.v[l] = v; }
template <int N> void set_lane(Eigen::Matrix<Pack, N, 1> &P, int l, const Eigen::Matrix<double, N, 1> &v)
{
  for (int k = 0; k < N; k++) P[k].v[l] = v[k];
}
void expect_lane(const Pack &P, int l, double v) { EXPECT_EQ(P.v[l], v); }
template <int N> void expect_lane(const Eigen::Matrix<Pack, N, 1> &P, int l, const Eigen::Matrix<double, N, 1> &v)
{
  for (int k = 0; k < N; k++) EXPECT_EQ(P[k].v[l], v[k]);
}
void expect_outcome_lane(const OutcomeT<Pack> &R, int l, const OutcomeT<double> &r)
{
  expect_lane(R.d, l, r.d);
  expect_lane(R.fn, l, r.fn);
  expect_lane(R.sigma, l, r.sigma);
  expect_lane(R.tau, l, r.tau);
  expect_lane(R.mode, l, r.mode);
}

// the kernel on LANES bonds at once (IceSimd::Pack, the engine's force loop) against the same
// bonds one at a time (double): every result, bit for bit
template <bool Breakable> void expect_lanes_match_scalar(unsigned seed)
{
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Coeffs c = {kSeed.kn, kSeed.ks, 1e5, 1e5};   // weak: some lanes break
  for (int trial = 0; trial < 2000; trial++) {
    KinematicsT<Pack> P;
    HistoryT<Pack> H;
    Kinematics p[LANES];
    History h[LANES];
    Result r[LANES];
    for (int l = 0; l < LANES; l++) {
      p[l].xi = Vec(u(gen), u(gen), u(gen)) * 0.01;
      p[l].xj = p[l].xi + Vec(0.1 + 0.01 * u(gen), 0.01 * u(gen), 0.01 * u(gen));
      p[l].vi = Vec(u(gen), u(gen), u(gen));
      p[l].vj = Vec(u(gen), u(gen), u(gen));
      p[l].wi = Vec(u(gen), u(gen), u(gen));
      p[l].wj = Vec(u(gen), u(gen), u(gen));
      p[l].ri = 0.05 + 0.01 * u(gen);
      p[l].rj = 0.05 + 0.01 * u(gen);
      h[l].r0 = trial % 5 ? 0.1 : 0.0;   // some new bonds
      h[l].fs = Vec(u(gen), u(gen), u(gen)) * 1e4;
      h[l].mb = Vec(u(gen), u(gen), u(gen)) * 1e3;
      h[l].mt = 1e3 * u(gen);
      h[l].strength = 1.0 + 0.5 * u(gen);
      set_lane(P.xi, l, p[l].xi), set_lane(P.xj, l, p[l].xj), set_lane(P.vi, l, p[l].vi);
      set_lane(P.vj, l, p[l].vj), set_lane(P.wi, l, p[l].wi), set_lane(P.wj, l, p[l].wj);
      set_lane(P.ri, l, p[l].ri), set_lane(P.rj, l, p[l].rj);
      set_lane(H.r0, l, h[l].r0), set_lane(H.fs, l, h[l].fs), set_lane(H.mb, l, h[l].mb);
      set_lane(H.mt, l, h[l].mt), set_lane(H.strength, l, h[l].strength);
      step<Breakable>(c, SEED, p[l], 1e-5, h[l], r[l]);
    }
    const CoeffsT<Pack> C = {c.kn, c.ks, c.sigma_max, c.tau_max};
    ResultT<Pack> R;
    step<Breakable>(C, SEED, P, 1e-5, H, R);
    for (int l = 0; l < LANES; l++) {
      expect_lane(H.r0, l, h[l].r0), expect_lane(H.fs, l, h[l].fs), expect_lane(H.mb, l, h[l].mb);
      expect_lane(H.mt, l, h[l].mt);
      expect_lane(R.fi, l, r[l].fi), expect_lane(R.ti, l, r[l].ti), expect_lane(R.tj, l, r[l].tj);
      expect_outcome_lane(R, l, r[l]);
    }
  }
}

// the plane kernel on LANES bonds at once against one at a time: bit for bit
void expect_plane_lanes_match_scalar(unsigned seed)
{
  std::mt19937 gen(seed);
  const Coeffs c = {kSeed.kn, kSeed.ks, 1e6, 1e6};
  for (int trial = 0; trial < 2000; trial++) {
    PlaneKinematicsT<Pack> P;
    PlaneHistoryT<Pack> H;
    PlaneKinematics p[LANES];
    PlaneHistory h[LANES];
    PlaneResult r[LANES];
    for (int l = 0; l < LANES; l++) {
      p[l] = planar_pair(gen, h[l]);
      if (trial % 5 == 0) h[l].r0 = 0.0;   // some new bonds
      set_lane(P.xi, l, p[l].xi), set_lane(P.xj, l, p[l].xj), set_lane(P.vi, l, p[l].vi);
      set_lane(P.vj, l, p[l].vj), set_lane(P.wi, l, p[l].wi), set_lane(P.wj, l, p[l].wj);
      set_lane(P.ri, l, p[l].ri), set_lane(P.rj, l, p[l].rj);
      set_lane(H.r0, l, h[l].r0), set_lane(H.fs, l, h[l].fs), set_lane(H.mb, l, h[l].mb);
      set_lane(H.strength, l, h[l].strength);
      step_plane<true>(c, SEED, p[l], 1e-5, h[l], r[l]);
    }
    const CoeffsT<Pack> C = {c.kn, c.ks, c.sigma_max, c.tau_max};
    PlaneResultT<Pack> R;
    step_plane<true>(C, SEED, P, 1e-5, H, R);
    for (int l = 0; l < LANES; l++) {
      expect_lane(H.r0, l, h[l].r0), expect_lane(H.fs, l, h[l].fs), expect_lane(H.mb, l, h[l].mb);
      expect_lane(R.fi, l, r[l].fi), expect_lane(R.ti, l, r[l].ti), expect_lane(R.tj, l, r[l].tj);
      expect_outcome_lane(R, l, r[l]);
    }
  }
}

}  // namespace

TEST(IceBondKernel, SimdLanesMatchTheScalarKernel)
{
  expect_lanes_match_scalar<true>(1);
  expect_lanes_match_scalar<false>(3);
  expect_plane_lanes_match_scalar(2);
}
