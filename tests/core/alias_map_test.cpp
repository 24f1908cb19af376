#include "sampling/alias_map.h"

#include <array>
#include <cfloat>
#include <cmath>

#include <gtest/gtest.h>

#include "numeric/random.h"
#include "support/chi2.h"

namespace nefbm {

namespace {
// pmf() is what the words draw, counted in integers: summing them again in
// double agrees to rounding, far inside the 1e-12 the samplers' checks allow.
void expect_exact(const AliasMap& a) {
  const std::vector<double> r = a.reconstruct();
  for (size_t i = 0; i < r.size(); ++i) ASSERT_NEAR(r[i], a.pmf(i), 1e-15) << i;
}
}  // namespace

TEST(AliasMap, ReconstructsRandomPmfsExactly) {
  Rng rng(5);
  for (size_t n : {1u, 2u, 3u, 17u, 1000u, 12800u}) {
    std::vector<double> w(n);
    for (double& x : w) x = rng.uniform() < 0.2 ? 0.0 : std::pow(rng.uniform(), 8.0);
    w[0] += 1e-3;
    const AliasMap a(w);
    double sum = 0;
    for (double x : w) sum += x;
    // The thresholds' rounding moves at most half a unit (2^-41 of a bin)
    // per bin: within 2^-41 of the weights' PMF, whatever aliases one cell.
    ASSERT_EQ(a.threshold_bits(), 40);
    for (size_t i = 0; i < n; ++i) EXPECT_NEAR(a.pmf(i), w[i] / sum, 0x1p-41 + 1e-16) << i;
    expect_exact(a);
  }
}

TEST(AliasMap, HandlesExtremeDynamicRange) {
  std::vector<double> w{1e-300, 1e300, 1.0, 0.0, 1e-20, 5e-324};
  const AliasMap a(w);
  expect_exact(a);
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
    const AliasMap::Pick p = a.sample(rng.uniform());
    obs[p.index] += 1;
    remapped_mean += p.remapped;
  }
  for (size_t i = 0; i < w.size(); ++i) exp[i] = a.pmf(i) * n;
  const test::Chi2Result r = test::chi2_test(obs, exp);
  EXPECT_EQ(r.unexpected, 0.0);
  EXPECT_GT(r.p_value, 1e-3) << r.statistic << " dof " << r.dof;
  EXPECT_NEAR(remapped_mean / n, 0.5, 2e-3);  // the leftover of u is uniform
}

// pick() is sample() without the remapped number, and a Layout of the same
// size placed apart from the map (as the table sampler's is) draws the same.
TEST(AliasMap, PickDrawsWhatSampleDraws) {
  Rng rng(11);
  for (size_t n : {1u, 3u, 1000u, 12800u}) {
    std::vector<double> w(n);
    for (double& x : w) x = rng.uniform() < 0.3 ? 0.0 : rng.uniform();
    w[n - 1] += 0.5;
    const AliasMap a(w);
    const AliasMap::Layout shared(n);
    std::vector<double> us{0.0, 1.0 - 0x1p-53, 0.5};
    for (size_t k = 0; k < n; k += 1 + n / 50) us.push_back(static_cast<double>(k) / n);
    for (int i = 0; i < 20000; ++i) us.push_back(rng.uniform());
    for (double u : us) {
      const uint32_t picked = a.pick(u);
      ASSERT_LT(picked, n);
      ASSERT_EQ(picked, a.sample(u).index) << "n " << n << " u " << u;
      ASSERT_EQ(picked, shared.pick(a.bins().data(), shared.slot(u))) << "n " << n << " u " << u;
      ASSERT_GT(a.pmf(picked), 0.0);  // never an index the map cannot draw
    }
  }
}

// A slot is u n split into its bin and the bin's fraction, exactly for u a
// multiple of 2^-53 (as Rng::uniform()'s are), and u truncated to one below
// that: checked against long double (64-bit mantissa) up to 2^32 bins, the
// bin always below n.
TEST(AliasMap, SlotSplitsUTimesNExactly) {
  Rng rng(13);
  for (uint64_t n : {uint64_t{1}, uint64_t{3}, uint64_t{80}, uint64_t{3200}, uint64_t{1} << 23, (uint64_t{1} << 32) - 5,
                     uint64_t{1} << 32}) {
    const AliasMap::Layout layout(n);
    std::vector<double> us{0.0, 0x1p-53, 0.5, 1.0 - 0x1p-53, 1.0 / 3.0, 0x1p-60};
    for (int i = 0; i < 2000; ++i) us.push_back(rng.uniform());
    for (double u : us) {
      const AliasMap::Layout::Slot s = layout.slot(u);
      ASSERT_LT(s.bin, n) << "u " << u;
      const double truncated = std::floor(u * 0x1p53) * 0x1p-53;  // exact
      const long double exact = static_cast<long double>(truncated) * static_cast<long double>(n);
      const long double got = static_cast<long double>(s.bin) + static_cast<long double>(s.fraction) * 0x1p-64L;
      ASSERT_LE(std::fabs(got - exact), exact * 0x1p-63L + 0x1p-64L) << "n " << n << " u " << u;
    }
  }
}

// A u outside [0, 1) (a caller's 1 - u at u = 0, a negative rounding) is out
// of contract, but still lands in a bin of the map: never one past its end.
TEST(AliasMap, SlotOfAUOutOfRangeStaysInsideTheMap) {
  for (uint64_t n : {uint64_t{1}, uint64_t{3}, uint64_t{3200}, uint64_t{1} << 32})
    for (double u : {1.0, std::nextafter(1.0, 2.0), 1.5, 1023.0, -0x1p-53, -0.5, -1023.0})
      EXPECT_LT(AliasMap::Layout(n).slot(u).bin, n) << "n " << n << " u " << u;
}

// keeps() and pick() set the alias bits in the fraction instead of clearing
// them in the word: the same answer as comparing the fraction with the
// threshold alone, at and around every threshold and for every alias value.
TEST(AliasMap, KeepsComparesTheFractionWithTheThresholdAlone) {
  Rng rng(29);
  const auto random_bits = [&] {  // 64 of them
    return static_cast<uint64_t>(rng.uniform() * 0x1p53) << 11 ^ static_cast<uint64_t>(rng.uniform() * 0x1p11);
  };
  for (uint64_t n : {uint64_t{1}, uint64_t{2}, uint64_t{3200}, uint64_t{1} << 23, uint64_t{1} << 32}) {
    const AliasMap::Layout layout(n);
    const uint64_t alias_mask = (uint64_t{1} << layout.alias_bits()) - 1, top = layout.one() - 1;
    for (int i = 0; i < 3000; ++i) {
      const uint64_t t = i < 3 ? std::array<uint64_t, 3>{0, 1, top}[i] : random_bits() >> layout.alias_bits();
      for (uint64_t a : {uint64_t{0}, alias_mask, random_bits() & alias_mask}) {
        const uint64_t w = t << layout.alias_bits() | a, units = layout.threshold_units(w);
        ASSERT_EQ(units, t << layout.alias_bits());
        ASSERT_EQ(layout.alias(w), static_cast<uint32_t>(a));
        for (uint64_t f : {units - 1, units, units + 1, units + alias_mask, units + alias_mask + 1, uint64_t{0},
                           ~uint64_t{0}, random_bits()}) {
          const AliasMap::Layout::Slot s{0, f};
          ASSERT_EQ(layout.keeps(s, w), f < units) << "n " << n << " t " << t << " a " << a << " f " << f;
          const uint64_t words[1] = {w};
          ASSERT_EQ(layout.pick(words, s), f < units ? 0u : static_cast<uint32_t>(a));
        }
      }
    }
  }
}

TEST(AliasMap, FromPartsRejectsInconsistentParts) {
  const AliasMap a(std::vector<double>{1, 2, 3});
  auto bins = a.bins();
  bins[0] = (bins[0] & ~uint64_t{3}) | 3;  // an alias past the end
  EXPECT_THROW(AliasMap::from_parts(bins, a.total()), std::invalid_argument);
  bins = a.bins();
  bins[1] |= uint64_t{1} << 23;  // the alias field's top bit (24 bits below the 40 of the threshold)
  EXPECT_THROW(AliasMap::from_parts(bins, a.total()), std::invalid_argument);
  EXPECT_THROW(AliasMap::from_parts(a.bins(), -1.0), std::invalid_argument);
  auto ok = AliasMap::from_parts(a.bins(), a.total());
  expect_exact(ok);
  EXPECT_EQ(ok.pmf(), a.pmf());  // the words alone give back the same probabilities
}

// One weight far above the rest takes thousands of bins as their alias: the
// cell's probability still follows its weight to 2^-41, and the small cells'
// too (each sits in one bin of its own).
TEST(AliasMap, ManyAliasesIntoOneCellStayWithinTheBound) {
  std::vector<double> w(4096, 1.0);
  w[17] = 1e6;
  for (size_t i = 0; i < w.size(); i += 3) w[i] = 0.999999;
  const AliasMap a(w);
  double sum = 0;
  for (double x : w) sum += x;
  for (size_t i = 0; i < w.size(); ++i) EXPECT_NEAR(a.pmf(i), w[i] / sum, 0x1p-41 + 1e-16) << i;
  expect_exact(a);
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
