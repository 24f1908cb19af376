#include "run_inputs.h"

#include <filesystem>
#include <map>
#include <mutex>
#include <set>

#include <tbb/parallel_for.h>

#include "build_identity.h"
#include "image/exr_file.h"
#include "io/material_file.h"
#include "io/text_file.h"
#include "render/scene_file.h"
#include "table_cache.h"
#include "tables/table_error.h"

namespace nefbm {

bool is_image_outcome(const std::string& attribute) {
  return attribute == "nefbm.samples" || attribute == "nefbm.seconds" || attribute == "nefbm.nonfinite_rejected" ||
         attribute == "nefbm.saturated_values";
}

namespace {

using json = nlohmann::ordered_json;

std::string file_name(const std::string& path) { return std::filesystem::path(path).filename().string(); }

json input(const std::string& kind, const std::string& path, const std::string& name) {
  const std::string bytes = read_text_file(path, kMaxDataFileBytes);
  return {{"kind", kind}, {"name", name}, {"file", path}, {"hash", hash_bytes(bytes.data(), bytes.size()).hex()}};
}

json inputs_of(const JobSpec& job, const Plan& plan) {
  json out = json::array();
  out.push_back(input("job", job.file, job.job));  // one job however its file is named
  std::set<std::string> materials;
  for (const Artifact& a : plan.nodes)
    if (const auto* t = a.as<Artifact::Table>()) materials.insert(t->material_file);
  for (const std::string& f : materials) out.push_back(input("material", f, file_name(f)));
  std::set<std::string> seen;
  for (const SceneJob& sj : job.scenes) {
    if (!seen.insert(sj.file).second) continue;
    out.push_back(input("scene", sj.file, file_name(sj.file)));
    for (const ObjectSpec& o : sj.spec.objects) {
      if (const auto* m = std::get_if<MeshObject>(&o.shape); m && seen.insert(m->file).second)
        out.push_back(input("mesh", m->file, file_name(m->file)));
      if (o.texture && seen.insert(o.texture->file).second)
        out.push_back(input("texture", o.texture->file, file_name(o.texture->file)));
    }
    for (const LightSpec& l : sj.spec.lights)
      if (const auto* e = std::get_if<EnvironmentLight>(&l); e && !e->map.empty() && seen.insert(e->map).second)
        out.push_back(input("environment", e->map, file_name(e->map)));
  }
  return out;
}

json renders_of(const JobSpec& job, const Plan& plan, const RunReport& r) {
  json out = json::array();
  for (const Artifact& a : plan.nodes) {
    const auto* m = a.as<Artifact::Merge>();
    if (!m) continue;
    const SceneJob& sj = job.scenes[m->scene_index];
    const SweepPoint& pt = plan.points[m->point_index];
    const bool targeted = sj.target_rel_error > 0;
    json e = {{"scene", sj.name}, {"point", pt.name}, {"width", sj.spec.image.width}, {"height", sj.spec.image.height}};
    e["spp"] = targeted ? json() : json(pt.spp > 0 ? pt.spp : sj.spp);
    e["seed"] = job.seed;
    e["sampling"] = strategy_name(sj.sampling);
    e["max_depth"] = sj.max_depth;
    double samples = 0.0, seconds = 0.0;
    json tile_seconds = json::array();
    for (int d : a.deps) {
      const ArtifactRecord& t = r.records[d];
      if (t.status != ArtifactStatus::done) continue;
      tile_seconds.push_back(t.seconds);
      seconds += t.seconds;
    }
    // render.json (the merge's third output) counts the samples the tiles took.
    const ArtifactRecord& rec = r.records[a.id];
    if (rec.status == ArtifactStatus::done && rec.outputs.size() >= 3) {
      const json stats = json::parse(read_text_file(rec.outputs[2], kMaxDataFileBytes), nullptr, false);
      if (stats.is_object() && stats.contains("samples") && stats["samples"].is_number()) samples = stats["samples"].get<double>();
    }
    // Every setting the image's header records (nefbm.spp, seed, sampling,
    // max_depth, materials, and whatever a later build adds, a sampler say).
    if (rec.status == ArtifactStatus::done && !rec.outputs.empty()) {
      json settings = json::object();
      for (const auto& [name, value] : read_exr_attributes(rec.outputs[0], "nefbm."))
        if (!is_image_outcome(name)) settings[name.substr(6)] = value;
      e["settings"] = settings;
    }
    e["samples"] = samples;
    e["tile_seconds"] = tile_seconds;
    e["samples_per_second"] = seconds > 0 && tile_seconds.size() == a.deps.size() ? json(samples / seconds) : json();
    out.push_back(e);
  }
  return out;
}

// Per table this run built or found: what the model and the table say of the
// material in that channel. Tables whose artifact failed are left out.
json materials_of(const Plan& plan, const RunReport& r, const std::string& cache_dir) {
  std::vector<const Artifact*> tables;
  for (const Artifact& a : plan.nodes)
    if (a.kind() == ArtifactKind::table && (r.records[a.id].status == ArtifactStatus::done || r.records[a.id].status == ArtifactStatus::cached))
      tables.push_back(&a);
  // Each row is handed back under `handed`: oneTBB's own join is invisible
  // to the thread sanitizer (tests/sanitizers/tsan.supp), a mutex is not.
  std::vector<json> rows(tables.size());
  std::mutex handed;
  tbb::parallel_for(size_t{0}, tables.size(), [&](size_t i) {
    const Artifact::Table& t = *tables[i]->as<Artifact::Table>();
    const LoadedMaterial lm = load_material_file(t.material_file);
    const Material& m = lm.material;
    const Channel& ch = default_channels()[t.channel_index];
    const ReferenceWeights w = m.weights_for(ch);
    const TableArtifact table = TableCache(cache_dir).get(m, ch, t.resolution, false);
    json e = {{"id", t.material}, {"name", file_name(t.material_file)}, {"channel", ch.name}, {"resolution", t.resolution.str()}};
    for (double deg : {0.0, 60.0, 85.0}) e["albedo_" + std::to_string(static_cast<int>(deg))] = m.albedo(w, Degrees(deg)).total();
    e["dhr"] = m.albedo(w, Degrees(m.dhr_incidence_deg())).total();
    e["lookup_l2_rel"] = measure_table_error(m, w, *table.table).l2_rel;
    const std::lock_guard<std::mutex> lock(handed);
    rows[i] = std::move(e);
  });
  const std::lock_guard<std::mutex> lock(handed);
  json out = json::array();
  for (json& e : rows) out.push_back(std::move(e));
  return out;
}

json timing_of(const Plan& plan, const RunReport& r) {
  std::map<std::string, std::pair<double, int>> by_kind;
  for (const Artifact& a : plan.nodes) {
    auto& [seconds, computed] = by_kind[kind_name(a.kind())];
    seconds += r.records[a.id].seconds;
    computed += r.records[a.id].status == ArtifactStatus::done;
  }
  json out = json::array();
  for (const auto& [kind, v] : by_kind) out.push_back({{"kind", kind}, {"seconds", v.first}, {"computed", v.second}});
  return out;
}

}  // namespace

void add_run_inputs(json& manifest, const JobSpec& job, const Plan& plan, const RunReport& r, const std::string& cache_dir) {
  manifest["build"] = {{"version", build_version()}, {"identity", build_identity()}};
  manifest["inputs"] = inputs_of(job, plan);
  manifest["renders"] = renders_of(job, plan, r);
  manifest["materials"] = materials_of(plan, r, cache_dir);
  manifest["timing"] = timing_of(plan, r);
}

}  // namespace nefbm
