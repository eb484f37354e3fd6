// Unit tests of the contact law (src/ice_contact_kernel.h, seed Eqs. 1-3), free of the engine:
// the plane form against the space form on pairs in the x-y plane, and the plane form on LANES
// pairs at once (IceSimd::Pack, pair_style gran/ice's batches) against one pair at a time, to the
// last bit, on pairs that stick, slip (Eq. 3) and carry no spring; and the Coulomb cone itself.
#include <gtest/gtest.h>
#include <cmath>
#include <cstring>
#include <random>
#include "ice_contact_kernel.h"

using namespace LAMMPS_NS::IceContact;
using LAMMPS_NS::IceSimd::LANES;
using LAMMPS_NS::IceSimd::Pack;

namespace {

const double DT = 1.24e-5;
const Law kSeed = {6.0e8, 2.4e8, 0.3};   // K^n = E D, K^s = 0.4 K^n (seed Eqs. 11-12), mu

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof(double)) == 0; }

// a touching pair in the x-y plane with random overlap, velocities, spins and spring; `kind`:
// 0 a spring well inside the cone, 1 one far outside it (slips), 2 no spring
struct Case {
  PlanePairT<double> p;
  double shear[3];
};

Case random_case(std::mt19937 &gen, int kind)
{
  std::uniform_real_distribution<double> u(-1.0, 1.0), rad(0.0375, 0.0625), gap(0.0, 1e-3);
  Case c;
  c.p.radi = rad(gen);
  c.p.radj = rad(gen);
  const double angle = M_PI * u(gen), d = c.p.radi + c.p.radj - gap(gen);
  c.p.dx = d * std::cos(angle);
  c.p.dy = d * std::sin(angle);
  c.p.rsq = c.p.dx * c.p.dx + c.p.dy * c.p.dy + 0.0 * 0.0;   // as the pair loop forms it
  c.p.vix = u(gen);
  c.p.viy = u(gen);
  c.p.vjx = u(gen);
  c.p.vjy = u(gen);
  c.p.wiz = 10.0 * u(gen);
  c.p.wjz = 10.0 * u(gen);
  const double scale = kind == 0 ? 1e-7 : kind == 1 ? 1e-2 : 0.0;   // the cone is at mu K^n u / K^s ~ 1e-4
  const double t = angle + 0.5 * M_PI;   // along the contact plane
  c.shear[0] = scale * u(gen) * std::cos(t);
  c.shear[1] = scale * u(gen) * std::sin(t);
  c.shear[2] = 0.0;
  return c;
}

}  // namespace

TEST(IceContactKernel, PlaneFormIsTheSpaceFormInAPlane)
{
  std::mt19937 gen(11);
  for (int n = 0; n < 300; n++) {
    for (bool update : {true, false}) {
      Case c = random_case(gen, n % 3);
      Pair s;
      s.del[0] = c.p.dx;
      s.del[1] = c.p.dy;
      s.del[2] = 0.0;
      s.rsq = c.p.rsq;
      s.radi = c.p.radi;
      s.radj = c.p.radj;
      const double vi[3] = {c.p.vix, c.p.viy, 0.0}, vj[3] = {c.p.vjx, c.p.vjy, 0.0};
      const double wi[3] = {0.0, 0.0, c.p.wiz}, wj[3] = {0.0, 0.0, c.p.wjz};
      s.vi = vi;
      s.vj = vj;
      s.wi = wi;
      s.wj = wj;
      double space_shear[3] = {c.shear[0], c.shear[1], c.shear[2]}, fi[3], ti[3], tj[3];
      touch(kSeed, s, DT, update, space_shear, fi, ti, tj);
      double plane_shear[2] = {c.shear[0], c.shear[1]}, pf[2], tiz, tjz;
      touch_plane(kSeed, c.p, DT, update, plane_shear, pf, tiz, tjz);
      EXPECT_TRUE(same_bits(pf[0], fi[0]) && same_bits(pf[1], fi[1])) << n;
      EXPECT_TRUE(same_bits(tiz, ti[2]) && same_bits(tjz, tj[2])) << n;
      EXPECT_TRUE(same_bits(plane_shear[0], space_shear[0]) && same_bits(plane_shear[1], space_shear[1])) << n;
      EXPECT_EQ(fi[2], 0.0);
      EXPECT_EQ(space_shear[2], 0.0);
    }
  }
}

TEST(IceContactKernel, LanesAreOnePairAtATime)
{
  std::mt19937 gen(12);
  int slipped = 0;
  for (int n = 0; n < 200; n++) {
    for (bool update : {true, false}) {
      Case c[LANES];
      PlanePairT<Pack> P;
      LawT<Pack> L = {Pack(kSeed.kn), Pack(kSeed.kt), Pack(kSeed.mu)};
      Pack S[2];
      for (int l = 0; l < LANES; l++) {
        c[l] = random_case(gen, (n + l) % 3);   // sticking, slipping and springless lanes side by side
        double *lane[] = {&P.dx.v[l], &P.dy.v[l], &P.rsq.v[l], &P.radi.v[l], &P.radj.v[l], &P.vix.v[l],
                          &P.viy.v[l], &P.vjx.v[l], &P.vjy.v[l], &P.wiz.v[l], &P.wjz.v[l]};
        const double value[] = {c[l].p.dx, c[l].p.dy, c[l].p.rsq, c[l].p.radi, c[l].p.radj, c[l].p.vix,
                                c[l].p.viy, c[l].p.vjx, c[l].p.vjy, c[l].p.wiz, c[l].p.wjz};
        for (int k = 0; k < 11; k++) *lane[k] = value[k];
        S[0].v[l] = c[l].shear[0];
        S[1].v[l] = c[l].shear[1];
      }
      Pack F[2], TI, TJ;
      touch_plane(L, P, DT, update, S, F, TI, TJ);
      for (int l = 0; l < LANES; l++) {
        double shear[2] = {c[l].shear[0], c[l].shear[1]}, fi[2], tiz, tjz;
        touch_plane(kSeed, c[l].p, DT, update, shear, fi, tiz, tjz);
        EXPECT_TRUE(same_bits(F[0].v[l], fi[0]) && same_bits(F[1].v[l], fi[1])) << n << " lane " << l;
        EXPECT_TRUE(same_bits(TI.v[l], tiz) && same_bits(TJ.v[l], tjz)) << n << " lane " << l;
        EXPECT_TRUE(same_bits(S[0].v[l], shear[0]) && same_bits(S[1].v[l], shear[1])) << n << " lane " << l;
        if (update && std::hypot(shear[0], shear[1]) < std::hypot(c[l].shear[0], c[l].shear[1]) * 0.5) slipped++;
      }
    }
  }
  EXPECT_GT(slipped, 50);   // the slipping lanes were scaled back onto the cone
}

// Eq. 3: a spring outside the cone is scaled back onto it, force and spring alike; inside it,
// and without a spring, nothing changes
TEST(IceContactKernel, CoulombCone)
{
  const double Fn = 100.0;   // mu Fn = 30 N
  double shear[2] = {3e-7, -4e-7}, Ft[2];   // |K^s shear| = 120 N: slips
  tangential_force<2>(kSeed, Fn, true, shear, Ft);
  EXPECT_NEAR(std::hypot(Ft[0], Ft[1]), 30.0, 1e-12);
  EXPECT_NEAR(Ft[0] / Ft[1], -0.75, 1e-15);
  EXPECT_NEAR(std::hypot(shear[0], shear[1]) * kSeed.kt, 30.0, 1e-12);
  double inside[2] = {3e-8, -4e-8}, Fi[2];   // 12 N: sticks
  tangential_force<2>(kSeed, Fn, true, inside, Fi);
  EXPECT_EQ(inside[0], 3e-8);
  EXPECT_EQ(Fi[0], -kSeed.kt * 3e-8);
  double none[2] = {0.0, 0.0}, F0[2];
  tangential_force<2>(kSeed, 0.0, true, none, F0);   // no load, no spring: 0, not 0/0
  EXPECT_EQ(F0[0], 0.0);
  EXPECT_EQ(F0[1], 0.0);
  double kept[2] = {3e-7, -4e-7}, Fk[2];
  tangential_force<2>(kSeed, Fn, false, kept, Fk);   // a step that does not update keeps the spring
  EXPECT_EQ(kept[0], 3e-7);
  EXPECT_NEAR(std::hypot(Fk[0], Fk[1]), 30.0, 1e-12);
}
