// nefbm fit: a material file fitted to measured BRDF rows (docs/model.md section 7).

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>

#include <nlohmann/json.hpp>

#include "commands.h"
#include "io/material_file.h"
#include "material_fit.h"
#include "reports/fit_plots.h"
#include "reports/report_table.h"
#include "util/error.h"
#include "util/number_text.h"

namespace nefbm::cli {

namespace {

struct FitOptions {
  std::string measurements, dhr, f0 = "table", fix, range, id, name, category, out, report, note, description;
  bool json = false;
  bool leave_one_out = false;
};

FirstSurface::Form form_option(const std::string& s) {
  if (s == "table") return FirstSurface::Form::table;
  if (s == "gaussian") return FirstSurface::Form::gaussian;
  if (s == "cauchy") return FirstSurface::Form::cauchy;
  throw InputError({"<command line>", 0, 0}, "--f0", "expected table, gaussian or cauchy; got '" + excerpt(s) + "'");
}

nlohmann::ordered_json figures_json(const std::map<std::string, ClassFigures>& f) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (const auto& [k, c] : f) j[k] = {{"rows", c.rows}, {"rms_log", c.rms_log}, {"worst_rel", c.worst_rel}};
  return j;
}

// The RMS of ln(model / measured) over the out-of-plane rows (those of Tables
// 1 and 2), ours and the other model's where the file gives it.
nlohmann::ordered_json out_of_plane_json(const MaterialFit& fit) {
  double sum = 0, other_sum = 0;
  int count = 0, other_count = 0;
  for (const RowResidual& r : fit.residuals) {
    if (in_plane_angles(r.row)) continue;
    sum += r.log_ratio() * r.log_ratio(), ++count;
    if (std::isfinite(r.row.other_model)) other_sum += std::pow(std::log(r.row.other_model / r.row.brdf), 2), ++other_count;
  }
  nlohmann::ordered_json j = {{"rows", count}, {"rms_log", count ? std::sqrt(sum / count) : 0.0}};
  if (other_count) j["other_model_rows"] = other_count, j["other_model_rms_log"] = std::sqrt(other_sum / other_count);
  return j;
}

nlohmann::ordered_json summary_json(const MaterialFit& fit, const std::string& out) {
  nlohmann::ordered_json j = {{"material", out}, {"references", nlohmann::ordered_json::array()}};
  for (const ReferenceSummary& r : fit.references) {
    nlohmann::ordered_json p = nlohmann::ordered_json::array();
    for (const FittedParameter& q : r.fit.parameters)
      p.push_back({{"name", q.name}, {"value", q.value}, {"fixed", q.fixed},
                   {"stderr", std::isfinite(q.stderr_) ? nlohmann::ordered_json(q.stderr_) : nlohmann::ordered_json()}});
    nlohmann::ordered_json e = {{"wavelength_um", r.fit.params.wavelength_um}, {"residuals", figures_json(r.figures)},
                                {"parameters", p}, {"iterations", r.fit.iterations}};
    if (!r.fit.table_nodes_deg.empty()) e["table_nodes_deg"] = r.fit.table_nodes_deg;
    if (r.dhr_target)
      e["dhr"] = {{"target", *r.dhr_target}, {"rows_alone", *r.fit.dhr_free}, {"constrained", *r.fit.dhr_constrained},
                  {"tension_log", std::log(*r.fit.dhr_free / *r.dhr_target)}, {"rms_log_rows_alone", r.fit.rms_log_free}};
    j["references"].push_back(e);
  }
  j["left_out_lines"] = nlohmann::ordered_json::array();
  for (const MeasurementRow& r : fit.left_out) j["left_out_lines"].push_back(r.line);
  j["out_of_plane"] = out_of_plane_json(fit);
  j["warnings"] = fit.warnings;
  return j;
}

std::string csv_number(double v) { return shortest_text(v); }

// The report: every row measured against modeled, the out-of-plane rows as in
// the paper's Tables 1 and 2, and per reference the in-plane plots of
// fit_plots.h, whose file names join the summary as "plots".
void write_report(const std::string& dir, const MaterialFit& fit, const std::string& material_path,
                  nlohmann::ordered_json& summary) {
  create_folders(dir);
  std::string rows = "line,wavelength_um,theta_i,theta_r,phi,class,measured,model,rel_residual\n";
  std::string table = "wavelength_um,theta_i,theta_r,phi,measured,other_model,model,log_ratio,other_log_ratio\n";

  for (const RowResidual& r : fit.residuals) {
    const MeasurementRow& m = r.row;
    const std::string geo = csv_number(m.wavelength_um) + "," + csv_number(m.theta_i) + "," + csv_number(m.theta_r) + "," +
                            csv_number(m.phi);
    rows += std::to_string(m.line) + "," + geo + "," + row_class_name(r.cls) + "," + csv_number(m.brdf) + "," +
            csv_number(r.model) + "," + csv_number(r.model / m.brdf - 1.0) + "\n";
    if (in_plane_angles(m)) continue;
    const bool other = std::isfinite(m.other_model);
    const double other_log = other ? std::log(m.other_model / m.brdf) : 0.0;
    table += geo + "," + csv_number(m.brdf) + "," + (other ? csv_number(m.other_model) : "") + "," + csv_number(r.model) + "," +
             csv_number(r.log_ratio()) + "," + (other ? csv_number(other_log) : "") + "\n";
  }
  write_table(dir, "rows", rows, {"class"});
  write_table(dir, "out_of_plane", table, {});
  summary["plots"] = write_fit_plots(dir, load_material_file(material_path).material, fit);
  write_file_atomically(dir + "/summary.json", summary.dump(2) + "\n");
}

void run(const FitOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  MaterialFitOptions mo;
  mo.form = form_option(o.f0);
  mo.fixed = parse_fix_option(o.fix);
  mo.ranges = parse_range_option(o.range);
  const std::string stem = std::filesystem::path(o.measurements).stem().string();
  mo.id = o.id.empty() ? stem : o.id;
  mo.name = o.name.empty() ? stem : o.name;
  mo.category = o.category;
  mo.note = o.note;
  mo.description = o.description;
  const MeasurementFile m = read_measurements(o.measurements);
  std::optional<DhrFile> dhr;
  if (!o.dhr.empty()) dhr = read_dhr(o.dhr);
  const MaterialFit fit = fit_material(m, dhr, mo, o.measurements);
  write_file_atomically(o.out, fit.yaml);
  for (const std::string& w : fit.warnings) std::cerr << "nefbm: " << w << "\n";
  nlohmann::ordered_json j = summary_json(fit, o.out);
  if (o.leave_one_out) {
    const std::vector<double> loo = leave_one_out(m, dhr, mo, o.measurements);
    double sum = 0;
    nlohmann::ordered_json rows = nlohmann::ordered_json::array();
    for (size_t i = 0; i < loo.size(); ++i) {
      sum += loo[i] * loo[i];
      rows.push_back({{"line", m.rows[i].line}, {"log_ratio", loo[i]}});
    }
    j["leave_one_out"] = {{"rms_log", std::sqrt(sum / static_cast<double>(loo.size()))}, {"rows", rows}};
  }
  if (!o.report.empty()) write_report(o.report, fit, o.out, j);
  j["seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (o.json) {
    std::cout << j.dump() << "\n";
    return;
  }
  for (const ReferenceSummary& r : fit.references) {
    std::printf("%g um:", r.fit.params.wavelength_um);
    for (const auto& [k, c] : r.figures) std::printf("  %s %d rows, rms log %.4g, worst %.3g", k.c_str(), c.rows, c.rms_log, c.worst_rel);
    std::printf("\n");
    for (const FittedParameter& q : r.fit.parameters)
      std::printf("  %-10s %-12.6g %s\n", q.name.c_str(), q.value,
                  q.fixed ? "(fixed)" : ("+- " + (std::isfinite(q.stderr_) ? shortest_text(q.stderr_) : "unbounded")).c_str());
  }
  std::printf("wrote %s in %.2f s\n", o.out.c_str(), j["seconds"].get<double>());
}

}  // namespace

void add_fit_command(CLI::App& app) {
  auto o = std::make_shared<FitOptions>();
  CLI::App* cmd = app.add_subcommand("fit", "Fit a material file to measured BRDF rows");
  cmd->add_option("--measurements", o->measurements, "CSV: wavelength_um,theta_i,theta_r,phi,brdf[,sigma|weight][,other_model]")->required();
  cmd->add_option("--dhr", o->dhr, "CSV: wavelength_um,dhr[,incidence_deg]: eq. 11's spectrum, each reference's DHR held to it");
  cmd->add_option("--f0", o->f0, "f0 form: table, gaussian or cauchy")->capture_default_str();
  cmd->add_option("--fix", o->fix, "Parameters held, NAME=VALUE comma-separated (n, k, rho_d, rho_v, tau, omega, B, s)");
  cmd->add_option("--range", o->range, "Ranges parameters are kept in, NAME=LO..HI comma-separated (tau=3..40,omega=20..80)");
  cmd->add_option("--id", o->id, "Catalog id (default: the measurement file's stem)");
  cmd->add_option("--name", o->name, "Material name (default: the measurement file's stem)");
  cmd->add_option("--category", o->category, "NEF category (paint, metal, ...)")->required();
  cmd->add_option("--note", o->note, "Text kept in the file's source.note: what was chosen, and why");
  cmd->add_option("--description", o->description, "Text kept as the file's description");
  cmd->add_option("--out", o->out, "The material file written")->required();
  cmd->add_option("--report", o->report, "Folder for the report: rows, out-of-plane table, plots, summary");
  cmd->add_flag("--json", o->json, "Print the summary as one JSON object");
  cmd->add_flag("--leave-one-out", o->leave_one_out,
                "Also fit once without each row and report its prediction (ln(model / measured), and their RMS)");
  cmd->callback([o] { run(*o); });
}

}  // namespace nefbm::cli
