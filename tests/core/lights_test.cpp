#include "render/lights.h"

#include <gtest/gtest.h>

#include "numeric/random.h"
#include "util/angle.h"

namespace nefbm {

namespace {
// Integral of a distant light's pdf over the sphere, by a fine (theta, phi) grid.
double integrate_pdf(const Light& l, int n = 400) {
  double sum = 0;
  for (int i = 0; i < n; ++i) {
    const double theta = (i + 0.5) * kPi / n;
    for (int j = 0; j < 2 * n; ++j) {
      const double phi = (j + 0.5) * kPi / n;
      const Vec3 w{std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
      sum += l.pdf({0, 0, 0}, w) * std::sin(theta) * (kPi / n) * (kPi / n);
    }
  }
  return sum;
}

std::shared_ptr<const Image> gradient_map() {
  auto img = std::make_shared<Image>(32, 16);
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 32; ++x) {
      auto p = img->at(x, y);
      p[0] = p[1] = p[2] = 0.05f + (x < 4 && y < 6 ? 20.0f : 0.0f) + 0.1f * y;  // a bright patch near the zenith
    }
  return img;
}
}  // namespace

TEST(Lights, EnvironmentMapPdfIsNormalizedAndMatchesItsSamples) {
  const Light env(EnvironmentLight{{1, 1, 1}, "map.exr"}, gradient_map());
  EXPECT_NEAR(integrate_pdf(env), 1.0, 2e-3);
  Rng rng(3);
  const Vec3 p{0, 0, 0};
  double mean_ratio = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const LightSample s = env.sample(p, rng.uniform(), rng.uniform());
    ASSERT_TRUE(s.valid);
    EXPECT_NEAR(s.pdf, env.pdf(p, s.wi), 1e-9 * s.pdf);
    // E[L / pdf] over the sphere is the integral of L: compare with the grid below.
    mean_ratio += s.radiance[0] / s.pdf / n;
  }
  double integral = 0;
  const int g = 400;
  for (int i = 0; i < g; ++i) {
    const double theta = (i + 0.5) * kPi / g;
    for (int j = 0; j < 2 * g; ++j) {
      const double phi = (j + 0.5) * kPi / g;
      const Vec3 w{std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
      integral += env.radiance(p, w)[0] * std::sin(theta) * (kPi / g) * (kPi / g);
    }
  }
  // L / pdf varies inside a pixel only by sin(theta) against its centre value: low variance.
  EXPECT_NEAR(mean_ratio, integral, 2e-3 * integral);
}

TEST(Lights, UniformEnvironmentAndSunAreNormalized) {
  EXPECT_NEAR(integrate_pdf(Light(EnvironmentLight{}, nullptr)), 1.0, 1e-5);  // the grid's own error
  const Light sun(SunLight{{0.3, 0.2, 1.0}, {1, 1, 1}, 5.0}, nullptr);
  EXPECT_NEAR(integrate_pdf(sun, 2000), 1.0, 2e-2);
  // Irradiance on a surface facing the sun is the given irradiance.
  Rng rng(1);
  double e = 0;
  const Vec3 axis = normalize(Vec3{0.3, 0.2, 1.0});
  for (int i = 0; i < 20000; ++i) {
    const LightSample s = sun.sample({0, 0, 0}, rng.uniform(), rng.uniform());
    e += s.radiance[0] * dot(s.wi, axis) / s.pdf / 20000;
  }
  EXPECT_NEAR(e, 1.0, 2e-3);
}

TEST(Lights, QuadLightEmitsOnOneSideOnly) {
  const Light quad(QuadLight{{-1, -1, 2}, {0, 2, 0}, {2, 0, 0}, {3, 3, 3}}, nullptr);  // normal -z: faces down
  const LightSample below = quad.sample({0, 0, 0}, 0.5, 0.5);
  EXPECT_TRUE(below.valid);
  EXPECT_NEAR(below.pdf, 1.0 / (4 * std::asin(1.0 / 5.0)), 1e-12);  // 1 / its solid angle, a rectangle's on its axis
  EXPECT_NEAR(below.wi.z, 1.0, 1e-9);  // (0.5, 0.5): the middle of the solid angle, straight up here
  EXPECT_FALSE(quad.sample({0, 0, 4}, 0.5, 0.5).valid);
  EXPECT_EQ(quad.radiance({0, 0, 0}, {0, 0, 1})[0], 3.0);
  EXPECT_EQ(quad.radiance({0, 0, 4}, {0, 0, -1})[0], 0.0);
  EXPECT_NEAR(quad.pdf({0, 0, 0}, {0, 0, 1}), below.pdf, 1e-12);
  EXPECT_EQ(quad.pdf({0, 0, 4}, {0, 0, -1}), 0.0);               // from behind
  EXPECT_EQ(quad.pdf({0, 0, 0}, normalize({3, 0, 1})), 0.0);     // past its edge
  EXPECT_EQ(quad.pdf({0, 0, 0}, {0, 0, -1}), 0.0);               // away from it
}

// pdf(p, wi) is the density sample() drew wi with, for every light with an
// area or a direction: the MIS weights of rays that hit a light read it.
TEST(Lights, PdfOfADirectionIsTheDensityItWasSampledWith) {
  const std::vector<Light> lights{
      Light(QuadLight{{-1, -0.5, 2}, {0, 1.5, 0.3}, {2, 0, 0}, {1, 1, 1}}, nullptr),  // a rectangle: by solid angle
      Light(QuadLight{{-1, -0.5, 2}, {0.5, 1.5, 0.3}, {2, 0, 0}, {1, 1, 1}}, nullptr),  // a parallelogram: by area
      Light(QuadLight{{-1e3, -0.5e3, 2e3}, {0, 1.5, 0.3}, {2, 0, 0}, {1, 1, 1}}, nullptr),  // far: by area
      Light(SphereLight{{0.5, -0.2, 3}, 0.7, {1, 1, 1}}, nullptr),
      Light(SunLight{{0.3, 0.2, 1.0}, {1, 1, 1}, 5.0}, nullptr),
      Light(EnvironmentLight{{1, 1, 1}, "map.exr"}, gradient_map()),
  };
  Rng rng(21);
  for (size_t k = 0; k < lights.size(); ++k)
    for (int i = 0; i < 2000; ++i) {
      const Vec3 p{0.4 * rng.uniform(), -0.3 * rng.uniform(), 0.2 * rng.uniform()};
      const LightSample s = lights[k].sample(p, rng.uniform(), rng.uniform());
      ASSERT_TRUE(s.valid) << k;
      ASSERT_NEAR(lights[k].pdf(p, s.wi), s.pdf, 1e-9 * s.pdf) << "light " << k << " sample " << i;
      ASSERT_EQ(lights[k].radiance(p, s.wi), s.radiance) << k;
    }
}

}  // namespace nefbm

namespace nefbm {

// Irradiance at p (normal n) from a quad light, estimated from its samples,
// against Lambert's closed form for a polygon; and the samples' variance
// against sampling the same rectangle by area, close to it where the
// solid angle pays.
TEST(Lights, ARectangleLightIsSampledBySolidAngleUnbiasedAndWithLessVariance) {
  const Vec3 corner{-2, -1.5, 0.6}, eu{0, 3, 0}, ev{4, 0, 0};
  const Light quad(QuadLight{corner, eu, ev, {1, 1, 1}}, nullptr);
  const Vec3 p{0.5, 0.3, 0}, n{0, 0, 1};
  const Vec3 v[4] = {corner - p, corner + eu - p, corner + eu + ev - p, corner + ev - p};
  double form = 0.0;
  for (int i = 0; i < 4; ++i) {
    const Vec3 a = normalize(v[i]), b = normalize(v[(i + 1) % 4]);
    form += std::acos(std::clamp(dot(a, b), -1.0, 1.0)) * dot(n, normalize(cross(a, b)));
  }
  const double want = 0.5 * std::fabs(form);
  Rng rng(2);
  const int count = 200000;
  const double area = length(cross(eu, ev));
  double sum = 0, sum2 = 0, area_sum2 = 0;
  for (int i = 0; i < count; ++i) {
    const double u0 = rng.uniform(), u1 = rng.uniform();
    const LightSample s = quad.sample(p, u0, u1);
    ASSERT_TRUE(s.valid);
    const double e = s.radiance[0] * std::max(0.0, dot(s.wi, n)) / s.pdf;
    sum += e, sum2 += e * e;
    const Vec3 d = corner + u0 * eu + u1 * ev - p;  // by area: L cos cos_l A / d^2
    const double d2 = dot(d, d), ea = std::max(0.0, d.z) / std::sqrt(d2) * (d.z / std::sqrt(d2)) * area / d2;
    area_sum2 += ea * ea;
  }
  const double mean = sum / count, var = sum2 / count - mean * mean, area_var = area_sum2 / count - want * want;
  EXPECT_NEAR(mean, want, 4 * std::sqrt(var / count));
  EXPECT_LT(var, 0.5 * area_var) << var << " against " << area_var;
}

}  // namespace nefbm
