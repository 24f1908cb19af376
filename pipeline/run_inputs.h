#pragma once
// What a run's manifest records so that two runs can be compared
// (`nefbm compare`, pipeline/run_compare.h): the build, every input file by
// content hash, each render's settings and cost, and seconds per artifact kind.

#include <string>

#include <nlohmann/json.hpp>

#include "run_graph.h"

namespace nefbm {

// Members added to manifest.json beside "artifacts":
//   "build":   {"version", "identity"} (build_identity.h);
//   "inputs":  [{"kind": job|material|scene|mesh|texture|environment, "name", "file", "hash"}],
//              name the file's own name (the job's name for the job file:
//              what a comparison matches on), hash
//              XXH3-128 hex of its bytes;
//   "renders": [{"scene", "point", "width", "height", "spp" (null when
//              error-targeted), "seed", "sampling", "max_depth", "samples",
//              "tile_seconds" (each tile group rendered by this run; cached
//              ones are left out), "samples_per_second" (samples over the
//              summed tile seconds; null when every tile came from the cache),
//              "settings" (the image's nefbm.* header attributes that are
//              inputs, without the prefix: spp, seed, sampling, max_depth,
//              materials, a sampler when the header has one)}];
//   "materials": [{"id", "name", "channel", "resolution", "albedo_0", "albedo_60",
//              "albedo_85", "dhr" (the model's directional albedo at 0, 60,
//              85 deg and at the material's dhr_incidence_deg, in the
//              channel), "lookup_l2_rel" (tables/table_error.h)}], a table each;
//   "timing":  [{"kind", "seconds", "computed"}]: work seconds summed over the
//              artifacts of each kind, and how many were computed, not cached.
// Reads each input file once; a file that has gone since planning is an InputError.
// Whether an image's header attribute is an outcome of the render (samples,
// seconds, values rejected or saturated), not one of its inputs.
bool is_image_outcome(const std::string& attribute);

// cache_dir: where the run's tables are (read back, never built here).
void add_run_inputs(nlohmann::ordered_json& manifest, const JobSpec& job, const Plan& plan, const RunReport& r,
                    const std::string& cache_dir);

}  // namespace nefbm
