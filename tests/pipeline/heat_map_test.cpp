#include "reports/heat_map.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "image/png_file.h"
#include "support/temp_files.h"

namespace nefbm {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

TEST(HeatMap, WritesAColourMappedPngWithItsBar) {
  test::TempDir dir("heat_map");
  HeatMap h;
  h.title = "a map";
  h.value_label = "value (1/sr)";
  h.columns = 4;
  h.rows = 3;
  h.values = {1, 10, 100, 1000, kNaN, 0, -1, 5, 2, 3, kInf, 1000};
  h.scale = Scale::log10;
  h.cell_pixels = 10;
  h.disc = true;
  h.marks = {{3.5, 2.5, "here"}};
  const std::string path = dir.path + "/h.png";
  write_heat_map_png(path, h);
  const Image img = read_png(path, false);
  EXPECT_GT(img.width, 40 + 40);  // the map and its bar
  EXPECT_GT(img.height, 30);
  const int top = 40, left = 14;
  auto code = [&](int x, int y, int c) { return std::lround(255 * img.at(x, y)[c]); };
  // Cell (0, 0) holds the minimum (viridis purple), cell (3, 0) the maximum (yellow).
  EXPECT_EQ(code(left + 5, top + 5, 0), 68);
  EXPECT_EQ(code(left + 5, top + 5, 2), 84);
  EXPECT_EQ(code(left + 35, top + 5, 0), 253);
  EXPECT_EQ(code(left + 35, top + 5, 1), 231);
  // No data (NaN, 0 and -1 on a log scale) stays white.
  for (int cx : {0, 1, 2}) EXPECT_EQ(code(left + 10 * cx + 2, top + 12, 1), 255) << cx;
  const std::string bytes = test::read_bytes(path);
  write_heat_map_png(path, h);
  EXPECT_EQ(test::read_bytes(path), bytes);  // deterministic

  h.values.pop_back();
  EXPECT_THROW(write_heat_map_png(path, h), std::invalid_argument);
}

TEST(HeatMap, FlatAndEmptyMapsAreDrawn) {
  test::TempDir dir("heat_map");
  HeatMap h;
  h.columns = h.rows = 2;
  h.values = {3, 3, 3, 3};
  write_heat_map_png(dir.path + "/flat.png", h);
  h.values.assign(4, kNaN);
  h.scale = Scale::log10;
  write_heat_map_png(dir.path + "/empty.png", h);
  EXPECT_GT(read_png(dir.path + "/flat.png", false).width, 2);
  EXPECT_GT(read_png(dir.path + "/empty.png", false).width, 2);
}

}  // namespace nefbm
