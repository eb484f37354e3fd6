/* LIGGGHTS-ICE: the ice bond's physics, one bond and one time step, free of the engine.

   Seed paper (Xu, Tartakovsky & Pan), Sec. II:
     F_b^n = k^n A u^n                      (Eq. 4)   u^n = r0 - d, compression positive
     dF_b^s = -k^s A du^s                   (Eqs. 5-6) built incrementally
     dM_b^s = -k_b I dtheta^s               (Eq. 7)   bending, about axes normal to the bond
     dM_b^n = -k_t J dtheta^n               (Eq. 8)   twisting, about the bond axis
     sigma_b = -F_b^n/A + |M_b^s| R/I       (Eq. 9)
     tau_b   = |F_b^s|/A + |M_b^n| R/J      (Eq. 10)
   with R = min(R_A, R_B), A = pi R^2, I = pi R^4/4, J = pi R^4/2.
   The seed pairs bending with k^s and twisting with k^n (k_b = k^s, k_t = k^n); Potyondy &
   Cundall (2004) pair bending with k^n and twisting with k^s.

   Conventions: particle i is the one with the lower atom ID, j the higher; n points from i to j.
   The stored shear force and moments are the ones acting on j; i gets their opposites. */

#ifndef LMP_ICE_BOND_KERNEL_H
#define LMP_ICE_BOND_KERNEL_H

#include <Eigen/Core>
#include <Eigen/Geometry>   // cross products
#include <cmath>
#include "ice_simd.h"

namespace LAMMPS_NS {
namespace IceBond {

template <typename T> using Vec3 = Eigen::Matrix<T, 3, 1>;
typedef Vec3<double> Vec;

enum MomentPairing { SEED = 0, POTYONDY = 1 };
enum BreakMode { INTACT = 0, TENSILE = 1, SHEAR = 2 };

// The physics below is written for a scalar type T: double (one bond) or IceSimd::Pack (one
// bond per lane, ice_simd.h); choices are select(c, a, b), so the lanes need no branches.

// Per-bond-type coefficients.
template <typename T> struct CoeffsT {
  T kn;         // normal stiffness per unit area [Pa/m]
  T ks;         // shear stiffness per unit area [Pa/m]
  T sigma_max;  // normal (tensile) strength [Pa]
  T tau_max;    // shear strength [Pa]
};
typedef CoeffsT<double> Coeffs;

// Per-bond history: everything the bond remembers between steps.
template <typename T> struct HistoryT {
  T r0;         // bond length at creation; 0 = not yet set (taken at the first step)
  Vec3<T> fs;   // shear force on j, normal to the bond axis        (Eq. 6)
  Vec3<T> mb;   // bending moment on j, normal to the bond axis     (Eq. 7)
  T mt;         // twisting moment on j, about the bond axis        (Eq. 8)
  T strength;   // this bond's strength factor (1 = the type's strength)
};
typedef HistoryT<double> History;
// doubles per bond in the engine: r0, fs[3], mb[3], mt, strength; in a layer (quasi2d) only
// r0, fs_x, fs_y, mb_z, strength (the rest is 0)
enum { NHISTORY = 9, NHISTORY_PLANE = 5 };

inline void unpack_history(const double *h, History &s)
{
  s.r0 = h[0];
  s.fs = Vec(h[1], h[2], h[3]);
  s.mb = Vec(h[4], h[5], h[6]);
  s.mt = h[7];
  s.strength = h[8];
}

inline void pack_history(const History &s, double *h)
{
  h[0] = s.r0;
  h[1] = s.fs[0]; h[2] = s.fs[1]; h[3] = s.fs[2];
  h[4] = s.mb[0]; h[5] = s.mb[1]; h[6] = s.mb[2];
  h[7] = s.mt;
  h[8] = s.strength;
}

// Cross-section of a bond between spheres of radii ri, rj.
template <typename T> struct SectionT {
  T R, A, I, J;
  T invA, R_over_I, R_over_J;   // for Eqs. 9-10 without divisions
  SectionT(const T &ri, const T &rj)
  {
    R = select(ri < rj, ri, rj);
    A = M_PI * R * R;
    I = 0.25 * M_PI * R * R * R * R;
    J = 2.0 * I;
    const T invR = 1.0 / R;
    invA = invR * invR * (1.0 / M_PI);
    R_over_I = 4.0 * invR * invA;   // R / (pi R^4 / 4)
    R_over_J = 2.0 * invR * invA;
  }
};
typedef SectionT<double> Section;

// The kinematic state of the pair at the force evaluation.
template <typename T> struct KinematicsT {
  Vec3<T> xi, xj, vi, vj, wi, wj;
  T ri, rj;
};
typedef KinematicsT<double> Kinematics;

// What one step of the bond gives, in space or in the plane.
template <typename T> struct OutcomeT {
  T d;             // current length
  T fn;            // F_b^n, compression positive (Eq. 4)
  T sigma;         // Eq. 9
  T tau;           // Eq. 10
  T mode;          // INTACT, TENSILE or SHEAR
};
template <typename T> struct ResultT : OutcomeT<T> {
  Vec3<T> fi;      // force on i (j gets -fi)
  Vec3<T> ti, tj;  // torques on i and j
  Vec3<T> n;       // unit bond axis, i to j
};
typedef ResultT<double> Result;

// Dot product and length, summed in one order for both scalar types, (x0 y0 + x1 y1) + x2 y2:
// Eigen's order for double; its generic one for other scalars is x0 y0 + (x1 y1 + x2 y2).
template <typename T> inline T dot(const Vec3<T> &a, const Vec3<T> &b)
{
  return (a[0] * b[0] + a[1] * b[1]) + a[2] * b[2];
}

template <typename T> inline T length(const Vec3<T> &a)
{
  using std::sqrt;
  return sqrt(dot(a, a));
}

// Distance of the contact point from the centre of sphere i: the point divides the bond in the
// ratio of the radii, so a rigid rotation of the pair produces no shear.
template <typename T> inline T contact_offset(const T &d, const T &ri, const T &rj)
{
  return d * ri * (1.0 / (ri + rj));
}

// Turn v by the rotation vector theta (angle |theta| about theta / |theta|) in the Cayley form
// v + 2 / (1 + h.h) (h x v + h x (h x v)), h = theta / 2: exactly orthogonal, and the rotation by
// 2 atan(|theta| / 2) = |theta| (1 - |theta|^2 / 12 + ...), the midpoint rule of dv/dt = Omega x v.
template <typename T> inline void rotate(Vec3<T> &v, const Vec3<T> &theta)
{
  const Vec3<T> h = T(0.5) * theta;
  const Vec3<T> a = h.cross(v);
  v += (T(2.0) / (T(1.0) + dot(h, h))) * (a + h.cross(a));
}

// The part of v normal to the unit vector n.
template <typename T> inline Vec3<T> normal_part(const Vec3<T> &v, const Vec3<T> &n) { return v - dot(v, n) * n; }

// The largest normal and shear stress in the bond's cross-section.
template <typename T>
inline void stresses(const SectionT<T> &sec, const T &fn, const HistoryT<T> &h, T &sigma, T &tau)
{
  using std::fabs;
  sigma = -fn * sec.invA + length(h.mb) * sec.R_over_I;          // Eq. 9
  tau = length(h.fs) * sec.invA + fabs(h.mt) * sec.R_over_J;     // Eq. 10
}

// The outcome of a step: length, normal force, and for a breakable bond Eqs. 9-10 against its
// strength (a bond that is not breakable reports sigma = tau = 0).
template <bool Breakable, typename T>
inline void judge(const CoeffsT<T> &c, const T &strength, const T &d, const T &fn, const T &sigma, const T &tau,
                  OutcomeT<T> &out)
{
  out.d = d;
  out.fn = fn;
  out.sigma = Breakable ? sigma : T(0.0);
  out.tau = Breakable ? tau : T(0.0);
  out.mode = Breakable ? select(sigma > c.sigma_max * strength, T(TENSILE),
                                select(tau > c.tau_max * strength, T(SHEAR), T(INTACT)))
                       : T(INTACT);
}

// Elastic energy stored in the bond (normal, shear, bending and twisting springs).
inline double energy(const Coeffs &c, int pairing, const Section &sec, double fn, const History &h)
{
  const double kb = (pairing == SEED) ? c.ks : c.kn;
  const double kt = (pairing == SEED) ? c.kn : c.ks;
  return 0.5 * fn * fn / (c.kn * sec.A) + 0.5 * h.fs.squaredNorm() / (c.ks * sec.A) +
         0.5 * h.mb.squaredNorm() / (kb * sec.I) + 0.5 * h.mt * h.mt / (kt * sec.J);
}

// One step of the ice bond. Breakable = false skips Eqs. 9-10.
//
// The increments are taken at the middle of the step, as the integrator's velocities and spins
// are (velocity Verlet: the atoms have just moved by dt v), so that a rigid motion of the pair
// about any axis loads the bond only at O(dt^2): the pair's axis at mid-step is along
// D = x_j - x_i - dt/2 (v_j - v_i). The stored shear force and bending moment turn with the
// pair over the step: the axis with n x dn/dt = D x (v_j - v_i) / |D|^2, the cross-section with
// the pair's mean spin about the axis (rotate()), and what is then left along the new axis
// (O(dt^3) per step) is taken off.
template <bool Breakable, typename T>
inline void step(const CoeffsT<T> &c, int pairing, const KinematicsT<T> &p, double dt, HistoryT<T> &h,
                 ResultT<T> &out)
{
  using std::sqrt;
  const SectionT<T> sec(p.ri, p.rj);
  const Vec3<T> del = p.xj - p.xi;
  const T d = length(del);
  const Vec3<T> n = del * T(1.0 / d);
  h.r0 = select(h.r0 == 0.0, d, h.r0);  // a new bond carries no load

  // normal force (Eq. 4)
  const T fn = c.kn * sec.A * (h.r0 - d);

  if (dt != 0.0) {   // dt = 0 (a run's setup) re-evaluates the stored state: a run split or
                     // restarted there goes on with the same bits as one run
    // the pair at mid-step, and the turn of the bond's frame over the step
    const Vec3<T> dv = p.vj - p.vi;
    const Vec3<T> D = del - T(0.5 * dt) * dv;
    const T inv_dmid = T(1.0) / sqrt(dot(D, D));
    const Vec3<T> nm = D * inv_dmid;
    const Vec3<T> turn = T(dt) * ((nm.cross(dv) * inv_dmid) + dot(Vec3<T>(T(0.5) * (p.wi + p.wj)), nm) * nm);
    rotate(h.fs, turn);
    rotate(h.mb, turn);

    // shear force (Eqs. 5-6): velocity of the contact point of j relative to i's, normal to the
    // axis; the point divides the bond in the ratio of the radii (contact_offset)
    const T inv_rsum = T(1.0) / (p.ri + p.rj);
    const Vec3<T> wc = (p.ri * p.wi + p.rj * p.wj) * inv_rsum;
    const Vec3<T> vt = normal_part(Vec3<T>(dv - wc.cross(D)), nm);
    h.fs = normal_part(Vec3<T>(h.fs - T(c.ks * sec.A * dt) * vt), n);

    // moments (Eqs. 7-8) from the relative rotation increment
    const T kb = (pairing == SEED) ? c.ks : c.kn;
    const T kt = (pairing == SEED) ? c.kn : c.ks;
    const Vec3<T> wrel = p.wj - p.wi;
    const T wn = dot(wrel, nm);
    h.mb = normal_part(Vec3<T>(h.mb - T(kb * sec.I * dt) * (wrel - wn * nm)), n);
    h.mt -= kt * sec.J * dt * wn;
  }

  T sigma(0.0), tau(0.0);
  if (Breakable) stresses(sec, fn, h, sigma, tau);
  judge<Breakable>(c, h.strength, d, fn, sigma, tau, out);
  out.n = n;

  const T ci = contact_offset(d, p.ri, p.rj), cj = d - ci;
  const Vec3<T> fj = fn * n + h.fs;
  out.fi = -fj;
  const Vec3<T> mj = h.mb + h.mt * n;
  out.ti = ci * n.cross(out.fi) - mj;
  out.tj = cj * n.cross(out.fi) + mj;
}

// Quasi-2D (a single layer moving in x-y and spinning about z): a bond in the plane has its
// shear force in the plane, normal to the axis n, and its bending moment about z; it has no
// twist. With t = e_z x n, the spin w e_z moves the contact point by (w e_z) x n = w t, and
// n x t = e_z. The history keeps step()'s layout (fs = F^s t, mb = M^s e_z, mt = 0), so output,
// energy and restart files read it alike.
template <typename T> using Vec2 = Eigen::Matrix<T, 2, 1>;

template <typename T> struct PlaneKinematicsT {
  Vec2<T> xi, xj, vi, vj;
  T wi, wj;   // spins about z
  T ri, rj;
};
typedef PlaneKinematicsT<double> PlaneKinematics;

template <typename T> struct PlaneHistoryT {
  T r0;
  Vec2<T> fs;   // shear force on j, in the plane                   (Eq. 6)
  T mb;         // bending moment on j, about z                      (Eq. 7)
  T strength;
};
typedef PlaneHistoryT<double> PlaneHistory;

template <typename T> struct PlaneResultT : OutcomeT<T> {
  Vec2<T> fi;   // force on i (j gets -fi)
  T ti, tj;     // torques about z on i and j
  Vec2<T> n;
};
typedef PlaneResultT<double> PlaneResult;

template <typename T> inline T dot2(const Vec2<T> &a, const Vec2<T> &b) { return a[0] * b[0] + a[1] * b[1]; }

// One step of a bond in the x-y plane: step() for a planar state, with the shear force kept as
// its component F^s along t. step()'s turn of the frame becomes F^s = sign(fs . t) |fs| (the turn
// is about z, and exact here), its shear rate at mid-step, normal to the mid-step axis D and
// projected onto the new one, ((v_j - v_i) . t_D - w_c |D|) (n_D . n) with w_c = (r_i w_i +
// r_j w_j) / (r_i + r_j), i.e. (D . n) ((v_j - v_i) . (e_z x D) / |D|^2 - w_c) without a root,
// and the torques as step() forms them from the stored shear force, c_i (n x F_i) . e_z - M^s on
// i and c_j (n x F_i) . e_z + M^s on j (= -c_i F^s - M^s, -c_j F^s + M^s).
template <bool Breakable, typename T>
inline void step_plane(const CoeffsT<T> &c, int pairing, const PlaneKinematicsT<T> &p, double dt,
                       PlaneHistoryT<T> &h, PlaneResultT<T> &out)
{
  using std::sqrt;
  using std::fabs;
  const SectionT<T> sec(p.ri, p.rj);
  const Vec2<T> del = p.xj - p.xi;
  const T d = sqrt(dot2(del, del));
  const Vec2<T> n = del * T(1.0 / d);
  const Vec2<T> t(-n[1], n[0]);
  h.r0 = select(h.r0 == 0.0, d, h.r0);  // a new bond carries no load

  const T fn = c.kn * sec.A * (h.r0 - d);                                   // Eq. 4

  T fs_len;   // |F^s|
  if (dt != 0.0) {   // as in step(): dt = 0 leaves the stored state as it is
    const Vec2<T> dv = p.vj - p.vi;
    const Vec2<T> D = del - T(0.5 * dt) * dv;                               // the pair at mid-step
    const T along = dot2(h.fs, t), mag = sqrt(dot2(h.fs, h.fs));
    T fs = select(along > 0.0, mag, select(along < 0.0, -mag, T(0.0)));     // onto the new axis
    const T wc = (p.ri * p.wi + p.rj * p.wj) * (1.0 / (p.ri + p.rj));
    const T rate = dot2(D, n) * ((D[0] * dv[1] - D[1] * dv[0]) * (1.0 / dot2(D, D)) - wc);
    fs -= T(c.ks * sec.A * dt) * rate;                                      // Eqs. 5-6
    h.fs = fs * t;
    fs_len = fabs(fs);
    const T kb = (pairing == SEED) ? c.ks : c.kn;
    h.mb -= T(kb * sec.I * dt) * (p.wj - p.wi);                             // Eq. 7
  } else {
    fs_len = sqrt(dot2(h.fs, h.fs));
  }

  T sigma(0.0), tau(0.0);
  if (Breakable) {
    sigma = -fn * sec.invA + fabs(h.mb) * sec.R_over_I;                     // Eq. 9
    tau = fs_len * sec.invA;                                                // Eq. 10
  }
  judge<Breakable>(c, h.strength, d, fn, sigma, tau, out);
  out.n = n;
  const T ci = contact_offset(d, p.ri, p.rj);
  const T cj = d - ci;
  out.fi = -(fn * n + h.fs);
  const T lever = n[0] * out.fi[1] - n[1] * out.fi[0];   // (n x F_i) . e_z, from the stored F^s
  out.ti = ci * lever - h.mb;
  out.tj = cj * lever + h.mb;
}

// Linear response of the bond (plus, optionally, a touching contact's springs kcn, kcs) to small
// displacements du and rotations dth of its two particles, about the current state: the
// stiffness behind the critical time step. Returns the force on i (j gets -fi) and the torques.
inline void linear_response(const Coeffs &c, int pairing, const Section &sec, const Vec &n,
                            double ci, double cj, double kcn, double kcs, const Vec &dui,
                            const Vec &dthi, const Vec &duj, const Vec &dthj, Vec &fi, Vec &ti,
                            Vec &tj)
{
  const double kb = (pairing == SEED) ? c.ks : c.kn;
  const double kt = (pairing == SEED) ? c.kn : c.ks;
  const Vec delta = duj - dui - (ci * dthi + cj * dthj).cross(n);   // contact point, j rel. to i
  const double dn = delta.dot(n);
  const Vec fj = -(c.kn * sec.A + kcn) * dn * n - (c.ks * sec.A + kcs) * (delta - dn * n);
  fi = -fj;
  const Vec dth = dthj - dthi;
  const double tn = dth.dot(n);
  const Vec mj = -kb * sec.I * (dth - tn * n) - kt * sec.J * tn * n;
  ti = ci * n.cross(fi) - mj;
  tj = cj * n.cross(fi) + mj;
}

}  // namespace IceBond
}  // namespace LAMMPS_NS

#endif
