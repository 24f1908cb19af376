#pragma once
// A tile's error, and error-targeted rendering.
//
// A pixel's sample variance over n is its mean's error only for independent
// samples: a stratified (sobol) estimator's error is smaller, often many
// times, and falls faster than 1/sqrt(n). So under sobol a tile renders as
// kErrorReplicates replicates, each its own independently scrambled sequence
// (seed replicate_seed(seed, i)): a pixel's sample j is replicate j mod r's
// sample j / r, so a render continued from first_sample is the same as one
// made at once. The pixel holds all their samples, and the error of its mean
// is estimated from the replicates' spread (PixelStats::replicate_variance).
// The estimate costs the image a little of its stratification (r nets of
// n / r points instead of one of n): at an error falling as n^-a, r^(a - 1)
// times the squared error at equal spp.
//
// Error-targeted rendering samples a tile in rounds (16 a pixel, then
// doubling the total) until its relative error is at most the target or the
// cap is reached. The decision depends only on the tile's own samples, so the
// result is the same whatever the threads, tile order or shards.

#include <string>
#include <vector>

#include "render/integrator.h"

namespace nefbm {

struct TileConvergence {
  int spp = 0;            // samples a pixel reached
  Rgb mean{0, 0, 0};      // the tile's mean radiance, W/(sr m^2)
  Rgb variance{0, 0, 0};  // the mean over its pixels of PixelStats::effective_variance
  double rel_error = 0.0;  // tile_relative_error
  std::string stopped;    // "target", "cap" or "zero_variance" (every sample alike: error 0)
};

inline constexpr int kErrorReplicates = 4;
// How many replicates a tile renders as under sampler k: kErrorReplicates
// under sobol, 1 (the samples themselves) under independent.
int error_replicates(SamplerKind k);

// The tile's relative error: the RMS over its pixels and channels of the
// standard error of each pixel mean (PixelStats::mean_variance), over the RMS
// of the means; 0 for a black tile or one whose samples are all alike.
double tile_relative_error(const TileResult& t);
// Replicate i's seed under a job's seed.
uint64_t replicate_seed(uint64_t seed, int replicate);
TileConvergence tile_convergence(const TileResult& t);

// render_tile's samples, under sobol as kErrorReplicates replicates (above),
// so that every pixel carries an estimate of its mean's error; under
// independent render_tile itself.
TileResult render_tile_with_error(const RenderScene& scene, const Camera& camera, const RenderSettings& s,
                                  const TileRect& rect);

// s.spp and s.first_sample are ignored; rounds start at min(16, max_spp).
TileResult render_tile_to_error(const RenderScene& scene, const Camera& camera, const RenderSettings& s,
                                const TileRect& rect, double target_rel_error, int max_spp, TileConvergence& out);

}  // namespace nefbm
