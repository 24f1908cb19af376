// nefbm: batch renderer for measured-material catalogs (NEF Beard-Maxwell).
// Exit status: 0 success, 2 bad input (message names file, field and line),
// 1 a file that cannot be written (message names it and the reason) or an
// internal error, 3 `compare --fail-on-change` found a change.

#include <csignal>
#include <iostream>
#include <new>
#include <string>
#include <vector>

#include "build_identity.h"
#include "catalog.h"
#include "commands.h"
#include "io/atomic_file.h"
#include "util/error.h"

int main(int argc, char** argv) {
  using namespace nefbm;
  // A file size limit (ulimit -f) must fail the write (EFBIG, reported with
  // the file's name like a full disk), not kill the process mid-file.
  std::signal(SIGXFSZ, SIG_IGN);
  CLI::App app{"nefbm: NEF Beard-Maxwell BRDF tables and batch renders", "nefbm"};
  app.require_subcommand(1);
  // The identity every run's manifest records, so a run can be traced to its build.
  app.set_version_flag("--version", "nefbm " + std::string(build_version()) + " (build " + std::string(build_identity()) + ")",
                       "Print the version and the build's identity, and exit");
  // --catalog and --results are read after the subcommand too (run JOB
  // --results DIR): an option a subcommand does not know falls through to the
  // app's. Subcommands inherit this when they are added.
  app.fallthrough();
  auto global = std::make_shared<cli::GlobalOptions>();
  global->catalog_dir = default_catalog_dir();
  // An empty folder name would read as the current folder or the root's.
  const auto not_empty = [](const std::string& v) { return v.empty() ? std::string("must not be empty") : std::string(); };
  app.add_option("--catalog", global->catalog_dir, "Material catalog folder")
      ->envname("NEFBM_CATALOG")
      ->check(not_empty)
      ->capture_default_str();
  app.add_option("--results", global->results_dir, "Results root (caches under <results>/cache)")
      ->envname("NEFBM_RESULTS")
      ->check(not_empty)
      ->capture_default_str();
  cli::add_materials_command(app, global);
  cli::add_eval_command(app, global);
  cli::add_energy_command(app, global);
  cli::add_tabulate_command(app, global);
  cli::add_sweep_command(app, global);
  cli::add_render_command(app, global);
  int exit_code = 0;
  cli::add_job_commands(app, global, exit_code);
  cli::add_submit_command(app, global);
  cli::add_status_command(app);
  cli::add_fit_command(app);
  cli::add_compare_command(app, exit_code);
  cli::require_decimal_numbers(app);
  // CLI11's own refusals (a missing or malformed option) in the form of the
  // others: the command line as the place, then what is wrong.
  app.failure_message([](const CLI::App*, const CLI::Error& e) {
    return "nefbm: <command line>: " + std::string(e.what()) + "\nRun with --help for more information.\n";
  });
  try {
    app.parse(argc, argv);
    return exit_code;
  } catch (const CLI::Success& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // A word where the subcommand goes that names none: CLI11 keeps it aside
    // and says only that a subcommand is required.
    if (const std::vector<std::string> words = app.remaining();
        app.get_subcommands().empty() && !words.empty() && words.front().rfind('-', 0) != 0) {
      std::cerr << "nefbm: <command line>: unknown subcommand '" << words.front()
                << "'\nRun with --help for the list of subcommands.\n";
      return 2;
    }
    app.exit(e);
    return 2;
  } catch (const InputError& e) {
    std::cerr << "nefbm: " << e.what() << "\n";
    return 2;
  } catch (const WriteError& e) {  // the results folder is full, read-only, ...: no internal error
    std::cerr << "nefbm: " << e.what() << "\n";
    return 1;
  } catch (const cli::ExternalCommandError& e) {  // sbatch refused the job, or is not there
    std::cerr << "nefbm: " << e.what() << "\n";
    return 1;
  } catch (const std::bad_alloc&) {  // a request past the machine's memory, the caps raised: no internal error
    std::cerr << "nefbm: out of memory: the request needs more than this machine can allocate (raise "
                 "NEFBM_MAX_MEMORY_GB only as far as the machine's memory goes)\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "nefbm: internal error: " << e.what() << "\n";
    return 1;
  }
}
