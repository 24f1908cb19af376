// nefbm eval: the model at given geometries, one JSON object a line.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ext/stdio_filebuf.h>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <optional>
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
// plane (docs/model.md). 1000 is not read as 280 = -80.
bool is_polar_angle(double deg) { return std::fabs(deg) <= 90.0; }
constexpr const char* kPolarRange = "must lie in [-90, 90] deg (a negative angle is on the far side of the normal)";

struct EvalOptions {
  std::string material;
  SpectralOption spectral;
  std::string geometry;  // "-" for stdin, or a file
  std::optional<double> theta_i, theta_r, phi;
};

// The longest geometry line read, in bytes: three numbers and a comment fit
// many times over, and a line that never ends cannot take memory unbounded.
constexpr std::streamsize kMaxGeometryLine = 4096;

// One line "theta_i theta_r dphi" in degrees: the three numbers separated by
// spaces or tabs, by a comma, or by both ("30, 30, 180", as measurement tables
// write them); '#' starts a comment. nullopt for a blank or comment line.
std::optional<SignedGeometry> parse_geometry_line(std::string_view line, const std::string& name, int lineno) {
  if (const auto hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
  constexpr const char* kBlank = " \t\r";
  double v[3];
  int count = 0;
  size_t pos = 0;
  for (;;) {
    pos = std::min(line.find_first_not_of(kBlank, pos), line.size());
    if (count > 0 && pos < line.size() && line[pos] == ',') {  // one comma between two numbers
      pos = std::min(line.find_first_not_of(kBlank, pos + 1), line.size());
      if (pos == line.size() || line[pos] == ',')
        throw InputError({name, lineno, static_cast<int>(pos) + 1}, "geometry",
                         "expected a number after the comma (three numbers 'theta_i theta_r dphi')");
    }
    if (pos == line.size()) break;
    const size_t end = std::min(line.find_first_of(" \t\r,", pos), line.size());
    const std::string_view token = line.substr(pos, end - pos);
    const FileLocation at{name, lineno, static_cast<int>(pos) + 1};
    if (count == 3) throw InputError(at, "geometry", "expected three numbers 'theta_i theta_r dphi', got more");
    const char* what = count == 0 ? "theta_i" : count == 1 ? "theta_r" : "dphi";
    const std::optional<double> x = parse_number(token);
    if (!x || !std::isfinite(*x))
      throw InputError(at, what, "expected a number of degrees, got '" + std::string(token) + "'");
    if (count < 2 && !is_polar_angle(*x)) throw InputError(at, what, kPolarRange);
    v[count++] = *x;
    pos = end;
  }
  if (count == 0) return std::nullopt;
  if (count != 3) throw InputError({name, lineno, 1}, "geometry", "expected three numbers 'theta_i theta_r dphi'");
  return SignedGeometry{Degrees(v[0]), Degrees(v[1]), Degrees(v[2])};
}

// One geometry's answer: a JSON object of the terms (1/sr) and a newline.
void print_terms(const Material& m, const ReferenceWeights& w, const SignedGeometry& sg) {
  const BrdfTerms t = m.eval(w, BrdfGeometry::from_directions(sg.wi(), sg.wr()));
  const nlohmann::ordered_json j = {
      {"brdf", t.total()}, {"first_surface", t.first_surface}, {"diffuse", t.diffuse}, {"volumetric", t.volumetric}};
  std::cout << j.dump() << '\n';
}

// Reads `in` a line at a time and prints each geometry's result as soon as its
// line is read, in memory bounded by one line whatever the input's length. A
// bad line stops the command there (exit status 2) after the lines before it
// were answered. Output is flushed whenever no more input is waiting, so a
// program feeding lines one by one sees each answer before it sends the next.
void eval_stream(std::istream& in, const std::string& name, const Material& m, const ReferenceWeights& w) {
  std::string buf(kMaxGeometryLine + 1, '\0');
  for (long long count = 1;; ++count) {
    const int lineno = static_cast<int>(std::min<long long>(count, std::numeric_limits<int>::max()));
    in.getline(buf.data(), static_cast<std::streamsize>(buf.size()));
    if (in.bad()) throw InputError({name, lineno, 0}, "--geometry", "cannot read the input");
    const bool end = in.eof();
    if (in.fail() && !end)
      throw InputError({name, lineno, 1}, "geometry", "line longer than " + std::to_string(kMaxGeometryLine) + " bytes");
    // gcount counts the newline getline took and did not store.
    const auto length = static_cast<size_t>(in.gcount()) - (end ? 0 : 1);
    if (const std::optional<SignedGeometry> sg = parse_geometry_line(std::string_view(buf.data(), length), name, lineno))
      print_terms(m, w, *sg);
    if (end) break;
    if (in.rdbuf()->in_avail() <= 0) std::cout.flush();
  }
  std::cout.flush();
}

void run(const EvalOptions& o, const GlobalOptions& g) {
  const bool single = o.theta_i || o.theta_r || o.phi;
  if (single) {
    if (!o.theta_i || !o.theta_r || !o.phi || !o.geometry.empty())
      throw InputError({"<command line>", 0, 0}, "--theta-i/--theta-r/--phi",
                       "give all three of --theta-i, --theta-r, --phi, or --geometry alone");
    for (double x : {*o.theta_i, *o.theta_r, *o.phi})
      if (!std::isfinite(x)) throw InputError({"<command line>", 0, 0}, "--theta-i/--theta-r/--phi", "must be finite");
    if (!is_polar_angle(*o.theta_i)) throw InputError({"<command line>", 0, 0}, "--theta-i", kPolarRange);
    if (!is_polar_angle(*o.theta_r)) throw InputError({"<command line>", 0, 0}, "--theta-r", kPolarRange);
  } else if (o.geometry.empty()) {
    throw InputError({"<command line>", 0, 0}, "--geometry", "give --geometry - (or a file), or --theta-i --theta-r --phi");
  }
  std::ifstream file;
  if (!single && o.geometry != "-") {
    // Streamed in bounded memory, so no size limit; but a regular file only
    // (a FIFO would hang the open).
    try {
      require_regular_file(o.geometry);
    } catch (const InputError& e) {
      throw InputError(e.location(), "--geometry", e.message());
    }
    file.open(o.geometry);
    if (!file) throw InputError({o.geometry, 0, 0}, "--geometry", "cannot open the file");
  }
  const LoadedMaterial m = resolve_material(o.material, g.catalog_dir);
  for (const std::string& w : m.warnings) std::cerr << "nefbm: " << w << "\n";
  const ReferenceWeights w = o.spectral.weights(m.material);
  if (single) {
    print_terms(m.material, w, {Degrees(*o.theta_i), Degrees(*o.theta_r), Degrees(*o.phi)});
  } else if (o.geometry == "-") {
    // Standard input through a file buffer of its own: unlike std::cin's
    // (synchronised with C's stdio), it can say whether input is waiting.
    __gnu_cxx::stdio_filebuf<char> stdin_buf(stdin, std::ios::in, 1 << 16);
    std::istream in(&stdin_buf);
    eval_stream(in, "<stdin>", m.material, w);
  } else {
    eval_stream(file, o.geometry, m.material, w);
  }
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
