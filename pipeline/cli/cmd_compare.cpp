// compare: two finished runs of a job, what changed beyond noise (pipeline/run_compare.h).

#include <iostream>

#include "commands.h"
#include "run_compare.h"

namespace nefbm::cli {

namespace {

struct CompareOptions {
  std::string run_a, run_b, out;
  bool json = false, fail_on_change = false;
};

int compare(const CompareOptions& o) {
  const FinishedRun a = read_finished_run(o.run_a), b = read_finished_run(o.run_b);
  const RunComparison c = compare_runs(a, b, o.out);
  std::cout << (o.json ? comparison_json(c).dump(1) + "\n" : comparison_text(c));
  return o.fail_on_change && c.changed() ? kExitChanged : 0;
}

}  // namespace

void add_compare_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<CompareOptions>();
  CLI::App* c = app.add_subcommand("compare", "What changed between two finished runs of a job, beyond noise");
  c->add_option("run_a", o->run_a, "The baseline: <results>/<job>/<run-id> (or .../latest)")->required();
  c->add_option("run_b", o->run_b, "The new run")->required();
  c->add_flag("--json", o->json, "Print the comparison as JSON");
  c->add_flag("--fail-on-change", o->fail_on_change, "Exit with status 3 when anything changed beyond noise");
  c->add_option("--out", o->out, "Folder for the z-score heat maps (created)");
  c->callback([o, &exit_code] { exit_code = compare(*o); });
}

}  // namespace nefbm::cli
