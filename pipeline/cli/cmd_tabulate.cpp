// nefbm tabulate: build (or find in the cache) one table and its alias maps,
// and report how well the table reproduces the model.

#include <iostream>

#include <nlohmann/json.hpp>

#include "catalog.h"
#include "commands.h"
#include "io/checked_file.h"
#include "io/path_rules.h"
#include "text_format.h"
#include "resource_caps.h"
#include "table_cache.h"
#include "tables/table_error.h"
#include "tables/table_file.h"

namespace nefbm::cli {

namespace {

struct TabulateOptions {
  std::string material, channel, resolution = "40x40x80", out;
  bool json = false, no_cache = false;
};

void run(const TabulateOptions& o, const GlobalOptions& g) {
  const Resolution res = parse_resolution_option(o.resolution, "--resolution");
  const Channel& ch = channel_option(o.channel);
  check_caps(estimate_table(res), ResourceCaps::from_environment(), {"<command line>", 0, 0}, "--resolution");
  // The table file and the cache stay within the results root (io/path_rules.h).
  if (!o.out.empty()) named_output_file_path(o.out, {"<command line>", 0, 0}, "--out");  // the user's choice
  const LoadedMaterial lm = resolve_material(o.material, g.catalog_dir);
  for (const std::string& w : lm.warnings) std::cerr << "nefbm: " << w << "\n";
  const Material& m = lm.material;
  const TableArtifact a = TableCache(o.no_cache ? "" : g.cache_dir()).get(m, ch, res, true);
  if (!a.notes.empty()) std::cerr << "nefbm: " << a.notes << "\n";
  if (!o.out.empty()) write_checked_file(o.out, "TABLE", kTableFormatVersion, serialize_table(*a.table), TableCache::table_key(m, ch, res));
  const TableError err = measure_table_error(m, m.weights_for(ch), *a.table);
  const size_t bytes = a.table->bytes() + a.sampler->bytes();
  nlohmann::ordered_json j = {{"build_s", a.build_seconds},
                              {"bytes", bytes},
                              {"diffuse_share", diffuse_share(*a.table)},
                              {"l2_rel", err.l2_rel},
                              {"max_rel", err.max_rel}, {"l2_rel_85", err.l2_rel_85}, {"max_rel_85", err.max_rel_85},
                              {"cached", a.table_cached && a.alias_cached},
                              {"material", m.id()},
                              {"channel", ch.name},
                              {"resolution", res.str()},
                              {"table_bytes", a.table->bytes()},
                              {"alias_bytes", a.sampler->bytes()},
                              {"empty_rows", a.sampler->empty_rows()},
                              {"table_path", a.table_path}};
  if (o.json) {
    std::cout << j.dump() << "\n";
    return;
  }
  std::printf("%s %s %s: %s in %.3f s, %zu bytes (table %zu + alias maps %zu)\n", m.id().c_str(),
              ch.name.c_str(), res.str().c_str(), j["cached"].get<bool>() ? "from the cache" : "built",
              a.build_seconds, bytes, a.table->bytes(), a.sampler->bytes());
  std::printf("  diffuse share %.4f, lookup error against the model: L2 %.3e relative, max %.3e (%d geometries)\n",
              j["diffuse_share"].get<double>(), err.l2_rel, err.max_rel, err.points);
  if (a.sampler->empty_rows() > 0)
    std::cout << "  " << counted(a.sampler->empty_rows(), "row") << " without specular residual (no specular sampling there)\n";
}

}  // namespace

void add_tabulate_command(CLI::App& app, const std::shared_ptr<GlobalOptions>& global) {
  auto o = std::make_shared<TabulateOptions>();
  CLI::App* cmd = app.add_subcommand("tabulate", "Build (or find in the cache) one table and its alias maps");
  cmd->add_option("--material", o->material, "Material file or catalog id")->required();
  cmd->add_option("--channel", o->channel, "R, G or B")->required();
  cmd->add_option("--resolution", o->resolution, "MxNxR: theta_r x theta_i x |dphi| cells")->capture_default_str();
  cmd->add_option("--out", o->out, "Also write the table to this file");
  cmd->add_flag("--json", o->json, "Print one JSON object");
  cmd->add_flag("--no-cache", o->no_cache, "Build without reading or writing the cache");
  cmd->callback([o, global] { run(*o, *global); });
}

}  // namespace nefbm::cli
