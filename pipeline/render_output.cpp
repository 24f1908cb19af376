#include "render_output.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <nlohmann/json.hpp>

#include "image/exr_file.h"
#include "io/atomic_file.h"
#include "image/png_file.h"
#include "util/number_text.h"

namespace nefbm {

namespace {

constexpr double kFloatMax = std::numeric_limits<float>::max();

// v as a float, +-FLT_MAX where it lies beyond float range (NaN, which the
// film never holds, stays NaN).
float saturated(double v) { return static_cast<float>(std::clamp(v, -kFloatMax, kFloatMax)); }

// saturated(), counting the values it saturates.
struct Saturating {
  size_t count = 0;
  float operator()(double v) {
    count += std::fabs(v) > kFloatMax;
    return saturated(v);
  }
};

}  // namespace

std::vector<std::pair<std::string, std::string>> exr_header(const ImageProvenance& p) {
  const RenderSettings& s = p.settings;
  std::vector<std::pair<std::string, std::string>> h;
  if (!p.job.empty()) h.emplace_back("nefbm.job", p.job);
  h.emplace_back("nefbm.scene", p.scene_file);
  h.emplace_back("nefbm.materials", p.materials);
  h.emplace_back("nefbm.spp", p.target ? "adaptive, at most " + std::to_string(p.target->max_spp) : std::to_string(s.spp));
  h.emplace_back("nefbm.seed", std::to_string(s.seed));
  h.emplace_back("nefbm.sampling", strategy_name(s.strategy));
  h.emplace_back("nefbm.brdf_values", brdf_values_name(p.values));
  h.emplace_back("nefbm.sampler", sampler_name(s.sampler));
  // What the variance layer's estimate of each mean's error comes from.
  const int replicates = error_replicates(s);
  h.emplace_back("nefbm.variance", replicates > 1 ? std::to_string(replicates) + " replicates" : "samples");
  h.emplace_back("nefbm.max_depth", std::to_string(s.max_depth));
  if (!p.table.empty()) h.emplace_back("nefbm.table", p.table);
  h.emplace_back("nefbm.samples", std::to_string(p.counters.samples));
  h.emplace_back("nefbm.nonfinite_rejected", std::to_string(p.counters.nonfinite));
  if (s.clamp_luminance > 0.0) h.emplace_back("nefbm.clamp", shortest_text(s.clamp_luminance));
  if (p.seconds) h.emplace_back("nefbm.seconds", std::to_string(*p.seconds));
  return h;
}

size_t write_render_outputs(const std::string& exr_path, const std::string& png_path, const Film& film,
                            std::vector<std::pair<std::string, std::string>> metadata) {
  const int w = film.width(), h = film.height();
  const size_t n = static_cast<size_t>(w) * h;
  ExrLayer beauty{"", 3, std::vector<float>(3 * n)}, variance{"variance", 3, std::vector<float>(3 * n)},
      albedo{"albedo", 3, std::vector<float>(3 * n)}, normal{"normal", 3, std::vector<float>(3 * n)},
      depth{"depth", 1, std::vector<float>(n)}, count{"count", 1, std::vector<float>(n)};
  Image preview(w, h);
  Saturating to_float;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const PixelStats& p = film.at(x, y);
      const size_t i = static_cast<size_t>(y) * w + x;
      const Rgb var = p.variance();
      for (int c = 0; c < 3; ++c) {
        beauty.data[3 * i + c] = to_float(p.mean[c]);
        variance.data[3 * i + c] = to_float(var[c]);
        albedo.data[3 * i + c] = to_float(p.albedo[c]);
        preview.rgb[3 * i + c] = saturated(p.mean[c]);
      }
      normal.data[3 * i] = to_float(p.normal.x);
      normal.data[3 * i + 1] = to_float(p.normal.y);
      normal.data[3 * i + 2] = to_float(p.normal.z);
      depth.data[i] = to_float(p.depth);
      count.data[i] = to_float(static_cast<double>(p.count));
    }
  metadata.emplace_back("nefbm.saturated_values", std::to_string(to_float.count));
  write_exr(exr_path, w, h, {beauty, variance, albedo, normal, depth, count}, metadata);
  write_png_preview(png_path, preview);
  return to_float.count;
}

void write_render_stats(const std::string& json_path, const Film& film, const RenderCounters& total,
                        size_t saturated_values, const nlohmann::ordered_json& fields) {
  struct Worst {
    int x, y;
    double share;  // of the pixel's luminance carried by its largest sample
  };
  std::vector<Worst> fireflies;
  for (int y = 0; y < film.height(); ++y)
    for (int x = 0; x < film.width(); ++x) {
      const PixelStats& p = film.at(x, y);
      if (p.firefly()) fireflies.push_back({x, y, p.max_luminance / (luminance(p.mean) * p.count)});
    }
  std::stable_sort(fireflies.begin(), fireflies.end(), [](const Worst& a, const Worst& b) { return a.share > b.share; });
  nlohmann::ordered_json j = fields;
  j["width"] = film.width();
  j["height"] = film.height();
  j["samples"] = total.samples;
  j["rays"] = total.rays();
  j["nonfinite_rejected"] = total.nonfinite;
  j["saturated_values"] = saturated_values;
  j["clamped"] = total.clamped;
  j["max_sample_luminance"] = total.max_luminance;
  j["firefly_pixels"] = fireflies.size();
  j["worst_fireflies"] = nlohmann::ordered_json::array();
  for (size_t i = 0; i < std::min<size_t>(10, fireflies.size()); ++i)
    j["worst_fireflies"].push_back({{"x", fireflies[i].x}, {"y", fireflies[i].y}, {"share", fireflies[i].share}});
  j["bounces"] = nlohmann::ordered_json::array();
  for (int b = 0; b < kEnergyBounces; ++b) {
    const BounceEnergy& e = total.bounces[b];
    if (e.vertices == 0) continue;
    j["bounces"].push_back({{"bounce", b + 1}, {"last", b + 1 == kEnergyBounces}, {"vertices", e.vertices},
                            {"arriving", e.arriving}, {"sent", e.sent},
                            {"ratio", e.arriving > 0.0 ? e.sent / e.arriving : 0.0}});
  }
  write_file_atomically(json_path, j.dump(1) + "\n");
}

}  // namespace nefbm
