#include "reports/polar_plot.h"

#include <algorithm>
#include <cmath>

#include "io/atomic_file.h"
#include "reports/polyline.h"
#include "reports/svg_writer.h"
#include "util/angle.h"

namespace nefbm {

std::string svg_polar_plot(const PolarPlot& p) {
  Extent data;
  for (const Series& s : p.series) data = extent_of(s.y, p.radius_scale, data);
  if (data && p.radius_scale == Scale::linear) data->first = std::min(data->first, 0.0);
  const AxisMap ar = make_axis(p.radius_scale, p.radius_range, data, 0.0);
  const double legend_w = legend_width(p.series);
  const double top = p.title.empty() ? 16.0 : 38.0;
  const double avail_w = p.width - 20 - (legend_w > 0 ? legend_w + 26 : 20);
  const double radius = std::min(avail_w / 2 - 30, p.height - top - 74.0);
  if (radius < 20) return svg_open(p.width, p.height) + svg_title(p.title, p.width) + "</svg>\n";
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
    out += svg_line(c, polar(a, radius), "stroke=\"#e4e4e4\"");
    if (a % 30 == 0) {
      const Point l = polar(a, radius + 14);
      out += svg_text(l.x, l.y + 4, std::to_string(a) + "°",
                  "class=\"angle-tick\" text-anchor=\"middle\" font-size=\"11\" fill=\"#333\"");
    }
  }
  for (const Tick& t : ar.ticks) {
    const double r = std::clamp(ar.t(t.value), 0.0, 1.0) * radius;
    if (r <= 0 || !t.major) continue;  // minor rings would crowd the picture
    out += ring(r, "stroke=\"#d8d8d8\"");
    if (!t.label.empty())
      out += svg_text(c.x + r, c.y + 15, t.label, "class=\"r-tick\" text-anchor=\"middle\" font-size=\"10\" fill=\"#333\"");
  }
  for (const PolarRay& ray : p.rays)
    if (std::isfinite(ray.angle_deg) && std::fabs(ray.angle_deg) <= 90)
      out += svg_line(c, polar(ray.angle_deg, radius),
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
      SvgPathBuilder path(bounds);
      for (size_t k = 0; k < n; ++k) path.point(at(k));
      if (const std::string d = path.d(); !d.empty()) out += "<path d=\"" + d + "\" " + stroke_attrs(s, i, colour) + "/>\n";
    }
    if (s.marks != Marks::line)
      for (size_t k = 0; k < n; ++k)
        if (const auto q = at(k)) out += marker(*q, colour);
  }
  out += ring(radius, "stroke=\"#333333\"") + svg_line({c.x - radius, c.y}, {c.x + radius, c.y}, "stroke=\"#333333\"");
  out += svg_text(c.x, c.y + 34, p.radius_label, "text-anchor=\"middle\" font-size=\"13\" fill=\"#222\"");
  out += svg_title(p.title, p.width) + legend(p.series, 20 + avail_w + 14, top);
  return out + "</svg>\n";
}

void write_svg_plot(const std::string& path, const PolarPlot& p) { write_file_atomically(path, svg_polar_plot(p)); }

}  // namespace nefbm
