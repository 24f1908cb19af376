#pragma once
// A finished film as files: the EXR (beauty R, G, B plus variance
// (PixelStats::variance), albedo, normal, depth and count layers,
// with metadata) and a tone-mapped PNG
// preview. Both written atomically.

#include <string>
#include <utility>
#include <vector>

#include <optional>

#include <nlohmann/json_fwd.hpp>

#include "render/film.h"
#include "render/integrator.h"
#include "render/model_values.h"
#include "render/tile_renderer.h"

namespace nefbm {

// How an image was made, as its EXR header tells it in nefbm.* attributes:
// the job's images and `nefbm render`'s are described by this one builder.
struct ImageProvenance {
  std::string job;          // nefbm.job; "" outside a job (left out)
  std::string scene_file;   // nefbm.scene
  std::string materials;    // nefbm.materials (materials_header)
  // nefbm.spp, nefbm.seed, nefbm.sampling, nefbm.sampler, nefbm.variance
  // ("4 replicates" or "samples"), nefbm.max_depth, and nefbm.clamp
  // (W/(sr m^2)) only for a clamped, hence biased, image.
  RenderSettings settings;
  std::optional<ErrorTarget> target;  // error-targeted: nefbm.spp is "adaptive, at most <max_spp>"
  BrdfValues values = BrdfValues::table;  // nefbm.brdf_values
  std::string table;        // nefbm.table, every table's resolution; "" (left out) where each material has its own
  RenderCounters counters;  // nefbm.samples, nefbm.nonfinite_rejected
  std::optional<double> seconds;  // nefbm.seconds, the command's wall-clock time
};
std::vector<std::pair<std::string, std::string>> exr_header(const ImageProvenance& p);

// The EXR's values are floats: a film value beyond float range (a valid but
// extreme scene: emission near the input bounds, an albedo above 1 over many
// bounces) is written as +-FLT_MAX, not Inf. Returns how many were, which the
// EXR's nefbm.saturated_values also records.
size_t write_render_outputs(const std::string& exr_path, const std::string& png_path, const Film& film,
                            std::vector<std::pair<std::string, std::string>> metadata);

// render.json beside the image, for the stability and energy reports: the
// counters (samples, rays, non-finite samples rejected, image values saturated
// (write_render_outputs' count), samples clamped, the
// largest sample), firefly pixels (PixelStats::firefly) with the worst few,
// and the energy balance per bounce, after the caller's `fields` (an object:
// scene, spp, ...). Atomic.
void write_render_stats(const std::string& json_path, const Film& film, const RenderCounters& total,
                        size_t saturated_values, const nlohmann::ordered_json& fields);

}  // namespace nefbm
