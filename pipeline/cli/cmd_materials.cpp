// nefbm materials [show ID]: the catalog and one material's parameters.

#include <cstdio>
#include <iostream>

#include <nlohmann/json.hpp>

#include "catalog.h"
#include "commands.h"

namespace nefbm::cli {

namespace {

struct MaterialsOptions {
  bool json = false;
  std::string show_id;
};

void list(const MaterialsOptions& o, const GlobalOptions& g) {
  const Catalog catalog(g.catalog_dir);
  if (o.json) {
    nlohmann::ordered_json j = nlohmann::ordered_json::array();
    for (const CatalogEntry& e : catalog.entries())
      j.push_back({{"id", e.id}, {"name", e.name}, {"category", e.category}});
    std::cout << j.dump(1) << "\n";
    return;
  }
  std::printf("%-6s %-12s %s\n", "id", "category", "name");
  for (const CatalogEntry& e : catalog.entries())
    std::printf("%-6s %-12s %s\n", e.id.c_str(), e.category.c_str(), e.name.c_str());
}

const char* form_name(FirstSurface::Form f) {
  switch (f) {
    case FirstSurface::Form::table: return "table";
    case FirstSurface::Form::gaussian: return "gaussian";
    default: return "cauchy";
  }
}

const double kShowAngles[] = {0.0, 60.0, 85.0};

void show(const MaterialsOptions& o, const GlobalOptions& g) {
  const LoadedMaterial lm = resolve_material(o.show_id, g.catalog_dir, "id");
  const Material& m = lm.material;
  for (const std::string& w : lm.warnings) std::cerr << "nefbm: " << w << "\n";
  const MaterialInfo& info = m.info();
  nlohmann::ordered_json j = {{"id", info.id}, {"name", info.name}, {"category", info.category},
                      {"file", info.file}, {"dhr_incidence_deg", m.dhr_incidence_deg()}};
  for (const auto& [key, text] : info.extra) j["extra"][key] = text;
  nlohmann::ordered_json refs = nlohmann::ordered_json::array();
  for (size_t r = 0; r < m.references().size(); ++r) {
    const ReferenceParams& p = m.references()[r].params();
    nlohmann::ordered_json f0 = {{"form", form_name(p.first_surface.form())}};
    if (p.first_surface.form() == FirstSurface::Form::table)
      f0["table"] = p.first_surface.samples();
    else
      f0["B"] = p.first_surface.b(), f0["s"] = p.first_surface.s();
    refs.push_back({{"wavelength_um", p.wavelength_um}, {"n", p.index.n}, {"k", p.index.k},
                    {"first_surface", f0}, {"rho_d", p.rho_d}, {"rho_v", p.rho_v},
                    {"tau_deg", p.tau_deg}, {"omega_deg", p.omega_deg},
                    {"model_dhr", m.reference_dhr()[r]}});
  }
  j["reference"] = refs;
  if (m.dhr()) j["dhr"] = m.dhr()->samples();
  for (const Channel& c : default_channels()) {
    const ReferenceWeights w = m.weights_for(c);
    for (double t : kShowAngles) {
      const BrdfTerms a = m.albedo(w, Degrees(t));
      j["albedo"][c.name][std::to_string(static_cast<int>(t))] = {
          {"albedo", a.total()}, {"first_surface", a.first_surface},
          {"diffuse", a.diffuse}, {"volumetric", a.volumetric}};
    }
  }
  if (o.json) {
    std::cout << j.dump(1) << "\n";
    return;
  }
  std::printf("%s  %s  (%s)\n  file: %s\n", info.id.c_str(), info.name.c_str(), info.category.c_str(),
              info.file.c_str());
  for (const auto& [key, text] : info.extra) {
    std::string indented = text;
    while (!indented.empty() && indented.back() == '\n') indented.pop_back();
    for (size_t p = indented.find('\n'); p != std::string::npos; p = indented.find('\n', p + 1))
      indented.insert(p + 1, "    ");
    std::printf("  %s: %s\n", key.c_str(), indented.c_str());
  }
  std::printf("  dhr_incidence_deg: %g   dhr spectrum: %s\n", m.dhr_incidence_deg(),
              m.dhr() ? (std::to_string(m.dhr()->samples().size()) + " samples, " +
                         std::to_string(m.dhr()->front()) + " to " + std::to_string(m.dhr()->back()) + " um")
                            .c_str()
                      : "none");
  std::printf("  %-8s %-8s %-8s %-9s %-22s %-8s %-8s %-7s %-7s %s\n", "lambda", "n", "k", "f0", "", "rho_d",
              "rho_v", "tau", "omega", "model DHR A_j");
  for (size_t r = 0; r < m.references().size(); ++r) {
    const ReferenceParams& p = m.references()[r].params();
    char f0[64];
    if (p.first_surface.form() == FirstSurface::Form::table)
      std::snprintf(f0, sizeof f0, "%zu samples", p.first_surface.samples().size());
    else
      std::snprintf(f0, sizeof f0, "B=%g s=%g", p.first_surface.b(), p.first_surface.s());
    std::printf("  %-8g %-8g %-8g %-9s %-22s %-8g %-8g %-7g %-7g %.6f\n", p.wavelength_um, p.index.n,
                p.index.k, form_name(p.first_surface.form()), f0, p.rho_d, p.rho_v, p.tau_deg,
                p.omega_deg, m.reference_dhr()[r]);
  }
  std::printf("  directional albedo (first_surface + diffuse + volumetric):\n");
  std::printf("  %-8s %-12s %-12s %-12s\n", "channel", "0 deg", "60 deg", "85 deg");
  for (const Channel& c : default_channels()) {
    std::printf("  %-8s", c.name.c_str());
    for (double t : kShowAngles)
      std::printf(" %-12.6f", j["albedo"][c.name][std::to_string(static_cast<int>(t))]["albedo"].get<double>());
    std::printf("\n");
  }
}

}  // namespace

void add_materials_command(CLI::App& app, const std::shared_ptr<GlobalOptions>& global) {
  auto o = std::make_shared<MaterialsOptions>();
  CLI::App* cmd = app.add_subcommand("materials", "List the material catalog (id, name, category)");
  cmd->add_flag("--json", o->json, "Print a JSON array of {id, name, category}");
  CLI::App* sh = cmd->add_subcommand("show", "A material's parameters and its albedo at 0, 60, 85 deg per channel");
  sh->add_option("id", o->show_id, "Catalog id or material file")->required();
  sh->add_flag("--json", o->json, "Print JSON");
  cmd->callback([o, global, sh] {
    if (!sh->parsed()) list(*o, *global);
  });
  sh->callback([o, global] { show(*o, *global); });
}

}  // namespace nefbm::cli
