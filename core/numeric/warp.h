#pragma once
// Maps from uniform numbers on [0, 1) to directions, with their densities per
// unit solid angle (1/sr), in a frame whose +z is the axis.

#include <algorithm>
#include <cmath>

#include "numeric/vec3.h"
#include "util/angle.h"

namespace nefbm {

// sin and cos of the angle 2 pi u (rad).
inline SinCos turn(double u) {
  const double a = 2.0 * kPi * u;
  return {std::sin(a), std::cos(a)};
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
