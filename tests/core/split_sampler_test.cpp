#include "sampling/split_sampler.h"

#include <gtest/gtest.h>

#include "numeric/random.h"
#include "numeric/warp.h"
#include "sampling/albedo_estimate.h"
#include "support/tabulated.h"

namespace nefbm {

TEST(SplitSampler, PdfIsTheExactMixture) {
  const Material m = test::one_reference(FirstSurface::cauchy(0.05, 0.35), 20.0, 40.0, 0.08, 0.01);
  const BrdfTable t = test::tabulate(m, {12, 12, 24});
  const TableSampler spec(t);
  const SplitSampler s(spec);
  Rng rng(6);
  const Vec3 wr = direction(Degrees(52.0), Degrees(10.0));
  const SplitSampler::Receiver r = s.receiver(wr);
  const double pd = r.diffuse;
  EXPECT_GT(pd, 0.0);
  EXPECT_LT(pd, 1.0);
  for (int i = 0; i < 2000; ++i) {
    const SampledDirection d = s.sample(r, {rng.uniform(), rng.uniform(), rng.uniform(), rng.uniform()});
    ASSERT_TRUE(d.valid);
    EXPECT_NEAR(d.pdf, s.pdf(r, d.wi), 1e-9 * d.pdf);
    EXPECT_NEAR(d.pdf, pd * cosine_pdf(d.wi) + (1 - pd) * spec.pdf(spec.receiver(wr), d.wi), 1e-12 * d.pdf);
  }
}

TEST(SplitSampler, EstimateMatchesTheTablesAlbedo) {
  const Material m = test::one_reference(FirstSurface::gaussian(0.3, 0.08), 20.0, 40.0, 0.05, 0.01);
  const BrdfTable t = test::tabulate(m, {20, 20, 40});
  const TableSampler spec(t);
  const SplitSampler s(spec);
  for (double theta : {0.0, 30.0, 60.0, 85.0}) {
    const MonteCarloEstimate e = estimate_albedo(s, theta, 100000, 3);
    const double want = table_albedo(t, theta);
    EXPECT_EQ(e.invalid, 0);
    EXPECT_LT(std::fabs(e.mean - want), 5 * e.stderr_ + 1e-6 * want) << theta << ": " << e.mean << " vs " << want;
  }
}

}  // namespace nefbm
