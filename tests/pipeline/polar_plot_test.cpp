#include "reports/polar_plot.h"

#include <cmath>
#include <limits>
#include <regex>

#include <gtest/gtest.h>

#include "support/svg_checks.h"

namespace nefbm {

using test::contains;
using test::expect_clean;
using test::line_series;
using test::tick_labels;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace

TEST(PolarPlot, ALobeOnALogOrLinearRadius) {
  PolarPlot p;
  p.title = "lobe";
  p.radius_label = "BRDF x cos theta_r (1/sr)";
  p.radius_scale = Scale::log10;
  Series s;
  s.name = "theta_i = 30 deg";
  for (int a = -90; a <= 90; ++a) {
    s.x.push_back(a);
    s.y.push_back(a == 90 ? 0.0 : 0.1 + 10 * std::exp(-(a - 30) * (a - 30) / 20.0));
  }
  s.x.push_back(kNaN);
  s.y.push_back(1);
  p.series = {s};
  p.rays = {{-30, 0}};
  const std::string svg = svg_polar_plot(p);
  expect_clean(svg);
  EXPECT_EQ(tick_labels(svg, "angle-tick"),
            (std::vector<std::string>{"-90°", "-60°", "-30°", "0°", "30°", "60°", "90°"}));
  EXPECT_TRUE(contains(tick_labels(svg, "r-tick"), "10"));
  EXPECT_NE(svg.find("<path d=\"M"), std::string::npos);

  p.radius_scale = Scale::linear;
  p.series = {line_series("flat", {-10, 10}, {0.3, 0.3})};
  expect_clean(svg_polar_plot(p));
  p.series = {line_series("nothing", {}, {})};
  expect_clean(svg_polar_plot(p));
}

}  // namespace nefbm
