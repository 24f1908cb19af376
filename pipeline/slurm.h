#pragma once
// One job across many machines as a Slurm job array: the sbatch scripts
// `nefbm submit` writes (an array task a shard, then a merge that waits for
// every task to succeed), its record of the submission, and the per-shard
// progress `nefbm status` reads back from the run folder and the shared cache.
// Everything lives in <run>/slurm/ (see jobs/CLUSTER.md).

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace nefbm {

// At most this many shards a run (--shard I/N, submit --shards N); more than a
// run has tile groups leaves some of them with nothing to render.
inline constexpr int kMaxShards = 1 << 16;

// One array of a run's shards: its task T renders shard first + T. Slurm
// takes array indices below MaxArraySize only, so a run of more shards is
// several arrays.
struct ShardArray {
  int first = 0, count = 0;
};

// Shards 0..shards-1 as consecutive arrays of at most max_array_size tasks.
std::vector<ShardArray> split_shards(int shards, int max_array_size);

// `KEY = VALUE` of `scontrol show config` as an integer: std::nullopt when
// the key is absent or its value is not a plain integer.
std::optional<long long> slurm_config_integer(const std::string& scontrol_config, const std::string& key);

// What the scripts run. Every path is absolute: the tasks start on other
// machines, in another folder.
struct SlurmSubmission {
  std::string nefbm_bin, catalog_dir, results_dir, job_file;
  std::string job, run_id, run_dir;  // run_dir: <results>/<job>/<run-id>
  int shards = 1;
  // Empty or 0: the cluster's default.
  std::string partition, time_limit, mem;
  int cpus_per_task = 0;
  std::vector<ShardArray> arrays;  // split_shards(shards, the cluster's MaxArraySize)
  // At most this many of the run's shards at once (0: no limit): each array
  // runs at most K tasks at once (Slurm's %K) and starts once the one before
  // it has ended.
  int max_running = 0;
};

// Whether `t` is a time limit sbatch --time takes: minutes, minutes:seconds,
// hours:minutes:seconds, days-hours, days-hours:minutes,
// days-hours:minutes:seconds, UNLIMITED or INFINITE.
bool is_slurm_time(const std::string& t);
// A memory size as sbatch --mem takes it: digits with an optional K, M, G or T.
bool is_slurm_memory(const std::string& m);

// <run>/slurm: the scripts, submit.json and the tasks' logs.
std::string slurm_dir(const std::string& run_dir);
// Array k's script: task T runs `nefbm run JOB --run-id ID --shard I/N` for
// I = arrays[k].first + T, its output in <run>/slurm/shard-<I>.log.
std::string shard_array_script(const SlurmSubmission& s, size_t k);
// Its file name in slurm_dir: shards.sbatch for a run of one array, else shards-<k>.sbatch.
std::string shard_array_script_name(const SlurmSubmission& s, size_t k);
// `nefbm merge RUN_DIR`, submitted with --dependency=afterok:<every array job>.
std::string merge_script(const SlurmSubmission& s);
// slurm/submit.json: the submission and its job ids (none for a dry run).
void write_submit_record(const SlurmSubmission& s, const std::vector<std::string>& array_jobs,
                         const std::string& merge_job);

// A word for a POSIX shell, single-quoted where it needs to be.
std::string shell_quote(const std::string& word);

// A manifest's artifacts counted by status, and the failed ones.
struct ManifestSummary {
  std::string file;
  bool ok = false;
  std::map<std::string, int> by_status;  // done, cached, failed, skipped
  std::vector<std::string> failed;       // "label: error"
};

struct ShardProgress {
  int index = 0;
  int tiles_done = 0;     // tile groups whose checkpoint is in the cache
  int tiles_planned = 0;  // tile groups the shard renders
  std::optional<ManifestSummary> manifest;  // once the shard has finished (or failed)
};

struct RunProgress {
  std::string run_dir, job, run_id;
  int shard_count = 1;
  std::string shard_count_from;  // "slurm/submit.json", "shard manifests" or "default"
  std::string array_job, merge_job;  // from slurm/submit.json (array jobs joined by ','); "" when not submitted
  std::vector<ShardProgress> shards;
  std::optional<ManifestSummary> merged;  // manifest.json
};

// Plans the run's job (as `nefbm merge` does from run.json, or from
// slurm/submit.json before any shard has started), deals its tile groups out
// to the shards as the planner does and looks up each tile checkpoint once.
// An InputError when run_dir is not a run folder or a file in it is damaged
// (a field of the wrong type, N past kMaxShards).
RunProgress run_progress(const std::string& run_dir);

}  // namespace nefbm
