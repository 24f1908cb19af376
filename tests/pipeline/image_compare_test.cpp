// The comparison's verdict on synthetic renders whose pixels are sampled from
// known distributions: its false-alarm rate on pure noise (heavy-tailed, with
// fireflies, few samples), and what it finds.

#include "image_compare.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>

#include <gtest/gtest.h>

namespace nefbm {
namespace {

// A render of w x h pixels at spp samples, pixel p's samples drawn by
// `sample(rng, p, c)`, accumulated as the film does (mean, sample variance, count).
template <class Sample>
RenderedImage render(int w, int h, int spp, uint64_t seed, Sample&& sample) {
  RenderedImage r{w, h, {}, {}, {}};
  const size_t n = static_cast<size_t>(w) * h;
  r.mean.resize(3 * n);
  r.variance.resize(3 * n);
  r.count.assign(n, static_cast<float>(spp));
  std::mt19937_64 rng(seed);
  for (size_t p = 0; p < n; ++p)
    for (int c = 0; c < 3; ++c) {
      double mean = 0, m2 = 0;
      for (int k = 1; k <= spp; ++k) {
        const double x = sample(rng, p, c);
        const double d = x - mean;
        mean += d / k;
        m2 += d * (x - mean);
      }
      r.mean[3 * p + c] = static_cast<float>(mean);
      r.variance[3 * p + c] = spp > 1 ? static_cast<float>(m2 / (spp - 1)) : 0.0f;
    }
  return r;
}

// Path-tracing-like radiance: a pixel's own level (0.05 to 2), exponential
// noise about it, and (with fireflies) one sample in fifty from a Pareto tail
// of index 2.2 (infinite third moment), some pixels black.
struct PathNoise {
  double scale = 1.0;
  bool fireflies = true;
  double operator()(std::mt19937_64& rng, size_t p, int c) const {
    const double level = p % 17 == 0 ? 0.0 : 0.05 + 1.95 * ((p * 7919 + 31 * c) % 1000) / 1000.0;
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const double e = -std::log(1.0 - u(rng));
    const double firefly = fireflies && u(rng) < 0.02 ? 5.0 * std::pow(1.0 - u(rng), -1.0 / 2.2) : 0.0;
    return scale * level * (0.7 * e + firefly);
  }
};

// How many of `pairs` null pairs are called changed; `closest` the largest
// |T| over its threshold met.
int false_alarms(int pairs, int w, int h, int spp, uint64_t seed, double& closest) {
  int alarms = 0;
  for (int i = 0; i < pairs; ++i) {
    const RenderedImage a = render(w, h, spp, seed + 2 * i, PathNoise{});
    const RenderedImage b = render(w, h, spp, seed + 2 * i + 1, PathNoise{});
    const ImageComparison c = compare_images(a, b);
    alarms += c.changed;
    closest = std::max(closest, c.max_abs_t / c.threshold);
  }
  return alarms;
}

TEST(ImageCompare, FalseAlarmRateOnPureNoiseIsBelowOnePerThousand) {
  // 3,000 null pairs with no alarm bound the rate below 1e-3 at 95%
  // confidence (Poisson: 3 / 3000). Few samples (4 spp) and more (16 spp).
  double closest = 0;
  const int alarms = false_alarms(1500, 24, 24, 4, 1000, closest) + false_alarms(1500, 32, 32, 16, 900000, closest);
  EXPECT_EQ(alarms, 0);
  std::cout << "largest |T| / threshold over 3000 null pairs: " << closest << "\n";
}

TEST(ImageCompare, NoiseAloneGivesOutliersNearTheGaussianShare) {
  const RenderedImage a = render(64, 64, 64, 1, PathNoise{}), b = render(64, 64, 64, 2, PathNoise{});
  const ImageComparison c = compare_images(a, b);
  EXPECT_FALSE(c.changed) << c.reason;
  EXPECT_NEAR(c.expected_outlier_fraction, 6.334e-5, 1e-7);
  EXPECT_LT(c.z_outlier_fraction, 20 * c.expected_outlier_fraction + 1e-3);
  EXPECT_LT(std::fabs(c.mean_change), 5 * c.mean_change_stderr);
  EXPECT_GT(c.tested, 0u);
}

// Exponential noise (a sample's relative spread 1): the whole image's mean of
// a channel has a relative error of sqrt(2) / (8 x 64) = 0.28% at 64 spp, so
// 2% brighter is T = 7 against a threshold of 4.9 (51 tests): found with
// probability 0.98 each time.
TEST(ImageCompare, ATwoPercentBrighterImageIsFoundAt64Spp) {
  int found = 0;
  for (int i = 0; i < 20; ++i) {
    const RenderedImage a = render(64, 64, 64, 10 + 2 * i, PathNoise{1.0, false});
    const RenderedImage b = render(64, 64, 64, 11 + 2 * i, PathNoise{1.02, false});
    const ImageComparison c = compare_images(a, b);
    found += c.changed;
    EXPECT_GT(c.mean_change, 0);
  }
  EXPECT_GE(found, 17);
}

TEST(ImageCompare, AChangeInOneBlockIsFound) {
  const RenderedImage a = render(64, 64, 16, 3, PathNoise{});
  RenderedImage b = render(64, 64, 16, 4, PathNoise{});
  // Brighter by half in one 16x16 block: too little for the whole image's test alone.
  RenderedImage brighter = render(64, 64, 16, 4, PathNoise{1.5});
  for (int y = 16; y < 32; ++y)
    for (int x = 32; x < 48; ++x)
      for (int c = 0; c < 3; ++c) {
        const size_t i = 3 * (static_cast<size_t>(y) * 64 + x) + c;
        b.mean[i] = brighter.mean[i];
        b.variance[i] = brighter.variance[i];
      }
  const ImageComparison c = compare_images(a, b);
  EXPECT_TRUE(c.changed);
}

TEST(ImageCompare, ASingleFireflyIsNoChange) {
  const RenderedImage a = render(32, 32, 16, 5, PathNoise{});
  RenderedImage b = render(32, 32, 16, 6, PathNoise{});
  // One sample of 1e6 among 16: the pixel's mean rises by 1e6/16, its
  // variance by about 1e12/16.
  b.mean[3 * 100 + 1] += 1e6f / 16;
  b.variance[3 * 100 + 1] += 1e12f / 16;
  const ImageComparison c = compare_images(a, b);
  EXPECT_FALSE(c.changed) << c.reason;
}

TEST(ImageCompare, PixelsWithoutNoiseThatDifferAreAChange) {
  const auto flat = [](std::mt19937_64&, size_t, int) { return 0.5; };
  const RenderedImage a = render(16, 16, 8, 1, flat);
  RenderedImage b = a;
  EXPECT_FALSE(compare_images(a, b).changed);
  EXPECT_TRUE(compare_images(a, b).identical);
  b.mean[7] = 0.51f;
  const ImageComparison c = compare_images(a, b);
  EXPECT_TRUE(c.changed);
  EXPECT_EQ(c.deterministic_differences, 1u);
}

TEST(ImageCompare, OneSampleAPixelComparesExactly) {
  const RenderedImage a = render(16, 16, 1, 1, PathNoise{}), b = render(16, 16, 1, 2, PathNoise{});
  EXPECT_EQ(compare_images(a, b).tested, 0u);
  EXPECT_TRUE(compare_images(a, b).changed);
  EXPECT_FALSE(compare_images(a, a).changed);
}

TEST(ImageCompare, BonferroniThresholdIsTheGaussianQuantile) {
  EXPECT_NEAR(bonferroni_threshold(0.05, 1), 1.959964, 1e-5);
  EXPECT_NEAR(bonferroni_threshold(1e-4, 1), 3.890592, 1e-5);
  EXPECT_NEAR(bonferroni_threshold(1e-4, 15), 4.505, 5e-3);
}

}  // namespace
}  // namespace nefbm
