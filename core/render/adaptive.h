#pragma once
// Error-targeted rendering of one tile: samples in rounds (16 a pixel, then
// doubling the total) until the tile's relative error is at most the target
// or the cap is reached. The decision depends only on the tile's own samples,
// so the result is the same whatever the threads, tile order or shards.
//
// A pixel's sample variance over n is its mean's error only for independent
// samples: a stratified (sobol) estimator's error is smaller, often many
// times, and falls faster than 1/sqrt(n). So under sobol a tile renders as
// kErrorReplicates replicates, each its own independently scrambled sequence
// (seed replicate_seed(seed, i)), every round shared among them, and the error
// of the pixels' means is estimated from the replicates' spread. The image is
// the replicates' samples together; it pays for the estimate with a little of
// the stratification (r nets of n / r points instead of one of n).

#include <string>
#include <vector>

#include "render/integrator.h"

namespace nefbm {

struct TileConvergence {
  int spp = 0;            // samples a pixel reached
  Rgb mean{0, 0, 0};      // the tile's mean radiance, W/(sr m^2)
  Rgb variance{0, 0, 0};  // the mean over its pixels of the per-pixel sample variance
  double rel_error = 0.0;  // tile_relative_error, or replicate_relative_error under sobol
  std::string stopped;    // "target", "cap" or "zero_variance" (every sample alike: error 0)
};

inline constexpr int kErrorReplicates = 4;

// The tile's relative error: the RMS over its pixels and channels of the
// standard error of each pixel mean, over the RMS of the means; 0 for a
// black tile or one whose samples are all alike. From the pixels' sample
// variance: right for independent samples, too large for stratified ones.
double tile_relative_error(const TileResult& t);
// The same from independent replicates of one tile (of equal spp): the
// standard error of each pixel's mean over them from their spread, over the
// RMS of that mean. 0 for fewer than two.
double replicate_relative_error(const std::vector<TileResult>& replicates);
// Replicate i's seed under a job's seed.
uint64_t replicate_seed(uint64_t seed, int replicate);
TileConvergence tile_convergence(const TileResult& t);

// s.spp is ignored; rounds start at min(16, max_spp).
TileResult render_tile_to_error(const RenderScene& scene, const Camera& camera, const RenderSettings& s,
                                const TileRect& rect, double target_rel_error, int max_spp, TileConvergence& out);

}  // namespace nefbm
