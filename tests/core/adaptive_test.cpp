#include "render/adaptive.h"

#include <cmath>
#include <cstring>
#include <string>

#include <gtest/gtest.h>

#include "support/lit_sphere.h"
#include "support/tabulated.h"

namespace nefbm {

namespace {

// A glossy sphere under a uniform sky and a quad light, 16 x 16 pixels.
struct LitSphere : test::LitSphere {
  LitSphere() : test::LitSphere(glossy(), {16, 16}) {}
  static std::shared_ptr<const SurfaceMaterial> glossy() {
    const Material material = test::one_reference(FirstSurface::cauchy(0.05, 0.35));
    const auto table = std::make_shared<const BrdfTable>(test::tabulate(material, {16, 16, 32}));
    const auto sampler = std::make_shared<const TableSampler>(*table);
    return std::make_shared<const TabulatedMaterial>(
        std::array<TabulatedMaterial::Channel, 3>{{{table, sampler}, {table, sampler}, {table, sampler}}});
  }
};

}  // namespace

TEST(Adaptive, StopsAtTheTargetAndTheErrorIsWhatItSays) {
  const LitSphere s;
  RenderSettings rs;
  rs.sampler = SamplerKind::independent;  // the error from the samples' variance (sobol: below)
  TileConvergence c;
  const TileResult t = render_tile_to_error(*s.scene, *s.camera, rs, {0, 0, 8, 8}, 0.05, 1 << 14, c);
  EXPECT_EQ(c.stopped, "target");
  EXPECT_LE(c.rel_error, 0.05);
  EXPECT_DOUBLE_EQ(c.rel_error, tile_relative_error(t));
  EXPECT_GE(c.spp, 16);
  for (const PixelStats& p : t.pixels) EXPECT_EQ(p.count + 0, static_cast<uint32_t>(c.spp));
  // One round fewer would not have met it (rounds double from 16).
  if (c.spp > 16) {
    rs.spp = c.spp / 2;
    EXPECT_GT(tile_relative_error(render_tile(*s.scene, *s.camera, rs, {0, 0, 8, 8})), 0.05);
  }
}

// Two renders of a tile at 8192 spp under other seeds: their mean is the
// reference, and their difference estimates its own error.
struct TileReference {
  TileResult a, b;
};

TileReference reference(const LitSphere& s, const TileRect& rect) {
  RenderSettings ref;
  ref.spp = 1 << 13;
  ref.seed = 77;
  TileReference r;
  r.a = render_tile(*s.scene, *s.camera, ref, rect);
  ref.seed = 78;
  r.b = render_tile(*s.scene, *s.camera, ref, rect);
  return r;
}

// The relative error t's means really have (tile_relative_error's measure),
// against the reference with the reference's own error taken out.
double measured_relative_error(const TileResult& t, const TileReference& ref, const std::string& what) {
  double err2 = 0.0, mean2 = 0.0, ref_err2 = 0.0;
  for (size_t i = 0; i < t.pixels.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      const double a = ref.a.pixels[i].mean[k], b = ref.b.pixels[i].mean[k], d = t.pixels[i].mean[k] - 0.5 * (a + b);
      err2 += d * d;
      mean2 += t.pixels[i].mean[k] * t.pixels[i].mean[k];
      ref_err2 += 0.25 * (a - b) * (a - b);  // E[(a - b)^2] / 4: the error of their mean
    }
  EXPECT_LT(ref_err2, 0.1 * err2) << what;  // the reference's own error is small beside the tile's
  return std::sqrt((err2 - ref_err2) / mean2);
}

// Under sobol the error is estimated from replicates: against the error the
// tile's means really have, it is within a factor 1.5. (The sphere is convex
// and alone, so every path is direct light: max_depth changes nothing here.)
TEST(Adaptive, UnderSobolTheEstimateIsTheMeasuredError) {
  const LitSphere s;
  const TileRect rect{4, 4, 12, 12};
  const TileReference ref = reference(s, rect);
  for (double target : {0.03, 0.01}) {
    TileConvergence c;
    const TileResult t = render_tile_to_error(*s.scene, *s.camera, RenderSettings{}, rect, target, 1 << 14, c);
    ASSERT_EQ(c.stopped, "target");
    ASSERT_LE(c.spp, (1 << 13) / 16);
    const std::string what = "target " + std::to_string(target);
    const double measured = measured_relative_error(t, ref, what);
    EXPECT_LT(c.rel_error, 1.5 * measured) << what << ", spp " << c.spp;
    EXPECT_GT(c.rel_error, measured / 1.5) << what << ", spp " << c.spp;
  }
}

// A tile of fixed spp carries the same estimate in its pixels (the EXR's
// variance layer), within a factor 1.5 of the measured error under both
// samplers. With variance: samples a sobol pixel is one sequence and its
// samples' variance overstates the error (1.68 times at 256 spp here).
TEST(Adaptive, AFixedSppTilesPixelsCarryTheirMeasuredError) {
  const LitSphere s;
  const TileRect rect{4, 4, 12, 12};
  const TileReference ref = reference(s, rect);
  for (SamplerKind sampler : {SamplerKind::sobol, SamplerKind::independent})
    for (int spp : {64, 256}) {
      RenderSettings rs;
      rs.sampler = sampler;
      rs.spp = spp;
      const TileResult t = render_tile(*s.scene, *s.camera, rs, rect);
      const std::string what = std::string(sampler_name(sampler)) + ", spp " + std::to_string(spp);
      const double measured = measured_relative_error(t, ref, what), estimate = tile_relative_error(t);
      EXPECT_LT(estimate, 1.5 * measured) << what;
      EXPECT_GT(estimate, measured / 1.5) << what;
    }
  RenderSettings single;
  single.variance = VarianceSource::samples;
  single.spp = 256;
  const TileResult t = render_tile(*s.scene, *s.camera, single, rect);
  EXPECT_TRUE(t.replicates.empty());
  for (const PixelStats& p : t.pixels) ASSERT_EQ(p.replicates, 0u);
  EXPECT_GT(tile_relative_error(t), 1.2 * measured_relative_error(t, ref, "one sequence"));
}

TEST(Adaptive, StopsAtTheCap) {
  const LitSphere s;
  TileConvergence c;
  render_tile_to_error(*s.scene, *s.camera, RenderSettings{}, {0, 0, 8, 8}, 1e-6, 40, c);
  EXPECT_EQ(c.stopped, "cap");
  EXPECT_EQ(c.spp, 40);  // 16, 32, then 8 more up to the cap
  EXPECT_GT(c.rel_error, 1e-6);
}

// The estimate falls like 1/sqrt(spp) under independent; under sobol it sees
// the stratification and falls faster (here about as spp^-0.65).
TEST(Adaptive, TheEstimateFallsAsTheSamplersErrorDoes) {
  const LitSphere s;
  double ratio[2];
  for (SamplerKind k : {SamplerKind::independent, SamplerKind::sobol}) {
    RenderSettings rs;
    rs.sampler = k;
    rs.spp = 64;
    const double e64 = tile_relative_error(render_tile(*s.scene, *s.camera, rs, {0, 0, 16, 16}));
    rs.spp = 1024;
    const double e1024 = tile_relative_error(render_tile(*s.scene, *s.camera, rs, {0, 0, 16, 16}));
    ratio[k == SamplerKind::sobol] = e64 / e1024;
  }
  EXPECT_NEAR(ratio[0], 4.0, 1.0);
  EXPECT_GT(ratio[1], 5.0);
}

// Rounds add to each replicate's samples (sample j stays replicate j mod 4's),
// so a tile rendered in two rounds has the estimate of one rendered at once.
TEST(Adaptive, RoundsGiveTheEstimateOfOneRender) {
  const LitSphere s;
  const TileRect rect{0, 0, 8, 8};
  TileConvergence c;
  const TileResult rounds = render_tile_to_error(*s.scene, *s.camera, RenderSettings{}, rect, 1e-9, 40, c);
  ASSERT_EQ(c.spp, 40);  // 16, 16 and 8
  RenderSettings rs;
  rs.spp = 40;
  const TileResult once = render_tile(*s.scene, *s.camera, rs, rect);
  EXPECT_NEAR(c.rel_error, tile_relative_error(once), 1e-12 * c.rel_error);
  for (size_t p = 0; p < once.pixels.size(); ++p) {
    ASSERT_EQ(rounds.pixels[p].replicates, 4u);
    for (int k = 0; k < 3; ++k)
      ASSERT_NEAR(rounds.pixels[p].mean_variance()[k], once.pixels[p].mean_variance()[k],
                  1e-9 * once.pixels[p].mean_variance()[k]);
  }
}

TEST(Adaptive, IsDeterministic) {
  const LitSphere s;
  TileConvergence a, b;
  const TileResult x = render_tile_to_error(*s.scene, *s.camera, RenderSettings{}, {0, 0, 8, 8}, 0.03, 4096, a);
  const TileResult y = render_tile_to_error(*s.scene, *s.camera, RenderSettings{}, {0, 0, 8, 8}, 0.03, 4096, b);
  ASSERT_EQ(a.spp, b.spp);
  for (size_t i = 0; i < x.pixels.size(); ++i)
    EXPECT_EQ(std::memcmp(x.pixels[i].mean.data(), y.pixels[i].mean.data(), sizeof(double) * 3), 0);
}

TEST(Adaptive, ABlackTileHasNoError) {
  TileResult t;
  t.rect = {0, 0, 2, 1};
  t.pixels.resize(2);
  for (PixelStats& p : t.pixels)
    for (int i = 0; i < 4; ++i) p.add({0, 0, 0});
  EXPECT_EQ(tile_relative_error(t), 0.0);
}

}  // namespace nefbm
