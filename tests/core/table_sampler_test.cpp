#include "sampling/table_sampler.h"

#include <gtest/gtest.h>

#include "numeric/random.h"
#include "sampling/albedo_estimate.h"
#include "numeric/warp.h"
#include "sampling/split_sampler.h"
#include "support/chi2.h"
#include "support/tabulated.h"

namespace nefbm {

namespace {

// Bins: each sampler cell split in 2 x 2 (in sin^2 theta and in |dphi|),
// times the two signs of dphi. pdf / cos theta is constant inside a cell, so
// the expected probability of a bin is exact from its midpoint.
struct Binning {
  Resolution res;
  std::vector<double> sin2;  // 2n + 1 edges in sin^2 theta
  std::vector<double> phi;   // 2 c + 1 edges in |dphi|, rad, c the sampler's |dphi| cells
  explicit Binning(Resolution r) : res(r) {
    for (int j = 0; j <= res.n; ++j) {
      const double a = sin_deg(j * 90.0 / res.n), b = sin_deg((j + 1) * 90.0 / res.n);
      sin2.push_back(a * a);
      if (j < res.n) sin2.push_back(0.5 * (a * a + b * b));
    }
    sin2.back() = 1.0;
    const int cells = TableSampler::phi_cells(res.r);
    for (int c = 0; c <= cells; ++c) {
      const double e = (res.r > 1 ? BrdfTable::phi_node_deg(c, res.r) : 180.0 * c) * kRadPerDeg;
      if (c > 0) phi.push_back(0.5 * (phi.back() + e));
      phi.push_back(e);
    }
    phi.back() = kPi;
  }
  int theta_bins() const { return 2 * res.n; }
  int half_phi_bins() const { return static_cast<int>(phi.size()) - 1; }
  int phi_bins() const { return 2 * half_phi_bins(); }  // both signs
  size_t size() const { return static_cast<size_t>(theta_bins()) * phi_bins(); }

  // Bin of wi relative to wr's azimuth.
  size_t bin(const Vec3& wr, const Vec3& wi) const {
    const double v = wi.x * wi.x + wi.y * wi.y;
    const int a = std::clamp(static_cast<int>(std::upper_bound(sin2.begin(), sin2.end(), v) - sin2.begin()) - 1, 0,
                             theta_bins() - 1);
    const double phi_r = std::atan2(wr.y, wr.x), phi_i = std::atan2(wi.y, wi.x);
    double d = phi_i - phi_r;
    while (d <= -kPi) d += 2 * kPi;
    while (d > kPi) d -= 2 * kPi;
    const int k = std::clamp(static_cast<int>(std::upper_bound(phi.begin(), phi.end(), std::fabs(d)) - phi.begin()) - 1,
                             0, half_phi_bins() - 1);
    return static_cast<size_t>(a) * phi_bins() + (d < 0 ? half_phi_bins() + k : k);
  }

  // Probability of each bin under pdf(. | wr), integrating pdf dw = pdf/(2 cos) dv dphi.
  template <class Pdf>
  std::vector<double> expected(const Vec3& wr, Pdf&& pdf) const {
    std::vector<double> p(size());
    const double phi_r = std::atan2(wr.y, wr.x);
    for (int a = 0; a < theta_bins(); ++a) {
      const double v = 0.5 * (sin2[a] + sin2[a + 1]), dv = sin2[a + 1] - sin2[a];
      const double st = std::sqrt(v), ct = std::sqrt(1 - v);
      for (int b = 0; b < phi_bins(); ++b) {
        const int k = b % half_phi_bins();
        const double mid = 0.5 * (phi[k] + phi[k + 1]), width = phi[k + 1] - phi[k];
        const double at = phi_r + (b < half_phi_bins() ? mid : -mid);
        const Vec3 wi{st * std::cos(at), st * std::sin(at), ct};
        p[static_cast<size_t>(a) * phi_bins() + b] = pdf(wi) / (2 * ct) * dv * width;
      }
    }
    return p;
  }
};

struct Case {
  const char* name;
  Material material;
  Resolution res;
};

std::vector<Case> cases() {
  return {
      {"cauchy s=0.35", test::one_reference(FirstSurface::cauchy(0.05, 0.35)), {12, 12, 24}},
      {"narrow gaussian s=0.02", test::one_reference(FirstSurface::gaussian(0.5, 0.02)), {16, 16, 32}},
      {"table 4 decades", test::one_reference(FirstSurface::table({{0, 50.0}, {1, 5.0}, {3, 0.05}, {10, 0.005}})), {10, 10, 20}},
      {"hot spot tau=3", test::one_reference(FirstSurface::cauchy(0.04, 0.6), 3.0, 20.0), {12, 12, 24}},
  };
}

}  // namespace

TEST(TableSampler, ChiSquareAgainstItsOwnPdf) {
  // Fast tier: 10^6 samples per (material, theta_r). Several theta_r between
  // rows, so the row mixture is exercised.
  for (const Case& c : cases()) {
    const BrdfTable t = test::tabulate(c.material, c.res);
    const TableSampler s(t);
    const Binning bins(c.res);
    for (double theta_r : {5.0, 37.3, 71.0, 86.0}) {
      const Vec3 wr = direction(Degrees(theta_r), Degrees(23.0));
      Rng rng(17, static_cast<uint64_t>(theta_r * 10));
      const int n = 1000000;
      std::vector<double> obs(bins.size(), 0.0);
      for (int i = 0; i < n; ++i) {
        const SampledDirection d = s.sample(s.receiver(wr), {rng.uniform(), rng.uniform(), rng.uniform(), rng.uniform()});
        ASSERT_TRUE(d.valid);
        ASSERT_NEAR(d.pdf, s.pdf(s.receiver(wr), d.wi), 1e-9 * d.pdf) << c.name;
        obs[bins.bin(wr, d.wi)] += 1;
      }
      std::vector<double> exp = bins.expected(wr, [&](const Vec3& wi) { return s.pdf(s.receiver(wr), wi); });
      double total = 0;
      for (double& e : exp) total += e, e *= n;
      EXPECT_NEAR(total, 1.0, 1e-9) << c.name;
      const test::Chi2Result r = test::chi2_test(obs, exp);
      EXPECT_EQ(r.unexpected, 0.0) << c.name;
      // 16 tests here: 1e-4 each keeps the family's false-alarm rate under 0.2%.
      EXPECT_GT(r.p_value, 1e-4) << c.name << " theta_r=" << theta_r << " chi2=" << r.statistic << " dof=" << r.dof;
    }
  }
}

TEST(TableSampler, ChiSquareDetectsAWrongPdf) {
  // Power check: the same samples tested against the cosine density must fail.
  const Case c = cases()[1];
  const BrdfTable t = test::tabulate(c.material, c.res);
  const TableSampler s(t);
  const Binning bins(c.res);
  const Vec3 wr = direction(Degrees(37.3), Degrees(0.0));
  Rng rng(1);
  std::vector<double> obs(bins.size(), 0.0);
  for (int i = 0; i < 200000; ++i)
    obs[bins.bin(wr, s.sample(s.receiver(wr), {rng.uniform(), rng.uniform(), rng.uniform(), rng.uniform()}).wi)] += 1;
  std::vector<double> exp = bins.expected(wr, [](const Vec3& wi) { return cosine_pdf(wi); });
  for (double& e : exp) e *= 200000;
  EXPECT_LT(test::chi2_test(obs, exp).p_value, 1e-12);
}

TEST(TableSampler, PdfIntegratesToOneEverywhere) {
  for (const Case& c : cases()) {
    const BrdfTable t = test::tabulate(c.material, c.res);
    const TableSampler s(t);
    const Binning bins(c.res);
    for (double theta_r : {0.0, 0.3, 12.0, 37.3, 45.0, 89.0, 89.99}) {
      const Vec3 wr = direction(Degrees(theta_r), Degrees(-70.0));
      double total = 0;
      for (double p : bins.expected(wr, [&](const Vec3& wi) { return s.pdf(s.receiver(wr), wi); })) total += p;
      EXPECT_NEAR(total, 1.0, 1e-10) << c.name << " theta_r=" << theta_r;
    }
  }
}

// sample() reports the density pdf() gives its direction (the same cell,
// found from the direction alone), and draws only where the table has a
// value, on coarse and fine grids.
TEST(TableSampler, SampleAgreesWithPdfAndLookupOnEveryGrid) {
  const Material m = test::one_reference(FirstSurface::cauchy(0.05, 0.2));
  for (const Resolution res : {Resolution{6, 6, 12}, Resolution{12, 12, 24}, Resolution{16, 16, 32}, Resolution{40, 40, 80}}) {
    const BrdfTable t = test::tabulate(m, res);
    const TableSampler s(t);
    Rng rng(8);
    for (double theta_r : {0.0, 23.0, 61.0, 88.0}) {
      const Vec3 wr = direction(Degrees(theta_r), Degrees(200.0));
      const TableSampler::Receiver rc = s.receiver(wr);
      for (int i = 0; i < 5000; ++i) {
        const SampledDirection d = s.sample(rc, {rng.uniform(), rng.uniform(), rng.uniform(), rng.uniform()});
        ASSERT_TRUE(d.valid) << res.str();
        ASSERT_NEAR(length(d.wi), 1.0, 1e-14);
        ASSERT_NEAR(d.pdf, s.pdf(rc, d.wi), 1e-12 * d.pdf) << res.str() << " theta_r " << theta_r << " sample " << i;
        ASSERT_GT(t.lookup(BrdfTable::coords(wr, d.wi, res)), 0.0) << res.str();
      }
    }
  }
}

TEST(TableSampler, EmptyRowsAreFlaggedAndSkipped) {
  // A pure Lambertian table has no residual: every row is empty, nothing is sampled.
  const Material lambert = test::material({test::reference(FirstSurface::table({{0, 0.0}}), 1.5, 0, 0.1, 0.0)});
  const BrdfTable t = test::tabulate(lambert, {6, 6, 12});
  const TableSampler s(t);
  EXPECT_EQ(s.empty_rows(), 6);
  const Vec3 wr = direction(Degrees(30.0), Degrees(0.0));
  EXPECT_FALSE(s.sample(s.receiver(wr), {0.5, 0.5, 0.5, 0.5}).valid);
  EXPECT_EQ(s.pdf(s.receiver(wr), direction(Degrees(30.0), Degrees(180.0))), 0.0);
  // The split sampler then samples only the cosine, with the full weight.
  const SplitSampler split(s);
  const SampledDirection d = split.sample(split.receiver(wr), {0.7, 0.3, 0.6, 0.1});
  ASSERT_TRUE(d.valid);
  EXPECT_NEAR(d.pdf, cosine_pdf(d.wi), 1e-15);
}

// bytes_for(resolution), which the sweep report and the memory caps use
// without building, is what a built table and sampler hold.
TEST(TableSampler, BytesForAResolutionAreWhatABuiltOneHolds) {
  const Material m = test::one_reference(FirstSurface::cauchy(0.1, 0.1));
  for (const Resolution res : {Resolution{4, 6, 10}, Resolution{7, 5, 3}}) {
    const BrdfTable t = test::tabulate(m, res);
    const TableSampler s(t);
    size_t rows = 0;
    for (const AliasMap& a : s.rows()) rows += a.bytes();
    EXPECT_EQ(s.bytes(), TableSampler::bytes_for(res)) << res.str();
    EXPECT_GT(s.bytes(), rows) << res.str();  // the maps and the per-column and per-azimuth extras
    // A cell a row between each two azimuth nodes.
    EXPECT_EQ(rows, static_cast<size_t>(res.m) * res.n * (res.r - 1) * (sizeof(AliasMap::Bin) + sizeof(double))) << res.str();
    EXPECT_EQ(t.bytes(), (t.values().size() + t.rho_d().size()) * sizeof(double)) << res.str();
  }
}

// With rho_d = 0 nothing but the alias maps samples the table, so they must
// reach every direction where its lookup is above 0: the edge of a lobe
// narrower than a cell too, which the lookup interpolates into cells whose
// centres hold 0 (weights of the centres' residual alone left a quarter of
// this albedo at 60 deg unsampled).
TEST(TableSampler, WithoutRhoDEveryDirectionWithAValueCanBeSampled) {
  const Material m = test::one_reference(FirstSurface::gaussian(0.5, 0.02), 20.0, 40.0, 0.0, 0.0);
  const BrdfTable t = test::tabulate(m, {10, 10, 20});
  for (int i = 0; i < 10; ++i) ASSERT_EQ(t.rho_d(i), 0.0) << i;
  const TableSampler s(t);
  const SplitSampler split(s);
  Rng rng(7);
  double valued = 0.0, missed = 0.0;  // sums of the value over cosine-distributed pairs
  for (int n = 0; n < 400000; ++n) {
    const Vec3 wr = sample_cosine(rng.uniform(), rng.uniform()), wi = sample_cosine(rng.uniform(), rng.uniform());
    const double f = split.eval(wr, wi);
    valued += f;
    if (!(split.pdf(split.receiver(wr), wi) > 0.0)) missed += f;
  }
  ASSERT_GT(valued, 0.0);
  EXPECT_LT(missed, 1e-9 * valued) << missed / valued;
  // And so its sampled albedo is the table's, up to noise.
  for (double theta : {30.0, 60.0, 80.0}) {
    const MonteCarloEstimate e = estimate_albedo(split, theta, 400000, 11);
    EXPECT_LT(std::fabs(e.mean - table_albedo(t, theta)), 4 * e.stderr_ + 1e-12)
        << theta << " deg: sampled " << e.mean << " +- " << e.stderr_ << ", table " << table_albedo(t, theta);
  }
}

TEST(TableSampler, StiffCasesKeepTheirMass) {
  // s = 0.005 at 10 x 10 x 20, tau = 0 and a 4-decade table peak: finite,
  // every row keeps residual mass, and the sampled albedo matches the table's.
  const std::vector<Material> stiff{
      test::one_reference(FirstSurface::gaussian(0.5, 0.005)),
      test::one_reference(FirstSurface::cauchy(0.1, 0.3), 0.0, 40.0),
      test::one_reference(FirstSurface::table({{0, 50.0}, {1, 5.0}, {3, 0.05}, {10, 0.005}})),
  };
  for (const Material& m : stiff) {
    const BrdfTable t = test::tabulate(m, {10, 10, 20});
    const TableSampler s(t);
    for (int i = 0; i < 10; ++i) EXPECT_TRUE(std::isfinite(s.row_residual_albedo(i)));
    const SplitSampler split(s);
    Rng rng(4);
    const Vec3 wr = direction(Degrees(40.0), Degrees(0.0));
    double sum = 0;
    const int n = 200000;
    for (int i = 0; i < n; ++i) {
      const SampledDirection d = split.sample(split.receiver(wr), {rng.uniform(), rng.uniform(), rng.uniform(), rng.uniform()});
      ASSERT_TRUE(d.valid);
      const double f = split.eval(wr, d.wi);
      ASSERT_TRUE(std::isfinite(d.pdf) && std::isfinite(f));
      sum += f * d.wi.z / d.pdf;
    }
    EXPECT_NEAR(sum / n, table_albedo(t, 40.0), 0.01 * table_albedo(t, 40.0));
  }
}

}  // namespace nefbm
