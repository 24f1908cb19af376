#include "tables/resolution.h"

#include <gtest/gtest.h>

namespace nefbm {

TEST(Resolution, ParsesAndPrints) {
  const auto r = parse_resolution("40x40x80");
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(r->m, 40);
  EXPECT_EQ(r->r, 80);
  EXPECT_EQ(r->str(), "40x40x80");
  EXPECT_EQ(r->cells(), 128000u);
  EXPECT_TRUE(parse_resolution("1X2x3").has_value());
  EXPECT_TRUE(parse_resolution("4096x1x1").has_value());  // kMaxResolutionExtent
  EXPECT_FALSE(parse_resolution("4097x1x1").has_value());
  for (const char* bad : {"", "40x40", "40x40x80x1", "0x4x4", "-1x4x4", "4x4x4 ", "axbxc", "40x40x5000", "4.5x4x4"})
    EXPECT_FALSE(parse_resolution(bad).has_value()) << bad;
}

}  // namespace nefbm
