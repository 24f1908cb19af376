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

// The bits of each byte mirrored, then the bytes' order reversed.
constexpr uint32_t reverse_bits(uint32_t v) {
  v = ((v >> 1) & 0x55555555u) | ((v & 0x55555555u) << 1);
  v = ((v >> 2) & 0x33333333u) | ((v & 0x33333333u) << 2);
  v = ((v >> 4) & 0x0f0f0f0fu) | ((v & 0x0f0f0f0fu) << 4);
  return __builtin_bswap32(v);
}

// Both words of v mirrored in one pass: the low word's mirror in the high
// half, the high word's in the low half (a sampler pair's x and y; with the
// kept group index, sobol's samples per second 1.027x Cornell, 1.025x vases).
// Each step swaps neighbouring bits, pairs, then nibbles by one mask (a
// delta swap: t marks where the two sides differ), then the bytes reverse;
// two masks a step before (measured only together with the replicates' mask
// and SobolSampler::get2d_fine: sobol's samples per second 1.010x on vases).
inline uint64_t reverse_bits(uint64_t v) {
  uint64_t t = (v ^ (v >> 1)) & 0x5555555555555555ull;
  v ^= t | (t << 1);
  t = (v ^ (v >> 2)) & 0x3333333333333333ull;
  v ^= t | (t << 2);
  t = (v ^ (v >> 4)) & 0x0f0f0f0f0f0f0f0full;
  v ^= t | (t << 4);
  return __builtin_bswap64(v);
}

// Dimension 0: van der Corput, the index's bits mirrored about the point.
inline uint32_t sobol_dim0(uint32_t index) { return reverse_bits(index); }

// Dimension 1 (primitive polynomial x + 1): the generator matrix is Pascal's
// triangle mod 2, column k being v_k with v_0 = 2^31, v_k = v_{k-1} ^ (v_{k-1} >> 1):
// digit r (bit 31 - r) is the parity of the index's bits k with C(k, r) odd,
// that is k a superset of r's bits. sobol_dim1_mirrored gives those parities
// at bit r, by the five butterfly steps of a superset sum over GF(2).
constexpr uint32_t sobol_dim1_mirrored(uint32_t index) {
  index ^= (index >> 1) & 0x55555555u;
  index ^= (index >> 2) & 0x33333333u;
  index ^= (index >> 4) & 0x0f0f0f0fu;
  index ^= (index >> 8) & 0x00ff00ffu;
  index ^= (index >> 16) & 0x0000ffffu;
  return index;
}
inline uint32_t sobol_dim1(uint32_t index) { return reverse_bits(sobol_dim1_mirrored(index)); }

// A bijection of 32-bit words in which each bit is flipped by a function of
// the seed and of the bits above it only (Owen's nested scramble, digits read
// from the most significant). On a Sobol coordinate it is an Owen scramble;
// on a sample index it is a shuffle that maps the first 2^m indices onto one
// aligned block of 2^m, so a shuffled pixel's first 2^m samples still form a
// net. In the mirrored word the dependence runs from low bits to high, which
// adding the seed and xoring with multiples by even constants (Burley's
// Laine-Karras style hash) give: laine_karras acts on the mirrored word.
inline uint32_t laine_karras(uint32_t mirrored, uint32_t seed) {
  mirrored += seed;
  mirrored ^= mirrored * 0x6c50b47cu;
  mirrored ^= mirrored * 0xb82f1e52u;
  mirrored ^= mirrored * 0xc7afe638u;
  mirrored ^= mirrored * 0x8d22f6e6u;
  return mirrored;
}
inline uint32_t owen_scramble(uint32_t v, uint32_t seed) { return reverse_bits(laine_karras(reverse_bits(v), seed)); }

// A linear map of 32-bit words over GF(2) as four tables, its value at each
// byte value in each byte position: the map of a word is the xor of its four
// bytes' entries (four loads where a chain of shifts and masks would be
// longer). Built from the map's columns, column(b) the image of bit b; an
// image may be wider than 32 bits (Word), two maps of one word side by side.
template <class Word>
struct LinearMap {
  template <class Column>
  constexpr explicit LinearMap(Column column) {
    for (int byte = 0; byte < 4; ++byte)
      for (uint32_t v = 0; v < 256; ++v)
        for (int k = 0; k < 8; ++k)
          if (v >> k & 1) t[byte][v] ^= column(8 * byte + k);
  }
  constexpr Word operator()(uint32_t i) const {
    return t[0][i & 0xff] ^ t[1][(i >> 8) & 0xff] ^ t[2][(i >> 16) & 0xff] ^ t[3][i >> 24];
  }
  Word t[4][256] = {};
};

// A linear nested bijection of sample indices, for two 2D pairs that are one
// 4D integral (the camera jitter and the first light point; a material's two
// pairs: sampling/path_sampler.h). Bit r of joint_index(i) is bit r of i
// xored with a parity of i's bits above r, so it maps each aligned block of
// 2^m indices onto an aligned block: the second pair, Sobol's pair at
// joint_index(i), is still a (0, m, 2)-net. Where padded pairs would pair
// the two nets at random, the four coordinates (Sobol's pair at i, then at
// joint_index(i)) form a digital (t, m, 4)-net: its generator matrices are
// (I, P, T, P T), P Pascal's and T this map, and an Owen scramble of each
// coordinate keeps t. Pascal's own T would make the second pair the first
// one swapped (P P = I). The columns T(2^k) were chosen greedily, k = 0, 1,
// ..., each the candidate (every one for k < 8, 192 random ones above) whose
// 4D net of 2^(k+1) points has the smallest t: t <= 3 for every m <= 13 (a
// 4D Sobol net's t is 3 too), growing to 5 at m = 22. Columns 22 to 31 are
// the identity's.
namespace detail {
inline constexpr uint32_t kJointColumns[22] = {
    0x1,    0x2,    0x5,    0xb,    0x10,    0x21,    0x43,     0xfe,     0x101,    0x31f,    0x6a8,
    0x955,  0x15c6, 0x3add, 0x7a5a, 0x8ec8, 0x19dd5, 0x2ea3e, 0x7e260, 0xc4765, 0x17f948, 0x3ffa57};
constexpr uint32_t joint_column(int bit) { return bit < 22 ? kJointColumns[bit] : 1u << bit; }
}  // namespace detail

// The two words a pair's scrambles act on at an index: Sobol's dimension 1
// mirrored in the high half, the index itself (dimension 0 mirrored) in the
// low. A padded pair's shuffle makes its index mirrored, and a group's
// second pair has the first's index to map by joint_index: the pair's words
// are a linear map of either, so a table each gives them at once rather
// than after the index's mirror or joint_index and dimension 1's shifts
// (sampling/path_sampler.h).
constexpr uint64_t sobol_pair_mirrored(uint32_t index) {
  return static_cast<uint64_t>(sobol_dim1_mirrored(index)) << 32 | index;
}
inline constexpr LinearMap<uint64_t> kSobolPairAtMirroredIndex([](int bit) { return sobol_pair_mirrored(1u << (31 - bit)); });
inline constexpr LinearMap<uint64_t> kSobolPairAtJointIndex([](int bit) { return sobol_pair_mirrored(detail::joint_column(bit)); });

inline uint32_t joint_index(uint32_t i) { return static_cast<uint32_t>(kSobolPairAtJointIndex(i)); }

}  // namespace nefbm
