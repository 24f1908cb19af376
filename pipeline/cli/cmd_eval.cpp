// nefbm eval: the model at given geometries, one JSON object a line.

#include <cmath>
#include <iostream>
#include <optional>
#include <sstream>
#include <string_view>

#include <nlohmann/json.hpp>

#include "catalog.h"
#include "io/text_file.h"
#include "commands.h"
#include "util/error.h"
#include "util/number_text.h"

namespace nefbm::cli {

namespace {

// A signed polar angle: in [-90, 90] deg, the sign choosing the side of the
// plane (../shared/docs/nef-bm-model.md). 1000 is not read as 280 = -80.
bool is_polar_angle(double deg) { return std::fabs(deg) <= 90.0; }
constexpr const char* kPolarRange = "must lie in [-90, 90] deg (a negative angle is on the far side of the normal)";

struct EvalOptions {
  std::string material;
  SpectralOption spectral;
  std::string geometry;  // "-" for stdin, or a file
  std::optional<double> theta_i, theta_r, phi;
};

// Lines "theta_i theta_r dphi" in degrees; blank lines and '#' comments are
// skipped. All are read and checked before anything is computed.
std::vector<SignedGeometry> read_geometries(std::istream& in, const std::string& name) {
  std::vector<SignedGeometry> out;
  std::string line;
  for (int lineno = 1; std::getline(in, line); ++lineno) {
    if (const auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    double v[3];
    int count = 0;
    size_t pos = 0;
    while (true) {
      pos = line.find_first_not_of(" \t\r,", pos);
      if (pos == std::string::npos) break;
      const size_t end = std::min(line.find_first_of(" \t\r,", pos), line.size());
      const std::optional<double> x = parse_number(std::string_view(line).substr(pos, end - pos));
      const char* what = count == 0 ? "theta_i" : count == 1 ? "theta_r" : count == 2 ? "dphi" : "geometry";
      if (count == 3)
        throw InputError({name, lineno, static_cast<int>(pos) + 1}, "geometry",
                         "expected three numbers 'theta_i theta_r dphi', got more");
      if (!x || !std::isfinite(*x))
        throw InputError({name, lineno, static_cast<int>(pos) + 1}, what,
                         "expected a number of degrees, got '" + line.substr(pos, end - pos) + "'");
      if (count < 2 && !is_polar_angle(*x)) throw InputError({name, lineno, static_cast<int>(pos) + 1}, what, kPolarRange);
      v[count++] = *x;
      pos = end;
    }
    if (count == 0) continue;
    if (count != 3)
      throw InputError({name, lineno, 1}, "geometry", "expected three numbers 'theta_i theta_r dphi'");
    out.push_back({Degrees(v[0]), Degrees(v[1]), Degrees(v[2])});
  }
  return out;
}

nlohmann::ordered_json to_json(const BrdfTerms& t) {
  return {{"brdf", t.total()},
          {"first_surface", t.first_surface},
          {"diffuse", t.diffuse},
          {"volumetric", t.volumetric}};
}

void run(const EvalOptions& o, const GlobalOptions& g) {
  std::vector<SignedGeometry> geometries;
  const bool single = o.theta_i || o.theta_r || o.phi;
  if (single) {
    if (!o.theta_i || !o.theta_r || !o.phi || !o.geometry.empty())
      throw InputError({"<command line>", 0, 0}, "--theta-i/--theta-r/--phi",
                       "give all three of --theta-i, --theta-r, --phi, or --geometry alone");
    for (double x : {*o.theta_i, *o.theta_r, *o.phi})
      if (!std::isfinite(x)) throw InputError({"<command line>", 0, 0}, "--theta-i/--theta-r/--phi", "must be finite");
    if (!is_polar_angle(*o.theta_i)) throw InputError({"<command line>", 0, 0}, "--theta-i", kPolarRange);
    if (!is_polar_angle(*o.theta_r)) throw InputError({"<command line>", 0, 0}, "--theta-r", kPolarRange);
    geometries.push_back({Degrees(*o.theta_i), Degrees(*o.theta_r), Degrees(*o.phi)});
  } else if (o.geometry == "-") {
    geometries = read_geometries(std::cin, "<stdin>");
  } else if (!o.geometry.empty()) {
    std::istringstream in([&] {
      try {
        return read_text_file(o.geometry, kMaxDataFileBytes);
      } catch (const InputError& e) {
        throw InputError(e.location(), "--geometry", e.message());
      }
    }());
    geometries = read_geometries(in, o.geometry);
  } else {
    throw InputError({"<command line>", 0, 0}, "--geometry", "give --geometry - (or a file), or --theta-i --theta-r --phi");
  }
  const LoadedMaterial m = resolve_material(o.material, g.catalog_dir);
  for (const std::string& w : m.warnings) std::cerr << "nefbm: " << w << "\n";
  const ReferenceWeights w = o.spectral.weights(m.material);
  std::ostringstream out;
  for (const SignedGeometry& sg : geometries)
    out << to_json(m.material.eval(w, BrdfGeometry::from_directions(sg.wi(), sg.wr()))).dump() << "\n";
  std::cout << out.str();
}

}  // namespace

void add_eval_command(CLI::App& app, const std::shared_ptr<GlobalOptions>& global) {
  auto o = std::make_shared<EvalOptions>();
  CLI::App* cmd = app.add_subcommand("eval", "Evaluate the BRDF (1/sr) per term at given geometries");
  cmd->add_option("--material", o->material, "Material file or catalog id")->required();
  o->spectral.add_to(*cmd);
  cmd->add_option("--geometry", o->geometry, "'-' to read 'theta_i theta_r dphi' lines (degrees) from stdin, or a file");
  cmd->add_option("--theta-i", o->theta_i, "Incidence angle, degrees (negative: phi_i = 180)");
  cmd->add_option("--theta-r", o->theta_r, "Reflection angle, degrees (negative: phi_r + 180)");
  cmd->add_option("--phi", o->phi, "Azimuth of wr, degrees (phi_i = 0)");
  cmd->callback([o, global] { run(*o, *global); });
}

}  // namespace nefbm::cli
