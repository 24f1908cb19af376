#include "model/albedo.h"

#include <gtest/gtest.h>

#include "model/reference.h"
#include "numeric/quadrature.h"
#include "support/make_reference.h"

namespace nefbm {

namespace {

// Breakpoints in [lo, hi] at centre +- width * 2^k: where a narrow lobe lives.
std::vector<double> graded(double lo, double hi, double centre, double width) {
  std::vector<double> b{lo, hi};
  for (double w = width / 16; w < (hi - lo); w *= 2) {
    if (centre - w > lo) b.push_back(centre - w);
    if (centre + w < hi) b.push_back(centre + w);
  }
  if (centre > lo && centre < hi) b.push_back(centre);
  std::sort(b.begin(), b.end());
  return b;
}

// An independent check: the first-surface albedo straight from eq. 10 over
// wr = (theta_r, phi_r), nothing shared with albedo.cpp but Reference::eval.
double brute_force_first_surface(const Reference& r, double theta_i_deg, double lobe_width_rad) {
  const double ti = theta_i_deg * kRadPerDeg;
  const Vec3 wi = direction(Degrees(theta_i_deg), Degrees(0));
  auto over_theta = [&](double tr) {
    const double st = std::sin(tr);
    auto over_phi = [&](double phi) {
      const Vec3 wr{st * std::cos(phi), st * std::sin(phi), std::cos(tr)};
      return r.eval(BrdfGeometry::from_directions(wi, wr)).first_surface;
    };
    const double w = std::min(kPi, lobe_width_rad / std::max(st, 1e-3));
    const double inner = 2 * integrate(over_phi, graded(0, kPi, kPi, w), 1e-10).value;
    return inner * std::cos(tr) * st;
  };
  return integrate(over_theta, graded(0, kPi / 2, ti, lobe_width_rad), 1e-9).value;
}

}  // namespace

TEST(Albedo, LambertianAndVolumetricMatchTheirClosedForms) {
  const double rho_d = 0.07, rho_v = 0.02;
  const Reference r = test::reference(FirstSurface::cauchy(0.01, 0.3), 1.5, 0.0, rho_d, rho_v);
  for (double t : {0.0, 10.0, 45.0, 80.0, 89.0, 89.9, 89.999}) {
    const BrdfTerms a = directional_albedo(r, Degrees(t));
    const double mu = cos_deg(t);
    const double vol = 4 * kPi * rho_v * (1 - mu * std::log((1 + mu) / mu));
    EXPECT_NEAR(a.diffuse, kPi * rho_d, 1e-12) << t;
    EXPECT_NEAR(a.volumetric, vol, 1e-9 * vol) << t;
  }
  EXPECT_NEAR(directional_albedo(r, Degrees(0)).volumetric, 4 * kPi * rho_v * (1 - std::log(2.0)), 1e-10);
}

TEST(Albedo, FirstSurfaceMatchesAnIndependentQuadrature) {
  struct Case { const char* name; Reference r; double width; };
  const std::vector<Case> cases{
      {"cauchy s=0.35", test::reference(FirstSurface::cauchy(0.05, 0.35)), 0.5},
      {"gaussian s=0.1 metal", test::reference(FirstSurface::gaussian(0.9, 0.1), 0.96, 6.7), 0.2},
      {"table", test::reference(FirstSurface::table({{0, 3.0}, {5, 0.6}, {15, 0.02}, {90, 0.001}})), 0.2},
  };
  for (const Case& c : cases)
    for (double t : {0.0, 30.0, 60.0, 80.0}) {
      const double want = brute_force_first_surface(c.r, t, c.width);
      const double got = directional_albedo(c.r, Degrees(t)).first_surface;
      EXPECT_NEAR(got, want, 1e-6 * want) << c.name << " theta_i=" << t;
    }
}

TEST(Albedo, NarrowLobeAtGrazingIsAccurate) {
  // The hardest case: s = 0.005 at theta_i = 89 deg, to 1e-4 relative.
  for (const FirstSurface& f : {FirstSurface::gaussian(0.5, 0.005), FirstSurface::cauchy(0.5, 0.005)}) {
    const Reference r = test::reference(f);
    const double want = brute_force_first_surface(r, 89.0, 0.02);
    const double got = directional_albedo(r, Degrees(89.0)).first_surface;
    EXPECT_NEAR(got, want, 1e-5 * want);
  }
}

TEST(Albedo, NearlyIdealMirrorReturnsB) {
  // With SO ~ 1 (huge tau), R/R0 ~ 1 (k = 50) and a narrow lobe, the albedo at
  // normal incidence is B times the mass of D cos, i.e. B.
  const Reference r = test::reference(FirstSurface::gaussian(0.8, 0.01), 1.0, 50.0, 0.0, 0.0, 1e12, 40.0);
  EXPECT_NEAR(directional_albedo(r, Degrees(0)).first_surface, 0.8, 1e-6);
}

TEST(Albedo, FirstSurfaceGrowsWithoutBoundAtGrazing) {
  const Reference r = test::reference(FirstSurface::cauchy(0.05, 0.35));
  double prev = 0.0;
  for (double t : {80.0, 85.0, 89.0, 89.9, 89.99, 89.999}) {
    const double a = directional_albedo(r, Degrees(t)).first_surface;
    EXPECT_TRUE(std::isfinite(a));
    EXPECT_GT(a, prev) << t;
    prev = a;
  }
  EXPECT_GT(prev, 10.0);
  EXPECT_EQ(directional_albedo(r, Degrees(90)).total(), 0.0);
}

// A Cauchy lobe far wider than any slope (s >> tan theta) is D ~ 1 / (pi s^2
// cos^4): the first-surface albedo falls as 1 / s^2. It kept that law only
// while 1 - s / hypot(s, r) kept digits: off by 1e-3 at s = 3e7, 0 at 1e8.
TEST(Albedo, WideCauchyLobesFallAsOneOverSSquared) {
  const auto scaled = [](double s) {
    const Reference r = test::reference(FirstSurface::cauchy(0.5, s), 1.5, 0.0, 0.0, 0.0);
    return directional_albedo(r, Degrees(10)).first_surface * s * s;
  };
  const double at_1e5 = scaled(1e5);
  ASSERT_GT(at_1e5, 0.0);
  for (double s : {3e7, 1e8, 1e12, 1e20}) EXPECT_NEAR(scaled(s) / at_1e5, 1.0, 1e-6) << "s = " << s;
}

TEST(Albedo, LimitCasesAreFinite) {
  const std::vector<Reference> refs{
      test::reference(FirstSurface::cauchy(0.1, 0.3), 1.0, 0.0),
      test::reference(FirstSurface::gaussian(0.9, 0.1), 1.0, 50.0),
      test::reference(FirstSurface::gaussian(0.5, 0.005)),
      test::reference(FirstSurface::cauchy(0.5, 2.0)),
      test::reference(FirstSurface::gaussian(0.5, 2.0)),
      test::reference(FirstSurface::cauchy(0.1, 0.3), 1.5, 0.0, 0.05, 0.01, 0.0, 40.0),
      test::reference(FirstSurface::cauchy(0.1, 0.3), 1.5, 0.0, 0.05, 0.01, 20.0, 0.0),
      test::reference(FirstSurface::table({{0, 50.0}, {1, 5.0}, {3, 0.05}, {10, 0.005}})),
  };
  for (const Reference& r : refs)
    for (double t : {0.0, 45.0, 89.0, 89.999}) {
      const BrdfTerms a = directional_albedo(r, Degrees(t));
      EXPECT_TRUE(std::isfinite(a.total()) && a.first_surface >= 0) << t;
    }
}

}  // namespace nefbm
