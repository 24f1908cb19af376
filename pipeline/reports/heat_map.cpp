#include "reports/heat_map.h"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>

#include "io/atomic_file.h"
#include "reports/cairo_ptr.h"
#include "reports/utf8_text.h"
#include "util/angle.h"

namespace nefbm {

namespace {

struct Rgb8 {
  uint8_t r, g, b;
};

// matplotlib's viridis at nine evenly spaced stops (sRGB), linear between them.
Rgb8 viridis(double t) {
  static constexpr Rgb8 stops[] = {{68, 1, 84},    {71, 44, 122},   {59, 81, 139},  {44, 113, 142}, {33, 144, 141},
                                   {39, 173, 129}, {92, 200, 99},   {170, 220, 50}, {253, 231, 37}};
  const double x = std::clamp(t, 0.0, 1.0) * 8;
  const int i = std::min(7, static_cast<int>(x));
  const double f = x - i;
  auto mix = [f](uint8_t a, uint8_t b) { return static_cast<uint8_t>(std::lround(a + f * (b - a))); };
  return {mix(stops[i].r, stops[i + 1].r), mix(stops[i].g, stops[i + 1].g), mix(stops[i].b, stops[i + 1].b)};
}

cairo_status_t append_png(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

void set_font(cairo_t* cr, double size, bool bold) {
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
}

double cairo_width(cairo_t* cr, const std::string& s) {
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  return e.x_advance;
}

void show_text(cairo_t* cr, double x, double y, const std::string& s, double r = 0.13, double g = 0.13, double b = 0.13) {
  cairo_set_source_rgb(cr, r, g, b);
  cairo_move_to(cr, x, y);
  cairo_show_text(cr, s.c_str());
}

// A white cross with a dark outline and its label, readable on any colour.
void draw_mark(cairo_t* cr, double x, double y, const std::string& label) {
  for (int pass = 0; pass < 2; ++pass) {
    cairo_set_line_width(cr, pass == 0 ? 3.5 : 1.5);
    const double v = pass == 0 ? 0.0 : 1.0;
    cairo_set_source_rgb(cr, v, v, v);
    cairo_move_to(cr, x - 5, y), cairo_line_to(cr, x + 5, y);
    cairo_move_to(cr, x, y - 5), cairo_line_to(cr, x, y + 5);
    cairo_stroke(cr);
  }
  if (label.empty()) return;
  cairo_move_to(cr, x + 7, y - 6);
  cairo_text_path(cr, label.c_str());
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 2.5);
  cairo_stroke_preserve(cr);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_fill(cr);
}

}  // namespace

void write_heat_map_png(const std::string& path, const HeatMap& h) {
  if (h.columns < 1 || h.rows < 1 || h.values.size() != static_cast<size_t>(h.columns) * h.rows)
    throw std::invalid_argument("heat map: values must hold rows x columns (at least 1 x 1) numbers");
  const int cell = std::max(1, h.cell_pixels);
  const int map_w = h.columns * cell, map_h = h.rows * cell;
  // The colours span the fixed range, else the data's own extent (a flat or
  // empty map gets make_axis's automatic span).
  const Extent data = extent_of(h.values, h.scale);
  const AxisMap bar = make_axis(h.scale, valid_range(h.range, h.scale) ? h.range : data, data, 0.0);

  // Layout in px: title, map, gap, bar, tick labels, rotated label.
  const int pad = 14, top = h.title.empty() ? pad : 40, bar_gap = 18, bar_w = 16;
  double tick_w = 0, title_w = 0;
  {
    CairoSurface probe(cairo_image_surface_create(CAIRO_FORMAT_RGB24, 1, 1));
    CairoContext cr(cairo_create(probe.get()));
    set_font(cr.get(), 11, false);
    for (const Tick& t : bar.ticks) tick_w = std::max(tick_w, cairo_width(cr.get(), valid_utf8(t.label)));
    set_font(cr.get(), 14, true);
    title_w = cairo_width(cr.get(), valid_utf8(h.title));
  }
  const int bar_x = pad + map_w + bar_gap;
  const int label_x = bar_x + bar_w + 8 + static_cast<int>(std::ceil(tick_w)) + 24;  // the rotated label's baseline
  const int width = std::max(label_x + 4 + pad, 2 * pad + static_cast<int>(std::ceil(title_w)));
  const int height = top + std::max(map_h, 60) + pad;

  CairoSurface surface(cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height));
  if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error("cannot write " + path + ": cairo cannot make a " + std::to_string(width) + "x" +
                             std::to_string(height) + " image");
  CairoContext cr(cairo_create(surface.get()));
  cairo_set_source_rgb(cr.get(), 1, 1, 1);
  cairo_paint(cr.get());
  cairo_surface_flush(surface.get());

  // Map and bar pixels, written directly (RGB24: one native-endian 0x00RRGGBB word a pixel).
  unsigned char* pixels = cairo_image_surface_get_data(surface.get());
  const int stride = cairo_image_surface_get_stride(surface.get());
  auto put = [&](int x, int y, Rgb8 c) {
    reinterpret_cast<uint32_t*>(pixels + static_cast<size_t>(y) * stride)[x] =
        (uint32_t{c.r} << 16) | (uint32_t{c.g} << 8) | c.b;
  };
  for (int row = 0; row < h.rows; ++row)
    for (int col = 0; col < h.columns; ++col) {
      const double v = h.values[static_cast<size_t>(row) * h.columns + col];
      if (!bar.usable(v)) continue;
      const Rgb8 c = viridis(bar.t(v));
      for (int dy = 0; dy < cell; ++dy)
        for (int dx = 0; dx < cell; ++dx) put(pad + col * cell + dx, top + row * cell + dy, c);
    }
  for (int y = 0; y < map_h; ++y)
    for (int x = 0; x < bar_w; ++x) put(bar_x + x, top + y, viridis(1.0 - (y + 0.5) / map_h));
  cairo_surface_mark_dirty(surface.get());

  cairo_t* c = cr.get();
  cairo_set_line_width(c, 1);
  cairo_set_source_rgb(c, 0.2, 0.2, 0.2);
  cairo_rectangle(c, bar_x - 0.5, top - 0.5, bar_w + 1, map_h + 1);
  cairo_stroke(c);
  if (h.disc) {
    cairo_set_source_rgb(c, 0.35, 0.35, 0.35);
    cairo_arc(c, pad + map_w / 2.0, top + map_h / 2.0, std::min(map_w, map_h) / 2.0, 0, 2 * kPi);
    cairo_stroke(c);
  }
  set_font(c, 11, false);
  for (const Tick& t : bar.ticks) {
    const double y = std::round(top + map_h - std::clamp(bar.t(t.value), 0.0, 1.0) * map_h) + 0.5;
    cairo_set_source_rgb(c, 0.2, 0.2, 0.2);
    cairo_move_to(c, bar_x + bar_w, y);
    cairo_line_to(c, bar_x + bar_w + (t.major ? 5 : 3), y);
    cairo_stroke(c);
    if (!t.label.empty()) show_text(c, bar_x + bar_w + 8, y + 4, valid_utf8(t.label));
  }
  for (const HeatMapMark& m : h.marks)
    if (std::isfinite(m.x) && std::isfinite(m.y)) draw_mark(c, pad + m.x * cell, top + m.y * cell, valid_utf8(m.label));
  set_font(c, 12, false);
  const std::string value_label = valid_utf8(h.value_label);
  cairo_save(c);
  cairo_translate(c, label_x, top + map_h / 2.0 + cairo_width(c, value_label) / 2);
  cairo_rotate(c, -kPi / 2);
  show_text(c, 0, 0, value_label);
  cairo_restore(c);
  set_font(c, 14, true);
  show_text(c, pad, 24, valid_utf8(h.title));

  std::string bytes;
  cairo_surface_flush(surface.get());
  if (cairo_status(c) != CAIRO_STATUS_SUCCESS ||
      cairo_surface_write_to_png_stream(surface.get(), append_png, &bytes) != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error("cannot write " + path + ": cairo could not draw or encode the heat map");
  write_file_atomically(path, bytes);
}

}  // namespace nefbm
