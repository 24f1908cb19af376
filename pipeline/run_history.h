#pragma once
// Per job, one row a finished run: <results>/<job>/history.json (the record)
// and history.csv beside it (the same rows for a spreadsheet), both rewritten
// atomically after each run or merge; report.html plots them.

#include <optional>
#include <string>
#include <vector>

namespace nefbm {

struct HistoryRow {
  std::string run_id;
  std::string date;     // "YYYY-MM-DD HH:MM:SS UTC", when the row was written
  double seconds = 0;   // the run's, from its manifest
  double samples = 0;   // over its renders
  int images = 0;
  bool ok = false;
  // Against its baseline (compare_to): images and material figures that
  // changed; nullopt without a comparison.
  std::optional<int> changes;
  std::string baseline;
};

// The rows of <job_dir>/history.json, oldest first; none when it is missing.
// A malformed file is an InputError naming it.
std::vector<HistoryRow> read_run_history(const std::string& job_dir);

// Adds (or, for a run id already there, replaces) the row of the finished run
// in <job_dir>/<run_id>, read from its manifest.json and compare/comparison.json.
void record_run_history(const std::string& job_dir, const std::string& run_id);

}  // namespace nefbm
