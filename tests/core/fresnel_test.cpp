#include "model/fresnel.h"

#include <complex>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "util/angle.h"

namespace nefbm {

namespace {
// The textbook complex-amplitude formulas, evaluated independently with std::complex.
Fresnel::Polarized reference_fresnel(ComplexIndex m, double theta_rad) {
  const std::complex<double> n(m.n, -m.k);
  const double c = std::cos(theta_rad), s = std::sin(theta_rad);
  const std::complex<double> ct = std::sqrt(n * n - s * s);
  const std::complex<double> rs = (c - ct) / (c + ct);
  const std::complex<double> rp = (n * n * c - ct) / (n * n * c + ct);
  return {std::norm(rs), std::norm(rp)};
}

// The same in long double, from cos theta itself, for R(beta)/R(0): with x87's
// 64-bit significand and exponent range (to 1e4932) it holds n^4 for n = 1e300
// and is 2000 times finer than double.
long double reference_ratio(ComplexIndex m, double cos_theta) {
  using LD = long double;
  const std::complex<LD> n(m.n, -static_cast<LD>(m.k));
  auto r = [&](LD c) {
    const LD s2 = (1.0L - c) * (1.0L + c);
    const std::complex<LD> ct = std::sqrt(n * n - s2);
    const std::complex<LD> rs = (c - ct) / (c + ct);
    const std::complex<LD> rp = (n * n * c - ct) / (n * n * c + ct);
    return (std::norm(rs) + std::norm(rp)) / 2;
  };
  return r(cos_theta) / r(1.0L);
}
}  // namespace

TEST(Fresnel, GlassAtNormalIncidenceIsFourPercent) {
  const Fresnel f({1.5, 0.0});
  EXPECT_NEAR(f.normal(), 0.04, 1e-15);
  EXPECT_NEAR(f.reflectance(1.0, 0.0), 0.04, 1e-15);
}

TEST(Fresnel, RpVanishesAtBrewstersAngle) {
  const double theta = std::atan(1.5);
  const Fresnel f({1.5, 0.0});
  const auto r = f.polarized(std::cos(theta), std::sin(theta) * std::sin(theta));
  EXPECT_NEAR(r.rp, 0.0, 1e-15);
  EXPECT_GT(r.rs, 0.1);
}

TEST(Fresnel, AluminiumMatchesTheClosedNormalForm) {
  // Al at 0.55 um, n = 0.958, k = 6.69 (Rakic 1995): R(0) ~ 0.9211.
  const ComplexIndex al{0.958, 6.69};
  const Fresnel f(al);
  const double r0 = ((al.n - 1) * (al.n - 1) + al.k * al.k) / ((al.n + 1) * (al.n + 1) + al.k * al.k);
  EXPECT_NEAR(f.normal(), r0, 1e-15);
  EXPECT_NEAR(f.reflectance(1.0, 0.0), r0, 1e-14);
  EXPECT_NEAR(r0, 0.9211, 1e-4);
}

TEST(Fresnel, MatchesComplexAmplitudesEverywhere) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> n(0.05, 4.0), k(0.0, 8.0), t(0.0, kPi / 2);
  for (int i = 0; i < 2000; ++i) {
    const ComplexIndex m{n(rng), i % 4 == 0 ? 0.0 : k(rng)};
    const double th = t(rng);
    const auto want = reference_fresnel(m, th);
    const auto got = Fresnel(m).polarized(std::cos(th), std::sin(th) * std::sin(th));
    EXPECT_NEAR(got.rs, want.rs, 1e-12) << m.n << " " << m.k << " " << th;
    EXPECT_NEAR(got.rp, want.rp, 1e-12) << m.n << " " << m.k << " " << th;
  }
}

TEST(Fresnel, GrazingIncidenceReflectsEverything) {
  for (ComplexIndex m : {ComplexIndex{1.5, 0}, ComplexIndex{0.96, 6.7}, ComplexIndex{1.0, 50.0}}) {
    const Fresnel f(m);
    EXPECT_NEAR(f.reflectance(0.0, 1.0), 1.0, 1e-15);
  }
}

TEST(Fresnel, IndexMatchedRatioIsItsLimit) {
  const Fresnel matched({1.0, 0.0});
  EXPECT_EQ(matched.normal(), 0.0);
  const Fresnel near({1.0 + 1e-9, 0.0});
  // Within Fresnel::kMatchedIndex of n = 1 the limit is exact to double
  // precision; at k = 1e-200, k^2 underflows and R(0) with it.
  const Fresnel faint({1.0, 1e-200}), faint2({1.0 - 1e-110, 1e-160});
  for (double b : {0.0, 10.0, 30.0, 60.0, 80.0, 89.0}) {
    const double c = cos_deg(b), s2 = sin_deg(b) * sin_deg(b);
    const double limit = (1 + std::pow(cos_deg(2 * b), 2)) / (2 * std::pow(c, 4));
    EXPECT_NEAR(matched.ratio(c, s2), limit, 1e-12 * limit) << b;
    EXPECT_NEAR(faint.ratio(c, s2), limit, 1e-12 * limit) << b;
    EXPECT_NEAR(faint2.ratio(c, s2), limit, 1e-12 * limit) << b;
    // The general formula approaches the limit (its error is of order
    // (n - 1) / cos^2 beta), keeping its digits near n = 1.
    EXPECT_NEAR(near.ratio(c, s2), limit, 1e-4 * limit) << b;
    EXPECT_TRUE(std::isfinite(near.ratio(c, s2)));
  }
}

TEST(Fresnel, StrongAbsorberStaysFiniteAndBounded) {
  const Fresnel f({1.0, 50.0});
  for (double b = 0; b <= 90.0; b += 0.5) {
    const double r = f.reflectance(cos_deg(b), sin_deg(b) * sin_deg(b));
    EXPECT_TRUE(std::isfinite(r));
    EXPECT_GE(r, 0.95);  // the p-polarized dip near grazing stays shallow
    EXPECT_LE(r, 1.0);
    EXPECT_TRUE(std::isfinite(f.ratio(cos_deg(b), sin_deg(b) * sin_deg(b))));
  }
}

// n^2 overflowed for n > 1.3e154 and n^4 for n > 1.2e77 (R = 0 or NaN); the
// index is now scaled by a power of two first. Against long double, over the
// whole range the reader accepts, grazing included.
TEST(Fresnel, RatioMatchesLongDoubleForHugeAndTinyIndices) {
  // The reference needs a long double finer and wider than double, as on
  // x86-64 (80-bit) and AArch64 (128-bit) Debian: without one this test fails
  // rather than pass unchecked.
  ASSERT_TRUE(std::numeric_limits<long double>::digits >= 64 && std::numeric_limits<long double>::max_exponent10 >= 1300)
      << "long double is not finer and wider than double here";
  const double ns[] = {1e-300, 1e-3, 0.2, 1.5, 10.0, 1e4, 1e8, 1e20, 1e77, 1e100, 1e155, 1e300, 1.7e308};
  const double ks[] = {0.0, 1e-300, 1e-3, 1.0, 100.0, 1e8, 1e100, 1e160, 1e300, 1.7e308};
  const double betas[] = {0.0, 10.0, 30.0, 60.0, 80.0, 89.0, 89.9999, 90.0 - 1e-9, std::nextafter(90.0, 0.0)};
  for (double n : ns)
    for (double k : ks) {
      const Fresnel f({n, k});
      for (double b : betas) {
        const SinCos t = sincos_deg(b);
        const double got = f.ratio(t.cos, t.sin * t.sin);
        const long double want = reference_ratio({n, k}, t.cos);
        ASSERT_TRUE(std::isfinite(got)) << n << " " << k << " " << b;
        EXPECT_NEAR(got, static_cast<double>(want), 1e-12 * static_cast<double>(want)) << n << " " << k << " " << b;
      }
    }
}

// The closed-form limit: a perfect reflector, R(beta) = R(0) = 1, once |N| is
// so large that 4 / (|N| cos beta) is below double precision; and at n = 1e8,
// R(beta)/R(0) = 1 - O(1/n) (the first-surface value 0.0433 at (30, 30, 180)
// for B = 0.05, s = 0.35 is this ratio, 1 - 6e-8, times f0, not cancellation).
TEST(Fresnel, LargeIndexTendsToAPerfectReflector) {
  for (ComplexIndex m : {ComplexIndex{1e300, 0.0}, ComplexIndex{1e-300, 1e300}, ComplexIndex{1e200, 1e200}}) {
    const Fresnel f(m);
    EXPECT_NEAR(f.normal(), 1.0, 1e-15);
    for (double b : {0.0, 30.0, 60.0, 89.0, 90.0 - 1e-9}) {
      const SinCos t = sincos_deg(b);
      EXPECT_NEAR(f.reflectance(t.cos, t.sin * t.sin), 1.0, 1e-15) << m.n << " " << m.k << " " << b;
      EXPECT_NEAR(f.ratio(t.cos, t.sin * t.sin), 1.0, 1e-15) << m.n << " " << m.k << " " << b;
    }
  }
  const Fresnel big({1e8, 0.0});
  const SinCos t = sincos_deg(30.0);
  // Dielectric, |N| >> 1: Rs ~ 1 - 4 cos/n, Rp ~ 1 - 4/(n cos), R(0) ~ 1 - 4/n.
  const double want = 1.0 - 2.0 / 1e8 * (t.cos + 1.0 / t.cos - 2.0);
  EXPECT_NEAR(big.ratio(t.cos, t.sin * t.sin), want, 1e-15);
}

}  // namespace nefbm
