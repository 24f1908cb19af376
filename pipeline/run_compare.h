#pragma once
// Two finished runs of a job side by side (`nefbm compare A B`): per image in
// both, whether it changed beyond noise (image_compare.h) and a z-score heat
// map; what differs in their inputs and builds (run_inputs.h); which renders
// slowed down; and what is in one run only. A is the baseline, B the new run.

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "image_compare.h"
#include "util/error.h"

namespace nefbm {

// A run folder <results>/<job>/<run-id> (or the job's `latest` link) that
// finished: its manifest.json read. InputError naming the path for a folder
// that is not a run, one still in progress (run.json without manifest.json),
// a sharded run not merged yet, or a manifest that is not valid JSON.
struct FinishedRun {
  std::string dir;  // as given
  std::string job, run_id;
  nlohmann::json manifest;
};
FinishedRun read_finished_run(const std::string& dir);

struct ImageVerdict {
  std::string scene, point;  // point "" without a sweep
  ImageComparison stats;
  std::string problem;       // e.g. sizes differ; then stats is empty and changed is true
  std::string heat_map;      // the z-score PNG written, "" without an output folder
  bool changed() const { return !problem.empty() || stats.changed; }
};

struct InputDifference {
  std::string kind, name;  // e.g. material, "0902.yaml"; build, identity; setting, "scene/nefbm.spp"
  std::string a, b;        // the hash or value in each run, "" where absent
};

// A material's figure (manifest "materials", run_inputs.h) that moved by
// more than 1e-6 relative between the runs.
struct MaterialChange {
  std::string id, channel, field;  // field: albedo_0, albedo_60, albedo_85, dhr, lookup_l2_rel
  std::string a, b;
};
inline constexpr double kMaterialTolerance = 1e-6;

struct TimingChange {
  std::string what;        // an artifact kind, or "render <scene>[/<point>]"
  double a = 0, b = 0;     // seconds, or samples per second for a render
  std::string unit;        // "s" or "samples/s"
  bool slower = false;     // beyond 20% and beyond the spread of the tiles' own times
};

struct RunComparison {
  std::string run_a, run_b;  // run ids
  std::vector<ImageVerdict> images;
  std::vector<std::string> only_in_a, only_in_b;  // images, as scene[/point]
  std::vector<InputDifference> inputs;
  std::vector<MaterialChange> materials;
  std::vector<std::string> materials_only_in_a, materials_only_in_b;  // as id/channel/resolution
  std::vector<TimingChange> timing;
  bool same_build = true;
  // Inputs, build and settings all alike, yet an image changed beyond noise
  // (or a material's figures moved).
  bool reproducibility_failure = false;
  bool changed() const;  // an image or a material changed (or a reproducibility failure)
};

// out_dir: where heat maps go (created); "" for none.
RunComparison compare_runs(const FinishedRun& a, const FinishedRun& b, const std::string& out_dir);

// The baseline a run of `job` with `compare_to` (job_spec.h) is compared
// with: "previous", the finished run (manifest.json) of <results>/<job>/ other
// than `this_run` whose manifest was written last (nullopt when there is
// none); a run id, that run, an InputError at compare_to's line when it is no
// finished run.
std::optional<FinishedRun> baseline_run(const std::string& results_root, const std::string& job, const std::string& this_run,
                                        const std::string& compare_to, const FileLocation& where);

// A run's own comparison with its baseline, under <run_dir>/compare/:
// comparison.json (comparison_json), the heat maps, and the baseline's
// previews (<key>.a.png) so that the page shows both without leaving the
// folder. Without a baseline, comparison.json says why (`{"baseline": null,
// "note"}`). report.html opens with it (reports/html_report.h).
void write_run_comparison(const std::string& run_dir, const std::optional<FinishedRun>& baseline, const std::string& note);

// As `nefbm compare --json` prints it: {"changed", "run_a", "run_b", "same_build",
// "reproducibility_failure", "images": [{"scene", "point", "changed", "reason",
// "z_outlier_fraction", "expected_outlier_fraction", "relmse", "mean_change",
// "mean_change_stderr", "max_abs_t", "threshold", "heat_map"}], "only_in_a",
// "only_in_b", "materials": [{"id", "channel", "field", "a", "b"}],
// "materials_only_in_a", "materials_only_in_b", "inputs": [{"kind", "name", "a", "b"}], "timing":
// [{"what", "a", "b", "unit", "slower"}]}.
nlohmann::ordered_json comparison_json(const RunComparison& c);
// A short table for a terminal.
std::string comparison_text(const RunComparison& c);

}  // namespace nefbm
