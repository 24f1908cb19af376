#include "render/film.h"

#include <array>
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace nefbm {

TEST(Film, WelfordMatchesTheTwoPassFormulas) {
  PixelStats p;
  const std::vector<double> xs{0.5, 2.0, 1.25, 7.0, 0.0, 3.5};
  for (double x : xs) ASSERT_TRUE(p.add({x, 2 * x, 3 * x}));
  double mean = 0, var = 0;
  for (double x : xs) mean += x / xs.size();
  for (double x : xs) var += (x - mean) * (x - mean) / (xs.size() - 1);
  EXPECT_EQ(p.count, xs.size());
  EXPECT_NEAR(p.mean[0], mean, 1e-15);
  EXPECT_NEAR(p.mean[2], 3 * mean, 1e-14);
  EXPECT_NEAR(p.variance()[0], var, 1e-14);
  EXPECT_NEAR(p.variance()[1], 4 * var, 1e-13);
}

// Without replicates the mean's variance is the samples' over n. With them
// it is the spread of the replicates' means over k (k - 1), and variance() is
// n times that: the EXR's layer, the same over n under every sampler.
TEST(Film, TheMeansVarianceIsTheReplicatesWhereThereAreAny) {
  PixelStats p;
  const std::vector<double> xs{1.0, 2.0, 4.0, 5.0, 2.0, 6.0};
  for (double x : xs) p.add({x, 2 * x, x});
  EXPECT_DOUBLE_EQ(p.mean_variance()[0], p.variance()[0] / 6);
  // Replicates {1, 2, 4} (mean 7/3), {5} and {2, 6} (mean 4), and one empty.
  const std::array<ReplicateSum, 4> r{{{{7, 14, 7}, 3}, {{5, 10, 5}, 1}, {{8, 16, 8}, 2}, {{0, 0, 0}, 0}}};
  p.set_replicate_variance(r.data(), r.size());
  EXPECT_EQ(p.replicates, 3u);
  const double m = (7.0 / 3 + 5 + 4) / 3;
  const double want = ((7.0 / 3 - m) * (7.0 / 3 - m) + (5 - m) * (5 - m) + (4 - m) * (4 - m)) / (3 * 2);
  EXPECT_NEAR(p.mean_variance()[0], want, 1e-14);
  EXPECT_NEAR(p.mean_variance()[1], 4 * want, 1e-13);
  EXPECT_NEAR(p.variance()[2], 6 * want, 1e-13);
  EXPECT_NEAR(p.mean[0], 20.0 / 6, 1e-15);  // the mean is all the samples'
  // One replicate with samples is no estimate: the samples' variance stays.
  PixelStats q;
  for (double x : xs) q.add({x, x, x});
  const Rgb samples = q.variance();
  const std::array<ReplicateSum, 2> one{{{{20, 20, 20}, 6}, {{0, 0, 0}, 0}}};
  q.set_replicate_variance(one.data(), one.size());
  EXPECT_EQ(q.replicates, 0u);
  EXPECT_EQ(q.variance()[0], samples[0]);
}

TEST(Film, NonFiniteSamplesAreRejectedNotAccumulated) {
  PixelStats p;
  p.add({1, 1, 1});
  EXPECT_FALSE(p.add({std::numeric_limits<double>::quiet_NaN(), 0, 0}));
  EXPECT_FALSE(p.add({0, std::numeric_limits<double>::infinity(), 0}));
  EXPECT_EQ(p.count, 1u);
  EXPECT_EQ(p.mean[0], 1.0);
  EXPECT_EQ(p.variance()[0], 0.0);
}

TEST(Film, TilesCoverTheImageOnce) {
  for (int tile : {1, 7, 16, 64, 1000}) {
    std::vector<int> covered(37 * 23, 0);
    for (const TileRect& r : make_tiles(37, 23, tile))
      for (int y = r.y0; y < r.y1; ++y)
        for (int x = r.x0; x < r.x1; ++x) ++covered[y * 37 + x];
    for (int c : covered) ASSERT_EQ(c, 1) << tile;
  }
}

}  // namespace nefbm

namespace nefbm {

TEST(PixelStats, MergeEqualsAddingOneByOne) {
  const std::vector<Rgb> samples{{1, 2, 3}, {0.5, 0.1, 9}, {4, 4, 4}, {0, 0, 0}, {2.5, 1e-3, 7}, {3, 3, 0.25}};
  for (size_t split = 0; split <= samples.size(); ++split) {
    PixelStats all, a, b;
    for (size_t i = 0; i < samples.size(); ++i) {
      all.add(samples[i]);
      (i < split ? a : b).add(samples[i]);
    }
    a.merge(b);
    EXPECT_EQ(a.count, all.count);
    EXPECT_EQ(a.max_luminance, all.max_luminance);
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(a.mean[c], all.mean[c], 1e-13);
      EXPECT_NEAR(a.m2[c], all.m2[c], 1e-12);
    }
  }
}

TEST(PixelStats, AFireflyIsOneSampleCarryingMostOfThePixel) {
  PixelStats p;
  for (int i = 0; i < 15; ++i) p.add({0.1, 0.1, 0.1});
  EXPECT_FALSE(p.firefly());
  p.add({10, 10, 10});  // 10 of a total 11.5
  EXPECT_TRUE(p.firefly());
  PixelStats dark;
  dark.add({0, 0, 0});
  dark.add({0, 0, 0});
  EXPECT_FALSE(dark.firefly());
}

}  // namespace nefbm

namespace nefbm {

// Chan's update would give the mean as (mean x n) / n, off in the last bit
// for about one value in ten.
TEST(PixelStats, MergeIntoAnEmptyPixelCopiesIt) {
  for (int n = 1; n <= 40; ++n) {
    PixelStats p;
    for (int i = 0; i < n; ++i) p.add({0.1 * (i + 1) / 3.0, 1.0 / (i + 7), 0.3 + i * 0.017});
    p.add_aux({0.2, 0.3, 0.4}, {0, 0, 1}, 2.5);
    PixelStats empty;
    empty.merge(p);
    ASSERT_EQ(empty.count, p.count);
    ASSERT_EQ(empty.hits, p.hits);
    for (int c = 0; c < 3; ++c) {
      ASSERT_EQ(empty.mean[c], p.mean[c]) << n;
      ASSERT_EQ(empty.m2[c], p.m2[c]) << n;
    }
  }
}

TEST(Film, AddMergesATilesSamplesIntoItsPixels) {
  Film film(4, 3);
  PixelStats one, two, both;
  one.add({1, 2, 3});
  two.add({3, 2, 1});
  both.add({1, 2, 3});
  both.add({3, 2, 1});
  const TileRect r{1, 1, 3, 3};
  film.add(r, std::vector<PixelStats>(4, one));
  film.add(r, std::vector<PixelStats>(4, two));
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 4; ++x) {
      const bool inside = x >= 1 && x < 3 && y >= 1;
      EXPECT_EQ(film.at(x, y).count, inside ? 2u : 0u) << x << " " << y;
      if (inside) {
        EXPECT_EQ(film.at(x, y).mean[0], both.mean[0]);
      }
    }
}

}  // namespace nefbm
