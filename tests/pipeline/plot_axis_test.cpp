#include "reports/plot_axis.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace nefbm {

namespace {

std::vector<std::string> labels(const AxisMap& a) {
  std::vector<std::string> out;
  for (const Tick& t : a.ticks)
    if (!t.label.empty()) out.push_back(t.label);
  return out;
}

int minor_ticks(const AxisMap& a) {
  int n = 0;
  for (const Tick& t : a.ticks) n += !t.major;
  return n;
}

}  // namespace

TEST(PlotAxis, AutomaticRangesReachRoundTicks) {
  const AxisMap a = make_axis(Scale::linear, std::nullopt, std::pair{0.3, 9.2}, 0.0);
  EXPECT_DOUBLE_EQ(a.lo, 0.0);
  EXPECT_DOUBLE_EQ(a.hi, 10.0);
  EXPECT_EQ(labels(a), (std::vector<std::string>{"0", "2", "4", "6", "8", "10"}));
  const AxisMap q = make_axis(Scale::linear, std::pair{0.0, 1.0}, std::nullopt, 0.25);
  EXPECT_EQ(labels(q), (std::vector<std::string>{"0", "0.25", "0.50", "0.75", "1.00"}));
  const AxisMap l = make_axis(Scale::log10, std::nullopt, std::pair{0.02, 30.0}, 0.0);
  EXPECT_DOUBLE_EQ(l.lo, 0.01);
  EXPECT_DOUBLE_EQ(l.hi, 100.0);
  EXPECT_DOUBLE_EQ(l.t(1.0), 0.5);
  EXPECT_EQ(minor_ticks(l), 4 * 8);  // 2..9 in each decade
}

TEST(PlotAxis, AnInvalidFixedRangeIsIgnored) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const auto& fixed : {std::pair{1.0, 1.0}, std::pair{2.0, 1.0}, std::pair{nan, 1.0}}) {
    const AxisMap a = make_axis(Scale::linear, fixed, std::pair{3.1, 3.9}, 0.0);
    EXPECT_LE(a.lo, 3.1);
    EXPECT_GE(a.hi, 3.9);
    EXPECT_LT(a.hi - a.lo, 2.0);
  }
  const AxisMap l = make_axis(Scale::log10, std::pair{0.0, 10.0}, std::pair{2.0, 5.0}, 0.0);
  EXPECT_DOUBLE_EQ(l.lo, 1.0);
  EXPECT_DOUBLE_EQ(l.hi, 10.0);
}

TEST(PlotAxis, ExtentsSkipWhatTheAxisCannotPlace) {
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(extent_of({-1, 0, 5, inf}, Scale::log10), (std::pair{5.0, 5.0}));
  EXPECT_EQ(extent_of({-1, 0, 5, inf}, Scale::linear), (std::pair{-1.0, 5.0}));
  EXPECT_FALSE(extent_of({0, -2}, Scale::log10));
  EXPECT_FALSE(plottable(1e301, Scale::linear));
  EXPECT_FALSE(plottable(1e-301, Scale::log10));
}

TEST(PlotAxis, ScreenCoordinatesStayFiniteFarOutside) {
  const AxisMap a = make_axis(Scale::linear, std::pair{0.0, 1.0}, std::nullopt, 0.0);
  EXPECT_DOUBLE_EQ(*screen(a, 0.25, 100, 200), 125.0);
  EXPECT_DOUBLE_EQ(*screen(a, 1e300, 100, 200), 100.0 + 1e3 * 100);
  EXPECT_FALSE(screen(a, std::numeric_limits<double>::quiet_NaN(), 100, 200));
}

}  // namespace nefbm
