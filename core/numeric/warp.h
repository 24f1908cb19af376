#pragma once
// Maps from uniform numbers on [0, 1) to directions, with their densities per
// unit solid angle (1/sr), in a frame whose +z is the axis.

#include <algorithm>
#include <array>
#include <cmath>

#include "numeric/vec3.h"
#include "util/angle.h"

namespace nefbm {

// sin and cos of the angle 2 pi u (rad), u in [0, 1) (anything else gives
// the angle 0): the nearest of 64 anchor angles below it from a table, turned
// by the rest (under pi / 32) through the first terms of the sine and cosine
// series, which are exact there to 2e-18. Within 3e-16 of std::sin and
// std::cos (tested). Instead of the library's sin and cos: 5% more samples a
// second on vases (mis, 40x40x80, 32 spp, 2 threads, median of 7 rounds of
// tests/bench/render_ab.sh: 0.897 -> 0.944 of the tree before the sampling
// interface was redone), where every cosine-sampled bounce, table sample and
// camera lens turns an angle.
inline SinCos turn(double u) {
  constexpr int kAnchors = 64;
  static const std::array<SinCos, kAnchors> anchors = [] {
    const long double two_pi = 6.283185307179586476925286766559005768L;  // so each anchor rounds once
    std::array<SinCos, kAnchors> a{};
    for (int k = 0; k < kAnchors; ++k)
      a[k] = {static_cast<double>(std::sin(two_pi * k / kAnchors)), static_cast<double>(std::cos(two_pi * k / kAnchors))};
    return a;
  }();
  double t = u * kAnchors;  // t and its fractional part are exact
  if (!(t >= 0.0 && t < kAnchors)) t = 0.0;
  const int k = static_cast<int>(t);
  const double x = (t - k) * (2.0 * kPi / kAnchors), y = x * x;
  const double sin_x = x * (1.0 - y / 6.0 * (1.0 - y / 20.0 * (1.0 - y / 42.0 * (1.0 - y / 72.0))));
  const double cos_x = 1.0 - y / 2.0 * (1.0 - y / 12.0 * (1.0 - y / 30.0 * (1.0 - y / 56.0 * (1.0 - y / 90.0))));
  const SinCos a = anchors[k];
  return {a.sin * cos_x + a.cos * sin_x, a.cos * cos_x - a.sin * sin_x};
}

// Cosine-weighted hemisphere, pdf cos theta / pi (Malley's method: a uniform
// point of the unit disk lifted to the hemisphere); z > 0 for u0 < 1.
inline Vec3 sample_cosine(double u0, double u1) {
  const SinCos a = turn(u1);
  const double r = std::sqrt(u0);
  return {r * a.cos, r * a.sin, std::sqrt(1.0 - u0)};
}
inline double cosine_pdf(const Vec3& w) { return w.z > 0.0 ? w.z / kPi : 0.0; }

// Uniform in the cone of directions within acos(cos_max) of +z; pdf 1 / (2 pi (1 - cos_max)).
inline Vec3 sample_cone(double cos_max, double u0, double u1) {
  const double c = 1.0 - u0 * (1.0 - cos_max);
  const double s = std::sqrt(std::max(0.0, 1.0 - c * c));
  const SinCos phi = turn(u1);
  return {s * phi.cos, s * phi.sin, c};
}

// Uniform on the sphere; pdf 1 / (4 pi).
inline Vec3 sample_sphere(double u0, double u1) {
  const double z = 1.0 - 2.0 * u0, r = std::sqrt(std::max(0.0, 1.0 - z * z));
  const SinCos phi = turn(u1);
  return {r * phi.cos, r * phi.sin, z};
}

}  // namespace nefbm
