#include "reports/energy_report.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include <nlohmann/json.hpp>

#include "io/atomic_file.h"
#include "reports/stability_report.h"
#include "reports/dhr_spectrum.h"
#include "reports/grazing_energy.h"
#include "reports/report_table.h"
#include "reports/xy_plot.h"
#include "render/surface_material.h"
#include "sampling/albedo_estimate.h"
#include "text_format.h"

namespace nefbm {

namespace {

const std::vector<double> kAngles{0, 10, 20, 30, 40, 50, 60, 70, 75, 80, 85, 87, 88, 89, 89.5, 89.9};
constexpr int kSamples = 1 << 14;  // sampler estimate a point
constexpr uint64_t kSeed = 20261215;

struct Row {
  double theta, total, first_surface, diffuse, volumetric, table, sampled, sampled_se;
  // brdf_values: model: the model's albedo estimated through the tables'
  // density as such a render samples it, its standard error, and the
  // estimator's relative variance a sample (0 where the density follows f cos
  // exactly): what the table costs a model-values render in noise.
  double model_values = 0.0, model_values_se = 0.0, model_values_rel_var = 0.0;
};

// The channel's mean DHR, where the material gives a spectrum; -1 otherwise.
double channel_dhr(const Material& m, const Channel& ch) {
  if (!m.dhr()) return -1.0;
  double num = 0, den = 0;
  for (int i = 0; i < 200; ++i) {
    const double l = ch.weight.front() + (i + 0.5) * (ch.weight.back() - ch.weight.front()) / 200;
    num += ch.weight(l) * (*m.dhr())(l);
    den += ch.weight(l);
  }
  return num / den;
}

struct ChannelEnergy {
  std::string channel, resolution;
  double dhr = -1.0;
  double paper_grazing = 0.0;  // 1 + pi rho_D + 4 pi rho_V
  std::vector<Row> rows;
  double first_above_1 = -1.0, first_above_dhr = -1.0, first_surface_above_1 = -1.0;
};

// A first angle or a DHR that does not exist (-1 above): null in JSON, an
// empty cell in CSV.
nlohmann::ordered_json or_null(double v) { return v < 0 ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(v); }
std::string cell(double v, const char* fmt) { return v < 0 ? std::string() : format(fmt, v); }

// Where grazing incidence begins, deg: an albedo above 1 from here on is the
// model's known flaw, below it a warning.
constexpr double kGrazingDeg = 85.0;

bool is_above_dhr(const ChannelEnergy& e, const Row& r) { return e.dhr >= 0 && r.total > e.dhr * (1.0 + 1e-6); }

// A material as a render with brdf_values: model samples and evaluates it.
std::shared_ptr<const TabulatedMaterial> model_valued(const MaterialTables& mt) {
  const std::shared_ptr<const Material> m(mt.material, [](const Material*) {});
  std::array<ReferenceWeights, 3> w;
  std::array<TabulatedMaterial::Channel, 3> ch;
  for (int c = 0; c < 3; ++c) {
    w[c] = m->weights_for(default_channels()[c]);
    ch[c] = {mt.channels[c].table, mt.channels[c].sampler};
  }
  return std::make_shared<const TabulatedMaterial>(ch, std::make_shared<const ChannelModel>(m, w));
}

MonteCarloEstimate model_values_albedo(const SurfaceMaterial& s, int c, double theta) {
  const Vec3 wo = direction(Degrees(theta), Degrees(0.0));
  return estimate_mean(kSamples, Rng(kSeed, static_cast<uint64_t>(theta * 1e6) + 1),
                       [&](const std::array<double, 4>& u) -> std::optional<double> {
                         const SurfaceSample d = s.sample(wo, u, {1, 1, 1});
                         if (!d.valid) return std::nullopt;
                         return d.f[c] * d.wi.z / d.pdf;
                       });
}

ChannelEnergy channel_energy(const Material& m, int c, const TableArtifact& t, const SurfaceMaterial& model_values) {
  const Channel& ch = default_channels()[c];
  const ReferenceWeights w = m.weights_for(ch);
  ChannelEnergy e;
  e.channel = ch.name;
  e.resolution = t.table->resolution().str();
  e.dhr = channel_dhr(m, ch);
  // The volumetric albedo is 4 pi rho_V (1 - ln 2) at normal incidence.
  const BrdfTerms normal = m.albedo(w, Degrees(0.0));
  e.paper_grazing = 1.0 + normal.diffuse + normal.volumetric / (1.0 - std::log(2.0));
  const SplitSampler sampler(*t.sampler);
  for (double th : kAngles) {
    const BrdfTerms a = m.albedo(w, Degrees(th));
    const MonteCarloEstimate mc = estimate_albedo(sampler, th, kSamples, kSeed);
    e.rows.push_back({th, a.total(), a.first_surface, a.diffuse, a.volumetric, table_albedo(*t.table, th), mc.mean,
                      mc.stderr_});
    if (th < 90.0) {
      const MonteCarloEstimate mv = model_values_albedo(model_values, c, th);
      Row& r = e.rows.back();
      r.model_values = mv.mean;
      r.model_values_se = mv.stderr_;
      r.model_values_rel_var = mv.mean > 0.0 ? mv.samples * mv.stderr_ * mv.stderr_ / (mv.mean * mv.mean) : 0.0;
    }
    if (e.first_above_1 < 0 && a.total() > 1.0) e.first_above_1 = th;
    if (e.first_above_dhr < 0 && is_above_dhr(e, e.rows.back())) e.first_above_dhr = th;
    if (e.first_surface_above_1 < 0 && a.first_surface > 1.0) e.first_surface_above_1 = th;
  }
  return e;
}

const Row& at(const ChannelEnergy& e, double theta) {
  return *std::find_if(e.rows.begin(), e.rows.end(), [&](const Row& r) { return r.theta == theta; });
}

// The angles of kAngles where `holds` is true, as runs: "never", "at 0 deg",
// "from 60 to 75 deg", "from 85 deg" (a run that reaches the last angle), joined
// by "and". A first angle alone would misdescribe a property that comes and
// goes (above the DHR at 0 deg, below it from 10 to 80, above again from 85).
template <class Pred>
std::string angles_where(const std::vector<Row>& rows, Pred holds) {
  std::string text;
  for (size_t i = 0; i < rows.size();) {
    if (!holds(rows[i])) {
      ++i;
      continue;
    }
    size_t end = i;
    while (end + 1 < rows.size() && holds(rows[end + 1])) ++end;
    text += text.empty() ? "" : " and ";
    if (end + 1 == rows.size() && end > i) text += format("from %g deg", rows[i].theta);
    else if (end == i) text += format("at %g deg", rows[i].theta);
    else text += format("from %g to %g deg", rows[i].theta, rows[end].theta);
    i = end + 1;
  }
  return text.empty() ? "never" : text;
}

// Where a table's albedo is off the model's by more than this, up to 85 deg
// (beyond it the model's own albedo diverges), the report warns.
constexpr double kTableTolerance = 0.05;
constexpr double kTableCheckedToDeg = 85.0;
double table_error(const Row& r) { return r.table / r.total - 1.0; }
// |table_error| where it is checked, 0 beyond.
double checked_table_error(const Row& r) { return r.theta <= kTableCheckedToDeg ? std::abs(table_error(r)) : 0.0; }
bool table_off(const Row& r) { return checked_table_error(r) > kTableTolerance; }

// The rows at 0, 80, 85 and 89.9 deg as grazing_explanation() reads them.
std::vector<GrazingPoint> grazing_figures(const ChannelEnergy& e) {
  std::vector<GrazingPoint> points;
  for (double th : {0.0, 80.0, 85.0, 89.9}) {
    const Row& r = at(e, th);
    points.push_back({r.theta, r.total, r.first_surface, r.table});
  }
  return points;
}

void plot_material(const std::string& path, const std::string& name, const Material& m,
                   const std::vector<ChannelEnergy>& channels) {
  Plot p;
  p.title = name + " " + m.info().name + ": directional albedo";
  p.x = {"theta_i (deg)", Scale::linear, std::make_pair(0.0, 90.0), 10.0};
  p.y = {"albedo (dimensionless)", Scale::log10, std::nullopt, 0.0};
  const int colours[3] = {1, 2, 0};  // R vermillion, G bluish green, B blue
  for (int c = 0; c < 3; ++c) {
    const ChannelEnergy& e = channels[c];
    Series model{"model " + e.channel, {}, {}, Marks::line, Dash::solid, colours[c], {}, {}};
    Series table{"table " + e.channel + " " + e.resolution, {}, {}, Marks::points, Dash::solid, colours[c], {}, {}};
    for (const Row& r : e.rows) {
      model.x.push_back(r.theta), model.y.push_back(r.total);
      table.x.push_back(r.theta), table.y.push_back(r.table);
    }
    p.series.push_back(model);
    p.series.push_back(table);
  }
  const ChannelEnergy& g = channels[1];
  Series sampled{"sampler G (1 s.e.)", {}, {}, Marks::points, Dash::solid, 3, {}, {}};
  Series fs{"first surface G", {}, {}, Marks::line, Dash::dashed, 4, {}, {}};
  Series vol{"volumetric G", {}, {}, Marks::line, Dash::dotted, 5, {}, {}};
  for (const Row& r : g.rows) {
    sampled.x.push_back(r.theta), sampled.y.push_back(r.sampled), sampled.err_low.push_back(r.sampled_se);
    fs.x.push_back(r.theta), fs.y.push_back(r.first_surface);
    vol.x.push_back(r.theta), vol.y.push_back(r.volumetric);
  }
  p.series.push_back(sampled);
  p.series.push_back(fs);
  // A log axis cannot show 0: a material without a volumetric term (a metal)
  // gets no such line, and its legend says so.
  if (std::any_of(vol.y.begin(), vol.y.end(), [](double v) { return v > 0.0; })) p.series.push_back(vol);
  else p.series.push_back({"volumetric G: 0", {}, {}, Marks::line, Dash::dotted, 5, {}, {}});
  p.references.push_back(ReferenceLine::at_y(1.0, "albedo 1"));
  p.references.push_back(ReferenceLine::at_y(g.paper_grazing, "paper's grazing value G"));
  if (g.dhr > 0) p.references.push_back(ReferenceLine::at_y(g.dhr, "DHR G"));
  write_svg_plot(path, p);
}

}  // namespace

ReportSummary write_energy_report(const ReportContext& ctx, const std::string& dir) {
  ReportSummary s;
  s.kind = "energy";
  s.title = "Grazing-angle energy";
  nlohmann::ordered_json j = nlohmann::ordered_json::array();
  std::string csv = "material,channel,resolution,theta_i,albedo,first_surface,diffuse,volumetric,albedo_table,"
                    "albedo_sampled,albedo_sampled_stderr,above_1,above_dhr,table_error,albedo_model_values,"
                    "albedo_model_values_stderr,model_values_rel_variance\n";
  std::string errors = "material,name,channel,resolution";
  for (double th : kAngles) errors += format(",table_error_%g", th);
  errors += "\n";
  std::string overview = "material,name,channel,albedo_0,albedo_85,albedo_89.9,growth_85_to_89.9,paper_grazing,"
                         "model_over_paper_89.9,first_above_1_deg,first_above_dhr_deg,first_surface_above_1_deg,dhr\n";
  ReportSection first;
  first.title = "Overview";
  first.text = "Directional albedo a(theta_i) = integral of rho cos theta_r over the hemisphere, per channel. "
               "The paper gives 1 + pi rho_D + 4 pi rho_V at grazing incidence (its first-surface term tending to 1); "
               "the model's first-surface albedo instead grows without bound as theta_i -> 90 deg (spec section 5). "
               "In energy.csv, albedo_table is the tabulated BRDF's albedo and albedo_sampled a Monte Carlo estimate "
               "through the alias maps, " +
               std::to_string(kSamples) + " samples a point.";
  int above_1 = 0, above_1_early = 0, above_dhr = 0;
  std::vector<ReportSection> per_material;
  for (const MaterialTables& mt : ctx.materials) {
    const Material& m = *mt.material;
    std::vector<ChannelEnergy> channels;
    const std::shared_ptr<const TabulatedMaterial> model_values = model_valued(mt);
    for (int c = 0; c < 3; ++c) channels.push_back(channel_energy(m, c, mt.channels[c], *model_values));
    for (const ChannelEnergy& e : channels) {
      nlohmann::ordered_json rows = nlohmann::ordered_json::array();
      for (const Row& r : e.rows) {
        const bool a1 = r.total > 1.0, ad = is_above_dhr(e, r);
        rows.push_back({{"theta_i", r.theta}, {"albedo", r.total}, {"first_surface", r.first_surface},
                        {"diffuse", r.diffuse}, {"volumetric", r.volumetric}, {"albedo_table", r.table},
                        {"albedo_sampled", r.sampled}, {"albedo_sampled_stderr", r.sampled_se},
                        {"above_1", a1}, {"above_dhr", ad}, {"table_error", table_error(r)},
                        {"albedo_model_values", r.model_values}, {"albedo_model_values_stderr", r.model_values_se},
                        {"model_values_rel_variance", r.model_values_rel_var}});
        csv += format("%s,%s,%s,%g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.3g,%d,%d,%.6g,%.9g,%.3g,%.4g\n", mt.name.c_str(),
                      e.channel.c_str(), e.resolution.c_str(), r.theta, r.total, r.first_surface, r.diffuse, r.volumetric,
                      r.table, r.sampled, r.sampled_se, a1, ad, table_error(r), r.model_values, r.model_values_se,
                      r.model_values_rel_var);
      }
      errors += format("%s,\"%s\",%s,%s", mt.name.c_str(), m.info().name.c_str(), e.channel.c_str(), e.resolution.c_str());
      for (const Row& r : e.rows) errors += format(",%.4g", table_error(r));
      errors += "\n";
      const Row &a0 = at(e, 0), &a85 = at(e, 85), &a90 = at(e, 89.9);
      const double growth = a90.total / a85.total, vs_paper = a90.total / e.paper_grazing;
      j.push_back({{"material", mt.name}, {"name", m.info().name}, {"channel", e.channel}, {"resolution", e.resolution},
                   {"dhr", or_null(e.dhr)}, {"paper_grazing", e.paper_grazing}, {"growth_85_to_89.9", growth},
                   {"first_above_1_deg", or_null(e.first_above_1)}, {"first_above_dhr_deg", or_null(e.first_above_dhr)},
                   {"first_surface_above_1_deg", or_null(e.first_surface_above_1)}, {"rows", rows}});
      overview += format("%s,\"%s\",%s,%.6g,%.6g,%.6g,%.4g,%.6g,%.4g,%s,%s,%s,%s\n", mt.name.c_str(),
                         m.info().name.c_str(), e.channel.c_str(), a0.total, a85.total, a90.total, growth,
                         e.paper_grazing, vs_paper, cell(e.first_above_1, "%g").c_str(),
                         cell(e.first_above_dhr, "%g").c_str(), cell(e.first_surface_above_1, "%g").c_str(),
                         cell(e.dhr, "%.4g").c_str());
      above_1 += e.first_above_1 >= 0;
      above_dhr += e.first_above_dhr >= 0;
      // The model's gain toward grazing is its known flaw (the summary counts
      // it); a gain already below kGrazingDeg is warned of.
      const bool early = e.first_above_1 >= 0 && e.first_above_1 < kGrazingDeg;
      above_1_early += early;
      if (early)
        s.flags.push_back({"warning", format("%s %s %s: albedo exceeds 1 below %g deg, %s (%.3g at 89.9 deg)", mt.name.c_str(),
                                             m.info().name.c_str(), e.channel.c_str(), kGrazingDeg,
                                             angles_where(e.rows, [](const Row& r) { return r.total > 1.0; }).c_str(),
                                             a90.total)});
      // A table that loses or gains energy against the model at any angle up to 85 deg.
      const auto worst = std::max_element(e.rows.begin(), e.rows.end(), [](const Row& a, const Row& b) {
        return checked_table_error(a) < checked_table_error(b);
      });
      if (table_off(*worst))
        s.flags.push_back({"warning", format("%s %s %s: the %s table's albedo is more than %g%% off the model's %s "
                                             "(%+.1f%% at %g deg)",
                                             mt.name.c_str(), m.info().name.c_str(), e.channel.c_str(),
                                             e.resolution.c_str(), 100.0 * kTableTolerance,
                                             angles_where(e.rows, table_off).c_str(), 100.0 * table_error(*worst),
                                             worst->theta)});
    }
    const std::string svg = "albedo_" + mt.name + ".svg";
    plot_material(dir + "/" + svg, mt.name, m, channels);
    ReportSection sec;
    sec.title = mt.name + " " + m.info().name;
    const ChannelEnergy& g = channels[1];
    const std::string above_dhr_text =
        g.dhr < 0 ? std::string("(the material gives no DHR spectrum)")
                  : format("above the DHR (%.3g) %s", g.dhr,
                           angles_where(g.rows, [&](const Row& r) { return is_above_dhr(g, r); }).c_str());
    sec.text = format("G: albedo %.4g at 0 deg, %.4g at 85 deg, %.4g at 89.9 deg (x%.3g from 85 deg); the paper's "
                      "grazing value is %.4g. Albedo above 1 %s, %s; the first-surface "
                      "term alone exceeds the paper's limit of 1 %s.",
                      at(g, 0).total, at(g, 85).total, at(g, 89.9).total, at(g, 89.9).total / at(g, 85).total,
                      g.paper_grazing, angles_where(g.rows, [](const Row& r) { return r.total > 1.0; }).c_str(),
                      above_dhr_text.c_str(), angles_where(g.rows, [](const Row& r) { return r.first_surface > 1.0; }).c_str());
    sec.text += " " + grazing_explanation(grazing_figures(g), g.channel, g.resolution, kTableTolerance);
    sec.text += format(" With brdf_values: model a render is unbiased for the model whatever the table (G through "
                       "the tables' density: %.4g at 60 deg against %.4g, %.4g at 85 deg against %.4g); the table's "
                       "density costs noise instead, a relative variance a sample of %.3g at 0 deg, %.3g at 60 and "
                       "%.3g at 85 deg (0 for a density that follows the model exactly).",
                       at(g, 60).model_values, at(g, 60).total, at(g, 85).model_values, at(g, 85).total,
                       at(g, 0).model_values_rel_var, at(g, 60).model_values_rel_var, at(g, 85).model_values_rel_var);
    sec.figures.push_back({svg, "Directional albedo (dimensionless, log scale) against theta_i (deg): the model per "
                                "channel (lines), the table (points), the alias sampler for G with one standard "
                                "error, and the G first-surface and volumetric terms; albedo 1, the paper's grazing "
                                "value and the DHR as dashed lines."});
    const std::string dhr_svg = "dhr_" + mt.name + ".svg";
    write_svg_plot(dir + "/" + dhr_svg, dhr_spectrum_plot(m, mt.name, default_channels()));
    sec.figures.push_back(
        {dhr_svg, m.dhr() ? format("DHR (dimensionless) against wavelength (um), as the paper's Fig. 3: the material's "
                                   "DHR spectrum (line, measured at theta_i = %g deg), its value at each reference "
                                   "wavelength (points), and the model's own DHR A_j there, which eq. 11 scales to "
                                   "the spectrum (points); shaded, the R, G and B channels' bands.",
                                   m.dhr_incidence_deg())
                          : format("The material gives no DHR spectrum: the model's own DHR A_j (dimensionless, "
                                   "theta_i = %g deg) at each reference wavelength (um, points), with the R, G and "
                                   "B channels' bands shaded.",
                                   m.dhr_incidence_deg())});
    per_material.push_back(std::move(sec));
  }
  write_file_atomically(dir + "/energy.json", j.dump(1) + "\n");
  write_file_atomically(dir + "/energy.csv", csv);  // its JSON is energy.json, nested by material
  write_table(dir, "overview", overview, {"material", "name", "channel"});
  write_table(dir, "table_error", errors, {"material", "name", "channel", "resolution"});
  first.tables.push_back({"overview.csv", "Per material and channel: albedo at 0, 85 and 89.9 deg, growth from 85 to "
                                          "89.9 deg, the paper's grazing value and the model's ratio to it, the first "
                                          "angle above 1 and above the DHR, and the first at which the "
                                          "first-surface term alone exceeds 1 (each empty where it never does), and "
                                          "the channel's DHR (empty where the material gives no DHR spectrum).", 40});
  first.tables.push_back({"table_error.csv", "Per material and channel: the table's albedo error against the model's, "
                                             "albedo_table / albedo - 1, at each incidence angle (deg) for the "
                                             "resolution the job tabulates it at.", 40});
  first.tables.push_back({"energy.csv", "Every angle, term and estimate; albedo_model_values is the model's albedo "
                                        "estimated as a brdf_values: model render samples it (the tables as density, "
                                        "the model's values), and model_values_rel_variance that estimator's relative "
                                        "variance a sample: the noise the table's density costs such a render.", 16});
  first.data.push_back({"energy.json", "The same, as JSON."});
  s.sections.push_back(std::move(first));
  if (!ctx.renders.empty()) s.sections.push_back(energy_balance_section(ctx, dir, s.flags));
  for (ReportSection& sec : per_material) s.sections.push_back(std::move(sec));
  const size_t n = 3 * ctx.materials.size();
  s.summary.push_back(format("%zu material channels: %d exceed albedo 1 below 90 deg (%d of them already below "
                             "%g deg, each warned of) and %d exceed their DHR.",
                             n, above_1, above_1_early, kGrazingDeg, above_dhr));
  s.summary.push_back("The model's first-surface albedo grows without bound toward 90 deg, where the paper states "
                      "1 + pi rho_D + 4 pi rho_V: see model_over_paper_89.9 in the overview.");
  return s;
}

}  // namespace nefbm
