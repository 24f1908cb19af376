#include "reports/convergence_report.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <optional>

#include <tbb/parallel_for.h>

#include "catalog.h"
#include "io/atomic_file.h"
#include "render/camera.h"
#include "render/integrator.h"
#include "render/tile_renderer.h"
#include "reports/report_table.h"
#include "reports/xy_plot.h"
#include "tables/brdf_table.h"
#include "tile_store.h"
#include "util/hash.h"
#include "text_format.h"

namespace nefbm {

double relative_mse(const std::vector<float>& x, const std::vector<float>& ref) {
  double sum = 0.0;
  for (size_t i = 0; i < x.size(); ++i) {
    const double d = x[i] - ref[i];
    sum += d * d / (static_cast<double>(ref[i]) * ref[i] + 0.01);
  }
  return x.empty() ? 0.0 : sum / x.size();
}

std::optional<double> log_log_slope(const std::vector<double>& x, const std::vector<double>& y) {
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (size_t i = 0; i < x.size(); ++i) {
    if (!(x[i] > 0.0) || !(y[i] > 0.0)) continue;
    const double lx = std::log(x[i]), ly = std::log(y[i]);
    n += 1, sx += lx, sy += ly, sxx += lx * lx, sxy += lx * ly;
  }
  const double den = n * sxx - sx * sx;
  if (!(n >= 2 && den > 0.0)) return std::nullopt;
  return (n * sxy - sx * sy) / den;
}

namespace {

constexpr uint64_t kReferenceSeedMix = 0x9E3779B97F4A7C15ull;  // a reference independent of the renders' samples

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::vector<float> means(const std::vector<PixelStats>& px) {
  std::vector<float> out(3 * px.size());
  for (size_t i = 0; i < px.size(); ++i)
    for (int c = 0; c < 3; ++c) out[3 * i + c] = static_cast<float>(px[i].mean[c]);
  return out;
}

// Renders samples [first, first + spp) of every pixel, adding them to what
// `film` holds.
void render_more(const SceneInput& in, const RenderSettings& base, int first, int spp, Film& film) {
  const Camera camera(in.scene->spec.camera, in.scene->spec.image);
  RenderSettings s = base;
  s.first_sample = first;
  s.spp = spp;
  TileRenderer(*in.scene->scene, camera, s).render(film, 16);
}

struct ImageReference {
  std::vector<float> rgb;
  std::string kind;          // "analytic furnace" or "render at N spp"
  double noise_relmse = 0.0;  // the reference's own expected relMSE (0 for analytic)
};

}  // namespace

const EnvironmentLight* furnace_light(const SceneSpec& spec) {
  if (spec.lights.size() != 1 || spec.objects.size() != 1) return nullptr;
  if (!std::holds_alternative<SphereObject>(spec.objects[0].shape) || spec.objects[0].texture) return nullptr;
  const auto* env = std::get_if<EnvironmentLight>(&spec.lights[0]);
  return env && env->map.empty() ? env : nullptr;
}

namespace {

// By the material file (a catalog id resolved as the plan resolved it): two
// files may give one id.
const MaterialTables* tables_for(const ReportContext& ctx, const MaterialRef& ref) {
  const std::string file =
      ref.catalog_id.empty() ? ref.file : shared_catalog(ctx.catalog_dir).find(ref.catalog_id, ref.where, ref.field).path;
  for (const MaterialTables& mt : ctx.materials)
    if (mt.file == file) return &mt;
  return nullptr;
}

// The furnace's analytic image: environment radiance L where a ray misses,
// L x a(theta) where it hits, a the directional albedo of the tabulated BRDF
// (or the Lambertian albedo) at the view angle; 16 x 16 positions a pixel
// (the limb's pixels mix sphere and background).
std::optional<ImageReference> analytic_furnace(const ReportContext& ctx, const SceneInput& in) {
  const SceneSpec& spec = in.scene->spec;
  const EnvironmentLight* env = furnace_light(spec);
  if (!env) return std::nullopt;
  const MaterialRef& ref = spec.objects[0].material;
  constexpr int kSteps = 360;  // a(theta) every 0.25 deg, linear in between
  std::array<std::vector<double>, 3> albedo;
  const MaterialTables* mt = ref.lambert ? nullptr : tables_for(ctx, ref);
  if (!ref.lambert && !mt) return std::nullopt;
  for (int c = 0; c < 3; ++c)
    for (int i = 0; i <= kSteps; ++i)
      albedo[c].push_back(ref.lambert ? (*ref.lambert)[c] : i == kSteps ? table_albedo(*mt->channels[c].table, 89.999)
                                                                        : table_albedo(*mt->channels[c].table, 90.0 * i / kSteps));
  const Camera camera(spec.camera, spec.image);
  const int w = spec.image.width, h = spec.image.height;
  ImageReference r;
  r.kind = "analytic white furnace (radiance x the tabulated BRDF's directional albedo: what the render converges "
           "to, so the table's own error, which the energy and sweep reports give, is not part of this error)";
  r.rgb.assign(3 * static_cast<size_t>(w) * h, 0.0f);
  tbb::parallel_for(0, h, [&](int y) {
    for (int x = 0; x < w; ++x) {
      Rgb sum{0, 0, 0};
      for (int sy = 0; sy < 16; ++sy)
        for (int sx = 0; sx < 16; ++sx) {
          const CameraRay ray = camera.ray(x, y, (sx + 0.5) / 16, (sy + 0.5) / 16, 0.5, 0.5);
          const SurfaceHit hit = in.scene->scene->intersect(ray.origin, ray.direction);
          double a[3] = {1, 1, 1};
          if (hit.hit) {
            const double cos_v = std::clamp(-dot(hit.ns, ray.direction), 0.0, 1.0);
            const double t = std::acos(cos_v) * 180.0 / kPi / 90.0 * kSteps;
            const int i = std::min(kSteps - 1, static_cast<int>(t));
            const double f = std::min(1.0, t - i);
            for (int c = 0; c < 3; ++c) a[c] = albedo[c][i] * (1 - f) + albedo[c][i + 1] * f;
          }
          for (int c = 0; c < 3; ++c) sum[c] += env->radiance[c] * a[c];
        }
      for (int c = 0; c < 3; ++c) r.rgb[3 * (static_cast<size_t>(y) * w + x) + c] = static_cast<float>(sum[c] / 256.0);
    }
  });
  return r;
}

ImageReference rendered_reference(const ReportContext& ctx, const SceneInput& in, int spp) {
  const SceneJob& sj = *in.job;
  Hasher k;
  k.add(std::string_view("reference")).add(in.key.lo).add(in.key.hi).add(static_cast<uint64_t>(spp));
  k.add(static_cast<uint64_t>(sj.max_depth)).add(ctx.job->seed ^ kReferenceSeedMix);
  k.add(static_cast<uint64_t>(kRenderVersion));  // its bits, drawn by the default sampler
  const std::string path = ctx.cache_dir + "/reference/" + k.digest().hex() + ".tile";
  const int w = in.scene->spec.image.width, h = in.scene->spec.image.height;
  const std::vector<TileRect> whole{{0, 0, w, h}};
  Film film(w, h);
  if (auto cached = read_tiles(path, whole)) {
    film.put(whole[0], (*cached)[0].pixels);
  } else {
    RenderSettings s;
    s.strategy = Strategy::mis;
    s.max_depth = sj.max_depth;
    s.seed = ctx.job->seed ^ kReferenceSeedMix;
    render_more(in, s, 0, spp, film);
    TileResult t;
    t.rect = whole[0];
    t.pixels = film.pixels();
    write_tiles(path, {t});
  }
  const std::vector<PixelStats>& px = film.pixels();
  ImageReference r;
  r.kind = "mis render at " + std::to_string(spp) + " spp";
  r.rgb = means(px);
  double noise = 0.0;
  for (size_t i = 0; i < px.size(); ++i) {
    const Rgb v = px[i].mean_variance();  // under sobol from the replicates
    for (int c = 0; c < 3; ++c) noise += v[c] / (px[i].mean[c] * px[i].mean[c] + 0.01);
  }
  r.noise_relmse = px.empty() ? 0.0 : noise / (3.0 * px.size());
  return r;
}

struct Level {
  int spp;
  double seconds, relmse, rmse;
};

struct Curve {
  Strategy strategy;
  SamplerKind sampler;
  std::vector<Level> levels;
  std::optional<double> slope_spp, slope_time;  // none from a single level
};

// A slope as a CSV cell (empty when there is none) and as a label.
std::string slope_cell(const std::optional<double>& s) { return s ? format("%.4f", *s) : ""; }
std::string slope_label(const std::optional<double>& s) { return s ? format("slope %.2f", *s) : "no slope: one level"; }

Curve measure(const ReportContext& ctx, const SceneInput& in, Strategy st, SamplerKind sk, const ImageReference& ref) {
  Curve c{st, sk, {}, std::nullopt, std::nullopt};
  Film film(in.scene->spec.image.width, in.scene->spec.image.height);
  RenderSettings s;
  s.strategy = st;
  s.sampler = sk;
  s.variance = in.job->variance;  // sobol as the scene renders it: with replicates or as one sequence
  s.max_depth = in.job->max_depth;
  s.seed = ctx.job->seed;
  double seconds = 0.0;
  for (int spp = 1, done = 0; spp <= ctx.spec->max_spp; spp *= 2) {
    const auto t0 = std::chrono::steady_clock::now();
    render_more(in, s, done, spp - done, film);
    seconds += seconds_since(t0);
    done = spp;
    const std::vector<float> x = means(film.pixels());
    double se = 0.0;
    for (size_t i = 0; i < x.size(); ++i) se += (x[i] - ref.rgb[i]) * static_cast<double>(x[i] - ref.rgb[i]);
    c.levels.push_back({spp, seconds, relative_mse(x, ref.rgb), std::sqrt(se / x.size())});
  }
  // Fitted from 4 spp on, where the error is past its first few samples.
  std::vector<double> n, t, e;
  for (const Level& l : c.levels)
    if (l.spp >= 4 || c.levels.size() < 3) n.push_back(l.spp), t.push_back(l.seconds), e.push_back(l.relmse);
  c.slope_spp = log_log_slope(n, e);
  c.slope_time = log_log_slope(t, e);
  return c;
}

// The seconds at which the curve reaches relMSE `target`: interpolated in
// log-log between levels; extrapolated along the fitted slope past the last
// level (flagged); nullopt when it never gets there.
std::optional<std::pair<double, bool>> time_to(const Curve& c, double target) {
  for (size_t i = 0; i < c.levels.size(); ++i) {
    if (c.levels[i].relmse > target) continue;
    if (i == 0) return std::make_pair(c.levels[0].seconds, false);
    const Level &a = c.levels[i - 1], &b = c.levels[i];
    const double f = (std::log(target) - std::log(a.relmse)) / (std::log(b.relmse) - std::log(a.relmse));
    return std::make_pair(std::exp(std::log(a.seconds) + f * (std::log(b.seconds) - std::log(a.seconds))), false);
  }
  const Level& last = c.levels.back();
  if (!c.slope_time || !(*c.slope_time < -0.1) || !(last.relmse > 0.0) || !(last.seconds > 0.0)) return std::nullopt;
  return std::make_pair(last.seconds * std::pow(target / last.relmse, 1.0 / *c.slope_time), true);
}

// relMSE at `seconds`, interpolated in log-log (clamped to the curve's ends).
double relmse_at(const Curve& c, double seconds) {
  if (seconds <= c.levels.front().seconds) return c.levels.front().relmse;
  for (size_t i = 1; i < c.levels.size(); ++i) {
    const Level &a = c.levels[i - 1], &b = c.levels[i];
    if (seconds > b.seconds) continue;
    const double f = (std::log(seconds) - std::log(a.seconds)) / (std::log(b.seconds) - std::log(a.seconds));
    return std::exp(std::log(a.relmse) + f * (std::log(b.relmse) - std::log(a.relmse)));
  }
  return c.levels.back().relmse;
}

// Two CSV cells: the seconds (empty when never reached) and whether they are
// extrapolated past the last level (1) or measured (0; empty with no time).
std::string time_cells(const std::optional<std::pair<double, bool>>& t) {
  if (!t) return ",";
  return format("%.3g,%d", t->first, t->second ? 1 : 0);
}

}  // namespace

ReportSummary write_convergence_report(const ReportContext& ctx, const std::string& dir) {
  ReportSummary s;
  s.kind = "convergence";
  s.title = "Error against run time";
  std::string csv = "scene,strategy,sampler,spp,seconds,relmse,rmse\n";
  std::string fits = "scene,strategy,sampler,slope_relmse_vs_spp,slope_relmse_vs_seconds,seconds_to_1e-2,"
                     "seconds_to_1e-2_extrapolated,seconds_to_1e-3,seconds_to_1e-3_extrapolated,"
                     "relmse_at_equal_time,equal_time_s\n";
  for (size_t si = 0; si < ctx.scenes.size(); ++si) {
    const SceneInput& in = ctx.scenes[si];
    const SceneJob& sj = *in.job;
    const std::optional<ImageReference> analytic = analytic_furnace(ctx, in);
    const ImageReference ref = analytic ? *analytic : rendered_reference(ctx, in, convergence_reference_spp(*ctx.spec, sj));
    std::vector<Curve> curves;
    for (Strategy st : ctx.spec->strategies)
      for (SamplerKind sk : ctx.spec->samplers) curves.push_back(measure(ctx, in, st, sk, ref));
    // Equal time: the shortest of the strategies' full runs.
    double equal_t = curves.front().levels.back().seconds;
    for (const Curve& c : curves) equal_t = std::min(equal_t, c.levels.back().seconds);
    Plot by_spp, by_time;
    by_spp.title = sj.name + ": relMSE against samples per pixel";
    by_spp.x = {"samples per pixel", Scale::log10, std::nullopt, 0.0};
    by_spp.y = {"relMSE (dimensionless)", Scale::log10, std::nullopt, 0.0};
    by_time = by_spp;
    by_time.title = sj.name + ": relMSE against wall-clock time";
    by_time.x.label = "seconds (wall clock)";
    ReportSection sec;
    sec.title = sj.name;
    std::string text = "Reference: " + ref.kind +
                       (ref.noise_relmse > 0 ? format(" (its own noise: relMSE about %.2g)", ref.noise_relmse) : "") +
                       format(". Equal-time comparison at %.3g s:", equal_t);
    const Curve* best = nullptr;
    for (const Curve& c : curves) {
      const std::string label = std::string(strategy_name(c.strategy)) + " " + sampler_name(c.sampler);
      const char* name = label.c_str();
      Series a{format("%s (%s)", name, slope_label(c.slope_spp).c_str()), {}, {}, Marks::line_points, Dash::solid, -1, {}, {}};
      Series b{format("%s (%s)", name, slope_label(c.slope_time).c_str()), {}, {}, Marks::line_points, Dash::solid, -1, {}, {}};
      for (const Level& l : c.levels) {
        csv += format("%s,%s,%s,%d,%.6g,%.6g,%.6g\n", sj.name.c_str(), strategy_name(c.strategy), sampler_name(c.sampler), l.spp, l.seconds, l.relmse, l.rmse);
        a.x.push_back(l.spp), a.y.push_back(l.relmse);
        b.x.push_back(l.seconds), b.y.push_back(l.relmse);
      }
      by_spp.series.push_back(std::move(a));
      by_time.series.push_back(std::move(b));
      const double at_equal = relmse_at(c, equal_t);
      fits += format("%s,%s,%s,%s,%s,%s,%s,%.6g,%.6g\n", sj.name.c_str(), strategy_name(c.strategy), sampler_name(c.sampler),
                     slope_cell(c.slope_spp).c_str(),
                     slope_cell(c.slope_time).c_str(), time_cells(time_to(c, 1e-2)).c_str(),
                     time_cells(time_to(c, 1e-3)).c_str(), at_equal, equal_t);
      text += format(" %s relMSE %.3g;", name, at_equal);
      if (!best || at_equal < relmse_at(*best, equal_t)) best = &c;
      if (ref.noise_relmse > 0 && c.levels.back().relmse < 4 * ref.noise_relmse)
        s.flags.push_back({"warning", format("%s %s: at %d spp the error (%.3g) is near the reference's own noise "
                                             "(%.3g); raise reference_spp", sj.name.c_str(), name, c.levels.back().spp,
                                             c.levels.back().relmse, ref.noise_relmse)});
      if (c.slope_spp && *c.slope_spp > -0.5)
        s.flags.push_back({"warning", format("%s %s: relMSE falls as spp^%.2f, slower than the expected spp^-1 "
                                             "(bias, or a reference that does not match)", sj.name.c_str(), name,
                                             *c.slope_spp)});
    }
    // Per strategy: how much lower sobol's relMSE is than independent's at the equal time.
    const auto curve_of = [&](Strategy st, SamplerKind sk) -> const Curve* {
      for (const Curve& c : curves)
        if (c.strategy == st && c.sampler == sk) return &c;
      return nullptr;
    };
    for (Strategy st : ctx.spec->strategies) {
      const Curve *so = curve_of(st, SamplerKind::sobol), *ind = curve_of(st, SamplerKind::independent);
      if (!so || !ind) continue;
      const double ratio = relmse_at(*ind, equal_t) / relmse_at(*so, equal_t);
      const std::string sentence = format("%s, %s: at equal time (%.3g s) sobol's relMSE is %.3g times %s independent's.",
                                          sj.name.c_str(), strategy_name(st), equal_t, ratio >= 1 ? ratio : 1 / ratio,
                                          ratio >= 1 ? "lower than" : "higher than");
      text += " " + sentence;
      s.summary.push_back(sentence);
    }
    const Level& first = curves.front().levels.front();
    by_spp.references.push_back(ReferenceLine::through(first.spp, first.relmse, -1.0, "slope -1"));
    by_time.references.push_back(ReferenceLine::through(first.seconds, first.relmse, -1.0, "slope -1"));
    const std::string stem = format("scene%zu", si);
    write_svg_plot(dir + "/" + stem + "_spp.svg", by_spp);
    write_svg_plot(dir + "/" + stem + "_time.svg", by_time);
    sec.text = text;
    sec.figures.push_back({stem + "_spp.svg", "relMSE (dimensionless) against samples per pixel, log-log, per "
                                              "strategy and sampler with its fitted slope (from 4 spp on); dashed: slope -1."});
    sec.figures.push_back({stem + "_time.svg", "relMSE against cumulative wall-clock seconds of rendering, log-log."});
    s.summary.push_back(format("%s: at equal time (%.3g s) %s under %s has the lowest error (relMSE %.3g).", sj.name.c_str(),
                               equal_t, strategy_name(best->strategy), sampler_name(best->sampler), relmse_at(*best, equal_t)));
    s.sections.push_back(std::move(sec));
  }
  write_table(dir, "convergence", csv, {"scene", "strategy", "sampler"});
  write_table(dir, "fits", fits, {"scene", "strategy", "sampler"});
  ReportSection tables;
  tables.title = "Tables";
  tables.text = "relMSE is the mean over pixels and channels of (x - ref)^2 / (ref^2 + 0.01); RMSE in W/(sr m^2).";
  tables.tables.push_back({"fits.csv", "Per scene, strategy and sampler: fitted log-log slopes of relMSE against spp and "
                                       "seconds (empty from a single level), the seconds to reach relMSE 1e-2 and "
                                       "1e-3 (empty: not reached; _extrapolated 1: along the fitted slope past the "
                                       "last level), and relMSE at the equal time equal_time_s. Every figure against "
                                       "seconds (the slope against seconds, the seconds to each target, equal time and "
                                       "the relMSE there) is measured on this machine in this run, and differs "
                                       "from run to run; those against spp do not.", 40});
  tables.tables.push_back({"convergence.csv", "Every level: spp, cumulative seconds, relMSE and RMSE.", 20});
  s.sections.insert(s.sections.begin(), std::move(tables));
  return s;
}

}  // namespace nefbm
