#include "reports/plot_axis.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <tuple>

#include "text_format.h"

namespace nefbm {

namespace {

std::string superscript(int n) {
  static const char* digits[] = {"⁰", "¹", "²", "³", "⁴", "⁵", "⁶", "⁷", "⁸", "⁹"};
  std::string s = n < 0 ? "⁻" : "";
  for (char c : std::to_string(std::abs(n))) s += digits[c - '0'];
  return s;
}

// A 1, 2 or 5 times a power of ten near x > 0.
double nice_step(double x) {
  const double e = std::floor(std::log10(x));
  const double f = x / std::pow(10.0, e);
  const double m = f < 1.5 ? 1 : f < 3.5 ? 2 : f < 7.5 ? 5 : 10;
  return m * std::pow(10.0, e);
}

double linear_step(double lo, double hi, double requested) {
  if (requested > 0.0 && (hi - lo) / requested <= 50.0) return requested;
  return nice_step((hi - lo) / 5.0);
}

// The data's extent widened to round ticks; a zero span is widened first.
std::pair<double, double> auto_range(Extent e, Scale s, double tick_step) {
  if (s == Scale::log10) {
    if (!e) return {1.0, 10.0};
    double d0 = std::floor(std::log10(e->first) + 1e-9), d1 = std::ceil(std::log10(e->second) - 1e-9);
    if (d1 <= d0) --d0, ++d1;
    return {std::pow(10.0, d0), std::pow(10.0, d1)};
  }
  if (!e) return {0.0, 1.0};
  double lo = e->first, hi = e->second;
  if (!(hi - lo > 1e-12 * std::max(std::fabs(lo), std::fabs(hi)))) {
    const double pad = lo == 0.0 ? 1.0 : 0.1 * std::fabs(lo);
    lo -= pad, hi += pad;
  }
  const double step = linear_step(lo, hi, tick_step);
  return {std::floor(lo / step + 1e-9) * step, std::ceil(hi / step - 1e-9) * step};
}

// `v`, a multiple of `step`, with as many decimals as the step needs (0.25: two).
std::string linear_label(double v, double step) {
  if (v == 0.0) return "0";  // also -0
  if (std::fabs(v) >= 1e6 || step < 1e-5) return format("%g", v);
  int decimals = 0;
  for (double scaled = step; decimals < 6 && std::fabs(scaled - std::round(scaled)) > 1e-6 * scaled; scaled *= 10)
    ++decimals;
  return format("%.*f", decimals, v);
}

std::vector<Tick> linear_ticks(double lo, double hi, double requested) {
  const double step = linear_step(lo, hi, requested);
  std::vector<Tick> ticks;
  const double k0 = std::ceil(lo / step - 1e-9), k1 = std::floor(hi / step + 1e-9);
  for (int i = 0; i <= k1 - k0 && i <= 100; ++i) ticks.push_back({(k0 + i) * step, linear_label((k0 + i) * step, step), true});
  return ticks;
}

// Decades as major ticks (every k-th labelled, at most 8 labels), 2..9 times
// a decade as minor ticks when the range spans 8 decades or fewer. Within less
// than a decade, labelled 1-2-5 (or 1..9) ticks instead.
std::vector<Tick> log_ticks(double lo, double hi) {
  const double l0 = std::log10(lo), l1 = std::log10(hi);
  const int d0 = static_cast<int>(std::ceil(l0 - 1e-9)), d1 = static_cast<int>(std::floor(l1 + 1e-9));
  std::vector<Tick> ticks;
  auto inside = [&](double v) { return v >= lo * (1 - 1e-9) && v <= hi * (1 + 1e-9); };
  if (d1 - d0 + 1 >= 2) {
    const int every = (d1 - d0) / 8 + 1;
    const bool decimal = d0 >= -3 && d1 <= 4;
    for (int d = d0; d <= d1; ++d) {
      std::string label;
      if (d % every == 0)
        label = decimal ? linear_label(std::pow(10.0, d), std::pow(10.0, std::min(d, 0))) : "10" + superscript(d);
      ticks.push_back({std::pow(10.0, d), label, true});
    }
    if (l1 - l0 <= 8.0)
      for (int d = static_cast<int>(std::floor(l0)); d <= d1; ++d)
        for (int m = 2; m <= 9; ++m)
          if (inside(m * std::pow(10.0, d))) ticks.push_back({m * std::pow(10.0, d), "", false});
    return ticks;
  }
  for (const std::vector<int>& mantissas : {std::vector<int>{1, 2, 5}, std::vector<int>{1, 2, 3, 4, 5, 6, 7, 8, 9}}) {
    ticks.clear();
    for (int d = static_cast<int>(std::floor(l0)); d <= static_cast<int>(std::floor(l1)); ++d)
      for (int m : mantissas)
        if (inside(m * std::pow(10.0, d))) ticks.push_back({m * std::pow(10.0, d), format("%g", m * std::pow(10.0, d)), true});
    if (ticks.size() >= 2) break;
  }
  return ticks;
}

}  // namespace

bool plottable(double v, Scale s) {
  return s == Scale::log10 ? v >= 1e-300 && v <= 1e300 : std::fabs(v) <= 1e300;
}

double AxisMap::t(double v) const {
  if (scale == Scale::log10) return (std::log10(v) - std::log10(lo)) / (std::log10(hi) - std::log10(lo));
  return (v - lo) / (hi - lo);
}

Extent extent_of(const std::vector<double>& v, Scale s, Extent e) {
  for (double x : v) {
    if (!plottable(x, s)) continue;
    e = e ? std::pair{std::min(e->first, x), std::max(e->second, x)} : std::pair{x, x};
  }
  return e;
}

bool valid_range(const Extent& r, Scale s) {
  return r && r->first < r->second && plottable(r->first, s) && plottable(r->second, s);
}

AxisMap make_axis(Scale s, const Extent& fixed, Extent data, double tick_step) {
  AxisMap a;
  a.scale = s;
  std::tie(a.lo, a.hi) = valid_range(fixed, s) ? *fixed : auto_range(data, s, tick_step);
  a.ticks = s == Scale::log10 ? log_ticks(a.lo, a.hi) : linear_ticks(a.lo, a.hi, tick_step);
  return a;
}

std::optional<double> screen(const AxisMap& a, double v, double from, double to) {
  if (!a.usable(v)) return std::nullopt;
  const double t = std::clamp(a.t(v), -1e3, 1e3);
  return from + t * (to - from);
}

}  // namespace nefbm
