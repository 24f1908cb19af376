#include "numeric/sobol.h"

#include <algorithm>

#include <gtest/gtest.h>

#include "numeric/random.h"
#include "support/net_check.h"

namespace nefbm {

namespace {

std::vector<std::array<uint32_t, 2>> block(uint32_t first, int m, uint32_t shuffle, uint32_t s0, uint32_t s1,
                                           bool scrambled) {
  std::vector<std::array<uint32_t, 2>> pts;
  for (uint32_t k = 0; k < (1u << m); ++k) {
    const uint32_t i = scrambled ? owen_scramble(first + k, shuffle) : first + k;
    const uint32_t x = sobol_dim0(i), y = sobol_dim1(i);
    pts.push_back(scrambled ? std::array<uint32_t, 2>{owen_scramble(x, s0), owen_scramble(y, s1)}
                            : std::array<uint32_t, 2>{x, y});
  }
  return pts;
}

}  // namespace

TEST(Sobol, FirstDimensionsAgainstTheirDefinition) {
  // Dimension 1's generator matrix is Pascal's triangle mod 2: bit 31 - r of
  // column c is C(c, r) mod 2, i.e. set when r is a subset of c's bits.
  for (uint32_t c = 0; c < 32; ++c) {
    uint32_t expected = 0;
    for (uint32_t r = 0; r <= c; ++r)
      if ((r & c) == r) expected |= 0x80000000u >> r;
    EXPECT_EQ(sobol_dim1(1u << c), expected) << c;
    EXPECT_EQ(sobol_dim0(1u << c), 0x80000000u >> c) << c;
  }
  EXPECT_EQ(sobol_dim1(3), 0x80000000u ^ 0xc0000000u);  // the columns of set bits xored
  EXPECT_EQ(reverse_bits(0x00000001u), 0x80000000u);
  EXPECT_EQ(reverse_bits(0x12345678u), 0x1e6a2c48u);
  // Two words at once: each mirrored, and the halves swapped.
  EXPECT_EQ(reverse_bits(uint64_t{0x12345678u} << 32 | 0x00000001u), uint64_t{0x80000000u} << 32 | 0x1e6a2c48u);
}

TEST(Sobol, MirrorsAgainstABitByBitMirror) {
  Rng rng(3);
  for (int n = 0; n < 1000; ++n) {
    const uint64_t v = rng.next();
    uint64_t mirrored = 0;
    for (int b = 0; b < 64; ++b) mirrored |= (v >> b & 1) << (63 - b);
    ASSERT_EQ(reverse_bits(v), mirrored) << std::hex << v;
    ASSERT_EQ(reverse_bits(static_cast<uint32_t>(v)), mirrored >> 32) << std::hex << v;
  }
}

TEST(Sobol, AlignedBlocksAreNetsScrambledOrNot) {
  for (int m = 0; m <= 10; ++m)
    for (uint32_t k : {0u, 1u, 5u}) {
      EXPECT_EQ(test::net_defect(block(k << m, m, 0, 0, 0, false), m), "") << "m " << m << " block " << k;
      for (uint32_t seed : {1u, 0x9e3779b9u, 0xdeadbeefu})
        EXPECT_EQ(test::net_defect(block(k << m, m, seed, seed * 3u + 7u, seed ^ 0x5bd1e995u, true), m), "")
            << "m " << m << " block " << k << " seed " << seed;
    }
  // A block that is not aligned is not a net: the test can fail.
  EXPECT_NE(test::net_defect(block(3, 4, 0, 0, 0, false), 4), "");
}

TEST(Sobol, ScrambleIsABijectionThatDependsOnItsSeed) {
  // Owen's structure: bit j of the result depends only on bits j and above.
  for (uint32_t seed : {0u, 17u, 0xabcdef01u}) {
    std::vector<bool> seen(1u << 16, false);
    for (uint32_t v = 0; v < (1u << 16); ++v) {
      const uint32_t s = owen_scramble(v << 16, seed) >> 16;  // the top 16 bits map among themselves
      ASSERT_FALSE(seen[s]) << v;
      seen[s] = true;
      EXPECT_EQ(owen_scramble((v << 16) | 0x1234u, seed) >> 16, s);
    }
  }
  int same = 0;
  for (uint32_t v = 0; v < 1000; ++v) same += owen_scramble(v * 2654435761u, 1) == owen_scramble(v * 2654435761u, 2);
  EXPECT_LT(same, 5);
}

namespace {

// Sobol's pair at the shuffled index of first + k, then at its joint_index
// (or, for `padded`, at an index shuffled independently), each coordinate
// scrambled by its own seed.
std::vector<std::array<uint32_t, 4>> joint_block(uint32_t first, int m, uint32_t seed, bool padded) {
  std::vector<std::array<uint32_t, 4>> pts;
  for (uint32_t k = 0; k < (1u << m); ++k) {
    const uint32_t i = owen_scramble(first + k, seed);
    const uint32_t j = padded ? owen_scramble(first + k, seed * 5u + 1u) : joint_index(i);
    pts.push_back({owen_scramble(sobol_dim0(i), seed + 1u), owen_scramble(sobol_dim1(i), seed + 2u),
                   owen_scramble(sobol_dim0(j), seed + 3u), owen_scramble(sobol_dim1(j), seed + 4u)});
  }
  return pts;
}

}  // namespace

TEST(Sobol, JointIndexIsALinearNestedBijection) {
  // Bit r of the result depends on bits r and above only, bit r itself
  // passing through: the top 16 bits map among themselves, whatever the low.
  std::vector<bool> seen(1u << 16, false);
  for (uint32_t v = 0; v < (1u << 16); ++v) {
    const uint32_t t = joint_index(v << 16) >> 16;
    ASSERT_FALSE(seen[t]) << v;
    seen[t] = true;
    EXPECT_EQ(joint_index((v << 16) | 0xbeefu) >> 16, t);
  }
  for (uint32_t k = 0; k < 32; ++k) EXPECT_EQ(joint_index(1u << k) >> k, 1u) << k;
  for (uint32_t a : {3u, 0x12345678u, 0xfedcba98u})
    for (uint32_t b : {5u, 0x0f0f0f0fu, 0x80000001u}) EXPECT_EQ(joint_index(a ^ b), joint_index(a) ^ joint_index(b));
  // Neither the identity nor Pascal's matrix (which would swap the pair).
  int identity = 0, pascal = 0;
  for (uint32_t v = 0; v < 1024; ++v) identity += joint_index(v) == v, pascal += joint_index(v) == sobol_dim1_mirrored(v);
  EXPECT_LT(identity, 1024);
  EXPECT_LT(pascal, 1024);
}

TEST(Sobol, TheTabulatedLinearMapsAreTheMapsTheyTabulate) {
  // joint_index against its columns xored bit by bit, and a pair's words at
  // a mirrored or a joint index against the mirror and the shifts.
  const auto joint_by_bits = [](uint32_t v) {
    uint32_t r = 0;
    for (int b = 0; b < 32; ++b)
      if (v >> b & 1) r ^= detail::joint_column(b);
    return r;
  };
  Rng rng(17);
  for (int n = 0; n < 20000; ++n) {
    const uint32_t v = n < 32 ? 1u << n : static_cast<uint32_t>(rng.next());
    ASSERT_EQ(joint_index(v), joint_by_bits(v)) << std::hex << v;
    ASSERT_EQ(kSobolPairAtMirroredIndex(v), sobol_pair_mirrored(reverse_bits(v))) << std::hex << v;
    ASSERT_EQ(kSobolPairAtJointIndex(v), sobol_pair_mirrored(joint_index(v))) << std::hex << v;
  }
}

TEST(Sobol, AJointPairOfPairsIsA4DNetWithTAtMost3) {
  for (int m = 0; m <= 10; ++m)
    for (uint32_t k : {0u, 3u})
      for (uint32_t seed : {1u, 0x9e3779b9u}) {
        const auto pts = joint_block(k << m, m, seed, false);
        EXPECT_EQ(test::net_defect(pts, m, std::min(m, 3)), "") << "m " << m << " block " << k << " seed " << seed;
        std::vector<std::array<uint32_t, 2>> second;
        for (const auto& p : pts) second.push_back({p[2], p[3]});
        EXPECT_EQ(test::net_defect(second, m), "") << "m " << m;
      }
  // Padded pairs are no such net: the test can fail.
  EXPECT_NE(test::net_defect(joint_block(0, 10, 1u, true), 10, 3), "");
}

}  // namespace nefbm
