#pragma once
// resolution: auto. For each material a job tabulates at `auto`, each
// channel gets the smallest resolution of the ladder 10x10x20, 20x20x40,
// 40x40x80, 80x80x160 whose directional albedo stays within 1 percent of the
// model's at every theta_i up to 85 deg (the sweep report's default target),
// else the finest. Candidate tables go through the cache, so the chosen one
// is a cache hit when the plan asks for it and later runs build nothing.

#include <string>

#include "job_spec.h"

namespace nefbm {

inline constexpr double kAutoResolutionTarget = 0.01;  // relative albedo error
inline constexpr double kAutoResolutionMaxTheta = 85.0;  // deg

// Fills job.auto_resolutions for every material of an auto selection;
// returns one line a material saying what was chosen and why.
std::vector<std::string> resolve_auto_resolutions(JobSpec& job, const std::string& catalog_dir,
                                                  const std::string& cache_dir);

}  // namespace nefbm
