#pragma once
// Runs a plan as a TBB flow graph: a node an artifact, whose body is its
// kind's (artifact_bodies.h), an edge a dependency, concurrency bounded by the
// thread count. A node whose work throws fails its own branch (its dependents
// are skipped) and the rest of the graph finishes; one that cannot write its
// output (WriteError: the results folder is full,
// read-only, ...) stops the run instead: no artifact starts after it.
// Finished work is in the content-addressed cache, so a rerun or a resumed run
// recomputes nothing that is already there.

#include <string>
#include <vector>

#include "artifact_bodies.h"
#include "plan.h"

namespace nefbm {

struct RunOptions {
  std::string results_root = "results";
  std::string run_id;       // the folder under <results>/<job>/
  std::string catalog_dir;
  int threads = 0;          // 0: all cores
  bool progress_bar = false;  // a bar on a terminal, plain lines otherwise
  int shard_index = 0, shard_count = 1;
};

struct RunReport {
  std::string run_dir;
  std::vector<ArtifactRecord> records;  // by artifact id
  double seconds = 0.0;
  bool ok() const;
};

RunReport run_plan(const JobSpec& job, const Plan& plan, const RunOptions& o);
// Only assembles images from tiles already in the cache (after sharded runs);
// a missing tile fails its image.
RunReport merge_run(const JobSpec& job, const Plan& plan, const RunOptions& o);

// The run folder of a job: <results>/<job>/<run-id>.
std::string run_dir(const RunOptions& o, const JobSpec& job);

// manifest.json (or manifest.shard-I-of-N.json for a shard): every artifact
// with its key, inputs, seconds, status and output paths, and what a
// comparison of two runs reads (run_inputs.h).
void write_manifest(const JobSpec& job, const Plan& plan, const RunReport& r, const RunOptions& o);

// Points <results>/<job>/latest at this run. Called only for a run (unsharded,
// or a merge) that finished without failures and wrote its manifest and page:
// a failed night must not hide the last good pictures.
void point_latest(const RunOptions& o, const JobSpec& job);

}  // namespace nefbm
