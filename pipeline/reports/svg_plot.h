#pragma once
// Small standalone plots for the reports: series on linear or log10 axes with
// error bars and dashed reference lines, a polar variant for lobe pictures
// (both SVG), and a heat map with its colour bar (PNG).
//
// The SVG has width/height and a viewBox, generic sans-serif fonts, a fixed
// colour-blind-safe palette (Okabe and Ito), no external references, and
// escaped text. Non-finite points, and points <= 0 on a log axis, are dropped
// from their series (a line breaks there): no NaN or Inf ever reaches the file.

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace nefbm {

enum class Scale { linear, log10 };

// Indices into the palette: blue, vermillion, bluish green, reddish purple,
// orange, sky blue, black, grey. Larger indices wrap around.
inline constexpr int kPaletteSize = 8;
inline constexpr int kBlack = 6;

struct PlotAxis {
  std::string label;  // with units, e.g. "theta_i (deg)"
  Scale scale = Scale::linear;
  // Fixed [lo, hi] with lo < hi (both > 0 on a log axis); otherwise the
  // data's extent widened to round ticks: 1-2-5 steps, or whole decades.
  std::optional<std::pair<double, double>> range;
  double tick_step = 0.0;  // linear axes: major tick spacing in axis units; 0 = automatic
};

enum class Marks { line, points, line_points };
enum class Dash { solid, dashed, dotted };

struct Series {
  std::string name;  // legend entry; "" for none. A series with no points still gets one (a key for a style)
  std::vector<double> x, y;
  Marks marks = Marks::line;
  Dash dash = Dash::solid;
  int colour = -1;  // palette index; -1: the series' position in the plot
  // Optional y error bars from y - err_low to y + err_high, one value a point;
  // err_high empty with err_low given: symmetric.
  std::vector<double> err_low, err_high;
};

// A dashed grey line across the plot with its label at the right end.
struct ReferenceLine {
  std::string label;
  bool horizontal = true;
  double x0 = 0.0, y0 = 0.0;  // horizontal: y = y0; otherwise through (x0, y0)
  // Slope in the axes' own coordinates: decades per decade on log-log, so
  // slope -1 is y proportional to 1/x.
  double slope = 0.0;

  static ReferenceLine at_y(double y, std::string label) { return {std::move(label), true, 0.0, y, 0.0}; }
  static ReferenceLine through(double x, double y, double slope, std::string label) {
    return {std::move(label), false, x, y, slope};
  }
};

struct Plot {
  std::string title;
  PlotAxis x, y;
  std::vector<Series> series;
  // Horizontal lines count toward an automatic y range (albedo 1 stays in view).
  std::vector<ReferenceLine> references;
  int width = 760, height = 460;  // px
};

// A dashed spoke from the centre to the rim of a polar plot, e.g. toward a source.
struct PolarRay {
  double angle_deg;
  int colour;
};

// The upper half plane: angle from the normal in degrees, -90 (left) to 90
// (right), radius = value. Series x holds angles (points outside [-90, 90] are
// dropped), y the values. Values outside the radius range are drawn at the
// centre or on the rim. The SVG is `width` wide and at most `height` tall:
// cropped below the half disc.
struct PolarPlot {
  std::string title;
  std::string radius_label;  // with units
  Scale radius_scale = Scale::linear;
  std::optional<std::pair<double, double>> radius_range;  // at the centre and on the rim; else automatic (linear from 0)
  std::vector<Series> series;
  std::vector<PolarRay> rays;
  int width = 760, height = 460;  // px
};

std::string svg_plot(const Plot& p);
std::string svg_polar_plot(const PolarPlot& p);

// The plot's SVG, written atomically (write_file_atomically).
void write_svg_plot(const std::string& path, const Plot& p);
void write_svg_plot(const std::string& path, const PolarPlot& p);

// A labelled spot on a heat map, in grid units: (0, 0) is the top-left corner
// of cell (0, 0), (columns, rows) the bottom-right corner of the last.
struct HeatMapMark {
  double x, y;
  std::string label;
};

// A grid of values as colours (viridis), with a colour bar. Non-finite values,
// and values <= 0 on a log scale, are "no data" and left white.
struct HeatMap {
  std::string title;
  std::string value_label;  // the colour bar's, with units
  int columns = 0, rows = 0;
  std::vector<double> values;  // rows x columns, row-major, row 0 at the top
  Scale scale = Scale::linear;
  std::optional<std::pair<double, double>> range;  // else the data's extent
  int cell_pixels = 1;  // each cell drawn as a square of this many pixels a side
  bool disc = false;    // outline the inscribed disc (a projected hemisphere)
  std::vector<HeatMapMark> marks;
};

// An 8-bit RGB PNG: title, the map, the colour bar with its ticks. Atomic.
// Throws std::invalid_argument for an empty grid or values.size() != rows x
// columns, std::runtime_error naming the path if it cannot be written.
void write_heat_map_png(const std::string& path, const HeatMap& h);

// `text` as valid UTF-8: each byte that neither starts nor continues a
// well-formed sequence becomes U+FFFD. For SVG text and the contact sheet's labels.
std::string valid_utf8(std::string_view text);

}  // namespace nefbm
