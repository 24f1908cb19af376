#include "render/surface_material.h"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "io/material_file.h"
#include "numeric/random.h"
#include "numeric/warp.h"
#include "render/camera.h"
#include "render/integrator.h"
#include "spectral/channel.h"
#include "support/furnace.h"
#include "support/tabulated.h"

namespace nefbm {

namespace {

const Resolution kRes{40, 40, 80};

// One material's G-channel table (serving all three channels) and its
// sampler, with the model's own values.
struct ModelValued {
  std::shared_ptr<const Material> material;
  ReferenceWeights weights;
  std::shared_ptr<const BrdfTable> table;
  std::shared_ptr<const TableSampler> sampler;
  std::shared_ptr<const TabulatedMaterial> surface;

  explicit ModelValued(Material m) : material(std::make_shared<const Material>(std::move(m))) {
    weights = material->weights_for(default_channels()[1]);
    table = std::make_shared<const BrdfTable>(std::move(build_tables(*material, {weights}, kRes).front()));
    sampler = std::make_shared<const TableSampler>(*table);
    surface = std::make_shared<const TabulatedMaterial>(
        std::array<TabulatedMaterial::Channel, 3>{{{table, sampler}, {table, sampler}, {table, sampler}}},
        std::make_shared<const ChannelModel>(material, std::array<ReferenceWeights, 3>{weights, weights, weights}));
  }
};

Material near_mirror() { return test::one_reference(FirstSurface::gaussian(0.3, 0.005), 20, 40, 0.02, 0.005); }

Material catalog_0901() {
  return load_material_file(std::string(NEFBM_SOURCE_DIR) + "/configs/materials/0901-gloss-paint-on-metal.yaml").material;
}

// The rendered G channel's mean over the pixels whose centre sees the sphere
// within 5 deg of each ring angle, against the model's albedo there, relative.
std::vector<double> ring_errors(const ModelValued& m, Strategy strategy, const std::vector<double>& rings, int spp) {
  const int size = 32;
  const SceneSpec spec = test::furnace(size);
  const RenderScene scene(spec, {m.surface}, {nullptr}, nullptr);
  const Camera cam(spec.camera, spec.image);
  RenderSettings s;
  s.strategy = strategy;
  s.spp = spp;
  s.max_depth = 1;
  const TileResult t = render_tile(scene, cam, s, {0, 0, size, size});
  // The albedo every 0.5 deg, interpolated linearly.
  std::vector<double> albedo;
  for (int k = 0; k <= 160; ++k) albedo.push_back(m.material->albedo(m.weights, Degrees(0.5 * k)).total());
  std::vector<double> rendered(rings.size(), 0.0), expected(rings.size(), 0.0);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const CameraRay ray = cam.ray(x, y, 0.5, 0.5, 0, 0);
      const SurfaceHit h = scene.intersect(ray.origin, ray.direction);
      if (!h.hit) continue;
      const double theta = std::acos(std::clamp(-dot(ray.direction, h.ng), -1.0, 1.0)) * kDegPerRad;
      for (size_t r = 0; r < rings.size(); ++r) {
        if (std::fabs(theta - rings[r]) > 5.0) continue;
        const double at = theta / 0.5;
        const int k = static_cast<int>(at);
        rendered[r] += t.pixels[y * size + x].mean[1];
        expected[r] += albedo[k] + (at - k) * (albedo[k + 1] - albedo[k]);
      }
    }
  std::vector<double> err;
  for (size_t r = 0; r < rings.size(); ++r) err.push_back(rendered[r] / expected[r] - 1.0);
  return err;
}

}  // namespace

// With model values a furnace shows the model's albedo, not the table's:
// 0901's 40x40x80 table is off by up to 0.7% at 10-70 deg and a near-mirror
// Gaussian's by -80% to +100%, and the rings are within 2% of the model.
// The near-mirror lobe only up to 40 deg: beyond, the table's density misses
// its part beyond the last |dphi| centre (docs/model.md, "Table error near
// grazing"), the cosine share finds it with rare heavy weights, and the rings
// at 50-70 deg are off by +2 to +40% at 1024 spp on a 40 x 40 image (open: issue 29's tables).
TEST(SurfaceMaterial, ModelValuesFurnaceShowsTheModelsAlbedo) {
  const std::vector<std::pair<const char*, std::vector<double>>> cases{
      {"0901", {10, 20, 30, 40, 50, 60, 70}}, {"near-mirror gaussian s=0.005", {10, 20, 30, 40}}};
  for (const auto& [name, rings] : cases) {
    const ModelValued mv(std::string(name) == "0901" ? catalog_0901() : near_mirror());
    for (Strategy st : {Strategy::brdf, Strategy::mis}) {
      const std::vector<double> err = ring_errors(mv, st, rings, 512);
      for (size_t r = 0; r < rings.size(); ++r)
        EXPECT_LT(std::fabs(err[r]), 0.02) << name << " " << strategy_name(st) << " ring " << rings[r] << " deg";
    }
  }
}

// The density is positive wherever the model is, also where the table's is
// not: a lobe without diffuse or volumetric terms that underflows to 0 at
// every cell centre of a row (s = 0.0005, near the mirror direction), and
// sample() reports the density pdf() gives.
TEST(SurfaceMaterial, ModelValuesDensityCoversTheModelAndIsExact) {
  const ModelValued mv(test::one_reference(FirstSurface::gaussian(0.3, 0.0005), 20, 40, 0.0, 0.0));
  int table_zero = 0;
  for (double tr : {5.0, 35.0, 70.0}) {
    const Vec3 wo = direction(Degrees(tr), Degrees(0.0));
    for (double ti = tr - 1.0; ti <= tr + 1.0; ti += 0.05)
      for (double phi = 178.0; phi <= 180.0; phi += 0.05) {
        const Vec3 wi = direction(Degrees(ti), Degrees(phi));
        if (!(mv.surface->eval(wo, wi, {1, 1, 1})[1] > 0.0)) continue;
        table_zero += mv.sampler->pdf(mv.sampler->receiver(wo), wi) == 0.0;
        EXPECT_GT(mv.surface->pdf(wo, wi), 0.0);
        EXPECT_GE(mv.surface->pdf(wo, wi), TabulatedMaterial::kModelCosineShare * cosine_pdf(wi) * (1 - 1e-15));
      }
    Rng rng(7);
    for (int i = 0; i < 1000; ++i) {
      const SurfaceSample s = mv.surface->sample(wo, {rng.uniform(), rng.uniform(), rng.uniform(), rng.uniform()}, {1, 1, 1});
      if (!s.valid) continue;
      EXPECT_NEAR(s.pdf, mv.surface->pdf(wo, s.wi), 1e-9 * s.pdf);
      EXPECT_EQ(s.f, mv.surface->eval(wo, s.wi, {1, 1, 1}));
    }
  }
  EXPECT_GT(table_zero, 0) << "the table's own density is positive wherever the model is: nothing tested";
}

}  // namespace nefbm
