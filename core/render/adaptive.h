#pragma once
// A tile's error, and error-targeted rendering: samples in rounds (16 a
// pixel, then doubling the total) until the tile's relative error is at most
// the target or the cap is reached. The error is the pixels' own estimates
// (under sobol their replicates', render/integrator.h). The decision depends
// only on the tile's own samples, so the result is the same whatever the
// threads, tile order or shards.

#include <string>

#include "render/integrator.h"

namespace nefbm {

struct TileConvergence {
  int spp = 0;            // samples a pixel reached
  Rgb mean{0, 0, 0};      // the tile's mean radiance, W/(sr m^2)
  Rgb variance{0, 0, 0};  // the mean over its pixels of PixelStats::variance (the EXR layer's)
  double rel_error = 0.0;  // tile_relative_error
  std::string stopped;    // "target", "cap" or "zero_variance" (every sample alike: error 0)
};

// The tile's relative error: the RMS over its pixels and channels of the
// standard error of each pixel mean (PixelStats::mean_variance), over the RMS
// of the means; 0 for a black tile or one whose samples are all alike.
double tile_relative_error(const TileResult& t);
TileConvergence tile_convergence(const TileResult& t);

// s.spp and s.first_sample are ignored; rounds start at min(16, max_spp).
TileResult render_tile_to_error(const RenderScene& scene, const Camera& camera, const RenderSettings& s,
                                const TileRect& rect, double target_rel_error, int max_spp, TileConvergence& out);

}  // namespace nefbm
