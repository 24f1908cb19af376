#pragma once
// The one driver that renders a set of tiles of a scene: the job's tile
// groups, `nefbm render`, the time-budget calibration and the convergence
// report all render through it. Tiles render in parallel; each is a pure
// function of (scene, settings, rect) (render/integrator.h), so what a caller
// receives does not depend on the thread count or the order tiles finish in.

#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

#include "render/adaptive.h"
#include "render/integrator.h"

namespace nefbm {

// Error-targeted sampling (render/adaptive.h): each tile in rounds until its
// relative error is at most rel_error or it reaches max_spp samples a pixel.
struct ErrorTarget {
  double rel_error = 0.0;
  int max_spp = 0;
};

struct RenderedTile {
  size_t index = 0;  // of its rect in the tiles given
  TileResult result;
  std::optional<TileConvergence> convergence;  // error-targeted only
};

// Called once a tile, concurrently from worker threads.
using TileSink = std::function<void(RenderedTile&&)>;

class TileRenderer {
 public:
  // Fixed sampling: samples [first_sample, first_sample + spp) of every pixel.
  // With a target, s.spp and s.first_sample are ignored. The scene and camera
  // must outlive the renderer.
  TileRenderer(const RenderScene& scene, const Camera& camera, const RenderSettings& s,
               std::optional<ErrorTarget> target = std::nullopt);

  // Renders every tile and hands each to `sink`. An exception from a tile or
  // the sink cancels the tiles not yet started and is rethrown here.
  void render(const std::vector<TileRect>& tiles, const TileSink& sink) const;

  // Renders the whole film in tiles of tile_size pixels and adds the samples
  // to what the film holds (PixelStats::merge; a fresh film ends up holding
  // exactly the tiles' pixels). Returns the tiles' counters, summed in tile
  // order so that the floating-point sums are the same on every run.
  RenderCounters render(Film& film, int tile_size) const;

 private:
  RenderedTile render_one(size_t index, const TileRect& rect) const;

  const RenderScene& scene_;
  const Camera& camera_;
  RenderSettings settings_;
  std::optional<ErrorTarget> target_;
};

}  // namespace nefbm
