#include "reports/contact_sheet.h"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "image/exr_file.h"
#include "image/png_file.h"
#include "reports/cairo_ptr.h"
#include "reports/utf8_text.h"

namespace nefbm {

namespace {

// sRGB codes of the preview: sheet background, label strip, label text.
constexpr int kBackgroundCode = 24, kStripCode = 40, kTextCode = 255;
constexpr int kLabelPad = 6;  // px left and right of a label

// The inverse of aces_tone_curve on [0, 1]: the non-negative root of
// (2.43 y - 2.51) x^2 + (0.59 y - 0.03) x + 0.14 y = 0.
double aces_inverse(double y) {
  y = std::clamp(y, 0.0, 1.0);
  const double a = 2.43 * y - 2.51, b = 0.59 * y - 0.03, c = 0.14 * y;
  return (-b - std::sqrt(b * b - 4 * a * c)) / (2 * a);
}

// The linear value that write_png_preview at `exposure` shows as sRGB `code` (0..255).
float linear_for_code(double code, double exposure) {
  return static_cast<float>(aces_inverse(srgb_decode(code / 255.0)) / exposure);
}

struct Tap {
  int index;
  double weight;
};

// Source pixels and weights for each of `dst` output pixels along one axis:
// the exact box filter when shrinking, bilinear between centres when enlarging.
std::vector<std::vector<Tap>> taps(int src, int dst) {
  const double s = static_cast<double>(src) / dst;
  std::vector<std::vector<Tap>> t(dst);
  for (int i = 0; i < dst; ++i) {
    if (s > 1.0) {
      const double a = i * s, b = (i + 1) * s;
      for (int j = static_cast<int>(a); j < std::min(src, static_cast<int>(std::ceil(b))); ++j) {
        const double overlap = std::min(b, j + 1.0) - std::max(a, static_cast<double>(j));
        if (overlap > 0) t[i].push_back({j, overlap / s});
      }
    } else {
      const double u = std::clamp((i + 0.5) * s - 0.5, 0.0, src - 1.0);
      const int j0 = static_cast<int>(u), j1 = std::min(j0 + 1, src - 1);
      t[i] = {{j0, 1.0 - (u - j0)}, {j1, u - j0}};
    }
  }
  return t;
}

// `src` scaled to w x h, separably; a non-finite source value counts as 0.
Image resize(const Image& src, int w, int h) {
  const auto tx = taps(src.width, w), ty = taps(src.height, h);
  std::vector<double> rows(3 * static_cast<size_t>(w) * src.height);  // scaled along x only
  for (int y = 0; y < src.height; ++y)
    for (int x = 0; x < w; ++x)
      for (const Tap& t : tx[x])
        for (int c = 0; c < 3; ++c) {
          const float v = src.at(t.index, y)[c];
          rows[3 * (static_cast<size_t>(y) * w + x) + c] += std::isfinite(v) ? t.weight * v : 0.0;
        }
  Image out(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 3; ++c) {
        double v = 0;
        for (const Tap& t : ty[y]) v += t.weight * rows[3 * (static_cast<size_t>(t.index) * w + x) + c];
        out.at(x, y)[c] = static_cast<float>(v);
      }
  return out;
}

// Valid UTF-8 without control characters, which fonts draw as boxes.
std::string printable(const std::string& label) {
  std::string s = valid_utf8(label);
  for (char& c : s)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7F) c = ' ';
  return s;
}

double advance(cairo_t* cr, const std::string& s) {
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  return e.x_advance;
}

// The longest prefix of `s` (whole code points, trailing spaces dropped)
// that fits `width` px with an ellipsis; `s` itself if it fits.
std::string fit(cairo_t* cr, const std::string& s, double width) {
  if (advance(cr, s) <= width) return s;
  std::string prefix = s;
  while (!prefix.empty()) {
    pop_code_point(prefix);
    while (!prefix.empty() && prefix.back() == ' ') prefix.pop_back();
    if (advance(cr, prefix + "…") <= width) break;
  }
  return prefix + "…";
}

// Text coverage (0..255) of a centred, fitted label on a width x height strip,
// row-major, drawn with cairo's toy text API (fonts through fontconfig).
std::vector<uint8_t> label_coverage(const std::string& label, int width, int height) {
  CairoSurface surface(cairo_image_surface_create(CAIRO_FORMAT_A8, width, height));
  CairoContext owner(cairo_create(surface.get()));
  cairo_t* cr = owner.get();
  if (cairo_status(cr) != CAIRO_STATUS_SUCCESS) throw std::runtime_error("contact sheet: cairo cannot make a label");
  cairo_font_options_t* options = cairo_font_options_create();
  cairo_font_options_set_antialias(options, CAIRO_ANTIALIAS_GRAY);
  cairo_set_font_options(cr, options);
  cairo_font_options_destroy(options);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, std::max(6.0, 0.5 * height));
  const std::string text = fit(cr, printable(label), width - 2.0 * kLabelPad);
  cairo_font_extents_t fe;
  cairo_font_extents(cr, &fe);
  cairo_move_to(cr, std::round((width - advance(cr, text)) / 2), std::round((height - fe.ascent - fe.descent) / 2 + fe.ascent));
  cairo_show_text(cr, text.c_str());
  cairo_surface_flush(surface.get());
  if (cairo_status(cr) != CAIRO_STATUS_SUCCESS) throw std::runtime_error("contact sheet: cairo cannot draw a label");
  const unsigned char* data = cairo_image_surface_get_data(surface.get());
  const int stride = cairo_image_surface_get_stride(surface.get());
  std::vector<uint8_t> coverage(static_cast<size_t>(width) * height);
  for (int y = 0; y < height; ++y) std::copy_n(data + static_cast<size_t>(y) * stride, width, coverage.begin() + y * width);
  return coverage;
}

void fill(Image& img, int x0, int y0, int w, int h, float v) {
  for (int y = y0; y < y0 + h; ++y)
    for (int x = x0; x < x0 + w; ++x) img.at(x, y)[0] = img.at(x, y)[1] = img.at(x, y)[2] = v;
}

void check(const std::vector<LabelledImage>& images, const ContactSheetLayout& l) {
  if (images.empty()) throw std::invalid_argument("contact sheet: no image");
  for (const LabelledImage& li : images)
    if (li.image.width < 1 || li.image.height < 1 ||
        li.image.rgb.size() != Image::pixel_count(li.image.width, li.image.height) * 3)
      throw std::invalid_argument("contact sheet: image \"" + li.label + "\" is empty or malformed");
  if (l.columns < 1 || l.cell_width < 1 || l.cell_height < 1 || l.label_height < 1 || l.gap < 0)
    throw std::invalid_argument("contact sheet: columns and cell and label sizes must be at least 1, the gap at least 0");
  if (!std::isfinite(l.exposure) || !(l.exposure > 0))
    throw std::invalid_argument("contact sheet: exposure must be finite and > 0");
}

}  // namespace

Image contact_sheet(const std::vector<LabelledImage>& images, const ContactSheetLayout& l) {
  check(images, l);
  const int n = static_cast<int>(images.size());
  const int columns = std::min(l.columns, n), rows = (n + columns - 1) / columns;
  const int pitch_x = l.cell_width + l.gap, pitch_y = l.cell_height + l.label_height + l.gap;
  Image sheet(l.gap + columns * pitch_x, l.gap + rows * pitch_y);
  fill(sheet, 0, 0, sheet.width, sheet.height, linear_for_code(kBackgroundCode, l.exposure));
  const float strip = linear_for_code(kStripCode, l.exposure);
  std::vector<float> text_level(256);  // coverage -> linear value, blended in sRGB codes
  for (int a = 0; a < 256; ++a)
    text_level[a] = linear_for_code(kStripCode + (kTextCode - kStripCode) * a / 255.0, l.exposure);

  for (int i = 0; i < n; ++i) {
    const Image& src = images[i].image;
    const int x0 = l.gap + (i % columns) * pitch_x, y0 = l.gap + (i / columns) * pitch_y;
    const double f = std::min(static_cast<double>(l.cell_width) / src.width, static_cast<double>(l.cell_height) / src.height);
    const int w = std::clamp(static_cast<int>(std::lround(src.width * f)), 1, l.cell_width);
    const int h = std::clamp(static_cast<int>(std::lround(src.height * f)), 1, l.cell_height);
    const Image scaled = resize(src, w, h);
    const int ox = x0 + (l.cell_width - w) / 2, oy = y0 + (l.cell_height - h) / 2;
    for (int y = 0; y < h; ++y) std::copy_n(&scaled.at(0, y)[0], 3 * w, &sheet.at(ox, oy + y)[0]);

    const int sy = y0 + l.cell_height;
    fill(sheet, x0, sy, l.cell_width, l.label_height, strip);
    const std::vector<uint8_t> cov = label_coverage(images[i].label, l.cell_width, l.label_height);
    for (int y = 0; y < l.label_height; ++y)
      for (int x = 0; x < l.cell_width; ++x)
        if (const uint8_t a = cov[static_cast<size_t>(y) * l.cell_width + x])
          for (float& v : sheet.at(x0 + x, sy + y)) v = text_level[a];
  }
  return sheet;
}

void write_contact_sheet(const std::string& png_path, const std::string& exr_path,
                         const std::vector<LabelledImage>& images, const ContactSheetLayout& layout) {
  const Image sheet = contact_sheet(images, layout);
  std::string labels;
  for (const LabelledImage& li : images) labels += printable(li.label) + "\n";
  write_png_preview(png_path, sheet, layout.exposure);
  write_exr(exr_path, sheet.width, sheet.height, {{"", 3, sheet.rgb}}, {{"nefbm.contact_sheet.labels", labels}});
}

}  // namespace nefbm
