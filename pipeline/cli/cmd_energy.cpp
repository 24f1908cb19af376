// nefbm energy: directional albedo per term against theta_i.

#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>

#include <nlohmann/json.hpp>

#include "catalog.h"
#include "commands.h"
#include "sampling/albedo_estimate.h"
#include "job_spec.h"
#include "render/integrator.h"
#include "table_cache.h"
#include "util/error.h"
#include "util/number_text.h"

namespace nefbm::cli {

namespace {

struct EnergyOptions {
  std::string material;
  SpectralOption spectral;
  std::string theta_text = "0,10,20,30,40,50,60,70,80,85,89";
  std::vector<double> theta_i;  // parsed from theta_text
  bool json = false;
  std::string table;  // MxNxR: also the tabulated BRDF's albedo, computed and sampled
  int samples = 65536;
  uint64_t seed = 1;
};

// --table's resolution and the cache it is built in, checked before anything
// is printed, so a refusal leaves no half output.
struct TableOptions {
  Resolution resolution;
  std::string cache_dir;
};

std::optional<TableOptions> table_options(const EnergyOptions& o, const GlobalOptions& g) {
  if (o.table.empty()) return std::nullopt;
  const Resolution res = parse_resolution_option(o.table, "--table");
  if (o.spectral.channel.empty())
    throw InputError({"<command line>", 0, 0}, "--table", "tables are per channel: give --channel R|G|B");
  if (o.samples < 2) throw InputError({"<command line>", 0, 0}, "--samples", "must be at least 2");
  return TableOptions{res, g.cache_dir()};
}

// The albedo of the tabulated BRDF, by quadrature and through its sampler.
void add_table_albedo(const EnergyOptions& o, const TableOptions& table, const Material& m, nlohmann::ordered_json& j) {
  const TableArtifact a = TableCache(table.cache_dir).get(m, channel_option(o.spectral.channel), table.resolution, true);
  if (!a.notes.empty()) std::cerr << "nefbm: " << a.notes << "\n";
  const SplitSampler sampler(*a.sampler);
  j["table"] = table.resolution.str();
  j["albedo_table"] = nlohmann::ordered_json::array();
  j["albedo_sampled"] = nlohmann::ordered_json::array();
  j["albedo_sampled_stderr"] = nlohmann::ordered_json::array();
  for (double t : o.theta_i) {
    j["albedo_table"].push_back(t < 90.0 ? table_albedo(*a.table, t) : 0.0);
    const MonteCarloEstimate e = estimate_albedo(sampler, t, o.samples, o.seed);
    j["albedo_sampled"].push_back(e.mean);
    j["albedo_sampled_stderr"].push_back(e.stderr_);
  }
}

// --theta-i: comma-separated degrees in [0, 90], none empty.
std::vector<double> parse_angles(const std::string& text) {
  std::vector<double> out;
  size_t start = 0;
  for (;;) {
    const size_t end = std::min(text.find(',', start), text.size());
    const std::string item = text.substr(start, end - start);
    const std::optional<double> read = parse_number(item);
    if (!read)
      throw InputError({"<command line>", 0, 0}, "--theta-i", "expected angles in degrees, comma-separated; got '" + text + "'");
    const double t = *read;
    if (!std::isfinite(t) || t < 0.0 || t > 90.0)
      throw InputError({"<command line>", 0, 0}, "--theta-i", "each angle must lie in [0, 90] deg");
    out.push_back(t);
    if (end == text.size()) return out;
    start = end + 1;
  }
}

void run(EnergyOptions o, const GlobalOptions& g) {
  o.theta_i = parse_angles(o.theta_text);
  const std::optional<TableOptions> table = table_options(o, g);
  const LoadedMaterial m = resolve_material(o.material, g.catalog_dir);
  for (const std::string& w : m.warnings) std::cerr << "nefbm: " << w << "\n";
  const ReferenceWeights w = o.spectral.weights(m.material);
  nlohmann::ordered_json j = {{"theta_i", o.theta_i}, {"albedo", nlohmann::ordered_json::array()},
                      {"first_surface", nlohmann::ordered_json::array()}, {"diffuse", nlohmann::ordered_json::array()},
                      {"volumetric", nlohmann::ordered_json::array()}};
  if (!o.json) std::printf("%10s %14s %14s %14s %14s\n", "theta_i", "albedo", "first_surface", "diffuse", "volumetric");
  for (double t : o.theta_i) {
    const BrdfTerms a = m.material.albedo(w, Degrees(t));
    j["albedo"].push_back(a.total());
    j["first_surface"].push_back(a.first_surface);
    j["diffuse"].push_back(a.diffuse);
    j["volumetric"].push_back(a.volumetric);
    if (!o.json) std::printf("%10g %14.8g %14.8g %14.8g %14.8g\n", t, a.total(), a.first_surface, a.diffuse, a.volumetric);
  }
  if (table) {
    add_table_albedo(o, *table, m.material, j);
    if (!o.json) {
      std::printf("table %s:\n%10s %14s %14s %14s\n", o.table.c_str(), "theta_i", "albedo_table", "albedo_sampled", "stderr");
      for (size_t i = 0; i < o.theta_i.size(); ++i)
        std::printf("%10g %14.8g %14.8g %14.3g\n", o.theta_i[i], j["albedo_table"][i].get<double>(),
                    j["albedo_sampled"][i].get<double>(), j["albedo_sampled_stderr"][i].get<double>());
    }
  }
  if (o.json) std::cout << j.dump() << "\n";
}

}  // namespace

void add_energy_command(CLI::App& app, const std::shared_ptr<GlobalOptions>& global) {
  auto o = std::make_shared<EnergyOptions>();
  CLI::App* cmd = app.add_subcommand("energy", "Directional albedo per term against incidence angle");
  cmd->add_option("--material", o->material, "Material file or catalog id")->required();
  o->spectral.add_to(*cmd);
  cmd->add_option("--theta-i", o->theta_text, "Incidence angles, degrees, comma-separated")->capture_default_str();
  cmd->add_flag("--json", o->json, "Print one JSON object");
  auto* table = cmd->add_option("--table", o->table, "MxNxR: add the tabulated BRDF's albedo (quadrature and sampled)");
  // Both shape albedo_sampled only, which needs a table: refused without one
  // rather than silently ignored.
  cmd->add_option("--samples", o->samples, "Monte Carlo samples per angle for albedo_sampled (with --table)")
      ->needs(table)
      ->capture_default_str();
  cmd->add_option("--seed", o->seed, "Seed of the Monte Carlo estimate, 0 to 2147483647 (with --table)")
      ->check(CLI::Range(uint64_t{0}, kMaxSeed))
      ->needs(table)
      ->capture_default_str();
  cmd->callback([o, global] { run(*o, *global); });
}

}  // namespace nefbm::cli
