#include "reports/xy_plot.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "io/atomic_file.h"
#include "reports/markup_escape.h"
#include "reports/polyline.h"
#include "reports/svg_writer.h"

namespace nefbm {

namespace {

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
      out += svg_line({p->x, y_lo}, {p->x, y_hi}, a);
      for (double y : {y_lo, y_hi})
        if (y > r.y0 && y < r.y1) out += svg_line({p->x - 3, y}, {p->x + 3, y}, a);
    }
  }
  if (s.marks != Marks::points) {
    SvgPathBuilder path(r);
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
  return svg_line(seg.first, seg.second, "stroke=\"#555555\" stroke-width=\"1.2\" stroke-dasharray=\"6 4\"");
}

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

// A reference line's label, drawn over the series with a white halo.
std::string reference_label_svg(Point at, const std::string& label) {
  if (label.empty()) return "";
  return svg_text(at.x, at.y, label,
                  "text-anchor=\"end\" font-size=\"11\" fill=\"#444\" stroke=\"#ffffff\" stroke-width=\"3\" "
                  "paint-order=\"stroke\"");
}

Extent series_extent_x(const Plot& p) {
  Extent e;
  for (const Series& v : p.series) e = extent_of(v.x, p.x.scale, e);
  for (const Band& b : p.bands) e = extent_of({b.x0, b.x1}, p.x.scale, e);
  return e;
}

// A band's visible part as a rectangle over the plot's height, light enough
// for the series to read through it; its label at the top, inside the frame,
// with a white halo where a series passes under it.
std::string band_svg(const Band& b, const AxisMap& ax, const Rect& r) {
  const auto a = screen(ax, b.x0, r.x0, r.x1), c = screen(ax, b.x1, r.x0, r.x1);
  if (!a || !c) return "";
  const double x0 = std::clamp(std::min(*a, *c), r.x0, r.x1), x1 = std::clamp(std::max(*a, *c), r.x0, r.x1);
  if (x1 <= x0) return "";
  std::string out = "<rect class=\"band\" x=\"" + px(x0) + "\" y=\"" + px(r.y0) + "\" width=\"" + px(x1 - x0) +
                    "\" height=\"" + px(r.y1 - r.y0) + "\" fill=\"" + palette(b.colour) + "\" fill-opacity=\"0.12\"/>\n";
  if (!b.label.empty())
    out += svg_text((x0 + x1) / 2, r.y0 + 14, b.label,
                    std::string("class=\"band-label\" text-anchor=\"middle\" font-size=\"11\" fill=\"") + palette(b.colour) +
                        "\" stroke=\"#ffffff\" stroke-width=\"3\" paint-order=\"stroke\"");
  return out;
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

std::string svg_plot(const Plot& p) {
  const AxisMap ax = make_axis(p.x.scale, p.x.range, series_extent_x(p), p.x.tick_step);
  const AxisMap ay = make_axis(p.y.scale, p.y.range, series_extent_y(p), p.y.tick_step);
  const double legend_w = legend_width(p.series);
  const Rect r{std::max(56.0, 34 + max_label_width(ay.ticks, 11)), p.title.empty() ? 16.0 : 38.0,
               p.width - (legend_w > 0 ? legend_w + 26 : 20), p.height - 50.0};
  std::string out = svg_open(p.width, p.height);
  if (r.x1 - r.x0 < 20 || r.y1 - r.y0 < 20) return out + svg_title(p.title, p.width) + "</svg>\n";

  const std::string major_grid = "stroke=\"#e4e4e4\" stroke-width=\"1\"", minor_grid = "stroke=\"#f2f2f2\" stroke-width=\"1\"";
  for (const Band& b : p.bands) out += band_svg(b, ax, r);
  std::string ticks;
  for (const Tick& t : ax.ticks) {
    const double x = *screen(ax, t.value, r.x0, r.x1);
    out += svg_line({x, r.y0}, {x, r.y1}, t.major ? major_grid : minor_grid);
    ticks += svg_line({x, r.y1}, {x, r.y1 + (t.major ? 5 : 3)}, "stroke=\"#333333\"");
    if (!t.label.empty())
      ticks += svg_text(x, r.y1 + 18, t.label, "class=\"x-tick\" text-anchor=\"middle\" font-size=\"11\" fill=\"#333\"");
  }
  for (const Tick& t : ay.ticks) {
    const double y = *screen(ay, t.value, r.y1, r.y0);
    out += svg_line({r.x0, y}, {r.x1, y}, t.major ? major_grid : minor_grid);
    ticks += svg_line({r.x0 - (t.major ? 5 : 3), y}, {r.x0, y}, "stroke=\"#333333\"");
    if (!t.label.empty())
      ticks += svg_text(r.x0 - 8, y + 4, t.label, "class=\"y-tick\" text-anchor=\"end\" font-size=\"11\" fill=\"#333\"");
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
  out += svg_text((r.x0 + r.x1) / 2, p.height - 12.0, p.x.label, "text-anchor=\"middle\" font-size=\"13\" fill=\"#222\"");
  const std::string cy = px((r.y0 + r.y1) / 2);
  out += "<text x=\"0\" y=\"0\" transform=\"translate(16 " + cy +
         ") rotate(-90)\" text-anchor=\"middle\" font-size=\"13\" fill=\"#222\">" + xml_escape(p.y.label) + "</text>\n";
  out += svg_title(p.title, p.width) + legend(p.series, r.x1 + 14, r.y0);
  return out + "</svg>\n";
}

void write_svg_plot(const std::string& path, const Plot& p) { write_file_atomically(path, svg_plot(p)); }

}  // namespace nefbm
