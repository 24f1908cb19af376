#pragma once
// Two doubles in one SSE2 register, through the GCC and Clang vector
// extension: lane-wise IEEE arithmetic, so each lane holds the bits of the
// same scalar expression. For the samplers' hot paths, where the compiler
// does not pair the sine's series with the cosine's, or x with y, by itself.
//
// A rotation by angle a is the pair (cos a, sin a), lane 0 and lane 1; the
// rotation a + b is a * splat(cos b) + swapped(a) * signed_sin(sin b), lane 0
// cos a cos b - sin a sin b and lane 1 sin a cos b + cos a sin b: the sign
// is in the constant, so a turn costs no sign flip of its own.

namespace nefbm {

typedef double Double2 __attribute__((vector_size(16)));

inline Double2 splat(double x) { return Double2{x, x}; }

// (x, y) as (y, x).
inline Double2 swapped(Double2 v) { return __builtin_shufflevector(v, v, 1, 0); }

// (-sin b, sin b): what swapped(a) is multiplied by to turn a by b.
inline Double2 signed_sin(double sin_b) { return Double2{-sin_b, sin_b}; }

}  // namespace nefbm
