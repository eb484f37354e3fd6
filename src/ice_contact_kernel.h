/* LIGGGHTS-ICE: the contact law of the seed's Eqs. 1-3, one touching pair and one time step,
   free of the engine.

   Seed paper (Xu, Tartakovsky & Pan), Sec. II:
     F_g^n = K^n u^n                  (Eq. 1)   u^n = r_i + r_j - |x_i - x_j|, the overlap
     dF_g^s = -K^s du^s               (Eq. 2)   the tangential spring, built incrementally
     |F_g^s| <= mu F_g^n              (Eq. 3)   Coulomb slip
   no damping. The arithmetic is that of the engine's pair gran model hooke/stiffness tangential
   history (gamma 0, tangential_damping off) term by term, in the same order, so that the two
   give the same numbers to the last bit: the relative velocity of the contact point, with the
   contact point at r_i - u^n/2 from i's centre; the spring shear += v_t dt, projected onto the
   contact plane; F^s = -K^s shear, and where K^s |shear| > mu F^n both are scaled back onto the
   Coulomb cone. Conventions: del = x_i - x_j, en = del / |del| (from j to i); the force on i
   is fi (j gets -fi), the torques are ti and tj. */

#ifndef LMP_ICE_CONTACT_KERNEL_H
#define LMP_ICE_CONTACT_KERNEL_H

#include <cmath>
#include "ice_simd.h"

namespace LAMMPS_NS {
namespace IceContact {
using std::fabs;
using std::sqrt;

struct Pair {
  double del[3];            // x_i - x_j
  double rsq, radi, radj;   // |del|^2 and the radii (rsq < (radi + radj)^2: touching)
  const double *vi, *vj, *wi, *wj;
};

template <class T> struct LawT {
  T kn, kt, mu;             // K^n, K^s [N/m], friction coefficient
};
typedef LawT<double> Law;

// The spring's force F^s = -K^s shear (N components), scaled back with the spring onto the
// Coulomb cone where K^s |shear| > mu |F^n| (Eq. 3); touch() and touch_plane() share it. T is
// double for one pair, or a pack of pairs (ice_simd.h), so the cone's choice is a select: the
// chosen values are the branches' own, bit for bit.
template <int N, class T>
inline void tangential_force(const LawT<T> &law, const T &Fn, bool update, T *shear, T Ft[N])
{
  T s2 = shear[0] * shear[0];
  for (int k = 1; k < N; k++) s2 += shear[k] * shear[k];
  const T shrmag = sqrt(s2);
  for (int k = 0; k < N; k++) Ft[k] = -(law.kt * shear[k]);
  const T Ft_shear = law.kt * shrmag;
  const T Ft_friction = law.mu * fabs(Fn);
  const auto slip = Ft_shear > Ft_friction;                             // Eq. 3
  const auto still = shrmag == T(0.0);                                  // no spring to scale
  const T ratio = Ft_friction / select(slip, Ft_shear, T(1.0));        // (used where slip: Ft_shear > 0)
  for (int k = 0; k < N; k++) {
    const T scaled = Ft[k] * ratio;
    if (update) shear[k] = select(slip, select(still, shear[k], -scaled / law.kt), shear[k]);
    Ft[k] = select(slip, select(still, T(0.0), scaled), Ft[k]);
  }
}

// One step of a touching pair: forces and torques, and the spring `shear` (3 values) advanced
// by dt when update (the engine's computeflag and shearupdate).
inline void touch(const Law &law, const Pair &p, double dt, bool update, double *shear, double fi[3], double ti[3],
                  double tj[3])
{
  const double r = std::sqrt(p.rsq);
  const double rinv = 1.0 / r;
  const double enx = p.del[0] * rinv, eny = p.del[1] * rinv, enz = p.del[2] * rinv;

  // the relative velocity: normal, tangential, and of the contact point
  const double vr1 = p.vi[0] - p.vj[0], vr2 = p.vi[1] - p.vj[1], vr3 = p.vi[2] - p.vj[2];
  const double vn = vr1 * enx + vr2 * eny + vr3 * enz;
  const double vt1 = vr1 - vn * enx, vt2 = vr2 - vn * eny, vt3 = vr3 - vn * enz;
  const double deltan = (p.radi + p.radj) - r;
  const double cri = p.radi - 0.5 * deltan, crj = p.radj - 0.5 * deltan;
  const double wr1 = (cri * p.wi[0] + crj * p.wj[0]) * rinv;
  const double wr2 = (cri * p.wi[1] + crj * p.wj[1]) * rinv;
  const double wr3 = (cri * p.wi[2] + crj * p.wj[2]) * rinv;
  const double vtr1 = vt1 - (p.del[2] * wr2 - p.del[1] * wr3);
  const double vtr2 = vt2 - (p.del[0] * wr3 - p.del[2] * wr1);
  const double vtr3 = vt3 - (p.del[1] * wr1 - p.del[0] * wr2);

  const double Fn = law.kn * deltan;                                    // Eq. 1

  if (update) {                                                         // Eq. 2
    shear[0] += vtr1 * dt;
    shear[1] += vtr2 * dt;
    shear[2] += vtr3 * dt;
    const double rsht = shear[0] * enx + shear[1] * eny + shear[2] * enz;
    shear[0] -= rsht * enx;
    shear[1] -= rsht * eny;
    shear[2] -= rsht * enz;
  }
  double Ft[3];
  tangential_force<3>(law, Fn, update, shear, Ft);

  const double tor1 = eny * Ft[2] - enz * Ft[1];
  const double tor2 = enz * Ft[0] - enx * Ft[2];
  const double tor3 = enx * Ft[1] - eny * Ft[0];
  fi[0] = Fn * enx + Ft[0];
  fi[1] = Fn * eny + Ft[1];
  fi[2] = Fn * enz + Ft[2];
  ti[0] = -cri * tor1;
  ti[1] = -cri * tor2;
  ti[2] = -cri * tor3;
  tj[0] = -crj * tor1;
  tj[1] = -crj * tor2;
  tj[2] = -crj * tor3;
}

// A touching pair in the x-y plane (a layer kept there by fix ice/2d: del_z = 0, v_z = 0,
// omega_x = omega_y = 0), for one pair (T = double) or a pack of pairs
template <class T> struct PlanePairT {
  T dx, dy, rsq, radi, radj;   // x_i - x_j, |x_i - x_j|^2, the radii
  T vix, viy, vjx, vjy;        // the velocities
  T wiz, wjz;                  // the spins
};

// touch() for a pair in the x-y plane: the spring's z component stays 0, and the same
// arithmetic on the components that are not zero, in the same order, gives the force's x and y
// and the torques' z of touch() to the last bit; f_z and the torques' x and y are 0 and not
// computed. `shear` holds the spring's x and y.
template <class T>
inline void touch_plane(const LawT<T> &law, const PlanePairT<T> &p, double dt, bool update, T *shear, T fi[2], T &tiz,
                        T &tjz)
{
  const T r = sqrt(p.rsq);
  const T rinv = T(1.0) / r;
  const T enx = p.dx * rinv, eny = p.dy * rinv;
  const T vr1 = p.vix - p.vjx, vr2 = p.viy - p.vjy;
  const T vn = vr1 * enx + vr2 * eny;
  const T vt1 = vr1 - vn * enx, vt2 = vr2 - vn * eny;
  const T deltan = (p.radi + p.radj) - r;
  const T cri = p.radi - T(0.5) * deltan, crj = p.radj - T(0.5) * deltan;
  const T wr3 = (cri * p.wiz + crj * p.wjz) * rinv;
  const T vtr1 = vt1 - (T(0.0) - p.dy * wr3);   // touch()'s (del_z wr2 - del_y wr3), del_z wr2 = +0
  const T vtr2 = vt2 - p.dx * wr3;
  const T Fn = law.kn * deltan;                                         // Eq. 1
  if (update) {                                                         // Eq. 2
    shear[0] += vtr1 * T(dt);
    shear[1] += vtr2 * T(dt);
    const T rsht = shear[0] * enx + shear[1] * eny;
    shear[0] -= rsht * enx;
    shear[1] -= rsht * eny;
  }
  T Ft[2];
  tangential_force<2>(law, Fn, update, shear, Ft);
  const T tor3 = enx * Ft[1] - eny * Ft[0];
  fi[0] = Fn * enx + Ft[0];
  fi[1] = Fn * eny + Ft[1];
  tiz = -cri * tor3;
  tjz = -crj * tor3;
}
}  // namespace IceContact
}  // namespace LAMMPS_NS

#endif
