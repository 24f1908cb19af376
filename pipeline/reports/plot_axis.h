#pragma once
// A plot axis: what a caller asks for (PlotAxis) and the range and ticks made
// from it and the data (AxisMap), shared by the x-y, polar and heat-map plots.

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace nefbm {

enum class Scale { linear, log10 };

struct PlotAxis {
  std::string label;  // with units, e.g. "theta_i (deg)"
  Scale scale = Scale::linear;
  // Fixed [lo, hi] with lo < hi (both > 0 on a log axis); otherwise the
  // data's extent widened to round ticks: 1-2-5 steps, or whole decades.
  std::optional<std::pair<double, double>> range;
  double tick_step = 0.0;  // linear axes: major tick spacing in axis units; 0 = automatic
};

struct Tick {
  double value;
  std::string label;  // "" for a minor or unlabelled tick
  bool major;
};

// A value an axis can place: finite, at most 1e300 in size (so spans stay
// finite), and on a log axis at least 1e-300.
bool plottable(double v, Scale s);

// An axis's range and ticks; t() maps a value to [0, 1] across the range.
struct AxisMap {
  double lo = 0, hi = 1;
  Scale scale = Scale::linear;
  std::vector<Tick> ticks;

  double t(double v) const;
  bool usable(double v) const { return plottable(v, scale); }
};

// [min, max] of the plottable values seen so far; nullopt before any.
using Extent = std::optional<std::pair<double, double>>;

// `e` widened by the plottable values of `v`.
Extent extent_of(const std::vector<double>& v, Scale s, Extent e = std::nullopt);

// A fixed range an axis can use: lo < hi, both plottable.
bool valid_range(const Extent& r, Scale s);

// The axis over `fixed` if it is a valid range, else over `data` widened to
// round ticks (a zero span widened first; no data gives [0, 1] or [1, 10]).
// tick_step as in PlotAxis.
AxisMap make_axis(Scale s, const Extent& fixed, Extent data, double tick_step);

// A value's screen coordinate along an axis spanning [from, to] px; nullopt
// for a value the axis cannot show. Clamped far outside so it stays finite.
std::optional<double> screen(const AxisMap& a, double v, double from, double to);

}  // namespace nefbm
