#include "render/tile_renderer.h"

#include <atomic>
#include <stdexcept>

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include "render/surface_material.h"
#include "support/lit_sphere.h"

namespace nefbm {

namespace {

// A Lambertian sphere, 20 x 14 pixels: tiles of 8 leave ragged edge tiles.
struct LitLambert : test::LitSphere {
  LitLambert() : test::LitSphere(std::make_shared<const LambertMaterial>(Rgb{0.6, 0.5, 0.4}), {20, 14}) {}
};

bool same_bits(const PixelStats& a, const PixelStats& b) {
  for (int c = 0; c < 3; ++c)
    if (a.mean[c] != b.mean[c] || a.m2[c] != b.m2[c] || a.albedo[c] != b.albedo[c]) return false;
  return a.count == b.count && a.replicates == b.replicates && a.hits == b.hits && a.max_luminance == b.max_luminance && a.depth == b.depth &&
         a.normal.x == b.normal.x && a.normal.y == b.normal.y && a.normal.z == b.normal.z;
}

RenderSettings settings(int spp) {
  RenderSettings s;
  s.spp = spp;
  s.seed = 5;
  return s;
}

}  // namespace

TEST(TileRenderer, HandsEachTileOnceWithItsIndexAndRenderTilesPixels) {
  const LitLambert l;
  const std::vector<TileRect> tiles = make_tiles(20, 14, 8);
  std::vector<std::atomic<int>> seen(tiles.size());
  std::vector<TileResult> got(tiles.size());
  TileRenderer(*l.scene, *l.camera, settings(3)).render(tiles, [&](RenderedTile&& t) {
    ++seen.at(t.index);
    EXPECT_FALSE(t.convergence.has_value());
    got[t.index] = std::move(t.result);
  });
  for (size_t i = 0; i < tiles.size(); ++i) {
    ASSERT_EQ(seen[i], 1) << i;
    const TileResult want = render_tile(*l.scene, *l.camera, settings(3), tiles[i]);
    EXPECT_EQ(got[i].rect.x0, tiles[i].x0);
    EXPECT_EQ(got[i].rect.y1, tiles[i].y1);
    ASSERT_EQ(got[i].pixels.size(), want.pixels.size());
    for (size_t p = 0; p < want.pixels.size(); ++p) ASSERT_TRUE(same_bits(got[i].pixels[p], want.pixels[p])) << i << " " << p;
    EXPECT_EQ(got[i].counters.samples, want.counters.samples);
  }
}

// A fresh film holds exactly the tiles' pixels, the same bits as copying
// each tile in, whatever the thread count.
TEST(TileRenderer, AFreshFilmHoldsExactlyTheTilesPixelsOnAnyThreadCount) {
  const LitLambert l;
  Film copied(20, 14);
  RenderCounters want;
  for (const TileRect& r : make_tiles(20, 14, 8)) {
    const TileResult t = render_tile(*l.scene, *l.camera, settings(3), r);
    copied.put(r, t.pixels);
    want += t.counters;
  }
  for (int threads : {1, 2}) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    Film film(20, 14);
    const RenderCounters got = TileRenderer(*l.scene, *l.camera, settings(3)).render(film, 8);
    for (size_t i = 0; i < film.pixels().size(); ++i) ASSERT_TRUE(same_bits(film.pixels()[i], copied.pixels()[i])) << i;
    EXPECT_EQ(got.samples, want.samples);
    EXPECT_EQ(got.rays(), want.rays());
    EXPECT_EQ(got.bounces[0].arriving, want.bounces[0].arriving);
  }
}

TEST(TileRenderer, AFilmAddsTheSamplesOfLaterRenders) {
  const LitLambert l;
  Film whole(20, 14), parts(20, 14);
  TileRenderer(*l.scene, *l.camera, settings(6)).render(whole, 8);
  RenderSettings first = settings(2), rest = settings(4);
  rest.first_sample = 2;
  TileRenderer(*l.scene, *l.camera, first).render(parts, 5);  // other tiles: the film does not care
  TileRenderer(*l.scene, *l.camera, rest).render(parts, 8);
  for (size_t i = 0; i < whole.pixels().size(); ++i) {
    const PixelStats &a = whole.pixels()[i], &b = parts.pixels()[i];
    ASSERT_EQ(a.count, b.count);
    for (int c = 0; c < 3; ++c) ASSERT_NEAR(a.mean[c], b.mean[c], 1e-12 * (1 + a.mean[c])) << i;
  }
}

TEST(TileRenderer, AnErrorTargetRendersAsRenderTileToError) {
  const LitLambert l;
  const std::vector<TileRect> tiles = make_tiles(20, 14, 8);
  const ErrorTarget target{0.05, 256};
  TileRenderer(*l.scene, *l.camera, settings(1), target).render(tiles, [&](RenderedTile&& t) {
    TileConvergence want;
    const TileResult r = render_tile_to_error(*l.scene, *l.camera, settings(1), tiles[t.index], 0.05, 256, want);
    ASSERT_TRUE(t.convergence.has_value());
    EXPECT_EQ(t.convergence->spp, want.spp);
    EXPECT_EQ(t.convergence->stopped, want.stopped);
    EXPECT_EQ(t.convergence->rel_error, want.rel_error);
    for (size_t p = 0; p < r.pixels.size(); ++p) ASSERT_TRUE(same_bits(t.result.pixels[p], r.pixels[p]));
  });
}

TEST(TileRenderer, ASinksExceptionReachesTheCaller) {
  const LitLambert l;
  EXPECT_THROW(TileRenderer(*l.scene, *l.camera, settings(1)).render(make_tiles(20, 14, 8), [](RenderedTile&& t) {
    if (t.index == 3) throw std::runtime_error("disk full");
  }), std::runtime_error);
}

}  // namespace nefbm
