#pragma once
// The checks made before any work (nefbm validate, nefbm submit): the spec
// and every scene, material, image and mesh it names, a plan (which reads every material
// file in full), and the resource caps against its estimate. Any failure is
// an InputError at its file, line and column.

#include <string>

#include "job_spec.h"
#include "plan.h"
#include "resource_caps.h"

namespace nefbm {

struct CheckedJob {
  JobSpec job;
  Plan plan;  // unsharded; a budgeted scene at 1 spp, an auto resolution at 40x40x80
  ResourceEstimate estimate;
};

// Every texture, environment map and OBJ mesh the job's scenes name, read
// and checked once each (scene_assembly.h): a bad one is an InputError before
// any work, not a failed branch after the tables are built.
void check_job_files(const JobSpec& job);

// brdf and cosine reach lights only by hitting them, which a point light (no
// area) never is: its light is missing from their image. The warning for the
// scene's point lights under strategy s, naming the scene and the strategy;
// "" when there are none or s is mis or light.
std::string unreachable_lights_warning(const SceneSpec& scene, Strategy s, const std::string& scene_name);

// threads: as the run will use them (0: all cores), for the estimate.
CheckedJob check_job(const std::string& path, const std::string& catalog_dir, int threads);

}  // namespace nefbm
