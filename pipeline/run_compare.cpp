#include "run_compare.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>

#include "image/exr_file.h"
#include "io/atomic_file.h"
#include "io/text_file.h"
#include "reports/heat_map.h"
#include "run_inputs.h"
#include "text_format.h"
#include "util/error.h"

namespace nefbm {

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

[[noreturn]] void not_a_run(const std::string& dir, const std::string& why) {
  throw InputError({dir, 0, 0}, "run", why);
}

// The images of a run folder by where they lie: scene, or scene/point.
std::map<std::string, std::string> images_of(const std::string& dir) {
  std::map<std::string, std::string> out;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    const fs::path rel = fs::relative(it->path(), dir, ec);
    if (rel.begin() != rel.end() && (*rel.begin() == "reports" || *rel.begin() == "compare")) {
      if (it->is_directory()) it.disable_recursion_pending();
      continue;
    }
    if (it->path().filename() == "image.exr" && it->is_regular_file()) out[rel.parent_path().generic_string()] = it->path().string();
  }
  return out;
}

std::string text(const json& j, const char* key) {
  return j.is_object() && j.contains(key) && j[key].is_string() ? j[key].get<std::string>() : std::string();
}

void compare_inputs(const FinishedRun& a, const FinishedRun& b, RunComparison& c) {
  const std::string ia = text(a.manifest.value("build", json::object()), "identity");
  const std::string ib = text(b.manifest.value("build", json::object()), "identity");
  c.same_build = !ia.empty() && ia == ib;
  if (!c.same_build) c.inputs.push_back({"build", "identity", ia.empty() ? "unknown" : ia, ib.empty() ? "unknown" : ib});
  std::map<std::pair<std::string, std::string>, std::pair<std::string, std::string>> files;
  for (int side = 0; side < 2; ++side) {
    const json& m = side == 0 ? a.manifest : b.manifest;
    if (!m.contains("inputs") || !m["inputs"].is_array()) continue;
    for (const json& e : m["inputs"]) {
      auto& v = files[{text(e, "kind"), text(e, "name")}];
      (side == 0 ? v.first : v.second) = text(e, "hash");
    }
  }
  for (const auto& [k, v] : files)
    if (v.first != v.second) c.inputs.push_back({k.first, k.second, v.first, v.second});
}

// Each render's settings as its image's header says them (nefbm.spp, seed,
// sampling, max_depth, materials, ... and whatever a later build adds).
void compare_settings(const std::string& key, const std::string& exr_a, const std::string& exr_b, RunComparison& c) {
  std::map<std::string, std::pair<std::string, std::string>> attrs;
  for (const auto& [n, v] : read_exr_attributes(exr_a, "nefbm.")) attrs[n].first = v;
  for (const auto& [n, v] : read_exr_attributes(exr_b, "nefbm.")) attrs[n].second = v;
  for (const auto& [n, v] : attrs)
    if (!is_image_outcome(n) && v.first != v.second) c.inputs.push_back({"setting", key + "/" + n, v.first, v.second});
}

const json* render_entry(const json& manifest, const std::string& key) {
  if (!manifest.contains("renders") || !manifest["renders"].is_array()) return nullptr;
  for (const json& r : manifest["renders"]) {
    const std::string point = text(r, "point");
    if (text(r, "scene") + (point.empty() ? "" : "/" + point) == key) return &r;
  }
  return nullptr;
}

// A render slowed down when B's tile groups took, paired with A's, more than
// 1.2 times as long beyond two standard errors of the ratios' mean.
void compare_cost(const std::string& key, const FinishedRun& a, const FinishedRun& b, RunComparison& c) {
  const json* ra = render_entry(a.manifest, key);
  const json* rb = render_entry(b.manifest, key);
  if (!ra || !rb) return;
  const json sa = ra->value("samples_per_second", json()), sb = rb->value("samples_per_second", json());
  if (!sa.is_number() || !sb.is_number()) return;  // tiles from the cache: no cost known
  const json ta = ra->value("tile_seconds", json::array()), tb = rb->value("tile_seconds", json::array());
  TimingChange t{"render " + key, sa.get<double>(), sb.get<double>(), "samples/s", false};
  if (ta.is_array() && tb.is_array() && ta.size() == tb.size() && !ta.empty()) {
    std::vector<double> ratios;
    for (size_t i = 0; i < ta.size(); ++i)
      if (ta[i].is_number() && tb[i].is_number() && ta[i].get<double>() > 0)
        ratios.push_back(tb[i].get<double>() / ta[i].get<double>());
    double mean = 0, var = 0;
    for (double r : ratios) mean += r / ratios.size();
    for (double r : ratios) var += (r - mean) * (r - mean) / std::max<size_t>(ratios.size() - 1, 1);
    const double se = ratios.size() > 1 ? std::sqrt(var / ratios.size()) : mean;
    t.slower = !ratios.empty() && mean - 2 * se > 1.2 && t.b < t.a / 1.2;
  }
  c.timing.push_back(t);
}

void compare_kinds(const FinishedRun& a, const FinishedRun& b, RunComparison& c) {
  std::map<std::string, std::pair<double, double>> kinds;
  for (int side = 0; side < 2; ++side) {
    const json& m = side == 0 ? a.manifest : b.manifest;
    if (!m.contains("timing") || !m["timing"].is_array()) continue;
    for (const json& e : m["timing"])
      if (e.contains("seconds") && e["seconds"].is_number())
        (side == 0 ? kinds[text(e, "kind")].first : kinds[text(e, "kind")].second) = e["seconds"].get<double>();
  }
  for (const auto& [k, v] : kinds) c.timing.push_back({k, v.first, v.second, "s", false});
}

void compare_materials(const FinishedRun& a, const FinishedRun& b, RunComparison& c) {
  std::map<std::string, std::pair<const json*, const json*>> rows;  // by id/channel/resolution
  for (int side = 0; side < 2; ++side) {
    const json& m = side == 0 ? a.manifest : b.manifest;
    if (!m.contains("materials") || !m["materials"].is_array()) continue;
    for (const json& e : m["materials"]) {
      auto& v = rows[text(e, "id") + "/" + text(e, "channel") + "/" + text(e, "resolution")];
      (side == 0 ? v.first : v.second) = &e;
    }
  }
  for (const auto& [key, v] : rows) {
    if (!v.first || !v.second) {
      (v.first ? c.materials_only_in_a : c.materials_only_in_b).push_back(key);
      continue;
    }
    const std::string id = text(*v.first, "id"), channel = text(*v.first, "channel");
    for (const char* field : {"albedo_0", "albedo_60", "albedo_85", "dhr", "lookup_l2_rel"}) {
      const json x = v.first->value(field, json()), y = v.second->value(field, json());
      if (!x.is_number() || !y.is_number()) continue;
      const double p = x.get<double>(), q = y.get<double>();
      if (std::fabs(q - p) > kMaterialTolerance * std::max(std::fabs(p), std::fabs(q)))
        c.materials.push_back({id, channel, field, format("%.9g", p), format("%.9g", q)});
    }
  }
}

std::string file_stem(const std::string& key) {
  std::string s = key;
  std::replace(s.begin(), s.end(), '/', '_');
  return s;
}

}  // namespace

FinishedRun read_finished_run(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) not_a_run(dir, "no such run folder");
  const fs::path real = fs::canonical(dir, ec);
  FinishedRun r;
  r.dir = dir;
  const std::string manifest = (fs::path(dir) / "manifest.json").string();
  if (!fs::exists(manifest, ec)) {
    if (fs::exists(fs::path(dir) / "run.json", ec))
      not_a_run(dir, "the run has not finished (run.json without manifest.json): still in progress, or it stopped");
    for (const auto& e : fs::directory_iterator(dir, ec))
      if (e.path().filename().string().rfind("manifest.shard-", 0) == 0)
        not_a_run(dir, "a sharded run not merged yet (nefbm merge " + dir + ")");
    not_a_run(dir, "not a run folder (no manifest.json)");
  }
  r.manifest = json::parse(read_text_file(manifest, kMaxDataFileBytes), nullptr, false);
  if (r.manifest.is_discarded() || !r.manifest.is_object() || !r.manifest.contains("artifacts"))
    throw InputError({manifest, 0, 0}, "manifest", "not a valid run manifest");
  r.job = text(r.manifest, "job");
  r.run_id = text(r.manifest, "run_id");
  if (r.run_id.empty()) r.run_id = real.filename().string();
  return r;
}

bool RunComparison::changed() const {
  return reproducibility_failure || !materials.empty() ||
         std::any_of(images.begin(), images.end(), [](const ImageVerdict& v) { return v.changed(); });
}

RunComparison compare_runs(const FinishedRun& a, const FinishedRun& b, const std::string& out_dir) {
  RunComparison c;
  c.run_a = a.run_id;
  c.run_b = b.run_id;
  compare_inputs(a, b, c);
  const std::map<std::string, std::string> ia = images_of(a.dir), ib = images_of(b.dir);
  for (const auto& [key, path] : ia)
    if (!ib.count(key)) c.only_in_a.push_back(key);
  for (const auto& [key, path] : ib)
    if (!ia.count(key)) c.only_in_b.push_back(key);
  for (const auto& [key, path_a] : ia) {
    const auto found = ib.find(key);
    if (found == ib.end()) continue;
    ImageVerdict v;
    const size_t slash = key.find('/');
    v.scene = key.substr(0, slash);
    v.point = slash == std::string::npos ? "" : key.substr(slash + 1);
    compare_settings(key, path_a, found->second, c);
    const RenderedImage ra = read_rendered_image(path_a), rb = read_rendered_image(found->second);
    if (ra.width != rb.width || ra.height != rb.height) {
      v.problem = format("sizes differ: %dx%d against %dx%d", ra.width, ra.height, rb.width, rb.height);
    } else {
      v.stats = compare_images(ra, rb);
      if (!out_dir.empty()) {
        HeatMap h;
        h.title = "z = (B - A) / sd, " + key;
        h.value_label = "z (channel of largest |z|)";
        h.columns = ra.width;
        h.rows = ra.height;
        h.values = v.stats.z;
        h.range = std::make_pair(-8.0, 8.0);
        h.cell_pixels = std::max(1, 256 / std::max(ra.width, ra.height));
        create_folders(out_dir);
        v.heat_map = out_dir + "/" + file_stem(key) + ".z.png";
        write_heat_map_png(v.heat_map, h);
      }
    }
    compare_cost(key, a, b, c);
    c.images.push_back(std::move(v));
  }
  compare_kinds(a, b, c);
  compare_materials(a, b, c);
  const bool any_image_changed = std::any_of(c.images.begin(), c.images.end(), [](const ImageVerdict& v) { return v.changed(); });
  c.reproducibility_failure = c.inputs.empty() && (any_image_changed || !c.materials.empty());
  return c;
}

std::optional<FinishedRun> baseline_run(const std::string& results_root, const std::string& job, const std::string& this_run,
                                        const std::string& compare_to, const FileLocation& where) {
  const fs::path job_dir = fs::path(results_root) / job;
  if (compare_to != "previous") {
    try {
      return read_finished_run((job_dir / compare_to).string());
    } catch (const InputError& e) {
      throw InputError(where, "compare_to", e.what());
    }
  }
  std::optional<FinishedRun> newest;
  fs::file_time_type newest_time;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(job_dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name == this_run || name == "latest" || !e.is_directory()) continue;
    const fs::path m = e.path() / "manifest.json";
    const fs::file_time_type t = fs::last_write_time(m, ec);
    if (ec) {
      ec.clear();
      continue;
    }
    if (newest && t <= newest_time) continue;
    try {
      newest = read_finished_run(e.path().string());
      newest_time = t;
    } catch (const InputError&) {  // a damaged run is no baseline
    }
  }
  return newest;
}

void write_run_comparison(const std::string& run_dir, const std::optional<FinishedRun>& baseline, const std::string& note) {
  const std::string out = run_dir + "/compare";
  create_folders(out);
  if (!baseline) {
    write_file_atomically(out + "/comparison.json", nlohmann::ordered_json({{"baseline", nullptr}, {"note", note}}).dump(1) + "\n");
    return;
  }
  const RunComparison c = compare_runs(*baseline, read_finished_run(run_dir), out);
  for (const ImageVerdict& v : c.images) {
    const std::string key = v.scene + (v.point.empty() ? "" : "/" + v.point);
    const std::string preview = baseline->dir + "/" + key + "/preview.png";
    std::error_code ec;
    if (fs::is_regular_file(preview, ec))
      write_file_atomically(out + "/" + file_stem(key) + ".a.png", read_text_file(preview, kMaxDataFileBytes));
  }
  nlohmann::ordered_json j = comparison_json(c);
  j["baseline"] = baseline->run_id;
  write_file_atomically(out + "/comparison.json", j.dump(1) + "\n");
}

nlohmann::ordered_json comparison_json(const RunComparison& c) {
  nlohmann::ordered_json j = {{"changed", c.changed()}, {"run_a", c.run_a}, {"run_b", c.run_b}, {"same_build", c.same_build},
                              {"reproducibility_failure", c.reproducibility_failure}};
  j["images"] = nlohmann::ordered_json::array();
  for (const ImageVerdict& v : c.images) {
    const ImageComparison& s = v.stats;
    j["images"].push_back({{"scene", v.scene}, {"point", v.point}, {"changed", v.changed()},
                           {"reason", v.problem.empty() ? s.reason : v.problem}, {"identical", s.identical},
                           {"z_outlier_fraction", s.z_outlier_fraction}, {"expected_outlier_fraction", s.expected_outlier_fraction},
                           {"relmse", s.relmse}, {"mean_change", s.mean_change}, {"mean_change_stderr", s.mean_change_stderr},
                           {"max_abs_t", s.max_abs_t}, {"threshold", s.threshold}, {"heat_map", v.heat_map}});
  }
  j["only_in_a"] = c.only_in_a;
  j["only_in_b"] = c.only_in_b;
  j["materials"] = nlohmann::ordered_json::array();
  for (const MaterialChange& m : c.materials)
    j["materials"].push_back({{"id", m.id}, {"channel", m.channel}, {"field", m.field}, {"a", m.a}, {"b", m.b}});
  j["materials_only_in_a"] = c.materials_only_in_a;
  j["materials_only_in_b"] = c.materials_only_in_b;
  j["inputs"] = nlohmann::ordered_json::array();
  for (const InputDifference& d : c.inputs) j["inputs"].push_back({{"kind", d.kind}, {"name", d.name}, {"a", d.a}, {"b", d.b}});
  j["timing"] = nlohmann::ordered_json::array();
  for (const TimingChange& t : c.timing)
    j["timing"].push_back({{"what", t.what}, {"a", t.a}, {"b", t.b}, {"unit", t.unit}, {"slower", t.slower}});
  return j;
}

std::string comparison_text(const RunComparison& c) {
  std::string s = "compare " + c.run_a + " (A) -> " + c.run_b + " (B): " + (c.changed() ? "CHANGED" : "no change beyond noise") + "\n";
  if (c.reproducibility_failure) s += "REPRODUCIBILITY FAILURE: same inputs and build, an image changed beyond noise\n";
  if (!c.same_build) s += "the runs come from different builds\n";
  s += format("%-32s %-8s %10s %12s %12s %10s  %s\n", "image", "verdict", "|z|>4", "mean change", "stderr", "relMSE", "why");
  for (const ImageVerdict& v : c.images) {
    const ImageComparison& st = v.stats;
    const std::string name = v.scene + (v.point.empty() ? "" : "/" + v.point);
    s += format("%-32s %-8s %10.2e %12.4g %12.4g %10.3g  %s\n", name.c_str(), v.changed() ? "changed" : "same",
                st.z_outlier_fraction, st.mean_change, st.mean_change_stderr, st.relmse,
                (v.problem.empty() ? st.reason : v.problem).c_str());
  }
  for (const std::string& k : c.only_in_a) s += "only in A: " + k + "\n";
  for (const std::string& k : c.only_in_b) s += "only in B: " + k + "\n";
  for (const MaterialChange& m : c.materials)
    s += "material " + m.id + " " + m.channel + " " + m.field + ": " + m.a + " -> " + m.b + "\n";
  for (const std::string& k : c.materials_only_in_a) s += "material only in A: " + k + "\n";
  for (const std::string& k : c.materials_only_in_b) s += "material only in B: " + k + "\n";
  for (const InputDifference& d : c.inputs)
    s += "input " + d.kind + " " + d.name + ": " + (d.a.empty() ? "(absent)" : d.a) + " -> " + (d.b.empty() ? "(absent)" : d.b) + "\n";
  for (const TimingChange& t : c.timing)
    if (t.slower) s += format("slower: %s: %.4g -> %.4g %s\n", t.what.c_str(), t.a, t.b, t.unit.c_str());
  return s;
}

}  // namespace nefbm
