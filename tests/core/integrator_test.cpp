#include "render/integrator.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <gtest/gtest.h>

#include "model/albedo.h"
#include "support/furnace.h"
#include "support/tabulated.h"
#include "tables/table_error.h"

namespace nefbm {

namespace {

const Resolution kRes{24, 24, 48};

struct Tabulated {
  Material material;
  std::shared_ptr<const BrdfTable> table;
  std::shared_ptr<const TableSampler> sampler;
  std::shared_ptr<const TabulatedMaterial> surface;

  explicit Tabulated(Material m) : material(std::move(m)) {
    table = std::make_shared<const BrdfTable>(test::tabulate(material, kRes));
    sampler = std::make_shared<const TableSampler>(*table);
    surface = std::make_shared<const TabulatedMaterial>(
        std::array<TabulatedMaterial::Channel, 3>{{{table, sampler}, {table, sampler}, {table, sampler}}});
  }
};

struct FurnaceResult {
  double rel_bias = 0;  // mean over pixels of (rendered - expected) / expected
  double rel_error = 0; // its standard error, pooled from every pixel's samples
  int pixels = 0;
  double z() const { return rel_bias / rel_error; }
};

// f(theta) in degrees on [0, 62], from its values every 0.05 deg
// interpolated linearly: the furnace's expected pixels need it at many angles.
class Sampled {
 public:
  template <class F>
  explicit Sampled(F&& f) {
    for (int i = 0; i <= kSteps; ++i) v_.push_back(f(i * kStep));
  }
  double operator()(double deg) const {
    const double x = std::clamp(deg / kStep, 0.0, double(kSteps));
    const int i = std::min(static_cast<int>(x), kSteps - 1);
    return v_[i] + (x - i) * (v_[i + 1] - v_[i]);
  }

 private:
  static constexpr double kStep = 0.05;
  static constexpr int kSteps = 62 * 20;
  std::vector<double> v_;
};

// Rendered pixels against `expected(theta_r)` at pixels whose view angle is
// below 60 deg, pooled: a single pixel's standard error is too noisy a
// yardstick for the heavy-tailed estimators (cosine sampling of a narrow lobe).
// A pixel's expected value is expected(theta_r) averaged over the pixel (3 x 3
// Gauss points): at its centre alone it is off by the albedo's curvature
// across the pixel, about 1e-3 here, which the brdf strategy resolves.
template <class Expected>
FurnaceResult run_furnace(const SurfaceMaterial& mat, Strategy strategy, int spp, Expected&& expected,
                          SamplerKind sampler = SamplerKind::sobol) {
  const SceneSpec spec = test::furnace(24);
  std::vector<std::shared_ptr<const SurfaceMaterial>> mats{std::shared_ptr<const SurfaceMaterial>(&mat, [](auto*) {})};
  const RenderScene scene(spec, mats, {nullptr}, nullptr);
  const Camera cam(spec.camera, spec.image);
  RenderSettings s;
  s.strategy = strategy;
  s.sampler = sampler;
  s.spp = spp;
  s.max_depth = 3;
  const TileResult t = render_tile(scene, cam, s, {0, 0, 24, 24});
  FurnaceResult r;
  double bias = 0, var = 0;
  const double node[3] = {0.5 - 0.5 * std::sqrt(0.6), 0.5, 0.5 + 0.5 * std::sqrt(0.6)};
  const double weight[3] = {5.0 / 18, 8.0 / 18, 5.0 / 18};
  for (int y = 0; y < 24; ++y)
    for (int x = 0; x < 24; ++x) {
      double want = 0.0;
      bool inside = true;  // every point of the pixel sees the sphere below 60 deg
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) {
          const CameraRay ray = cam.ray(x, y, node[a], node[b], 0, 0);
          const SurfaceHit h = scene.intersect(ray.origin, ray.direction);
          const double theta = h.hit ? std::acos(std::clamp(-dot(ray.direction, h.ng), -1.0, 1.0)) * kDegPerRad : 90.0;
          inside = inside && theta <= 60;
          want += weight[a] * weight[b] * expected(theta);
        }
      if (!inside) continue;
      const PixelStats& p = t.pixels[y * 24 + x];
      bias += (p.mean[1] - want) / want;
      var += p.variance()[1] / p.count / (want * want);
      ++r.pixels;
    }
  r.rel_bias = bias / r.pixels;
  r.rel_error = std::sqrt(var) / r.pixels;
  return r;
}

}  // namespace

TEST(Integrator, FurnaceMatchesTheAlbedoForEveryStrategy) {
  const std::vector<std::pair<const char*, Material>> materials{
      {"ordinary cauchy s=0.35", test::one_reference(FirstSurface::cauchy(0.05, 0.35), 20, 40, 0.08, 0.01)},
      {"narrow gaussian s=0.05", test::one_reference(FirstSurface::gaussian(0.3, 0.05), 20, 40, 0.05, 0.01)},
  };
  for (const auto& [name, m] : materials) {
    const Tabulated t(m);
    const ReferenceWeights w = m.weights_at(0.55);
    const double model30 = m.albedo(w, Degrees(30)).total();
    const double table_err = std::fabs(table_albedo(*t.table, 30) - model30) / model30;
    const Sampled own_albedo([&](double th) { return table_albedo(*t.table, th); });
    const Sampled model_albedo([&](double th) { return m.albedo(w, Degrees(th)).total(); });
    for (SamplerKind sk : {SamplerKind::sobol, SamplerKind::independent})
      for (Strategy st : {Strategy::mis, Strategy::brdf, Strategy::light, Strategy::cosine}) {
        const int spp = needs_alias_maps(st) ? 64 : 256;
        const std::string what = std::string(name) + " " + strategy_name(st) + " " + sampler_name(sk);
        // Against the tabulated BRDF's own albedo: only noise separates them.
        const FurnaceResult own = run_furnace(*t.surface, st, spp, own_albedo, sk);
        EXPECT_LT(std::fabs(own.z()), 4.0) << what << ": bias " << own.rel_bias << " +- " << own.rel_error;
        EXPECT_LT(own.rel_error, 0.05) << what;
        // Against the model's analytic albedo: noise plus the table's own error.
        const FurnaceResult model = run_furnace(*t.surface, st, spp, model_albedo, sk);
        EXPECT_LT(std::fabs(model.rel_bias), 4 * model.rel_error + 2 * table_err + 2e-3) << what << ": table error " << table_err;
      }
  }
}

TEST(Integrator, LambertFurnaceIsItsAlbedo) {
  const LambertMaterial lambert({0.5, 0.5, 0.5});
  for (Strategy st : {Strategy::mis, Strategy::brdf, Strategy::light, Strategy::cosine}) {
    // 64 spp: at 16 light's mean relative error over the pixels scatters by
    // 0.6% from seed to seed, which the 1% bound sat too close to.
    const FurnaceResult r = run_furnace(lambert, st, 64, [](double) { return 0.5; });
    EXPECT_LT(std::fabs(r.rel_bias), 0.01) << strategy_name(st);
  }
}

TEST(Integrator, TilesAndOrderDoNotChangeABit) {
  const Tabulated t(test::one_reference(FirstSurface::cauchy(0.05, 0.35)));
  SceneSpec spec = test::furnace(20);
  spec.lights.push_back(QuadLight{{-1, -3, 2}, {2, 0, 0}, {0, 1, -0.2}, {5, 5, 5}});
  std::vector<std::shared_ptr<const SurfaceMaterial>> mats{t.surface};
  const RenderScene scene(spec, mats, {nullptr}, nullptr);
  const Camera cam(spec.camera, spec.image);
  RenderSettings s;
  s.spp = 4;
  auto render = [&](int tile, bool reverse) {
    Film film(20, 20);
    std::vector<TileRect> tiles = make_tiles(20, 20, tile);
    if (reverse) std::reverse(tiles.begin(), tiles.end());
    for (const TileRect& r : tiles) film.put(r, render_tile(scene, cam, s, r).pixels);
    std::vector<double> v;
    for (int y = 0; y < 20; ++y)
      for (int x = 0; x < 20; ++x)
        for (int c = 0; c < 3; ++c) v.push_back(film.at(x, y).mean[c]), v.push_back(film.at(x, y).m2[c]);
    return v;
  };
  const std::vector<double> a = render(16, false), b = render(7, true), c = render(64, false);
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(a.data(), c.data(), a.size() * sizeof(double)), 0);
}

TEST(Integrator, StrategiesAgreeOnALitScene) {
  const Tabulated t(test::one_reference(FirstSurface::cauchy(0.05, 0.35), 20, 40, 0.08, 0.01));
  SceneSpec spec = test::furnace(16);
  spec.lights.clear();
  spec.lights.push_back(SphereLight{{2, -2, 2}, 0.7, {4, 4, 4}});
  spec.lights.push_back(EnvironmentLight{{0.2, 0.2, 0.2}, ""});
  ObjectSpec floor;
  floor.shape = QuadObject{{-5, -5, -1}, {10, 0, 0}, {0, 10, 0}};
  spec.objects.push_back(floor);
  const auto lambert = std::make_shared<const LambertMaterial>(Rgb{0.6, 0.6, 0.6});
  const RenderScene scene(spec, {t.surface, lambert}, {nullptr, nullptr}, nullptr);
  const Camera cam(spec.camera, spec.image);
  std::vector<double> means, errors;
  for (SamplerKind sk : {SamplerKind::sobol, SamplerKind::independent})
    for (Strategy st : {Strategy::mis, Strategy::brdf, Strategy::light, Strategy::cosine}) {
      RenderSettings s;
      s.strategy = st;
      s.sampler = sk;
      s.spp = 256;
      s.max_depth = 4;
      const TileResult r = render_tile(scene, cam, s, {0, 0, 16, 16});
      double sum = 0, var = 0;
      for (const PixelStats& p : r.pixels) sum += p.mean[1], var += p.variance()[1] / p.count;
      means.push_back(sum / r.pixels.size());
      errors.push_back(std::sqrt(var) / r.pixels.size());
      EXPECT_EQ(r.counters.nonfinite, 0u);
    }
  for (size_t i = 1; i < means.size(); ++i)
    EXPECT_LT(std::fabs(means[i] - means[0]), 4 * std::hypot(errors[i], errors[0])) << i << ": " << means[i] << " vs " << means[0];
}

}  // namespace nefbm

namespace nefbm {

namespace {

// A furnace of Lambertian albedo `a` seen by a 12 x 12 image, rendered as one tile.
struct LambertFurnace {
  LambertMaterial lambert;
  SceneSpec spec = test::furnace(12);
  std::unique_ptr<RenderScene> scene;
  Camera camera{spec.camera, spec.image};
  explicit LambertFurnace(double a) : lambert({a, a, a}) {
    scene = std::make_unique<RenderScene>(
        spec, std::vector<std::shared_ptr<const SurfaceMaterial>>{std::shared_ptr<const SurfaceMaterial>(&lambert, [](auto*) {})},
        std::vector<std::shared_ptr<const Image>>{nullptr}, nullptr);
  }
  TileResult render(const RenderSettings& s) const { return render_tile(*scene, camera, s, {0, 0, 12, 12}); }
};

}  // namespace

TEST(Integrator, SampleRangesMergeToTheWholeRender) {
  const Tabulated t(test::one_reference(FirstSurface::cauchy(0.05, 0.35)));
  const SceneSpec spec = test::furnace(10);
  const RenderScene scene(spec, {t.surface}, {nullptr}, nullptr);
  const Camera cam(spec.camera, spec.image);
  RenderSettings s;
  // One sequence a pixel, so m2 is the samples' (with replicates it is their
  // estimate, remade from the replicates' sums: Adaptive.RoundsGiveTheEstimateOfOneRender).
  s.variance = VarianceSource::samples;
  s.spp = 12;
  const TileResult whole = render_tile(scene, cam, s, {0, 0, 10, 10});
  s.spp = 5;
  TileResult first = render_tile(scene, cam, s, {0, 0, 10, 10});
  s.first_sample = 5;
  s.spp = 7;
  const TileResult rest = render_tile(scene, cam, s, {0, 0, 10, 10});
  for (size_t i = 0; i < first.pixels.size(); ++i) first.pixels[i].merge(rest.pixels[i]);
  first.counters += rest.counters;
  EXPECT_EQ(first.counters.samples, whole.counters.samples);
  EXPECT_EQ(first.counters.rays(), whole.counters.rays());
  for (size_t i = 0; i < whole.pixels.size(); ++i) {
    EXPECT_EQ(first.pixels[i].count, whole.pixels[i].count);
    EXPECT_EQ(first.pixels[i].max_luminance, whole.pixels[i].max_luminance);
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(first.pixels[i].mean[c], whole.pixels[i].mean[c], 1e-12 * (1 + whole.pixels[i].mean[c]));
      EXPECT_NEAR(first.pixels[i].m2[c], whole.pixels[i].m2[c], 1e-9 * (1 + whole.pixels[i].m2[c]));
    }
  }
}

TEST(Integrator, EnergyBalanceOfALambertFurnaceIsItsAlbedo) {
  for (double a : {0.3, 0.8}) {
    const LambertFurnace f(a);
    for (Strategy st : {Strategy::mis, Strategy::cosine}) {
      RenderSettings s;
      s.strategy = st;
      s.spp = 16;
      s.max_depth = 3;
      const TileResult r = f.render(s);
      const BounceEnergy& b = r.counters.bounces[0];
      ASSERT_GT(b.vertices, 0u);
      // Cosine-sampled Lambert: every continuation carries exactly a.
      EXPECT_NEAR(b.sent / b.arriving, a, 1e-12) << strategy_name(st);
      EXPECT_EQ(r.counters.bounces[1].vertices, 0u);  // a convex sphere: nothing comes back
    }
  }
}

TEST(Integrator, EnergyBalanceOfAFurnaceIsTheMeanAlbedoItShows) {
  // Under uniform radiance 1 a pixel on the sphere shows the albedo at its
  // view angle; the first bounce's sent / arriving averages the same albedo
  // over the samples that hit the sphere.
  const Tabulated t(test::one_reference(FirstSurface::cauchy(0.2, 0.9)));
  SceneSpec spec = test::furnace(16);
  spec.camera.fov_deg = 12;  // every pixel wholly on the sphere
  const RenderScene scene(spec, {t.surface}, {nullptr}, nullptr);
  const Camera cam(spec.camera, spec.image);
  RenderSettings s;
  s.spp = 256;
  s.max_depth = 1;
  const TileResult r = render_tile(scene, cam, s, {0, 0, 16, 16});
  double sum = 0.0;
  int n = 0;
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) {
      const PixelStats& p = r.pixels[y * 16 + x];
      ASSERT_EQ(p.hits, p.count);
      sum += luminance(p.mean);
      ++n;
    }
  const BounceEnergy& b = r.counters.bounces[0];
  EXPECT_NEAR(b.sent / b.arriving, sum / n, 0.03 * sum / n);
}

TEST(Integrator, ClampCountsAndBoundsSamples) {
  const LambertFurnace f(0.5);
  RenderSettings s;
  s.spp = 4;
  s.clamp_luminance = 0.7;  // the background is 1, the sphere 0.5
  const TileResult r = f.render(s);
  EXPECT_GT(r.counters.clamped, 0u);
  EXPECT_LT(r.counters.clamped, r.counters.samples);
  EXPECT_LE(r.counters.max_luminance, 0.7 + 1e-12);
  for (const PixelStats& p : r.pixels) EXPECT_LE(p.max_luminance, 0.7 + 1e-12);
  s.clamp_luminance = 0.0;
  const TileResult u = f.render(s);
  EXPECT_EQ(u.counters.clamped, 0u);
  EXPECT_NEAR(u.counters.max_luminance, 1.0, 1e-12);
}

}  // namespace nefbm
