#pragma once
// Per-pixel running statistics of radiance samples (Welford: mean, variance,
// count), an estimate of the mean's error, and first-hit auxiliaries (albedo,
// normal, depth). A non-finite sample is rejected and counted, never
// accumulated.

#include <cstdint>
#include <vector>

#include "render/scene.h"

namespace nefbm {

// One replicate's samples of a pixel (render/integrator.h): their sum,
// W/(sr m^2), and how many.
struct ReplicateSum {
  Rgb sum{0, 0, 0};
  uint32_t count = 0;
};

// 128 bytes, two cache lines: 32 more cost independent renders 2% on the
// Cornell box (a padded PixelStats, 7 rounds), hence the estimate in m2.
struct PixelStats {
  Rgb mean{0, 0, 0};
  // The sum of squared deviations (Welford). When the samples are
  // `replicates` >= 2 independently scrambled replicates
  // (render/integrator.h), set_replicate_variance makes it count (count - 1)
  // times their estimate of the mean's variance, so that variance() / count
  // is that estimate.
  Rgb m2{0, 0, 0};
  uint32_t count = 0;
  uint32_t replicates = 0;
  double max_luminance = 0.0;  // the pixel's largest accepted sample, W/(sr m^2)
  Rgb albedo{0, 0, 0};
  Vec3 normal{0, 0, 0};
  double depth = 0.0;  // mean first-hit distance over samples that hit something
  uint32_t hits = 0;

  // Returns false (and changes nothing) for a non-finite sample.
  bool add(const Rgb& l);
  void add_aux(const Rgb& a, const Vec3& n, double d);
  // m2 / (count - 1), 0 with fewer than 2 samples: the samples' variance, or
  // with replicates the variance independent samples with this mean's error
  // would have. The EXR's variance layer.
  Rgb variance() const;
  // variance() / count: the estimated variance of `mean`, (W/(sr m^2))^2;
  // without replicates right only for independent samples (stratified ones
  // converge faster). 0 with fewer than 2 samples.
  Rgb mean_variance() const;
  // Adds another disjoint set of samples of the same pixel (Chan et al.'s
  // pairwise update), as if they had been added one by one. Into a pixel with
  // no samples yet, `o` is copied exactly. With replicates the result is the
  // update's approximation until set_replicate_variance sets it again.
  void merge(const PixelStats& o);
  // Sets m2 from the n replicates' means: count (count - 1) times the spread
  // sum (m_i - m)^2 / (k (k - 1)) over the k of them that have samples.
  // Below 2 there is no estimate and m2 stays the samples'.
  void set_replicate_variance(const ReplicateSum* r, size_t n);
  // One sample carries more than half of the pixel's luminance: a firefly.
  bool firefly() const;
};
static_assert(sizeof(PixelStats) == 128, "two cache lines (above)");

// A rectangle of pixels [x0, x1) x [y0, y1).
struct TileRect {
  int x0, y0, x1, y1;
  int width() const { return x1 - x0; }
  int height() const { return y1 - y0; }
};

// Tiles of size `tile` covering width x height, in row-major order.
std::vector<TileRect> make_tiles(int width, int height, int tile);

class Film {
 public:
  Film(int width, int height) : width_(width), height_(height), pixels_(static_cast<size_t>(width) * height) {}
  int width() const { return width_; }
  int height() const { return height_; }
  PixelStats& at(int x, int y) { return pixels_[static_cast<size_t>(y) * width_ + x]; }
  const PixelStats& at(int x, int y) const { return pixels_[static_cast<size_t>(y) * width_ + x]; }
  // Copy a tile's pixels in (tiles own disjoint pixels, so order does not matter).
  void put(const TileRect& r, const std::vector<PixelStats>& tile_pixels);
  // Adds a tile's samples to what its pixels hold (PixelStats::merge).
  void add(const TileRect& r, const std::vector<PixelStats>& tile_pixels);
  const std::vector<PixelStats>& pixels() const { return pixels_; }  // row-major

 private:
  int width_, height_;
  std::vector<PixelStats> pixels_;
};

}  // namespace nefbm
