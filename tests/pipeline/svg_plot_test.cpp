#include "reports/svg_plot.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <regex>
#include <set>

#include <gtest/gtest.h>

#include "image/png_file.h"
#include "support/temp_files.h"

namespace nefbm {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// A tiny well-formedness check: tags balance, attribute quotes close, and
// every '&' starts one of XML's five entities. "" when fine, else the problem.
std::string xml_problem(const std::string& s) {
  std::vector<std::string> open;
  size_t i = 0;
  while (i < s.size()) {
    if (s[i] == '&') {
      static const std::regex entity("^&(amp|lt|gt|quot|apos);");
      if (!std::regex_search(s.substr(i, 8), entity)) return "bare & at " + std::to_string(i);
      ++i;
      continue;
    }
    if (s[i] == '>') return "bare > at " + std::to_string(i);
    if (s[i] != '<') {
      ++i;
      continue;
    }
    if (s.compare(i, 2, "<?") == 0) {
      const size_t e = s.find("?>", i);
      if (e == std::string::npos) return "unclosed <?";
      i = e + 2;
      continue;
    }
    size_t e = i + 1;
    char quote = 0;
    for (; e < s.size(); ++e) {
      if (quote) {
        if (s[e] == quote) quote = 0;
        else if (s[e] == '<') return "< inside an attribute at " + std::to_string(e);
      } else if (s[e] == '"' || s[e] == '\'') {
        quote = s[e];
      } else if (s[e] == '>') {
        break;
      }
    }
    if (e >= s.size()) return "unclosed tag at " + std::to_string(i);
    const std::string tag = s.substr(i + 1, e - i - 1);
    const bool closing = !tag.empty() && tag[0] == '/';
    const bool self = !tag.empty() && tag.back() == '/';
    std::string name;
    for (char c : tag.substr(closing ? 1 : 0))
      if (std::isalnum(static_cast<unsigned char>(c)) || c == ':' || c == '-') name += c;
      else break;
    if (name.empty()) return "tag without a name at " + std::to_string(i);
    if (closing) {
      if (open.empty() || open.back() != name) return "</" + name + "> does not close " + (open.empty() ? "anything" : open.back());
      open.pop_back();
    } else if (!self) {
      open.push_back(name);
    }
    i = e + 1;
  }
  return open.empty() ? "" : "unclosed <" + open.back() + ">";
}

bool has_nan_or_inf(const std::string& s) {
  std::string lower(s);
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
  return lower.find("nan") != std::string::npos || lower.find("inf") != std::string::npos;
}

// The labels of the ticks of one axis class ("x-tick", "y-tick", "r-tick", "angle-tick").
std::vector<std::string> tick_labels(const std::string& svg, const std::string& cls) {
  std::vector<std::string> out;
  const std::regex re("class=\"" + cls + "\"[^>]*>([^<]*)</text>");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), re); it != std::sregex_iterator(); ++it)
    out.push_back((*it)[1]);
  return out;
}

bool contains(const std::vector<std::string>& v, const std::string& s) { return std::find(v.begin(), v.end(), s) != v.end(); }

int count(const std::string& s, const std::string& what) {
  int n = 0;
  for (size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
  return n;
}

Series line_series(std::string name, std::vector<double> x, std::vector<double> y) {
  Series s;
  s.name = std::move(name);
  s.x = std::move(x);
  s.y = std::move(y);
  return s;
}

void expect_clean(const std::string& svg) {
  EXPECT_EQ(xml_problem(svg), "");
  EXPECT_FALSE(has_nan_or_inf(svg));
  EXPECT_NE(svg.find("viewBox=\"0 0 "), std::string::npos);
  EXPECT_NE(svg.find("font-family=\"sans-serif\""), std::string::npos);
  EXPECT_EQ(svg.find("href"), std::string::npos);  // no external references
}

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
  EXPECT_EQ(valid_utf8("ok \xC3\xA9 \xE2\x80\xA6"), "ok \xC3\xA9 \xE2\x80\xA6");
  EXPECT_EQ(valid_utf8("a\xFF" "b"), "a\xEF\xBF\xBD" "b");
  EXPECT_EQ(valid_utf8("\xC0\xAF"), "\xEF\xBF\xBD\xEF\xBF\xBD");  // overlong '/'
  EXPECT_EQ(valid_utf8("\xED\xA0\x80"), "\xEF\xBF\xBD\xEF\xBF\xBD\xEF\xBF\xBD");  // a surrogate
  EXPECT_EQ(valid_utf8("\xE2\x80"), "\xEF\xBF\xBD\xEF\xBF\xBD");  // truncated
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

TEST(SvgPlot, PolarPlotOfALobe) {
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

TEST(SvgPlot, WritesTheFile) {
  test::TempDir dir("svg_plot");
  Plot p;
  p.series = {line_series("s", {0, 1}, {1, 2})};
  write_svg_plot(dir.path + "/sub/p.svg", p);
  EXPECT_EQ(test::read_bytes(dir.path + "/sub/p.svg"), svg_plot(p));
}

TEST(HeatMap, WritesAColourMappedPngWithItsBar) {
  test::TempDir dir("heat_map");
  HeatMap h;
  h.title = "a map";
  h.value_label = "value (1/sr)";
  h.columns = 4;
  h.rows = 3;
  h.values = {1, 10, 100, 1000, kNaN, 0, -1, 5, 2, 3, kInf, 1000};
  h.scale = Scale::log10;
  h.cell_pixels = 10;
  h.disc = true;
  h.marks = {{3.5, 2.5, "here"}};
  const std::string path = dir.path + "/h.png";
  write_heat_map_png(path, h);
  const Image img = read_png(path, false);
  EXPECT_GT(img.width, 40 + 40);  // the map and its bar
  EXPECT_GT(img.height, 30);
  const int top = 40, left = 14;
  auto code = [&](int x, int y, int c) { return std::lround(255 * img.at(x, y)[c]); };
  // Cell (0, 0) holds the minimum (viridis purple), cell (3, 0) the maximum (yellow).
  EXPECT_EQ(code(left + 5, top + 5, 0), 68);
  EXPECT_EQ(code(left + 5, top + 5, 2), 84);
  EXPECT_EQ(code(left + 35, top + 5, 0), 253);
  EXPECT_EQ(code(left + 35, top + 5, 1), 231);
  // No data (NaN, 0 and -1 on a log scale) stays white.
  for (int cx : {0, 1, 2}) EXPECT_EQ(code(left + 10 * cx + 2, top + 12, 1), 255) << cx;
  const std::string bytes = test::read_bytes(path);
  write_heat_map_png(path, h);
  EXPECT_EQ(test::read_bytes(path), bytes);  // deterministic

  h.values.pop_back();
  EXPECT_THROW(write_heat_map_png(path, h), std::invalid_argument);
}

TEST(HeatMap, FlatAndEmptyMapsAreDrawn) {
  test::TempDir dir("heat_map");
  HeatMap h;
  h.columns = h.rows = 2;
  h.values = {3, 3, 3, 3};
  write_heat_map_png(dir.path + "/flat.png", h);
  h.values.assign(4, kNaN);
  h.scale = Scale::log10;
  write_heat_map_png(dir.path + "/empty.png", h);
  EXPECT_GT(read_png(dir.path + "/flat.png", false).width, 2);
  EXPECT_GT(read_png(dir.path + "/empty.png", false).width, 2);
}

}  // namespace nefbm
