#include "job_spec.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "catalog.h"
#include "io/material_file.h"
#include "io/path_rules.h"
#include "io/yaml_field.h"
#include "render/scene_file.h"

namespace nefbm {

namespace {

const std::vector<std::string> kRootKeys{"job", "seed", "materials", "scenes", "sweep", "reports", "compare_to"};
const std::vector<std::string> kMaterialKeys{"id", "all", "file", "resolution"};
const std::vector<std::string> kSceneKeys{"scene", "name", "spp", "time_budget_s", "target_rel_error", "max_spp", "sampling", "sampler", "variance",
                                          "brdf_values", "max_depth", "tile", "reference", "clamp", "for_each_material"};
const std::vector<std::string> kSweepKeys{"resolution", "spp"};
const std::vector<std::string> kChannels{"R", "G", "B"};

void refuse_unknown_keys(const YamlField& map, const std::vector<std::string>& known) {
  for (const std::string& key : map.keys()) {
    if (std::find(known.begin(), known.end(), key) != known.end()) continue;
    std::string list, hint;
    for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
    if (auto like = resembles(key, known)) hint = "; did you mean '" + *like + "'?";
    throw InputError(map.key_location(key), map.path().empty() ? excerpt(key) : map.path() + "." + excerpt(key),
                     "unknown key (known: " + list + ")" + hint);
  }
}

// A name that names an output folder (a job's, a scene's): letters, digits,
// '-' and '_', at most kMaxNameBytes of them.
const std::string kFolderNameRule =
    "a name of letters, digits, '-' and '_', not starting with '-', at most " + std::to_string(kMaxNameBytes) + " of them";
// Names the results layout gives its own folders (jobs/README.md, "Results"):
// <results>/cache beside the jobs, and <run>/reports, <run>/budget,
// <run>/slurm and <run>/compare beside the scenes.
const std::vector<std::string> kReservedJobNames{"cache"};
const std::vector<std::string> kReservedSceneNames{"reports", "budget", "slurm", "compare"};

void refuse_reserved(const YamlField& f, const std::string& name, const std::vector<std::string>& reserved,
                     const std::string& what) {
  if (std::find(reserved.begin(), reserved.end(), name) != reserved.end())
    f.fail("'" + name + "' is the name of the results' own " + name + " folder beside " + what +
           "; give another name");
}

bool is_folder_name(const std::string& n) {
  return !n.empty() && n.size() <= kMaxNameBytes && n.front() != '-' &&
         n.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789-_") == std::string::npos;
}

Resolution resolution(const YamlField& f) {
  const std::string t = f.text();
  if (auto r = parse_resolution(t)) return *r;
  f.fail("expected MxNxR with each extent in 1.." + std::to_string(kMaxResolutionExtent) + " (e.g. 40x40x80), got '" + t + "'");
}

ChannelResolutions channel_resolutions(const YamlField& f) {
  if (f.is_scalar()) {
    const Resolution r = resolution(f);
    return {r, r, r};
  }
  f.expect_map();
  refuse_unknown_keys(f, kChannels);
  ChannelResolutions out;
  for (int c = 0; c < 3; ++c) out[c] = resolution(f.require(kChannels[c]));
  return out;
}

MaterialSelection material(const YamlField& f, const std::string& job_dir, const std::string& catalog_dir) {
  f.expect_map();
  refuse_unknown_keys(f, kMaterialKeys);
  MaterialSelection m;
  m.where = f.location();
  const auto id = f.find("id");
  const auto all = f.find("all");
  const auto file = f.find("file");
  if (!!id + !!all + !!file != 1) f.fail("give exactly one of id: \"NNNN\", all: true or file: MATERIAL.yaml");
  if (id) {
    m.id = catalog_id(*id, "id");
    shared_catalog(catalog_dir).find(m.id, id->location(), id->path());
  } else if (file) {
    // Relative to the spec's folder and confined to its repository, like a
    // scene path; the file's own errors name the file.
    const std::filesystem::path p = spec_input_path(job_dir, file->text(), file->location(), file->path());
    std::error_code ec;
    if (!std::filesystem::is_regular_file(p, ec)) file->fail("no such material file: " + p.string());
    m.file = std::filesystem::absolute(p, ec).lexically_normal().string();
    m.id = load_material_file(m.file).material.id();
  } else {
    if (all->text() != "true") all->fail("only all: true is meaningful");
    m.all = true;
  }
  const YamlField res = f.require("resolution");
  if (res.is_scalar() && res.text() == "auto") {
    m.auto_resolution = true;
    const Resolution d{40, 40, 80};  // until resolve_auto_resolutions chooses
    m.resolution = {d, d, d};
  } else {
    m.resolution = channel_resolutions(res);
  }
  return m;
}

std::vector<SceneJob> scenes_of(const YamlField& f, const std::string& job_dir, const std::string& catalog_dir) {
  f.expect_map();
  refuse_unknown_keys(f, kSceneKeys);
  SceneJob s;
  s.where = f.location();
  const YamlField file = f.require("scene");
  // Paths in a spec are relative to the spec's own folder; a relative one
  // stays within the spec's repository (io/path_rules.h).
  const std::filesystem::path p = spec_input_path(job_dir, file.text(), file.location(), file.path());
  // With an error_code: a path the system refuses to look up (too long, a
  // symlink loop, no permission) is bad input too, not a filesystem_error.
  std::error_code ec;
  if (!std::filesystem::exists(p, ec))
    file.fail("no such scene file: " + p.string() + (ec ? " (" + ec.message() + ")" : ""));
  if (!std::filesystem::is_regular_file(p, ec)) file.fail("not a regular file: " + p.string());
  // Absolute and without `..`, so that a run from any folder and a merge
  // (which reads the job by its absolute path) name the scene alike.
  s.file = std::filesystem::absolute(p, ec).lexically_normal().string();
  if (const auto n = f.find("name")) {
    s.name = n->text();
    if (!is_folder_name(s.name)) n->fail("must be " + kFolderNameRule + " (it names the scene's output folder)");
    refuse_reserved(*n, s.name, kReservedSceneNames, "the scenes' folders");
  } else {
    s.name = p.stem().string();
    if (!is_folder_name(s.name))
      file.fail("the scene's name, its file name less .yaml ('" + s.name +
                "'), names its output folder and must be " + kFolderNameRule + "; give name: ...");
    refuse_reserved(file, s.name, kReservedSceneNames, "the scenes' folders (the scene's name is its file name less .yaml; give name: ...)");
  }
  s.spec = load_scene_file(s.file);
  for (const ObjectSpec& o : s.spec.objects)
    if (!o.material.catalog_id.empty())
      shared_catalog(catalog_dir).find(o.material.catalog_id, o.material.where, o.material.field);
  const auto budget = f.find("time_budget_s");
  const auto spp = f.find("spp");
  const auto target = f.find("target_rel_error");
  if ((budget ? 1 : 0) + (spp ? 1 : 0) + (target ? 1 : 0) > 1)
    (budget ? *budget : *target).fail("give one of spp, time_budget_s and target_rel_error");
  if (const auto cap = f.find("max_spp")) {
    if (!target) cap->fail("max_spp caps target_rel_error; with spp or time_budget_s it has no meaning");
    s.max_spp = cap->integer(1, kMaxSpp);
  }
  if (target) {
    s.target_rel_error = target->number();
    if (!(s.target_rel_error > 0.0) || s.target_rel_error >= 1.0) target->fail("must lie in (0, 1), e.g. 0.01");
    s.spp = s.max_spp;  // the cap: what the plan and the resource estimate assume
  } else if (budget) {
    s.time_budget_s = budget->number();
    if (!(s.time_budget_s > 0.0) || s.time_budget_s > 7 * 86400.0) budget->fail("must lie in (0, 604800] seconds");
    s.spp = 0;  // chosen by the run (see time_budget.h)
  } else {
    s.spp = f.require("spp").integer(1, kMaxSpp);
  }
  if (const auto v = f.find("sampling"))
    if (!parse_strategy(v->text(), s.sampling)) {
      std::string hint;
      if (auto like = resembles(v->text(), {"mis", "brdf", "light", "cosine"})) hint = "; did you mean '" + *like + "'?";
      v->fail("one of mis, brdf, light, cosine, got '" + v->text() + "'" + hint);
    }
  if (const auto v = f.find("brdf_values"))
    if (!parse_brdf_values(v->text(), s.values)) {
      std::string hint;
      if (auto like = resembles(v->text(), {"table", "model"})) hint = "; did you mean '" + *like + "'?";
      v->fail("one of table, model, got '" + v->text() + "'" + hint);
    }
  if (const auto v = f.find("sampler"))
    if (!parse_sampler(v->text(), s.sampler)) {
      std::string hint;
      if (auto like = resembles(v->text(), {"sobol", "independent"})) hint = "; did you mean '" + *like + "'?";
      v->fail("one of sobol, independent, got '" + v->text() + "'" + hint);
    }
  if (const auto v = f.find("variance")) {
    if (!parse_variance_source(v->text(), s.variance)) {
      std::string hint;
      if (auto like = resembles(v->text(), {"replicates", "samples"})) hint = "; did you mean '" + *like + "'?";
      v->fail("one of replicates, samples, got '" + v->text() + "'" + hint);
    }
    if (s.sampler == SamplerKind::independent && s.variance == VarianceSource::replicates)
      v->fail("replicates are for sampler: sobol; independent samples' own variance is already their mean's error");
    if (s.sampler == SamplerKind::sobol && s.variance == VarianceSource::samples && s.target_rel_error > 0.0)
      v->fail("target_rel_error under sobol needs variance: replicates (the samples' variance overstates the error)");
  }
  if (const auto v = f.find("max_depth")) s.max_depth = v->integer(1, kMaxPathDepth);
  if (const auto v = f.find("tile")) s.tile = v->integer(1, kMaxTile);
  if (const auto v = f.find("clamp")) {
    s.clamp_luminance = v->number();
    if (!(s.clamp_luminance > 0.0) || !std::isfinite(s.clamp_luminance)) v->fail("must be a luminance > 0 in W/(sr m^2)");
  }
  if (const auto r = f.find("reference")) {
    r->expect_map();
    refuse_unknown_keys(*r, {"spp"});
    s.reference_spp = r->require("spp").integer(1, kMaxSpp);
  }
  const auto each = f.find("for_each_material");
  if (!each) return {s};
  // all: every catalog material; or a list of ids.
  std::vector<std::string> ids;
  if (each->is_scalar()) {
    if (each->text() != "all") each->fail("give all, or a list of catalog ids");
    for (const CatalogEntry& e : shared_catalog(catalog_dir).entries()) ids.push_back(e.id);
  } else {
    each->expect_sequence(true);
    for (size_t i = 0; i < each->size(); ++i) {
      const YamlField id = (*each)[i];
      ids.push_back(catalog_id(id, ""));
      shared_catalog(catalog_dir).find(ids.back(), id.location(), id.path());
    }
  }
  std::vector<SceneJob> out;
  for (const std::string& id : ids) {
    SceneJob one = s;
    one.name = s.name + "-" + id;
    one.material_override = id;
    for (ObjectSpec& o : one.spec.objects)
      if (!o.material.lambert) o.material = MaterialRef{id, "", std::nullopt, o.material.where, o.material.field};
    out.push_back(std::move(one));
  }
  return out;
}

}  // namespace

const std::vector<std::string>& report_kinds() {
  static const std::vector<std::string> k{"energy", "convergence", "sweep", "stability", "catalog", "brdf"};
  return k;
}

namespace {

// A sequence of names each parsed by `parse`, none given twice.
template <class T>
std::vector<T> distinct_names(const YamlField& v, bool (*parse)(const std::string&, T&), const char* expected) {
  v.expect_sequence(true);
  std::vector<T> out;
  for (size_t i = 0; i < v.size(); ++i) {
    T x;
    if (!parse(v[i].text(), x)) v[i].fail(expected);
    if (std::find(out.begin(), out.end(), x) != out.end()) v[i].fail("given twice");
    out.push_back(x);
  }
  return out;
}

// The options each report kind reads, besides `kind`.
std::vector<std::string> report_keys(const std::string& kind) {
  if (kind == "convergence") return {"kind", "scenes", "strategies", "samplers", "max_spp", "reference_spp"};
  if (kind == "sweep") return {"kind", "albedo_error", "max_theta_deg"};
  return {"kind"};
}

ReportSpec report(const YamlField& f) {
  ReportSpec r;
  r.where = f.location();
  const YamlField kind = f.is_scalar() ? f : f.require("kind");
  r.kind = kind.text();
  const auto& kinds = report_kinds();
  if (std::find(kinds.begin(), kinds.end(), r.kind) == kinds.end()) {
    std::string list, hint;
    for (const std::string& k : kinds) list += (list.empty() ? "" : ", ") + k;
    if (auto like = resembles(r.kind, kinds)) hint = "; did you mean '" + *like + "'?";
    kind.fail("unknown report '" + r.kind + "' (known: " + list + ")" + hint);
  }
  if (f.is_scalar()) return r;
  f.expect_map();
  refuse_unknown_keys(f, report_keys(r.kind));
  if (const auto v = f.find("scenes")) {
    v->expect_sequence(true);
    for (size_t i = 0; i < v->size(); ++i) {
      r.scenes.push_back((*v)[i].text());
      r.scenes_at.emplace_back((*v)[i].location(), (*v)[i].path());
    }
  }
  if (const auto v = f.find("strategies")) r.strategies = distinct_names<Strategy>(*v, parse_strategy, "one of mis, brdf, light, cosine");
  if (const auto v = f.find("samplers")) r.samplers = distinct_names<SamplerKind>(*v, parse_sampler, "one of sobol, independent");
  if (const auto v = f.find("max_spp")) {
    r.max_spp = v->integer(1, 1 << 16);
    if ((r.max_spp & (r.max_spp - 1)) != 0) v->fail("must be a power of two (the levels are 1, 2, 4, ..., max_spp)");
  }
  if (const auto v = f.find("reference_spp")) r.reference_spp = v->integer(1, kMaxSpp);
  if (const auto v = f.find("albedo_error")) {
    r.albedo_error = v->number();
    if (!(r.albedo_error > 0.0) || r.albedo_error >= 1.0) v->fail("must lie in (0, 1), e.g. 0.01 for 1 percent");
  }
  if (const auto v = f.find("max_theta_deg")) {
    r.max_theta_deg = v->number();
    if (!(r.max_theta_deg >= 0.0) || r.max_theta_deg > 89.9) v->fail("must lie in [0, 89.9] degrees");
  }
  return r;
}

}  // namespace

namespace {

// What a report needs from the rest of the job.
void check_reports(const JobSpec& j) {
  for (const ReportSpec& r : j.reports) {
    const auto fail = [&](const std::string& why) { throw InputError(r.where, "reports." + r.kind, why); };
    if (r.kind == "sweep" && j.sweep_resolution.empty()) fail("needs a sweep over resolution (sweep: {resolution: [...]})");
    if (r.kind == "catalog" && std::none_of(j.scenes.begin(), j.scenes.end(), [](const SceneJob& s) { return !s.material_override.empty(); }))
      fail("needs a scene with for_each_material (the contact sheet shows its renders)");
    if ((r.kind == "stability" || r.kind == "convergence") && j.scenes.empty()) fail("needs at least one scene");
    std::vector<std::string> names;
    for (const SceneJob& s : j.scenes) names.push_back(s.name);
    for (size_t i = 0; i < r.scenes.size(); ++i) {
      const std::string& name = r.scenes[i];
      if (std::find(names.begin(), names.end(), name) != names.end()) continue;
      std::string hint;
      if (auto like = resembles(name, names)) hint = "; did you mean '" + *like + "'?";
      throw InputError(r.scenes_at[i].first, r.scenes_at[i].second, "no scene '" + name + "' in this job" + hint);
    }
  }
}

}  // namespace

JobSpec load_job_spec(const std::string& path, const std::string& catalog_dir) {
  const YamlField root = load_yaml_file(path);
  root.expect_root(kRootKeys, "a job spec");
  refuse_unknown_keys(root, kRootKeys);
  const std::string dir = std::filesystem::path(path).parent_path().string();
  JobSpec j;
  j.file = path;
  const YamlField name = root.require("job");
  j.job = name.text();
  if (!is_folder_name(j.job))
    name.fail("must be " + kFolderNameRule + " (it names the output folder)");
  refuse_reserved(name, j.job, kReservedJobNames, "the jobs' folders");
  if (const auto s = root.find("seed")) j.seed = static_cast<uint64_t>(s->integer(0, static_cast<int>(kMaxSeed)));
  if (const auto m = root.find("materials")) {
    m->expect_sequence(true);
    for (size_t i = 0; i < m->size(); ++i) {
      MaterialSelection sel = material((*m)[i], dir, catalog_dir);
      for (const MaterialSelection& other : j.materials)
        if (other.all == sel.all && other.id == sel.id)
          (*m)[i].fail((sel.all ? std::string("a second all: true") : "a second entry for id \"" + sel.id + "\"") +
                       ", also at line " + std::to_string(other.where.line) + "; give each material one entry");
      j.materials.push_back(std::move(sel));
    }
  }
  const YamlField scenes = root.require("scenes");
  scenes.expect_sequence(false);
  for (size_t i = 0; i < scenes.size(); ++i)
    for (SceneJob& s : scenes_of(scenes[i], dir, catalog_dir)) {
      for (const SceneJob& other : j.scenes)
        if (other.name == s.name)
          scenes[i].fail("a second scene named '" + s.name + "' (its output folder); give one of them name: ...");
      j.scenes.push_back(std::move(s));
    }
  if (const auto sw = root.find("sweep")) {
    sw->expect_map();
    refuse_unknown_keys(*sw, kSweepKeys);
    if (const auto r = sw->find("resolution")) {
      r->expect_sequence(true);
      for (size_t i = 0; i < r->size(); ++i) {
        const Resolution res = resolution((*r)[i]);
        if (std::find(j.sweep_resolution.begin(), j.sweep_resolution.end(), res) != j.sweep_resolution.end())
          (*r)[i].fail("given twice");
        j.sweep_resolution.push_back(res);
      }
    }
    if (const auto s = sw->find("spp")) {
      s->expect_sequence(true);
      for (size_t i = 0; i < s->size(); ++i) {
        const int spp = (*s)[i].integer(1, kMaxSpp);
        if (std::find(j.sweep_spp.begin(), j.sweep_spp.end(), spp) != j.sweep_spp.end()) (*s)[i].fail("given twice");
        j.sweep_spp.push_back(spp);
      }
    }
  }
  if (const auto r = root.find("reports")) {
    r->expect_sequence(false);
    for (size_t i = 0; i < r->size(); ++i) {
      ReportSpec rep = report((*r)[i]);
      for (const ReportSpec& other : j.reports)
        if (other.kind == rep.kind) (*r)[i].fail("report '" + rep.kind + "' is given twice");
      j.reports.push_back(std::move(rep));
    }
  }
  if (const auto c = root.find("compare_to")) {
    j.compare_to = c->text();
    j.compare_to_where = c->location();
    if (j.compare_to != "previous" && (!is_folder_name(j.compare_to) || j.compare_to == "latest"))
      c->fail("must be previous (the newest earlier finished run of this job) or a run id, " + kFolderNameRule +
              ", other than latest");
  }
  check_reports(j);
  if (j.scenes.empty() && j.reports.empty()) scenes.fail("a job needs at least one scene or report");
  return j;
}

bool convergence_covers(const ReportSpec& r, const SceneJob& sj) {
  if (r.scenes.empty()) return sj.material_override.empty();
  return std::find(r.scenes.begin(), r.scenes.end(), sj.name) != r.scenes.end();
}

int error_replicates(const SceneJob& sj) {
  RenderSettings s;
  s.sampler = sj.sampler;
  s.variance = sj.variance;
  return error_replicates(s);
}

}  // namespace nefbm
