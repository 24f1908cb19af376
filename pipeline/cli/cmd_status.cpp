// status: per-shard progress of a (sharded) run, from its folder and the shared cache.

#include <cstdint>
#include <cstdio>
#include <iostream>

#include <nlohmann/json.hpp>

#include "commands.h"
#include "slurm.h"

namespace nefbm::cli {

namespace {

struct StatusOptions {
  std::string run_dir;
  bool json = false;
};

nlohmann::ordered_json manifest_json(const std::optional<ManifestSummary>& m) {
  if (!m) return nullptr;
  nlohmann::ordered_json j = {{"file", m->file}, {"ok", m->ok}};
  for (const char* s : {"done", "cached", "failed", "skipped"}) j[s] = m->by_status.count(s) ? m->by_status.at(s) : 0;
  j["failed_artifacts"] = m->failed;
  return j;
}

std::string manifest_text(const ManifestSummary& m) {
  std::string t = m.ok ? "ok" : "FAILED";
  std::string sep = " (";
  for (const auto& [status, n] : m.by_status) {
    t += sep + std::to_string(n) + " " + status;
    sep = ", ";
  }
  return t + ")";
}

// The shards by state, and the run's tile groups in all.
struct Totals {
  int64_t tiles_done = 0, tiles_planned = 0;
  int ok = 0, failed = 0, partial = 0, not_started = 0;
};

Totals totals_of(const RunProgress& p) {
  Totals t;
  for (const ShardProgress& s : p.shards) {
    t.tiles_done += s.tiles_done;
    t.tiles_planned += s.tiles_planned;
    if (s.manifest) ++(s.manifest->ok ? t.ok : t.failed);
    else ++(s.tiles_done > 0 ? t.partial : t.not_started);
  }
  return t;
}

// Past this many shards the text lists only the failed and partly done ones, this many at most.
constexpr int kListedShards = 20;

void status(const StatusOptions& o) {
  const RunProgress p = run_progress(o.run_dir);
  const Totals t = totals_of(p);
  if (o.json) {
    nlohmann::ordered_json j = {{"run_dir", p.run_dir}, {"job", p.job}, {"run_id", p.run_id},
                                {"shard_count", p.shard_count}, {"shard_count_from", p.shard_count_from},
                                {"array_job", p.array_job}, {"merge_job", p.merge_job},
                                {"tiles_done", t.tiles_done}, {"tiles_planned", t.tiles_planned},
                                {"shards_ok", t.ok}, {"shards_failed", t.failed}, {"shards_partial", t.partial},
                                {"shards_not_started", t.not_started}, {"shards", nlohmann::ordered_json::array()}};
    for (const ShardProgress& s : p.shards)
      j["shards"].push_back({{"index", s.index}, {"tiles_done", s.tiles_done}, {"tiles_planned", s.tiles_planned},
                             {"manifest", manifest_json(s.manifest)}});
    j["merged"] = manifest_json(p.merged);
    std::cout << j.dump() << "\n";
    return;
  }
  std::cout << p.run_dir << ": job " << p.job << ", run " << p.run_id << ", " << p.shard_count << " shard"
            << (p.shard_count == 1 ? "" : "s") << " (from " << p.shard_count_from << ")";
  if (!p.array_job.empty()) std::cout << ", Slurm array job " << p.array_job << ", merge job " << p.merge_job;
  std::cout << "\n";
  char percent[16];
  std::snprintf(percent, sizeof percent, "%.1f%%", t.tiles_planned ? 100.0 * t.tiles_done / t.tiles_planned : 100.0);
  std::cout << "  " << t.tiles_done << "/" << t.tiles_planned << " tile groups (" << percent << "); shards: " << t.ok
            << " ok, " << t.failed << " failed, " << t.partial << " partly done, " << t.not_started << " not started\n";
  const bool all = p.shard_count <= kListedShards;
  int listed = 0, left_out = 0;
  for (const ShardProgress& s : p.shards) {
    const bool notable = (s.manifest && !s.manifest->ok) || (!s.manifest && s.tiles_done > 0);
    if (!all && !notable) continue;
    if (!all && listed == kListedShards) {
      ++left_out;
      continue;
    }
    ++listed;
    std::cout << "  shard " << s.index << "/" << p.shard_count << ": " << s.tiles_done << "/" << s.tiles_planned
              << " tile groups, " << (s.manifest ? "manifest " + manifest_text(*s.manifest) : "no manifest yet") << "\n";
    if (s.manifest)
      for (const std::string& f : s.manifest->failed) std::cout << "    failed " << f << "\n";
  }
  if (left_out > 0) std::cout << "  ... and " << left_out << " more failed or partly done shards (--json lists every shard)\n";
  std::cout << "  merged: " << (p.merged ? "manifest.json " + manifest_text(*p.merged) : "no (no manifest.json)") << "\n";
}

}  // namespace

void add_status_command(CLI::App& app) {
  auto o = std::make_shared<StatusOptions>();
  CLI::App* c = app.add_subcommand("status", "Per-shard progress of a run: tiles finished, manifests, merge");
  c->add_option("run_dir", o->run_dir, "<results>/<job>/<run-id>")->required();
  c->add_flag("--json", o->json, "Print the progress as JSON");
  c->callback([o] { status(*o); });
}

}  // namespace nefbm::cli
