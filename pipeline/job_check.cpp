#include "job_check.h"

#include <algorithm>
#include <set>

#include "scene_assembly.h"
#include "time_budget.h"

namespace nefbm {

void check_job_files(const JobSpec& job) {
  std::set<std::string> checked;
  for (const SceneJob& s : job.scenes) check_scene_files(s.spec, checked);
}

std::string unreachable_lights_warning(const SceneSpec& scene, Strategy s, const std::string& scene_name) {
  if (s == Strategy::mis || s == Strategy::light) return "";
  const auto n = std::count_if(scene.lights.begin(), scene.lights.end(),
                               [](const LightSpec& l) { return std::holds_alternative<PointLight>(l); });
  if (n == 0) return "";
  return scene_name + ": " + std::to_string(n) + (n == 1 ? " point light, which " : " point lights, which ") +
         strategy_name(s) + " sampling never reaches: " + (n == 1 ? "its" : "their") +
         " light is missing from the image (mis and light sample point lights)";
}

CheckedJob check_job(const std::string& path, const std::string& catalog_dir, int threads) {
  CheckedJob c{load_job_spec(path, catalog_dir), {}, {}};
  check_job_files(c.job);
  resolve_time_budgets(c.job, {"", catalog_dir, "", false});  // 1 spp a budgeted scene: checks the rest
  c.plan = make_plan(c.job, {catalog_dir, 0, 1});
  c.estimate = estimate_job(c.job, c.plan, threads);
  check_caps(c.estimate, ResourceCaps::from_environment(), {path, 0, 0}, "job");
  return c;
}

}  // namespace nefbm
