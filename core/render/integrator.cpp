#include "render/integrator.h"

#include <algorithm>
#include <bit>
#include <cmath>

#include "render/frame.h"
#include "sampling/path_sampler.h"

namespace nefbm {

const char* strategy_name(Strategy s) {
  switch (s) {
    case Strategy::mis: return "mis";
    case Strategy::brdf: return "brdf";
    case Strategy::light: return "light";
    default: return "cosine";
  }
}

bool parse_strategy(const std::string& t, Strategy& out) {
  for (Strategy s : {Strategy::mis, Strategy::brdf, Strategy::light, Strategy::cosine})
    if (t == strategy_name(s)) {
      out = s;
      return true;
    }
  return false;
}

const char* variance_source_name(VarianceSource v) { return v == VarianceSource::replicates ? "replicates" : "samples"; }

bool parse_variance_source(const std::string& t, VarianceSource& out) {
  for (VarianceSource v : {VarianceSource::replicates, VarianceSource::samples})
    if (t == variance_source_name(v)) {
      out = v;
      return true;
    }
  return false;
}

RenderCounters& RenderCounters::operator+=(const RenderCounters& o) {
  samples += o.samples;
  camera_rays += o.camera_rays;
  extension_rays += o.extension_rays;
  shadow_rays += o.shadow_rays;
  nonfinite += o.nonfinite;
  clamped += o.clamped;
  max_luminance = std::max(max_luminance, o.max_luminance);
  for (int b = 0; b < kEnergyBounces; ++b) {
    bounces[b].arriving += o.bounces[b].arriving;
    bounces[b].sent += o.bounces[b].sent;
    bounces[b].vertices += o.bounces[b].vertices;
  }
  return *this;
}

namespace {

constexpr double kOneBelow = 1.0 - 0x1.0p-53;  // the largest double below 1

inline double power_heuristic(double a, double b) {
  const double a2 = a * a, b2 = b * b;
  return a2 + b2 > 0.0 ? a2 / (a2 + b2) : 0.0;
}

inline void add_scaled(Rgb& acc, const Rgb& beta, const Rgb& l, double w) {
  for (int c = 0; c < 3; ++c) acc[c] += beta[c] * l[c] * w;
}

struct PathTracer {
  const RenderScene& scene;
  const RenderSettings& s;
  RenderCounters& counters;

  bool gathers_hits() const { return s.strategy != Strategy::light; }
  bool gathers_nee() const { return s.strategy == Strategy::light || s.strategy == Strategy::mis; }
  bool samples_brdf() const { return s.strategy == Strategy::mis || s.strategy == Strategy::brdf; }
  // The probability of picking one light for next-event estimation: 1 / the
  // number of lights, computed once (a division at every vertex otherwise).
  const double light_select_pdf = scene.lights().empty() ? 0.0 : 1.0 / static_cast<double>(scene.lights().size());

  // Weight of emission found by a scattered ray whose direction had density
  // pdf_dir, against next-event estimation's density pdf_light for it.
  double hit_weight(bool camera_ray, double pdf_dir, double pdf_light) const {
    if (camera_ray) return 1.0;
    if (!gathers_hits()) return 0.0;
    if (s.strategy != Strategy::mis) return 1.0;
    return power_heuristic(pdf_dir, light_select_pdf * pdf_light);
  }

  // The material a path is continued through: its own sampler under brdf
  // and mis, the cosine otherwise (and for a material without a sampler).
  const SurfaceMaterial& sampled(const SurfaceMaterial& m, const CosineSampled& cosine) const {
    return samples_brdf() && m.has_sampler() ? m : cosine;
  }

  // A vertex's numbers, in the order of their dimensions
  // (sampling/path_sampler.h).
  struct VertexNumbers {
    std::array<double, 2> light{0.0, 0.0};
    std::array<double, 4> material{0.0, 0.0, 0.0, 0.0};
    double roulette = 0.0;
  };
  // All of them drawn before the first is used, in one place: the sampler's
  // hashing, a chain of dependent multiplies, then overlaps the light sample
  // and the shadow ray instead of holding up each consumer in turn (sobol's
  // samples per second 1.017x on the Cornell box, 1.014x on vases). A path
  // whose last ray only looks for emitters draws no material numbers.
  template <class Sampler>
  VertexNumbers draw(Sampler& sampler, const SurfaceMaterial& mat, int depth, bool continues) const {
    VertexNumbers v;
    if (gathers_nee() && !scene.lights().empty()) {
      if (scene.lights().size() == 1 && scene.lights()[0].is_delta()) sampler.skip2d();
      else v.light = sampler.get2d();
    }
    if (!continues) return v;
    // Only the material's first pair reads its numbers finer than 2^-32
    // (sampling/path_sampler.h).
    const auto [m0, m1] = sampler.get2d_fine();
    std::array<double, 2> m23{0.0, 0.0};
    if (mat.sample_pairs() == 2) m23 = sampler.get2d();
    else sampler.skip2d();
    v.material = {m0, m1, m23[0], m23[1]};
    if (depth >= s.roulette_depth) v.roulette = sampler.get1d();
    return v;
  }

  template <class Sampler>
  Rgb radiance(const CameraRay& ray, Sampler& sampler, Rgb& first_albedo, Vec3& first_normal, double& first_depth, bool& first_hit) {
    Rgb l{0, 0, 0}, beta{1, 1, 1};
    Vec3 o = ray.origin, d = ray.direction;
    double prev_pdf = 0.0;  // density of the direction d, when it was scattered
    for (int depth = 1;; ++depth) {
      const bool camera_ray = depth == 1;
      const SurfaceHit h = scene.intersect(o, d);
      if (!h.hit) {
        for (const Light& light : scene.lights())
          if (light.is_distant()) add_scaled(l, beta, light.radiance(o, d), hit_weight(camera_ray, prev_pdf, light.pdf(o, d)));
        break;
      }
      if (h.info->light >= 0) {
        const Light& light = scene.lights()[h.info->light];
        add_scaled(l, beta, light.radiance(o, d), hit_weight(camera_ray, prev_pdf, light.pdf(o, d)));
        break;
      }
      if (depth > s.max_depth) break;  // that ray only closed the last vertex's direct light
      const CosineSampled cosine(scene.material(h.info->material));
      const SurfaceMaterial& mat = sampled(scene.material(h.info->material), cosine);
      const Frame frame(h.ns);
      const Vec3 wo = frame.to_local(-1.0 * d);
      if (camera_ray) {
        first_hit = true;
        first_albedo = mat.diffuse_albedo(wo, h.texture);
        first_normal = h.ns;
        first_depth = h.t;
      }
      if (!(wo.z > 0.0)) break;
      const Vec3 p = h.p + scene.epsilon() * h.ng;
      // Its last ray only looks for emitters, which only strategies that
      // gather hits need.
      const bool continues = gathers_hits() || depth < s.max_depth;
      const VertexNumbers v = draw(sampler, mat, depth, continues);

      if (gathers_nee() && !scene.lights().empty()) {
        // The light's pair picks the light (u[0] among n, then rescaled to
        // [0, 1) within the pick: under sobol 32 - log2 n bits left, under
        // independent 53 - log2 n) and the point on it.
        const size_t n = scene.lights().size();
        std::array<double, 2> u = v.light;
        size_t pick = 0;
        if (n > 1) {
          const double scaled = u[0] * static_cast<double>(n);
          pick = std::min(n - 1, static_cast<size_t>(scaled));
          u[0] = std::min(scaled - static_cast<double>(pick), kOneBelow);
        }
        const Light& light = scene.lights()[pick];
        const LightSample ls = light.sample(p, u[0], u[1]);
        const Vec3 wi = frame.to_local(ls.wi);
        if (ls.valid && wi.z > 0.0 && dot(ls.wi, h.ng) > 0.0) {
          const Rgb f = mat.eval(wo, wi, h.texture);
          if (f[0] > 0.0 || f[1] > 0.0 || f[2] > 0.0) {
            ++counters.shadow_rays;
            const double tmax = std::isfinite(ls.distance) ? ls.distance * (1.0 - 1e-4) : ls.distance;
            if (!scene.occluded(p, ls.wi, tmax)) {
              double w = 1.0;
              if (s.strategy == Strategy::mis && !ls.delta) w = power_heuristic(light_select_pdf * ls.pdf, mat.pdf(wo, wi));
              const double k = wi.z * w / (light_select_pdf * ls.pdf);
              for (int c = 0; c < 3; ++c) l[c] += beta[c] * f[c] * ls.radiance[c] * k;
            }
          }
        }
      }
      if (!continues) break;
      BounceEnergy& energy = counters.bounces[std::min(depth, kEnergyBounces) - 1];
      ++energy.vertices;
      energy.arriving += luminance(beta);
      const SurfaceSample ss = mat.sample(wo, v.material, h.texture);
      if (!ss.valid) break;  // nothing to sample (a zero BRDF): the vertex absorbs
      const Vec3 wi_world = frame.to_world(ss.wi);
      if (!(dot(wi_world, h.ng) > 0.0)) break;  // below the geometric surface: absorbed
      const double cos_over_pdf = ss.wi.z / ss.pdf;
      for (int c = 0; c < 3; ++c) beta[c] *= ss.f[c] * cos_over_pdf;
      energy.sent += luminance(beta);
      if (depth >= s.roulette_depth) {
        const double q = std::min(0.95, std::max({beta[0], beta[1], beta[2]}));
        if (v.roulette >= q) break;
        const double inv_q = 1.0 / q;
        for (double& b : beta) b *= inv_q;
      }
      if (!(beta[0] > 0.0 || beta[1] > 0.0 || beta[2] > 0.0)) break;
      ++counters.extension_rays;
      prev_pdf = ss.pdf;
      o = p;
      d = wi_world;
    }
    return l;
  }
};

// The tile with one sampler's numbers, its pixels' samples R replicates
// (error_replicates). Compiled once for each sampler, and only once, so that
// the path tracer is inlined into it: a second copy for R = 1 kept sobol's
// out of line (sobol's samples per second 1.004x Cornell, 1.010x vases).
template <class Sampler>
TileResult render_tile_with(const RenderScene& scene, const Camera& camera, const RenderSettings& s, const TileRect& rect) {
  const int R = error_replicates(s);
  // R is 1 or kErrorReplicates, a power of two: a sample's replicate and its
  // index there are a mask and a shift of the sample's index, not a division
  // (measured only together with SobolSampler::get2d_fine's split and the
  // mirror's delta swaps: sobol's samples per second 1.010x on vases).
  static_assert(std::has_single_bit(static_cast<unsigned>(kErrorReplicates)));
  const unsigned replicate_mask = R - 1, replicate_shift = std::countr_zero(static_cast<unsigned>(R));
  TileResult r;
  r.rect = rect;
  const size_t pixels = static_cast<size_t>(rect.width()) * rect.height();
  r.pixels.resize(pixels);
  if (R > 1) r.replicates.resize(R * pixels);
  std::array<uint64_t, kErrorReplicates> replicate_seeds;
  for (int i = 0; i < R; ++i) replicate_seeds[i] = R == 1 ? s.seed : replicate_seed(s.seed, i);
  PathTracer pt{scene, s, r.counters};
  const int width = scene.spec().image.width;
  for (int y = rect.y0; y < rect.y1; ++y)
    for (int x = rect.x0; x < rect.x1; ++x) {
      const size_t index = static_cast<size_t>(y - rect.y0) * rect.width() + (x - rect.x0);
      PixelStats& px = r.pixels[index];
      ReplicateSum* replicates = R > 1 ? &r.replicates[R * index] : nullptr;
      const uint64_t pixel = static_cast<uint64_t>(y) * width + x;
      std::array<typename Sampler::Pixel, kErrorReplicates> seeds;
      for (int i = 0; i < R; ++i) seeds[i] = typename Sampler::Pixel(replicate_seeds[i], pixel);
      // Sample j: replicate j mod R's sample j / R.
      const auto sampler_of = [&](unsigned j) { return Sampler(seeds[j & replicate_mask], j >> replicate_shift); };
      // Each sample's sampler and camera jitter are made before the previous
      // sample's path is traced: the jitter's hashes then overlap that path
      // instead of holding up the camera ray.
      Sampler next = sampler_of(s.first_sample);
      std::array<double, 2> next_jitter = next.get2d();
      for (int i = s.first_sample; i < s.first_sample + s.spp; ++i) {
        Sampler sampler = next;
        const auto [jx, jy] = next_jitter;
        if (i + 1 < s.first_sample + s.spp) {
          next = sampler_of(i + 1);
          next_jitter = next.get2d();
        }
        std::array<double, 2> lens{0.0, 0.0};
        if (camera.has_lens()) lens = sampler.get2d();
        else sampler.skip2d();
        const CameraRay ray = camera.ray(x, y, jx, jy, lens[0], lens[1]);
        ++r.counters.camera_rays;
        Rgb albedo{0, 0, 0};
        Vec3 normal{0, 0, 0};
        double depth = 0.0;
        bool hit = false;
        Rgb l = pt.radiance(ray, sampler, albedo, normal, depth, hit);
        ++r.counters.samples;
        double y = luminance(l);
        if (s.clamp_luminance > 0.0 && y > s.clamp_luminance) {
          for (double& v : l) v *= s.clamp_luminance / y;
          y = s.clamp_luminance;
          ++r.counters.clamped;
        }
        if (!px.add(l)) {
          ++r.counters.nonfinite;
        } else {
          r.counters.max_luminance = std::max(r.counters.max_luminance, y);
          if (R > 1) {
            ReplicateSum& rep = replicates[i & replicate_mask];
            for (int c = 0; c < 3; ++c) rep.sum[c] += l[c];
            ++rep.count;
          }
        }
        if (hit) px.add_aux(albedo, normal, depth);
      }
      if (R > 1) px.set_replicate_variance(replicates, R);
    }
  return r;
}

}  // namespace

int error_replicates(const RenderSettings& s) {
  return s.sampler == SamplerKind::sobol && s.variance == VarianceSource::replicates ? kErrorReplicates : 1;
}

uint64_t replicate_seed(uint64_t seed, int replicate) {
  return Rng::mix(seed ^ Rng::mix(0x5e9a7c1d3b2f4e61ULL + static_cast<uint64_t>(replicate)));
}

TileResult render_tile(const RenderScene& scene, const Camera& camera, const RenderSettings& s, const TileRect& rect) {
  if (s.sampler == SamplerKind::independent) return render_tile_with<IndependentSampler>(scene, camera, s, rect);
  return render_tile_with<SobolSampler>(scene, camera, s, rect);
}

}  // namespace nefbm
