#pragma once
// A run's manifests as report.html shows them: manifest.json, or the shard
// manifests (manifest.shard-I-of-N.json) of a sharded run not merged yet.

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace nefbm {

struct Manifest {
  std::string file;  // its name in the run folder
  nlohmann::json j;  // an object with an "artifacts" array
  std::string written;  // when the file was written, UTC
};

struct RunManifests {
  std::vector<Manifest> manifests;  // manifest.json alone, else the shards by N, then I
  std::vector<std::string> problems;  // a sentence each: no manifest, or one unreadable or malformed
};

// Reads leniently: what is missing or malformed is said in `problems`, never thrown.
RunManifests read_run_manifests(const std::filesystem::path& dir);

bool is_sharded(const std::vector<Manifest>& ms);  // read from shard manifests, not manifest.json

// What the page's header shows: from manifest.json, or summed over the shards.
struct RunOutcome {
  std::string job, run_id;  // from the first manifest, else the folder's names
  std::string date;         // the latest manifest's time of writing
  std::string status = "unknown";  // "ok", "failed", or "unknown" without a manifest
  double seconds = 0;
  bool sharded = false;
};

RunOutcome run_outcome(const std::filesystem::path& dir, const std::vector<Manifest>& ms);

}  // namespace nefbm
