#include "model/reference.h"

#include <random>

#include <gtest/gtest.h>

#include "support/make_reference.h"

namespace nefbm {

namespace {
BrdfTerms eval_at(const Reference& r, double ti, double tr, double phi) {
  const SignedGeometry sg{Degrees(ti), Degrees(tr), Degrees(phi)};
  return r.eval(BrdfGeometry::from_directions(sg.wi(), sg.wr()));
}

bool finite(const BrdfTerms& t) {
  return std::isfinite(t.first_surface) && std::isfinite(t.diffuse) && std::isfinite(t.volumetric) &&
         t.first_surface >= 0 && t.diffuse >= 0 && t.volumetric >= 0;
}

// The stiff and limit cases of the issue, each a full reference.
std::vector<std::pair<const char*, Reference>> limit_cases() {
  using test::reference;
  return {
      {"index-matched n=1 k=0", reference(FirstSurface::cauchy(0.1, 0.3), 1.0, 0.0)},
      {"k=50", reference(FirstSurface::gaussian(0.9, 0.1), 1.0, 50.0)},
      {"s=0.005 gaussian", reference(FirstSurface::gaussian(0.5, 0.005))},
      {"s=0.005 cauchy", reference(FirstSurface::cauchy(0.5, 0.005))},
      {"s=2 gaussian", reference(FirstSurface::gaussian(0.5, 2.0))},
      {"s=2 cauchy", reference(FirstSurface::cauchy(0.5, 2.0))},
      {"tau=0", reference(FirstSurface::cauchy(0.1, 0.3), 1.5, 0.0, 0.05, 0.01, 0.0, 40.0)},
      {"Omega=0", reference(FirstSurface::cauchy(0.1, 0.3), 1.5, 0.0, 0.05, 0.01, 20.0, 0.0)},
      {"tau=Omega=0", reference(FirstSurface::gaussian(0.1, 0.3), 1.5, 0.0, 0.05, 0.01, 0.0, 0.0)},
      {"table 4 decades", reference(FirstSurface::table({{0, 50.0}, {1, 5.0}, {3, 0.05}, {10, 0.005}, {90, 0.005}}))},
  };
}
}  // namespace

TEST(Reference, FollowsEquationTen) {
  const Reference r = test::reference(FirstSurface::cauchy(0.05, 0.35), 1.55, 0.0, 0.08, 0.01, 20, 40);
  const SignedGeometry sg{Degrees(30), Degrees(50), Degrees(150)};
  const Vec3 wi = sg.wi(), wr = sg.wr();
  const Vec3 h = normalize(wi + wr);
  const double tn = std::acos(h.z), b = std::acos(dot(wi, h));
  const double c2 = std::cos(tn) * std::cos(tn), tan2 = std::tan(tn) * std::tan(tn);
  const double d = 0.35 * 0.35 / (kPi * c2 * c2 * std::pow(0.35 * 0.35 + tan2, 2));
  const double f0 = 0.05 * d / (4 * c2);
  const double tnd = tn * kDegPerRad, bd = b * kDegPerRad;
  const double so = (1 + tnd / 40 * std::exp(-2 * bd / 20)) / (1 + tnd / 40);
  const Fresnel fr({1.55, 0.0});
  const double ratio = fr.reflectance(std::cos(b), std::sin(b) * std::sin(b)) / fr.normal();
  const double want_fs = ratio * f0 * c2 / (wi.z * wr.z) * so;
  const BrdfTerms t = eval_at(r, 30, 50, 150);
  EXPECT_NEAR(t.first_surface, want_fs, 1e-12 * want_fs);
  EXPECT_DOUBLE_EQ(t.diffuse, 0.08);
  EXPECT_NEAR(t.volumetric, 2 * 0.01 / (wi.z + wr.z), 1e-15);
}

TEST(Reference, IsReciprocal) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> th(0.0, 89.99), ph(-180.0, 180.0);
  for (auto& [name, r] : limit_cases()) {
    for (int i = 0; i < 500; ++i) {
      const Vec3 a = direction(Degrees(th(rng)), Degrees(ph(rng)));
      const Vec3 b = direction(Degrees(th(rng)), Degrees(ph(rng)));
      const double ab = r.eval(BrdfGeometry::from_directions(a, b)).total();
      const double ba = r.eval(BrdfGeometry::from_directions(b, a)).total();
      ASSERT_NEAR(ab, ba, 1e-12 * std::max(1.0, ab)) << name;
    }
  }
}

TEST(Reference, LimitCasesStayFiniteEverywhere) {
  const double angles[] = {0.0, 1e-9, 0.5, 30.0, 60.0, 85.0, 89.0, 89.9, 89.999, 89.999999};
  const double phis[] = {0.0, 1e-9, 45.0, 90.0, 179.0, 180.0};
  for (auto& [name, r] : limit_cases())
    for (double ti : angles)
      for (double tr : angles)
        for (double phi : phis) ASSERT_TRUE(finite(eval_at(r, ti, tr, phi))) << name << " " << ti << " " << tr << " " << phi;
}

// Every parameter at the ends of what the reader accepts (MaterialBounds; n
// and k unbounded; tau at the smallest normal double), at the most grazing
// geometries: theta up to the double below 90 deg, where cos = 2.5e-16.
TEST(Reference, ExtremeParametersStayFiniteAtExtremeGeometries) {
  using test::reference;
  const double mb = MaterialBounds::max_value, lo = MaterialBounds::min_slope, hi = MaterialBounds::max_slope;
  const std::vector<FirstSurface> forms{FirstSurface::cauchy(mb, lo), FirstSurface::cauchy(mb, hi),
                                        FirstSurface::gaussian(mb, lo), FirstSurface::gaussian(mb, hi),
                                        FirstSurface::cauchy(1e-300, 0.35),
                                        FirstSurface::table({{0, 1e-300}, {1, mb}, {90, 0}}),
                                        FirstSurface::table({{0, mb}, {90, mb}})};
  const ComplexIndex indices[] = {{1.0, 0.0}, {1.0 + 0x1p-52, 0.0}, {1.0, 1e-200}, {1.0, 1e-99},
                                  {1e300, 0.0}, {1e-300, 1e300}, {1.7e308, 1.7e308}};
  const double top = std::nextafter(90.0, 0.0);
  const double angles[] = {0.0, 30.0, 89.0, 89.9999, 90.0 - 1e-9, top, -top};
  const double phis[] = {0.0, 1e-9, 90.0, 179.9999, 180.0};
  for (size_t f = 0; f < forms.size(); ++f)
    for (const ComplexIndex m : indices)
      for (double tau : {0.0, 2.2250738585072014e-308, 20.0}) {
        const Reference r = reference(forms[f], m.n, m.k, mb, mb, tau, tau == 0.0 ? 0.0 : 40.0);
        for (double ti : angles)
          for (double tr : angles)
            for (double phi : phis)
              ASSERT_TRUE(finite(eval_at(r, ti, tr, phi)))
                  << "form " << f << " n " << m.n << " k " << m.k << " tau " << tau << " at " << ti << " " << tr << " " << phi;
      }
}

TEST(Reference, HorizonGivesZero) {
  const Reference r = test::reference(FirstSurface::cauchy(0.1, 0.3));
  EXPECT_EQ(eval_at(r, 90, 30, 180).total(), 0.0);
  EXPECT_EQ(eval_at(r, 30, 90, 180).total(), 0.0);
  EXPECT_EQ(eval_at(r, 30, 100, 180).total(), 0.0);
}

TEST(Reference, TauZeroKeepsOnlyRetroreflectionShadowFree) {
  const Reference r0 = test::reference(FirstSurface::cauchy(0.1, 0.3), 1.5, 0.0, 0.0, 0.0, 0.0, 40.0);
  // At retroreflection beta = 0, so SO = 1; elsewhere SO = Omega/(Omega + theta_N).
  const BrdfTerms retro = eval_at(r0, 40, 40, 0);
  EXPECT_GT(retro.first_surface, 0.0);
  const BrdfTerms mirror = eval_at(r0, 40, 40, 180);  // theta_N = 0: SO = 1 as well
  EXPECT_GT(mirror.first_surface, 0.0);
}

}  // namespace nefbm
