#pragma once
// Job specs (jobs/*.yaml, documented in jobs/README.md): which materials to
// tabulate at what resolution per RGB channel, which scenes to render how,
// an optional sweep, and which reports to write. Loading checks the whole
// spec and every scene and material it names before any work: a mistake is an
// InputError at its file, line and column, with a suggestion where one helps.

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "render/integrator.h"
#include "render/model_values.h"
#include "render/scene.h"
#include "tables/resolution.h"

namespace nefbm {

using ChannelResolutions = std::array<Resolution, 3>;  // R, G, B

// Limits a job spec and the render command share.
inline constexpr int kMaxSpp = 1 << 24;   // samples a pixel, of a scene, sweep point or reference
inline constexpr int kMaxTile = 4096;     // tile size in pixels
inline constexpr int kMaxPathDepth = 64;  // RenderSettings::max_depth
inline constexpr uint64_t kMaxSeed = 2147483647;  // every seed a job or the CLI takes

struct MaterialSelection {
  std::string id;    // a catalog id, or the id inside `file`; empty with all = true
  bool all = false;  // every catalog material
  std::string file;  // file: a material file of the user's own (nefbm fit's, say), absolute; else empty
  ChannelResolutions resolution;
  // resolution: auto: the smallest resolution per channel whose albedo error
  // meets kAutoResolutionTarget; chosen by resolve_auto_resolutions
  // (auto_resolution.h) before planning, which fills `resolution`.
  bool auto_resolution = false;
  FileLocation where;
};

struct SceneJob {
  std::string file;  // resolved scene path
  std::string name;  // the file's name without .yaml
  SceneSpec spec;    // as read and checked
  int spp = 16;               // 0 while a time budget has not been turned into spp
  double time_budget_s = 0.0;  // > 0: spp chosen by the run from this budget (time_budget.h)
  // > 0: each tile renders until the relative error of its pixels' means
  // (render/adaptive.h: from their variance, or under sobol from the
  // replicates) is at most this, or max_spp is reached.
  double target_rel_error = 0.0;
  int max_spp = 4096;
  double clamp_luminance = 0.0;  // > 0: samples clamped to this luminance (RenderSettings)
  Strategy sampling = Strategy::mis;
  BrdfValues values = BrdfValues::table;  // brdf_values: where tabulated materials' BRDF values come from
  SamplerKind sampler = SamplerKind::sobol;  // where a path's numbers come from (sampling/path_sampler.h)
  // Under sobol, where the pixels' error estimates come from (render/integrator.h).
  VarianceSource variance = VarianceSource::replicates;
  int max_depth = 5;
  int tile = 32;
  std::optional<int> reference_spp;
  FileLocation where;
  // for_each_material: this entry stands for one render per material, each
  // with every tabulated object's material replaced by that one.
  std::string material_override;  // catalog id, or "" for the scene as written
};
// How many replicates its pixels' samples are (render/integrator.h).
int error_replicates(const SceneJob& sj);

// A report the job asks for. Options not given keep their defaults; each
// kind reads only its own options (the loader refuses the others).
struct ReportSpec {
  std::string kind;  // one of report_kinds()
  FileLocation where;
  // convergence: which scenes (names as in the run folder; empty: every scene
  // that is not one of a for_each_material set), which strategies, spp levels
  // 1, 2, 4, ..., max_spp, and the reference's spp (0: the scene's
  // reference.spp, else 16 x max_spp).
  std::vector<std::string> scenes;
  std::vector<std::pair<FileLocation, std::string>> scenes_at;  // where each is written, and its field
  std::vector<Strategy> strategies{Strategy::mis, Strategy::brdf, Strategy::light, Strategy::cosine};
  std::vector<SamplerKind> samplers{SamplerKind::sobol, SamplerKind::independent};  // each strategy under each
  int max_spp = 64;
  int reference_spp = 0;
  // sweep: a resolution is recommended when its albedo error stays under
  // albedo_error at every theta_i up to max_theta_deg.
  double albedo_error = 0.01;
  double max_theta_deg = 85.0;
};

// Whether a convergence report renders scene sj: the scenes it names, else
// every scene that is not one of a for_each_material set.
bool convergence_covers(const ReportSpec& r, const SceneJob& sj);

struct JobSpec {
  std::string file;
  std::string job;  // output goes to <results>/<job>/<run-id>/
  uint64_t seed = 1;
  std::vector<MaterialSelection> materials;
  std::vector<SceneJob> scenes;
  std::vector<Resolution> sweep_resolution;  // empty: no sweep over resolution
  std::vector<int> sweep_spp;                // empty: no sweep over spp
  std::vector<ReportSpec> reports;
  // compare_to: "previous" (the newest earlier finished run of this job under
  // the same results root) or a run id: the run writes its comparison with
  // that run into <run>/compare/ and report.html opens with it
  // (run_compare.h). "" without.
  std::string compare_to;
  FileLocation compare_to_where;
  // Filled by resolve_auto_resolutions (auto_resolution.h): the resolutions
  // chosen for the materials of `resolution: auto` selections, by id.
  std::map<std::string, ChannelResolutions> auto_resolutions;
};

// The spp of a convergence report's rendered reference for scene s: the
// report's reference_spp, else the scene's reference.spp, else 16 x max_spp.
inline int convergence_reference_spp(const ReportSpec& r, const SceneJob& s) {
  return r.reference_spp > 0 ? r.reference_spp : s.reference_spp ? *s.reference_spp : 16 * r.max_spp;
}

// Every report kind a job may name.
const std::vector<std::string>& report_kinds();

// catalog_dir: where catalog ids are looked up.
JobSpec load_job_spec(const std::string& path, const std::string& catalog_dir);

}  // namespace nefbm
