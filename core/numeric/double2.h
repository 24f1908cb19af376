#pragma once
// Two doubles in one SSE2 register, through the GCC and Clang vector
// extension: lane-wise IEEE arithmetic, so each lane holds the bits of the
// same scalar expression. For the samplers' hot paths, where the compiler
// does not pair the sine's series with the cosine's, or x with y, by itself.
//
// A rotation by angle a is the pair (cos a, sin a), lane 0 and lane 1; the
// rotation a + b is a * splat(cos b) + perp(a) * splat(sin b), lane 0
// cos a cos b - sin a sin b and lane 1 sin a cos b + cos a sin b.

#include <cstdint>

namespace nefbm {

typedef double Double2 __attribute__((vector_size(16)));

inline Double2 splat(double x) { return Double2{x, x}; }

// (x, y) turned by 90 degrees, (-y, x): a swap and a sign, no arithmetic.
inline Double2 perp(Double2 v) {
  typedef int64_t Bits2 __attribute__((vector_size(16)));
  const Double2 swapped = __builtin_shufflevector(v, v, 1, 0);
  return reinterpret_cast<Double2>(reinterpret_cast<Bits2>(swapped) ^ Bits2{INT64_MIN, 0});
}

}  // namespace nefbm
