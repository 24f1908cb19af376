#include "reports/polyline.h"

#include <gtest/gtest.h>

namespace nefbm {

TEST(Polyline, ClipsASegmentToTheRectangle) {
  const Rect r{0, 0, 10, 10};
  const auto inside = clip({2, 3}, {4, 5}, r);
  ASSERT_TRUE(inside);
  EXPECT_DOUBLE_EQ(inside->first.x, 2);
  EXPECT_DOUBLE_EQ(inside->second.y, 5);
  const auto across = clip({-10, 5}, {20, 5}, r);
  ASSERT_TRUE(across);
  EXPECT_DOUBLE_EQ(across->first.x, 0);
  EXPECT_DOUBLE_EQ(across->second.x, 10);
  EXPECT_FALSE(clip({-5, -5}, {-1, 20}, r));
  EXPECT_FALSE(clip({11, 0}, {11, 10}, r));  // parallel to an edge, outside
}

TEST(Polyline, SimplifyKeepsCornersAndEndsOnly) {
  const std::vector<Point> line{{0, 0}, {1, 0.01}, {2, 0}, {3, 0.02}, {4, 0}, {4, 4}};
  const std::vector<Point> kept = simplify(line, 0.25);
  ASSERT_EQ(kept.size(), 3u);
  EXPECT_DOUBLE_EQ(kept[1].x, 4);
  EXPECT_DOUBLE_EQ(kept[1].y, 0);
  EXPECT_EQ(simplify(line, 0.0).size(), line.size());
  EXPECT_EQ(simplify({{0, 0}, {1, 1}}, 1.0).size(), 2u);
}

}  // namespace nefbm
