/* LIGGGHTS-ICE: the atoms' kinematics of a step as one record of a few doubles per atom, for
   the SIMD batches of bond_style ice and pair_style gran/ice.

   A record holds an atom's position, velocity, spin and radius side by side (in the plane the
   components a layer uses: one 64-byte cache line), so that a bond or a contact reads each of
   its atoms from one place instead of four per-atom arrays, and LANES records load into Packs
   by a transpose (ice_simd.h). */

#ifndef LMP_ICE_ATOM_RECORDS_H
#define LMP_ICE_ATOM_RECORDS_H

#include <cstdint>
#include <vector>
#include "ice_simd.h"

namespace LAMMPS_NS {
namespace IceRecords {
using IceSimd::LANES;
using IceSimd::Pack;

// an atom's record: position, velocity, spin, radius (plane: the components step_plane and
// touch_plane use), then zeros to a whole number of Packs
template <bool Plane> struct Record;
template <> struct Record<true> { enum { SIZE = 8, X = 0, V = 2, SPIN = 4, R = 5 }; };
template <> struct Record<false> { enum { SIZE = 12, X = 0, V = 3, SPIN = 6, R = 9 }; };
static_assert(Record<true>::SIZE % LANES == 0 && Record<false>::SIZE % LANES == 0, "records of whole packs");

// The records of atoms 0 .. n-1 (local and ghost), 64-byte aligned, packed anew by pack().
class Records {
 public:
  Records() : at_(nullptr) {}
  template <bool Plane> const double *pack(double **x, double **v, double **omega, const double *radius, int n)
  {
    typedef Record<Plane> R;
    store_.resize((size_t) n * R::SIZE + 8);
    double *r = store_.data();
    r += (8 - ((uintptr_t) r / sizeof(double)) % 8) % 8;   // 64-byte aligned: one cache line in the plane
    at_ = r;
    for (int i = 0; i < n; i++, r += R::SIZE) {
      for (int k = 0; k < (Plane ? 2 : 3); k++) {
        r[R::X + k] = x[i][k];
        r[R::V + k] = v[i][k];
      }
      if (Plane) r[R::SPIN] = omega[i][2];
      else for (int k = 0; k < 3; k++) r[R::SPIN + k] = omega[i][k];
      r[R::R] = radius[i];
      for (int q = R::R + 1; q < R::SIZE; q++) r[q] = 0.0;
    }
    return at_;
  }
  const double *at() const { return at_; }
  size_t memory() const { return store_.capacity() * sizeof(double); }

 private:
  std::vector<double> store_;
  double *at_;   // the first record
};

// The records of LANES atoms as Packs, component by component: out[c].v[l] = record(atoms[stride l])[c].
template <int Size> inline void load(const double *records, const int *atoms, int stride, Pack out[Size])
{
  static_assert(LANES == 4, "IceSimd::transpose takes four rows");
  const double *r0 = records + (size_t) Size * atoms[0], *r1 = records + (size_t) Size * atoms[stride];
  const double *r2 = records + (size_t) Size * atoms[2 * stride], *r3 = records + (size_t) Size * atoms[3 * stride];
  for (int c = 0; c < Size; c += LANES) IceSimd::transpose(r0 + c, r1 + c, r2 + c, r3 + c, out + c);
}

}  // namespace IceRecords
}  // namespace LAMMPS_NS

#endif
