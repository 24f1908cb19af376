#include "numeric/branchless.h"

#include <gtest/gtest.h>

namespace nefbm {

TEST(Branchless, SelectsExactlyOneOperandByAnUnsignedComparison) {
  const uint64_t big = ~uint64_t{0};
  for (uint32_t a : {0u, 1u, 0xffffffffu, 0x80000000u, 12345u})
    for (uint32_t b : {0u, 7u, 0xffffffffu}) {
      EXPECT_EQ(select_if_below(1, 2, a, b), a);
      EXPECT_EQ(select_if_below(2, 2, a, b), b);
      EXPECT_EQ(select_if_below(3, 2, a, b), b);
      EXPECT_EQ(select_if_below(0, big, a, b), a);   // unsigned: 2^64 - 1 is the largest
      EXPECT_EQ(select_if_below(big, 0, a, b), b);
      EXPECT_EQ(select_if_below(big - 1, big, a, b), a);
      EXPECT_EQ(select_if_below(uint64_t{1} << 63, 1, a, b), b);  // not a signed comparison
    }
}

}  // namespace nefbm
