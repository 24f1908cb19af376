#include "render/film.h"

#include <algorithm>
#include <cmath>

namespace nefbm {

bool PixelStats::add(const Rgb& l) {
  if (!std::isfinite(l[0]) || !std::isfinite(l[1]) || !std::isfinite(l[2])) return false;
  ++count;
  const double w = 1.0 / count;  // one division for the three channels
  for (int c = 0; c < 3; ++c) {
    const double d = l[c] - mean[c];
    mean[c] += d * w;
    m2[c] += d * (l[c] - mean[c]);
  }
  max_luminance = std::max(max_luminance, luminance(l));
  return true;
}

void PixelStats::merge(const PixelStats& o) {
  if (o.count == 0 && o.hits == 0) return;
  // The update below would give o's mean as (mean x count) / count, which can
  // differ from it in the last bit: an image rendered into a fresh film then
  // would not be the tiles' own pixels.
  if (count == 0 && hits == 0) {
    *this = o;
    return;
  }
  const double n = count, m = o.count, total = n + m;
  if (o.count > 0) {
    replicates = std::max(replicates, o.replicates);
    for (int c = 0; c < 3; ++c) {
      const double d = o.mean[c] - mean[c];
      mean[c] += d * m / total;
      m2[c] += o.m2[c] + d * d * n * m / total;
    }
    count += o.count;
    max_luminance = std::max(max_luminance, o.max_luminance);
  }
  if (o.hits > 0) {
    const double h = hits, k = o.hits, w = k / (h + k);
    for (int c = 0; c < 3; ++c) albedo[c] += (o.albedo[c] - albedo[c]) * w;
    normal = normal + w * (o.normal - normal);
    depth += (o.depth - depth) * w;
    hits += o.hits;
  }
}

bool PixelStats::firefly() const {
  const double total = luminance(mean) * count;
  return count >= 2 && total > 0.0 && max_luminance > 0.5 * total;
}

void PixelStats::add_aux(const Rgb& a, const Vec3& n, double d) {
  ++hits;
  const double w = 1.0 / hits;
  for (int c = 0; c < 3; ++c) albedo[c] += (a[c] - albedo[c]) * w;
  normal = normal + w * (n - normal);
  depth += (d - depth) * w;
}

Rgb PixelStats::variance() const {
  if (count < 2) return {0, 0, 0};
  return {m2[0] / (count - 1), m2[1] / (count - 1), m2[2] / (count - 1)};
}

void PixelStats::set_replicate_variance(const ReplicateSum* r, size_t n) {
  Rgb mean_of_means{0, 0, 0};
  uint32_t k = 0;
  for (size_t i = 0; i < n; ++i)
    if (r[i].count > 0) {
      ++k;
      for (int c = 0; c < 3; ++c) mean_of_means[c] += r[i].sum[c] / r[i].count;
    }
  if (k < 2) {
    replicates = 0;
    return;
  }
  replicates = k;
  for (int c = 0; c < 3; ++c) mean_of_means[c] /= k;
  Rgb spread{0, 0, 0};
  for (size_t i = 0; i < n; ++i)
    if (r[i].count > 0)
      for (int c = 0; c < 3; ++c) {
        const double d = r[i].sum[c] / r[i].count - mean_of_means[c];
        spread[c] += d * d;
      }
  const double scale = static_cast<double>(count) * (count - 1.0) / (k * (k - 1.0));
  for (int c = 0; c < 3; ++c) m2[c] = spread[c] * scale;
}

Rgb PixelStats::mean_variance() const {
  if (count < 2) return {0, 0, 0};
  const Rgb v = variance();
  return {v[0] / count, v[1] / count, v[2] / count};
}

std::vector<TileRect> make_tiles(int width, int height, int tile) {
  std::vector<TileRect> tiles;
  for (int y = 0; y < height; y += tile)
    for (int x = 0; x < width; x += tile) tiles.push_back({x, y, std::min(x + tile, width), std::min(y + tile, height)});
  return tiles;
}

void Film::put(const TileRect& r, const std::vector<PixelStats>& tile_pixels) {
  for (int y = r.y0; y < r.y1; ++y)
    std::copy_n(tile_pixels.begin() + static_cast<size_t>(y - r.y0) * r.width(), r.width(),
                pixels_.begin() + static_cast<size_t>(y) * width_ + r.x0);
}

void Film::add(const TileRect& r, const std::vector<PixelStats>& tile_pixels) {
  for (int y = r.y0; y < r.y1; ++y)
    for (int x = r.x0; x < r.x1; ++x) at(x, y).merge(tile_pixels[static_cast<size_t>(y - r.y0) * r.width() + (x - r.x0)]);
}

}  // namespace nefbm
