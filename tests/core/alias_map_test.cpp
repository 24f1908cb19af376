#include "sampling/alias_map.h"

#include <cfloat>
#include <cmath>

#include <gtest/gtest.h>

#include "numeric/random.h"
#include "support/chi2.h"

namespace nefbm {

namespace {
double sum_of(const std::vector<double>& w) {
  double s = 0.0;
  for (double x : w) s += x;
  return s;
}
// The map's PMF is the weights' share to the 1e-12 the table sampler's
// self-check requires (a cell that thousands of bins alias sums as many
// rounded shares: 1.2e-14 off for 4096 of them).
void expect_shares(const AliasMap& a, const std::vector<double>& w) {
  const double sum = sum_of(w);
  for (size_t i = 0; i < w.size(); ++i) ASSERT_NEAR(a.pmf(i), w[i] / sum, 1e-12) << i;
}
}  // namespace

TEST(AliasMap, PmfIsTheWeightsShare) {
  Rng rng(5);
  for (size_t n : {1u, 2u, 3u, 17u, 1000u, 12800u}) {
    std::vector<double> w(n);
    for (double& x : w) x = rng.uniform() < 0.2 ? 0.0 : std::pow(rng.uniform(), 8.0);
    w[0] += 1e-3;
    const AliasMap a(w);
    EXPECT_EQ(a.total(), sum_of(w));
    expect_shares(a, w);
  }
}

TEST(AliasMap, HandlesExtremeDynamicRange) {
  std::vector<double> w{1e-300, 1e300, 1.0, 0.0, 1e-20, 5e-324};
  const AliasMap a(w);
  EXPECT_NEAR(a.pmf(1), 1.0, 1e-15);
  for (double p : a.pmf()) EXPECT_NE(std::fpclassify(p), FP_SUBNORMAL);
}

TEST(AliasMap, ZerosAreFlaggedEmpty) {
  const std::vector<double> w(64, 0.0);
  const AliasMap a(w);
  EXPECT_TRUE(a.empty());
  EXPECT_EQ(a.total(), 0.0);
}

TEST(AliasMap, RefusesBadWeights) {
  EXPECT_THROW(AliasMap(std::vector<double>{1.0, -1.0}), std::invalid_argument);
  EXPECT_THROW(AliasMap(std::vector<double>{1.0, NAN}), std::invalid_argument);
  EXPECT_THROW(AliasMap(std::vector<double>{1.0, INFINITY}), std::invalid_argument);
  EXPECT_THROW(AliasMap(std::vector<double>{DBL_MAX, DBL_MAX}), std::invalid_argument);
}

TEST(AliasMap, SamplesFollowThePmf) {
  std::vector<double> w{5, 0, 1, 3, 0.5, 9, 0, 2, 0.25, 7};
  const AliasMap a(w);
  Rng rng(9);
  const int n = 2000000;
  std::vector<double> obs(w.size(), 0.0), exp(w.size());
  double remapped_mean = 0.0;
  for (int i = 0; i < n; ++i) {
    const AliasMap::Sample s = a.sample(rng.uniform());
    ASSERT_EQ(s.pmf, a.pmf(s.index));
    ASSERT_TRUE(s.remapped >= 0.0 && s.remapped < 1.0) << s.remapped;
    obs[s.index] += 1;
    remapped_mean += s.remapped;
  }
  for (size_t i = 0; i < w.size(); ++i) exp[i] = a.pmf(i) * n;
  const test::Chi2Result r = test::chi2_test(obs, exp);
  EXPECT_EQ(r.unexpected, 0.0);
  EXPECT_GT(r.p_value, 1e-3) << r.statistic << " dof " << r.dof;
  EXPECT_NEAR(remapped_mean / n, 0.5, 2e-3);  // the leftover of u is uniform
}

// A u at or past either end of [0, 1), or not a number, draws an index of
// the map (the nearest end's), never one past it.
TEST(AliasMap, AUOutOfRangeStaysInsideTheMap) {
  for (size_t n : {1u, 3u, 4096u}) {
    std::vector<double> w(n, 1.0);
    const AliasMap a(w);
    for (double u : std::initializer_list<double>{1.0, 2.0, -0.5, -0.0, NAN, INFINITY, -INFINITY, 0x1.fffffffffffffp-1}) {
      const AliasMap::Sample s = a.sample(u);
      EXPECT_LT(s.index, n) << "n " << n << " u " << u;
      EXPECT_TRUE(s.remapped >= 0.0 && s.remapped < 1.0) << "n " << n << " u " << u;
    }
  }
}

TEST(AliasMap, FromPartsRejectsInconsistentParts) {
  const AliasMap a(std::vector<double>{1, 2, 3});
  auto bins = a.bins();
  bins[0].alias = 3;  // past the end
  EXPECT_THROW(AliasMap::from_parts(bins, a.total()), std::invalid_argument);
  for (double q : std::initializer_list<double>{-0.25, 1.5, NAN}) {
    bins = a.bins();
    bins[1].q = q;
    EXPECT_THROW(AliasMap::from_parts(bins, a.total()), std::invalid_argument) << q;
  }
  EXPECT_THROW(AliasMap::from_parts(a.bins(), -1.0), std::invalid_argument);
  EXPECT_THROW(AliasMap::from_parts(a.bins(), NAN), std::invalid_argument);
}

// What a cache file stores gives back the same probabilities and the same
// draws, bit for bit: a render is the same from built and from cached maps.
TEST(AliasMap, FromPartsDrawsAsTheBuiltMap) {
  Rng rng(12);
  std::vector<double> w(777);
  for (double& x : w) x = std::pow(rng.uniform(), 4.0);
  const AliasMap a(w);
  const AliasMap b = AliasMap::from_parts(a.bins(), a.total());
  EXPECT_EQ(b.pmf(), a.pmf());
  for (int i = 0; i < 100000; ++i) {
    const double u = rng.uniform();
    const AliasMap::Sample x = a.sample(u), y = b.sample(u);
    ASSERT_EQ(x.index, y.index);
    ASSERT_EQ(x.remapped, y.remapped);
  }
}

// One weight far above the rest takes thousands of bins as their alias: its
// probability still follows its weight, and the small cells' too.
TEST(AliasMap, ManyAliasesIntoOneCellKeepTheirShares) {
  std::vector<double> w(4096, 1.0);
  w[17] = 1e6;
  for (size_t i = 0; i < w.size(); i += 3) w[i] = 0.999999;
  expect_shares(AliasMap(w), w);
}

TEST(Chi2Harness, DetectsAWrongPmf) {
  // The harness must have power: sampling one PMF and testing against another fails.
  const AliasMap a(std::vector<double>{1.0, 1.0, 1.0, 1.0});
  Rng rng(3);
  std::vector<double> obs(4, 0.0);
  for (int i = 0; i < 100000; ++i) obs[a.sample(rng.uniform()).index] += 1;
  const std::vector<double> wrong{26000, 24000, 25000, 25000};
  EXPECT_LT(test::chi2_test(obs, wrong).p_value, 1e-6);
  EXPECT_NEAR(test::gamma_q(1.0, 2.0), std::exp(-2.0), 1e-14);
  EXPECT_NEAR(test::gamma_q(5.0, 3.0), 0.8152632445237722, 1e-12);
}

}  // namespace nefbm
