#include "reports/contact_sheet.h"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "image/exr_file.h"
#include "image/png_file.h"
#include "support/temp_files.h"

namespace nefbm {

namespace {

Image constant(int w, int h, float r, float g, float b) {
  Image img(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) img.at(x, y)[0] = r, img.at(x, y)[1] = g, img.at(x, y)[2] = b;
  return img;
}

// A horizontal ramp, so scaling has something to average.
Image ramp(int w, int h) {
  Image img(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (float& v : img.at(x, y)) v = static_cast<float>(x) / w;
  return img;
}

ContactSheetLayout small_layout(int columns) {
  ContactSheetLayout l;
  l.columns = columns;
  l.cell_width = 96;
  l.cell_height = 64;
  l.label_height = 22;
  l.gap = 4;
  return l;
}

// The label strip of cell (col, row): its pixels' brightest value and how
// many differ from the strip's own colour.
struct StripStats {
  float max = 0;
  int differing = 0;
  int rightmost = -1;  // x of the rightmost differing pixel, relative to the cell
};

StripStats strip_stats(const Image& sheet, const ContactSheetLayout& l, int col, int row) {
  const int x0 = l.gap + col * (l.cell_width + l.gap), y0 = l.gap + row * (l.cell_height + l.label_height + l.gap) + l.cell_height;
  const float strip = sheet.at(x0, y0)[0];  // a corner: never text
  StripStats s;
  for (int y = y0; y < y0 + l.label_height; ++y)
    for (int x = x0; x < x0 + l.cell_width; ++x) {
      s.max = std::max(s.max, sheet.at(x, y)[0]);
      if (sheet.at(x, y)[0] != strip) ++s.differing, s.rightmost = std::max(s.rightmost, x - x0);
    }
  return s;
}

}  // namespace

TEST(ContactSheet, SevenImagesInThreeColumns) {
  const ContactSheetLayout l = small_layout(3);
  std::vector<LabelledImage> cells;
  for (int i = 0; i < 7; ++i) cells.push_back({"090" + std::to_string(i) + " Paint", ramp(40 + 10 * i, 30 + 7 * i)});
  const Image sheet = contact_sheet(cells, l);
  EXPECT_EQ(sheet.width, 4 + 3 * (96 + 4));
  EXPECT_EQ(sheet.height, 4 + 3 * (64 + 22 + 4));
  for (int i = 0; i < 7; ++i) {
    const StripStats s = strip_stats(sheet, l, i % 3, i / 3);
    EXPECT_GT(s.differing, 30) << i;  // text was drawn
    EXPECT_GT(s.max, 1.0f) << i;      // bright: white after the tone curve
  }
  // The two empty cells of the last row are background only.
  const float bg = sheet.at(0, 0)[0];
  for (int col : {1, 2})
    for (int y = 4 + 2 * 90; y < sheet.height; ++y)
      for (int x = 4 + col * 100; x < 4 + col * 100 + 96; ++x) ASSERT_EQ(sheet.at(x, y)[0], bg) << x << "," << y;
  for (float v : sheet.rgb) ASSERT_TRUE(std::isfinite(v));
}

TEST(ContactSheet, OneImageMakesAOneCellSheet) {
  const ContactSheetLayout l = small_layout(4);
  const Image sheet = contact_sheet({{"0221 Red Dirt", ramp(32, 32)}}, l);
  EXPECT_EQ(sheet.width, 4 + 96 + 4);
  EXPECT_EQ(sheet.height, 4 + 64 + 22 + 4);
}

TEST(ContactSheet, AConstantImageKeepsItsColourWhenShrunkOrEnlarged) {
  const ContactSheetLayout l = small_layout(2);
  const Image sheet =
      contact_sheet({{"big", constant(300, 100, 0.2f, 0.4f, 0.6f)}, {"small", constant(5, 7, 3.0f, 0.0f, 0.125f)}}, l);
  // Cell 0: 300 x 100 fits as 96 x 32, centred vertically.
  for (int y = 4 + 16; y < 4 + 16 + 32; ++y)
    for (int x = 4; x < 4 + 96; ++x) {
      ASSERT_EQ(sheet.at(x, y)[0], 0.2f) << x << "," << y;
      ASSERT_EQ(sheet.at(x, y)[1], 0.4f);
      ASSERT_EQ(sheet.at(x, y)[2], 0.6f);
    }
  EXPECT_NE(sheet.at(50, 4 + 8)[0], 0.2f);  // letterbox above it
  // Cell 1: 5 x 7 fits as 46 x 64.
  const int x0 = 4 + 100 + (96 - 46) / 2;
  for (int y = 4; y < 4 + 64; ++y)
    for (int x = x0; x < x0 + 46; ++x) {
      ASSERT_EQ(sheet.at(x, y)[0], 3.0f) << x << "," << y;
      ASSERT_EQ(sheet.at(x, y)[1], 0.0f);
      ASSERT_EQ(sheet.at(x, y)[2], 0.125f);
    }
}

TEST(ContactSheet, ShrinkingAveragesAndDropsNonFiniteValues) {
  ContactSheetLayout l = small_layout(1);
  l.cell_width = l.cell_height = 2;
  Image img = constant(4, 4, 1, 1, 1);
  img.at(0, 0)[0] = 5;  // the top-left 2 x 2 box averages to 2
  img.at(3, 3)[1] = std::nanf("");
  const Image sheet = contact_sheet({{"", img}}, l);
  EXPECT_FLOAT_EQ(sheet.at(4, 4)[0], 2.0f);
  EXPECT_FLOAT_EQ(sheet.at(5, 5)[1], 0.75f);
}

TEST(ContactSheet, LongAndUtf8LabelsFitTheirCell) {
  const ContactSheetLayout l = small_layout(3);
  const Image sheet = contact_sheet({{std::string(200, 'W'), ramp(8, 8)},
                                     {"0901 Glänzende Lackierung – θ ✓", ramp(8, 8)},
                                     {"bad \xFF\xFE bytes\n", ramp(8, 8)}},
                                    l);
  const StripStats long_label = strip_stats(sheet, l, 0, 0);
  EXPECT_GT(long_label.rightmost, 96 * 3 / 4);  // truncated to fill the cell, not beyond it
  EXPECT_LT(long_label.rightmost, 96 - 4);
  EXPECT_GT(strip_stats(sheet, l, 1, 0).differing, 30);
  EXPECT_GT(strip_stats(sheet, l, 2, 0).differing, 30);
  EXPECT_EQ(strip_stats(contact_sheet({{"", ramp(8, 8)}}, l), l, 0, 0).differing, 0);
}

TEST(ContactSheet, WritesReadablePngAndExrDeterministically) {
  test::TempDir dir("contact_sheet");
  const ContactSheetLayout l = small_layout(2);
  const std::vector<LabelledImage> cells{{"0901 Gloss Paint on Metal", ramp(64, 48)},
                                         {"0221 Red Dirt", constant(48, 64, 0.18f, 0.05f, 0.02f)},
                                         {"0101 Fresh Asphalt", ramp(20, 20)}};
  const std::string png = dir.path + "/sheet.png", exr = dir.path + "/sheet.exr";
  write_contact_sheet(png, exr, cells, l);
  const Image sheet = contact_sheet(cells, l);
  const Image from_exr = read_exr_rgb(exr);
  EXPECT_EQ(from_exr.width, sheet.width);
  EXPECT_EQ(from_exr.height, sheet.height);
  EXPECT_EQ(from_exr.rgb, sheet.rgb);
  EXPECT_EQ(read_exr_attribute(exr, "nefbm.contact_sheet.labels"),
            "0901 Gloss Paint on Metal\n0221 Red Dirt\n0101 Fresh Asphalt\n");
  const Image from_png = read_png(png, false);
  ASSERT_EQ(from_png.width, sheet.width);
  ASSERT_EQ(from_png.height, sheet.height);
  // In the PNG the strip is dark grey (sRGB 40) and the text reaches white.
  const int strip_y = 4 + 64;
  EXPECT_EQ(std::lround(255 * from_png.at(4, strip_y)[0]), 40);
  float brightest = 0;
  for (int y = strip_y; y < strip_y + 22; ++y)
    for (int x = 4; x < 100; ++x) brightest = std::max(brightest, from_png.at(x, y)[0]);
  EXPECT_GE(std::lround(255 * brightest), 254);

  const std::string png_bytes = test::read_bytes(png), exr_bytes = test::read_bytes(exr);
  write_contact_sheet(png, exr, cells, l);
  EXPECT_EQ(test::read_bytes(png), png_bytes);
  EXPECT_EQ(test::read_bytes(exr), exr_bytes);
}

TEST(ContactSheet, RefusesNothingToShowAndBadLayouts) {
  EXPECT_THROW(contact_sheet({}, small_layout(2)), std::invalid_argument);
  EXPECT_THROW(contact_sheet({{"empty", Image()}}, small_layout(2)), std::invalid_argument);
  EXPECT_THROW(contact_sheet({{"x", ramp(4, 4)}}, small_layout(0)), std::invalid_argument);
  ContactSheetLayout l = small_layout(1);
  l.exposure = 0;
  EXPECT_THROW(contact_sheet({{"x", ramp(4, 4)}}, l), std::invalid_argument);
}

}  // namespace nefbm
