#include "plan.h"

#include <algorithm>
#include <cmath>
#include <map>

#include <nlohmann/json.hpp>

#include "build_identity.h"
#include "catalog.h"
#include "render/scene_file.h"
#include "table_cache.h"
#include "tile_store.h"
#include "util/overloaded.h"

namespace nefbm {

const char* kind_name(ArtifactKind k) {
  switch (k) {
    case ArtifactKind::table: return "table";
    case ArtifactKind::alias: return "alias";
    case ArtifactKind::bvh: return "bvh";
    case ArtifactKind::tile: return "tile";
    case ArtifactKind::merge: return "merge";
    default: return "report";
  }
}

ChannelResolutions resolution_for(const JobSpec& job, const SweepPoint& p, const std::string& material_id) {
  if (p.has_resolution) return {p.resolution, p.resolution, p.resolution};
  if (auto it = job.auto_resolutions.find(material_id); it != job.auto_resolutions.end()) return it->second;
  const MaterialSelection* all = nullptr;
  for (const MaterialSelection& m : job.materials) {
    if (m.id == material_id) return m.resolution;
    if (m.all) all = &m;
  }
  if (all) return all->resolution;
  const Resolution d{40, 40, 80};
  return {d, d, d};
}

namespace {

// Each file once, in order.
std::vector<std::string> sorted_unique(std::vector<std::string> files) {
  std::sort(files.begin(), files.end());
  files.erase(std::unique(files.begin(), files.end()), files.end());
  return files;
}

std::vector<SweepPoint> sweep_points(const JobSpec& job) {
  std::vector<SweepPoint> points;
  const std::vector<std::optional<Resolution>> rs = job.sweep_resolution.empty()
      ? std::vector<std::optional<Resolution>>{std::nullopt}
      : std::vector<std::optional<Resolution>>(job.sweep_resolution.begin(), job.sweep_resolution.end());
  const std::vector<int> spps = job.sweep_spp.empty() ? std::vector<int>{0} : job.sweep_spp;
  for (const auto& r : rs)
    for (int spp : spps) {
      SweepPoint p;
      p.has_resolution = r.has_value();
      if (r) p.resolution = *r;
      p.spp = spp;
      if (r) p.name = "r" + r->str();
      if (spp > 0) p.name += (p.name.empty() ? "" : "_") + std::string("spp") + std::to_string(spp);
      points.push_back(p);
    }
  return points;
}

// Consecutive tiles are grouped so that a group holds at least kGroupSamples
// samples (its checkpoint, an atomic file, then costs little next to its
// rendering), but a scene keeps at least kMinGroups groups where it has that
// many tiles, for parallelism. The grouping depends only on the scene and spp,
// never on threads, so images stay bit-identical.
constexpr double kGroupSamples = 1 << 18;
constexpr size_t kMinGroups = 64;

std::vector<std::vector<TileRect>> group_tiles(const std::vector<TileRect>& tiles, int spp) {
  double samples = 0;
  for (const TileRect& t : tiles) samples += static_cast<double>(t.width()) * t.height() * spp;
  const double per_tile = samples / std::max<size_t>(1, tiles.size());
  size_t size = static_cast<size_t>(std::ceil(kGroupSamples / std::max(1.0, per_tile)));
  size = std::clamp<size_t>(size, 1, std::max<size_t>(1, tiles.size() / kMinGroups));
  std::vector<std::vector<TileRect>> groups;
  for (size_t i = 0; i < tiles.size(); i += size)
    groups.emplace_back(tiles.begin() + i, tiles.begin() + std::min(tiles.size(), i + size));
  return groups;
}

class Builder {
 public:
  Builder(const JobSpec& job, const PlanOptions& o) : job_(job), o_(o), catalog_dir_(o.catalog_dir) {}

  Plan build() {
    plan_.points = sweep_points(job_);
    int tile_counter = 0;
    for (size_t s = 0; s < job_.scenes.size(); ++s)
      for (size_t p = 0; p < plan_.points.size(); ++p) add_scene_point(static_cast<int>(s), static_cast<int>(p), tile_counter);
    for (size_t r = 0; r < job_.reports.size(); ++r) add_report(job_.reports[r], static_cast<int>(r));
    return std::move(plan_);
  }

 private:
  struct MaterialInfoLite {
    std::string id, file;
    LoadedMaterial loaded;
  };

  const MaterialInfoLite& material_by_file(const std::string& file) {
    auto it = materials_.find(file);
    if (it == materials_.end()) it = materials_.emplace(file, MaterialInfoLite{"", file, load_material_file(file)}).first;
    it->second.id = it->second.loaded.material.id();
    return it->second;
  }

  int add(Artifact a) {
    const std::string k = std::string(kind_name(a.kind())) + a.key.hex();
    if (auto it = by_key_.find(k); it != by_key_.end()) return it->second;
    a.id = static_cast<int>(plan_.nodes.size());
    by_key_[k] = a.id;
    plan_.nodes.push_back(std::move(a));
    return plan_.nodes.back().id;
  }

  // The table (and, when asked, alias) nodes for one material at its resolutions.
  std::vector<int> tabulate(const MaterialInfoLite& m, const ChannelResolutions& res, bool alias) {
    std::vector<int> ids;
    for (int c = 0; c < 3; ++c) {
      const Channel& ch = default_channels()[c];
      Artifact t;
      t.key = TableCache::table_key(m.loaded.material, ch, res[c]);
      t.label = "table " + m.id + " " + ch.name + " " + res[c].str();
      t.payload = Artifact::Table{m.id, m.file, c, res[c]};
      const int tid = add(t);
      ids.push_back(tid);
      if (alias) {
        Artifact a;
        a.key = TableCache::alias_key(plan_.nodes[tid].key);
        a.label = "alias " + m.id + " " + ch.name + " " + res[c].str();
        a.deps = {tid};
        a.payload = Artifact::Alias{*plan_.nodes[tid].as<Artifact::Table>()};  // the table as first planned
        ids.push_back(add(a));
      }
    }
    return ids;
  }

  // The scene geometry (with its tables, and alias maps when asked) of scene
  // s at sweep point p.
  int geometry(int s, int p, bool alias) {
    const SceneJob& sj = job_.scenes[s];
    const SweepPoint& pt = plan_.points[p];
    Artifact bvh;
    bvh.payload = Artifact::Bvh{s, p, alias};
    Hasher h;
    // The bytes of the scene file and of its meshes, textures and environment
    // map: a scene rendered from a changed file (or two equal scene files whose
    // relative paths name different files) never reuses the other's tiles.
    const Hash128 content = content_of(sj.spec);
    h.add(std::string_view("bvh")).add(content.lo).add(content.hi).add(static_cast<uint64_t>(alias));
    h.add(static_cast<uint64_t>(sj.values));
    for (const ObjectSpec& o : sj.spec.objects) {
      if (o.material.lambert) continue;
      const MaterialInfoLite& m = material_by_file(material_file(o.material));
      const std::vector<int> deps = tabulate(m, resolution_for(job_, pt, m.id), alias);
      for (int d : deps) {
        bvh.deps.push_back(d);
        h.add(plan_.nodes[d].key.lo).add(plan_.nodes[d].key.hi);
      }
    }
    std::sort(bvh.deps.begin(), bvh.deps.end());
    bvh.deps.erase(std::unique(bvh.deps.begin(), bvh.deps.end()), bvh.deps.end());
    bvh.key = h.digest();
    bvh.label = "bvh " + sj.name + (pt.name.empty() ? "" : "/" + pt.name) + (alias ? "" : " (no alias maps)") +
                (sj.values == BrdfValues::model ? " (model values)" : "");
    return add(bvh);
  }

  // scene_content_hash, read once a scene file however many scenes, sweep
  // points and reports share it.
  const Hash128& content_of(const SceneSpec& spec) {
    auto it = scene_content_.find(spec.file);
    if (it == scene_content_.end()) it = scene_content_.emplace(spec.file, scene_content_hash(spec)).first;
    return it->second;
  }

  std::string material_file(const MaterialRef& ref) {
    return ref.catalog_id.empty() ? ref.file : catalog().find(ref.catalog_id, ref.where, ref.field).path;
  }

  void add_scene_point(int s, int p, int& tile_counter) {
    const SceneJob& sj = job_.scenes[s];
    const SweepPoint& pt = plan_.points[p];
    const int bvh_id = geometry(s, p, needs_alias_maps(sj.sampling));
    const int spp = pt.spp > 0 ? pt.spp : sj.spp;
    const std::string where = sj.name + (pt.name.empty() ? "" : "/" + pt.name);
    Artifact merge;
    merge.payload = Artifact::Merge{s, p};
    merge.label = "merge " + where;
    Hasher mh;
    // Where it writes, too: two scenes of equal content share their tiles,
    // never their image.
    mh.add(std::string_view("merge")).add(std::string_view(where));
    const std::vector<TileRect> tiles = make_tiles(sj.spec.image.width, sj.spec.image.height, sj.tile);
    const std::vector<std::vector<TileRect>> groups = group_tiles(tiles, spp);
    for (size_t t = 0; t < groups.size(); ++t, ++tile_counter) {
      Artifact tile;
      tile.payload = Artifact::TileGroup{s, p, bvh_id, static_cast<int>(t), groups[t]};
      tile.deps = {bvh_id};
      Hasher th;
      th.add(std::string_view("tile")).add(static_cast<uint64_t>(kRenderVersion)).add(build_identity());
      th.add(plan_.nodes[bvh_id].key.lo).add(plan_.nodes[bvh_id].key.hi);
      th.add(static_cast<uint64_t>(spp)).add(static_cast<uint64_t>(sj.sampling)).add(static_cast<uint64_t>(sj.max_depth));
      th.add(static_cast<uint64_t>(sj.sampler)).add(static_cast<uint64_t>(error_replicates(sj)));
      th.add(job_.seed).add(sj.target_rel_error).add(static_cast<uint64_t>(sj.max_spp)).add(sj.clamp_luminance);
      for (const TileRect& r : groups[t])
        for (int v : {r.x0, r.y0, r.x1, r.y1}) th.add(static_cast<uint64_t>(v));
      tile.key = th.digest();
      tile.label = "tile " + where + " #" + std::to_string(t);
      mh.add(tile.key.lo).add(tile.key.hi);
      const bool mine = tile_counter % o_.shard_count == o_.shard_index;
      if (!mine) continue;
      merge.deps.push_back(add(tile));
    }
    merge.key = mh.digest();
    // A shard renders its tiles only; `nefbm merge` assembles the images.
    if (o_.shard_count == 1) merges_[{s, p}] = add(merge);
  }

  // Every material the job names (its materials: entries), by file.
  std::vector<std::string> job_material_files() {
    std::vector<std::string> files;
    for (const MaterialSelection& m : job_.materials) {
      if (m.all)
        for (const CatalogEntry& e : catalog().entries()) files.push_back(e.path);
      else if (!m.file.empty())
        files.push_back(m.file);
      else
        files.push_back(catalog().find(m.id, m.where, "materials.id").path);
    }
    return sorted_unique(std::move(files));
  }

  std::vector<std::string> material_files_of(const SceneJob& sj) {
    std::vector<std::string> files;
    for (const ObjectSpec& o : sj.spec.objects)
      if (!o.material.lambert) files.push_back(material_file(o.material));
    return files;
  }

  // Every tabulated material the job's scenes render.
  std::vector<std::string> scene_material_files() {
    std::vector<std::string> files;
    for (const SceneJob& sj : job_.scenes)
      for (const std::string& f : material_files_of(sj)) files.push_back(f);
    return sorted_unique(std::move(files));
  }

  // What a report writes (its files, columns, flags and captions) changes with
  // the code, not only with its inputs: a cached report of another version is
  // never copied into a run. 2: table flags at every angle to 85 deg, numbers
  // as numbers in fits and render.json, bytes with alias maps in sweep.csv,
  // the stability report at every rendered resolution. 3: JSON tables typed
  // by column (ids as text, integers as integers), the energy balance's last
  // bounce as and_later, the worst firefly as three columns, angles that do
  // not exist empty.
  static constexpr uint64_t kReportFormatVersion = 3;

  // What each report kind reads:
  //   energy, brdf: the tables of the job's materials (else of its scenes');
  //   stability:    every render, and the tables and alias maps of the scenes' materials at
  //                 every resolution they render with;
  //   convergence:  the geometry, with alias maps, of its scenes;
  //   sweep:        the tables of the job's and its scenes' materials at every
  //                 swept resolution, and every render;
  //   catalog:      the renders of the for_each_material scenes.
  // Reports read renders, so a sharded run writes none: `nefbm merge` does.
  void add_report(const ReportSpec& spec, int index) {
    if (o_.shard_count != 1) return;
    Artifact r;
    Artifact::Report report;
    report.report_index = index;
    r.label = "report " + spec.kind;
    Hasher h;
    h.add(std::string_view("report")).add(kReportFormatVersion).add(std::string_view(spec.kind)).add(report_options(spec));
    const SweepPoint none;
    const auto tables_of = [&](const std::vector<std::string>& files, bool alias, const SweepPoint& pt) {
      for (const std::string& f : files) {
        const MaterialInfoLite& m = material_by_file(f);
        const std::vector<int> ids = tabulate(m, resolution_for(job_, pt, m.id), alias);
        r.deps.insert(r.deps.end(), ids.begin(), ids.end());
        // tabulate lists R, G, B, each table followed by its alias map when asked.
        const size_t step = alias ? 2 : 1, last = alias ? 1 : 0;
        const std::array<int, 3> set{ids[last], ids[step + last], ids[2 * step + last]};
        if (std::find(report.table_sets.begin(), report.table_sets.end(), set) == report.table_sets.end())
          report.table_sets.push_back(set);
      }
    };
    std::vector<std::string> materials = job_material_files();
    if (materials.empty()) materials = scene_material_files();
    if (spec.kind == "energy") {
      tables_of(materials, true, none);
      for (const auto& [sp, id] : merges_) r.deps.push_back(id);  // the renders' energy balance
    }
    if (spec.kind == "brdf") tables_of(materials, false, none);
    if (spec.kind == "stability") {
      for (const SweepPoint& pt : plan_.points) tables_of(scene_material_files(), true, pt);  // every resolution rendered
      for (const auto& [sp, id] : merges_) r.deps.push_back(id);
    }
    if (spec.kind == "sweep") {
      std::vector<std::string> swept = job_material_files(), rendered = scene_material_files();
      swept.insert(swept.end(), rendered.begin(), rendered.end());
      swept = sorted_unique(std::move(swept));
      for (const SweepPoint& pt : plan_.points) tables_of(swept, false, pt);
      for (const auto& [sp, id] : merges_) r.deps.push_back(id);
    }
    if (spec.kind == "catalog")
      for (const auto& [sp, id] : merges_)
        if (!job_.scenes[sp.first].material_override.empty() && sp.second == 0) r.deps.push_back(id);
    if (spec.kind == "convergence") {
      // It renders with the job's seed and each scene's depth, under the
      // scene's name, against a reference of the scene's reference_spp.
      h.add(job_.seed);
      for (int s : convergence_scenes(spec)) {
        const SceneJob& sj = job_.scenes[s];
        const int bvh = geometry(s, 0, true);
        r.deps.push_back(bvh);
        report.scenes.emplace_back(s, bvh);
        h.add(std::string_view(sj.name)).add(static_cast<uint64_t>(sj.max_depth));
        h.add(static_cast<uint64_t>(sj.reference_spp ? *sj.reference_spp : 0));
        tables_of(material_files_of(sj), false, plan_.points[0]);  // a furnace's analytic answer
      }
    }
    std::sort(r.deps.begin(), r.deps.end());
    r.deps.erase(std::unique(r.deps.begin(), r.deps.end()), r.deps.end());
    for (int d : r.deps) h.add(plan_.nodes[d].key.lo).add(plan_.nodes[d].key.hi);
    r.key = h.digest();
    r.payload = std::move(report);
    add(r);
  }

  std::vector<int> convergence_scenes(const ReportSpec& spec) const {
    std::vector<int> out;
    for (size_t s = 0; s < job_.scenes.size(); ++s)
      if (convergence_covers(spec, job_.scenes[s])) out.push_back(static_cast<int>(s));
    return out;
  }

  static std::string report_options(const ReportSpec& r) {
    std::string o;
    for (const std::string& s : r.scenes) o += s + ",";
    for (Strategy s : r.strategies) o += std::string(strategy_name(s)) + ",";
    for (SamplerKind k : r.samplers) o += std::string(sampler_name(k)) + ",";
    o += std::to_string(r.max_spp) + "," + std::to_string(r.reference_spp) + ",";
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.17g,%.17g", r.albedo_error, r.max_theta_deg);
    return o + buf;
  }

  const JobSpec& job_;
  const PlanOptions& o_;
  const Catalog& catalog() const { return shared_catalog(catalog_dir_); }
  std::string catalog_dir_;
  Plan plan_;
  std::map<std::string, int> by_key_;
  std::map<std::string, MaterialInfoLite> materials_;
  std::map<std::string, Hash128> scene_content_;  // by scene file
  std::map<std::pair<int, int>, int> merges_;  // (scene, point) -> merge id
};

}  // namespace

Plan make_plan(const JobSpec& job, const PlanOptions& o) { return Builder(job, o).build(); }

std::string plan_json(const JobSpec& job, const Plan& plan) {
  nlohmann::ordered_json out = {{"nodes", nlohmann::ordered_json::array()}, {"edges", nlohmann::ordered_json::array()}};
  for (const Artifact& a : plan.nodes) {
    nlohmann::ordered_json n = {{"id", a.id}, {"kind", kind_name(a.kind())}, {"label", a.label}, {"key", a.key.hex()}};
    const auto scene_point = [&](int scene, int point) {
      n["scene"] = job.scenes[scene].name;
      if (const std::string& name = plan.points[point].name; !name.empty()) n["sweep_point"] = name;
    };
    // An Alias is a Table: it shows the same fields.
    std::visit(Overloaded{[&](const Artifact::Table& t) {
                            n["material"] = t.material;
                            n["channel"] = default_channels()[t.channel_index].name;
                            n["resolution"] = t.resolution.str();
                          },
                          [&](const Artifact::Bvh& b) { n["scene"] = job.scenes[b.scene_index].name; },
                          [&](const Artifact::TileGroup& t) {
                            scene_point(t.scene_index, t.point_index);
                            n["tile"] = t.index;
                            n["tiles"] = t.rects.size();
                          },
                          [&](const Artifact::Merge& m) { scene_point(m.scene_index, m.point_index); },
                          [&](const Artifact::Report& r) { n["report"] = job.reports[r.report_index].kind; }},
               a.payload);
    out["nodes"].push_back(n);
    for (int d : a.deps) out["edges"].push_back({d, a.id});
  }
  return out.dump();
}

}  // namespace nefbm
