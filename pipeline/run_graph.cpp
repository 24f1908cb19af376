#include "run_graph.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <mutex>

#include <nlohmann/json.hpp>
#include <tbb/flow_graph.h>
#include <tbb/global_control.h>

#include "io/atomic_file.h"
#include "io/checked_file.h"
#include "run_inputs.h"
#include "tile_store.h"
#include "util/overloaded.h"

namespace nefbm {

bool RunReport::ok() const {
  return std::all_of(records.begin(), records.end(), [](const ArtifactRecord& r) {
    return r.status == ArtifactStatus::done || r.status == ArtifactStatus::cached;
  });
}

std::string run_dir(const RunOptions& o, const JobSpec& job) { return o.results_root + "/" + job.job + "/" + o.run_id; }

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Progress on stderr: a bar on a terminal, otherwise a line for each artifact
// that is not a tile and one for every tenth of the tiles.
class Progress {
 public:
  Progress(const Plan& plan, bool bar) : bar_(bar), total_(static_cast<int>(plan.nodes.size())) {
    for (const Artifact& a : plan.nodes) tiles_ += a.kind() == ArtifactKind::tile;
  }
  void finished(const Artifact& a, const ArtifactRecord& r) {
    std::lock_guard<std::mutex> lock(mutex_);
    ++done_;
    const bool tile = a.kind() == ArtifactKind::tile;
    if (tile) ++tiles_done_;
    if (bar_) {
      const int width = 40, filled = total_ > 0 ? width * done_ / total_ : width;
      std::cerr << "\r[" << std::string(filled, '#') << std::string(width - filled, '.') << "] " << done_ << "/" << total_
                << (done_ == total_ ? "\n" : "") << std::flush;
      return;
    }
    const bool tile_milestone = tile && (tiles_done_ == tiles_ || tiles_done_ % std::max(1, tiles_ / 10) == 0);
    if (tile && !tile_milestone && r.status != ArtifactStatus::failed) return;
    char buf[64];
    std::snprintf(buf, sizeof buf, " (%.2f s)", r.seconds);
    std::cerr << "[" << done_ << "/" << total_ << "] "
              << (tile && r.status != ArtifactStatus::failed
                      ? "tiles " + std::to_string(tiles_done_) + "/" + std::to_string(tiles_)
                      : a.label)
              << ": " << status_name(r.status) << buf << (r.error.empty() ? "" : ": " + r.error) << "\n";
  }
  // After the graph's wait: every body ended in finished(), under mutex_, so
  // taking it here orders all their work before what the caller does next in
  // a way the thread sanitizer sees (oneTBB's own join it does not,
  // tests/sanitizers/tsan.supp).
  void joined() { std::lock_guard<std::mutex> lock(mutex_); }

 private:
  std::mutex mutex_;
  bool bar_;
  int total_, tiles_ = 0, done_ = 0, tiles_done_ = 0;
};

// The run's records, its progress and whether it stopped: runs an
// artifact's body unless the run stopped or an input did not finish, and
// records the outcome. A body's exception is recorded against its artifact,
// not thrown, so one branch failing leaves the rest of the graph running.
class Ledger {
 public:
  Ledger(const Plan& plan, RunReport& report, bool progress_bar) : plan_(plan), report_(report), progress_(plan, progress_bar) {}

  template <class Work>
  void run(const Artifact& a, Work&& work) {
    ArtifactRecord& rec = report_.records[a.id];
    if (const std::string why = why_not_started(a); !why.empty()) {
      rec.status = ArtifactStatus::skipped;
      rec.error = why;
      progress_.finished(a, rec);
      return;
    }
    const auto t0 = std::chrono::steady_clock::now();
    try {
      work(rec);
    } catch (const WriteError& e) {
      // The results folder is full, read-only, ...: every later write would fail
      // too, so no more work starts (what runs finishes).
      rec.status = ArtifactStatus::failed;
      rec.error = e.what();
      stopped_ = true;
    } catch (const std::exception& e) {
      rec.status = ArtifactStatus::failed;
      rec.error = e.what();
    }
    rec.seconds = seconds_since(t0);
    progress_.finished(a, rec);
  }
  void joined() { progress_.joined(); }

 private:
  std::string why_not_started(const Artifact& a) const {
    if (stopped_) return "not started: the run stopped at a file it could not write";
    for (int d : a.deps)
      if (const ArtifactStatus s = report_.records[d].status; s != ArtifactStatus::done && s != ArtifactStatus::cached)
        return "needs " + plan_.nodes[d].label + ", which " + status_name(s);
    return "";
  }

  const Plan& plan_;
  RunReport& report_;
  Progress progress_;
  std::atomic<bool> stopped_{false};  // a write failed: no artifact starts after it
};

// What this run must compute: tile groups not in the cache, reports not in
// the cache, every merge, and the tables, alias maps and geometry those need.
// A warm rerun thus reads tiles and writes images, and builds nothing.
std::vector<bool> needed_artifacts(const Plan& plan, const std::string& cache_dir) {
  std::vector<bool> needed(plan.nodes.size(), false);
  for (const Artifact& a : plan.nodes)
    std::visit(Overloaded{[&](const Artifact::TileGroup& t) {
                            needed[a.id] = !read_tiles(tile_path(cache_dir, a.key), t.rects).has_value();
                          },
                          [&](const Artifact::Merge&) { needed[a.id] = true; },
                          [&](const Artifact::Report&) { needed[a.id] = !folder_sealed(report_cache_dir(cache_dir, a.key)); },
                          [](const auto&) {}},
               a.payload);
  for (int i = static_cast<int>(plan.nodes.size()) - 1; i >= 0; --i) {
    const Artifact& a = plan.nodes[i];
    if (!needed[i] || a.kind() == ArtifactKind::merge) continue;
    for (int d : a.deps) needed[d] = true;
  }
  return needed;
}

using Node = tbb::flow::continue_node<tbb::flow::continue_msg>;

// A graph node's body: the ledger running `body` on one artifact's payload.
template <class Body, class Payload>
struct NodeBody {
  Body body;
  const Artifact* artifact;
  const Payload* payload;
  Ledger* ledger;
  void operator()(const tbb::flow::continue_msg&) const {
    ledger->run(*artifact, [this](ArtifactRecord& rec) { body(*artifact, *payload, rec); });
  }
};

template <class Body, class Payload>
std::unique_ptr<Node> make_node(tbb::flow::graph& g, Ledger& ledger, const Artifact& a, const Payload& p, const Body& body) {
  return std::make_unique<Node>(g, NodeBody<Body, Payload>{body, &a, &p, &ledger});
}

RunReport execute(const JobSpec& job, const Plan& plan, const RunOptions& o, bool merge_only) {
  const auto t0 = std::chrono::steady_clock::now();
  RunReport report;
  report.run_dir = run_dir(o, job);
  report.records.resize(plan.nodes.size());
  confine_writes_to(o.results_root);
  create_folders(report.run_dir);  // a WriteError: stops the run
  // Only this machine's dead writers' temporaries: shards on other machines
  // sharing the cache keep theirs.
  remove_stale_temporaries(o.results_root);
  std::unique_ptr<tbb::global_control> limit;
  if (o.threads > 0) limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, o.threads);

  RunState state;
  const RunContext run{&job, &plan, report.run_dir, o.results_root + "/cache", o.catalog_dir, &state};
  const std::vector<bool> needed = needed_artifacts(plan, run.cache_dir);
  Ledger ledger(plan, report, o.progress_bar);
  const TableBuilder table{&run};
  const AliasBuilder alias{&run};
  const GeometryBuilder geometry{&run};
  const TileGroupRenderer tiles{&run, !merge_only};
  const ImageMerger merge{&run};
  const ReportWriter reports{&run};
  const CachedArtifact cached{&run};

  tbb::flow::graph g;
  // A node an artifact: its kind's body, or, where nothing this run computes
  // needs it, the listing of what the cache holds of it.
  std::vector<std::unique_ptr<Node>> nodes(plan.nodes.size());
  for (const Artifact& a : plan.nodes) {
    const auto node = [&](const auto& payload, const auto& body) { return make_node(g, ledger, a, payload, body); };
    nodes[a.id] = !needed[a.id] ? node(a.payload, cached)
                                : std::visit(Overloaded{[&](const Artifact::Table& p) { return node(p, table); },
                                                        [&](const Artifact::Alias& p) { return node(p, alias); },
                                                        [&](const Artifact::Bvh& p) { return node(p, geometry); },
                                                        [&](const Artifact::TileGroup& p) { return node(p, tiles); },
                                                        [&](const Artifact::Merge& p) { return node(p, merge); },
                                                        [&](const Artifact::Report& p) { return node(p, reports); }},
                                             a.payload);
  }
  // Edges from each input to what reads it; the plan lists inputs first.
  for (const Artifact& a : plan.nodes)
    for (int d : a.deps) tbb::flow::make_edge(*nodes[d], *nodes[a.id]);
  for (const Artifact& a : plan.nodes)
    if (a.deps.empty()) nodes[a.id]->try_put(tbb::flow::continue_msg());
  g.wait_for_all();
  ledger.joined();

  report.seconds = seconds_since(t0);
  return report;
}

}  // namespace

RunReport run_plan(const JobSpec& job, const Plan& plan, const RunOptions& o) { return execute(job, plan, o, false); }

RunReport merge_run(const JobSpec& job, const Plan& plan, const RunOptions& o) { return execute(job, plan, o, true); }

void point_latest(const RunOptions& o, const JobSpec& job) {
  const std::string link = o.results_root + "/" + job.job + "/latest";
  point_link(link, o.run_id);
}

void write_manifest(const JobSpec& job, const Plan& plan, const RunReport& r, const RunOptions& o) {
  nlohmann::ordered_json j = {{"job", job.job}, {"job_file", job.file}, {"run_id", o.run_id},
                              {"shard", std::to_string(o.shard_index) + "/" + std::to_string(o.shard_count)},
                              {"seconds", r.seconds}, {"ok", r.ok()}, {"artifacts", nlohmann::ordered_json::array()}};
  for (const Artifact& a : plan.nodes) {
    const ArtifactRecord& rec = r.records[a.id];
    nlohmann::ordered_json e = {{"id", a.id}, {"kind", kind_name(a.kind())}, {"label", a.label}, {"key", a.key.hex()},
                                {"inputs", a.deps}, {"seconds", rec.seconds}, {"status", status_name(rec.status)},
                                {"outputs", rec.outputs}};
    if (!rec.error.empty()) e["error"] = rec.error;
    if (const auto* m = std::get_if<Artifact::Merge>(&a.payload)) {
      const SceneJob& sj = job.scenes[m->scene_index];
      e["sampler"] = sampler_name(sj.sampler);
      e["error_replicates"] = error_replicates(sj);
    }
    j["artifacts"].push_back(e);
  }
  add_run_inputs(j, job, plan, r, o.results_root + "/cache");
  const std::string name = o.shard_count == 1 ? "manifest.json"
                                              : "manifest.shard-" + std::to_string(o.shard_index) + "-of-" +
                                                    std::to_string(o.shard_count) + ".json";
  write_file_atomically(r.run_dir + "/" + name, j.dump(1) + "\n");
}

}  // namespace nefbm
