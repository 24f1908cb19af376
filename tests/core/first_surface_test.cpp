#include "model/first_surface.h"

#include <cmath>

#include <gtest/gtest.h>

#include "numeric/quadrature.h"
#include "util/angle.h"

namespace nefbm {

namespace {
double integral_d_cos(const FirstSurface& f) {
  // Over theta in [0, 90) deg: 2 pi D cos sin d theta, breakpoints where the lobe lives.
  auto g = [&](double t) {
    const double c = std::cos(t), s = std::sin(t);
    return 2 * kPi * f.slope_density(c * c, s * s) * c * s;
  };
  std::vector<double> breaks{0.0};
  for (double x = f.s() / 64; x < 1.5; x *= 2) breaks.push_back(std::atan(x));
  breaks.push_back(kPi / 2);
  std::sort(breaks.begin(), breaks.end());
  return integrate(g, breaks, 1e-12).value;
}
}  // namespace

TEST(FirstSurface, SlopeDensitiesAreNormalized) {
  for (double s : {0.005, 0.05, 0.3, 1.0, 2.0}) {
    EXPECT_NEAR(integral_d_cos(FirstSurface::gaussian(1.0, s)), 1.0, 1e-9) << "gaussian s=" << s;
    EXPECT_NEAR(integral_d_cos(FirstSurface::cauchy(1.0, s)), 1.0, 1e-9) << "cauchy s=" << s;
  }
}

TEST(FirstSurface, ParametricFormsFollowTheSpec) {
  const double b = 0.7, s = 0.3, t = 20.0;
  const double c2 = std::pow(cos_deg(t), 2), s2 = std::pow(sin_deg(t), 2), tan2 = s2 / c2;
  const double dg = std::exp(-tan2 / (s * s)) / (kPi * s * s * c2 * c2);
  const double dc = s * s / (kPi * c2 * c2 * std::pow(s * s + tan2, 2));
  EXPECT_NEAR(FirstSurface::gaussian(b, s).f0(t, c2, s2), b * dg / (4 * c2), 1e-14);
  EXPECT_NEAR(FirstSurface::cauchy(b, s).f0(t, c2, s2), b * dc / (4 * c2), 1e-14);
}

// Where exp(-tan^2 / s^2) alone is denormal (exponent beyond -708) but the
// density is not (s = 1e-25 puts 3e49 in front of it), every digit is kept:
// against the same formula in long double, whose exponent reaches far lower.
TEST(FirstSurface, TinyGaussianLobesKeepTheirDigitsWhereExpAloneIsDenormal) {
  const double s = 1e-25;
  const FirstSurface f = FirstSurface::gaussian(1.0, s);
  const auto at = [&](double x) {  // cos^2 and sin^2 where tan^2 / s^2 = x
    const double sin2 = x * s * s / (1.0 + x * s * s);
    return std::pair{1.0 - sin2, sin2};
  };
  for (double x : {700.0, 708.5, 720.0, 745.5, 800.0, 815.0}) {
    const auto [cos2, sin2] = at(x);
    const long double want = std::exp(-static_cast<long double>(sin2) / cos2 / (static_cast<long double>(s) * s)) /
                             (static_cast<long double>(kPi) * s * s * cos2 * cos2);
    ASSERT_GT(want, 1e-306L) << x;  // a normal double
    EXPECT_NEAR(f.slope_density(cos2, sin2) / static_cast<double>(want), 1.0, 1e-12) << "x = " << x;
  }
  // Below the smallest normal double: 0, not a denormal.
  const auto [cos2, sin2] = at(850.0);
  EXPECT_EQ(f.slope_density(cos2, sin2), 0.0);
  // A lobe so wide that exp(-x) / (pi s^2) is denormal for x < 708, while
  // 1 / cos^4 brings the density back above 1e-300 (it read 0 there).
  const double wide = 1e10;
  const FirstSurface g = FirstSurface::gaussian(1.0, wide);
  for (double x : {650.0, 700.0, 708.01}) {
    const double tan2 = x * wide * wide, cos2 = 1.0 / (1.0 + tan2), sin2 = tan2 / (1.0 + tan2);
    const long double want = std::exp(-static_cast<long double>(sin2) / cos2 / (static_cast<long double>(wide) * wide)) /
                             (static_cast<long double>(kPi) * wide * wide * cos2 * cos2);
    ASSERT_GT(want, 1e-306L) << x;
    EXPECT_NEAR(g.slope_density(cos2, sin2) / static_cast<double>(want), 1.0, 1e-12) << "wide, x = " << x;
  }
}

TEST(FirstSurface, HorizonLimits) {
  EXPECT_EQ(FirstSurface::gaussian(1, 0.3).f0(90, 0.0, 1.0), 0.0);
  EXPECT_TRUE(std::isinf(FirstSurface::cauchy(1, 0.3).f0(90, 0.0, 1.0)));
  // f0 cos^2 stays finite for cauchy: B s^2 / (4 pi).
  EXPECT_NEAR(FirstSurface::cauchy(1, 0.3).f0_cos2(90, 0.0, 1.0), 0.09 / (4 * kPi), 1e-15);
  EXPECT_EQ(FirstSurface::gaussian(1, 2.0).f0_cos2(90, 0.0, 1.0), 0.0);
  // Very small cos: no overflow to inf or NaN.
  for (double c2 : {1e-300, 1e-200, 1e-30})
    for (double s : {0.005, 2.0, 100.0}) {
      EXPECT_TRUE(std::isfinite(FirstSurface::gaussian(1, s).f0_cos2(90, c2, 1 - c2)));
      EXPECT_TRUE(std::isfinite(FirstSurface::cauchy(1, s).f0_cos2(90, c2, 1 - c2)));
    }
}

TEST(FirstSurface, TableInterpolatesLogLinearBetweenPositives) {
  const FirstSurface f = FirstSurface::table({{0, 2.0}, {10, 0.02}, {20, 0.0}, {30, 0.5}});
  EXPECT_DOUBLE_EQ(f.table_value(0), 2.0);
  EXPECT_NEAR(f.table_value(5), std::sqrt(2.0 * 0.02), 1e-15);  // geometric mean at the middle
  EXPECT_NEAR(f.table_value(2.5), 2.0 * std::pow(0.01, 0.25), 1e-14);
  EXPECT_NEAR(f.table_value(15), 0.01, 1e-15);   // linear next to a zero
  EXPECT_NEAR(f.table_value(25), 0.25, 1e-15);
  EXPECT_DOUBLE_EQ(f.table_value(10), 0.02);      // at a sample
  EXPECT_DOUBLE_EQ(f.table_value(60), 0.5);       // held past the last sample
  const FirstSurface late = FirstSurface::table({{5, 1.0}, {8, 3.0}});
  EXPECT_DOUBLE_EQ(late.table_value(0), 1.0);     // held before the first sample
  EXPECT_DOUBLE_EQ(FirstSurface::table({{0, 4.0}}).table_value(45), 4.0);
}

}  // namespace nefbm
