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

  explicit ModelValued(Material m, Resolution res = kRes) : material(std::make_shared<const Material>(std::move(m))) {
    weights = material->weights_for(default_channels()[1]);
    table = std::make_shared<const BrdfTable>(std::move(build_tables(*material, {weights}, res).front()));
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
// within 5 deg of each ring angle, against the model's albedo there, relative,
// and its standard error.
struct RingError {
  double error, stderr_;
};
std::vector<RingError> ring_errors(const ModelValued& m, Strategy strategy, const std::vector<double>& rings, int size,
                                   int spp) {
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
  const double node[3] = {0.5 - 0.5 * std::sqrt(0.6), 0.5, 0.5 + 0.5 * std::sqrt(0.6)};
  const double weight[3] = {5.0 / 18, 8.0 / 18, 5.0 / 18};
  struct RingSums {
    double rendered = 0.0, expected = 0.0, variance = 0.0;  // of the ring's pixels' means, expectations, mean variances
  };
  std::vector<RingSums> sums(rings.size());
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      // The view angle at the pixel's centre places it in a ring; its expected
      // value is the albedo averaged over the pixel (3 x 3 Gauss points): near
      // the rim a pixel spans several degrees of a convex albedo curve.
      double theta_mid = 0.0, want = 0.0;
      bool inside = true;
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) {
          const CameraRay ray = cam.ray(x, y, node[a], node[b], 0, 0);
          const SurfaceHit h = scene.intersect(ray.origin, ray.direction);
          inside = inside && h.hit;
          if (!h.hit) continue;
          const double theta = std::acos(std::clamp(-dot(ray.direction, h.ng), -1.0, 1.0)) * kDegPerRad;
          if (a == 1 && b == 1) theta_mid = theta;
          const double at = std::min(theta / 0.5, 159.999);
          const int k = static_cast<int>(at);
          want += weight[a] * weight[b] * (albedo[k] + (at - k) * (albedo[k + 1] - albedo[k]));
        }
      if (!inside) continue;
      for (size_t r = 0; r < rings.size(); ++r) {
        if (std::fabs(theta_mid - rings[r]) > 5.0) continue;
        const PixelStats& p = t.pixels[y * size + x];
        sums[r].rendered += p.mean[1];
        sums[r].variance += p.mean_variance()[1];
        sums[r].expected += want;
      }
    }
  std::vector<RingError> err;
  for (const RingSums& ring : sums) err.push_back({ring.rendered / ring.expected - 1.0, std::sqrt(ring.variance) / ring.expected});
  return err;
}

}  // namespace

// With model values a furnace shows the model's albedo, not the table's:
// 0901's 40x40x80 table is off by up to 0.7% at 10-70 deg and a near-mirror
// Gaussian's (s = 0.005) by far more, and the rings are within 2% of the
// model. The near-mirror lobe's noise is the larger (a ring's standard error
// 0.3 to 0.5% at 1024 spp on 40 x 40 pixels, 0.1% for 0901 at 512 on 32 x 32).
TEST(SurfaceMaterial, ModelValuesFurnaceShowsTheModelsAlbedo) {
  const std::vector<double> rings{10, 20, 30, 40, 50, 60, 70};
  struct Case {
    const char* name;
    Material material;
    int size, spp;
  };
  for (const Case& c : {Case{"0901", catalog_0901(), 32, 512}, Case{"near-mirror gaussian s=0.005", near_mirror(), 40, 1024}}) {
    const ModelValued mv(c.material);
    for (Strategy st : {Strategy::brdf, Strategy::mis}) {
      const std::vector<RingError> err = ring_errors(mv, st, rings, c.size, c.spp);
      for (size_t r = 0; r < rings.size(); ++r)
        EXPECT_LT(std::fabs(err[r].error), 0.02)
            << c.name << " " << strategy_name(st) << " ring " << rings[r] << " deg, standard error " << err[r].stderr_;
    }
  }
}

// The density is positive wherever the model is, also where the table's is
// not: a lobe without diffuse or volumetric terms (s = 0.0001) that
// underflows to 0 at every grid point of a row whose mirror direction falls
// between theta_i centres (41 columns against 40 rows), and sample() reports
// the density pdf() gives.
TEST(SurfaceMaterial, ModelValuesDensityCoversTheModelAndIsExact) {
  const ModelValued mv(test::one_reference(FirstSurface::gaussian(0.3, 0.0001), 20, 40, 0.0, 0.0), {40, 41, 80});
  int table_zero = 0;
  for (int row = 0; row < 40; row += 3) {
    const double tr = (row + 0.5) * 2.25;
    const Vec3 wo = direction(Degrees(tr), Degrees(0.0));
    for (double ti = tr - 0.3; ti <= tr + 0.3; ti += 0.02)
      for (double phi = 179.7; phi <= 180.0; phi += 0.02) {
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
