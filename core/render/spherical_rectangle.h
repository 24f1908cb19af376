#pragma once
// A rectangle corner + a edge_x + b edge_y (a, b in [0, 1], edge_x
// perpendicular to edge_y) as seen from a point p: its solid angle and the
// point of it that two uniform numbers map to, uniform in solid angle (Urena,
// Fajardo and King, "An Area-Preserving Parametrization for Spherical
// Rectangles", EGSR 2013). A quad light sampled so has density 1 / solid
// angle, where sampling by area has d^2 / (cos A), which is large near the
// light and at grazing angles.

#include "numeric/vec3.h"

namespace nefbm {

class SphericalRectangle {
 public:
  SphericalRectangle(const Vec3& p, const Vec3& corner, const Vec3& edge_x, const Vec3& edge_y);

  // sr; 0 for a point in the rectangle's plane.
  double solid_angle() const { return solid_angle_; }
  // The point on the rectangle for (u, v) in [0, 1)^2: u picks the solid
  // angle's share left of it along edge_x, v the position along edge_y.
  Vec3 point(double u, double v) const;

 private:
  // The rectangle in a frame at p: x along edge_x, y along edge_y, z toward
  // p's side flipped so that the rectangle lies at z = z0 < 0; it spans
  // [x0, x1] x [y0, y1].
  Vec3 p_, x_, y_, z_;
  double x0_ = 0, y0_ = 0, z0_ = 0, x1_ = 0, y1_ = 0;
  double b0_ = 0, b1_ = 0, k_ = 0;
  double solid_angle_ = 0;
};

}  // namespace nefbm
