#include "image/png_file.h"

#include <png.h>
#include <unistd.h>

#include <cmath>
#include <csetjmp>
#include <filesystem>
#include <fstream>
#include <limits>

#include <gtest/gtest.h>

#include "support/expect_errors.h"
#include "support/temp_files.h"
#include "util/error.h"

namespace nefbm {

namespace {
std::string temp_dir(const std::string& test) { return test::temp_dir("png", test); }
using test::files_in;
using test::read_bytes;
using test::remove_temp_dir;
using test::write_bytes;

// A PNG of any layout written with libpng: `rows` holds the packed rows as the
// format stores them (big-endian 16-bit samples, bits packed high first).
struct TestPng {
  int width, height, color_type, bit_depth;
  bool interlaced = false;
  std::vector<std::vector<png_byte>> rows;
  std::vector<png_color> palette = {};
  std::vector<png_byte> transparency = {};
};

bool write_test_png(const std::string& path, TestPng* t) {
  FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return false;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  std::vector<png_bytep> rows;
  for (auto& r : t->rows) rows.push_back(r.data());
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    std::fclose(f);
    return false;
  }
  png_init_io(png, f);
  png_set_IHDR(png, info, t->width, t->height, t->bit_depth, t->color_type,
               t->interlaced ? PNG_INTERLACE_ADAM7 : PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  if (!t->palette.empty()) png_set_PLTE(png, info, t->palette.data(), static_cast<int>(t->palette.size()));
  if (!t->transparency.empty())
    png_set_tRNS(png, info, t->transparency.data(), static_cast<int>(t->transparency.size()), nullptr);
  png_write_info(png, info);
  png_write_image(png, rows.data());
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
  return std::fclose(f) == 0;
}

std::vector<float> pixel(const Image& image, int x, int y) {
  return {image.at(x, y)[0], image.at(x, y)[1], image.at(x, y)[2]};
}

float code8(int v) { return static_cast<float>(v / 255.0); }
float code16(int v) { return static_cast<float>(v / 65535.0); }

using test::expect_input_error;
using test::expect_write_error;
}  // namespace

TEST(PngFile, SrgbTransferIsExact) {
  EXPECT_EQ(srgb8(0.0), 0);
  EXPECT_EQ(srgb8(1.0), 255);
  EXPECT_EQ(srgb8(0.5), 188);    // 1.055 * 0.5^(1/2.4) - 0.055 = 0.73536 -> 187.52
  EXPECT_EQ(srgb8(0.002), 7);    // linear segment: 12.92 * 0.002 * 255 = 6.59
  EXPECT_EQ(srgb8(-1.0), 0);     // clamped
  EXPECT_EQ(srgb8(2.0), 255);
  EXPECT_EQ(srgb8(std::nan("")), 0);
  EXPECT_DOUBLE_EQ(srgb_encode(0.18), 1.055 * std::pow(0.18, 1 / 2.4) - 0.055);
  EXPECT_NEAR(srgb_encode(0.0031308), 0.04045, 1e-6);  // the two pieces meet
  EXPECT_NEAR(1.055 * std::pow(0.0031308, 1 / 2.4) - 0.055, 0.04045, 1e-6);
  EXPECT_DOUBLE_EQ(srgb_decode(0.04), 0.04 / 12.92);
  EXPECT_DOUBLE_EQ(srgb_decode(0.5), std::pow(0.555 / 1.055, 2.4));
  for (int k = 0; k < 256; ++k) EXPECT_EQ(srgb8(srgb_decode(k / 255.0)), k) << k;  // inverse of each other
}

TEST(PngFile, ToneCurveIsAcesFitClampedToOne) {
  EXPECT_EQ(aces_tone_curve(0.0), 0.0);
  EXPECT_EQ(aces_tone_curve(-3.0), 0.0);
  EXPECT_DOUBLE_EQ(aces_tone_curve(1.0), 2.54 / 3.16);
  EXPECT_NEAR(aces_tone_curve(0.18), 0.2668, 1e-4);
  EXPECT_LT(aces_tone_curve(7.2), 1.0);
  EXPECT_EQ(aces_tone_curve(7.25), 1.0);
  EXPECT_EQ(aces_tone_curve(1e300), 1.0);
  double previous = 0.0;
  for (double x = 0.001; x < 10.0; x *= 1.01) {
    EXPECT_GE(aces_tone_curve(x), previous) << x;
    previous = aces_tone_curve(x);
  }

  EXPECT_EQ(preview_rgb8(0, 0, 0, 1.0), (std::array<uint8_t, 3>{0, 0, 0}));
  EXPECT_EQ(preview_rgb8(1, 1, 1, 8.0), (std::array<uint8_t, 3>{255, 255, 255}));  // 8 is past white
  EXPECT_EQ(preview_rgb8(1, 0.5f, 0.25f, 2.0),
            (std::array<uint8_t, 3>{srgb8(aces_tone_curve(2.0)), srgb8(aces_tone_curve(1.0)),
                                    srgb8(aces_tone_curve(0.5))}));
  EXPECT_EQ(preview_rgb8(1, 0.5f, 0.25f, 1.0)[0], 232);  // 0.8038 -> sRGB 0.9082 -> 231.6
  const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(preview_rgb8(nan, 0, 0, 1.0), (std::array<uint8_t, 3>{255, 0, 255}));
  EXPECT_EQ(preview_rgb8(0, -inf, 0, 1.0), (std::array<uint8_t, 3>{255, 0, 255}));
  EXPECT_EQ(preview_rgb8(0, 0, inf, 1.0), (std::array<uint8_t, 3>{255, 0, 255}));
}

TEST(PngFile, PreviewRoundTripsThroughReadPng) {
  const std::string dir = temp_dir("preview"), path = dir + "/preview.png";
  Image image(5, 3);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 5; ++x) {
      const auto p = image.at(x, y);
      p[0] = 0.05f * x, p[1] = 0.3f * y, p[2] = 0.01f * (x + 5 * y);
    }
  image.at(4, 2)[1] = std::numeric_limits<float>::quiet_NaN();
  image.at(0, 1)[0] = -std::numeric_limits<float>::infinity();
  image.at(3, 0)[2] = -0.5f;  // negative: black in that channel
  write_png_preview(path, image, 2.0);
  EXPECT_EQ(files_in(dir), 1);

  const Image codes = read_png(path, false), linear = read_png(path, true);
  ASSERT_EQ(codes.width, 5);
  ASSERT_EQ(codes.height, 3);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 5; ++x) {
      const auto p = image.at(x, y);
      const auto want = preview_rgb8(p[0], p[1], p[2], 2.0);
      for (int c = 0; c < 3; ++c) {
        EXPECT_EQ(codes.at(x, y)[c], code8(want[c])) << x << " " << y << " " << c;
        EXPECT_EQ(linear.at(x, y)[c], static_cast<float>(srgb_decode(want[c] / 255.0)));
      }
    }
  EXPECT_EQ(pixel(codes, 4, 2), (std::vector<float>{1, 0, 1}));  // magenta
  EXPECT_EQ(pixel(codes, 0, 1), (std::vector<float>{1, 0, 1}));
  EXPECT_EQ(codes.at(3, 0)[2], 0.0f);
  EXPECT_EQ(pixel(codes, 0, 0), (std::vector<float>{0, 0, 0}));
  remove_temp_dir(dir);
}

TEST(PngFile, ReadsEveryColourTypeAndDepth) {
  const std::string dir = temp_dir("layouts"), path = dir + "/t.png";
  const auto read = [&](TestPng t, bool srgb) {
    EXPECT_TRUE(write_test_png(path, &t));
    return read_png(path, srgb);
  };

  Image g = read({2, 1, PNG_COLOR_TYPE_GRAY, 8, false, {{0, 188}}}, false);
  EXPECT_EQ(g.rgb, (std::vector<float>{0, 0, 0, code8(188), code8(188), code8(188)}));
  g = read({2, 1, PNG_COLOR_TYPE_GRAY, 8, false, {{255, 188}}}, true);
  EXPECT_EQ(pixel(g, 0, 0), (std::vector<float>{1, 1, 1}));
  EXPECT_EQ(g.at(1, 0)[0], static_cast<float>(srgb_decode(188 / 255.0)));
  EXPECT_NEAR(g.at(1, 0)[0], 0.5, 0.003);  // 188 is the nearest code to linear 0.5

  g = read({3, 1, PNG_COLOR_TYPE_GRAY, 1, false, {{0xa0}}}, false);  // bits 1, 0, 1
  EXPECT_EQ(g.rgb, (std::vector<float>{1, 1, 1, 0, 0, 0, 1, 1, 1}));
  g = read({2, 1, PNG_COLOR_TYPE_GRAY, 16, false, {{0x80, 0x00, 0xff, 0xff}}}, false);
  EXPECT_EQ(pixel(g, 0, 0), std::vector<float>(3, code16(32768)));
  EXPECT_EQ(pixel(g, 1, 0), std::vector<float>(3, 1.0f));
  g = read({1, 1, PNG_COLOR_TYPE_GRAY_ALPHA, 8, false, {{51, 0}}}, false);
  EXPECT_EQ(pixel(g, 0, 0), std::vector<float>(3, code8(51)));

  g = read({1, 2, PNG_COLOR_TYPE_RGB, 16, false, {{0, 1, 0x12, 0x34, 0xff, 0xfe}, {0, 0, 0, 0, 0xff, 0xff}}},
           false);
  EXPECT_EQ(pixel(g, 0, 0), (std::vector<float>{code16(1), code16(0x1234), code16(0xfffe)}));
  EXPECT_EQ(pixel(g, 0, 1), (std::vector<float>{0, 0, 1}));
  g = read({1, 1, PNG_COLOR_TYPE_RGB, 16, false, {{0x80, 0, 0, 0, 0xff, 0xff}}}, true);
  EXPECT_EQ(pixel(g, 0, 0), (std::vector<float>{static_cast<float>(srgb_decode(32768 / 65535.0)), 0, 1}));
  g = read({2, 1, PNG_COLOR_TYPE_RGB_ALPHA, 8, false, {{10, 20, 30, 0, 40, 50, 60, 255}}}, false);
  EXPECT_EQ(g.rgb, (std::vector<float>{code8(10), code8(20), code8(30), code8(40), code8(50), code8(60)}));

  TestPng palette{3, 1, PNG_COLOR_TYPE_PALETTE, 2, false, {{0x24}}};  // indices 0, 2, 1
  palette.palette = {{255, 0, 0}, {0, 255, 0}, {7, 8, 9}};
  palette.transparency = {0, 128};
  g = read(palette, false);
  EXPECT_EQ(g.rgb, (std::vector<float>{1, 0, 0, code8(7), code8(8), code8(9), 0, 1, 0}));

  TestPng interlaced{9, 9, PNG_COLOR_TYPE_RGB, 8, true, {}};
  for (int y = 0; y < 9; ++y) {
    interlaced.rows.emplace_back();
    for (int x = 0; x < 9; ++x)
      for (int c = 0; c < 3; ++c) interlaced.rows.back().push_back(static_cast<png_byte>(27 * y + 3 * x + c));
  }
  g = read(interlaced, false);
  ASSERT_EQ(g.width, 9);
  ASSERT_EQ(g.height, 9);
  for (int y = 0; y < 9; ++y)
    for (int x = 0; x < 9; ++x)
      for (int c = 0; c < 3; ++c) EXPECT_EQ(g.at(x, y)[c], code8(27 * y + 3 * x + c)) << x << " " << y;
  remove_temp_dir(dir);
}

TEST(PngFile, WriteIsAtomicAndRefusesBadInput) {
  const std::string dir = temp_dir("atomic"), path = dir + "/out.png";
  Image one(1, 1);
  one.at(0, 0)[0] = 100.0f;
  write_png_preview(path, Image(1, 1));
  write_png_preview(path, one);  // replaces the first
  EXPECT_EQ(pixel(read_png(path, false), 0, 0), (std::vector<float>{1, 0, 0}));
  EXPECT_EQ(files_in(dir), 1);

  Image wrong(2, 2);
  wrong.rgb.pop_back();
  expect_write_error(path, [&] { write_png_preview(path, wrong); }, "11 floats, 12 expected");
  expect_write_error(path, [&] { write_png_preview(path, Image(0, 3)); }, "image size 0x3");
  expect_write_error(path, [&] { write_png_preview(path, one, 0.0); }, "exposure");
  expect_write_error(path, [&] { write_png_preview(path, one, std::nan("")); }, "exposure");
  EXPECT_EQ(pixel(read_png(path, false), 0, 0), (std::vector<float>{1, 0, 0}));  // untouched
  EXPECT_EQ(files_in(dir), 1);

  const std::string unwritable = "/proc/nefbm-cannot/out.png";
  expect_write_error(unwritable, [&] { write_png_preview(unwritable, one); }, "cannot");
  remove_temp_dir(dir);
}

TEST(PngFile, MissingCorruptOrUnreadableFilesRaiseInputError) {
  const std::string dir = temp_dir("corrupt"), good = dir + "/good.png", bad = dir + "/bad.png";
  Image noise(64, 64);
  for (size_t i = 0; i < noise.rgb.size(); ++i) noise.rgb[i] = 0.5f + 0.5f * std::sin(static_cast<float>(i));
  write_png_preview(good, noise);
  const std::string bytes = read_bytes(good);

  const std::string missing = dir + "/missing.png";
  expect_input_error(missing, [&] { read_png(missing, true); }, "cannot open: No such file");
  expect_input_error(dir, [&] { read_png(dir, true); }, "folder");
  write_bytes(bad, "");
  expect_input_error(bad, [&] { read_png(bad, true); }, "not a PNG file");
  write_bytes(bad, "GIF89a, or anything else that is not a PNG");
  expect_input_error(bad, [&] { read_png(bad, true); }, "not a PNG file");
  write_bytes(bad, bytes.substr(0, 8));  // the signature and nothing else
  expect_input_error(bad, [&] { read_png(bad, true); }, "corrupt PNG: unexpected end of file");
  write_bytes(bad, bytes.substr(0, bytes.size() / 2));
  expect_input_error(bad, [&] { read_png(bad, true); }, "corrupt PNG: unexpected end of file");
  std::string flipped = bytes;
  flipped[bytes.size() / 2] ^= 0x5a;  // inside IDAT: zlib's check (or the chunk's CRC) fails
  write_bytes(bad, flipped);
  expect_input_error(bad, [&] { read_png(bad, true); }, "corrupt PNG: IDAT");
  std::string zero_width = bytes;
  zero_width[16] = zero_width[17] = zero_width[18] = zero_width[19] = 0;  // IHDR width
  write_bytes(bad, zero_width);
  expect_input_error(bad, [&] { read_png(bad, true); }, "corrupt PNG");

  if (::geteuid() != 0) {
    std::filesystem::permissions(good, std::filesystem::perms::none);
    expect_input_error(good, [&] { read_png(good, true); }, "Permission denied");
    std::filesystem::permissions(good, std::filesystem::perms::owner_all);
  }
  remove_temp_dir(dir);
}

// The size from the header alone: a file cut after IHDR still has one; what
// is not a PNG, or has no whole IHDR, has none, and nothing throws.
TEST(PngFile, SizeFromTheHeaderOrNothing) {
  const std::string dir = temp_dir("size"), good = dir + "/good.png", bad = dir + "/bad.png";
  write_png_preview(good, Image(300, 120));
  const std::optional<PngSize> size = read_png_size(good);
  ASSERT_TRUE(size);
  EXPECT_EQ(size->width, 300);
  EXPECT_EQ(size->height, 120);
  const std::string bytes = read_bytes(good);
  const size_t idat = bytes.find("IDAT");
  ASSERT_NE(idat, std::string::npos);
  write_bytes(bad, bytes.substr(0, idat + 4));
  EXPECT_TRUE(read_png_size(bad));
  write_bytes(bad, bytes.substr(0, 20));
  EXPECT_FALSE(read_png_size(bad));
  write_bytes(bad, "GIF89a, or anything else that is not a PNG");
  EXPECT_FALSE(read_png_size(bad));
  EXPECT_FALSE(read_png_size(dir + "/missing.png"));
  EXPECT_FALSE(read_png_size(dir));
  remove_temp_dir(dir);
}

}  // namespace nefbm
