#include "job_check.h"

#include <set>

#include "scene_assembly.h"
#include "time_budget.h"

namespace nefbm {

void check_job_files(const JobSpec& job) {
  std::set<std::string> checked;
  for (const SceneJob& s : job.scenes) check_scene_files(s.spec, checked);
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
