#include "render/adaptive.h"

#include <algorithm>
#include <cmath>

namespace nefbm {

double tile_relative_error(const TileResult& t) {
  double se2 = 0.0, mean2 = 0.0;
  for (const PixelStats& p : t.pixels) {
    if (p.count == 0) continue;
    const Rgb v = p.variance();
    for (int c = 0; c < 3; ++c) {
      se2 += v[c] / p.count;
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

TileResult render_tile_to_error(const RenderScene& scene, const Camera& camera, const RenderSettings& s,
                                const TileRect& rect, double target_rel_error, int max_spp, TileConvergence& out) {
  RenderSettings round = s;
  round.first_sample = 0;
  round.spp = std::min(16, max_spp);
  TileResult total = render_tile(scene, camera, round, rect);
  for (;;) {
    const int done = round.first_sample + round.spp;
    const double e = tile_relative_error(total);
    const bool exact = e == 0.0;
    if (exact || e <= target_rel_error || done >= max_spp) {
      out = tile_convergence(total);
      out.spp = done;
      out.stopped = exact ? "zero_variance" : e <= target_rel_error ? "target" : "cap";
      return total;
    }
    round.first_sample = done;
    round.spp = std::min(done, max_spp - done);  // doubles the total, up to the cap
    const TileResult more = render_tile(scene, camera, round, rect);
    for (size_t i = 0; i < total.pixels.size(); ++i) total.pixels[i].merge(more.pixels[i]);
    total.counters += more.counters;
  }
}

}  // namespace nefbm
