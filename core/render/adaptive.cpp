#include "render/adaptive.h"

#include <algorithm>
#include <cmath>

namespace nefbm {

double tile_relative_error(const TileResult& t) {
  double se2 = 0.0, mean2 = 0.0;
  for (const PixelStats& p : t.pixels) {
    if (p.count == 0) continue;
    const Rgb v = p.mean_variance();
    for (int c = 0; c < 3; ++c) {
      se2 += v[c];
      mean2 += p.mean[c] * p.mean[c];
    }
  }
  return mean2 > 0.0 ? std::sqrt(se2 / mean2) : 0.0;
}

TileConvergence tile_convergence(const TileResult& t) {
  TileConvergence c;
  double n = 0.0;
  for (const PixelStats& p : t.pixels) {
    const Rgb v = p.variance();
    for (int k = 0; k < 3; ++k) {
      c.mean[k] += p.mean[k];
      c.variance[k] += v[k];
    }
    n += 1.0;
    c.spp = std::max(c.spp, static_cast<int>(p.count));
  }
  if (n > 0.0)
    for (int k = 0; k < 3; ++k) {
      c.mean[k] /= n;
      c.variance[k] /= n;
    }
  c.rel_error = tile_relative_error(t);
  return c;
}

namespace {

// Adds a later render of more samples of the same tile: each pixel's samples,
// and under sobol each replicate's, whose spread is then the estimate again.
void add_samples(TileResult& into, const TileResult& more) {
  for (size_t p = 0; p < into.pixels.size(); ++p) into.pixels[p].merge(more.pixels[p]);
  into.counters += more.counters;
  if (into.replicates.empty()) return;
  for (size_t i = 0; i < into.replicates.size(); ++i) {
    for (int c = 0; c < 3; ++c) into.replicates[i].sum[c] += more.replicates[i].sum[c];
    into.replicates[i].count += more.replicates[i].count;
  }
  const size_t r = into.replicates.size() / into.pixels.size();
  for (size_t p = 0; p < into.pixels.size(); ++p) into.pixels[p].set_replicate_variance(&into.replicates[r * p], r);
}

}  // namespace

TileResult render_tile_to_error(const RenderScene& scene, const Camera& camera, const RenderSettings& s,
                                const TileRect& rect, double target_rel_error, int max_spp, TileConvergence& out) {
  RenderSettings round = s;
  round.first_sample = 0;
  round.spp = std::min(16, max_spp);
  TileResult all = render_tile(scene, camera, round, rect);
  for (;;) {
    const int total = round.first_sample + round.spp;
    const double e = tile_relative_error(all);
    const bool exact = e == 0.0;
    if (exact || e <= target_rel_error || total >= max_spp) {
      out = tile_convergence(all);
      out.spp = total;
      out.stopped = exact ? "zero_variance" : e <= target_rel_error ? "target" : "cap";
      return all;
    }
    round.first_sample = total;
    round.spp = std::min(total, max_spp - total);  // doubles the total, up to the cap
    add_samples(all, render_tile(scene, camera, round, rect));
  }
}

}  // namespace nefbm
