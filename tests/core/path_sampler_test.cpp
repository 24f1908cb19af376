#include "sampling/path_sampler.h"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "support/net_check.h"

namespace nefbm {

namespace {

constexpr int kPairs = 16;

// The first kPairs 2D pairs of samples [0, n) of one pixel, as 32-bit fractions.
std::vector<std::array<std::array<uint32_t, 2>, kPairs>> pairs(uint64_t seed, uint64_t pixel, int n) {
  std::vector<std::array<std::array<uint32_t, 2>, kPairs>> out(n);
  const SobolSampler::Pixel px(seed, pixel);
  for (int i = 0; i < n; ++i) {
    SobolSampler s(px, static_cast<uint32_t>(i));
    for (int p = 0; p < kPairs; ++p) {
      const auto [u0, u1] = s.get2d();
      EXPECT_TRUE(u0 >= 0.0 && u0 < 1.0 && u1 >= 0.0 && u1 < 1.0);
      out[i][p] = {static_cast<uint32_t>(std::ldexp(u0, 32)), static_cast<uint32_t>(std::ldexp(u1, 32))};
    }
  }
  return out;
}

}  // namespace

TEST(PathSampler, EachPairOfAPixelIsANetForEveryPowerOfTwo) {
  for (uint64_t pixel : {0ull, 1ull, 12345ull})
    for (uint64_t seed : {0ull, 1ull, 99ull}) {
      const auto pts = pairs(seed, pixel, 1024);
      for (int p = 0; p < kPairs; ++p)
        for (int m = 0; m <= 10; ++m) {
          std::vector<std::array<uint32_t, 2>> net(size_t{1} << m);
          for (int i = 0; i < (1 << m); ++i) net[i] = pts[i][p];
          ASSERT_EQ(test::net_defect(net, m), "") << "seed " << seed << " pixel " << pixel << " pair " << p << " m " << m;
        }
    }
}

TEST(PathSampler, TheFirstVertexGroupsAre4DNets) {
  // Pairs 0 and 2 (camera jitter, the light's pair) and 3 and 4 (the
  // material's two pairs), over a pixel's first 2^m samples.
  const auto joint = [](const auto& pts, int a, int b, int m) {
    std::vector<std::array<uint32_t, 4>> net;
    for (int i = 0; i < (1 << m); ++i) net.push_back({pts[i][a][0], pts[i][a][1], pts[i][b][0], pts[i][b][1]});
    return net;
  };
  for (uint64_t pixel : {0ull, 12345ull})
    for (uint64_t seed : {1ull, 99ull}) {
      const auto pts = pairs(seed, pixel, 1024);
      for (int m = 0; m <= 10; ++m) {
        EXPECT_EQ(test::net_defect(joint(pts, 0, 2, m), m, std::min(m, 3)), "") << "seed " << seed << " m " << m;
        EXPECT_EQ(test::net_defect(joint(pts, 3, 4, m), m, std::min(m, 3)), "") << "seed " << seed << " m " << m;
      }
      // Padded pairs (camera jitter and lens) are not: the test can fail.
      EXPECT_NE(test::net_defect(joint(pts, 0, 1, 10), 10, 3), "");
    }
}

TEST(PathSampler, PixelsPairsAndSeedsDiffer) {
  const auto a = pairs(1, 7, 64), other_pixel = pairs(1, 8, 64), other_seed = pairs(2, 7, 64);
  int same_pixel = 0, same_seed = 0, same_pair = 0;
  for (int i = 0; i < 64; ++i)
    for (int p = 0; p < kPairs; ++p) {
      same_pixel += a[i][p] == other_pixel[i][p];
      same_seed += a[i][p] == other_seed[i][p];
      if (p > 0) same_pair += a[i][p] == a[i][p - 1];
    }
  EXPECT_EQ(same_pixel, 0);
  EXPECT_EQ(same_seed, 0);
  EXPECT_EQ(same_pair, 0);
  // Decorrelated pairs: the x of pair 0 and pair 1 over 1024 samples.
  const auto b = pairs(3, 5, 1024);
  double sx = 0, sy = 0, sxy = 0, sxx = 0, syy = 0;
  for (const auto& s : b) {
    const double x = s[0][0] * 0x1p-32, y = s[1][0] * 0x1p-32;
    sx += x, sy += y, sxy += x * y, sxx += x * x, syy += y * y;
  }
  const double n = 1024, r = (sxy - sx * sy / n) / std::sqrt((sxx - sx * sx / n) * (syy - sy * sy / n));
  EXPECT_LT(std::fabs(r), 0.1);
}

TEST(PathSampler, FineNumbersFillTheBitsBelowSobolsAndStayBelowOne) {
  // get1d and get2d give Sobol's 32 bits; get2d_fine the same 32 bits of the
  // same dimension, and below them 21 more that are not all zero.
  int with_low_bits = 0;
  const SobolSampler::Pixel px(5, 3);
  for (uint32_t i = 0; i < 256; ++i) {
    SobolSampler coarse(px, i), fine(px, i);
    for (int d = 0; d < 4; ++d) {
      const std::array<double, 2> c = d % 2 ? std::array<double, 2>{coarse.get1d(), 0.0} : coarse.get2d();
      const std::array<double, 2> f = fine.get2d_fine();
      for (int k = 0; k < (d % 2 ? 1 : 2); ++k) {
        ASSERT_TRUE(f[k] >= 0.0 && f[k] < 1.0);
        ASSERT_EQ(std::ldexp(c[k], 32), std::floor(std::ldexp(c[k], 32))) << "a coarse number off the 2^-32 grid";
        ASSERT_EQ(std::floor(std::ldexp(f[k], 32)), std::ldexp(c[k], 32)) << "sample " << i << " dimension " << d;
        with_low_bits += std::ldexp(f[k], 32) != std::floor(std::ldexp(f[k], 32));
      }
    }
  }
  EXPECT_GT(with_low_bits, 1400);  // of 1536
}

TEST(PathSampler, OneDimensionalNumbersAreStratified) {
  // get1d over a pixel's first 2^m samples: one in each interval of 2^-m.
  for (int m = 0; m <= 10; ++m) {
    std::vector<int> hits(1u << m, 0);
    const SobolSampler::Pixel px(11, 42);
    for (uint32_t i = 0; i < (1u << m); ++i) {
      SobolSampler s(px, i);
      s.get2d();
      ++hits[static_cast<size_t>(s.get1d() * (1 << m))];
    }
    for (int h : hits) ASSERT_EQ(h, 1) << m;
  }
}

TEST(PathSampler, IndependentIsOneSplitMixStreamAPixelSample) {
  IndependentSampler s({9, 77}, 5);
  Rng rng(9, (77ull << 24) ^ 5);
  EXPECT_EQ(s.get1d(), rng.uniform());
  const auto [u0, u1] = s.get2d();
  EXPECT_EQ(u0, rng.uniform());
  EXPECT_EQ(u1, rng.uniform());
}

TEST(PathSampler, NamesParse) {
  SamplerKind k = SamplerKind::sobol;
  EXPECT_TRUE(parse_sampler("independent", k));
  EXPECT_EQ(k, SamplerKind::independent);
  EXPECT_TRUE(parse_sampler(sampler_name(SamplerKind::sobol), k));
  EXPECT_EQ(k, SamplerKind::sobol);
  EXPECT_FALSE(parse_sampler("Sobol", k));
}

}  // namespace nefbm

namespace nefbm {

// A skipped dimension: independent draws its numbers all the same, sobol
// hands the next call the dimension after it.
template <class Sampler>
void expect_skips_keep_the_others() {
  const typename Sampler::Pixel px(4, 9);
  Sampler read(px, 3), skipped(px, 3);
  read.get1d();
  read.get2d();
  skipped.skip1d();
  skipped.skip2d();
  EXPECT_EQ(read.get2d(), skipped.get2d());
  EXPECT_EQ(read.get1d(), skipped.get1d());
}

TEST(PathSampler, SkippingADimensionKeepsTheOthersWhereTheyWere) {
  expect_skips_keep_the_others<SobolSampler>();
  expect_skips_keep_the_others<IndependentSampler>();
}

// A group's second pair reads its first's index, drawn or skipped: the
// material's second pair (dimension 5) is the same whether its first
// (dimension 4) was read or skipped.
TEST(PathSampler, SkippingAGroupsFirstPairKeepsItsSecond) {
  const SobolSampler::Pixel px(4, 9);
  for (uint32_t sample : {0u, 3u, 1000u}) {
    SobolSampler read(px, sample), skipped(px, sample);
    for (int d = 0; d < 3; ++d) read.get2d(), skipped.get2d();
    read.get2d();
    skipped.skip2d();
    EXPECT_EQ(read.get2d(), skipped.get2d()) << sample;
  }
}

}  // namespace nefbm
