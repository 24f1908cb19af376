#include "render/tile_renderer.h"

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

namespace nefbm {

TileRenderer::TileRenderer(const RenderScene& scene, const Camera& camera, const RenderSettings& s,
                           std::optional<ErrorTarget> target)
    : scene_(scene), camera_(camera), settings_(s), target_(target) {}

RenderedTile TileRenderer::render_one(size_t index, const TileRect& rect) const {
  RenderedTile t;
  t.index = index;
  if (target_) {
    TileConvergence c;
    t.result = render_tile_to_error(scene_, camera_, settings_, rect, target_->rel_error, target_->max_spp, c);
    t.convergence = std::move(c);
  } else {
    t.result = render_tile(scene_, camera_, settings_, rect);
  }
  return t;
}

void TileRenderer::render(const std::vector<TileRect>& tiles, const TileSink& sink) const {
  // Isolated: a thread waiting here for its tiles runs only these tiles, not
  // other work of the caller's (another graph node), which could hold it long
  // after its own tiles are done.
  tbb::this_task_arena::isolate([&] {
    tbb::parallel_for(size_t{0}, tiles.size(), [&](size_t i) { sink(render_one(i, tiles[i])); });
  });
}

RenderCounters TileRenderer::render(Film& film, int tile_size) const {
  const std::vector<TileRect> tiles = make_tiles(film.width(), film.height(), tile_size);
  std::vector<RenderCounters> counters(tiles.size());
  render(tiles, [&](RenderedTile&& t) {
    film.add(t.result.rect, t.result.pixels);
    counters[t.index] = t.result.counters;
  });
  RenderCounters total;
  for (const RenderCounters& c : counters) total += c;
  return total;
}

}  // namespace nefbm
