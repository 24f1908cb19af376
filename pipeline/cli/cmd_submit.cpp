// submit: one job as a Slurm job array of shards and a merge that waits for them.

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <iostream>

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
  int shards = 0, cpus_per_task = 0;
  bool dry_run = false;
};

std::string absolute_path(const std::string& path) { return fs::absolute(path).lexically_normal().string(); }

// Runs `sbatch --parsable ARGS` and returns the job id it prints ("ID" or "ID;cluster").
std::string sbatch(const std::string& args) {
  const std::string cmd = "sbatch --parsable " + args;
  FILE* out = ::popen(cmd.c_str(), "r");
  if (!out) throw ExternalCommandError("cannot run " + cmd);
  std::string text;
  char buf[256];
  while (std::fgets(buf, sizeof buf, out)) text += buf;
  const int raw = ::pclose(out);
  const int status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  if (status == 127) throw ExternalCommandError("sbatch not found: run nefbm submit where Slurm's commands are on PATH");
  const std::string id = text.substr(0, text.find_first_of(";\n"));
  if (status != 0 || id.empty() || id.find_first_not_of("0123456789") != std::string::npos)
    throw ExternalCommandError(cmd + " failed (exit " + std::to_string(status) + "): " + text);
  return id;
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

  confine_writes_to(s.results_dir);  // the scripts and submit.json: no link out (io/atomic_file.h)
  const std::string dir = slurm_dir(s.run_dir);
  const std::string shards_script = dir + "/shards.sbatch", merge_sbatch = dir + "/merge.sbatch";
  write_file_atomically(shards_script, shard_array_script(s));
  write_file_atomically(merge_sbatch, merge_script(s));
  if (o.dry_run) {
    write_submit_record(s, "", "");
    std::cout << "wrote " << shards_script << "\nwrote " << merge_sbatch << "\nwrote " << dir << "/submit.json\n"
              << "would run: sbatch --parsable " << shell_quote(shards_script) << "\n"
              << "would run: sbatch --parsable --dependency=afterok:<array job id> " << shell_quote(merge_sbatch) << "\n";
    return;
  }
  const std::string array_job = sbatch(shell_quote(shards_script));
  write_submit_record(s, array_job, "");
  std::string merge_job;
  try {
    merge_job = sbatch("--dependency=afterok:" + array_job + " " + shell_quote(merge_sbatch));
  } catch (const ExternalCommandError& e) {
    throw ExternalCommandError(std::string(e.what()) + "; the shards are queued as array job " + array_job +
                             ": merge by hand once they finish (nefbm merge " + s.run_dir + ") or scancel " + array_job);
  }
  write_submit_record(s, array_job, merge_job);
  std::cout << "array job " << array_job << ": " << s.shards << " shards, logs " << dir << "/shard-<I>.log\n"
            << "merge job " << merge_job << ": after array job " << array_job << " succeeds, log " << dir << "/merge.log\n"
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
  c->add_flag("--dry-run", o->dry_run, "Write the scripts and print the sbatch commands, submit nothing");
  c->callback([o, global] { submit(*o, *global); });
}

}  // namespace nefbm::cli
