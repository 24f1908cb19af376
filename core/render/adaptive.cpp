#include "render/adaptive.h"

#include <algorithm>
#include <cmath>

#include "numeric/random.h"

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
    const Rgb v = p.effective_variance();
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

int error_replicates(SamplerKind k) { return k == SamplerKind::sobol ? kErrorReplicates : 1; }

namespace {

// How many of a pixel's first n samples are replicate i's (of r): sample j
// is replicate j mod r's.
int replicate_share(int n, int i, int r) { return n / r + (i < n % r ? 1 : 0); }

// Renders samples [s.first_sample, s.first_sample + s.spp) of every pixel,
// each into its replicate, which continues its own indices. One replicate is
// the tile itself, under s.seed.
void render_replicates(const RenderScene& scene, const Camera& camera, const RenderSettings& s,
                       const TileRect& rect, std::vector<TileResult>& replicates) {
  const int r = static_cast<int>(replicates.size());
  for (int i = 0; i < r; ++i) {
    RenderSettings round = s;
    round.seed = r == 1 ? s.seed : replicate_seed(s.seed, i);
    round.first_sample = replicate_share(s.first_sample, i, r);
    round.spp = replicate_share(s.first_sample + s.spp, i, r) - round.first_sample;
    TileResult more = render_tile(scene, camera, round, rect);
    if (replicates[i].pixels.empty()) {
      replicates[i] = std::move(more);
      continue;
    }
    for (size_t p = 0; p < more.pixels.size(); ++p) replicates[i].pixels[p].merge(more.pixels[p]);
    replicates[i].counters += more.counters;
  }
}

// The replicates' samples together (in replicate order, the same on every
// run), each pixel with the variance of its replicates' mean estimated from
// their spread: sum (m_i - m)^2 / (k (k - 1)) over the k that have samples.
TileResult combined(const std::vector<TileResult>& replicates) {
  TileResult all = replicates[0];
  for (size_t i = 1; i < replicates.size(); ++i) {
    for (size_t p = 0; p < all.pixels.size(); ++p) all.pixels[p].merge(replicates[i].pixels[p]);
    all.counters += replicates[i].counters;
  }
  for (size_t p = 0; p < all.pixels.size(); ++p) {
    Rgb sum{0, 0, 0};
    uint32_t k = 0;
    for (const TileResult& t : replicates)
      if (t.pixels[p].count > 0) {
        ++k;
        for (int c = 0; c < 3; ++c) sum[c] += t.pixels[p].mean[c];
      }
    if (k < 2) continue;
    Rgb spread{0, 0, 0};
    for (const TileResult& t : replicates)
      if (t.pixels[p].count > 0)
        for (int c = 0; c < 3; ++c) {
          const double d = t.pixels[p].mean[c] - sum[c] / k;
          spread[c] += d * d;
        }
    PixelStats& px = all.pixels[p];
    px.replicates = k;
    for (int c = 0; c < 3; ++c) px.replicate_variance[c] = spread[c] / (k * (k - 1.0));
  }
  return all;
}

}  // namespace

TileResult render_tile_with_error(const RenderScene& scene, const Camera& camera, const RenderSettings& s,
                                  const TileRect& rect) {
  const int r = error_replicates(s.sampler);
  if (r == 1) return render_tile(scene, camera, s, rect);
  std::vector<TileResult> replicates(r);
  render_replicates(scene, camera, s, rect, replicates);
  return combined(replicates);
}

TileResult render_tile_to_error(const RenderScene& scene, const Camera& camera, const RenderSettings& s,
                                const TileRect& rect, double target_rel_error, int max_spp, TileConvergence& out) {
  std::vector<TileResult> replicates(error_replicates(s.sampler));
  RenderSettings round = s;
  round.first_sample = 0;
  round.spp = std::min(16, max_spp);
  for (;;) {
    render_replicates(scene, camera, round, rect, replicates);
    const int total = round.first_sample + round.spp;
    TileResult all = combined(replicates);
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
  }
}

}  // namespace nefbm
