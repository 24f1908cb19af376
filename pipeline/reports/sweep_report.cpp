#include "reports/sweep_report.h"

#include <chrono>
#include <cmath>
#include <map>

#include <nlohmann/json.hpp>

#include "image/exr_file.h"
#include "io/atomic_file.h"
#include "reports/convergence_report.h"
#include "reports/report_table.h"
#include "reports/xy_plot.h"
#include "sampling/table_sampler.h"
#include "tables/table_error.h"
#include "text_format.h"

namespace nefbm {

namespace {

double cells(const Resolution& r) { return static_cast<double>(r.m) * r.n * r.r; }

struct Point {
  Resolution res;
  double build_s, l2, max_rel, albedo_max;
  double albedo_at[3];  // at 0, 60, 85 deg
  size_t table_bytes, alias_bytes;  // the table, and its alias maps (as tabulate counts them)
};

const double kAt[3] = {0.0, 60.0, 85.0};

Point measure(const Material& m, const Channel& ch, const BrdfTable& t) {
  const ReferenceWeights w = m.weights_for(ch);
  Point p{t.resolution(), 0, 0, 0, 0, {0, 0, 0}, t.bytes(), TableSampler::bytes_for(t.resolution())};
  // Rebuilt here, uncached: build_s is a measurement, not the cache's 0.
  const auto t0 = std::chrono::steady_clock::now();
  (void)build_tables(m, {w}, t.resolution());
  p.build_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const TableError e = measure_table_error(m, w, t);
  p.l2 = e.l2_rel;
  p.max_rel = e.max_rel;
  for (int a = 0; a < 3; ++a) {
    const double model = m.albedo(w, Degrees(kAt[a])).total();
    p.albedo_at[a] = model > 0 ? std::abs(table_albedo(t, kAt[a]) - model) / model : 0.0;
  }
  return p;
}

}  // namespace

ReportSummary write_sweep_report(const ReportContext& ctx, const std::string& dir) {
  const ReportSpec& spec = *ctx.spec;
  ReportSummary s;
  s.kind = "sweep";
  s.title = "Resolution sweep";
  // Materials by id, each with its swept tables in resolution order.
  std::map<std::string, std::vector<const MaterialTables*>> by_material;
  for (const MaterialTables& mt : ctx.materials) by_material[mt.name].push_back(&mt);
  std::string csv = "material,channel,resolution,cells,build_s,bytes,table_bytes,l2_rel,max_rel,albedo_err_0,"
                    "albedo_err_60,albedo_err_85,albedo_err_max\n";
  nlohmann::ordered_json rec = nlohmann::ordered_json::object();
  for (auto& [id, list] : by_material) {
    std::sort(list.begin(), list.end(), [](const MaterialTables* a, const MaterialTables* b) {
      return cells(a->channels[0].table->resolution()) < cells(b->channels[0].table->resolution());
    });
    const Material& m = *list.front()->material;
    Plot p;
    p.title = id + " " + m.info().name + ": albedo error against table size";
    p.x = {"table cells (M x N x R)", Scale::log10, std::nullopt, 0.0};
    p.y = {"largest relative albedo error up to " + format("%g", spec.max_theta_deg) + " deg", Scale::log10,
           std::nullopt, 0.0};
    p.references.push_back(ReferenceLine::at_y(spec.albedo_error, "target"));
    ReportSection sec;
    sec.title = id + " " + m.info().name;
    std::string text = "Recommended:";
    for (int c = 0; c < 3; ++c) {
      const Channel& ch = default_channels()[c];
      Series err{ch.name + " albedo", {}, {}, Marks::line_points, Dash::solid, c == 0 ? 1 : c == 1 ? 2 : 0, {}, {}};
      Series l2{ch.name + " lookup L2", {}, {}, Marks::line_points, Dash::dashed, c == 0 ? 1 : c == 1 ? 2 : 0, {}, {}};
      std::string chosen;
      for (const MaterialTables* mt : list) {
        const BrdfTable& t = *mt->channels[c].table;
        Point pt = measure(m, ch, t);
        pt.albedo_max = max_albedo_error(m, m.weights_for(ch), t, spec.max_theta_deg);
        csv += format("%s,%s,%s,%.0f,%.4f,%zu,%zu,%.4g,%.4g,%.4g,%.4g,%.4g,%.4g\n", id.c_str(), ch.name.c_str(),
                      pt.res.str().c_str(), cells(pt.res), pt.build_s, pt.table_bytes + pt.alias_bytes, pt.table_bytes,
                      pt.l2, pt.max_rel, pt.albedo_at[0],
                      pt.albedo_at[1], pt.albedo_at[2], pt.albedo_max);
        err.x.push_back(cells(pt.res)), err.y.push_back(pt.albedo_max);
        l2.x.push_back(cells(pt.res)), l2.y.push_back(pt.l2);
        if (chosen.empty() && pt.albedo_max <= spec.albedo_error) chosen = pt.res.str();
      }
      // Whether finer tables help at all: the error from the coarsest to the
      // finest swept table. A lobe narrower than a cell at every swept
      // resolution leaves it flat.
      const double coarsest = err.y.empty() ? 0.0 : err.y.front(), finest = err.y.empty() ? 0.0 : err.y.back();
      const bool converging = err.y.size() < 2 || finest <= 0.5 * coarsest;
      p.series.push_back(std::move(err));
      p.series.push_back(std::move(l2));
      rec[id][ch.name] = chosen.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(chosen);
      text += " " + ch.name + " " + (chosen.empty() ? "none of the swept resolutions" : chosen) + ";";
      if (chosen.empty())
        s.flags.push_back({"warning", format("%s %s: no swept resolution keeps the albedo error under %g up to %g deg%s",
                                             id.c_str(), ch.name.c_str(), spec.albedo_error, spec.max_theta_deg,
                                             converging ? ""
                                                        : format(", and the error does not fall with resolution over "
                                                                 "the sweep (%.3g at %s, %.3g at %s): finer tables of "
                                                                 "this grid may not reach it",
                                                                 coarsest, list.front()->channels[c].table->resolution().str().c_str(),
                                                                 finest, list.back()->channels[c].table->resolution().str().c_str())
                                                              .c_str())});
    }
    const std::string svg = "sweep_" + id + ".svg";
    write_svg_plot(dir + "/" + svg, p);
    sec.text = text;
    sec.figures.push_back({svg, "Largest relative error of the table's directional albedo (solid) and the lookup's "
                                "relative L2 error (dashed), both dimensionless, against the table's cell count; "
                                "dashed grey: the target."});
    s.sections.push_back(std::move(sec));
  }
  // Renders at equal spp, against the finest resolution at the highest spp.
  std::string rcsv = "scene,spp,resolution,relmse_vs_reference,reference\n";
  std::map<std::string, std::vector<const RenderInput*>> by_scene;
  for (const RenderInput& r : ctx.renders) by_scene[r.scene->name].push_back(&r);
  ReportSection renders;
  renders.title = "Renders at equal spp";
  renders.text = "relMSE of each render against the one at the finest swept resolution and the highest spp of the "
                 "same scene. Every render uses the job's seed, so a render at n spp draws the same first n random "
                 "streams a pixel as that reference (common random numbers): most of their noise cancels, and the "
                 "relMSE shows the table's error plus roughly the noise of the reference's extra samples, not the "
                 "error against an independent render (the convergence report measures that).";
  for (const auto& [scene, list] : by_scene) {
    const RenderInput* ref = list.front();
    for (const RenderInput* r : list) {
      const auto key = [](const RenderInput* x) {
        return std::make_pair(x->resolution.empty() ? 0.0 : cells(*parse_resolution(x->resolution)), x->spp);
      };
      if (key(r) > key(ref)) ref = r;
    }
    const Image ref_img = read_exr_rgb(ref->image_exr);
    Plot p;
    p.title = scene + ": render error against table size";
    p.x = {"table cells (M x N x R)", Scale::log10, std::nullopt, 0.0};
    p.y = {"relMSE against the reference render", Scale::log10, std::nullopt, 0.0};
    std::map<int, Series> by_spp;
    for (const RenderInput* r : list) {
      if (r == ref || r->resolution.empty()) continue;
      const double e = relative_mse(read_exr_rgb(r->image_exr).rgb, ref_img.rgb);
      rcsv += format("%s,%d,%s,%.6g,%s\n", scene.c_str(), r->spp, r->resolution.c_str(), e, ref->point.c_str());
      Series& sr = by_spp[r->spp];
      sr.name = format("%d spp", r->spp);
      sr.marks = Marks::line_points;
      sr.x.push_back(cells(*parse_resolution(r->resolution)));
      sr.y.push_back(e);
    }
    for (auto& [spp, sr] : by_spp) p.series.push_back(std::move(sr));
    if (p.series.empty()) continue;
    const std::string svg = "renders_" + scene + ".svg";
    write_svg_plot(dir + "/" + svg, p);
    renders.figures.push_back({svg, scene + ": relMSE (dimensionless) of each render against the reference render (" +
                                    ref->point + "), against the table's cell count, one line per spp; the "
                                    "reference itself has no point (its error against itself is 0)."});
  }
  write_table(dir, "sweep", csv, {"material", "channel", "resolution"});
  write_table(dir, "renders", rcsv, {"scene", "resolution", "reference"});
  write_file_atomically(dir + "/recommended.json", rec.dump(1) + "\n");
  renders.tables.push_back({"renders.csv", "Per scene, spp and resolution: relMSE against the reference render.", 30});
  ReportSection tables;
  tables.title = "Tables";
  tables.text = format("Target: albedo error under %g at every theta_i up to %g deg. A job can take these choices "
                       "with resolution: auto (the default target).", spec.albedo_error, spec.max_theta_deg);
  tables.tables.push_back({"sweep.csv", "Per material, channel and resolution: build seconds (rebuilt, uncached), "
                                        "bytes of the table with its alias maps (as tabulate and sweep-resolution "
                                        "give them) and of the table alone, lookup error (relative L2 and max), "
                                        "albedo error at 0, 60 and "
                                        "85 deg and the largest up to the target angle.", 40});
  tables.data.push_back({"recommended.json", "The recommended resolution per material and channel (null: none met "
                                             "the target)."});
  s.sections.insert(s.sections.begin(), std::move(tables));
  s.sections.push_back(std::move(renders));
  s.summary.push_back(counted(by_material.size(), "material") + " swept over " +
                      counted(by_material.empty() ? size_t(0) : by_material.begin()->second.size(), "resolution") +
                      "; recommendations in recommended.json.");
  return s;
}

}  // namespace nefbm
