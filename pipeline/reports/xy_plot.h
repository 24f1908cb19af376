#pragma once
// An x-y plot as SVG: series on linear or log10 axes with error bars and
// dashed reference lines, a legend at the right. Non-finite points, and
// points <= 0 on a log axis, are dropped from their series (a line breaks
// there): no NaN or Inf ever reaches the file.

#include <string>
#include <utility>
#include <vector>

#include "reports/plot_axis.h"
#include "reports/plot_series.h"

namespace nefbm {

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

// A shaded span of x across the plot, under the series, with its label at the
// top: a channel's wavelength band, say.
struct Band {
  double x0 = 0.0, x1 = 0.0;  // in x's units; either order
  std::string label;
  int colour = kBlack;  // palette index
};

struct Plot {
  std::string title;
  PlotAxis x, y;
  std::vector<Series> series;
  // Horizontal lines count toward an automatic y range (albedo 1 stays in view).
  std::vector<ReferenceLine> references;
  std::vector<Band> bands;  // count toward an automatic x range
  int width = 760, height = 460;  // px
};

std::string svg_plot(const Plot& p);

// The plot's SVG, written atomically (write_file_atomically).
void write_svg_plot(const std::string& path, const Plot& p);

}  // namespace nefbm
