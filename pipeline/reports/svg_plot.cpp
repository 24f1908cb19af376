#include "reports/svg_plot.h"

#include <cairo.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <tuple>

#include "io/atomic_file.h"
#include "util/angle.h"

namespace nefbm {

namespace {

constexpr std::array<const char*, kPaletteSize> kPalette{"#0072B2", "#D55E00", "#009E73", "#CC79A7",
                                                         "#E69F00", "#56B4E9", "#000000", "#999999"};

const char* palette(int index) { return kPalette[static_cast<size_t>(index) % kPalette.size()]; }

// ---- text ----

std::string xml_escape(std::string_view raw) {
  std::string out;
  for (char c : valid_utf8(raw)) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default:
        // XML 1.0 allows no C0 control but tab, newline and carriage return.
        out += (static_cast<unsigned char>(c) < 0x20) ? ' ' : c;
    }
  }
  return out;
}

// Width of `s` in px at font size `size`: a sans-serif glyph averages ~0.58 em.
double text_width(std::string_view s, double size) {
  int code_points = 0;
  for (char c : s) code_points += (static_cast<unsigned char>(c) & 0xC0) != 0x80;
  return 0.58 * size * code_points;
}

std::string fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

// A coordinate in px, to a tenth; callers pass finite values only.
std::string px(double v) { return fmt("%.1f", v); }

std::string superscript(int n) {
  static const char* digits[] = {"⁰", "¹", "²", "³", "⁴", "⁵", "⁶", "⁷", "⁸", "⁹"};
  std::string s = n < 0 ? "⁻" : "";
  for (char c : std::to_string(std::abs(n))) s += digits[c - '0'];
  return s;
}

// ---- axes ----

struct Tick {
  double value;
  std::string label;  // "" for a minor or unlabelled tick
  bool major;
};

// A value an axis can place: finite, at most 1e300 in size (so spans stay
// finite), and on a log axis at least 1e-300.
bool plottable(double v, Scale s) {
  return s == Scale::log10 ? v >= 1e-300 && v <= 1e300 : std::fabs(v) <= 1e300;
}

// An axis's range and ticks; t() maps a value to [0, 1] across the range.
struct AxisMap {
  double lo = 0, hi = 1;
  Scale scale = Scale::linear;
  std::vector<Tick> ticks;

  double t(double v) const {
    if (scale == Scale::log10) return (std::log10(v) - std::log10(lo)) / (std::log10(hi) - std::log10(lo));
    return (v - lo) / (hi - lo);
  }
  bool usable(double v) const { return plottable(v, scale); }
};

// A 1, 2 or 5 times a power of ten near x > 0.
double nice_step(double x) {
  const double e = std::floor(std::log10(x));
  const double f = x / std::pow(10.0, e);
  const double m = f < 1.5 ? 1 : f < 3.5 ? 2 : f < 7.5 ? 5 : 10;
  return m * std::pow(10.0, e);
}

double linear_step(double lo, double hi, double requested) {
  if (requested > 0.0 && (hi - lo) / requested <= 50.0) return requested;
  return nice_step((hi - lo) / 5.0);
}

using Extent = std::optional<std::pair<double, double>>;

Extent extent_of(const std::vector<double>& v, Scale s, Extent e = std::nullopt) {
  for (double x : v) {
    if (!plottable(x, s)) continue;
    e = e ? std::pair{std::min(e->first, x), std::max(e->second, x)} : std::pair{x, x};
  }
  return e;
}

// The data's extent widened to round ticks; a zero span is widened first.
std::pair<double, double> auto_range(Extent e, Scale s, double tick_step) {
  if (s == Scale::log10) {
    if (!e) return {1.0, 10.0};
    double d0 = std::floor(std::log10(e->first) + 1e-9), d1 = std::ceil(std::log10(e->second) - 1e-9);
    if (d1 <= d0) --d0, ++d1;
    return {std::pow(10.0, d0), std::pow(10.0, d1)};
  }
  if (!e) return {0.0, 1.0};
  double lo = e->first, hi = e->second;
  if (!(hi - lo > 1e-12 * std::max(std::fabs(lo), std::fabs(hi)))) {
    const double pad = lo == 0.0 ? 1.0 : 0.1 * std::fabs(lo);
    lo -= pad, hi += pad;
  }
  const double step = linear_step(lo, hi, tick_step);
  return {std::floor(lo / step + 1e-9) * step, std::ceil(hi / step - 1e-9) * step};
}

// `v`, a multiple of `step`, with as many decimals as the step needs (0.25: two).
std::string linear_label(double v, double step) {
  if (v == 0.0) return "0";  // also -0
  if (std::fabs(v) >= 1e6 || step < 1e-5) return fmt("%g", v);
  int decimals = 0;
  for (double scaled = step; decimals < 6 && std::fabs(scaled - std::round(scaled)) > 1e-6 * scaled; scaled *= 10)
    ++decimals;
  return fmt(("%." + std::to_string(decimals) + "f").c_str(), v);
}

std::vector<Tick> linear_ticks(double lo, double hi, double requested) {
  const double step = linear_step(lo, hi, requested);
  std::vector<Tick> ticks;
  const double k0 = std::ceil(lo / step - 1e-9), k1 = std::floor(hi / step + 1e-9);
  for (int i = 0; i <= k1 - k0 && i <= 100; ++i) ticks.push_back({(k0 + i) * step, linear_label((k0 + i) * step, step), true});
  return ticks;
}

// Decades as major ticks (every k-th labelled, at most 8 labels), 2..9 times
// a decade as minor ticks when the range spans 8 decades or fewer. Within less
// than a decade, labelled 1-2-5 (or 1..9) ticks instead.
std::vector<Tick> log_ticks(double lo, double hi) {
  const double l0 = std::log10(lo), l1 = std::log10(hi);
  const int d0 = static_cast<int>(std::ceil(l0 - 1e-9)), d1 = static_cast<int>(std::floor(l1 + 1e-9));
  std::vector<Tick> ticks;
  auto inside = [&](double v) { return v >= lo * (1 - 1e-9) && v <= hi * (1 + 1e-9); };
  if (d1 - d0 + 1 >= 2) {
    const int every = (d1 - d0) / 8 + 1;
    const bool decimal = d0 >= -3 && d1 <= 4;
    for (int d = d0; d <= d1; ++d) {
      std::string label;
      if (d % every == 0)
        label = decimal ? linear_label(std::pow(10.0, d), std::pow(10.0, std::min(d, 0))) : "10" + superscript(d);
      ticks.push_back({std::pow(10.0, d), label, true});
    }
    if (l1 - l0 <= 8.0)
      for (int d = static_cast<int>(std::floor(l0)); d <= d1; ++d)
        for (int m = 2; m <= 9; ++m)
          if (inside(m * std::pow(10.0, d))) ticks.push_back({m * std::pow(10.0, d), "", false});
    return ticks;
  }
  for (const std::vector<int>& mantissas : {std::vector<int>{1, 2, 5}, std::vector<int>{1, 2, 3, 4, 5, 6, 7, 8, 9}}) {
    ticks.clear();
    for (int d = static_cast<int>(std::floor(l0)); d <= static_cast<int>(std::floor(l1)); ++d)
      for (int m : mantissas)
        if (inside(m * std::pow(10.0, d))) ticks.push_back({m * std::pow(10.0, d), fmt("%g", m * std::pow(10.0, d)), true});
    if (ticks.size() >= 2) break;
  }
  return ticks;
}

bool valid_range(const Extent& r, Scale s) {
  return r && r->first < r->second && plottable(r->first, s) && plottable(r->second, s);
}

// A fixed range that is not valid is ignored.
AxisMap make_axis(Scale s, const Extent& fixed, Extent data, double tick_step) {
  AxisMap a;
  a.scale = s;
  std::tie(a.lo, a.hi) = valid_range(fixed, s) ? *fixed : auto_range(data, s, tick_step);
  a.ticks = s == Scale::log10 ? log_ticks(a.lo, a.hi) : linear_ticks(a.lo, a.hi, tick_step);
  return a;
}

// ---- SVG assembly ----

struct Rect {
  double x0, y0, x1, y1;
};

struct Point {
  double x, y;
};

// Liang-Barsky: the part of segment a-b inside r, if any.
std::optional<std::pair<Point, Point>> clip(Point a, Point b, const Rect& r) {
  double t0 = 0, t1 = 1;
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double p[4] = {-dx, dx, -dy, dy}, q[4] = {a.x - r.x0, r.x1 - a.x, a.y - r.y0, r.y1 - a.y};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0) {
      if (q[i] < 0) return std::nullopt;
    } else {
      const double t = q[i] / p[i];
      if (p[i] < 0) t0 = std::max(t0, t);
      else t1 = std::min(t1, t);
    }
  }
  if (t0 > t1) return std::nullopt;
  return std::pair{Point{a.x + t0 * dx, a.y + t0 * dy}, Point{a.x + t1 * dx, a.y + t1 * dy}};
}

const char* dash_array(Dash d) {
  switch (d) {
    case Dash::dashed: return " stroke-dasharray=\"7 4\"";
    case Dash::dotted: return " stroke-dasharray=\"1.5 3\" stroke-linecap=\"round\"";
    case Dash::solid: break;
  }
  return "";
}

double segment_distance(Point p, Point a, Point b) {
  const double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
  const double t = len2 > 0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / len2, 0.0, 1.0) : 0.0;
  return std::hypot(p.x - (a.x + t * dx), p.y - (a.y + t * dy));
}

// Ramer-Douglas-Peucker: the points of `line` that keep it within `tol` px.
std::vector<Point> simplify(const std::vector<Point>& line, double tol) {
  if (line.size() < 3) return line;
  std::vector<bool> keep(line.size(), false);
  keep.front() = keep.back() = true;
  std::vector<std::pair<size_t, size_t>> todo{{0, line.size() - 1}};
  while (!todo.empty()) {
    const auto [a, b] = todo.back();
    todo.pop_back();
    double worst = 0;
    size_t at = a;
    for (size_t i = a + 1; i < b; ++i)
      if (const double d = segment_distance(line[i], line[a], line[b]); d > worst) worst = d, at = i;
    if (worst > tol) {
      keep[at] = true;
      todo.push_back({a, at});
      todo.push_back({at, b});
    }
  }
  std::vector<Point> out;
  for (size_t i = 0; i < line.size(); ++i)
    if (keep[i]) out.push_back(line[i]);
  return out;
}

// Polylines through points, broken at nullopt; each segment clipped to `r`,
// each run simplified to within a quarter pixel.
class PathBuilder {
 public:
  explicit PathBuilder(Rect r) : r_(r) {}
  void point(std::optional<Point> p) {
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
  std::string d() {
    flush();
    return d_;
  }

 private:
  void flush() {
    const std::vector<Point> kept = simplify(run_, 0.25);
    for (size_t i = 0; i < kept.size(); ++i) d_ += (i == 0 ? "M" : "L") + px(kept[i].x) + " " + px(kept[i].y);
    run_.clear();
  }
  Rect r_;
  std::optional<Point> last_;
  std::vector<Point> run_;
  std::string d_;
};

std::string svg_open(int w, int h) {
  const std::string W = std::to_string(w), H = std::to_string(h);
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + W +
         "\" height=\"" + H + "\" viewBox=\"0 0 " + W + " " + H +
         "\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"" + W + "\" height=\"" + H +
         "\" fill=\"#ffffff\"/>\n";
}

std::string text(double x, double y, std::string_view s, const std::string& attrs) {
  return "<text x=\"" + px(x) + "\" y=\"" + px(y) + "\" " + attrs + ">" + xml_escape(s) + "</text>\n";
}

std::string line(Point a, Point b, const std::string& attrs) {
  return "<line x1=\"" + px(a.x) + "\" y1=\"" + px(a.y) + "\" x2=\"" + px(b.x) + "\" y2=\"" + px(b.y) + "\" " +
         attrs + "/>\n";
}

std::string title_svg(const std::string& title, int width) {
  if (title.empty()) return "";
  return text(width / 2.0, 22, title, "text-anchor=\"middle\" font-size=\"15\" font-weight=\"bold\" fill=\"#222\"");
}

int series_colour(const Series& s, size_t index) { return s.colour >= 0 ? s.colour : static_cast<int>(index); }

// One marker, for points and the legend.
std::string marker(Point p, const char* colour) {
  return "<circle cx=\"" + px(p.x) + "\" cy=\"" + px(p.y) + "\" r=\"2.4\" fill=\"" + colour + "\"/>\n";
}

// A series coloured by its position that is past the palette's end gets a
// dash of its own (dashed for the second eight, dotted for the third), so
// that no two lines of a plot look alike.
Dash series_dash(const Series& s, size_t index) {
  if (s.colour >= 0 || s.dash != Dash::solid) return s.dash;
  constexpr Dash kCycle[] = {Dash::solid, Dash::dashed, Dash::dotted};
  return kCycle[(index / kPaletteSize) % 3];
}

std::string stroke_attrs(const Series& s, size_t index, const char* colour) {
  return std::string("fill=\"none\" stroke=\"") + colour + "\" stroke-width=\"1.8\" stroke-linejoin=\"round\"" +
         dash_array(series_dash(s, index));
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

// The legend's box with top-left corner (x, y).
std::string legend(const std::vector<Series>& series, double x, double y) {
  std::string out;
  const double w = legend_width(series);
  int rows = 0;
  for (size_t i = 0; i < series.size(); ++i) {
    const Series& s = series[i];
    if (s.name.empty()) continue;
    const char* c = palette(series_colour(s, i));
    const double cy = y + 14 + 18 * rows++;
    if (s.marks != Marks::points)
      out += line({x + 8, cy}, {x + 32, cy}, stroke_attrs(s, i, c));
    if (s.marks != Marks::line) out += marker({x + 20, cy}, c);
    out += text(x + 38, cy + 4, s.name, "fill=\"#222\"");
  }
  if (rows == 0) return "";
  return "<rect x=\"" + px(x) + "\" y=\"" + px(y) + "\" width=\"" + px(w) + "\" height=\"" + px(legend_height(series)) +
         "\" fill=\"#ffffff\" stroke=\"#cccccc\"/>\n" + out;
}

// A value's screen coordinate along an axis spanning [from, to] px; nullopt
// for a value the axis cannot show. Clamped far outside so it stays finite.
std::optional<double> screen(const AxisMap& a, double v, double from, double to) {
  if (!a.usable(v)) return std::nullopt;
  const double t = std::clamp(a.t(v), -1e3, 1e3);
  return from + t * (to - from);
}

std::string series_svg(const Series& s, size_t index, const AxisMap& ax, const AxisMap& ay, const Rect& r) {
  const char* c = palette(series_colour(s, index));
  const size_t n = std::min(s.x.size(), s.y.size());
  auto at = [&](size_t i) -> std::optional<Point> {
    const auto x = screen(ax, s.x[i], r.x0, r.x1), y = screen(ay, s.y[i], r.y1, r.y0);
    if (!x || !y) return std::nullopt;
    return Point{*x, *y};
  };
  std::string out;
  if (s.err_low.size() == n && (s.err_high.empty() || s.err_high.size() == n)) {
    for (size_t i = 0; i < n; ++i) {
      const auto p = at(i);
      const double lo = s.y[i] - s.err_low[i], hi = s.y[i] + (s.err_high.empty() ? s.err_low : s.err_high)[i];
      if (!p || !std::isfinite(lo) || !std::isfinite(hi) || p->x < r.x0 || p->x > r.x1) continue;
      // A lower end the axis cannot show (<= 0 on a log axis) runs to the bottom.
      const double y_lo = std::clamp(screen(ay, lo, r.y1, r.y0).value_or(r.y1), r.y0, r.y1);
      const double y_hi = std::clamp(screen(ay, hi, r.y1, r.y0).value_or(r.y1), r.y0, r.y1);
      if (y_lo == y_hi) continue;
      const std::string a = std::string("stroke=\"") + c + "\" stroke-width=\"1.2\"";
      out += line({p->x, y_lo}, {p->x, y_hi}, a);
      for (double y : {y_lo, y_hi})
        if (y > r.y0 && y < r.y1) out += line({p->x - 3, y}, {p->x + 3, y}, a);
    }
  }
  if (s.marks != Marks::points) {
    PathBuilder path(r);
    for (size_t i = 0; i < n; ++i) path.point(at(i));
    if (const std::string d = path.d(); !d.empty()) out += "<path d=\"" + d + "\" " + stroke_attrs(s, index, c) + "/>\n";
  }
  // Markers; a line's isolated points (no usable neighbour) get one too, so they show.
  for (size_t i = 0; i < n; ++i) {
    const auto p = at(i);
    const bool isolated = (i == 0 || !at(i - 1)) && (i + 1 == n || !at(i + 1));
    if (p && (s.marks != Marks::line || isolated) && p->x >= r.x0 && p->x <= r.x1 && p->y >= r.y0 && p->y <= r.y1)
      out += marker(*p, c);
  }
  return out;
}

// The visible part of a reference line, if any.
std::optional<std::pair<Point, Point>> reference_segment(const ReferenceLine& ref, const AxisMap& ax, const AxisMap& ay,
                                                         const Rect& r) {
  std::optional<std::pair<Point, Point>> seg;
  if (ref.horizontal) {
    if (const auto y = screen(ay, ref.y0, r.y1, r.y0)) seg = clip({r.x0, *y}, {r.x1, *y}, r);
  } else if (ax.usable(ref.x0) && ay.usable(ref.y0) && std::isfinite(ref.slope)) {
    // In the axes' own coordinates (log10 on a log axis) the line is straight.
    auto u = [&](double v) { return ax.scale == Scale::log10 ? std::log10(v) : v; };
    const double w0 = ay.scale == Scale::log10 ? std::log10(ref.y0) : ref.y0;
    const double span_w = ay.scale == Scale::log10 ? std::log10(ay.hi) - std::log10(ay.lo) : ay.hi - ay.lo;
    const double w_lo = ay.scale == Scale::log10 ? std::log10(ay.lo) : ay.lo;
    auto end = [&](double x_end, double screen_x) {
      const double w = w0 + ref.slope * (u(x_end) - u(ref.x0));
      const double t = std::clamp((w - w_lo) / span_w, -1e3, 1e3);
      return Point{screen_x, r.y1 - t * (r.y1 - r.y0)};
    };
    seg = clip(end(ax.lo, r.x0), end(ax.hi, r.x1), r);
  }
  return seg;
}

std::string reference_line_svg(const std::pair<Point, Point>& seg) {
  return line(seg.first, seg.second, "stroke=\"#555555\" stroke-width=\"1.2\" stroke-dasharray=\"6 4\"");
}

// The label at the line's right end, drawn over the series with a white halo.
// Where each reference line's label goes: above the line's right end, and
// then moved apart so that no two of the 11 px labels print over each other
// (albedo 1, the paper's grazing value and a DHR can lie within a few pixels).
std::vector<Point> reference_label_places(const std::vector<std::pair<Point, Point>>& segs, const Rect& r) {
  constexpr double kLine = 12;  // px between baselines
  std::vector<Point> at;
  for (const auto& seg : segs) {
    const Point end = seg.first.x > seg.second.x ? seg.first : seg.second;
    at.push_back({std::max(end.x - 4, r.x0 + 4), std::max(end.y - 5, r.y0 + 12)});
  }
  std::vector<size_t> order(at.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return at[a].y < at[b].y; });
  for (size_t k = 1; k < order.size(); ++k)  // downward, then back up from the frame's bottom
    at[order[k]].y = std::max(at[order[k]].y, at[order[k - 1]].y + kLine);
  for (size_t k = order.size(); k-- > 0;) {
    const double limit = k + 1 < order.size() ? at[order[k + 1]].y - kLine : r.y1 - 3;
    at[order[k]].y = std::min(at[order[k]].y, limit);
  }
  return at;
}

std::string reference_label_svg(Point at, const std::string& label) {
  if (label.empty()) return "";
  return text(at.x, at.y, label,
              "text-anchor=\"end\" font-size=\"11\" fill=\"#444\" stroke=\"#ffffff\" stroke-width=\"3\" "
              "paint-order=\"stroke\"");
}

Extent series_extent_x(const std::vector<Series>& series, Scale s) {
  Extent e;
  for (const Series& v : series) e = extent_of(v.x, s, e);
  return e;
}

Extent series_extent_y(const Plot& p) {
  Extent e;
  for (const Series& s : p.series) {
    e = extent_of(s.y, p.y.scale, e);
    if (s.err_low.size() == s.y.size() && (s.err_high.empty() || s.err_high.size() == s.y.size())) {
      std::vector<double> ends;
      for (size_t i = 0; i < s.y.size(); ++i) {
        ends.push_back(s.y[i] - s.err_low[i]);
        ends.push_back(s.y[i] + (s.err_high.empty() ? s.err_low : s.err_high)[i]);
      }
      e = extent_of(ends, p.y.scale, e);
    }
  }
  // A line at the range's very end would lie on the frame, unseen (a target of
  // 0.01 was the log axis's floor): on a log axis it gets a factor of 2 of
  // room either way, on a linear one 5% of the data's span.
  for (const ReferenceLine& r : p.references) {
    if (!r.horizontal) continue;
    if (p.y.scale == Scale::log10) {
      e = extent_of({r.y0 / 2, r.y0 * 2}, p.y.scale, e);
    } else {
      const double room = e ? 0.05 * (e->second - e->first) : 0.0;
      e = extent_of({r.y0 - room, r.y0 + room}, p.y.scale, e);
    }
  }
  return e;
}

double max_label_width(const std::vector<Tick>& ticks, double size) {
  double w = 0;
  for (const Tick& t : ticks) w = std::max(w, text_width(t.label, size));
  return w;
}

}  // namespace

std::string valid_utf8(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  size_t i = 0;
  while (i < s.size()) {
    const auto b = static_cast<unsigned char>(s[i]);
    const int len = b < 0x80 ? 1 : (b >> 5) == 0x6 ? 2 : (b >> 4) == 0xE ? 3 : (b >> 3) == 0x1E ? 4 : 0;
    uint32_t cp = len == 1 ? b : len == 2 ? (b & 0x1F) : len == 3 ? (b & 0x0F) : (b & 0x07);
    bool ok = len > 0 && i + len <= s.size();
    for (int k = 1; ok && k < len; ++k) {
      const auto c = static_cast<unsigned char>(s[i + k]);
      ok = (c & 0xC0) == 0x80;
      cp = (cp << 6) | (c & 0x3F);
    }
    // No overlong forms, no surrogates, nothing past U+10FFFF.
    static constexpr uint32_t kMin[] = {0, 0, 0x80, 0x800, 0x10000};
    ok = ok && cp >= kMin[len] && cp <= 0x10FFFF && !(cp >= 0xD800 && cp <= 0xDFFF);
    if (ok) {
      out.append(s.substr(i, len));
      i += len;
    } else {
      out += "\xEF\xBF\xBD";
      ++i;
    }
  }
  return out;
}

std::string svg_plot(const Plot& p) {
  const AxisMap ax = make_axis(p.x.scale, p.x.range, series_extent_x(p.series, p.x.scale), p.x.tick_step);
  const AxisMap ay = make_axis(p.y.scale, p.y.range, series_extent_y(p), p.y.tick_step);
  const double legend_w = legend_width(p.series);
  const Rect r{std::max(56.0, 34 + max_label_width(ay.ticks, 11)), p.title.empty() ? 16.0 : 38.0,
               p.width - (legend_w > 0 ? legend_w + 26 : 20), p.height - 50.0};
  std::string out = svg_open(p.width, p.height);
  if (r.x1 - r.x0 < 20 || r.y1 - r.y0 < 20) return out + title_svg(p.title, p.width) + "</svg>\n";

  const std::string major_grid = "stroke=\"#e4e4e4\" stroke-width=\"1\"", minor_grid = "stroke=\"#f2f2f2\" stroke-width=\"1\"";
  std::string ticks;
  for (const Tick& t : ax.ticks) {
    const double x = *screen(ax, t.value, r.x0, r.x1);
    out += line({x, r.y0}, {x, r.y1}, t.major ? major_grid : minor_grid);
    ticks += line({x, r.y1}, {x, r.y1 + (t.major ? 5 : 3)}, "stroke=\"#333333\"");
    if (!t.label.empty()) ticks += text(x, r.y1 + 18, t.label, "class=\"x-tick\" text-anchor=\"middle\" font-size=\"11\" fill=\"#333\"");
  }
  for (const Tick& t : ay.ticks) {
    const double y = *screen(ay, t.value, r.y1, r.y0);
    out += line({r.x0, y}, {r.x1, y}, t.major ? major_grid : minor_grid);
    ticks += line({r.x0 - (t.major ? 5 : 3), y}, {r.x0, y}, "stroke=\"#333333\"");
    if (!t.label.empty()) ticks += text(r.x0 - 8, y + 4, t.label, "class=\"y-tick\" text-anchor=\"end\" font-size=\"11\" fill=\"#333\"");
  }
  std::vector<std::pair<const ReferenceLine*, std::pair<Point, Point>>> refs;
  for (const ReferenceLine& ref : p.references)
    if (const auto seg = reference_segment(ref, ax, ay, r)) refs.push_back({&ref, *seg});
  for (const auto& [ref, seg] : refs) out += reference_line_svg(seg);
  for (size_t i = 0; i < p.series.size(); ++i) out += series_svg(p.series[i], i, ax, ay, r);
  std::vector<std::pair<Point, Point>> segs;
  for (const auto& [ref, seg] : refs)
    if (!ref->label.empty()) segs.push_back(seg);
  const std::vector<Point> places = reference_label_places(segs, r);
  size_t label = 0;
  for (const auto& [ref, seg] : refs)
    if (!ref->label.empty()) out += reference_label_svg(places[label++], ref->label);
  out += "<rect x=\"" + px(r.x0) + "\" y=\"" + px(r.y0) + "\" width=\"" + px(r.x1 - r.x0) + "\" height=\"" +
         px(r.y1 - r.y0) + "\" fill=\"none\" stroke=\"#333333\"/>\n" + ticks;
  out += text((r.x0 + r.x1) / 2, p.height - 12.0, p.x.label, "text-anchor=\"middle\" font-size=\"13\" fill=\"#222\"");
  const std::string cy = px((r.y0 + r.y1) / 2);
  out += "<text x=\"0\" y=\"0\" transform=\"translate(16 " + cy +
         ") rotate(-90)\" text-anchor=\"middle\" font-size=\"13\" fill=\"#222\">" + xml_escape(p.y.label) + "</text>\n";
  out += title_svg(p.title, p.width) + legend(p.series, r.x1 + 14, r.y0);
  return out + "</svg>\n";
}

std::string svg_polar_plot(const PolarPlot& p) {
  Extent data;
  for (const Series& s : p.series) data = extent_of(s.y, p.radius_scale, data);
  if (data && p.radius_scale == Scale::linear) data->first = std::min(data->first, 0.0);
  const AxisMap ar = make_axis(p.radius_scale, p.radius_range, data, 0.0);
  const double legend_w = legend_width(p.series);
  const double top = p.title.empty() ? 16.0 : 38.0;
  const double avail_w = p.width - 20 - (legend_w > 0 ? legend_w + 26 : 20);
  const double radius = std::min(avail_w / 2 - 30, p.height - top - 74.0);
  if (radius < 20) return svg_open(p.width, p.height) + title_svg(p.title, p.width) + "</svg>\n";
  const Point c{20 + avail_w / 2, top + 22 + radius};
  // Cropped below the radius label (or the legend, if longer).
  const double used = std::max(c.y + 48, top + legend_height(p.series) + 10);
  std::string out = svg_open(p.width, std::min(p.height, static_cast<int>(std::ceil(used))));
  auto polar = [&](double angle_deg, double r) {
    return Point{c.x + r * std::sin(angle_deg * kRadPerDeg), c.y - r * std::cos(angle_deg * kRadPerDeg)};
  };
  auto ring = [&](double r, const std::string& attrs) {
    return "<path d=\"M" + px(c.x - r) + " " + px(c.y) + "A" + px(r) + " " + px(r) + " 0 0 1 " + px(c.x + r) + " " +
           px(c.y) + "\" fill=\"none\" " + attrs + "/>\n";
  };
  for (int a = -90; a <= 90; a += 15) {
    out += line(c, polar(a, radius), "stroke=\"#e4e4e4\"");
    if (a % 30 == 0) {
      const Point l = polar(a, radius + 14);
      out += text(l.x, l.y + 4, std::to_string(a) + "°",
                  "class=\"angle-tick\" text-anchor=\"middle\" font-size=\"11\" fill=\"#333\"");
    }
  }
  for (const Tick& t : ar.ticks) {
    const double r = std::clamp(ar.t(t.value), 0.0, 1.0) * radius;
    if (r <= 0 || !t.major) continue;  // minor rings would crowd the picture
    out += ring(r, "stroke=\"#d8d8d8\"");
    if (!t.label.empty())
      out += text(c.x + r, c.y + 15, t.label, "class=\"r-tick\" text-anchor=\"middle\" font-size=\"10\" fill=\"#333\"");
  }
  for (const PolarRay& ray : p.rays)
    if (std::isfinite(ray.angle_deg) && std::fabs(ray.angle_deg) <= 90)
      out += line(c, polar(ray.angle_deg, radius),
                  std::string("stroke=\"") + palette(ray.colour) + "\" stroke-width=\"1.2\" stroke-dasharray=\"4 4\"");
  const Rect bounds{c.x - radius - 1, c.y - radius - 1, c.x + radius + 1, c.y + 1};
  for (size_t i = 0; i < p.series.size(); ++i) {
    const Series& s = p.series[i];
    const char* colour = palette(series_colour(s, i));
    const size_t n = std::min(s.x.size(), s.y.size());
    auto at = [&](size_t k) -> std::optional<Point> {
      if (!std::isfinite(s.x[k]) || std::fabs(s.x[k]) > 90 || !ar.usable(s.y[k])) return std::nullopt;
      return polar(s.x[k], std::clamp(ar.t(s.y[k]), 0.0, 1.0) * radius);
    };
    if (s.marks != Marks::points) {
      PathBuilder path(bounds);
      for (size_t k = 0; k < n; ++k) path.point(at(k));
      if (const std::string d = path.d(); !d.empty()) out += "<path d=\"" + d + "\" " + stroke_attrs(s, i, colour) + "/>\n";
    }
    if (s.marks != Marks::line)
      for (size_t k = 0; k < n; ++k)
        if (const auto q = at(k)) out += marker(*q, colour);
  }
  out += ring(radius, "stroke=\"#333333\"") + line({c.x - radius, c.y}, {c.x + radius, c.y}, "stroke=\"#333333\"");
  out += text(c.x, c.y + 34, p.radius_label, "text-anchor=\"middle\" font-size=\"13\" fill=\"#222\"");
  out += title_svg(p.title, p.width) + legend(p.series, 20 + avail_w + 14, top);
  return out + "</svg>\n";
}

void write_svg_plot(const std::string& path, const Plot& p) { write_file_atomically(path, svg_plot(p)); }
void write_svg_plot(const std::string& path, const PolarPlot& p) { write_file_atomically(path, svg_polar_plot(p)); }

// ---- heat map (cairo) ----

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

struct SurfaceDeleter {
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
struct ContextDeleter {
  void operator()(cairo_t* c) const { cairo_destroy(c); }
};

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
  // empty map gets auto_range's span).
  const Extent data = extent_of(h.values, h.scale);
  const AxisMap bar = make_axis(h.scale, valid_range(h.range, h.scale) ? h.range : data, data, 0.0);

  // Layout in px: title, map, gap, bar, tick labels, rotated label.
  const int pad = 14, top = h.title.empty() ? pad : 40, bar_gap = 18, bar_w = 16;
  double tick_w = 0, title_w = 0;
  {
    std::unique_ptr<cairo_surface_t, SurfaceDeleter> probe(cairo_image_surface_create(CAIRO_FORMAT_RGB24, 1, 1));
    std::unique_ptr<cairo_t, ContextDeleter> cr(cairo_create(probe.get()));
    set_font(cr.get(), 11, false);
    for (const Tick& t : bar.ticks) tick_w = std::max(tick_w, cairo_width(cr.get(), valid_utf8(t.label)));
    set_font(cr.get(), 14, true);
    title_w = cairo_width(cr.get(), valid_utf8(h.title));
  }
  const int bar_x = pad + map_w + bar_gap;
  const int label_x = bar_x + bar_w + 8 + static_cast<int>(std::ceil(tick_w)) + 24;  // the rotated label's baseline
  const int width = std::max(label_x + 4 + pad, 2 * pad + static_cast<int>(std::ceil(title_w)));
  const int height = top + std::max(map_h, 60) + pad;

  std::unique_ptr<cairo_surface_t, SurfaceDeleter> surface(cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height));
  if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error("cannot write " + path + ": cairo cannot make a " + std::to_string(width) + "x" +
                             std::to_string(height) + " image");
  std::unique_ptr<cairo_t, ContextDeleter> cr(cairo_create(surface.get()));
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
