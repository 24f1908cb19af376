#include "render/adaptive.h"

#include <algorithm>
#include <cmath>

#include "numeric/random.h"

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

double replicate_relative_error(const std::vector<TileResult>& replicates) {
  const size_t r = replicates.size();
  if (r < 2) return 0.0;
  double se2 = 0.0, mean2 = 0.0;
  for (size_t i = 0; i < replicates[0].pixels.size(); ++i)
    for (int c = 0; c < 3; ++c) {
      double sum = 0.0, sum2 = 0.0;
      for (const TileResult& t : replicates) {
        const double m = t.pixels[i].mean[c];
        sum += m;
        sum2 += m * m;
      }
      const double mean = sum / r;
      // The variance of the replicates' mean: their spread / (r (r - 1)).
      se2 += std::max(0.0, sum2 - r * mean * mean) / (r * (r - 1.0));
      mean2 += mean * mean;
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

uint64_t replicate_seed(uint64_t seed, int replicate) {
  return Rng::mix(seed ^ Rng::mix(0x5e9a7c1d3b2f4e61ULL + static_cast<uint64_t>(replicate)));
}

namespace {

// Renders `spp` more samples a pixel, shared among the replicates as evenly as
// can be (the first ones take one more), each continuing its own indices.
void render_round(const RenderScene& scene, const Camera& camera, const RenderSettings& s, const TileRect& rect,
                  int spp, std::vector<TileResult>& replicates, std::vector<int>& done) {
  const int r = static_cast<int>(replicates.size());
  for (int i = 0; i < r; ++i) {
    RenderSettings round = s;
    round.seed = r == 1 ? s.seed : replicate_seed(s.seed, i);
    round.first_sample = done[i];
    round.spp = spp / r + (i < spp % r ? 1 : 0);
    if (round.spp == 0) continue;
    const TileResult more = render_tile(scene, camera, round, rect);
    done[i] += round.spp;
    if (replicates[i].pixels.empty()) {
      replicates[i] = more;
      continue;
    }
    for (size_t p = 0; p < more.pixels.size(); ++p) replicates[i].pixels[p].merge(more.pixels[p]);
    replicates[i].counters += more.counters;
  }
}

}  // namespace

TileResult render_tile_to_error(const RenderScene& scene, const Camera& camera, const RenderSettings& s,
                                const TileRect& rect, double target_rel_error, int max_spp, TileConvergence& out) {
  const int r = s.sampler == SamplerKind::sobol ? kErrorReplicates : 1;
  std::vector<TileResult> replicates(r);
  std::vector<int> done(r, 0);
  int total = std::min(16, max_spp);
  render_round(scene, camera, s, rect, total, replicates, done);
  for (;;) {
    // The replicates' samples together (in replicate order, the same on every run).
    TileResult all = replicates[0];
    for (int i = 1; i < r; ++i) {
      if (replicates[i].pixels.empty()) continue;
      for (size_t p = 0; p < all.pixels.size(); ++p) all.pixels[p].merge(replicates[i].pixels[p]);
      all.counters += replicates[i].counters;
    }
    const bool by_replicates = r > 1 && total >= r;
    const double e = by_replicates ? replicate_relative_error(replicates) : tile_relative_error(all);
    const bool exact = e == 0.0;
    if (exact || e <= target_rel_error || total >= max_spp) {
      out = tile_convergence(all);
      out.spp = total;
      out.rel_error = e;
      out.stopped = exact ? "zero_variance" : e <= target_rel_error ? "target" : "cap";
      return all;
    }
    const int more = std::min(total, max_spp - total);  // doubles the total, up to the cap
    render_round(scene, camera, s, rect, more, replicates, done);
    total += more;
  }
}

}  // namespace nefbm
