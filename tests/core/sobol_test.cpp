#include "numeric/sobol.h"

#include <gtest/gtest.h>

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

}  // namespace nefbm
