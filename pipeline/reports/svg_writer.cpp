#include "reports/svg_writer.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "reports/markup_escape.h"
#include "reports/utf8_text.h"
#include "text_format.h"

namespace nefbm {

namespace {

constexpr std::array<const char*, kPaletteSize> kPalette{"#0072B2", "#D55E00", "#009E73", "#CC79A7",
                                                         "#E69F00", "#56B4E9", "#000000", "#999999"};

const char* dash_array(Dash d) {
  switch (d) {
    case Dash::dashed: return " stroke-dasharray=\"7 4\"";
    case Dash::dotted: return " stroke-dasharray=\"1.5 3\" stroke-linecap=\"round\"";
    case Dash::solid: break;
  }
  return "";
}

Dash series_dash(const Series& s, size_t index) {
  if (s.colour >= 0 || s.dash != Dash::solid) return s.dash;
  constexpr Dash kCycle[] = {Dash::solid, Dash::dashed, Dash::dotted};
  return kCycle[(index / kPaletteSize) % 3];
}

}  // namespace

const char* palette(int index) { return kPalette[static_cast<size_t>(index) % kPalette.size()]; }

std::string px(double v) { return format("%.1f", v); }

double text_width(std::string_view s, double size) { return 0.58 * size * static_cast<double>(code_point_count(s)); }

std::string svg_open(int w, int h) {
  const std::string W = std::to_string(w), H = std::to_string(h);
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + W +
         "\" height=\"" + H + "\" viewBox=\"0 0 " + W + " " + H +
         "\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"" + W + "\" height=\"" + H +
         "\" fill=\"#ffffff\"/>\n";
}

std::string svg_text(double x, double y, std::string_view s, const std::string& attrs) {
  return "<text x=\"" + px(x) + "\" y=\"" + px(y) + "\" " + attrs + ">" + xml_escape(s) + "</text>\n";
}

std::string svg_line(Point a, Point b, const std::string& attrs) {
  return "<line x1=\"" + px(a.x) + "\" y1=\"" + px(a.y) + "\" x2=\"" + px(b.x) + "\" y2=\"" + px(b.y) + "\" " +
         attrs + "/>\n";
}

std::string svg_title(const std::string& title, int width) {
  if (title.empty()) return "";
  return svg_text(width / 2.0, 22, title, "text-anchor=\"middle\" font-size=\"15\" font-weight=\"bold\" fill=\"#222\"");
}

int series_colour(const Series& s, size_t index) { return s.colour >= 0 ? s.colour : static_cast<int>(index); }

std::string stroke_attrs(const Series& s, size_t index, const char* colour) {
  return std::string("fill=\"none\" stroke=\"") + colour + "\" stroke-width=\"1.8\" stroke-linejoin=\"round\"" +
         dash_array(series_dash(s, index));
}

std::string marker(Point p, const char* colour) {
  return "<circle cx=\"" + px(p.x) + "\" cy=\"" + px(p.y) + "\" r=\"2.4\" fill=\"" + colour + "\"/>\n";
}

double legend_width(const std::vector<Series>& series) {
  double w = 0;
  for (const Series& s : series)
    if (!s.name.empty()) w = std::max(w, text_width(s.name, 12));
  return w > 0 ? w + 44 : 0;
}

double legend_height(const std::vector<Series>& series) {
  const auto named = std::count_if(series.begin(), series.end(), [](const Series& s) { return !s.name.empty(); });
  return named > 0 ? 18.0 * named + 8 : 0.0;
}

std::string legend(const std::vector<Series>& series, double x, double y) {
  std::string out;
  const double w = legend_width(series);
  int rows = 0;
  for (size_t i = 0; i < series.size(); ++i) {
    const Series& s = series[i];
    if (s.name.empty()) continue;
    const char* c = palette(series_colour(s, i));
    const double cy = y + 14 + 18 * rows++;
    if (s.marks != Marks::points) out += svg_line({x + 8, cy}, {x + 32, cy}, stroke_attrs(s, i, c));
    if (s.marks != Marks::line) out += marker({x + 20, cy}, c);
    out += svg_text(x + 38, cy + 4, s.name, "fill=\"#222\"");
  }
  if (rows == 0) return "";
  return "<rect x=\"" + px(x) + "\" y=\"" + px(y) + "\" width=\"" + px(w) + "\" height=\"" + px(legend_height(series)) +
         "\" fill=\"#ffffff\" stroke=\"#cccccc\"/>\n" + out;
}

void SvgPathBuilder::point(std::optional<Point> p) {
  if (p && last_)
    if (const auto seg = clip(*last_, *p, r_)) {
      if (run_.empty() || std::hypot(run_.back().x - seg->first.x, run_.back().y - seg->first.y) > 1e-6) {
        flush();
        run_.push_back(seg->first);
      }
      run_.push_back(seg->second);
    }
  if (!p) flush();
  last_ = p;
}

std::string SvgPathBuilder::d() {
  flush();
  return d_;
}

void SvgPathBuilder::flush() {
  const std::vector<Point> kept = simplify(run_, 0.25);
  for (size_t i = 0; i < kept.size(); ++i) d_ += (i == 0 ? "M" : "L") + px(kept[i].x) + " " + px(kept[i].y);
  run_.clear();
}

}  // namespace nefbm
