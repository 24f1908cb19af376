#pragma once
// Selections without a branch, for conditions on random numbers: a branch
// predictor cannot learn a coin flip, and each miss costs 15-20 cycles. The
// compiler turns a plain `c ? a : b` into a branch when it judges one cheaper,
// as it did in the samplers' hot paths; these masks leave it no branch to take.

#include <bit>
#include <cstdint>

namespace nefbm {

inline uint32_t select_bits(bool c, uint32_t a, uint32_t b) {
  const uint32_t m = 0u - static_cast<uint32_t>(c);
  return (a & m) | (b & ~m);
}

// Exactly a or b, bit for bit.
inline double select_bits(bool c, double a, double b) {
  const uint64_t m = uint64_t{0} - static_cast<uint64_t>(c);
  return std::bit_cast<double>((std::bit_cast<uint64_t>(a) & m) | (std::bit_cast<uint64_t>(b) & ~m));
}

// -x when c, else x: the sign bit flipped, exactly as multiplying by -1.
inline double negate_if(bool c, double x) {
  return std::bit_cast<double>(std::bit_cast<uint64_t>(x) ^ (static_cast<uint64_t>(c) << 63));
}

template <class T>
const T* select_bits(bool c, const T* a, const T* b) {
  const uintptr_t m = uintptr_t{0} - static_cast<uintptr_t>(c);
  return reinterpret_cast<const T*>((reinterpret_cast<uintptr_t>(a) & m) | (reinterpret_cast<uintptr_t>(b) & ~m));
}

}  // namespace nefbm
