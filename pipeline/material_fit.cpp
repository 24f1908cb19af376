#include "material_fit.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "io/material_file.h"
#include "spectral/piecewise_linear.h"
#include "util/error.h"
#include "util/number_text.h"

namespace nefbm {

double RowResidual::log_ratio() const { return std::log(model / row.brdf); }

namespace {

// Six significant digits: the file is for people too, and every figure the
// fit reports is computed from the file as written, so the rounding is part
// of the fitted material.
std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

// A YAML double-quoted scalar (JSON's escaping is YAML's).
std::string quoted(const std::string& s) { return nlohmann::json(s).dump(); }

const char* form_name(FirstSurface::Form f) {
  return f == FirstSurface::Form::table ? "table" : f == FirstSurface::Form::gaussian ? "gaussian" : "cauchy";
}

std::string reference_yaml(const ReferenceParams& p) {
  std::string y = "  - wavelength_um: " + num(p.wavelength_um) + "\n";
  y += "    n: " + num(p.index.n) + "\n    k: " + num(p.index.k) + "\n    first_surface:\n";
  const FirstSurface& f = p.first_surface;
  if (f.form() == FirstSurface::Form::table) {
    y += "      table:\n";
    for (const auto& [a, v] : f.samples()) y += "        - [" + num(a) + ", " + num(v) + "]\n";
  } else {
    y += std::string("      ") + form_name(f.form()) + ": {B: " + num(f.b()) + ", s: " + num(f.s()) + "}\n";
  }
  y += "    rho_d: " + num(p.rho_d) + "\n    rho_v: " + num(p.rho_v) + "\n";
  y += "    tau_deg: " + num(p.tau_deg) + "\n    omega_deg: " + num(p.omega_deg) + "\n";
  return y;
}

std::string body_yaml(const MaterialFitOptions& o, const std::vector<ReferenceSummary>& refs, const std::optional<DhrFile>& dhr,
                      double incidence) {
  std::string y = "id: " + quoted(o.id) + "\nname: " + quoted(o.name) + "\ncategory: " + quoted(o.category) + "\n";
  if (!o.description.empty()) y += "description: " + quoted(o.description) + "\n";
  if (dhr) {
    y += "dhr_incidence_deg: " + num(incidence) + "\ndhr:\n";
    for (const DhrSample& s : dhr->samples) y += "  - [" + num(s.wavelength_um) + ", " + num(s.dhr) + "]\n";
  }
  y += "reference:\n";
  for (const ReferenceSummary& r : refs) y += reference_yaml(r.fit.params);
  return y;
}

std::string figures_yaml(const std::map<std::string, ClassFigures>& f, const std::string& indent) {
  std::string y;
  for (const char* key : {"near_zero_bistatic", "specular", "other", "all"}) {
    const auto it = f.find(key);
    if (it == f.end() || it->second.rows == 0) continue;
    y += indent + key + ": {rows: " + std::to_string(it->second.rows) + ", rms_log: " + num(it->second.rms_log) +
         ", worst_rel: " + num(it->second.worst_rel) + "}\n";
  }
  return y;
}

std::string source_yaml(const MeasurementFile& m, const std::optional<DhrFile>& dhr, const MaterialFitOptions& o,
                        const std::vector<ReferenceSummary>& refs) {
  std::string y = "source:\n  fitted_by: nefbm fit\n";
  y += "  measurements: {file: " + quoted(m.base_name) + ", xxh3_128: " + quoted(m.content_hash) +
       ", rows: " + std::to_string(m.rows.size()) + ", left_out: " + std::to_string(m.left_out.size()) + "}\n";
  if (dhr) y += "  dhr: {file: " + quoted(dhr->base_name) + ", xxh3_128: " + quoted(dhr->content_hash) + "}\n";
  y += std::string("  f0: ") + form_name(o.form) + "\n";
  if (!o.fixed.empty()) {
    y += "  fixed: {";
    bool first = true;
    for (const auto& [k, v] : o.fixed) y += (first ? "" : ", ") + k + ": " + num(v), first = false;
    y += "}\n";
  }
  if (!o.ranges.empty()) {
    y += "  ranges: {";
    bool first = true;
    for (const auto& [k, r] : o.ranges) y += (first ? "" : ", ") + k + ": [" + num(r.first) + ", " + num(r.second) + "]", first = false;
    y += "}\n";
  }
  if (!o.note.empty()) y += "  note: " + quoted(o.note) + "\n";
  y += "  references:\n";
  for (const ReferenceSummary& r : refs) {
    y += "    - wavelength_um: " + num(r.fit.params.wavelength_um) + "\n      residuals:\n" + figures_yaml(r.figures, "        ");
    if (r.dhr_target)
      y += "      dhr: {target: " + num(*r.dhr_target) + ", rows_alone: " + num(*r.fit.dhr_free) +
           ", tension_log: " + num(std::log(*r.fit.dhr_free / *r.dhr_target)) + "}\n";
  }
  return y;
}

std::map<std::string, ClassFigures> figures_of(const std::vector<RowResidual>& rows) {
  std::map<std::string, ClassFigures> f;
  std::map<std::string, double> sum;
  for (const RowResidual& r : rows)
    for (const std::string& key : {std::string(row_class_name(r.cls)), std::string("all")}) {
      ClassFigures& c = f[key];
      ++c.rows;
      sum[key] += r.log_ratio() * r.log_ratio();
      c.worst_rel = std::max(c.worst_rel, std::fabs(r.model / r.row.brdf - 1.0));
    }
  for (auto& [key, c] : f) c.rms_log = std::sqrt(sum[key] / c.rows);
  return f;
}

// --id, --name and --category by the material reader's own rules, before any
// fitting: a refusal names the option.
void check_identity(const MaterialFitOptions& o) {
  const std::string probe = "id: " + quoted(o.id) + "\nname: " + quoted(o.name) + "\ncategory: " + quoted(o.category) +
                            "\nreference:\n" + reference_yaml(ReferenceParams{});
  try {
    parse_material(probe, "<command line>");
  } catch (const InputError& e) {
    throw InputError({"<command line>", 0, 0}, "--" + e.field(), e.message());
  }
}

}  // namespace

namespace {

// NAME=VALUE items, comma-separated, NAME one of fit_parameter_names(), each
// at most once; `value` reads the text after '='.
template <class T, class Read>
std::map<std::string, T> parse_named(const std::string& text, const std::string& option, const std::string& form, Read value) {
  std::map<std::string, T> out;
  const FileLocation cl{"<command line>", 0, 0};
  size_t start = 0;
  while (!text.empty()) {
    const size_t end = std::min(text.find(',', start), text.size());
    const std::string item = text.substr(start, end - start);
    const size_t eq = item.find('=');
    const std::string name = item.substr(0, eq);
    const auto& names = fit_parameter_names();
    if (eq == std::string::npos || std::find(names.begin(), names.end(), name) == names.end()) {
      std::string list;
      for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
      throw InputError(cl, option, "expected " + form + " with NAME one of " + list + "; got '" + excerpt(item) + "'");
    }
    if (!out.emplace(name, value(name, item.substr(eq + 1))).second) throw InputError(cl, option, name + " given twice");
    if (end == text.size()) break;
    start = end + 1;
  }
  return out;
}

// A value --fix or --range may give `name`: finite, > 0 for n, B and s, >= 0 otherwise.
double parameter_value(const std::string& option, const std::string& name, const std::string& text) {
  const FileLocation cl{"<command line>", 0, 0};
  const std::optional<double> v = parse_number(text);
  if (!v || !std::isfinite(*v)) throw InputError(cl, option, name + ": expected a finite decimal number");
  const bool strict = name == "n" || name == "B" || name == "s";
  if (strict ? !(*v > 0) : !(*v >= 0)) throw InputError(cl, option, name + std::string(strict ? " must be > 0" : " must be >= 0"));
  return *v;
}

}  // namespace

std::map<std::string, std::pair<double, double>> parse_range_option(const std::string& text) {
  return parse_named<std::pair<double, double>>(text, "--range", "NAME=LO..HI", [](const std::string& name, const std::string& v) {
    const size_t dots = v.find("..");
    if (dots == std::string::npos)
      throw InputError({"<command line>", 0, 0}, "--range", name + ": expected LO..HI, got '" + excerpt(v) + "'");
    const double lo = parameter_value("--range", name, v.substr(0, dots)), hi = parameter_value("--range", name, v.substr(dots + 2));
    if (!(lo <= hi)) throw InputError({"<command line>", 0, 0}, "--range", name + ": LO must not exceed HI");
    return std::make_pair(lo, hi);
  });
}

std::map<std::string, double> parse_fix_option(const std::string& text) {
  return parse_named<double>(text, "--fix", "NAME=VALUE",
                             [](const std::string& name, const std::string& v) { return parameter_value("--fix", name, v); });
}

MaterialFit fit_material(const MeasurementFile& m, const std::optional<DhrFile>& dhr, const MaterialFitOptions& o,
                         const std::string& where) {
  check_identity(o);
  MaterialFit out;
  out.left_out = m.left_out;
  for (const MeasurementRow& r : m.left_out)
    out.warnings.push_back(where + ":" + std::to_string(r.line) + ": brdf " + shortest_text(r.brdf) +
                           " <= 0: left out of the log fit");
  std::map<double, std::vector<MeasurementRow>> by_wavelength;
  for (const MeasurementRow& r : m.rows) by_wavelength[r.wavelength_um].push_back(r);

  std::optional<PiecewiseLinear> spectrum;
  const double incidence = dhr && dhr->incidence_deg ? *dhr->incidence_deg : 10.0;
  if (dhr) {
    std::vector<std::pair<double, double>> s;
    for (const DhrSample& d : dhr->samples) s.emplace_back(d.wavelength_um, d.dhr);
    spectrum = PiecewiseLinear(std::move(s), PiecewiseLinear::Outside::hold);
  }
  for (const auto& [lambda, rows] : by_wavelength) {
    ReferenceFitOptions ro{o.form, o.fixed, o.ranges, std::nullopt, incidence};
    if (spectrum) {
      if (lambda < spectrum->front() || lambda > spectrum->back())
        out.warnings.push_back(dhr->base_name + ": does not cover the reference at " + shortest_text(lambda) +
                               " um: its end value is held there (eq. 11)");
      ro.dhr_target = (*spectrum)(lambda);
      if (!(*ro.dhr_target > 0))
        throw InputError({dhr->base_name, 0, 0}, "dhr", "DHR 0 at " + shortest_text(lambda) + " um: nothing to scale");
    }
    ReferenceSummary s{fit_reference(rows, lambda, ro, where), {}, ro.dhr_target};
    for (const std::string& w : s.fit.warnings) out.warnings.push_back(w);
    if (s.dhr_target && std::fabs(std::log(*s.fit.dhr_free / *s.dhr_target)) > 0.05)
      out.warnings.push_back(shortest_text(lambda) + " um: the rows alone give a DHR of " + num(*s.fit.dhr_free) +
                             ", the DHR file " + num(*s.dhr_target) +
                             ": held to the file, the in-plane RMS of ln(model/measured) went from " +
                             num(s.fit.rms_log_free) + " to the figures reported");
    out.references.push_back(std::move(s));
  }

  const std::string body = body_yaml(o, out.references, dhr, incidence);
  const Material fitted = parse_material(body, o.id + ".yaml").material;
  for (const MeasurementRow& r : m.rows) {
    const SignedGeometry sg{Degrees(r.theta_i), Degrees(r.theta_r), Degrees(r.phi)};
    const BrdfGeometry g = BrdfGeometry::from_directions(sg.wi(), sg.wr());
    out.residuals.push_back({r, classify_row(sg), fitted.eval(fitted.weights_at(r.wavelength_um), g).total()});
  }
  for (ReferenceSummary& s : out.references) {
    std::vector<RowResidual> mine;
    for (const RowResidual& r : out.residuals)
      if (r.row.wavelength_um == s.fit.params.wavelength_um) mine.push_back(r);
    s.figures = figures_of(mine);
  }
  out.yaml = body + source_yaml(m, dhr, o, out.references);
  return out;
}

std::vector<double> leave_one_out(const MeasurementFile& m, const std::optional<DhrFile>& dhr, const MaterialFitOptions& o,
                                  const std::string& where) {
  std::vector<double> out;
  for (size_t i = 0; i < m.rows.size(); ++i) {
    MeasurementFile rest = m;
    rest.rows.erase(rest.rows.begin() + static_cast<std::ptrdiff_t>(i));
    const Material fitted = parse_material(fit_material(rest, dhr, o, where).yaml, o.id + ".yaml").material;
    const MeasurementRow& r = m.rows[i];
    const SignedGeometry sg{Degrees(r.theta_i), Degrees(r.theta_r), Degrees(r.phi)};
    out.push_back(std::log(fitted.eval(fitted.weights_at(r.wavelength_um), BrdfGeometry::from_directions(sg.wi(), sg.wr())).total() /
                           r.brdf));
  }
  return out;
}

}  // namespace nefbm
