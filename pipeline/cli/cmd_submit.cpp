// submit: one job as a Slurm job array of shards and a merge that waits for them.

#include <pwd.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <vector>

#include "commands.h"
#include "io/atomic_file.h"
#include "io/path_rules.h"
#include "job_check.h"
#include "slurm.h"
#include "util/error.h"

namespace nefbm::cli {

namespace {

namespace fs = std::filesystem;

struct SubmitOptions {
  std::string job, run_id, partition, time_limit, mem;
  int shards = 0, cpus_per_task = 0, max_running = 0;
  bool dry_run = false;
};

std::string absolute_path(const std::string& path) { return fs::absolute(path).lexically_normal().string(); }

struct Output {
  int status = -1;  // 127: not found
  std::string text;
};

// Runs a shell command line and returns its exit status and standard output.
Output output_of(const std::string& cmd) {
  FILE* out = ::popen(cmd.c_str(), "r");
  if (!out) throw ExternalCommandError("cannot run " + cmd);
  Output o;
  char buf[256];
  while (std::fgets(buf, sizeof buf, out)) o.text += buf;
  const int raw = ::pclose(out);
  o.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return o;
}

// Runs `sbatch --parsable ARGS` and returns the job id it prints ("ID" or "ID;cluster").
std::string sbatch(const std::string& args) {
  const std::string cmd = "sbatch --parsable " + args;
  const Output out = output_of(cmd);
  if (out.status == 127) throw ExternalCommandError("sbatch not found: run nefbm submit where Slurm's commands are on PATH");
  const std::string id = out.text.substr(0, out.text.find_first_of(";\n"));
  if (out.status != 0 || id.empty() || id.find_first_not_of("0123456789") != std::string::npos)
    throw ExternalCommandError(cmd + " failed (exit " + std::to_string(out.status) + "): " + out.text);
  return id;
}

// The cluster's limits on one submission, where it says them.
struct ClusterLimits {
  int max_array_size = 1001;  // Slurm's default: array indices 0 to 1000
  std::string array_size_from = "Slurm's default; scontrol show config did not say";
  long long max_submit_jobs = 0;  // MaxSubmitJobs of the user's association or MaxSubmitJobsPerUser of its QOS; 0: none
  long long queued = 0;           // the user's jobs queued now, each array task one
};

// Each non-empty line of `text` that is a plain integer.
std::vector<long long> integer_lines(const std::string& text) {
  std::vector<long long> v;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);)
    if (!l.empty() && l.size() < 16 && l.find_first_not_of("0123456789") == std::string::npos) v.push_back(std::stoll(l));
  return v;
}

ClusterLimits cluster_limits() {
  ClusterLimits c;
  const Output config = output_of("scontrol show config 2>/dev/null");
  if (config.status == 0)
    if (const auto m = slurm_config_integer(config.text, "MaxArraySize")) {
      if (*m < 1) throw InputError({"<command line>", 0, 0}, "--shards", "the cluster disables job arrays (MaxArraySize = " + std::to_string(*m) + ")");
      c.max_array_size = static_cast<int>(std::min<long long>(*m, kMaxShards));
      c.array_size_from = "scontrol show config";
    }
  // Submit limits live in the accounting database; a cluster without one has none.
  const std::string user = shell_quote(::getpwuid(::geteuid()) ? ::getpwuid(::geteuid())->pw_name : "");
  const Output assoc = output_of("sacctmgr -nP show assoc where user=" + user + " format=MaxSubmitJobs 2>/dev/null");
  const Output qos = output_of("sacctmgr -nP show assoc where user=" + user + " format=DefaultQOS 2>/dev/null");
  std::vector<long long> limits = assoc.status == 0 ? integer_lines(assoc.text) : std::vector<long long>{};
  if (qos.status == 0) {
    std::istringstream in(qos.text);
    for (std::string name; std::getline(in, name);) {
      if (name.empty()) name = "normal";
      const Output q = output_of("sacctmgr -nP show qos where name=" + shell_quote(name) + " format=MaxSubmitJobsPerUser 2>/dev/null");
      if (q.status == 0)
        for (long long l : integer_lines(q.text)) limits.push_back(l);
    }
  }
  for (long long l : limits)
    if (l > 0 && (c.max_submit_jobs == 0 || l < c.max_submit_jobs)) c.max_submit_jobs = l;
  if (c.max_submit_jobs > 0) {
    const Output q = output_of("squeue -h -r -u " + user + " -o %i 2>/dev/null");
    if (q.status == 0) c.queued = static_cast<long long>(std::count(q.text.begin(), q.text.end(), '\n'));
  }
  return c;
}

void submit(const SubmitOptions& o, const GlobalOptions& g) {
  const FileLocation cli{"<command line>", 0, 0};
  if (o.shards < 1 || o.shards > kMaxShards)
    throw InputError(cli, "--shards", "must lie in [1, " + std::to_string(kMaxShards) + "]");
  if (o.cpus_per_task < 0) throw InputError(cli, "--cpus-per-task", "must be 0 (the cluster's default) or more");
  SlurmSubmission s;
  s.run_id = o.run_id.empty() ? timestamp_run_id() : o.run_id;
  require_plain_name(s.run_id, cli, "--run-id");
  if (s.run_id == "latest") throw InputError(cli, "--run-id", "'latest' names the link to the last run");

  // The checks `nefbm validate` makes, so a bad job is refused before anything is queued.
  const CheckedJob checked = check_job(o.job, g.catalog_dir, o.cpus_per_task);
  const JobSpec& j = checked.job;
  const Plan& plan = checked.plan;
  int tile_groups = 0;
  for (const Artifact& a : plan.nodes) tile_groups += a.kind() == ArtifactKind::tile;
  if (o.shards > tile_groups)
    std::cerr << "nefbm: note: " << o.shards << " shards for " << tile_groups << " tile groups: "
              << o.shards - tile_groups << " shards will render nothing\n";

  s.nefbm_bin = fs::read_symlink("/proc/self/exe").string();
  s.catalog_dir = absolute_path(g.catalog_dir);
  s.results_dir = absolute_path(g.results_dir);
  s.job_file = absolute_path(o.job);
  s.job = j.job;
  s.run_dir = s.results_dir + "/" + j.job + "/" + s.run_id;
  s.shards = o.shards;
  s.partition = o.partition;
  if (!o.time_limit.empty() && !is_slurm_time(o.time_limit))
    throw InputError(cli, "--time",
                     "expected a Slurm time limit (minutes, minutes:seconds, hours:minutes:seconds, days-hours, "
                     "days-hours:minutes, days-hours:minutes:seconds or UNLIMITED); got '" + o.time_limit + "'");
  s.time_limit = o.time_limit;
  if (!o.mem.empty() && !is_slurm_memory(o.mem))
    throw InputError(cli, "--mem", "expected a memory size as sbatch --mem takes it (digits with an optional unit K, M, "
                                   "G or T, e.g. 8G); got '" + o.mem + "'");
  s.mem = o.mem;
  s.cpus_per_task = o.cpus_per_task;

  if (o.max_running < 0) throw InputError(cli, "--max-running", "must be 0 (no limit) or more");
  s.max_running = o.max_running;
  const ClusterLimits limits = cluster_limits();
  s.arrays = split_shards(s.shards, limits.max_array_size);
  if (limits.max_submit_jobs > 0 && limits.queued + s.shards + 1 > limits.max_submit_jobs)
    throw InputError(cli, "--shards",
                     std::to_string(s.shards) + " shards and a merge are " + std::to_string(s.shards + 1) +
                         " jobs; the cluster takes at most " + std::to_string(limits.max_submit_jobs) +
                         " of this user's at once (MaxSubmitJobs, sacctmgr) and " + std::to_string(limits.queued) +
                         " are queued: use at most " + std::to_string(std::max(0LL, limits.max_submit_jobs - limits.queued - 1)) +
                         " shards, or wait");

  confine_writes_to(s.results_dir);  // the scripts and submit.json: no link out (io/atomic_file.h)
  const std::string dir = slurm_dir(s.run_dir);
  std::vector<std::string> scripts;
  for (size_t k = 0; k < s.arrays.size(); ++k) {
    scripts.push_back(dir + "/" + shard_array_script_name(s, k));
    write_file_atomically(scripts.back(), shard_array_script(s, k));
  }
  const std::string merge_sbatch = dir + "/merge.sbatch";
  write_file_atomically(merge_sbatch, merge_script(s));
  // Under --max-running an array starts once the one before it has ended (afterany: a failed shard does not hold back the rest).
  const auto after_previous = [&](size_t k, const std::string& previous) {
    return s.max_running > 0 && k > 0 ? "--dependency=afterany:" + previous + " " : std::string();
  };
  if (o.dry_run) {
    write_submit_record(s, {}, "");
    for (const std::string& f : scripts) std::cout << "wrote " << f << "\n";
    std::cout << "wrote " << merge_sbatch << "\nwrote " << dir << "/submit.json\n";
    if (s.arrays.size() > 1)
      std::cout << s.shards << " shards in " << s.arrays.size() << " arrays of at most " << limits.max_array_size
                << " (MaxArraySize, " << limits.array_size_from << ")\n";
    std::string all;
    for (size_t k = 0; k < scripts.size(); ++k) {
      std::cout << "would run: sbatch --parsable " << after_previous(k, "<array job " + std::to_string(k - 1) + " id>")
                << shell_quote(scripts[k]) << "\n";
      all += (k ? ":" : "") + std::string("<array job ") + std::to_string(k) + " id>";
    }
    std::cout << "would run: sbatch --parsable --dependency=afterok:" << (s.arrays.size() == 1 ? "<array job id>" : all)
              << " " << shell_quote(merge_sbatch) << "\n";
    return;
  }
  std::vector<std::string> array_jobs;
  std::string merge_job;
  try {
    for (size_t k = 0; k < scripts.size(); ++k) {
      array_jobs.push_back(sbatch(after_previous(k, k ? array_jobs[k - 1] : "") + shell_quote(scripts[k])));
      write_submit_record(s, array_jobs, "");
    }
    std::string after;
    for (const std::string& id : array_jobs) after += ":" + id;
    merge_job = sbatch("--dependency=afterok" + after + " " + shell_quote(merge_sbatch));
  } catch (const ExternalCommandError& e) {
    if (array_jobs.empty()) throw;
    std::string ids;
    for (const std::string& id : array_jobs) ids += " " + id;
    throw ExternalCommandError(std::string(e.what()) + "; shards are queued as array job(s)" + ids +
                               ": submit again with the same --run-id once the cause is fixed, or scancel" + ids);
  }
  write_submit_record(s, array_jobs, merge_job);
  std::string ids;
  for (size_t k = 0; k < array_jobs.size(); ++k) {
    const ShardArray& a = s.arrays[k];
    std::cout << "array job " << array_jobs[k] << ": " << a.count << " shards (" << a.first << " to " << a.first + a.count - 1
              << " of " << s.shards << "), logs " << dir << "/shard-<I>.log\n";
    ids += (k ? ", " : "") + array_jobs[k];
  }
  std::cout << "merge job " << merge_job << ": after array job" << (array_jobs.size() > 1 ? "s " : " ") << ids
            << " succeed" << (array_jobs.size() > 1 ? "" : "s") << ", log " << dir << "/merge.log\n"
            << "progress: nefbm status " << shell_quote(s.run_dir) << "\n";
}

}  // namespace

void add_submit_command(CLI::App& app, const std::shared_ptr<GlobalOptions>& global) {
  auto o = std::make_shared<SubmitOptions>();
  CLI::App* c = app.add_subcommand("submit", "Run a job on a Slurm cluster: an array of shards, then a merge");
  c->add_option("job", o->job, "Job spec")->required();
  c->add_option("--shards", o->shards, "N: array tasks, task I renders shard I/N")->required();
  c->add_option("--run-id", o->run_id, "Run folder name (default: a UTC timestamp); the same id resumes a run");
  c->add_option("--partition", o->partition, "Slurm partition (default: the cluster's)");
  c->add_option("--time", o->time_limit, "Time limit of each task, as sbatch --time takes it (e.g. 2:00:00)");
  c->add_option("--cpus-per-task", o->cpus_per_task, "CPUs of each task, and its render threads (default: the cluster's)");
  c->add_option("--mem", o->mem, "Memory of each task, as sbatch --mem takes it (e.g. 8G)");
  c->add_option("--max-running", o->max_running, "K: at most K shards run at once (Slurm's %K; 0: no limit)");
  c->add_flag("--dry-run", o->dry_run, "Write the scripts and print the sbatch commands, submit nothing");
  c->callback([o, global] { submit(*o, *global); });
}

}  // namespace nefbm::cli
