#include "reports/xy_plot.h"

#include <cmath>
#include <limits>
#include <regex>

#include <gtest/gtest.h>

#include "support/svg_checks.h"
#include "support/temp_files.h"

namespace nefbm {

using test::contains;
using test::count;
using test::expect_clean;
using test::line_series;
using test::tick_labels;
using test::xml_problem;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

TEST(SvgPlot, WellFormedAndFiniteWithAwkwardData) {
  Plot p;
  p.title = "error against time";
  p.x = {"seconds (s)", Scale::log10, std::nullopt, 0.0};
  p.y = {"relMSE (dimensionless)", Scale::log10, std::nullopt, 0.0};
  Series a = line_series("mis", {1, 2, 4, 8, kNaN, 32, 64}, {1, 0.5, kInf, 0.12, 0.06, -1, 0.015});
  a.marks = Marks::line_points;
  a.err_low = {0.1, 0.6, 0.1, 0.01, 0.01, 0.01, 0.001};  // the second runs below 0
  Series b = line_series("brdf", {1, 2, 4}, {2, 1, 0.5});
  b.dash = Dash::dashed;
  b.err_low = {0.1, 0.1, 0.1};
  b.err_high = {0.5, 0.5, 0.5};
  p.series = {a, b};
  p.references = {ReferenceLine::through(1, 1, -1, "slope -1"), ReferenceLine::at_y(1.0, "one")};
  const std::string svg = svg_plot(p);
  expect_clean(svg);
  EXPECT_NE(svg.find(">slope -1</text>"), std::string::npos);
  EXPECT_NE(svg.find(">one</text>"), std::string::npos);
  EXPECT_NE(svg.find(">mis</text>"), std::string::npos);
  EXPECT_NE(svg.find("stroke-dasharray"), std::string::npos);
}

// A horizontal reference line on an automatic range lies strictly inside the
// frame: a sweep's target of 0.01 was the log axis's floor, drawn on the frame.
TEST(SvgPlot, AReferenceLineIsNeverOnTheFrame) {
  for (const Scale scale : {Scale::log10, Scale::linear}) {
    for (const double target : {0.01, 1.0}) {
      Plot p;
      p.x = {"x", Scale::linear, std::nullopt, 0.0};
      p.y = {"y", scale, std::nullopt, 0.0};
      Series a;
      a.name = "error";
      a.x = {1, 2, 3};
      a.y = target < 1 ? std::vector<double>{0.5, 0.1, 0.02} : std::vector<double>{0.2, 0.5, 0.9};
      p.series = {a};
      p.references = {ReferenceLine::at_y(target, "target")};
      const std::string svg = svg_plot(p);
      std::smatch line, frame;
      ASSERT_TRUE(std::regex_search(svg, line, std::regex("<line x1=\"[^\"]+\" y1=\"([^\"]+)\"[^>]*stroke-dasharray=\"6 4\"")));
      ASSERT_TRUE(std::regex_search(svg, frame, std::regex("<rect x=\"[^\"]+\" y=\"([^\"]+)\" width=\"[^\"]+\" height=\"([^\"]+)\" fill=\"none\" stroke=\"#333333\"")));
      const double y = std::stod(line[1]), top = std::stod(frame[1]), bottom = top + std::stod(frame[2]);
      EXPECT_GT(y, top + 2) << (scale == Scale::log10 ? "log " : "linear ") << target;
      EXPECT_LT(y, bottom - 2) << (scale == Scale::log10 ? "log " : "linear ") << target;
    }
  }
}

// Labels of reference lines a few pixels apart are moved apart, never printed
// over each other; a ninth series coloured by position is dashed, not a copy
// of the first.
TEST(SvgPlot, CloseReferenceLabelsAndManySeriesStayTellable) {
  Plot p;
  p.x = {"x", Scale::linear, std::nullopt, 0.0};
  p.y = {"y", Scale::log10, std::nullopt, 0.0};
  for (int i = 0; i < 9; ++i) {
    Series a;
    a.name = "s" + std::to_string(i);
    a.x = {1, 2};
    a.y = {0.5 + 0.1 * i, 2.0};
    p.series.push_back(a);
  }
  p.references = {ReferenceLine::at_y(1.0, "albedo 1"), ReferenceLine::at_y(1.01, "paper"), ReferenceLine::at_y(1.03, "DHR")};
  const std::string svg = svg_plot(p);
  std::vector<double> ys;
  const std::regex label("<text x=\"[^\"]+\" y=\"([^\"]+)\"[^>]*fill=\"#444\"");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), label); it != std::sregex_iterator(); ++it)
    ys.push_back(std::stod((*it)[1]));
  ASSERT_EQ(ys.size(), 3u);
  std::sort(ys.begin(), ys.end());
  EXPECT_GE(ys[1] - ys[0], 11.5);
  EXPECT_GE(ys[2] - ys[1], 11.5);
  // The first and the ninth share a colour; only the ninth is dashed.
  std::smatch first, ninth;
  ASSERT_TRUE(std::regex_search(svg, first, std::regex("<path d=\"[^\"]+\" fill=\"none\" stroke=\"#0072B2\"[^/]*/>")));
  EXPECT_EQ(first.str().find("dasharray"), std::string::npos) << first.str();
  const std::string rest = first.suffix();
  ASSERT_TRUE(std::regex_search(rest, ninth, std::regex("<path d=\"[^\"]+\" fill=\"none\" stroke=\"#0072B2\"[^/]*/>")));
  EXPECT_NE(ninth.str().find("stroke-dasharray=\"7 4\""), std::string::npos) << ninth.str();
}

TEST(SvgPlot, LogAxisTicksAtDecadesWithMinorTicks) {
  Plot p;
  p.x = {"x", Scale::linear, std::nullopt, 0.0};
  p.y = {"y", Scale::log10, std::nullopt, 0.0};
  p.series = {line_series("s", {0, 1, 2, 3, 4}, {0.01, 0.1, 1, 10, 100})};
  const std::string svg = svg_plot(p);
  expect_clean(svg);
  EXPECT_EQ(tick_labels(svg, "y-tick"), (std::vector<std::string>{"0.01", "0.1", "1", "10", "100"}));
  // 2..9 in each of the four decades, as short unlabelled ticks.
  EXPECT_EQ(count(svg, "stroke=\"#f2f2f2\""), 4 * 8);

  p.series = {line_series("wide", {0, 1}, {3e-7, 2e3})};
  const std::vector<std::string> wide = tick_labels(svg_plot(p), "y-tick");
  // Twelve decades from 10^-7 to 10^4: every second one labelled.
  EXPECT_EQ(wide, (std::vector<std::string>{"10⁻⁶", "10⁻⁴", "10⁻²", "10⁰", "10²", "10⁴"}));
}

TEST(SvgPlot, LogAxisWithinOneDecadeStillHasLabels) {
  Plot p;
  p.y = {"y", Scale::log10, std::pair{2.0, 9.0}, 0.0};
  p.series = {line_series("s", {0, 1}, {3, 4})};
  const std::vector<std::string> labels = tick_labels(svg_plot(p), "y-tick");
  EXPECT_GE(labels.size(), 2u);
  EXPECT_TRUE(contains(labels, "2"));
  EXPECT_TRUE(contains(labels, "5"));
}

TEST(SvgPlot, EscapesText) {
  Plot p;
  p.title = "a < b & c";
  p.x.label = "x \"quoted\" > y";
  p.series = {line_series("R&D <1>", {0, 1}, {0, 1})};
  const std::string svg = svg_plot(p);
  expect_clean(svg);
  EXPECT_NE(svg.find("a &lt; b &amp; c"), std::string::npos);
  EXPECT_NE(svg.find("R&amp;D &lt;1&gt;"), std::string::npos);
  EXPECT_NE(svg.find("x &quot;quoted&quot; &gt; y"), std::string::npos);
  EXPECT_EQ(svg.find("a < b"), std::string::npos);
}

TEST(SvgPlot, InvalidUtf8AndControlCharactersAreReplaced) {
  Plot p;
  p.title = "bad\xFF\x01title";
  EXPECT_EQ(xml_problem(svg_plot(p)), "");
  EXPECT_NE(svg_plot(p).find("bad\xEF\xBF\xBD title"), std::string::npos);
}

TEST(SvgPlot, SeriesWithNothingPositiveOnALogAxisDrawsNoPath) {
  Plot p;
  p.y = {"y", Scale::log10, std::nullopt, 0.0};
  p.series = {line_series("non-positive", {0, 1, 2}, {0, -1, -5})};
  const std::string svg = svg_plot(p);
  expect_clean(svg);
  EXPECT_EQ(svg.find("<path"), std::string::npos);
  EXPECT_EQ(svg.find("<circle"), std::string::npos);
  EXPECT_NE(svg.find(">non-positive</text>"), std::string::npos);  // still in the legend
  EXPECT_EQ(tick_labels(svg, "y-tick"), (std::vector<std::string>{"1", "10"}));
}

TEST(SvgPlot, OnePointSeriesIsDrawnWithASensibleRange) {
  Plot p;
  p.series = {line_series("one", {3}, {4})};
  const std::string svg = svg_plot(p);
  expect_clean(svg);
  EXPECT_EQ(count(svg, "<circle"), 1);  // an isolated point of a line gets a marker
  EXPECT_EQ(tick_labels(svg, "y-tick"), (std::vector<std::string>{"3.6", "3.8", "4.0", "4.2", "4.4"}));
  EXPECT_TRUE(contains(tick_labels(svg, "x-tick"), "3.0"));
}

TEST(SvgPlot, ConstantSeriesGetsARange) {
  Plot p;
  p.series = {line_series("zero", {0, 1, 2}, {0, 0, 0})};
  std::string svg = svg_plot(p);
  expect_clean(svg);
  EXPECT_EQ(tick_labels(svg, "y-tick"), (std::vector<std::string>{"-1.0", "-0.5", "0", "0.5", "1.0"}));
  p.y.scale = Scale::log10;
  p.series = {line_series("five", {0, 1, 2}, {5, 5, 5})};
  svg = svg_plot(p);
  expect_clean(svg);
  EXPECT_EQ(tick_labels(svg, "y-tick"), (std::vector<std::string>{"1", "10"}));
  EXPECT_NE(svg.find("<path"), std::string::npos);
}

TEST(SvgPlot, TickLabelsCarryTheDecimalsOfTheirStep) {
  Plot p;
  p.x = {"x", Scale::linear, std::pair{0.0, 1.0}, 0.25};
  p.series = {line_series("s", {0, 1}, {1e17, 1e17})};  // a huge constant: a range, no endless tick loop
  const std::string svg = svg_plot(p);
  expect_clean(svg);
  EXPECT_EQ(tick_labels(svg, "x-tick"), (std::vector<std::string>{"0", "0.25", "0.50", "0.75", "1.00"}));
  EXPECT_GE(tick_labels(svg, "y-tick").size(), 3u);
}

TEST(SvgPlot, FixedRangesClipLinesToThePlotArea) {
  Plot p;
  p.x = {"theta (deg)", Scale::linear, std::pair{0.0, 90.0}, 30.0};
  p.y = {"v", Scale::linear, std::pair{0.0, 1.0}, 0.0};
  p.series = {line_series("wild", {-100, 0, 45, 90, 1e300}, {-1e308, 0.5, 40, 0.2, 1e300})};
  const std::string svg = svg_plot(p);
  expect_clean(svg);
  EXPECT_EQ(tick_labels(svg, "x-tick"), (std::vector<std::string>{"0", "30", "60", "90"}));
  const std::regex path("<path d=\"([^\"]*)\"");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(svg, m, path));
  const std::string d = m[1];
  const std::regex number("-?[0-9]+\\.[0-9]+");
  for (auto it = std::sregex_iterator(d.begin(), d.end(), number); it != std::sregex_iterator(); ++it) {
    const double v = std::stod((*it)[0]);
    EXPECT_GE(v, 0.0);
    EXPECT_LE(v, p.width);
  }
}

TEST(SvgPlot, WritesTheFile) {
  test::TempDir dir("svg_plot");
  Plot p;
  p.series = {line_series("s", {0, 1}, {1, 2})};
  write_svg_plot(dir.path + "/sub/p.svg", p);
  EXPECT_EQ(test::read_bytes(dir.path + "/sub/p.svg"), svg_plot(p));
}

// Bands lie inside the frame, widen an automatic x range to hold them, and
// are left out where a fixed range does not reach them.
TEST(SvgPlot, BandsAreShadedSpansInsideTheFrame) {
  Plot p;
  p.series = {line_series("s", {0.45, 0.5}, {1, 2})};
  p.bands = {{0.6, 0.7, "R", 1}, {0.5, 0.4, "B", 0}};
  std::string svg = svg_plot(p);
  expect_clean(svg);
  EXPECT_EQ(count(svg, "<rect class=\"band\""), 2);
  EXPECT_NE(svg.find(">R</text>"), std::string::npos);
  EXPECT_TRUE(contains(tick_labels(svg, "x-tick"), "0.70"));  // the range grew to the R band
  p.x.range = std::pair{0.0, 0.55};
  svg = svg_plot(p);
  EXPECT_EQ(count(svg, "<rect class=\"band\""), 1);  // R lies past the range's end
  EXPECT_EQ(svg.find(">R</text>"), std::string::npos);
  p.bands.clear();
  EXPECT_EQ(svg_plot(p).find("band"), std::string::npos);
}

}  // namespace nefbm
