#include "run_graph.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <map>
#include <mutex>
#include <set>

#include <nlohmann/json.hpp>
#include <tbb/flow_graph.h>
#include <tbb/global_control.h>

#include "io/material_file.h"
#include "io/yaml_field.h"
#include "io/atomic_file.h"
#include "io/checked_file.h"
#include "render/adaptive.h"
#include "render_output.h"
#include "reports/report_context.h"
#include "scene_assembly.h"
#include "tile_store.h"
#include "util/hash.h"
#include "util/number_text.h"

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

// Progress on stderr: a bar on a terminal, otherwise a line for each artifact
// that is not a tile and one for every tenth of the tiles.
class Progress {
 public:
  Progress(const Plan& plan, bool bar) : bar_(bar), total_(static_cast<int>(plan.nodes.size())) {
    for (const Artifact& a : plan.nodes) tiles_ += a.kind == ArtifactKind::tile;
  }
  void finished(const Artifact& a, const ArtifactRecord& r) {
    std::lock_guard<std::mutex> lock(mutex_);
    ++done_;
    if (a.kind == ArtifactKind::tile) ++tiles_done_;
    if (bar_) {
      const int width = 40, filled = total_ > 0 ? width * done_ / total_ : width;
      std::cerr << "\r[" << std::string(filled, '#') << std::string(width - filled, '.') << "] " << done_ << "/" << total_
                << (done_ == total_ ? "\n" : "") << std::flush;
      return;
    }
    const bool tile_milestone = a.kind == ArtifactKind::tile &&
                                (tiles_done_ == tiles_ || tiles_done_ % std::max(1, tiles_ / 10) == 0);
    if (a.kind == ArtifactKind::tile && !tile_milestone && r.status != ArtifactStatus::failed) return;
    char buf[64];
    std::snprintf(buf, sizeof buf, " (%.2f s)", r.seconds);
    std::cerr << "[" << done_ << "/" << total_ << "] "
              << (a.kind == ArtifactKind::tile && r.status != ArtifactStatus::failed
                      ? "tiles " + std::to_string(tiles_done_) + "/" + std::to_string(tiles_)
                      : a.label)
              << ": " << status_name(r.status) << buf << (r.error.empty() ? "" : ": " + r.error) << "\n";
  }

 private:
  std::mutex mutex_;
  bool bar_;
  int total_, tiles_ = 0, done_ = 0, tiles_done_ = 0;
};

class Runner {
 public:
  Runner(const JobSpec& job, const Plan& plan, const RunOptions& o, RunReport& report, bool merge_only)
      : job_(job), plan_(plan), o_(o), report_(report), cache_dir_(o.results_root + "/cache"),
        progress_(plan, o.progress_bar), merge_only_(merge_only) {
    find_needed();
  }

  void execute(int id) {
    const Artifact& a = plan_.nodes[id];
    ArtifactRecord& rec = report_.records[id];
    if (stopped_) {
      rec.status = ArtifactStatus::skipped;
      rec.error = "not started: the run stopped at a file it could not write";
      progress_.finished(a, rec);
      return;
    }
    for (int d : a.deps) {
      const ArtifactStatus s = report_.records[d].status;
      if (s != ArtifactStatus::done && s != ArtifactStatus::cached) {
        rec.status = ArtifactStatus::skipped;
        rec.error = "needs " + plan_.nodes[d].label + ", which " + status_name(s);
        progress_.finished(a, rec);
        return;
      }
    }
    const auto t0 = std::chrono::steady_clock::now();
    try {
      if (!needed_[id]) {
        // Everything downstream of it is in the cache already: nothing to
        // compute. Its cached file, where it has one, is still listed.
        if (a.kind == ArtifactKind::report) copy_cached_report(a, rec);
        list_cached_file(a, rec);
        rec.status = ArtifactStatus::cached;
        rec.seconds = seconds_since(t0);
        progress_.finished(a, rec);
        return;
      }
      switch (a.kind) {
        case ArtifactKind::table: table(a, rec, false); break;
        case ArtifactKind::alias: table(a, rec, true); break;
        case ArtifactKind::bvh: bvh(a, rec); break;
        case ArtifactKind::tile: tile(a, rec); break;
        case ArtifactKind::merge: merge(a, rec); break;
        case ArtifactKind::report: report(a, rec); break;
      }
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

 private:
  // What this run must compute: tiles not in the cache, reports not in the
  // cache, every merge, and the tables, alias maps and geometry those need.
  // A warm rerun thus reads tiles and writes images, and builds nothing.
  void find_needed() {
    needed_.assign(plan_.nodes.size(), false);
    for (const Artifact& a : plan_.nodes) {
      if (a.kind == ArtifactKind::tile) needed_[a.id] = !read_tiles(tile_path(cache_dir_, a.key), a.rects).has_value();
      if (a.kind == ArtifactKind::merge) needed_[a.id] = true;
      if (a.kind == ArtifactKind::report) needed_[a.id] = !folder_sealed(report_cache(a));
    }
    for (int i = static_cast<int>(plan_.nodes.size()) - 1; i >= 0; --i) {
      const Artifact& a = plan_.nodes[i];
      if (!needed_[i] || a.kind == ArtifactKind::merge) continue;
      for (int d : a.deps) needed_[d] = true;
    }
  }

  std::string report_cache(const Artifact& a) const { return cache_dir_ + "/report/" + a.key.hex(); }

  // A table's, alias maps' or tile group's file in the cache, as the
  // manifest's output of an artifact this run did not need, if it is there.
  void list_cached_file(const Artifact& a, ArtifactRecord& rec) const {
    std::string file;
    if (a.kind == ArtifactKind::table || a.kind == ArtifactKind::alias) file = TableCache(cache_dir_).path_for(kind_name(a.kind), a.key);
    if (a.kind == ArtifactKind::tile) file = tile_path(cache_dir_, a.key);
    std::error_code ec;
    if (!file.empty() && std::filesystem::is_regular_file(file, ec)) rec.outputs = {file};
  }

  // The report's files, from the cache into <run>/reports/<kind>/.
  void copy_cached_report(const Artifact& a, ArtifactRecord& rec) {
    const std::string out_dir = run_dir(o_, job_) + "/reports/" + a.scene;
    std::vector<std::filesystem::path> files;
    for (const auto& e : std::filesystem::directory_iterator(report_cache(a)))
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

  const LoadedMaterial& material(const std::string& file) {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = materials_.find(file);
    if (it == materials_.end()) it = materials_.emplace(file, load_material_file(file)).first;
    return it->second;
  }

  void table(const Artifact& a, ArtifactRecord& rec, bool alias) {
    const Resolution res = *parse_resolution(a.resolution);
    const TableArtifact t = TableCache(cache_dir_).get(material(a.material_file).material,
                                                       default_channels()[a.channel_index], res, alias);
    if (!t.notes.empty()) std::cerr << "nefbm: " << t.notes << "\n";
    const bool cached = alias ? t.alias_cached : t.table_cached;
    rec.status = cached ? ArtifactStatus::cached : ArtifactStatus::done;
    rec.outputs = {alias ? t.alias_path : t.table_path};
  }

  // How the scene of a (a geometry or merge artifact) is assembled.
  AssemblyOptions assembly_options(const Artifact& a) const {
    AssemblyOptions ao;
    ao.catalog_dir = o_.catalog_dir;
    ao.cache_dir = cache_dir_;
    ao.alias_maps = a.alias;
    ao.resolution_of = [this, &pt = plan_.points[a.point_index]](const std::string& id) { return resolution_for(job_, pt, id); };
    return ao;
  }

  void bvh(const Artifact& a, ArtifactRecord& rec) {
    const SceneJob& sj = job_.scenes[a.scene_index];
    const AssemblyOptions ao = assembly_options(a);
    auto scene = std::make_shared<AssembledScene>(assemble_scene(sj.spec, ao));
    std::lock_guard<std::mutex> lock(mutex_);
    scenes_[a.id] = std::move(scene);
    rec.status = ArtifactStatus::done;
  }

  std::shared_ptr<AssembledScene> scene_of(int bvh_id) {
    std::lock_guard<std::mutex> lock(mutex_);
    return scenes_.at(bvh_id);
  }

  RenderSettings settings(const Artifact& a) const {
    const SceneJob& sj = job_.scenes[a.scene_index];
    const SweepPoint& pt = plan_.points[a.point_index];
    RenderSettings s;
    s.strategy = sj.sampling;
    s.spp = pt.spp > 0 ? pt.spp : sj.spp;
    s.max_depth = sj.max_depth;
    s.seed = job_.seed;
    s.clamp_luminance = sj.clamp_luminance;
    return s;
  }

  void tile(const Artifact& a, ArtifactRecord& rec) {
    const std::string path = tile_path(cache_dir_, a.key);
    rec.outputs = {path};
    std::string problem;
    if (read_tiles(path, a.rects, &problem)) {
      rec.status = ArtifactStatus::cached;
      return;
    }
    if (merge_only_) throw std::runtime_error("tile not rendered yet (" + problem + "): run every shard first");
    const std::shared_ptr<AssembledScene> s = scene_of(a.bvh);
    const Camera camera(s->spec.camera, s->spec.image);
    const SceneJob& sj = job_.scenes[a.scene_index];
    std::vector<TileResult> results;
    if (sj.target_rel_error > 0.0) {
      // Error-targeted: each tile's convergence goes into a JSON beside the
      // checkpoint, written first, so a checkpoint never lacks it.
      nlohmann::ordered_json j = nlohmann::ordered_json::array();
      for (const TileRect& r : a.rects) {
        TileConvergence c;
        results.push_back(render_tile_to_error(*s->scene, camera, settings(a), r, sj.target_rel_error, sj.max_spp, c));
        j.push_back({{"rect", {r.x0, r.y0, r.x1, r.y1}}, {"spp", c.spp}, {"mean", c.mean}, {"variance", c.variance},
                     {"rel_error", c.rel_error}, {"target", sj.target_rel_error}, {"stopped", c.stopped}});
      }
      write_file_atomically(tile_convergence_path(path), j.dump(1) + "\n");
      rec.outputs.push_back(tile_convergence_path(path));
    } else {
      for (const TileRect& r : a.rects) results.push_back(render_tile(*s->scene, camera, settings(a), r));
    }
    write_tiles(path, results);
    rec.status = ArtifactStatus::done;
  }

  std::string image_path(const Artifact& a) const {
    std::string p = run_dir(o_, job_) + "/" + a.scene;
    if (!a.point.empty()) p += "/" + a.point;
    return p + "/image.exr";
  }

  void merge(const Artifact& a, ArtifactRecord& rec) {
    const SceneJob& sj = job_.scenes[a.scene_index];
    Film film(sj.spec.image.width, sj.spec.image.height);
    RenderCounters total;
    for (int d : a.deps) {
      const Artifact& t = plan_.nodes[d];
      std::string problem;
      auto group = read_tiles(tile_path(cache_dir_, t.key), t.rects, &problem);
      if (!group) throw std::runtime_error(t.label + " unreadable: " + problem);
      for (const TileResult& tr : *group) {
        film.put(tr.rect, tr.pixels);
        total += tr.counters;
      }
    }
    const RenderSettings s = settings(a);
    const std::string out = image_path(a);
    const std::string preview = std::filesystem::path(out).replace_filename("preview.png").string();
    if (sj.target_rel_error > 0.0) {  // the tiles' convergence, gathered for the reports
      nlohmann::ordered_json tiles = nlohmann::ordered_json::array();
      for (int d : a.deps) {
        const nlohmann::ordered_json j = nlohmann::ordered_json::parse(
            read_text_file(tile_convergence_path(tile_path(cache_dir_, plan_.nodes[d].key)), kMaxDataFileBytes));
        for (const auto& t : j) tiles.push_back(t);
      }
      write_file_atomically(std::filesystem::path(out).replace_filename("tiles.json").string(), tiles.dump(1) + "\n");
    }
    const std::string spp = sj.target_rel_error > 0.0 ? "adaptive, at most " + std::to_string(sj.max_spp) : std::to_string(s.spp);
    std::vector<std::pair<std::string, std::string>> header{
        {"nefbm.job", job_.job}, {"nefbm.scene", sj.file},
        {"nefbm.materials", materials_header(material_labels(sj.spec, assembly_options(a)))}, {"nefbm.spp", spp},
        {"nefbm.seed", std::to_string(s.seed)}, {"nefbm.sampling", strategy_name(s.strategy)},
        {"nefbm.max_depth", std::to_string(s.max_depth)}, {"nefbm.samples", std::to_string(total.samples)},
        {"nefbm.nonfinite_rejected", std::to_string(total.nonfinite)}};
    // A clamped image is biased: it says so, and by how much it was allowed.
    if (sj.clamp_luminance > 0.0) header.push_back({"nefbm.clamp", shortest_text(sj.clamp_luminance)});  // W/(sr m^2)
    const size_t saturated = write_render_outputs(out, preview, film, std::move(header));
    // spp: a number, or null for an error-targeted render (each tile its own, up to max_spp).
    nlohmann::ordered_json fields = {{"scene", sj.name}, {"point", a.point}};
    fields["spp"] = sj.target_rel_error > 0.0 ? nlohmann::ordered_json() : nlohmann::ordered_json(s.spp);
    if (sj.target_rel_error > 0.0) fields["target_rel_error"] = sj.target_rel_error, fields["max_spp"] = sj.max_spp;
    fields["sampling"] = strategy_name(s.strategy);
    write_render_stats(std::filesystem::path(out).replace_filename("render.json").string(), film, total, saturated,
                       fields);
    rec.outputs = {out, preview, std::filesystem::path(out).replace_filename("render.json").string()};
    rec.status = ArtifactStatus::done;
  }

  void report(const Artifact& a, ArtifactRecord& rec) {
    ReportContext ctx;
    ctx.job = &job_;
    ctx.spec = &job_.reports[a.report_index];
    ctx.run_dir = run_dir(o_, job_);
    ctx.cache_dir = cache_dir_;
    ctx.catalog_dir = o_.catalog_dir;
    for (int d : a.deps) {
      const Artifact& t = plan_.nodes[d];
      if (t.kind == ArtifactKind::merge) {
        const std::string img = image_path(t);
        const SweepPoint& pt = plan_.points[t.point_index];
        ctx.renders.push_back({&job_.scenes[t.scene_index], t.point, pt.has_resolution ? pt.resolution.str() : "",
                               settings(t).spp, img,
                               std::filesystem::path(img).replace_filename("preview.png").string(),
                               std::filesystem::path(img).replace_filename("render.json").string()});
      }
    }
    for (const auto& [scene, bvh] : a.report_scenes) ctx.scenes.push_back({&job_.scenes[scene], scene_of(bvh), plan_.nodes[bvh].key});
    for (const std::array<int, 3>& set : a.table_sets) {
      MaterialTables mt;
      for (int c = 0; c < 3; ++c) {
        const Artifact& t = plan_.nodes[set[c]];
        mt.file = t.material_file;
        mt.material = &material(t.material_file).material;
        mt.channels[c] = TableCache(cache_dir_).get(*mt.material, default_channels()[c], *parse_resolution(t.resolution),
                                                    t.kind == ArtifactKind::alias);
      }
      ctx.materials.push_back(std::move(mt));
    }
    name_materials(ctx.materials);
    // No create_directories first: its error would be no WriteError, so a full
    // disk would not stop the run; the report's first write creates the folder.
    const std::string cache = report_cache(a);
    write_report(ctx, cache);
    seal_folder(cache);
    copy_cached_report(a, rec);
    rec.status = ArtifactStatus::done;
  }

  const JobSpec& job_;
  const Plan& plan_;
  const RunOptions& o_;
  RunReport& report_;
  std::string cache_dir_;
  Progress progress_;
  bool merge_only_;
  std::mutex mutex_;
  std::map<std::string, LoadedMaterial> materials_;
  std::map<int, std::shared_ptr<AssembledScene>> scenes_;
  std::vector<bool> needed_;
  std::atomic<bool> stopped_{false};  // a write failed: no artifact starts after it
};

// A graph node's body: runs one artifact; failures are recorded, not thrown,
// so one branch failing leaves the rest of the graph running.
struct ArtifactBody {
  Runner* runner;
  int id;
  void operator()(const tbb::flow::continue_msg&) const { runner->execute(id); }
};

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
  Runner runner(job, plan, o, report, merge_only);
  tbb::flow::graph g;
  std::vector<std::unique_ptr<tbb::flow::continue_node<tbb::flow::continue_msg>>> nodes(plan.nodes.size());
  for (const Artifact& a : plan.nodes)
    nodes[a.id] = std::make_unique<tbb::flow::continue_node<tbb::flow::continue_msg>>(g, ArtifactBody{&runner, a.id});
  std::vector<int> roots;
  for (const Artifact& a : plan.nodes) {
    if (!nodes[a.id]) continue;
    int preds = 0;
    for (int d : a.deps)
      if (nodes[d]) {
        tbb::flow::make_edge(*nodes[d], *nodes[a.id]);
        ++preds;
      }
    if (preds == 0) roots.push_back(a.id);
  }
  for (int r : roots) nodes[r]->try_put(tbb::flow::continue_msg());
  g.wait_for_all();
  for (size_t i = 0; i < plan.nodes.size(); ++i)
    if (!nodes[i]) report.records[i].status = ArtifactStatus::cached;  // not needed by a merge: untouched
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
    nlohmann::ordered_json e = {{"id", a.id}, {"kind", kind_name(a.kind)}, {"label", a.label}, {"key", a.key.hex()},
                                {"inputs", a.deps}, {"seconds", rec.seconds}, {"status", status_name(rec.status)},
                                {"outputs", rec.outputs}};
    if (!rec.error.empty()) e["error"] = rec.error;
    j["artifacts"].push_back(e);
  }
  const std::string name = o.shard_count == 1 ? "manifest.json"
                                              : "manifest.shard-" + std::to_string(o.shard_index) + "-of-" +
                                                    std::to_string(o.shard_count) + ".json";
  write_file_atomically(r.run_dir + "/" + name, j.dump(1) + "\n");
}

}  // namespace nefbm
