#pragma once
// The first two dimensions of the base-2 Sobol sequence as 32-bit fractions
// (x / 2^32), and Owen's nested uniform scramble done by a hash (Burley,
// "Practical Hash-based Owen Scrambling", JCGT 2020). These two dimensions
// are all a padded sampler needs: every 2D pair of a path gets its own
// independently scrambled copy of them. Any aligned block of 2^m indices,
// [k 2^m, (k + 1) 2^m), is a (0, m, 2)-net in base 2: each elementary interval
// of area 2^-m holds exactly one point. A scramble keeps that.

#include <cstdint>

namespace nefbm {

inline uint32_t reverse_bits(uint32_t v) {
  v = ((v >> 1) & 0x55555555u) | ((v & 0x55555555u) << 1);
  v = ((v >> 2) & 0x33333333u) | ((v & 0x33333333u) << 2);
  v = ((v >> 4) & 0x0f0f0f0fu) | ((v & 0x0f0f0f0fu) << 4);
  v = ((v >> 8) & 0x00ff00ffu) | ((v & 0x00ff00ffu) << 8);
  return (v >> 16) | (v << 16);
}

// Dimension 0: van der Corput, the index's bits mirrored about the point.
inline uint32_t sobol_dim0(uint32_t index) { return reverse_bits(index); }

// Dimension 1 (primitive polynomial x + 1): the generator matrix is Pascal's
// triangle mod 2, column k being v_k with v_0 = 2^31, v_k = v_{k-1} ^ (v_{k-1} >> 1).
inline uint32_t sobol_dim1(uint32_t index) {
  uint32_t x = 0;
  for (uint32_t v = 0x80000000u; index != 0; index >>= 1, v ^= v >> 1)
    if (index & 1u) x ^= v;
  return x;
}

// A bijection of 32-bit words in which each bit is flipped by a function of
// the seed and of the bits above it only (Owen's nested scramble, digits read
// from the most significant). On a Sobol coordinate it is an Owen scramble;
// on a sample index it is a shuffle that maps the first 2^m indices onto one
// aligned block of 2^m, so a shuffled pixel's first 2^m samples still form a
// net. In the mirrored word the dependence runs from low bits to high, which
// adding the seed and xoring with multiples by even constants (Burley's
// Laine-Karras style hash) give.
inline uint32_t owen_scramble(uint32_t v, uint32_t seed) {
  v = reverse_bits(v);
  v += seed;
  v ^= v * 0x6c50b47cu;
  v ^= v * 0xb82f1e52u;
  v ^= v * 0xc7afe638u;
  v ^= v * 0x8d22f6e6u;
  return reverse_bits(v);
}

}  // namespace nefbm
