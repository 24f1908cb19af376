#pragma once
// time_budget_s: a scene given a time budget instead of spp gets the spp a
// short calibration render says fits the budget on this machine. The choice
// is made once per run and stored in the run folder (budget/<scene>.spp)
// with a hash of the files it was made for; every shard, resume and merge of
// that run reads the same value, so the run stays bit-identical across
// threads, tiles and shards. A choice made for other file contents is not
// this run's. (A new run, on a faster machine say, may choose more samples:
// that is what a budget means.)

#include <string>

#include "job_spec.h"

namespace nefbm {

struct BudgetOptions {
  std::string run_dir;      // where the choices are stored
  std::string catalog_dir;
  std::string cache_dir;
  bool calibrate = true;    // false: only read stored choices, 1 spp where none (plan, validate)
};

// Sets spp of every scene with a time budget.
void resolve_time_budgets(JobSpec& job, const BudgetOptions& o);

}  // namespace nefbm
