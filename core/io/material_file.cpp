#include "io/material_file.h"

#include <algorithm>

#include "io/path_rules.h"
#include "io/yaml_field.h"
#include "util/hash.h"
#include "util/number_text.h"

namespace nefbm {

namespace {

const std::vector<std::string> kRootKeys{"id", "name", "category", "dhr_incidence_deg", "dhr", "reference"};
const std::vector<std::string> kReferenceKeys{"wavelength_um", "n", "k", "first_surface",
                                              "rho_d", "rho_v", "tau_deg", "omega_deg"};
const std::vector<std::string> kForms{"table", "gaussian", "cauchy"};
const std::vector<std::string> kParametricKeys{"B", "s"};

class Reader {
 public:
  MaterialInfo info;
  std::vector<std::string> warnings;

  // Keys of `map` not in `known` are kept (shown by tools); those resembling
  // a known key draw a warning.
  void keep_unknown(const YamlField& map, const std::vector<std::string>& known) {
    for (const std::string& key : map.keys()) {
      if (std::find(known.begin(), known.end(), key) != known.end()) continue;
      const YamlField f = *map.find(key);
      info.extra.emplace_back(f.path(), f.dump());
      if (auto like = resembles(key, known))
        warnings.push_back(map.key_location(key).str() + ": " + f.path() +
                           ": warning: unknown key, kept; did you mean '" + *like + "'?");
    }
  }

  static double at_least(const YamlField& f, double lo, bool strict) {
    const double v = f.number();
    if (strict ? !(v > lo) : !(v >= lo))
      f.fail(std::string("must be ") + (strict ? "> " : ">= ") + fmt(lo) + ", got " + fmt(v));
    return v;
  }

  // The bounds of MaterialBounds, which spec section 6 does not state.
  static double at_most(const YamlField& f, double v, double hi) {
    if (!(v <= hi)) f.fail("must be <= " + fmt(hi) + " (the bound that keeps every BRDF value finite), got " + fmt(v));
    return v;
  }

  static double within(const YamlField& f, double v, double lo, double hi) {
    if (!(v >= lo && v <= hi))
      f.fail("must lie in [" + fmt(lo) + ", " + fmt(hi) + "] (the range that keeps every BRDF value finite), got " + fmt(v));
    return v;
  }

  static std::string fmt(double v) { return shortest_text(v); }

  std::string required_text(const YamlField& root, const std::string& key) {
    const YamlField f = root.require(key);
    const std::string s = f.text();
    if (s.empty()) f.fail("must not be empty");
    return s;
  }

  void read_id(const YamlField& root) { info.id = catalog_id(root.require("id"), "id"); }

  void read_category(const YamlField& root) {
    const YamlField f = root.require("category");
    const std::string s = f.text();
    const auto& cats = nef_categories();
    if (std::find(cats.begin(), cats.end(), s) != cats.end()) {
      info.category = s;
      return;
    }
    std::string list;
    for (const auto& c : cats) list += (list.empty() ? "" : ", ") + c;
    std::string hint;
    if (auto like = resembles(s, cats)) hint = "; did you mean '" + *like + "'?";
    f.fail("unknown category '" + s + "' (one of: " + list + ")" + hint);
  }

  std::optional<PiecewiseLinear> read_dhr(const YamlField& root) {
    const auto f = root.find("dhr");
    if (!f) return std::nullopt;
    f->expect_sequence(true);
    std::vector<std::pair<double, double>> samples;
    for (size_t i = 0; i < f->size(); ++i) {
      const YamlField e = (*f)[i];
      const auto [lambda, value] = e.number_pair();
      if (!(lambda > 0.0)) e[0].fail("wavelength must be > 0 um, got " + fmt(lambda));
      if (!samples.empty() && !(lambda > samples.back().first))
        e[0].fail("wavelengths out of order: " + fmt(lambda) + " after " + fmt(samples.back().first));
      if (value < 0.0) e[1].fail("negative reflectance " + fmt(value));
      if (value > 1.0) e[1].fail("a DHR value above 1: " + fmt(value));
      samples.emplace_back(lambda, value);
    }
    return PiecewiseLinear(std::move(samples), PiecewiseLinear::Outside::hold);
  }

  FirstSurface read_first_surface(const YamlField& ref) {
    const YamlField fs = ref.require("first_surface");
    fs.expect_map();
    std::vector<std::string> forms;
    for (const std::string& key : fs.keys()) {
      if (std::find(kForms.begin(), kForms.end(), key) == kForms.end()) {
        std::string hint;
        if (auto like = resembles(key, kForms)) hint = "; did you mean '" + *like + "'?";
        throw InputError(fs.key_location(key), fs.path() + "." + key,
                         "unknown form (one of: table, gaussian, cauchy)" + hint);
      }
      forms.push_back(key);
    }
    if (forms.empty()) fs.fail("missing form: give exactly one of table, gaussian, cauchy");
    if (forms.size() > 1)
      throw InputError(fs.key_location(forms[1]), fs.path(),
                       "two forms at once (" + forms[0] + " and " + forms[1] + "): give exactly one");
    const YamlField form = *fs.find(forms[0]);
    if (forms[0] == "table") return read_table(form);
    form.expect_map();
    keep_unknown(form, kParametricKeys);
    const YamlField b_field = form.require("B"), s_field = form.require("s");
    const double b = at_most(b_field, at_least(b_field, 0.0, true), MaterialBounds::max_value);
    const double s = within(s_field, at_least(s_field, 0.0, true), MaterialBounds::min_slope, MaterialBounds::max_slope);
    return forms[0] == "gaussian" ? FirstSurface::gaussian(b, s) : FirstSurface::cauchy(b, s);
  }

  static FirstSurface read_table(const YamlField& t) {
    t.expect_sequence(true);
    std::vector<std::pair<double, double>> samples;
    for (size_t i = 0; i < t.size(); ++i) {
      const YamlField e = t[i];
      const auto [angle, value] = e.number_pair();
      if (angle < 0.0 || angle > 90.0) e[0].fail("table angle outside [0, 90] deg: " + fmt(angle));
      if (!samples.empty() && !(angle > samples.back().first))
        e[0].fail("table angles out of order: " + fmt(angle) + " after " + fmt(samples.back().first));
      if (value < 0.0) e[1].fail("negative reflectance " + fmt(value));
      at_most(e[1], value, MaterialBounds::max_value);
      samples.emplace_back(angle, value);
    }
    return FirstSurface::table(std::move(samples));
  }

  ReferenceParams read_reference(const YamlField& ref, double previous_wavelength) {
    ref.expect_map();
    keep_unknown(ref, kReferenceKeys);
    ReferenceParams p;
    const YamlField wl = ref.require("wavelength_um");
    p.wavelength_um = at_least(wl, 0.0, true);
    if (!(p.wavelength_um > previous_wavelength))
      wl.fail("wavelengths out of order: " + fmt(p.wavelength_um) + " after " + fmt(previous_wavelength));
    p.index.n = at_least(ref.require("n"), 0.0, true);
    p.index.k = at_least(ref.require("k"), 0.0, false);
    p.first_surface = read_first_surface(ref);
    const YamlField rho_d = ref.require("rho_d"), rho_v = ref.require("rho_v");
    p.rho_d = at_most(rho_d, at_least(rho_d, 0.0, false), MaterialBounds::max_value);
    p.rho_v = at_most(rho_v, at_least(rho_v, 0.0, false), MaterialBounds::max_value);
    p.tau_deg = at_least(ref.require("tau_deg"), 0.0, false);
    p.omega_deg = at_least(ref.require("omega_deg"), 0.0, false);
    return p;
  }
};

LoadedMaterial read(const YamlField& root, const std::string& bytes) {
  root.expect_root(kRootKeys, "a material file");
  Reader r;
  r.info.file = root.file();
  r.info.content_hash = hash_bytes(bytes.data(), bytes.size()).hex();
  r.keep_unknown(root, kRootKeys);
  r.read_id(root);
  r.info.name = r.required_text(root, "name");
  r.read_category(root);
  double incidence = 10.0;
  if (const auto f = root.find("dhr_incidence_deg")) {
    incidence = f->number();
    if (incidence < 0.0 || !(incidence < 90.0)) f->fail("must lie in [0, 90) deg, got " + Reader::fmt(incidence));
  }
  auto dhr = r.read_dhr(root);
  const YamlField refs = root.require("reference");
  refs.expect_sequence(true);
  std::vector<Reference> references;
  double previous = 0.0;
  for (size_t i = 0; i < refs.size(); ++i) {
    references.emplace_back(r.read_reference(refs[i], previous));
    previous = references.back().wavelength_um();
  }
  try {
    return {Material(std::move(r.info), std::move(references), std::move(dhr), incidence),
            std::move(r.warnings)};
  } catch (const ReferenceDhrTooSmall& e) {
    refs[e.index].fail(e.what());
  }
}

}  // namespace

LoadedMaterial parse_material(const std::string& yaml_text, const std::string& file_label) {
  return read(parse_yaml(yaml_text, file_label), yaml_text);
}

std::string catalog_id(const YamlField& f, const std::string& key) {
  const std::string s = f.text();
  if (s.empty()) f.fail("must not be empty");
  if (f.plain() && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; }))
    f.fail("a catalog id must be a quoted string (a plain " + s + " is a number to YAML and loses leading zeros); write " +
           (key.empty() ? "" : key + ": ") + "\"" + s + "\"");
  require_plain_name(s, f.location(), f.path(), "the catalog id (output folders are named <scene>-<id>)");
  return s;
}

LoadedMaterial load_material_file(const std::string& path) {
  const std::string bytes = read_text_file(path);
  return read(parse_yaml(bytes, path), bytes);
}

}  // namespace nefbm
