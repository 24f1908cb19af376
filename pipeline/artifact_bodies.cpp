#include "artifact_bodies.h"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <set>

#include <nlohmann/json.hpp>

#include "io/atomic_file.h"
#include "io/checked_file.h"
#include "io/yaml_field.h"
#include "render/tile_renderer.h"
#include "render_output.h"
#include "reports/report_context.h"
#include "tile_store.h"
#include "util/hash.h"
#include "util/overloaded.h"

namespace nefbm {

const char* status_name(ArtifactStatus s) {
  switch (s) {
    case ArtifactStatus::pending: return "pending";
    case ArtifactStatus::done: return "done";
    case ArtifactStatus::cached: return "cached";
    case ArtifactStatus::failed: return "failed";
    default: return "skipped";
  }
}

const LoadedMaterial& RunState::material(const std::string& file) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = materials_.find(file);
  if (it == materials_.end()) it = materials_.emplace(file, load_material_file(file)).first;
  return it->second;
}

void RunState::put_scene(int bvh_id, std::shared_ptr<const AssembledScene> scene) {
  std::lock_guard<std::mutex> lock(mutex_);
  scenes_[bvh_id] = std::move(scene);
}

std::shared_ptr<const AssembledScene> RunState::scene(int bvh_id) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return scenes_.at(bvh_id);
}

std::string report_cache_dir(const std::string& cache_dir, const Hash128& key) { return cache_dir + "/report/" + key.hex(); }

std::string image_path(const RunContext& run, const Artifact::Merge& m) {
  std::string p = run.run_dir + "/" + run.job->scenes[m.scene_index].name;
  if (const std::string& point = run.plan->points[m.point_index].name; !point.empty()) p += "/" + point;
  return p + "/image.exr";
}

namespace {

std::string beside(const std::string& file, const std::string& name) {
  return std::filesystem::path(file).replace_filename(name).string();
}

// How a scene at a sweep point is rendered.
RenderSettings render_settings(const RunContext& run, int scene_index, int point_index) {
  const SceneJob& sj = run.job->scenes[scene_index];
  const SweepPoint& pt = run.plan->points[point_index];
  RenderSettings s;
  s.strategy = sj.sampling;
  s.sampler = sj.sampler;
  s.variance = sj.variance;
  s.spp = pt.spp > 0 ? pt.spp : sj.spp;
  s.max_depth = sj.max_depth;
  s.seed = run.job->seed;
  s.clamp_luminance = sj.clamp_luminance;
  return s;
}

std::optional<ErrorTarget> error_target(const SceneJob& sj) {
  if (sj.target_rel_error > 0.0) return ErrorTarget{sj.target_rel_error, sj.max_spp};
  return std::nullopt;
}

// How a scene at a sweep point is assembled.
AssemblyOptions assembly_options(const RunContext& run, int point_index, bool alias, BrdfValues values) {
  AssemblyOptions ao;
  ao.values = values;
  ao.catalog_dir = run.catalog_dir;
  ao.cache_dir = run.cache_dir;
  ao.alias_maps = alias;
  ao.resolution_of = [&run, &pt = run.plan->points[point_index]](const std::string& id) {
    return resolution_for(*run.job, pt, id);
  };
  return ao;
}

// The table of a table or alias artifact.
const Artifact::Table& table_of(const Artifact& a) {
  if (const auto* alias = a.as<Artifact::Alias>()) return *alias;
  return *a.as<Artifact::Table>();
}

// A cache entry rebuilt (damaged, or made for another key) is said here, once.
TableArtifact cached_table(const RunContext& run, const Artifact::Table& t, bool alias) {
  TableArtifact built = TableCache(run.cache_dir).get(run.state->material(t.material_file).material,
                                                      default_channels()[t.channel_index], t.resolution, alias);
  if (!built.notes.empty()) std::cerr << "nefbm: " << built.notes << "\n";
  return built;
}

// The report's files, from the cache into <run>/reports/<kind>/.
void copy_cached_report(const RunContext& run, const Artifact& a, const Artifact::Report& r, ArtifactRecord& rec) {
  const std::string out_dir = run.run_dir + "/reports/" + run.job->reports[r.report_index].kind;
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(report_cache_dir(run.cache_dir, a.key)))
    // Not a temporary (io/atomic_file.h): another process, on this machine or
    // another, may be writing this same report now.
    if (e.path().filename() != "complete" && e.is_regular_file() &&
        e.path().filename().string().find(".tmp.") == std::string::npos)
      files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (const std::filesystem::path& f : files) {
    const std::string out = out_dir + "/" + f.filename().string();
    write_file_atomically(out, read_text_file(f.string(), kMaxDataFileBytes));
    rec.outputs.push_back(out);
  }
}

// MaterialTables::name: the id, made distinct by the file's bytes' hash where
// two material files of one report share it.
void name_materials(std::vector<MaterialTables>& materials) {
  std::map<std::string, std::set<std::string>> files_of;
  for (const MaterialTables& mt : materials) files_of[mt.material->id()].insert(mt.file);
  for (MaterialTables& mt : materials) {
    mt.name = mt.material->id();
    if (files_of[mt.name].size() > 1) {
      Hasher h;
      h.add(std::string_view(read_text_file(mt.file)));
      mt.name += "-" + h.digest().hex().substr(0, 8);
    }
  }
}

}  // namespace

void TableBuilder::operator()(const Artifact&, const Artifact::Table& t, ArtifactRecord& rec) const {
  const TableArtifact built = cached_table(*run, t, false);
  rec.status = built.table_cached ? ArtifactStatus::cached : ArtifactStatus::done;
  rec.outputs = {built.table_path};
}

void AliasBuilder::operator()(const Artifact&, const Artifact::Alias& t, ArtifactRecord& rec) const {
  const TableArtifact built = cached_table(*run, t, true);
  rec.status = built.alias_cached ? ArtifactStatus::cached : ArtifactStatus::done;
  rec.outputs = {built.alias_path};
}

void GeometryBuilder::operator()(const Artifact& a, const Artifact::Bvh& b, ArtifactRecord& rec) const {
  const SceneJob& sj = run->job->scenes[b.scene_index];
  run->state->put_scene(a.id, std::make_shared<const AssembledScene>(
                                  assemble_scene(sj.spec, assembly_options(*run, b.point_index, b.alias, sj.values))));
  rec.status = ArtifactStatus::done;
}

void TileGroupRenderer::operator()(const Artifact& a, const Artifact::TileGroup& t, ArtifactRecord& rec) const {
  const std::string path = tile_path(run->cache_dir, a.key);
  rec.outputs = {path};
  std::string problem;
  if (read_tiles(path, t.rects, &problem)) {
    rec.status = ArtifactStatus::cached;
    return;
  }
  if (!render_missing) throw std::runtime_error("tile not rendered yet (" + problem + "): run every shard first");
  const std::shared_ptr<const AssembledScene> s = run->state->scene(t.bvh);
  const Camera camera(s->spec.camera, s->spec.image);
  const std::optional<ErrorTarget> target = error_target(run->job->scenes[t.scene_index]);
  std::vector<TileResult> results(t.rects.size());
  std::vector<TileConvergence> convergence(t.rects.size());
  TileRenderer(*s->scene, camera, render_settings(*run, t.scene_index, t.point_index), target)
      .render(t.rects, [&](RenderedTile&& r) {
        results[r.index] = std::move(r.result);
        if (r.convergence) convergence[r.index] = *r.convergence;
      });
  if (target) {
    // Each tile's convergence goes into a JSON beside the checkpoint, written
    // first, so a checkpoint never lacks it.
    nlohmann::ordered_json j = nlohmann::ordered_json::array();
    for (size_t i = 0; i < t.rects.size(); ++i) {
      const TileRect& r = t.rects[i];
      const TileConvergence& c = convergence[i];
      j.push_back({{"rect", {r.x0, r.y0, r.x1, r.y1}}, {"spp", c.spp}, {"mean", c.mean}, {"variance", c.variance},
                   {"rel_error", c.rel_error}, {"target", target->rel_error}, {"stopped", c.stopped}});
    }
    write_file_atomically(tile_convergence_path(path), j.dump(1) + "\n");
    rec.outputs.push_back(tile_convergence_path(path));
  }
  write_tiles(path, results);
  rec.status = ArtifactStatus::done;
}

void ImageMerger::operator()(const Artifact& a, const Artifact::Merge& m, ArtifactRecord& rec) const {
  const SceneJob& sj = run->job->scenes[m.scene_index];
  const std::optional<ErrorTarget> target = error_target(sj);
  Film film(sj.spec.image.width, sj.spec.image.height);
  RenderCounters total;
  for (int d : a.deps) {
    const Artifact& t = run->plan->nodes[d];
    std::string problem;
    auto group = read_tiles(tile_path(run->cache_dir, t.key), t.as<Artifact::TileGroup>()->rects, &problem);
    if (!group) throw std::runtime_error(t.label + " unreadable: " + problem);
    for (const TileResult& tr : *group) {
      film.put(tr.rect, tr.pixels);
      total += tr.counters;
    }
  }
  const std::string out = image_path(*run, m), preview = beside(out, "preview.png"), stats = beside(out, "render.json");
  if (target) {  // the tiles' convergence, gathered for the reports
    nlohmann::ordered_json tiles = nlohmann::ordered_json::array();
    for (int d : a.deps) {
      const nlohmann::ordered_json j = nlohmann::ordered_json::parse(
          read_text_file(tile_convergence_path(tile_path(run->cache_dir, run->plan->nodes[d].key)), kMaxDataFileBytes));
      for (const auto& t : j) tiles.push_back(t);
    }
    write_file_atomically(beside(out, "tiles.json"), tiles.dump(1) + "\n");
  }
  ImageProvenance about;
  about.job = run->job->job;
  about.scene_file = sj.file;
  about.materials = materials_header(material_labels(sj.spec, assembly_options(*run, m.point_index, false, sj.values)));
  about.settings = render_settings(*run, m.scene_index, m.point_index);
  about.target = target;
  about.values = sj.values;
  about.counters = total;
  const size_t saturated = write_render_outputs(out, preview, film, exr_header(about));
  // spp: a number, or null for an error-targeted render (each tile its own, up to max_spp).
  nlohmann::ordered_json fields = {{"scene", sj.name}, {"point", run->plan->points[m.point_index].name}};
  fields["spp"] = target ? nlohmann::ordered_json() : nlohmann::ordered_json(about.settings.spp);
  if (target) fields["target_rel_error"] = target->rel_error, fields["max_spp"] = target->max_spp;
  fields["sampling"] = strategy_name(about.settings.strategy);
  fields["brdf_values"] = brdf_values_name(about.values);
  fields["sampler"] = sampler_name(about.settings.sampler);
  fields["error_replicates"] = error_replicates(about.settings);
  write_render_stats(stats, film, total, saturated, fields);
  rec.outputs = {out, preview, stats};
  rec.status = ArtifactStatus::done;
}

void ReportWriter::operator()(const Artifact& a, const Artifact::Report& r, ArtifactRecord& rec) const {
  const JobSpec& job = *run->job;
  const Plan& plan = *run->plan;
  ReportContext ctx;
  ctx.job = &job;
  ctx.spec = &job.reports[r.report_index];
  ctx.run_dir = run->run_dir;
  ctx.cache_dir = run->cache_dir;
  ctx.catalog_dir = run->catalog_dir;
  for (int d : a.deps)
    if (const auto* m = plan.nodes[d].as<Artifact::Merge>()) {
      const std::string img = image_path(*run, *m);
      const SweepPoint& pt = plan.points[m->point_index];
      ctx.renders.push_back({&job.scenes[m->scene_index], pt.name, pt.has_resolution ? pt.resolution.str() : "",
                             render_settings(*run, m->scene_index, m->point_index).spp, img, beside(img, "preview.png"),
                             beside(img, "render.json")});
    }
  for (const auto& [scene, bvh] : r.scenes) ctx.scenes.push_back({&job.scenes[scene], run->state->scene(bvh), plan.nodes[bvh].key});
  for (const std::array<int, 3>& set : r.table_sets) {
    MaterialTables mt;
    for (int c = 0; c < 3; ++c) {
      const Artifact& t = plan.nodes[set[c]];
      const Artifact::Table& table = table_of(t);
      mt.file = table.material_file;
      mt.material = &run->state->material(table.material_file).material;
      mt.channels[c] = cached_table(*run, table, t.kind() == ArtifactKind::alias);
    }
    ctx.materials.push_back(std::move(mt));
  }
  name_materials(ctx.materials);
  // No create_directories first: its error would be no WriteError, so a full
  // disk would not stop the run; the report's first write creates the folder.
  const std::string cache = report_cache_dir(run->cache_dir, a.key);
  write_report(ctx, cache);
  seal_folder(cache);
  copy_cached_report(*run, a, r, rec);
  rec.status = ArtifactStatus::done;
}

void CachedArtifact::operator()(const Artifact& a, const Artifact::Payload& p, ArtifactRecord& rec) const {
  std::string file;
  std::visit(Overloaded{[&](const Artifact::Table&) { file = TableCache(run->cache_dir).path_for("table", a.key); },
                        [&](const Artifact::Alias&) { file = TableCache(run->cache_dir).path_for("alias", a.key); },
                        [&](const Artifact::TileGroup&) { file = tile_path(run->cache_dir, a.key); },
                        [&](const Artifact::Report& r) { copy_cached_report(*run, a, r, rec); },
                        [](const auto&) {}},
             p);
  std::error_code ec;
  if (!file.empty() && std::filesystem::is_regular_file(file, ec)) rec.outputs = {file};
  rec.status = ArtifactStatus::cached;
}

}  // namespace nefbm
