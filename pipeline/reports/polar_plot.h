#pragma once
// A polar plot as SVG, for lobe pictures: the upper half plane, angle from the
// normal in degrees, -90 (left) to 90 (right), radius = value.

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "reports/plot_axis.h"
#include "reports/plot_series.h"

namespace nefbm {

// A dashed spoke from the centre to the rim, e.g. toward a source.
struct PolarRay {
  double angle_deg;
  int colour;  // palette index
};

// Series x holds angles (points outside [-90, 90] and non-finite ones are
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

std::string svg_polar_plot(const PolarPlot& p);

// The plot's SVG, written atomically (write_file_atomically).
void write_svg_plot(const std::string& path, const PolarPlot& p);

}  // namespace nefbm
