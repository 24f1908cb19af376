#include "render/adaptive.h"

#include <cstring>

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

TEST(Adaptive, StopsAtTheCap) {
  const LitSphere s;
  TileConvergence c;
  render_tile_to_error(*s.scene, *s.camera, RenderSettings{}, {0, 0, 8, 8}, 1e-6, 40, c);
  EXPECT_EQ(c.stopped, "cap");
  EXPECT_EQ(c.spp, 40);  // 16, 32, then 8 more up to the cap
  EXPECT_GT(c.rel_error, 1e-6);
}

TEST(Adaptive, ErrorFallsLikeOneOverRootSpp) {
  const LitSphere s;
  RenderSettings rs;
  rs.spp = 64;
  const double e64 = tile_relative_error(render_tile(*s.scene, *s.camera, rs, {0, 0, 16, 16}));
  rs.spp = 1024;
  const double e1024 = tile_relative_error(render_tile(*s.scene, *s.camera, rs, {0, 0, 16, 16}));
  EXPECT_NEAR(e64 / e1024, 4.0, 1.0);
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
