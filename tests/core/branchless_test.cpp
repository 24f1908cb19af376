#include "numeric/branchless.h"

#include <bit>
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace nefbm {

TEST(Branchless, SelectsExactlyOneOperandBitForBit) {
  const double values[] = {0.0, -0.0, 1.0, -1.5, 5e-324, std::numeric_limits<double>::infinity(),
                           std::numeric_limits<double>::quiet_NaN(), 0x1.fffffffffffffp+1023};
  for (double a : values)
    for (double b : values) {
      EXPECT_EQ(std::bit_cast<uint64_t>(select_bits(true, a, b)), std::bit_cast<uint64_t>(a));
      EXPECT_EQ(std::bit_cast<uint64_t>(select_bits(false, a, b)), std::bit_cast<uint64_t>(b));
    }
  for (uint32_t a : {0u, 1u, 0xffffffffu, 0x80000000u, 12345u})
    for (uint32_t b : {0u, 7u, 0xffffffffu}) {
      EXPECT_EQ(select_bits(true, a, b), a);
      EXPECT_EQ(select_bits(false, a, b), b);
    }
}

}  // namespace nefbm
