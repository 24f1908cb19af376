// The samplers side by side on one scene (tests/bench/sampler_compare.sh runs
// it): each of sobol and independent renders the scene afresh at 16, 64, 256
// and 1024 spp (seed 1); each render is timed and its relMSE taken against a
// sobol reference of other seeds, as the convergence report defines it: the
// mean over pixels and channels of (x - ref)^2 / (ref^2 + 0.01). The
// reference is the mean of two halves (seeds 2 and 3), whose difference gives
// its own expected relMSE, printed and subtracted from each level's (the
// reference is independent of the measured image, so E[(x - ref)^2] is
// E[(x - mu)^2] + E[(ref - mu)^2]); a level not above it is left out of the
// fit and the ratios. Prints a CSV of the levels, then per sampler the fitted
// slope of relMSE against seconds and, at each sobol level, the equal-time
// ratio relMSE(independent at sobol's seconds) / relMSE(sobol) (log-log
// interpolation between independent's levels). Each level also prints the
// relMSE its pixels' own error estimates predict (PixelStats::mean_variance,
// the EXR's variance layer over count) and its ratio to the measured one.
//
//   nefbm_sampler_bench SCENE [MAX_DEPTH=5 [REFERENCE_SPP=4096 [WIDTH=as written]]]

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "catalog.h"
#include "render/scene_file.h"
#include "render/tile_renderer.h"
#include "scene_assembly.h"

namespace nefbm {
namespace {

struct Rendered {
  std::vector<Rgb> means, mean_variances;
};

Rendered render(const AssembledScene& a, const RenderSettings& s, double* seconds) {
  const Camera camera(a.spec.camera, a.spec.image);
  Film film(a.spec.image.width, a.spec.image.height);
  const auto t0 = std::chrono::steady_clock::now();
  TileRenderer(*a.scene, camera, s).render(film, 32);
  if (seconds) *seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  Rendered r;
  for (const PixelStats& p : film.pixels()) {
    r.means.push_back(p.mean);
    r.mean_variances.push_back(p.mean_variance());
  }
  return r;
}

// The relMSE that the pixels' error estimates predict against `ref`.
double estimated_relmse(const std::vector<Rgb>& mean_variances, const std::vector<Rgb>& ref) {
  double sum = 0.0;
  for (size_t i = 0; i < ref.size(); ++i)
    for (int c = 0; c < 3; ++c) sum += mean_variances[i][c] / (ref[i][c] * ref[i][c] + 0.01);
  return sum / (3.0 * ref.size());
}

double relmse(const std::vector<Rgb>& x, const std::vector<Rgb>& ref) {
  double sum = 0.0;
  for (size_t i = 0; i < x.size(); ++i)
    for (int c = 0; c < 3; ++c) sum += (x[i][c] - ref[i][c]) * (x[i][c] - ref[i][c]) / (ref[i][c] * ref[i][c] + 0.01);
  return sum / (3.0 * x.size());
}

struct Level {
  int spp;
  double seconds, relmse;
};

// Least-squares slope of log relMSE against log seconds.
double slope(const std::vector<Level>& ls) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double n = static_cast<double>(ls.size());
  for (const Level& l : ls) {
    const double x = std::log(l.seconds), y = std::log(l.relmse);
    sx += x, sy += y, sxx += x * x, sxy += x * y;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

// relMSE at `seconds` on the log-log polyline through the levels (extended
// past the ends along the nearest segment).
double relmse_at(const std::vector<Level>& ls, double seconds) {
  size_t i = 1;
  while (i + 1 < ls.size() && ls[i].seconds < seconds) ++i;
  const Level &a = ls[i - 1], &b = ls[i];
  const double t = (std::log(seconds) - std::log(a.seconds)) / (std::log(b.seconds) - std::log(a.seconds));
  return std::exp(std::log(a.relmse) + t * (std::log(b.relmse) - std::log(a.relmse)));
}

int run(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s SCENE [MAX_DEPTH [REFERENCE_SPP [WIDTH]]]\n", argv[0]);
    return 2;
  }
  const int max_depth = argc > 2 ? std::atoi(argv[2]) : 5;
  const int reference_spp = argc > 3 ? std::atoi(argv[3]) : 4096;
  SceneSpec spec = load_scene_file(argv[1]);
  if (argc > 4) {  // a smaller image of the same view
    const int w = std::atoi(argv[4]);
    spec.image.height = std::max(1, spec.image.height * w / spec.image.width);
    spec.image.width = w;
  }
  AssemblyOptions ao;
  ao.catalog_dir = default_catalog_dir();
  ao.cache_dir = "";
  const Resolution res{40, 40, 80};
  ao.resolution_of = [res](const std::string&) { return ChannelResolutions{res, res, res}; };
  const AssembledScene a = assemble_scene(spec, ao);

  RenderSettings s;
  s.strategy = Strategy::mis;
  s.max_depth = max_depth;
  s.sampler = SamplerKind::sobol;
  s.spp = reference_spp / 2;
  s.seed = 2;
  const std::vector<Rgb> half_a = render(a, s, nullptr).means;
  s.seed = 3;
  const std::vector<Rgb> half_b = render(a, s, nullptr).means;
  std::vector<Rgb> ref(half_a.size());
  for (size_t i = 0; i < ref.size(); ++i)
    for (int c = 0; c < 3; ++c) ref[i][c] = 0.5 * (half_a[i][c] + half_b[i][c]);
  // E[(a - b)^2] is twice a half's variance, four times the mean's.
  const double ref_error = relmse(half_a, half_b) / 4.0;
  std::printf("# %s, %d x %d, max_depth %d, mis; reference: sobol, %d spp (seeds 2 and 3), its own relMSE %.3g\n",
              argv[1], spec.image.width, spec.image.height, max_depth, reference_spp, ref_error);
  std::printf("sampler,spp,seconds,relmse,relmse_less_reference,estimated_relmse,estimated_over_measured\n");
  std::vector<Level> levels[2];
  const SamplerKind kinds[2] = {SamplerKind::sobol, SamplerKind::independent};
  for (int k = 0; k < 2; ++k)
    for (int spp : {16, 64, 256, 1024}) {
      s.sampler = kinds[k];
      s.spp = spp;
      s.seed = 1;
      double seconds = 0.0;
      const Rendered r = render(a, s, &seconds);
      const double e = relmse(r.means, ref), estimated = estimated_relmse(r.mean_variances, ref);
      std::printf("%s,%d,%.4f,%.6g,%.6g,%.6g,%.3f\n", sampler_name(kinds[k]), spp, seconds, e, e - ref_error, estimated,
                  estimated / (e - ref_error));
      if (e > ref_error) levels[k].push_back({spp, seconds, e - ref_error});
      else std::printf("# %s at %d spp: no error above the reference's own, left out of the slope and ratios\n",
                       sampler_name(kinds[k]), spp);
      std::fflush(stdout);
    }
  for (int k = 0; k < 2; ++k)
    if (levels[k].size() >= 2)
      std::printf("slope of relMSE against seconds, %s: %.3f\n", sampler_name(kinds[k]), slope(levels[k]));
  for (const Level& l : levels[0]) {
    const Level* same = nullptr;
    for (const Level& o : levels[1])
      if (o.spp == l.spp) same = &o;
    if (levels[1].size() < 2 || !same) continue;
    std::printf("%d spp: equal-time ratio relMSE independent / sobol %.2f; equal-spp ratio %.2f; seconds sobol / independent %.3f\n",
                l.spp, relmse_at(levels[1], l.seconds) / l.relmse, same->relmse / l.relmse, l.seconds / same->seconds);
  }
  return 0;
}

}  // namespace
}  // namespace nefbm

int main(int argc, char** argv) {
  try {
    return nefbm::run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "nefbm_sampler_bench: %s\n", e.what());
    return 1;
  }
}
