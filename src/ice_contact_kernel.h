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

namespace LAMMPS_NS {
namespace IceContact {

struct Pair {
  double del[3];            // x_i - x_j
  double rsq, radi, radj;   // |del|^2 and the radii (rsq < (radi + radj)^2: touching)
  const double *vi, *vj, *wi, *wj;
};

struct Law {
  double kn, kt, mu;        // K^n, K^s [N/m], friction coefficient
};

// The spring's force F^s = -K^s shear (N components), scaled back with the spring onto the
// Coulomb cone where K^s |shear| > mu |F^n| (Eq. 3); touch() and touch_plane() share it.
template <int N>
inline void tangential_force(const Law &law, double Fn, bool update, double *shear, double Ft[N])
{
  double s2 = shear[0] * shear[0];
  for (int k = 1; k < N; k++) s2 += shear[k] * shear[k];
  const double shrmag = std::sqrt(s2);
  for (int k = 0; k < N; k++) Ft[k] = -(law.kt * shear[k]);
  const double Ft_shear = law.kt * shrmag;
  const double Ft_friction = law.mu * std::fabs(Fn);
  if (Ft_shear > Ft_friction) {                                         // Eq. 3
    if (shrmag != 0.0) {
      const double ratio = Ft_friction / Ft_shear;
      for (int k = 0; k < N; k++) Ft[k] *= ratio;
      if (update)
        for (int k = 0; k < N; k++) shear[k] = -Ft[k] / law.kt;
    } else {
      for (int k = 0; k < N; k++) Ft[k] = 0.0;
    }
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

// touch() for a pair in the x-y plane (a layer kept there by fix ice/2d: del_z = 0, v_z = 0,
// omega_x = omega_y = 0, so the spring's z component stays 0): the same arithmetic on the
// components that are not zero, in the same order, so the force's x and y and the torques' z
// are those of touch() to the last bit; f_z and the torques' x and y are 0 and not computed.
inline void touch_plane(const Law &law, const Pair &p, double dt, bool update, double *shear, double fi[2],
                        double &tiz, double &tjz)
{
  const double r = std::sqrt(p.rsq);
  const double rinv = 1.0 / r;
  const double enx = p.del[0] * rinv, eny = p.del[1] * rinv;
  const double vr1 = p.vi[0] - p.vj[0], vr2 = p.vi[1] - p.vj[1];
  const double vn = vr1 * enx + vr2 * eny;
  const double vt1 = vr1 - vn * enx, vt2 = vr2 - vn * eny;
  const double deltan = (p.radi + p.radj) - r;
  const double cri = p.radi - 0.5 * deltan, crj = p.radj - 0.5 * deltan;
  const double wr3 = (cri * p.wi[2] + crj * p.wj[2]) * rinv;
  const double vtr1 = vt1 - (0.0 - p.del[1] * wr3);   // touch()'s (del_z wr2 - del_y wr3), del_z wr2 = +0
  const double vtr2 = vt2 - p.del[0] * wr3;
  const double Fn = law.kn * deltan;                                    // Eq. 1
  if (update) {                                                         // Eq. 2
    shear[0] += vtr1 * dt;
    shear[1] += vtr2 * dt;
    const double rsht = shear[0] * enx + shear[1] * eny;
    shear[0] -= rsht * enx;
    shear[1] -= rsht * eny;
  }
  double Ft[2];
  tangential_force<2>(law, Fn, update, shear, Ft);
  const double tor3 = enx * Ft[1] - eny * Ft[0];
  fi[0] = Fn * enx + Ft[0];
  fi[1] = Fn * eny + Ft[1];
  tiz = -cri * tor3;
  tjz = -crj * tor3;
}
}  // namespace IceContact
}  // namespace LAMMPS_NS

#endif
