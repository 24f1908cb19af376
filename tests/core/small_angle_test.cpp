// The sampler's small-angle series and its constant-time interval search,
// each against the library function it replaces.

#include "numeric/small_angle.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "numeric/interval_index.h"
#include "numeric/random.h"

namespace nefbm {

// The largest error of a turn (cos x, sin x) relative to the library's cos
// and sin over [-max, max]; each turn must also be odd in x exactly (the
// sampler turns by -x through it for the negative sign of dphi).
template <class TurnFn>
double worst_relative_error(TurnFn fn, double max) {
  double worst = 0.0;
  for (int i = -100000; i <= 100000; ++i) {
    const double x = max * i / 100000.0;
    const Double2 t = fn(x), mirrored = fn(-x);
    EXPECT_EQ(mirrored[0], t[0]) << "x " << x;
    EXPECT_EQ(mirrored[1], -t[1]) << "x " << x;  // (at x = 0 both are +0: -0 == +0)
    if (x != 0.0) worst = std::max(worst, std::fabs(t[1] - std::sin(x)) / std::fabs(std::sin(x)));
    worst = std::max(worst, std::fabs(t[0] - std::cos(x)) / std::cos(x));
  }
  return worst;
}

// Within 2 ulp of the correctly rounded value over the whole range the sampler uses.
TEST(SmallAngle, TurnsAgreeWithLibmOverTheirRanges) {
  EXPECT_LT(worst_relative_error(small_turn, kSmallAngleMax), 4.5e-16);
  EXPECT_LT(worst_relative_error(tiny_turn, kTinyAngleMax), 4.5e-16);
  for (auto fn : {small_turn, tiny_turn}) {
    EXPECT_EQ(fn(0.0)[1], 0.0);
    EXPECT_EQ(fn(0.0)[0], 1.0);
  }
  const SinCos sc = small_sincos(0.3);  // small_turn's lanes, named
  EXPECT_EQ(sc.cos, small_turn(0.3)[0]);
  EXPECT_EQ(sc.sin, small_turn(0.3)[1]);
}

TEST(SmallAngle, AsinAgreesWithLibmOverItsRange) {
  const double top = std::sin(kSmallAngleMax / 2);
  double worst = 0.0;
  for (int i = -100000; i <= 100000; ++i) {
    const double x = top * i / 100000.0;
    if (x != 0.0) worst = std::max(worst, std::fabs(small_asin(x) - std::asin(x)) / std::fabs(std::asin(x)));
  }
  EXPECT_LT(worst, 4.5e-16);
  EXPECT_EQ(small_asin(0.0), 0.0);
}

// The sampler's series are only as good as their range: a bound that failed
// to cover it would show here first.
TEST(SmallAngle, AsinLosesAccuracyOutsideItsRange) {
  const double x = std::sin(2.0 * kSmallAngleMax);
  EXPECT_GT(std::fabs(small_asin(x) - std::asin(x)), 1e-12);
}

TEST(SmallAngle, PolarAngleAgreesWithAtan2OnUnitDirections) {
  double worst = 0.0;
  for (int i = 0; i <= 200000; ++i) {
    const double t = (kPi / 2) * i / 200000.0;
    const double s = std::sin(t), c = std::cos(t);
    worst = std::max(worst, std::fabs(polar_angle(s, c) - std::atan2(s, c)));
  }
  EXPECT_LT(worst, 4.5e-16);  // absolute, rad: 2 ulp of pi/2
  EXPECT_EQ(polar_angle(0.0, 1.0), 0.0);
  EXPECT_NEAR(polar_angle(1.0, 0.0), kPi / 2, 1e-16);
  EXPECT_NEAR(polar_angle(std::sqrt(0.5), std::sqrt(0.5)), kPi / 4, 2e-16);
  EXPECT_TRUE(std::isnan(polar_angle(std::numeric_limits<double>::quiet_NaN(), 1.0)));
}

TEST(SmallAngle, PolarAngleOfAnyLengthOfDirection) {
  Rng rng(5);
  for (int i = 0; i < 10000; ++i) {
    const double scale = std::pow(10.0, 6.0 * rng.uniform() - 3.0);
    const Vec3 w{scale * (2 * rng.uniform() - 1), scale * (2 * rng.uniform() - 1), scale * rng.uniform()};
    ASSERT_NEAR(polar_angle(w), std::atan2(std::sqrt(w.x * w.x + w.y * w.y), w.z), 1e-15) << i;
  }
}

TEST(SmallAngle, TurnSinCosIsExactToRounding) {
  // Against sin and cos of 2 pi u in long double (64-bit significand, pi to
  // that precision): the double expression 2 * kPi * u is itself off by up to
  // an ulp of 2 pi u, which near u = 1 is 8.9e-16.
  const long double two_pi = 6.283185307179586476925286766559005768L;
  auto worst_error = [&](double u) {
    const SinCos sc = turn_sincos(u);
    return std::max(std::fabs(static_cast<long double>(sc.sin) - std::sin(two_pi * u)),
                    std::fabs(static_cast<long double>(sc.cos) - std::cos(two_pi * u)));
  };
  long double worst = 0.0L;
  for (int i = 0; i < 200000; ++i) worst = std::max(worst, worst_error(i / 200000.0));
  for (double u : {std::nextafter(1.0, 0.0), 0.25, 0.5, 0.75, std::nextafter(0.125, 0.0), 1e-300})
    worst = std::max(worst, worst_error(u));
  EXPECT_LT(worst, 2.5e-16L);  // absolute: about 1 ulp of 1
  for (double u : {0.0, 1.0, -0.25, 7.5, std::numeric_limits<double>::quiet_NaN()}) {
    EXPECT_EQ(turn_sincos(u).sin, 0.0) << u;
    EXPECT_EQ(turn_sincos(u).cos, 1.0) << u;
  }
}

int reference_find(const std::vector<double>& edges, double x) {
  const int i = static_cast<int>(std::upper_bound(edges.begin(), edges.end(), x) - edges.begin()) - 1;
  return std::clamp(i, 0, static_cast<int>(edges.size()) - 2);
}

TEST(IntervalIndex, AgreesWithBinarySearchEverywhere) {
  Rng rng(11);
  for (int trial = 0; trial < 50; ++trial) {
    // Uneven widths over six decades, the way sin^2 edges crowd at both ends.
    const int n = 1 + static_cast<int>(rng.uniform() * 300);
    std::vector<double> edges{-1.0 + 2.0 * rng.uniform()};
    for (int i = 0; i < n; ++i) edges.push_back(edges.back() + std::pow(10.0, -6.0 * rng.uniform()));
    const IntervalIndex index(edges);
    ASSERT_EQ(index.intervals(), n);
    std::vector<double> probes;
    for (double e : edges) probes.insert(probes.end(), {e, std::nextafter(e, -1e9), std::nextafter(e, 1e9)});
    for (int i = 0; i < 2000; ++i) probes.push_back(edges.front() - 0.1 + (edges.back() - edges.front() + 0.2) * rng.uniform());
    for (double x : probes) ASSERT_EQ(index.find(x), reference_find(edges, x)) << "trial " << trial << " x " << x;
  }
}

TEST(IntervalIndex, OutsideAndNotANumberClampToTheEnds) {
  const IntervalIndex index(std::vector<double>{0.0, 0.5, 1.0});
  EXPECT_EQ(index.find(-5.0), 0);
  EXPECT_EQ(index.find(5.0), 1);
  EXPECT_EQ(index.find(std::numeric_limits<double>::quiet_NaN()), 0);
  EXPECT_EQ(index.find(std::numeric_limits<double>::infinity()), 1);
  EXPECT_EQ(index.find(-std::numeric_limits<double>::infinity()), 0);
}

TEST(IntervalIndex, RefusesEdgesThatDoNotIncrease) {
  EXPECT_THROW(IntervalIndex(std::vector<double>{1.0}), std::invalid_argument);
  EXPECT_THROW(IntervalIndex(std::vector<double>{0.0, 1.0, 0.5}), std::invalid_argument);
  EXPECT_THROW(IntervalIndex(std::vector<double>{1.0, 1.0}), std::invalid_argument);
}

}  // namespace nefbm
