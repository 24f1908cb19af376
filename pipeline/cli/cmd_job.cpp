// Job commands: validate, plan, run and merge a YAML job spec.

#include <unistd.h>

#include <charconv>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>
#include <set>

#include <nlohmann/json.hpp>

#include "commands.h"
#include "auto_resolution.h"
#include "job_check.h"
#include "json_file.h"
#include "io/atomic_file.h"
#include "io/path_rules.h"
#include "io/text_file.h"
#include "reports/html_report.h"
#include "text_format.h"
#include "resource_caps.h"
#include "run_compare.h"
#include "run_graph.h"
#include "run_history.h"
#include "time_budget.h"
#include "util/error.h"

namespace nefbm::cli {

namespace {

struct JobOptions {
  std::string job, run_dir;
  std::optional<std::string> run_id, shard;  // unset: a timestamp, the whole run
  int threads = 0;
  bool json = false;
};

// --shard I/N: digits, a slash, digits, nothing else.
void parse_shard(const std::optional<std::string>& given, RunOptions& ro) {
  if (!given) return;
  const std::string& text = *given;
  int i = -1, n = 0;
  const char* end = text.data() + text.size();
  const auto a = std::from_chars(text.data(), end, i);
  const bool slash = a.ec == std::errc() && a.ptr != end && *a.ptr == '/';
  const auto b = slash ? std::from_chars(a.ptr + 1, end, n) : a;
  if (!slash || b.ec != std::errc() || b.ptr != end || n < 1 || n > kMaxShards || i < 0 || i >= n)
    throw InputError({"<command line>", 0, 0}, "--shard",
                     "expected I/N with 0 <= I < N <= " + std::to_string(kMaxShards) + ", e.g. 0/3; got '" + text + "'");
  ro.shard_index = i;
  ro.shard_count = n;
}

void print_summary(const Plan& plan, const RunReport& r) {
  std::map<std::string, std::map<std::string, int>> counts;
  std::map<std::string, double> seconds;
  for (const Artifact& a : plan.nodes) {
    ++counts[kind_name(a.kind())][status_name(r.records[a.id].status)];
    seconds[kind_name(a.kind())] += r.records[a.id].seconds;
  }
  std::cerr << "summary (" << r.run_dir << ", " << format("%.3g s", r.seconds) << "):\n";
  for (const auto& [kind, by_status] : counts) {
    std::cerr << "  " << kind << ":";
    for (const auto& [status, n] : by_status) std::cerr << " " << n << " " << status;
    std::cerr << "  (" << format("%.3g s", seconds[kind]) << " of work)\n";
  }
  for (const Artifact& a : plan.nodes)
    if (r.records[a.id].status == ArtifactStatus::failed) std::cerr << "  FAILED " << a.label << ": " << r.records[a.id].error << "\n";
}

// What a job's renders will lack that no check refuses: point lights under
// brdf or cosine sampling, the scenes' own and a convergence report's. Once
// a scene file and strategy (for_each_material renders one file many times).
void warn_of_unreachable_lights(const JobSpec& j) {
  std::set<std::string> said;
  const auto warn = [&](const SceneJob& sj, Strategy st, const std::string& where) {
    const std::string w = unreachable_lights_warning(sj.spec, st, sj.spec.name + where);
    if (!w.empty() && said.insert(w).second) std::cerr << "nefbm: warning: " << w << "\n";
  };
  for (const SceneJob& sj : j.scenes) warn(sj, sj.sampling, "");
  for (const ReportSpec& r : j.reports)
    if (r.kind == "convergence")
      for (const SceneJob& sj : j.scenes)
        if (convergence_covers(r, sj))
          for (Strategy st : r.strategies) warn(sj, st, " (convergence report)");
}

// compare_to: the run's comparison with its baseline into <run>/compare/,
// before report.html is written, which opens with it. A baseline whose
// images cannot be read is said there and on stderr; the run stands.
void compare_with_baseline(const JobSpec& j, const RunOptions& ro) {
  if (j.compare_to.empty()) return;
  const std::optional<FinishedRun> base = baseline_run(ro.results_root, j.job, ro.run_id, j.compare_to, j.compare_to_where);
  try {
    write_run_comparison(run_dir(ro, j), base, "no earlier finished run of job " + j.job + " to compare with");
  } catch (const InputError& e) {
    std::cerr << "nefbm: warning: compare_to: " << e.what() << "\n";
    write_run_comparison(run_dir(ro, j), std::nullopt, std::string("the comparison failed: ") + e.what());
  }
}

// The run's row in <results>/<job>/history.json and .csv; a damaged history
// is said and left as it is.
void record_history(const JobSpec& j, const RunOptions& ro) {
  try {
    record_run_history(ro.results_root + "/" + j.job, ro.run_id);
  } catch (const InputError& e) {
    std::cerr << "nefbm: warning: history not updated: " << e.what() << "\n";
  }
}

void validate(const JobOptions& o, const GlobalOptions& g) {
  const CheckedJob c = check_job(o.job, g.catalog_dir, o.threads);
  warn_of_unreachable_lights(c.job);
  const JobSpec& j = c.job;
  const Plan& p = c.plan;
  const ResourceEstimate& e = c.estimate;
  std::set<std::string> tabulated;  // materials, however named (all: true, a sweep, a scene's)
  for (const Artifact& a : p.nodes)
    if (const auto* t = a.as<Artifact::Table>()) tabulated.insert(t->material_file);
  std::cout << o.job << ": ok (" << counted(tabulated.size(), "material") << " tabulated, " << counted(j.scenes.size(), "scene") << ", "
            << counted(j.reports.size(), "report") << ", " << counted(p.nodes.size(), "artifact")
            << format("; estimated %.3g MiB, %.3g samples)\n", e.memory_bytes / (1 << 20), e.samples);
}

void plan(const JobOptions& o, const GlobalOptions& g) {
  RunOptions ro;
  parse_shard(o.shard, ro);
  JobSpec j = load_job_spec(o.job, g.catalog_dir);
  // A budgeted scene's spp is chosen by the run: the plan shows it at 1 spp.
  resolve_time_budgets(j, {"", g.catalog_dir, "", false});
  const Plan p = make_plan(j, {g.catalog_dir, ro.shard_index, ro.shard_count});
  if (!o.json) {
    std::map<std::string, int> counts;
    for (const Artifact& a : p.nodes) ++counts[kind_name(a.kind())];
    for (const auto& [k, n] : counts) std::cout << k << ": " << n << "\n";
    for (const Artifact& a : p.nodes)
      if (a.kind() != ArtifactKind::tile) std::cout << "  " << a.id << " " << a.label << "\n";
    return;
  }
  std::cout << plan_json(j, p) << "\n";
}

int run(const JobOptions& o, const GlobalOptions& g) {
  RunOptions ro;
  parse_shard(o.shard, ro);
  if (o.threads < 0) throw InputError({"<command line>", 0, 0}, "--threads", "must be 0 (all cores) or more");
  ro.results_root = g.results_dir;
  ro.catalog_dir = g.catalog_dir;
  ro.threads = o.threads;
  ro.run_id = o.run_id ? *o.run_id : timestamp_run_id();
  require_plain_name(ro.run_id, {"<command line>", 0, 0}, "--run-id");
  if (ro.run_id == "latest") throw InputError({"<command line>", 0, 0}, "--run-id", "'latest' names the link to the last run");
  ro.progress_bar = ::isatty(2);
  JobSpec j = load_job_spec(o.job, g.catalog_dir);
  check_job_files(j);
  warn_of_unreachable_lights(j);
  // Everything the run writes is in its folder and the cache (io/path_rules.h).
  require_folder_path(g.results_dir, {"<command line>", 0, 0}, "--results");
  contained_path(g.results_dir, run_dir(ro, j), {"<command line>", 0, 0}, "--results");
  require_folder_path(run_dir(ro, j), {"<command line>", 0, 0}, "--results");  // <results>/<job> a plain file: before any work
  if (!j.compare_to.empty() && j.compare_to != "previous")  // a named baseline must be there before any work
    baseline_run(g.results_dir, j.job, ro.run_id, j.compare_to, j.compare_to_where);
  for (const std::string& line : resolve_auto_resolutions(j, g.catalog_dir, g.cache_dir()))
    std::cerr << "resolution: auto: " << line << "\n";
  resolve_time_budgets(j, {run_dir(ro, j), g.catalog_dir, g.cache_dir(), true});
  const Plan p = make_plan(j, {g.catalog_dir, ro.shard_index, ro.shard_count});
  check_caps(estimate_job(j, p, ro.threads), ResourceCaps::from_environment(), {o.job, 0, 0}, "job");
  const std::string dir = run_dir(ro, j);
  const nlohmann::ordered_json info = {{"job_file", std::filesystem::absolute(o.job).string()},
                                       {"catalog", std::filesystem::absolute(g.catalog_dir).string()},
                                       {"results", std::filesystem::absolute(g.results_dir).string()},
                                       {"run_id", ro.run_id}};
  write_file_atomically(dir + "/run.json", info.dump(1) + "\n");
  const RunReport r = run_plan(j, p, ro);
  print_summary(p, r);  // first: a manifest that cannot be written still leaves the summary
  write_manifest(j, p, r, ro);
  if (ro.shard_count == 1) {
    compare_with_baseline(j, ro);
    record_history(j, ro);
  }
  const bool page_written = ro.shard_count > 1 || write_html_report_or_warn(dir, std::cerr);  // a shard: at merge
  const bool ok = r.ok() && page_written;
  if (ok && ro.shard_count == 1) point_latest(ro, j);
  return ok ? 0 : 1;
}

int merge(const JobOptions& o, const GlobalOptions&) {
  const std::string info_path = o.run_dir + "/run.json";
  const std::optional<JsonFile> info = JsonFile::read(info_path);
  if (!info) throw InputError({info_path, 0, 0}, "run.json", "not a run folder (no run.json)");
  RunOptions ro;
  ro.catalog_dir = info->string("catalog", "");
  // <results>/<job>/<run-id>, also when written with a trailing '/' or '.'.
  std::filesystem::path dir = std::filesystem::path(o.run_dir).lexically_normal();
  if (!dir.has_filename()) dir = dir.parent_path();
  ro.results_root = dir.parent_path().parent_path().string();
  if (ro.results_root.empty()) ro.results_root = ".";
  ro.run_id = dir.filename().string();
  require_plain_name(ro.run_id, {"<command line>", 0, 0}, "run_dir", "the run folder's name");
  if (o.threads < 0) throw InputError({"<command line>", 0, 0}, "--threads", "must be 0 (all cores) or more");
  ro.threads = o.threads;
  ro.progress_bar = ::isatty(2);
  JobSpec j = load_job_spec(info->string("job_file"), ro.catalog_dir);
  contained_path(ro.results_root, run_dir(ro, j), {"<command line>", 0, 0}, "run_dir");
  contained_path(ro.results_root, ro.results_root + "/cache", {"<command line>", 0, 0}, "run_dir");
  resolve_auto_resolutions(j, ro.catalog_dir, ro.results_root + "/cache");
  resolve_time_budgets(j, {o.run_dir, ro.catalog_dir, ro.results_root + "/cache", false});
  const Plan p = make_plan(j, {ro.catalog_dir, 0, 1});
  const RunReport r = merge_run(j, p, ro);
  print_summary(p, r);
  write_manifest(j, p, r, ro);
  compare_with_baseline(j, ro);
  record_history(j, ro);
  const bool page_written = write_html_report_or_warn(r.run_dir, std::cerr);
  const bool ok = r.ok() && page_written;
  if (ok) point_latest(ro, j);
  return ok ? 0 : 1;
}

}  // namespace

void add_job_commands(CLI::App& app, const std::shared_ptr<GlobalOptions>& global, int& exit_code) {
  auto o = std::make_shared<JobOptions>();
  CLI::App* v = app.add_subcommand("validate", "Check a job spec and every scene and material it names");
  v->add_option("job", o->job, "Job spec (jobs/*.yaml)")->required();
  v->callback([o, global] { validate(*o, *global); });

  CLI::App* p = app.add_subcommand("plan", "Print the artifacts a job needs and their dependencies");
  p->add_option("job", o->job, "Job spec")->required();
  p->add_option("--shard", o->shard, "I/N: the part of the tiles shard I of N renders");
  p->add_flag("--json", o->json, "Print {nodes, edges} as JSON");
  p->callback([o, global] { plan(*o, *global); });

  CLI::App* r = app.add_subcommand("run", "Run a job: tables, alias maps, renders, images and reports");
  r->add_option("job", o->job, "Job spec")->required();
  r->add_option("--threads", o->threads, "Worker threads (0: all cores)")->capture_default_str();
  r->add_option("--run-id", o->run_id, "Run folder name (default: a UTC timestamp); shards of one run share it");
  r->add_option("--shard", o->shard, "I/N: render a deterministic 1/N of the tiles (0 <= I < N)");
  r->callback([o, global, &exit_code] { exit_code = run(*o, *global); });

  CLI::App* m = app.add_subcommand("merge", "Assemble a sharded run's images from its finished tiles");
  m->add_option("run_dir", o->run_dir, "<results>/<job>/<run-id>")->required();
  m->add_option("--threads", o->threads, "Worker threads (0: all cores)")->capture_default_str();
  m->callback([o, global, &exit_code] { exit_code = merge(*o, *global); });
}

}  // namespace nefbm::cli
