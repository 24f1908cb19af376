#pragma once
// A selection without a branch, for conditions on random numbers: a branch
// predictor cannot learn a coin flip, and each miss costs 15-20 cycles. The
// compiler turns a plain `c ? a : b` into a branch when it judges one cheaper,
// as it did in the samplers' hot paths, hints of a coin flip notwithstanding
// (__builtin_expect_with_probability). On x86-64 the comparison and a
// conditional move are written out (two instructions, where a mask of the
// comparison's result took seven); elsewhere the mask.

#include <cstdint>

namespace nefbm {

// a when x < y, else b.
inline uint32_t select_if_below(uint64_t x, uint64_t y, uint32_t a, uint32_t b) {
#if defined(__x86_64__)
  __asm__("cmpq %[y], %[x]\n\tcmovbl %[a], %[b]" : [b] "+r"(b) : [x] "r"(x), [y] "r"(y), [a] "r"(a) : "cc");
  return b;
#else
  const uint32_t m = 0u - static_cast<uint32_t>(x < y);
  return (a & m) | (b & ~m);
#endif
}

}  // namespace nefbm
