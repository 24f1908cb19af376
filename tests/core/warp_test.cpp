#include "numeric/warp.h"

#include <cmath>

#include <gtest/gtest.h>

#include "numeric/random.h"

namespace nefbm {

// turn(u) against sin and cos of 2 pi u in long double (the library's double
// sin(2 pi u) rounds its argument first and is off by up to 7e-16 itself).
TEST(Warp, TurnIsSinAndCosOfTheAngle) {
  const long double two_pi = 6.283185307179586476925286766559005768L;
  Rng rng(13);
  double worst = 0.0;
  for (int i = 0; i < 1000000; ++i) {
    const double u = i < 64 ? i / 64.0 : rng.uniform();  // the anchors themselves, then anywhere
    const SinCos t = turn(u);
    worst = std::max({worst, static_cast<double>(std::fabs(t.sin - std::sin(two_pi * u))),
                      static_cast<double>(std::fabs(t.cos - std::cos(two_pi * u)))});
  }
  EXPECT_LT(worst, 3e-16);
  for (double u : std::initializer_list<double>{1.0, -0.5, NAN}) {  // outside [0, 1): the angle 0
    EXPECT_EQ(turn(u).sin, 0.0) << u;
    EXPECT_EQ(turn(u).cos, 1.0) << u;
  }
}

TEST(Warp, CosineSamplingHasItsDensity) {
  Rng rng(8);
  double mean_z = 0;
  const int n = 400000;
  for (int i = 0; i < n; ++i) {
    const Vec3 w = sample_cosine(rng.uniform(), rng.uniform());
    ASSERT_NEAR(length(w), 1.0, 1e-12);
    ASSERT_GT(w.z, 0.0);
    mean_z += w.z;
  }
  EXPECT_NEAR(mean_z / n, 2.0 / 3.0, 2e-3);  // E[cos] under cos/pi
}

TEST(Warp, ConeAndSphereStayInsideTheirDomains) {
  Rng rng(9);
  const double cos_max = std::cos(0.3);
  double mean_z = 0.0;
  for (int i = 0; i < 100000; ++i) {
    const Vec3 c = sample_cone(cos_max, rng.uniform(), rng.uniform());
    ASSERT_NEAR(length(c), 1.0, 1e-12);
    ASSERT_GE(c.z, cos_max - 1e-15);
    const Vec3 s = sample_sphere(rng.uniform(), rng.uniform());
    ASSERT_NEAR(length(s), 1.0, 1e-12);
    mean_z += s.z;
  }
  EXPECT_NEAR(mean_z / 100000, 0.0, 1e-2);
}

}  // namespace nefbm
