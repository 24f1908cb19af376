#include "slurm.h"

#include <algorithm>
#include <ctime>
#include <filesystem>
#include <regex>
#include <set>

#include <nlohmann/json.hpp>

#include "auto_resolution.h"
#include "io/atomic_file.h"
#include "json_file.h"
#include "io/text_file.h"
#include "plan.h"
#include "tile_store.h"
#include "time_budget.h"
#include "util/error.h"

namespace nefbm {

namespace fs = std::filesystem;

std::string slurm_dir(const std::string& run_dir) { return run_dir + "/slurm"; }

std::string shell_quote(const std::string& word) {
  static const std::string plain = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-./=:,+@%";
  if (!word.empty() && word.find_first_not_of(plain) == std::string::npos) return word;
  std::string q = "'";
  for (char c : word) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

bool is_slurm_time(const std::string& t) {
  if (t == "UNLIMITED" || t == "INFINITE") return true;
  // [days-]fields: days-hours[:minutes[:seconds]], or minutes[:seconds] or
  // hours:minutes:seconds without days; each field digits.
  const size_t dash = t.find('-');
  const std::string days = dash == std::string::npos ? "" : t.substr(0, dash);
  const std::string rest = dash == std::string::npos ? t : t.substr(dash + 1);
  const auto digits = [](const std::string& f) { return !f.empty() && f.find_first_not_of("0123456789") == std::string::npos; };
  if (dash != std::string::npos && !digits(days)) return false;
  int fields = 0;
  for (size_t start = 0;; ++fields) {
    const size_t colon = std::min(rest.find(':', start), rest.size());
    if (!digits(rest.substr(start, colon - start))) return false;
    if (colon == rest.size()) break;
    start = colon + 1;
  }
  return fields <= 2;
}

bool is_slurm_memory(const std::string& m) {
  // digits, then at most one unit: K, M, G or T (sbatch's default unit is M)
  const size_t end = m.find_first_not_of("0123456789");
  if (end == 0 || m.empty()) return false;
  if (end == std::string::npos) return true;
  return end + 1 == m.size() && std::string("KMGTkmgt").find(m[end]) != std::string::npos;
}

namespace {

// An #SBATCH line's value: sbatch groups a double-quoted value, but has no
// escape for every character a shell has, so the few it cannot carry are refused.
std::string sbatch_value(const std::string& value, const std::string& option) {
  if (value.find_first_of("\"\\\n") != std::string::npos)
    throw InputError({"<command line>", 0, 0}, option,
                     "cannot go into an #SBATCH line (it holds \", \\ or a newline): '" + value + "'");
  return value.find_first_of(" \t'") == std::string::npos ? value : "\"" + value + "\"";
}

// The #SBATCH lines both scripts share: where the task runs and logs, and
// what the cluster should give it.
std::string common_directives(const SlurmSubmission& s, const std::string& log_name) {
  const std::string dir = slurm_dir(s.run_dir);
  std::string d = "#SBATCH --output=" + sbatch_value(dir + "/" + log_name, "--results") + "\n" +
                  "#SBATCH --open-mode=append\n"  // a requeued or resubmitted task adds to its log
                  "#SBATCH --requeue\n"           // a task on a failed node runs again, from its checkpoints
                  "#SBATCH --chdir=" + sbatch_value(dir, "--results") + "\n";
  if (!s.partition.empty()) d += "#SBATCH --partition=" + sbatch_value(s.partition, "--partition") + "\n";
  if (!s.time_limit.empty()) d += "#SBATCH --time=" + sbatch_value(s.time_limit, "--time") + "\n";
  if (s.cpus_per_task > 0) d += "#SBATCH --cpus-per-task=" + std::to_string(s.cpus_per_task) + "\n";
  if (!s.mem.empty()) d += "#SBATCH --mem=" + sbatch_value(s.mem, "--mem") + "\n";
  return d;
}

// The start of a task's log: which task, where, when and which attempt.
std::string start_line(const std::string& what) {
  return "echo \"nefbm " + what +
         ": Slurm job $SLURM_JOB_ID on $(hostname) at $(date -u +%FT%T.%3NZ), restart ${SLURM_RESTART_COUNT:-0}\"\n";
}

// nefbm with the global options, every path absolute. Threads: the CPUs
// Slurm gave the task, else (0) every core the task may use.
std::string nefbm_command(const SlurmSubmission& s, const std::string& rest) {
  return "exec " + shell_quote(s.nefbm_bin) + " --catalog " + shell_quote(s.catalog_dir) + " --results " +
         shell_quote(s.results_dir) + " " + rest + " --threads \"${SLURM_CPUS_PER_TASK:-0}\"\n";
}

}  // namespace

std::vector<ShardArray> split_shards(int shards, int max_array_size) {
  std::vector<ShardArray> arrays;
  for (int first = 0; first < shards; first += max_array_size)
    arrays.push_back({first, std::min(max_array_size, shards - first)});
  return arrays;
}

std::optional<long long> slurm_config_integer(const std::string& config, const std::string& key) {
  static const std::regex line(R"(^\s*(\w+)\s*=\s*(\d{1,15})\s*$)");
  size_t start = 0;
  while (start < config.size()) {
    const size_t end = std::min(config.find('\n', start), config.size());
    const std::string l = config.substr(start, end - start);
    std::smatch m;
    if (std::regex_match(l, m, line) && m[1].str() == key) return std::stoll(m[2].str());
    start = end + 1;
  }
  return std::nullopt;
}

std::string shard_array_script_name(const SlurmSubmission& s, size_t k) {
  return s.arrays.size() == 1 ? "shards.sbatch" : "shards-" + std::to_string(k) + ".sbatch";
}

std::string shard_array_script(const SlurmSubmission& s, size_t k) {
  const std::string n = std::to_string(s.shards);
  const ShardArray& a = s.arrays.at(k);
  const std::string range = "0-" + std::to_string(a.count - 1) +
                            (s.max_running > 0 ? "%" + std::to_string(std::min(s.max_running, a.count)) : "");
  const std::string dir = slurm_dir(s.run_dir);
  return "#!/bin/bash\n"
         "# nefbm job " + s.job + ", run " + s.run_id + ": array task T renders shard " + std::to_string(a.first) +
         " + T of " + n + "\n"
         "# (array " + std::to_string(k + 1) + " of " + std::to_string(s.arrays.size()) + ", shards " +
         std::to_string(a.first) + " to " + std::to_string(a.first + a.count - 1) + ").\n"
         "# Written by `nefbm submit`; submitting it again (or `nefbm submit` with the same\n"
         "# --run-id) resumes every shard from the tiles already in the shared cache.\n"
         "#SBATCH --job-name=" + sbatch_value("nefbm-" + s.job, "job") + "\n"
         "#SBATCH --array=" + range + "\n" +
         // Slurm's own words (a cancellation, a time limit) by array task; the shard's below.
         common_directives(s, "slurm-%A_%a.log") +
         "shard=$((" + std::to_string(a.first) + " + SLURM_ARRAY_TASK_ID))\n"
         "exec >>" + shell_quote(dir) + "/\"shard-$shard.log\" 2>&1\n" +
         start_line("shard $shard/" + n) +
         nefbm_command(s, "run " + shell_quote(s.job_file) + " --run-id " + shell_quote(s.run_id) +
                              " --shard \"$shard/" + n + "\"");
}

std::string merge_script(const SlurmSubmission& s) {
  return "#!/bin/bash\n"
         "# nefbm job " + s.job + ", run " + s.run_id + ": assembles the images from the tiles the\n"
         "# " + std::to_string(s.shards) + " shards left in the shared cache. Submitted with\n"
         "# --dependency=afterok:<every array job of the shards>; cancelled if a shard fails for good.\n"
         "#SBATCH --job-name=" + sbatch_value("nefbm-" + s.job + "-merge", "job") + "\n"
         "#SBATCH --kill-on-invalid-dep=yes\n" +
         common_directives(s, "merge.log") +
         start_line("merge") +
         nefbm_command(s, "merge " + shell_quote(s.run_dir));
}

void write_submit_record(const SlurmSubmission& s, const std::vector<std::string>& array_jobs,
                         const std::string& merge_job) {
  std::string array_job;  // as squeue -j takes several
  for (const std::string& id : array_jobs) array_job += (array_job.empty() ? "" : ",") + id;
  nlohmann::ordered_json arrays = nlohmann::ordered_json::array();
  for (const ShardArray& a : s.arrays) arrays.push_back({{"first", a.first}, {"count", a.count}});
  const std::time_t t = std::time(nullptr);
  char when[32];
  std::strftime(when, sizeof when, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  const nlohmann::ordered_json j = {
      {"job", s.job}, {"job_file", s.job_file}, {"catalog", s.catalog_dir}, {"results", s.results_dir},
      {"run_id", s.run_id}, {"run_dir", s.run_dir}, {"shards", s.shards}, {"nefbm", s.nefbm_bin},
      {"partition", s.partition}, {"time", s.time_limit}, {"cpus_per_task", s.cpus_per_task}, {"mem", s.mem},
      {"arrays", arrays}, {"max_running", s.max_running}, {"dry_run", array_jobs.empty()}, {"array_job", array_job},
      {"array_jobs", array_jobs}, {"merge_job", merge_job}, {"written", when}};
  write_file_atomically(slurm_dir(s.run_dir) + "/submit.json", j.dump(1) + "\n");
}

namespace {

std::optional<ManifestSummary> summarize_manifest(const std::string& run_dir, const std::string& name) {
  const std::optional<JsonFile> m = JsonFile::read(run_dir + "/" + name, kMaxDataFileBytes);  // a manifest lists every artifact
  if (!m) return std::nullopt;
  ManifestSummary s;
  s.file = name;
  s.ok = m->boolean("ok", false);
  if (!m->has("artifacts")) return s;
  const nlohmann::json& artifacts = m->array("artifacts");
  for (size_t i = 0; i < artifacts.size(); ++i) {
    const std::string at = "artifacts[" + std::to_string(i) + "].";
    const std::string status = m->string_in(artifacts[i], "status", at + "status", "");
    ++s.by_status[status];
    if (status == "failed")
      s.failed.push_back(m->string_in(artifacts[i], "label", at + "label", "") + ": " +
                         m->string_in(artifacts[i], "error", at + "error", ""));
  }
  return s;
}

std::string shard_manifest_name(int index, int count) {
  return count == 1 ? "manifest.json"
                    : "manifest.shard-" + std::to_string(index) + "-of-" + std::to_string(count) + ".json";
}

// N of the newest manifest.shard-I-of-N.json, 0 when there is none; a name
// whose N is past kMaxShards is refused.
int shard_count_of_manifests(const std::string& run_dir) {
  static const std::regex name(R"(manifest\.shard-\d+-of-(\d+)\.json)");
  int count = 0;
  fs::file_time_type newest{};
  for (const fs::directory_entry& e : fs::directory_iterator(run_dir)) {
    std::smatch m;
    const std::string f = e.path().filename().string();
    if (!std::regex_match(f, m, name)) continue;
    const std::string n = m[1].str();
    if (n.size() > 5 || std::stoi(n) < 1 || std::stoi(n) > kMaxShards)
      throw InputError({e.path().string(), 0, 0}, "shard count", "N must lie in [1, " + std::to_string(kMaxShards) + "]");
    if (count == 0 || e.last_write_time() > newest) {
      count = std::stoi(n);
      newest = e.last_write_time();
    }
  }
  return count;
}

}  // namespace

RunProgress run_progress(const std::string& run_dir_arg) {
  std::string run_dir = run_dir_arg;
  while (run_dir.size() > 1 && run_dir.back() == '/') run_dir.pop_back();
  RunProgress p;
  p.run_dir = run_dir;
  const std::optional<JsonFile> submitted = JsonFile::read(slurm_dir(run_dir) + "/submit.json");
  std::optional<JsonFile> info = JsonFile::read(run_dir + "/run.json");
  if (!info) info = submitted;  // submitted, no shard started yet
  if (!info)
    throw InputError({run_dir + "/run.json", 0, 0}, "run.json", "not a run folder (no run.json nor slurm/submit.json)");

  if (submitted) {
    p.shard_count = static_cast<int>(submitted->integer("shards", 1, kMaxShards));
    p.shard_count_from = "slurm/submit.json";
    p.array_job = submitted->string("array_job", "");
    p.merge_job = submitted->string("merge_job", "");
  } else if (const int n = shard_count_of_manifests(run_dir)) {
    p.shard_count = n;
    p.shard_count_from = "shard manifests";
  } else {
    p.shard_count_from = "default";
  }

  const std::string catalog = info->string("catalog", "");
  const std::string results_root = fs::path(run_dir).parent_path().parent_path().string();
  const std::string cache = results_root + "/cache";
  JobSpec j = load_job_spec(info->string("job_file"), catalog);
  resolve_auto_resolutions(j, catalog, cache);  // as the run planned it, or the keys differ
  resolve_time_budgets(j, {run_dir, catalog, cache, false});
  p.job = j.job;
  p.run_id = fs::path(run_dir).filename().string();

  // One plan of the whole run: its merges' tile groups, in order, are the
  // tiles the planner deals out to shards (the k-th goes to shard k mod N;
  // PlanOptions), so no shard is planned on its own. A tile group two merges
  // share is planned by each shard it falls to, once.
  const Plan plan = make_plan(j, {catalog, 0, 1});
  std::vector<char> done(plan.nodes.size(), 0);
  for (const Artifact& a : plan.nodes)
    if (a.kind() == ArtifactKind::tile) done[a.id] = fs::exists(tile_path(cache, a.key));
  std::vector<std::set<int>> shard_tiles(p.shard_count);
  int64_t k = 0;
  for (const Artifact& a : plan.nodes)
    if (a.kind() == ArtifactKind::merge)
      for (int tile : a.deps)
        if (plan.nodes[tile].kind() == ArtifactKind::tile) shard_tiles[k++ % p.shard_count].insert(tile);
  p.shards.resize(p.shard_count);
  for (int i = 0; i < p.shard_count; ++i) {
    ShardProgress& s = p.shards[i];
    s.index = i;
    s.tiles_planned = static_cast<int>(shard_tiles[i].size());
    for (int tile : shard_tiles[i]) s.tiles_done += done[tile];
    s.manifest = summarize_manifest(run_dir, shard_manifest_name(i, p.shard_count));
  }
  p.merged = summarize_manifest(run_dir, "manifest.json");
  return p;
}

}  // namespace nefbm
