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

namespace LAMMPS_NS {
namespace IceBond {

typedef Eigen::Vector3d Vec;

enum MomentPairing { SEED = 0, POTYONDY = 1 };
enum BreakMode { INTACT = 0, TENSILE = 1, SHEAR = 2 };

// Per-bond-type coefficients.
struct Coeffs {
  double kn;         // normal stiffness per unit area [Pa/m]
  double ks;         // shear stiffness per unit area [Pa/m]
  double sigma_max;  // normal (tensile) strength [Pa]
  double tau_max;    // shear strength [Pa]
};

// Per-bond history: everything the bond remembers between steps.
struct History {
  double r0;        // bond length at creation; 0 = not yet set (taken at the first step)
  Vec fs;           // shear force on j, normal to the bond axis        (Eq. 6)
  Vec mb;           // bending moment on j, normal to the bond axis     (Eq. 7)
  double mt;        // twisting moment on j, about the bond axis        (Eq. 8)
  double strength;  // this bond's strength factor (1 = the type's strength)
};
enum { NHISTORY = 9 };  // r0, fs[3], mb[3], mt, strength: doubles per bond in the engine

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
struct Section {
  double R, A, I, J;
  double invA, R_over_I, R_over_J;   // for Eqs. 9-10 without divisions
  Section(double ri, double rj)
  {
    R = ri < rj ? ri : rj;
    A = M_PI * R * R;
    I = 0.25 * M_PI * R * R * R * R;
    J = 2.0 * I;
    const double invR = 1.0 / R;
    invA = invR * invR * (1.0 / M_PI);
    R_over_I = 4.0 * invR * invA;   // R / (pi R^4 / 4)
    R_over_J = 2.0 * invR * invA;
  }
};

// The kinematic state of the pair at the force evaluation.
struct Kinematics {
  Vec xi, xj, vi, vj, wi, wj;
  double ri, rj;
};

// What one step of the bond gives.
struct Result {
  Vec fi;          // force on i (j gets -fi)
  Vec ti, tj;      // torques on i and j
  Vec n;           // unit bond axis, i to j
  double d;        // current length
  double fn;       // F_b^n, compression positive (Eq. 4)
  double sigma;    // Eq. 9
  double tau;      // Eq. 10
  int mode;        // INTACT, TENSILE or SHEAR
};

// Distance of the contact point from the centre of sphere i: the point divides the bond in the
// ratio of the radii, so a rigid rotation of the pair produces no shear.
inline double contact_offset(double d, double ri, double rj)
{
  return d * ri * (1.0 / (ri + rj));
}

// Keep a history vector normal to the new axis with its magnitude: the incremental force and
// moments follow the bond as it rotates.
inline void rotate_to_axis(Vec &v, const Vec &n)
{
  const double vn = v.dot(n);
  if (vn == 0.0) return;   // already normal (always so for the bending moment in quasi-2D)
  const double mag2 = v.squaredNorm();
  v -= vn * n;
  const double now2 = v.squaredNorm();
  if (now2 > 0.0) v *= std::sqrt(mag2 / now2);
}

// The largest normal and shear stress in the bond's cross-section.
inline void stresses(const Section &sec, double fn, const History &h, double &sigma, double &tau)
{
  sigma = -fn * sec.invA + h.mb.norm() * sec.R_over_I;               // Eq. 9
  tau = h.fs.norm() * sec.invA + std::fabs(h.mt) * sec.R_over_J;     // Eq. 10
}

// Elastic energy stored in the bond (normal, shear, bending and twisting springs).
inline double energy(const Coeffs &c, int pairing, const Section &sec, double fn, const History &h)
{
  const double kb = (pairing == SEED) ? c.ks : c.kn;
  const double kt = (pairing == SEED) ? c.kn : c.ks;
  return 0.5 * fn * fn / (c.kn * sec.A) + 0.5 * h.fs.squaredNorm() / (c.ks * sec.A) +
         0.5 * h.mb.squaredNorm() / (kb * sec.I) + 0.5 * h.mt * h.mt / (kt * sec.J);
}

// One step of the ice bond. Twist = false leaves out the twisting moment (quasi-2D: a single
// layer moving in x-y and rotating about z has no twist). Breakable = false skips Eqs. 9-10.
template <bool Twist, bool Breakable>
inline void step(const Coeffs &c, int pairing, const Kinematics &p, double dt, History &h, Result &out)
{
  const Section sec(p.ri, p.rj);
  const Vec del = p.xj - p.xi;
  const double d = del.norm();
  const Vec n = del * (1.0 / d);
  if (h.r0 == 0.0) h.r0 = d;  // a new bond carries no load

  // normal force (Eq. 4)
  const double fn = c.kn * sec.A * (h.r0 - d);

  // shear force (Eqs. 5-6): relative velocity of the contact point, normal to the axis
  const double ci = contact_offset(d, p.ri, p.rj);
  const double cj = d - ci;
  rotate_to_axis(h.fs, n);
  Vec vrel = p.vj - p.vi - (ci * p.wi + cj * p.wj).cross(n);
  const Vec vt = vrel - vrel.dot(n) * n;
  h.fs -= c.ks * sec.A * dt * vt;

  // moments (Eqs. 7-8) from the relative rotation increment
  const double kb = (pairing == SEED) ? c.ks : c.kn;
  const double kt = (pairing == SEED) ? c.kn : c.ks;
  const Vec wrel = p.wj - p.wi;
  rotate_to_axis(h.mb, n);
  const double wn = wrel.dot(n);
  h.mb -= kb * sec.I * dt * (wrel - wn * n);
  if (Twist) h.mt -= kt * sec.J * dt * wn;

  out.n = n;
  out.d = d;
  out.fn = fn;
  out.mode = INTACT;
  out.sigma = out.tau = 0.0;
  if (Breakable) {
    stresses(sec, fn, h, out.sigma, out.tau);
    if (out.sigma > c.sigma_max * h.strength) out.mode = TENSILE;
    else if (out.tau > c.tau_max * h.strength) out.mode = SHEAR;
  }

  const Vec fj = fn * n + h.fs;
  out.fi = -fj;
  const Vec mj = h.mb + h.mt * n;
  out.ti = ci * n.cross(out.fi) - mj;
  out.tj = cj * n.cross(out.fi) + mj;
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
