#pragma once
// Each subcommand of the nefbm CLI registers itself on the app; its body is a
// thin function over core/ and pipeline/.

#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include <CLI/CLI.hpp>

#include "io/atomic_file.h"
#include "io/path_rules.h"
#include "model/material.h"
#include "slurm.h"  // kMaxShards
#include "tables/resolution.h"

namespace nefbm::cli {

// A program nefbm runs for the user (sbatch) that is missing or fails: said
// with the program's own words, exit status 1, and not an internal error.
struct ExternalCommandError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct GlobalOptions {
  std::string catalog_dir;
  std::string results_dir = "results";  // caches live in <results>/cache
  // <results>/cache, for every command that reads or writes the cache: refused
  // (InputError: exit status 2, naming both resolved paths) when `..` or a
  // link named cache leads it out of the results root (io/path_rules.h).
  // Writes below the root are confined from here on (io/atomic_file.h).
  std::string cache_dir() const {
    const std::string dir = results_dir + "/cache";
    require_folder_path(results_dir, {"<command line>", 0, 0}, "--results");
    contained_path(results_dir, dir, {"<command line>", 0, 0}, "--results");
    require_folder_path(dir, {"<command line>", 0, 0}, "--results");
    confine_writes_to(results_dir);
    return dir;
  }
};

// Every number option of app and its subcommands reads decimal text as a job
// spec does (CLI11 alone reads 010 as 8, 0x10 as 16 and 0x1p4 as 16.0); call
// once all are added.
void require_decimal_numbers(CLI::App& app);

// A run's default id: the UTC time, YYYYMMDD-HHMMSS.
std::string timestamp_run_id();

// --resolution MxNxR, refused with exit status 2 when malformed.
Resolution parse_resolution_option(const std::string& text, const std::string& option);
// --channel R|G|B for commands that need a channel (not a wavelength).
const Channel& channel_option(const std::string& name);

// The spectral selection shared by eval and energy: exactly one of
// --wavelength UM and --channel R|G|B.
struct SpectralOption {
  std::optional<double> wavelength_um;
  std::string channel;

  void add_to(CLI::App& cmd);
  // The reference weights for this material; an InputError for a bad value.
  ReferenceWeights weights(const Material& m) const;
};

void add_materials_command(CLI::App& app, const std::shared_ptr<GlobalOptions>& global);
void add_eval_command(CLI::App& app, const std::shared_ptr<GlobalOptions>& global);
void add_energy_command(CLI::App& app, const std::shared_ptr<GlobalOptions>& global);
void add_tabulate_command(CLI::App& app, const std::shared_ptr<GlobalOptions>& global);
void add_sweep_command(CLI::App& app, const std::shared_ptr<GlobalOptions>& global);
void add_render_command(CLI::App& app, const std::shared_ptr<GlobalOptions>& global);
// validate, plan, run, merge; run and merge set exit_code (1 when an artifact failed).
void add_job_commands(CLI::App& app, const std::shared_ptr<GlobalOptions>& global, int& exit_code);
// submit: a job as a Slurm job array of shards and a merge (pipeline/slurm.h).
void add_submit_command(CLI::App& app, const std::shared_ptr<GlobalOptions>& global);
// status: a run's per-shard progress.
void add_status_command(CLI::App& app);
// fit: a material file from measured BRDF rows.
void add_fit_command(CLI::App& app);
// compare RUN_A RUN_B: sets exit_code to kExitChanged with --fail-on-change when something changed.
inline constexpr int kExitChanged = 3;
void add_compare_command(CLI::App& app, int& exit_code);

}  // namespace nefbm::cli
