#pragma once
// A finished film as files: the EXR (beauty R, G, B plus variance, albedo,
// normal, depth and count layers, with metadata) and a tone-mapped PNG
// preview. Both written atomically.

#include <string>
#include <utility>
#include <vector>

#include "render/film.h"
#include "render/integrator.h"

namespace nefbm {

void write_render_outputs(const std::string& exr_path, const std::string& png_path, const Film& film,
                          const std::vector<std::pair<std::string, std::string>>& metadata);

// render.json beside the image, for the stability and energy reports: the
// counters (samples, rays, non-finite samples rejected, samples clamped, the
// largest sample), firefly pixels (PixelStats::firefly) with the worst few,
// and the energy balance per bounce. Atomic.
void write_render_stats(const std::string& json_path, const Film& film, const RenderCounters& total,
                        const std::vector<std::pair<std::string, std::string>>& metadata);

}  // namespace nefbm
