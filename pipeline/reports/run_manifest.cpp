#include "reports/run_manifest.h"

#include <algorithm>
#include <cstdlib>
#include <optional>
#include <regex>
#include <utility>

#include "reports/json_members.h"
#include "reports/run_folder.h"

namespace nefbm {

namespace fs = std::filesystem;
using json = nlohmann::json;

RunManifests read_run_manifests(const fs::path& dir) {
  RunManifests out;
  std::vector<std::pair<std::pair<int, int>, std::string>> names;  // ((N, I), file)
  std::error_code ec;
  if (fs::exists(dir / "manifest.json", ec)) {
    names.push_back({{1, 0}, "manifest.json"});
  } else {
    static const std::regex shard(R"(manifest\.shard-(\d+)-of-(\d+)\.json)");
    for (const auto& e : fs::directory_iterator(dir, ec)) {
      const std::string name = e.path().filename().string();
      std::smatch m;
      if (std::regex_match(name, m, shard)) names.push_back({{std::atoi(m[2].str().c_str()), std::atoi(m[1].str().c_str())}, name});
    }
    std::sort(names.begin(), names.end());
    if (names.empty()) out.problems.push_back("No manifest.json in " + dir.string() + ": the run's outcome is unknown.");
  }
  for (const auto& [order, name] : names) {
    const std::optional<std::string> text = read_file_if_present(dir / name);
    json j = text ? json::parse(*text, nullptr, false) : json();
    if (!text || j.is_discarded() || !j.is_object() || !j.contains("artifacts") || !j["artifacts"].is_array()) {
      out.problems.push_back(name + " is " + (text ? "not a valid manifest" : "unreadable") + ".");
      continue;
    }
    out.manifests.push_back({name, std::move(j), written_at(dir / name)});
  }
  return out;
}

bool is_sharded(const std::vector<Manifest>& ms) { return !ms.empty() && ms[0].file != "manifest.json"; }

RunOutcome run_outcome(const fs::path& dir, const std::vector<Manifest>& ms) {
  RunOutcome o;
  o.job = dir.parent_path().filename().string();
  o.run_id = dir.filename().string();
  if (ms.empty()) return o;
  if (const std::string job = text_of(ms[0].j, "job"); !job.empty()) o.job = job;
  if (const std::string id = text_of(ms[0].j, "run_id"); !id.empty()) o.run_id = id;
  o.sharded = is_sharded(ms);
  bool ok = true;
  for (const Manifest& m : ms) {
    o.seconds += number_of(m.j, "seconds");
    ok = ok && true_at(m.j, "ok");
    o.date = std::max(o.date, m.written);
  }
  o.status = ok ? "ok" : "failed";
  return o;
}

}  // namespace nefbm
