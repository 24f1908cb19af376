#pragma once
// Path tracing with next-event estimation and multiple importance sampling
// (power heuristic), over one RenderScene. A tile is a pure function of
// (scene, settings, pixel block): the random numbers of a pixel sample come
// from its sampler (sampling/path_sampler.h) and depend only on (seed,
// pixel, sample index), so images are bit-identical whatever the thread
// count, tile size, tile order or split across processes.
//
// Error estimates. A pixel's sample variance over n is its mean's error only
// for independent samples: a stratified (sobol) estimator's error is smaller,
// often many times, and falls faster than 1/sqrt(n). So under sobol a pixel's
// samples are (unless RenderSettings::variance says otherwise)
// kErrorReplicates replicates, each its own independently scrambled sequence
// (seed replicate_seed(seed, i)): sample j is replicate j mod r's sample
// j / r, so a render continued from first_sample is the one made at once. The
// pixel holds all their samples, and the spread of the replicates' means
// estimates its mean's error (PixelStats::set_replicate_variance). The estimate
// costs the image some of its stratification, r sequences of n / r samples
// instead of one of n: where the squared error falls as n^-a, r^(a - 1) times
// it at equal spp (jobs/README.md has the measured cost).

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

// Where a sobol pixel's error estimate comes from (below): replicates (the
// default), or its samples' variance, which overstates a stratified mean's
// error but leaves the pixel one stratified sequence, the least error at
// equal spp. Independent samples' own variance is already right.
enum class VarianceSource { replicates, samples };
const char* variance_source_name(VarianceSource v);
bool parse_variance_source(const std::string& text, VarianceSource& out);

struct RenderSettings {
  Strategy strategy = Strategy::mis;
  SamplerKind sampler = SamplerKind::sobol;
  VarianceSource variance = VarianceSource::replicates;  // read under sobol only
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

inline constexpr int kErrorReplicates = 4;
// How many replicates a pixel's samples are: kErrorReplicates under sobol with
// variance from replicates, else 1 (the samples themselves).
int error_replicates(const RenderSettings& s);
// Replicate i's seed under a job's seed.
uint64_t replicate_seed(uint64_t seed, int replicate);

struct TileResult {
  TileRect rect;
  std::vector<PixelStats> pixels;  // rect.width() x rect.height(), row-major
  // With replicates (error_replicates > 1) each pixel's, kErrorReplicates a
  // pixel in pixel order, for a later render of more samples to add to;
  // empty otherwise.
  std::vector<ReplicateSum> replicates;
  RenderCounters counters;
};

// Samples [first_sample, first_sample + count) of every pixel of `rect`.
TileResult render_tile(const RenderScene& scene, const Camera& camera, const RenderSettings& s, const TileRect& rect);

}  // namespace nefbm
