#pragma once
// PNG files through libpng: 8-bit sRGB previews of linear renders, and
// textures read back as linear floats.
//
// A preview pixel, channel by channel: scene-linear value v (e.g. radiance in
// W/(sr m^2)) -> exposure * v -> aces_tone_curve (display-linear, [0, 1]) ->
// the exact sRGB transfer function -> round(255 * s). A pixel with any
// non-finite channel is magenta (255, 0, 255), so it stands out.

#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "image/image.h"

namespace nefbm {

// Narkowicz's fit of the ACES filmic curve (2015), per channel:
// x (2.51 x + 0.03) / (x (2.43 x + 0.59) + 0.14) for x >= 0, clamped to [0, 1].
// 0 -> 0, 0.18 -> 0.267, 1 -> 0.804; x >= 7.24 is white. Negative x gives 0.
double aces_tone_curve(double x);

// The exact sRGB transfer function (IEC 61966-2-1) and its inverse, both on
// [0, 1] (inputs outside are clamped): 12.92 v below 0.0031308, else
// 1.055 v^(1/2.4) - 0.055; and e / 12.92 below 0.04045, else ((e + 0.055) / 1.055)^2.4.
double srgb_encode(double linear);
double srgb_decode(double encoded);

// A display-linear value, clamped to [0, 1], as an 8-bit sRGB code rounded to
// nearest: 0 -> 0, 0.5 -> 188, 1 -> 255.
uint8_t srgb8(double display_linear);

// One preview pixel as write_png_preview encodes it (see the top of this file).
std::array<uint8_t, 3> preview_rgb8(float r, float g, float b, double exposure);

// Writes `linear` as an 8-bit RGB PNG with an sRGB chunk, atomically (encoded in
// memory, then write_file_atomically). Throws std::runtime_error naming the path
// and the reason: an empty image, rgb.size() != 3 * width * height, an
// exposure that is not finite and > 0, or the system's reason.
void write_png_preview(const std::string& path, const Image& linear, double exposure = 1.0);

// Any PNG (gray, gray + alpha, RGB, RGBA, palette; 1 to 16 bits; interlaced
// or not) as RGB floats in [0, 1]: code / (2^depth - 1) after expanding
// palettes and low bit depths to 8 bits; 16-bit files keep their 16 bits;
// gray is copied to R, G, B; alpha is dropped. With srgb_to_linear the codes
// are taken as sRGB and decoded (colour textures); without, they are returned
// as they are (data such as roughness). gAMA, sRGB and iCCP chunks are ignored.
// Throws InputError (field "file", location the path) for a missing or
// unreadable file, one that is not a PNG, corrupt or truncated data (libpng's
// message), or more than 2^28 pixels.
Image read_png(const std::string& path, bool srgb_to_linear);

struct PngSize {
  int width = 0, height = 0;  // px
};

// A PNG's size from its header, reading no more of the file than libpng needs
// to reach the image data; nothing for a missing or unreadable file, one that
// is not a PNG, or a header libpng refuses. Never throws for a bad file.
std::optional<PngSize> read_png_size(const std::string& path);

}  // namespace nefbm
