/* LIGGGHTS-ICE: a pack of LANES doubles, one bond per lane, as an Eigen scalar type.

   The ice bond kernel (ice_bond_kernel.h) is written once for a scalar type T: double for one
   bond (unit tests, output, the time-step check), Pack for LANES bonds at once in the force
   loop, so that the roots and divisions of several bonds run side by side in SIMD registers.
   Pack is a GCC vector of 4 doubles: one AVX register, or two SSE2 registers on the baseline
   x86-64 target. Comparisons give a Mask; select(mask, a, b) picks lane by lane, the branch-free
   form of `c ? a : b` the kernel uses for both types. */

#ifndef LMP_ICE_SIMD_H
#define LMP_ICE_SIMD_H

#include <Eigen/Core>
#include <cmath>

namespace LAMMPS_NS {
namespace IceSimd {

enum { LANES = 4 };
typedef double Doubles __attribute__((vector_size(LANES * sizeof(double))));
typedef long long Bits __attribute__((vector_size(LANES * sizeof(double))));

struct Mask {
  Bits bits;   // all ones where true
};

struct Pack {
  Doubles v;
  Pack() {}
  Pack(double s) : v(Doubles{s, s, s, s}) {}   // broadcast (also Eigen's Scalar(0), Scalar(1))
  explicit Pack(Doubles d) : v(d) {}
  Pack &operator+=(const Pack &o) { v += o.v; return *this; }
  Pack &operator-=(const Pack &o) { v -= o.v; return *this; }
  Pack &operator*=(const Pack &o) { v *= o.v; return *this; }
  Pack &operator/=(const Pack &o) { v /= o.v; return *this; }
};

inline Pack operator+(const Pack &a, const Pack &b) { return Pack(a.v + b.v); }
inline Pack operator-(const Pack &a, const Pack &b) { return Pack(a.v - b.v); }
inline Pack operator*(const Pack &a, const Pack &b) { return Pack(a.v * b.v); }
inline Pack operator/(const Pack &a, const Pack &b) { return Pack(a.v / b.v); }
inline Pack operator-(const Pack &a) { return Pack(-a.v); }
inline Mask operator<(const Pack &a, const Pack &b) { return Mask{a.v < b.v}; }
inline Mask operator>(const Pack &a, const Pack &b) { return Mask{a.v > b.v}; }
inline Mask operator==(const Pack &a, const Pack &b) { return Mask{a.v == b.v}; }

inline Pack select(const Mask &c, const Pack &a, const Pack &b) { return Pack(c.bits ? a.v : b.v); }

// found by argument-dependent lookup from the kernel and from Eigen's norm()
inline Pack sqrt(const Pack &a)
{
  Pack r;
  for (int l = 0; l < LANES; l++) r.v[l] = __builtin_sqrt(a.v[l]);   // one vector root
  return r;
}
inline Pack abs(const Pack &a) { return select(a < Pack(0.0), -a, a); }
inline Pack fabs(const Pack &a) { return abs(a); }

}  // namespace IceSimd

namespace IceBond {
// the branch-free choice, for one bond (the Pack form is found by argument-dependent lookup)
inline double select(bool c, double a, double b) { return c ? a : b; }
}  // namespace IceBond
}  // namespace LAMMPS_NS

namespace Eigen {
template <> struct NumTraits<LAMMPS_NS::IceSimd::Pack> : NumTraits<double> {
  typedef LAMMPS_NS::IceSimd::Pack Real;
  typedef LAMMPS_NS::IceSimd::Pack NonInteger;
  typedef LAMMPS_NS::IceSimd::Pack Nested;
  typedef LAMMPS_NS::IceSimd::Pack Literal;
  enum { IsComplex = 0, IsInteger = 0, IsSigned = 1, RequireInitialization = 0, ReadCost = 1, AddCost = 1,
         MulCost = 1 };
};
}  // namespace Eigen

#endif
