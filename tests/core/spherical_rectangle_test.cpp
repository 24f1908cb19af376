#include "render/spherical_rectangle.h"

#include <cmath>

#include <gtest/gtest.h>

#include "numeric/random.h"
#include "util/angle.h"

namespace nefbm {

namespace {

// The rectangle's solid angle and the integral of cos(angle to `normal`)
// over it from p, by a midpoint rule over its area: dw = cos_l dA / d^2.
struct AreaIntegral {
  double solid_angle = 0.0, projected = 0.0;
};
AreaIntegral integrate_area(const Vec3& p, const Vec3& corner, const Vec3& ex, const Vec3& ey, const Vec3& normal) {
  const int n = 1000;
  const Vec3 nl = normalize(cross(ex, ey));
  const double da = length(ex) * length(ey) / (n * n);
  AreaIntegral r;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const Vec3 d = corner + ((i + 0.5) / n) * ex + ((j + 0.5) / n) * ey - p;
      const double d2 = dot(d, d), dl = std::sqrt(d2);
      const double dw = std::fabs(dot(d, nl)) / dl * da / d2;
      r.solid_angle += dw;
      r.projected += std::max(0.0, dot(d, normal) / dl) * dw;
    }
  return r;
}

}  // namespace

TEST(SphericalRectangle, SolidAngleIsTheClosedFormOnItsAxisAndTheAreaIntegralOffIt) {
  // On the axis of a 2a x 2b rectangle at distance h: 4 asin(a b / sqrt((a^2 + h^2)(b^2 + h^2))).
  const double a = 1.0, b = 0.5, h = 2.0;
  const SphericalRectangle r({0, 0, 0}, {-a, -b, h}, {2 * a, 0, 0}, {0, 2 * b, 0});
  EXPECT_NEAR(r.solid_angle(), 4 * std::asin(a * b / std::sqrt((a * a + h * h) * (b * b + h * h))), 1e-13);
  // Off its axis, tilted, and from either side of its plane.
  const Vec3 corner{-1, -0.5, 2}, ex{0, 1.5, 0.3}, ey{2, 0, 0};
  for (const Vec3& p : {Vec3{0.4, -0.3, 0.2}, Vec3{3, 2, 1}, Vec3{0, 0, 5}, Vec3{0.2, 0.1, 1.9}}) {
    const SphericalRectangle s(p, corner, ex, ey);
    EXPECT_NEAR(s.solid_angle(), integrate_area(p, corner, ex, ey, {0, 0, 1}).solid_angle, 2e-5 * s.solid_angle())
        << p.x << " " << p.y << " " << p.z;
  }
  EXPECT_EQ(SphericalRectangle({0, 0, 2}, {-a, -b, 2}, {2 * a, 0, 0}, {0, 2 * b, 0}).solid_angle(), 0.0);  // in its plane
}

TEST(SphericalRectangle, PointsLieOnItAndAreUniformInSolidAngle) {
  const Vec3 corner{-1, -0.5, 2}, ex{0, 1.5, 0.3}, ey{2, 0, 0}, nl = normalize(cross(ex, ey));
  Rng rng(5);
  for (const Vec3& p : {Vec3{0.4, -0.3, 0.2}, Vec3{3, 2, 1}, Vec3{0.2, 0.1, 1.9}}) {
    const SphericalRectangle r(p, corner, ex, ey);
    const Vec3 normal = normalize(corner + 0.5 * ex + 0.5 * ey - p);  // a receiver facing the rectangle
    // Uniform in solid angle: the mean of cos over samples, times the solid
    // angle, is the integral of cos over the rectangle's solid angle.
    const int n = 400000;
    double sum = 0.0;
    for (int i = 0; i < n; ++i) {
      const Vec3 x = r.point(rng.uniform(), rng.uniform());
      const Vec3 d = x - corner;
      ASSERT_NEAR(dot(d, nl), 0.0, 1e-12);  // in its plane
      const double s = dot(d, ex) / dot(ex, ex), t = dot(d, ey) / dot(ey, ey);
      ASSERT_TRUE(s >= -1e-12 && s <= 1 + 1e-12 && t >= -1e-12 && t <= 1 + 1e-12) << s << " " << t;
      sum += std::max(0.0, dot(normalize(x - p), normal));
    }
    const AreaIntegral want = integrate_area(p, corner, ex, ey, normal);
    EXPECT_NEAR(sum / n * r.solid_angle(), want.projected, 3e-3 * want.projected) << p.x << " " << p.y << " " << p.z;
    // The corners map to the corners.
    for (double u : {0.0, 1.0 - 1e-15})
      for (double v : {0.0, 1.0}) {
        const Vec3 d = r.point(u, v) - corner;
        const double s = dot(d, ex) / dot(ex, ex), t = dot(d, ey) / dot(ey, ey);
        EXPECT_NEAR(std::min(s, 1 - s), 0.0, 1e-6);
        EXPECT_NEAR(std::min(t, 1 - t), 0.0, 1e-6);
      }
  }
}

}  // namespace nefbm
