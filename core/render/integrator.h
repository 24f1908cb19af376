#pragma once
// Path tracing with next-event estimation and multiple importance sampling
// (power heuristic), over one RenderScene. A tile is a pure function of
// (scene, settings, pixel block): the random numbers of a pixel sample come
// from its sampler (sampling/path_sampler.h) and depend only on (seed,
// pixel, sample index), so images are bit-identical whatever the thread
// count, tile size, tile order or split across processes.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "render/camera.h"
#include "render/embree_scene.h"
#include "render/film.h"
#include "sampling/path_sampler.h"

namespace nefbm {

// How light is gathered. brdf: only through BRDF-sampled rays (the paper's);
// light: only through next-event estimation; mis: both, power heuristic;
// cosine: through cosine-sampled rays. light and cosine continue paths by
// cosine sampling and need no alias maps.
enum class Strategy { mis, brdf, light, cosine };
const char* strategy_name(Strategy s);
bool parse_strategy(const std::string& text, Strategy& out);
inline bool needs_alias_maps(Strategy s) { return s == Strategy::mis || s == Strategy::brdf; }

struct RenderSettings {
  Strategy strategy = Strategy::mis;
  SamplerKind sampler = SamplerKind::sobol;
  int spp = 16;
  int first_sample = 0;  // renders sample indices [first_sample, first_sample + spp) of every pixel
  // Path length as Embree's tutorial counts it: 1 is the camera ray plus
  // direct light at its hit.
  int max_depth = 5;
  int roulette_depth = 3;  // Russian roulette from this path length on
  uint64_t seed = 1;
  // > 0: a sample whose luminance exceeds this (W/(sr m^2)) is scaled down to
  // it and counted as clamped (biased; off by default).
  double clamp_luminance = 0.0;
};

// Energy balance at one bounce (path vertex) of all paths: the throughput
// luminance arriving at the vertices, and what their BRDF-or-cosine sampled
// continuations send on (arriving x f cos / pdf, before Russian roulette).
// sent / arriving estimates the mean directional albedo the paths met there:
// above 1, the materials gained energy.
struct BounceEnergy {
  double arriving = 0.0;
  double sent = 0.0;
  uint64_t vertices = 0;
};
inline constexpr int kEnergyBounces = 8;  // bounces past the last are counted in the last

struct RenderCounters {
  uint64_t samples = 0;
  uint64_t camera_rays = 0;
  uint64_t extension_rays = 0;
  uint64_t shadow_rays = 0;
  uint64_t nonfinite = 0;  // samples rejected by the film
  uint64_t clamped = 0;    // samples scaled down to RenderSettings::clamp_luminance
  double max_luminance = 0.0;  // the largest finite sample luminance (after clamping)
  std::array<BounceEnergy, kEnergyBounces> bounces{};

  RenderCounters& operator+=(const RenderCounters& o);
  uint64_t rays() const { return camera_rays + extension_rays + shadow_rays; }
};

struct TileResult {
  TileRect rect;
  std::vector<PixelStats> pixels;  // rect.width() x rect.height(), row-major
  RenderCounters counters;
};

// Samples [first_sample, first_sample + count) of every pixel of `rect`.
TileResult render_tile(const RenderScene& scene, const Camera& camera, const RenderSettings& s, const TileRect& rect);

}  // namespace nefbm
