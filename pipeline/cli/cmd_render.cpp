// nefbm render: one scene to an EXR (beauty plus variance, albedo, normal,
// depth and sample-count layers) and a tone-mapped PNG preview beside it.

#include <chrono>
#include <filesystem>
#include <iostream>
#include <set>

#include <nlohmann/json.hpp>
#include <tbb/global_control.h>

#include "commands.h"
#include "io/path_rules.h"
#include "job_check.h"
#include "render/integrator.h"
#include "render/scene_file.h"
#include "render/tile_renderer.h"
#include "render_output.h"
#include "resource_caps.h"
#include "scene_assembly.h"
#include "util/error.h"

namespace nefbm::cli {

namespace {

struct RenderOptions {
  std::string scene, out, sampling = "mis", sampler = "sobol", variance, table = "40x40x80", values = "table";
  int spp = 16, max_depth = 5, threads = 0, tile = 32;
  uint64_t seed = 1;
  bool json = false;
};

void run(const RenderOptions& o, const GlobalOptions& g) {
  const auto t0 = std::chrono::steady_clock::now();
  AssemblyOptions ao;
  ao.catalog_dir = g.catalog_dir;
  ao.cache_dir = g.cache_dir();
  const Resolution res = parse_resolution_option(o.table, "--table");
  ao.resolution_of = [res](const std::string&) { return ChannelResolutions{res, res, res}; };
  Strategy strategy;
  if (!parse_strategy(o.sampling, strategy))
    throw InputError({"<command line>", 0, 0}, "--sampling", "one of mis, brdf, light, cosine; got '" + o.sampling + "'");
  ao.alias_maps = needs_alias_maps(strategy);
  if (!parse_brdf_values(o.values, ao.values))
    throw InputError({"<command line>", 0, 0}, "--values", "one of table, model; got '" + o.values + "'");
  SamplerKind sampler;
  if (!parse_sampler(o.sampler, sampler))
    throw InputError({"<command line>", 0, 0}, "--sampler", "one of sobol, independent; got '" + o.sampler + "'");
  VarianceSource variance = VarianceSource::replicates;
  if (!o.variance.empty()) {
    if (!parse_variance_source(o.variance, variance))
      throw InputError({"<command line>", 0, 0}, "--variance", "one of replicates, samples; got '" + o.variance + "'");
    if (sampler == SamplerKind::independent && variance == VarianceSource::replicates)
      throw InputError({"<command line>", 0, 0}, "--variance",
                       "replicates are for --sampler sobol; independent samples' own variance is already their mean's error");
  }
  if (o.spp < 1 || o.spp > kMaxSpp)
    throw InputError({"<command line>", 0, 0}, "--spp", "must lie in [1, " + std::to_string(kMaxSpp) + "], as in a job spec");
  if (o.max_depth < 1 || o.max_depth > kMaxPathDepth)
    throw InputError({"<command line>", 0, 0}, "--max-depth",
                     "must lie in [1, " + std::to_string(kMaxPathDepth) + "], as in a job spec");
  if (o.tile < 1 || o.tile > kMaxTile)
    throw InputError({"<command line>", 0, 0}, "--tile", "must lie in [1, " + std::to_string(kMaxTile) + "], as in a job spec");
  if (o.threads < 0) throw InputError({"<command line>", 0, 0}, "--threads", "must be 0 (all cores) or more");
  if (!has_extension(o.out, ".exr"))
    throw InputError({"<command line>", 0, 0}, "--out", "the image must be a .exr file");
  std::unique_ptr<tbb::global_control> limit;
  if (o.threads > 0) limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, o.threads);

  const SceneSpec spec = load_scene_file(o.scene);
  std::set<std::string> checked;
  check_scene_files(spec, checked);  // a bad mesh or image before any table is built
  if (const std::string w = unreachable_lights_warning(spec, strategy, spec.name); !w.empty())
    std::cerr << "nefbm: warning: " << w << "\n";
  std::set<std::string> tabulated;  // objects of one material share its tables
  for (const ObjectSpec& obj : spec.objects)
    if (!obj.material.lambert) tabulated.insert(obj.material.catalog_id.empty() ? "file " + obj.material.file : obj.material.catalog_id);
  check_caps(estimate_render(spec, res, static_cast<int>(tabulated.size()), o.spp, ao.alias_maps), ResourceCaps::from_environment(),
             {o.scene, 0, 0}, "render");
  // The image and its preview go where the user names them, into a folder that
  // exists; the cache stays within the results root (io/path_rules.h).
  named_output_file_path(o.out, {"<command line>", 0, 0}, "--out");
  named_output_file_path(std::filesystem::path(o.out).replace_extension(".png"), {"<command line>", 0, 0}, "--out");
  const AssembledScene a = assemble_scene(spec, ao);
  const auto t_ready = std::chrono::steady_clock::now();
  RenderSettings s;
  s.strategy = strategy;
  s.sampler = sampler;
  s.variance = variance;
  s.spp = o.spp;
  s.max_depth = o.max_depth;
  s.seed = o.seed;
  const Camera camera(a.spec.camera, a.spec.image);
  Film film(a.spec.image.width, a.spec.image.height);
  const RenderCounters total = TileRenderer(*a.scene, camera, s).render(film, o.tile);
  const auto t_done = std::chrono::steady_clock::now();
  const double render_s = std::chrono::duration<double>(t_done - t_ready).count();
  const double seconds = std::chrono::duration<double>(t_done - t0).count();
  ImageProvenance about;
  about.scene_file = std::filesystem::absolute(a.spec.file).lexically_normal().string();  // as a job's image says it
  about.materials = materials_header(a.material_names);
  about.settings = s;
  about.table = o.table;
  about.values = ao.values;
  about.counters = total;
  about.seconds = seconds;
  const size_t saturated =
      write_render_outputs(o.out, std::filesystem::path(o.out).replace_extension(".png").string(), film, exr_header(about));
  if (saturated > 0)
    std::cerr << "nefbm: warning: " << saturated << " image values lie beyond float range and are written as +-FLT_MAX\n";
  nlohmann::ordered_json j = {{"seconds", seconds},
                              {"render_seconds", render_s},
                              {"table_seconds", a.table_seconds},
                              {"sampler", sampler_name(sampler)},
                              {"error_replicates", error_replicates(s)},
                              {"samples", total.samples},
                              {"camera_rays", total.camera_rays},
                              {"extension_rays", total.extension_rays},
                              {"shadow_rays", total.shadow_rays},
                              {"samples_per_s", total.samples / render_s},
                              {"rays_per_s", total.rays() / render_s},
                              {"nonfinite_rejected", total.nonfinite},
                              {"saturated_values", saturated},
                              {"tables_built", a.tables_built},
                              {"tables_cached", a.tables_cached},
                              {"brdf_values", brdf_values_name(ao.values)},
                              {"out", o.out}};
  if (o.json) {
    std::cout << j.dump() << "\n";
    return;
  }
  std::printf("%s: %llu samples in %.2f s (%.3g samples/s, %.3g rays/s), %llu non-finite rejected -> %s\n",
              a.spec.name.c_str(), static_cast<unsigned long long>(total.samples), render_s, total.samples / render_s,
              total.rays() / render_s, static_cast<unsigned long long>(total.nonfinite), o.out.c_str());
}

}  // namespace

void add_render_command(CLI::App& app, const std::shared_ptr<GlobalOptions>& global) {
  auto o = std::make_shared<RenderOptions>();
  CLI::App* cmd = app.add_subcommand("render", "Render one scene to an EXR and a PNG preview");
  cmd->add_option("scene", o->scene, "Scene file (configs/scenes/*.yaml)")->required();
  cmd->add_option("--spp", o->spp, "Samples per pixel, 1 to " + std::to_string(kMaxSpp))->required();
  cmd->add_option("--sampling", o->sampling, "mis, brdf, light or cosine")->capture_default_str();
  cmd->add_option("--sampler", o->sampler, "sobol or independent: where a path's random numbers come from")->capture_default_str();
  cmd->add_option("--variance", o->variance,
                  "Under sobol: replicates (the default: 4 replicates a pixel, error estimates that hold) or samples "
                  "(one stratified sequence a pixel: less error, the variance layer overstates it)");
  cmd->add_option("--max-depth", o->max_depth,
                  "Path length, 1 to " + std::to_string(kMaxPathDepth) + " (1: camera ray and direct light)")
      ->capture_default_str();
  cmd->add_option("--table", o->table,
                  "Table resolution per channel, MxNxR, each extent 1 to " + std::to_string(kMaxResolutionExtent))
      ->capture_default_str();
  cmd->add_option("--values", o->values, "BRDF values of tabulated materials: table, or model (tables only sample)")
      ->capture_default_str();
  cmd->add_option("--seed", o->seed, "Random seed, 0 to 2147483647 as in a job spec")
      ->check(CLI::Range(uint64_t{0}, kMaxSeed))
      ->capture_default_str();
  cmd->add_option("--threads", o->threads, "Worker threads (0: all cores)")->capture_default_str();
  cmd->add_option("--tile", o->tile, "Tile size in pixels, 1 to " + std::to_string(kMaxTile))->capture_default_str();
  cmd->add_option("--out", o->out, "Output EXR (the PNG preview goes beside it)")->required();
  cmd->add_flag("--json", o->json, "Print a JSON summary");
  cmd->callback([o, global] { run(*o, *global); });
}

}  // namespace nefbm::cli
