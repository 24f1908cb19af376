#include "reports/stability_report.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "io/atomic_file.h"
#include "reports/grazing_energy.h"
#include "reports/heat_map.h"
#include "reports/report_table.h"
#include "reports/xy_plot.h"
#include "text_format.h"

namespace nefbm {

namespace {

nlohmann::json read_json(const std::string& path) {
  std::ifstream in(path);
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (!in || j.is_discarded()) throw std::runtime_error(path + ": unreadable render statistics");
  return j;
}

std::string render_name(const RenderInput& r) { return r.scene->name + (r.point.empty() ? "" : "/" + r.point); }

struct Stiffness {
  double peak_to_mean = 0.0;     // the residual's largest cell over its mean cell (projected-solid-angle weighted)
  double min_entropy = 1.0, mean_entropy = 0.0;  // of the alias rows, over log(cells): 1 uniform, 0 one cell
  int empty_rows = 0, rows = 0;
};

Stiffness stiffness(const TableArtifact& t) {
  Stiffness s;
  const BrdfTable& b = *t.table;
  const Resolution& r = b.resolution();
  double peak = 0.0, sum = 0.0;
  for (int i = 0; i < r.m; ++i)
    for (int j = 0; j < r.n; ++j)
      for (int k = 0; k < r.r; ++k) {
        const double v = b.residual(i, j, k);
        peak = std::max(peak, v);
        sum += v;
      }
  const double mean = sum / (static_cast<double>(r.m) * r.n * r.r);
  s.peak_to_mean = mean > 0.0 ? peak / mean : 0.0;
  double entropy_sum = 0.0;
  for (const AliasMap& row : t.sampler->rows()) {
    ++s.rows;
    if (row.empty()) {
      ++s.empty_rows;
      continue;
    }
    double h = 0.0;
    for (double p : row.pmf())
      if (p > 0.0) h -= p * std::log(p);
    const double hn = row.size() > 1 ? h / std::log(static_cast<double>(row.size())) : 1.0;
    s.min_entropy = std::min(s.min_entropy, hn);
    entropy_sum += hn;
  }
  const int filled = s.rows - s.empty_rows;
  s.mean_entropy = filled > 0 ? entropy_sum / filled : 0.0;
  if (filled == 0) s.min_entropy = 0.0;
  return s;
}

// The spp each tile of an error-targeted render reached (its tiles.json, which
// the merge gathers from beside the checkpoints) as a heat map, a cell a tile.
ReportFile tile_spp_picture(const RenderInput& r, const std::string& dir, size_t index, std::vector<ReportFlag>& flags) {
  const SceneJob& sj = *r.scene;
  const nlohmann::json tiles = read_json(std::filesystem::path(r.stats_json).replace_filename("tiles.json").string());
  HeatMap h;
  h.title = render_name(r) + ": spp reached per tile";
  h.value_label = "samples per pixel";
  h.columns = (sj.spec.image.width + sj.tile - 1) / sj.tile;
  h.rows = (sj.spec.image.height + sj.tile - 1) / sj.tile;
  h.values.assign(static_cast<size_t>(h.columns) * h.rows, std::nan(""));
  h.scale = Scale::log10;
  h.cell_pixels = std::max(4, 384 / std::max(h.columns, h.rows));
  int capped = 0;
  for (const auto& t : tiles) {
    const int x = t["rect"][0].get<int>() / sj.tile, y = t["rect"][1].get<int>() / sj.tile;
    h.values[static_cast<size_t>(y) * h.columns + x] = t["spp"].get<int>();
    capped += t["stopped"].get<std::string>() == "cap";
  }
  if (capped > 0)
    flags.push_back({"warning", format("%s: %d of %zu tiles hit max_spp (%d) before relative error %g",
                                       render_name(r).c_str(), capped, tiles.size(), sj.max_spp, sj.target_rel_error)});
  const std::string file = format("tile_spp_%zu.png", index);
  write_heat_map_png(dir + "/" + file, h);
  return {file, format("%s: samples per pixel each tile reached before its relative error fell to %g (or max_spp %d); "
                       "log colour scale.", render_name(r).c_str(), sj.target_rel_error, sj.max_spp)};
}

// Per rendered material: the albedo figures at 80-89.9 deg for every channel
// (grazing.csv), and for G a sentence an angle saying what is the model's own
// gain and what is table error.
ReportSection grazing_section(const ReportContext& ctx, const std::string& dir) {
  ReportSection sec;
  sec.title = "Grazing energy of the materials";
  std::string csv = "material,channel,resolution,theta_i,albedo,first_surface,gain_from_normal,albedo_table,table_error\n";
  for (const MaterialTables& mt : ctx.materials)
    for (int c = 0; c < 3; ++c) {
      const Channel& ch = default_channels()[c];
      const BrdfTable& t = *mt.channels[c].table;
      const std::vector<GrazingPoint> points = grazing_points(*mt.material, mt.material->weights_for(ch), t);
      const GrazingPoint& normal = points.front();
      if (ch.name == "G") sec.text += (sec.text.empty() ? "" : "\n\n") + mt.name + " G:";
      for (const GrazingPoint& p : points) {
        if (p.theta == 0.0) continue;
        csv += format("%s,%s,%s,%g,%.9g,%.9g,%.6g,%.9g,%.6g\n", mt.name.c_str(), ch.name.c_str(),
                      t.resolution().str().c_str(), p.theta, p.albedo, p.first_surface, p.albedo / normal.albedo, p.table,
                      p.table_error());
        if (ch.name == "G") sec.text += " " + grazing_point_sentence(normal, p, t.resolution().str());
      }
    }
  write_table(dir, "grazing", csv, {"material", "channel", "resolution"});
  sec.tables.push_back({"grazing.csv", "Per material, channel and incidence angle from 80 to 89.9 deg: the model's "
                                       "albedo and first-surface term (dimensionless), the albedo's ratio to its value "
                                       "at normal incidence (the model's own grazing gain), the table's albedo and its "
                                       "error against the model's, albedo_table / albedo - 1 (table error).", 24});
  return sec;
}

}  // namespace

ReportSection energy_balance_section(const ReportContext& ctx, const std::string& dir, std::vector<ReportFlag>& flags) {
  ReportSection sec;
  sec.title = "Energy balance of the renders";
  sec.text = "At each bounce of every path: the luminance of the path throughput arriving at the surfaces, and what "
             "their sampled continuations send on (arriving x f cos / pdf, before Russian roulette). Throughput is "
             "dimensionless (each path reaches its first surface with 1), so at bounce 1 the arriving sum is the count "
             "of vertices. Their ratio is the mean directional albedo the paths met at that bounce; above 1, the "
             "materials gained energy there.";
  std::string csv = "render,bounce,vertices,arriving,sent,ratio,and_later\n";
  Plot p;
  p.title = "Energy sent on / arriving, per bounce";
  p.x = {"bounce", Scale::linear, std::nullopt, 1.0};
  p.y = {"sent / arriving (dimensionless)", Scale::linear, std::nullopt, 0.0};
  p.references.push_back(ReferenceLine::at_y(1.0, "no gain"));
  for (const RenderInput& r : ctx.renders) {
    const nlohmann::json j = read_json(r.stats_json);
    Series s{render_name(r), {}, {}, Marks::line_points, Dash::solid, -1, {}, {}};
    for (const auto& b : j["bounces"]) {
      const double ratio = b["ratio"].get<double>();
      csv += format("%s,%d,%llu,%.9g,%.9g,%.6g,%d\n", render_name(r).c_str(), b["bounce"].get<int>(),
                    static_cast<unsigned long long>(b["vertices"].get<uint64_t>()), b["arriving"].get<double>(),
                    b["sent"].get<double>(), ratio, b["last"].get<bool>() ? 1 : 0);
      s.x.push_back(b["bounce"].get<int>());
      s.y.push_back(ratio);
      if (ratio > 1.0 + 1e-3 && b["vertices"].get<uint64_t>() >= 1000)
        flags.push_back({"warning", format("%s gains energy at bounce %d: sent / arriving = %.4f",
                                           render_name(r).c_str(), b["bounce"].get<int>(), ratio)});
    }
    if (ctx.renders.size() <= 12) p.series.push_back(std::move(s));
  }
  write_table(dir, "energy_balance", csv, {"render"});
  sec.tables.push_back({"energy_balance.csv", "Per render and bounce (the last bounce, with and_later 1, counts every "
                                              "later one): path vertices, the luminance of the path throughput arriving "
                                              "and sent on (dimensionless, summed over the vertices), and their "
                                              "ratio.", 24});
  if (!p.series.empty()) {
    write_svg_plot(dir + "/energy_balance.svg", p);
    sec.figures.push_back({"energy_balance.svg", "Ratio of the energy sent on to the energy arriving (dimensionless) "
                                                 "at each bounce, per render; 1: no gain or loss."});
  }
  return sec;
}

ReportSummary write_stability_report(const ReportContext& ctx, const std::string& dir) {
  ReportSummary s;
  s.kind = "stability";
  s.title = "Numerical stability";
  ReportSection renders;
  renders.title = "Renders";
  renders.text = "Non-finite samples are rejected by the film and counted; clamping happens only where a scene sets "
                 "clamp; a firefly pixel is one where a single sample carries more than half of the pixel's "
                 "luminance. A value beyond float range is written to the EXR as +-FLT_MAX and counted as saturated.";
  std::string csv = "render,samples,nonfinite_rejected,saturated_values,clamped,max_sample_luminance,firefly_pixels,pixels,"
                    "worst_firefly_x,worst_firefly_y,worst_firefly_share\n";
  uint64_t nonfinite = 0, clamped = 0, fireflies = 0;
  for (const RenderInput& r : ctx.renders) {
    const nlohmann::json j = read_json(r.stats_json);
    const uint64_t nf = j["nonfinite_rejected"], sat = j["saturated_values"], cl = j["clamped"], ff = j["firefly_pixels"];
    const int pixels = j["width"].get<int>() * j["height"].get<int>();
    std::string worst = ",,";  // none: three empty cells
    if (!j["worst_fireflies"].empty()) {
      const auto& w = j["worst_fireflies"][0];
      worst = format("%d,%d,%.4f", w["x"].get<int>(), w["y"].get<int>(), w["share"].get<double>());
    }
    csv += format("%s,%llu,%llu,%llu,%llu,%.6g,%llu,%d,%s\n", render_name(r).c_str(),
                  static_cast<unsigned long long>(j["samples"].get<uint64_t>()), static_cast<unsigned long long>(nf),
                  static_cast<unsigned long long>(sat), static_cast<unsigned long long>(cl), j["max_sample_luminance"].get<double>(),
                  static_cast<unsigned long long>(ff), pixels, worst.c_str());
    nonfinite += nf, clamped += cl, fireflies += ff;
    if (nf > 0)
      s.flags.push_back({"error", format("%s: %llu non-finite samples rejected", render_name(r).c_str(),
                                         static_cast<unsigned long long>(nf))});
    if (sat > 0)
      s.flags.push_back({"error", format("%s: %llu image values beyond float range, written as +-FLT_MAX",
                                         render_name(r).c_str(), static_cast<unsigned long long>(sat))});
    if (r.scene->target_rel_error > 0.0) renders.figures.push_back(tile_spp_picture(r, dir, renders.figures.size(), s.flags));
    if (ff > static_cast<uint64_t>(pixels) / 100)
      s.flags.push_back({"warning", format("%s: %llu firefly pixels (%.1f%% of the image)", render_name(r).c_str(),
                                           static_cast<unsigned long long>(ff), 100.0 * ff / pixels)});
  }
  write_table(dir, "renders", csv, {"render"});
  renders.tables.push_back({"renders.csv", "Per render: samples, non-finite samples rejected, image values saturated at float range, samples clamped, the "
                                           "largest sample luminance (W/(sr m^2)), firefly pixels, and the worst "
                                           "one (its pixel x and y, and the share of its luminance one sample "
                                           "carries; empty where there is none).", 40});
  s.sections.push_back(std::move(renders));

  ReportSection materials;
  materials.title = "Materials";
  materials.text = "The tables the renders sample (the scenes' materials, at every resolution rendered; a job's "
                   "materials that no scene renders are in the energy and BRDF reports). "
                   "Stiffness of each table: the peak-to-mean of its specular residual over all cells, and the alias "
                   "rows' entropy over log(cells) (1: uniform, 0: one cell). A row with nothing to sample has no "
                   "specular sampling (the cosine branch alone serves it).";
  std::string mcsv = "material,channel,resolution,peak_to_mean,min_row_entropy,mean_row_entropy,empty_rows,rows\n";
  int fallback_tables = 0;
  for (const MaterialTables& mt : ctx.materials)
    for (int c = 0; c < 3; ++c) {
      const Stiffness st = stiffness(mt.channels[c]);
      mcsv += format("%s,%s,%s,%.6g,%.4f,%.4f,%d,%d\n", mt.name.c_str(), default_channels()[c].name.c_str(),
                     mt.channels[c].table->resolution().str().c_str(), st.peak_to_mean, st.min_entropy,
                     st.mean_entropy, st.empty_rows, st.rows);
      if (st.empty_rows > 0) {
        ++fallback_tables;
        s.flags.push_back({"info", format("%s %s: %d of %d alias rows empty (no specular sampling there)",
                                          mt.name.c_str(), default_channels()[c].name.c_str(), st.empty_rows,
                                          st.rows)});
      }
    }
  write_table(dir, "materials", mcsv, {"material", "channel", "resolution"});
  materials.tables.push_back({"materials.csv", "Per material and channel: the table's peak-to-mean, the alias rows' "
                                               "smallest and mean normalised entropy, and empty rows.", 40});
  s.sections.push_back(std::move(materials));
  if (!ctx.materials.empty()) s.sections.push_back(grazing_section(ctx, dir));
  s.sections.push_back(energy_balance_section(ctx, dir, s.flags));
  s.summary.push_back(counted(ctx.renders.size(), "render") + ": " + counted(nonfinite, "non-finite sample") +
                      " rejected, " + std::to_string(clamped) + " clamped, " + counted(fireflies, "firefly pixel") + ".");
  s.summary.push_back(counted(3 * ctx.materials.size(), "rendered material channel") + ": " +
                      std::to_string(fallback_tables) + " with alias rows that needed the fallback (no specular sampling).");
  return s;
}

}  // namespace nefbm
