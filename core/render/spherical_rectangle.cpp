#include "render/spherical_rectangle.h"

#include <algorithm>
#include <cmath>

#include "util/angle.h"

namespace nefbm {

SphericalRectangle::SphericalRectangle(const Vec3& p, const Vec3& corner, const Vec3& edge_x, const Vec3& edge_y) : p_(p) {
  const double lx = length(edge_x), ly = length(edge_y);
  x_ = (1.0 / lx) * edge_x;
  y_ = (1.0 / ly) * edge_y;
  z_ = cross(x_, y_);
  const Vec3 d = corner - p;
  x0_ = dot(d, x_);
  y0_ = dot(d, y_);
  z0_ = dot(d, z_);
  if (z0_ > 0.0) {
    z0_ = -z0_;
    z_ = -1.0 * z_;
  }
  x1_ = x0_ + lx;
  y1_ = y0_ + ly;
  if (!(z0_ < 0.0)) return;  // in the plane: no solid angle
  // The normals of the four planes through p and an edge, and the spherical
  // rectangle's inner angles between them.
  const Vec3 v00{x0_, y0_, z0_}, v01{x0_, y1_, z0_}, v10{x1_, y0_, z0_}, v11{x1_, y1_, z0_};
  const Vec3 n0 = normalize(cross(v00, v10)), n1 = normalize(cross(v10, v11));
  const Vec3 n2 = normalize(cross(v11, v01)), n3 = normalize(cross(v01, v00));
  const auto angle = [](const Vec3& a, const Vec3& b) { return std::acos(std::clamp(-dot(a, b), -1.0, 1.0)); };
  const double g0 = angle(n0, n1), g1 = angle(n1, n2), g2 = angle(n2, n3), g3 = angle(n3, n0);
  b0_ = n0.z;
  b1_ = n2.z;
  k_ = 2.0 * kPi - g2 - g3;
  solid_angle_ = std::max(0.0, g0 + g1 - k_);
}

Vec3 SphericalRectangle::point(double u, double v) const {
  // x from the share u of the solid angle to its left, then y uniform in the
  // sine of the elevation along that x's strip (the paper's section 3).
  const double au = u * solid_angle_ + k_;
  const double fu = (std::cos(au) * b0_ - b1_) / std::sin(au);
  const double cu = std::clamp(std::copysign(1.0, fu) / std::sqrt(fu * fu + b0_ * b0_), -1.0, 1.0);
  const double xu = std::clamp(-(cu * z0_) / std::sqrt(std::max(1e-300, 1.0 - cu * cu)), x0_, x1_);
  const double dd = std::sqrt(xu * xu + z0_ * z0_);
  const double h0 = y0_ / std::sqrt(dd * dd + y0_ * y0_), h1 = y1_ / std::sqrt(dd * dd + y1_ * y1_);
  const double hv = h0 + v * (h1 - h0), hv2 = hv * hv;
  const double yv = hv2 < 1.0 - 1e-12 ? std::clamp(hv * dd / std::sqrt(1.0 - hv2), y0_, y1_) : y1_;
  return p_ + xu * x_ + yv * y_ + z0_ * z_;
}

}  // namespace nefbm
