#include "model/material.h"

#include <gtest/gtest.h>

#include "support/make_reference.h"

namespace nefbm {

namespace {
Material two_reference(bool with_dhr) {
  std::vector<Reference> refs{
      Reference(test::params(FirstSurface::cauchy(0.05, 0.35), 1.55, 0.0, 0.08, 0.01, 20, 40, 0.45)),
      Reference(test::params(FirstSurface::gaussian(0.2, 0.1), 1.60, 0.02, 0.15, 0.02, 10, 30, 0.65)),
  };
  std::optional<PiecewiseLinear> dhr;
  if (with_dhr)
    dhr = PiecewiseLinear({{0.40, 0.06}, {0.55, 0.20}, {0.70, 0.31}}, PiecewiseLinear::Outside::hold);
  return test::material(std::move(refs), dhr, 10.0);
}

const BrdfGeometry kGeo = [] {
  const SignedGeometry sg{Degrees(25), Degrees(40), Degrees(160)};
  return BrdfGeometry::from_directions(sg.wi(), sg.wr());
}();
}  // namespace

TEST(Material, EquationElevenInterpolatesScaledReferences) {
  const Material m = two_reference(true);
  const double a1 = m.reference_dhr()[0], a2 = m.reference_dhr()[1];
  const double r1 = m.references()[0].eval(kGeo).total(), r2 = m.references()[1].eval(kGeo).total();
  const double lambda = 0.50;  // a quarter of the way from 0.45 to 0.65
  const double dhr = 0.06 + (0.50 - 0.40) / 0.15 * (0.20 - 0.06);
  const double want = dhr * (r1 / a1 * 0.75 + r2 / a2 * 0.25);
  EXPECT_NEAR(m.eval(m.weights_at(lambda), kGeo).total(), want, 1e-13 * want);
  // Outside the references only the nearest one is used, with weight 1.
  EXPECT_NEAR(m.eval(m.weights_at(0.40), kGeo).total(), 0.06 * r1 / a1, 1e-14);
  EXPECT_NEAR(m.eval(m.weights_at(0.75), kGeo).total(), 0.31 * r2 / a2, 1e-14);
}

TEST(Material, AlbedoAtTheDhrIncidenceIsTheDhrSpectrum) {
  const Material m = two_reference(true);
  for (double lambda : {0.38, 0.45, 0.50, 0.55, 0.62, 0.65, 0.78}) {
    const double want = (*m.dhr())(lambda);
    EXPECT_NEAR(m.albedo(m.weights_at(lambda), Degrees(10)).total(), want, 1e-7 * want) << lambda;
  }
}

TEST(Material, WithoutDhrReferencesArePlainlyInterpolated) {
  const Material m = two_reference(false);
  const double r1 = m.references()[0].eval(kGeo).total(), r2 = m.references()[1].eval(kGeo).total();
  EXPECT_NEAR(m.eval(m.weights_at(0.55), kGeo).total(), 0.5 * (r1 + r2), 1e-15);
}

TEST(Material, TermsAreScaledAlikeAndSumToTheTotal) {
  const Material m = two_reference(true);
  const BrdfTerms t = m.eval(m.weights_at(0.58), kGeo);
  EXPECT_NEAR(t.first_surface + t.diffuse + t.volumetric, t.total(), 1e-16);
  const BrdfTerms t1 = m.references()[0].eval(kGeo), t2 = m.references()[1].eval(kGeo);
  const ReferenceWeights w = m.weights_at(0.58);
  EXPECT_NEAR(t.diffuse, w.c[0] * t1.diffuse + w.c[1] * t2.diffuse, 1e-15);
}

TEST(Material, ChannelCoefficientsAreTheWeightedMean) {
  // C_cj against a fine midpoint sum of eq. 11's weights over the channel.
  for (bool with_dhr : {false, true}) {
    const Material m = two_reference(with_dhr);
    for (const Channel& ch : default_channels()) {
      const ReferenceWeights c = m.weights_for(ch);
      const int n = 200000;
      const double lo = ch.weight.front(), hi = ch.weight.back();
      std::vector<double> want(2, 0.0);
      double den = 0.0;
      for (int i = 0; i < n; ++i) {
        const double l = lo + (i + 0.5) * (hi - lo) / n;
        const double w = ch.weight(l);
        const ReferenceWeights a = m.weights_at(l);
        want[0] += w * a.c[0];
        want[1] += w * a.c[1];
        den += w;
      }
      EXPECT_NEAR(c.c[0], want[0] / den, 1e-9) << ch.name;
      EXPECT_NEAR(c.c[1], want[1] / den, 1e-9) << ch.name;
    }
  }
}

TEST(Material, TriangularChannelIntegratesExactly) {
  const Material m = two_reference(true);
  const Channel tri{"T", PiecewiseLinear({{0.45, 0.0}, {0.55, 1.0}, {0.65, 0.0}}, PiecewiseLinear::Outside::zero)};
  const ReferenceWeights c = m.weights_for(tri);
  // Symmetric weight on a symmetric pair of references: without the DHR the
  // coefficients would be 1/2 each; the DHR factor makes them its own means.
  double num0 = 0, num1 = 0, den = 0;
  const int n = 400000;
  for (int i = 0; i < n; ++i) {
    const double l = 0.45 + (i + 0.5) * 0.2 / n, w = tri.weight(l);
    const ReferenceWeights a = m.weights_at(l);
    num0 += w * a.c[0], num1 += w * a.c[1], den += w;
  }
  EXPECT_NEAR(c.c[0], num0 / den, 1e-10);
  EXPECT_NEAR(c.c[1], num1 / den, 1e-10);
}

TEST(Material, ZeroModelDhrIsRefused) {
  std::vector<Reference> refs{Reference(test::params(FirstSurface::table({{0, 0.0}}), 1.5, 0, 0, 0))};
  const PiecewiseLinear dhr({{0.4, 0.5}}, PiecewiseLinear::Outside::hold);
  EXPECT_THROW(test::material(std::move(refs), dhr), ReferenceDhrTooSmall);
}

// A_j of 2e-201 is a normal double, but dividing by it scales the reference
// by 1.5e200 (a denormal B gave a denormal A_j, and NaN).
TEST(Material, ModelDhrTooSmallToDivideByIsRefused) {
  const double b = 1e-200;
  std::vector<Reference> refs{Reference(test::params(FirstSurface::cauchy(b, 0.35), 1.5, 0, 0, 0))};
  const PiecewiseLinear dhr({{0.4, 0.5}}, PiecewiseLinear::Outside::hold);
  try {
    test::material(std::move(refs), dhr);
    ADD_FAILURE() << "accepted";
  } catch (const ReferenceDhrTooSmall& e) {
    EXPECT_EQ(e.index, 0u);
    EXPECT_NE(std::string(e.what()).find("below 1e-100"), std::string::npos) << e.what();
  }
}

// The worst case the bounds allow, after eq. 11's division by the smallest
// A_j accepted: f0 = B / (4 pi s^2) = 8e98 at theta_N = 0 with B = 1e50,
// s = 1e-25, seen at the grazing mirror direction (cos theta = 2.5e-16 at the
// double below 90 deg), through the index-matched R(beta)/R(0) ~ 1/cos^4 beta,
// and divided by A_j ~ pi 1e-100 (tau = Omega = 0 leave the first surface no
// albedo). Eq. 10 gives 3.4e192 and eq. 11 1.1e292: finite.
TEST(Material, BoundsKeepEquationElevenFiniteAtGrazing) {
  const double mb = MaterialBounds::max_value;
  std::vector<Reference> refs;
  for (const FirstSurface& f : {FirstSurface::cauchy(mb, MaterialBounds::min_slope),
                                FirstSurface::gaussian(mb, MaterialBounds::min_slope),
                                FirstSurface::table({{0, mb}, {90, mb}})})
    refs.emplace_back(test::params(f, 1.0, 0.0, MaterialBounds::min_reference_dhr, 0, 0, 0,
                                   0.4 + 0.1 * static_cast<double>(refs.size())));
  const PiecewiseLinear dhr({{0.4, 1.0}}, PiecewiseLinear::Outside::hold);
  const Material m = test::material(std::move(refs), dhr);
  for (double a : m.reference_dhr()) EXPECT_GE(a, MaterialBounds::min_reference_dhr);
  const double top = std::nextafter(90.0, 0.0);
  for (double lambda : {0.4, 0.45, 0.6}) {
    const ReferenceWeights w = m.weights_at(lambda);
    for (double t : {89.9999, 90.0 - 1e-9, top}) {
      const SignedGeometry sg{Degrees(t), Degrees(t), Degrees(180.0)};
      const double v = m.eval(w, BrdfGeometry::from_directions(sg.wi(), sg.wr())).total();
      EXPECT_TRUE(std::isfinite(v)) << lambda << " " << t;
      EXPECT_GT(v, 1e100) << lambda << " " << t;  // the case is as extreme as claimed
    }
  }
  const SignedGeometry worst{Degrees(top), Degrees(top), Degrees(180.0)};
  EXPECT_GT(m.eval(m.weights_at(0.4), BrdfGeometry::from_directions(worst.wi(), worst.wr())).total(), 1e292);
}

// A narrow Gaussian lobe's far tail, exp(-x) for x up to 745, lies below the
// smallest normal double: every term eq. 11 gives (and each reference's eq.
// 10) is 0 or normal, never a denormal, across the tail's whole range. The
// sweep reaches the tail: its largest value below 1e-300 is nonzero.
TEST(Material, AGaussianTailGivesNoDenormal) {
  std::vector<Reference> refs{Reference(test::params(FirstSurface::gaussian(0.5, 0.1), 1.5, 0.0, 0.0, 0.0, 10, 30, 0.55))};
  const Material m = test::material(std::move(refs), std::nullopt);
  const ReferenceWeights w = m.weights_at(0.55);
  const auto normal_or_zero = [](double v) { return v == 0.0 || std::fpclassify(v) == FP_NORMAL; };
  double deepest = 0.0;
  // wi and wr at one azimuth, both at t: theta_N = t, and x = tan^2 t / s^2
  // runs from 700 to 745 between 69.3 and 69.9 degrees.
  for (double t = 69.0; t < 70.0; t += 1e-5) {
    const SignedGeometry sg{Degrees(t), Degrees(t), Degrees(0.0)};
    const BrdfGeometry g = BrdfGeometry::from_directions(sg.wi(), sg.wr());
    for (const BrdfTerms& terms : {m.eval(w, g), m.references()[0].eval(g)})
      for (double v : {terms.first_surface, terms.diffuse, terms.volumetric, terms.total()}) {
        ASSERT_TRUE(normal_or_zero(v)) << t << ": " << v;
        if (v > 0.0 && v < 1e-300) deepest = std::max(deepest, v);
      }
  }
  EXPECT_GT(deepest, 0.0);
}

}  // namespace nefbm
