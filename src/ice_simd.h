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

// A function of Packs compiled twice on x86-64, for the baseline (SSE2: a Pack in two
// registers) and for x86-64-v3 (AVX2: one register; no fused multiply-adds, as the package is
// compiled with -ffp-contract=off), the loader picking the one the processor runs; the kernels
// are inlined into each (flatten).
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define ICE_SIMD_TARGETS __attribute__((flatten, target_clones("arch=x86-64-v3", "default")))
#else
#define ICE_SIMD_TARGETS __attribute__((flatten))
#endif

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

// Four rows of LANES doubles into LANES Packs by column: out[c].v[l] = row l's c-th double.
// The rows need no alignment.
inline void transpose(const double *r0, const double *r1, const double *r2, const double *r3, Pack out[LANES])
{
  typedef double Unaligned __attribute__((vector_size(LANES * sizeof(double)), aligned(sizeof(double))));
  typedef long long Index __attribute__((vector_size(LANES * sizeof(double))));
  const Doubles a = *reinterpret_cast<const Unaligned *>(r0), b = *reinterpret_cast<const Unaligned *>(r1);
  const Doubles c = *reinterpret_cast<const Unaligned *>(r2), d = *reinterpret_cast<const Unaligned *>(r3);
  const Doubles t0 = __builtin_shuffle(a, b, Index{0, 4, 2, 6});   // a0 b0 a2 b2
  const Doubles t1 = __builtin_shuffle(a, b, Index{1, 5, 3, 7});   // a1 b1 a3 b3
  const Doubles t2 = __builtin_shuffle(c, d, Index{0, 4, 2, 6});
  const Doubles t3 = __builtin_shuffle(c, d, Index{1, 5, 3, 7});
  out[0].v = __builtin_shuffle(t0, t2, Index{0, 1, 4, 5});
  out[1].v = __builtin_shuffle(t1, t3, Index{0, 1, 4, 5});
  out[2].v = __builtin_shuffle(t0, t2, Index{2, 3, 6, 7});
  out[3].v = __builtin_shuffle(t1, t3, Index{2, 3, 6, 7});
}

}  // namespace IceSimd

// the branch-free choice for one bond or pair, as the kernels write it for either type (the Pack
// form is found by argument-dependent lookup)
inline double select(bool c, double a, double b) { return c ? a : b; }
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
