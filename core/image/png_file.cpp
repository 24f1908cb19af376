#include "image/png_file.h"

#include <png.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <vector>

#include "io/atomic_file.h"
#include "util/error.h"

// libpng reports errors by longjmp: every function below that calls setjmp
// keeps only trivially destructible locals (longjmp skips destructors), and
// the C++ objects it works on are owned by its caller.

namespace nefbm {

namespace {

constexpr uint64_t kMaxPixels = uint64_t{1} << 28;

[[noreturn]] void write_failure(const std::string& path, const std::string& reason) {
  throw std::runtime_error("cannot write " + path + ": " + reason);
}

[[noreturn]] void input_error(const std::string& path, const std::string& message) {
  throw InputError(FileLocation{path, 0, 0}, "file", message);
}

// libpng's error message, recorded by on_error before it jumps back.
struct PngMessage {
  char text[256] = "";
};

void on_error(png_structp png, png_const_charp message) {
  auto* m = static_cast<PngMessage*>(png_get_error_ptr(png));
  std::snprintf(m->text, sizeof m->text, "%s", message ? message : "unknown libpng error");
  png_longjmp(png, 1);
}

// Warnings (an unusual iCCP profile, a benign CRC in an ancillary chunk, ...)
// change nothing we read or write: dropped, never printed.
void on_warning(png_structp, png_const_charp) {}

void on_write(png_structp png, png_bytep data, size_t n) {
  auto* out = static_cast<std::string*>(png_get_io_ptr(png));
  bool ok = true;
  try {
    out->append(reinterpret_cast<const char*>(data), n);
  } catch (...) {
    ok = false;
  }
  if (!ok) png_error(png, "out of memory");
}

void on_flush(png_structp) {}

// 8-bit RGB rows, top to bottom, into `out`. false with the reason in `message`.
bool encode_rgb8(const uint8_t* pixels, int width, int height, std::string* out, PngMessage* message) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, message, on_error, on_warning);
  if (!png) {
    std::snprintf(message->text, sizeof message->text, "cannot create libpng's write struct");
    return false;
  }
  png_infop info = png_create_info_struct(png);
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    std::snprintf(message->text, sizeof message->text, "cannot create libpng's info struct");
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_set_write_fn(png, out, on_write, on_flush);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
               PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_sRGB_gAMA_and_cHRM(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
  png_write_info(png, info);
  for (int y = 0; y < height; ++y) png_write_row(png, pixels + 3 * static_cast<size_t>(width) * y);
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
  return true;
}

// The file's bytes, read from memory by libpng.
struct PngSource {
  const std::string* bytes;
  size_t pos = 0;
};

void on_read(png_structp png, png_bytep data, size_t n) {
  auto* src = static_cast<PngSource*>(png_get_io_ptr(png));
  if (n > src->bytes->size() - src->pos) png_error(png, "unexpected end of file (truncated?)");
  std::memcpy(data, src->bytes->data() + src->pos, n);
  src->pos += n;
}

class PngReadStruct {
 public:
  explicit PngReadStruct(PngMessage* message) {
    png = png_create_read_struct(PNG_LIBPNG_VER_STRING, message, on_error, on_warning);
    if (png) info = png_create_info_struct(png);
  }
  ~PngReadStruct() {
    if (png) png_destroy_read_struct(&png, info ? &info : nullptr, nullptr);
  }
  PngReadStruct(const PngReadStruct&) = delete;
  PngReadStruct& operator=(const PngReadStruct&) = delete;

  png_structp png = nullptr;
  png_infop info = nullptr;
};

// The layout after read_header's transforms: RGB, 8 or 16 bits a sample.
struct PngShape {
  png_uint_32 width = 0, height = 0;
  int bit_depth = 0, channels = 0;
  size_t row_bytes = 0;
};

bool read_header(PngReadStruct* r, PngSource* source, PngShape* shape) {
  png_structp png = r->png;
  png_infop info = r->info;
  if (setjmp(png_jmpbuf(png))) return false;
  png_set_read_fn(png, source, on_read);
  png_read_info(png, info);
  png_set_expand(png);  // palette -> RGB, gray below 8 bits -> 8 bits, tRNS -> alpha
  png_set_gray_to_rgb(png);
  png_set_strip_alpha(png);
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  shape->width = png_get_image_width(png, info);
  shape->height = png_get_image_height(png, info);
  shape->bit_depth = png_get_bit_depth(png, info);
  shape->channels = png_get_channels(png, info);
  shape->row_bytes = png_get_rowbytes(png, info);
  return true;
}

// The file read by libpng as it asks, for a header without the whole file.
void on_stream_read(png_structp png, png_bytep data, size_t n) {
  auto* in = static_cast<std::ifstream*>(png_get_io_ptr(png));
  if (!in->read(reinterpret_cast<char*>(data), static_cast<std::streamsize>(n))) png_error(png, "unexpected end of file");
}

bool read_size(PngReadStruct* r, std::ifstream* in, png_uint_32* width, png_uint_32* height) {
  png_structp png = r->png;
  png_infop info = r->info;
  if (setjmp(png_jmpbuf(png))) return false;
  png_set_read_fn(png, in, on_stream_read);
  png_read_info(png, info);
  *width = png_get_image_width(png, info);
  *height = png_get_image_height(png, info);
  return true;
}

bool read_rows(PngReadStruct* r, png_bytepp rows) {
  png_structp png = r->png;
  if (setjmp(png_jmpbuf(png))) return false;
  png_read_image(png, rows);
  png_read_end(png, nullptr);
  return true;
}

std::string read_bytes(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) input_error(path, "is a folder, not a file");
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) input_error(path, std::string("cannot open: ") + (errno ? std::strerror(errno) : "unknown error"));
  std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  if (in.bad()) input_error(path, "cannot read");
  return bytes;
}

}  // namespace

double aces_tone_curve(double x) {
  if (!(x > 0.0)) return 0.0;
  if (x >= 8.0) return 1.0;  // the curve passes 1 at x = 7.24 and rises on
  const double y = x * (2.51 * x + 0.03) / (x * (2.43 * x + 0.59) + 0.14);
  return y < 1.0 ? y : 1.0;
}

double srgb_encode(double linear) {
  if (!(linear > 0.0)) return 0.0;
  if (linear >= 1.0) return 1.0;
  return linear <= 0.0031308 ? 12.92 * linear : 1.055 * std::pow(linear, 1.0 / 2.4) - 0.055;
}

double srgb_decode(double encoded) {
  if (!(encoded > 0.0)) return 0.0;
  if (encoded >= 1.0) return 1.0;
  return encoded <= 0.04045 ? encoded / 12.92 : std::pow((encoded + 0.055) / 1.055, 2.4);
}

uint8_t srgb8(double display_linear) {
  return static_cast<uint8_t>(std::lround(255.0 * srgb_encode(display_linear)));
}

std::array<uint8_t, 3> preview_rgb8(float r, float g, float b, double exposure) {
  if (!std::isfinite(r) || !std::isfinite(g) || !std::isfinite(b)) return {255, 0, 255};
  return {srgb8(aces_tone_curve(exposure * r)), srgb8(aces_tone_curve(exposure * g)),
          srgb8(aces_tone_curve(exposure * b))};
}

void write_png_preview(const std::string& path, const Image& linear, double exposure) {
  if (linear.width < 1 || linear.height < 1)
    write_failure(path, "image size " + std::to_string(linear.width) + "x" + std::to_string(linear.height));
  const size_t values = 3 * static_cast<size_t>(linear.width) * static_cast<size_t>(linear.height);
  if (linear.rgb.size() != values)
    write_failure(path, "image holds " + std::to_string(linear.rgb.size()) + " floats, " +
                            std::to_string(values) + " expected");
  if (!std::isfinite(exposure) || !(exposure > 0.0))
    write_failure(path, "exposure " + std::to_string(exposure) + " (finite and > 0 required)");
  std::vector<uint8_t> pixels(values);
  for (size_t i = 0; i < values; i += 3) {
    const auto p = preview_rgb8(linear.rgb[i], linear.rgb[i + 1], linear.rgb[i + 2], exposure);
    pixels[i] = p[0], pixels[i + 1] = p[1], pixels[i + 2] = p[2];
  }
  std::string bytes;
  PngMessage message;
  if (!encode_rgb8(pixels.data(), linear.width, linear.height, &bytes, &message))
    write_failure(path, std::string("libpng: ") + message.text);
  write_file_atomically(path, bytes);
}

Image read_png(const std::string& path, bool srgb_to_linear) {
  const std::string bytes = read_bytes(path);
  if (bytes.size() < 8 || png_sig_cmp(reinterpret_cast<png_const_bytep>(bytes.data()), 0, 8) != 0)
    input_error(path, "not a PNG file (no PNG signature)");
  PngMessage message;
  PngReadStruct r(&message);
  if (!r.png || !r.info) input_error(path, "cannot create libpng's read structs");
  PngSource source{&bytes};
  PngShape shape;
  if (!read_header(&r, &source, &shape)) input_error(path, std::string("corrupt PNG: ") + message.text);
  if (shape.width < 1 || shape.height < 1 || uint64_t{shape.width} * shape.height > kMaxPixels)
    input_error(path, "image size " + std::to_string(shape.width) + "x" + std::to_string(shape.height) +
                          " is empty or too large");
  if (shape.channels != 3 || (shape.bit_depth != 8 && shape.bit_depth != 16) ||
      shape.row_bytes != 3 * static_cast<size_t>(shape.width) * (shape.bit_depth / 8))
    input_error(path, "unsupported PNG layout");

  std::vector<uint8_t> data(shape.row_bytes * shape.height);
  std::vector<png_bytep> rows(shape.height);
  for (png_uint_32 y = 0; y < shape.height; ++y) rows[y] = data.data() + shape.row_bytes * y;
  if (!read_rows(&r, rows.data())) input_error(path, std::string("corrupt PNG: ") + message.text);

  Image image(static_cast<int>(shape.width), static_cast<int>(shape.height));
  if (shape.bit_depth == 8) {
    float table[256];
    for (int v = 0; v < 256; ++v)
      table[v] = static_cast<float>(srgb_to_linear ? srgb_decode(v / 255.0) : v / 255.0);
    for (size_t i = 0; i < image.rgb.size(); ++i) image.rgb[i] = table[data[i]];
  } else {
    for (size_t i = 0; i < image.rgb.size(); ++i) {
      const double v = ((data[2 * i] << 8) | data[2 * i + 1]) / 65535.0;  // big-endian samples
      image.rgb[i] = static_cast<float>(srgb_to_linear ? srgb_decode(v) : v);
    }
  }
  return image;
}

std::optional<PngSize> read_png_size(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return std::nullopt;
  std::ifstream in(path, std::ios::binary);
  png_byte signature[8];
  if (!in.read(reinterpret_cast<char*>(signature), sizeof signature) || png_sig_cmp(signature, 0, sizeof signature) != 0)
    return std::nullopt;
  PngMessage message;
  PngReadStruct r(&message);
  if (!r.png || !r.info) return std::nullopt;
  png_set_sig_bytes(r.png, sizeof signature);
  png_uint_32 width = 0, height = 0;
  if (!read_size(&r, &in, &width, &height) || width > INT32_MAX || height > INT32_MAX) return std::nullopt;
  return PngSize{static_cast<int>(width), static_cast<int>(height)};
}

}  // namespace nefbm
