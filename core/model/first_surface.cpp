#include "model/first_surface.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <limits>

#include "numeric/denormal.h"
#include "util/angle.h"

namespace nefbm {

FirstSurface FirstSurface::gaussian(double b, double s) {
  FirstSurface f;
  f.form_ = Form::gaussian;
  f.b_ = b;
  f.s_ = s;
  return f;
}

FirstSurface FirstSurface::cauchy(double b, double s) {
  FirstSurface f = gaussian(b, s);
  f.form_ = Form::cauchy;
  return f;
}

FirstSurface FirstSurface::table(std::vector<std::pair<double, double>> samples) {
  FirstSurface f;
  f.form_ = Form::table;
  f.samples_ = std::move(samples);
  for (const auto& [angle, value] : f.samples_)
    f.log_values_.push_back(value > 0.0 ? std::log(value) : -std::numeric_limits<double>::infinity());
  return f;
}

double FirstSurface::slope_density(double cos2_n, double sin2_n) const {
  const double s2 = s_ * s_;
  if (form_ == Form::gaussian) {
    // D = exp(-tan^2 / s^2) / (pi s^2 cos^4). Where exp(-x) / (pi s^2) would
    // be denormal (x > 708 with a tiny s, or a wide lobe's 1 / s^2 below
    // 1e-50), the factors go into the exponent instead, so that the density
    // keeps every digit down to the smallest normal double.
    if (cos2_n <= 0.0) return 0.0;
    const double inv_c2 = 1.0 / cos2_n;
    const double x = sin2_n * inv_c2 / s2;
    if (x <= 708.0) {
      const double q = std::exp(-x) / (kPi * s2);
      if (q >= DBL_MIN) return q * inv_c2 * inv_c2;
    }
    if (!std::isfinite(x)) return 0.0;  // cos^2 so small that 1 / cos^2 overflows
    return flush_denormal(std::exp(std::log(1.0 / (kPi * s2)) + 2.0 * std::log(inv_c2) - x));
  }
  // D = s^2 / (pi cos^4 (s^2 + tan^2)^2) = s^2 / (pi (s^2 cos^2 + sin^2)^2).
  const double q = s2 * cos2_n + sin2_n;
  return s2 / (kPi * q * q);
}

double FirstSurface::table_value(double theta) const {
  if (theta <= samples_.front().first) return samples_.front().second;
  if (theta >= samples_.back().first) return samples_.back().second;
  const auto it = std::upper_bound(samples_.begin(), samples_.end(), theta,
                                   [](double t, const auto& p) { return t < p.first; });
  const size_t hi = static_cast<size_t>(it - samples_.begin());
  const size_t lo = hi - 1;
  const auto& [t0, v0] = samples_[lo];
  const auto& [t1, v1] = samples_[hi];
  const double u = (theta - t0) / (t1 - t0);
  if (v0 > 0.0 && v1 > 0.0) return std::exp(log_values_[lo] + u * (log_values_[hi] - log_values_[lo]));
  return v0 + u * (v1 - v0);
}

double FirstSurface::f0_cos2(double theta_n_deg, double cos2_n, double sin2_n) const {
  if (form_ == Form::table) return table_value(theta_n_deg) * cos2_n;
  return 0.25 * b_ * slope_density(cos2_n, sin2_n);
}

double FirstSurface::f0(double theta_n_deg, double cos2_n, double sin2_n) const {
  if (form_ == Form::table) return table_value(theta_n_deg);
  if (cos2_n <= 0.0)
    return form_ == Form::gaussian ? 0.0 : std::numeric_limits<double>::infinity();
  return 0.25 * b_ * slope_density(cos2_n, sin2_n) / cos2_n;
}

}  // namespace nefbm
