#include "render/model_values.h"

#include <gtest/gtest.h>

#include "model/geometry.h"
#include "spectral/channel.h"
#include "support/tabulated.h"

namespace nefbm {

namespace {

Material two_references() {
  return test::material({test::reference(FirstSurface::gaussian(0.3, 0.1), 1.5, 0.0, 0.05, 0.01),
                         Reference(test::params(FirstSurface::cauchy(0.05, 0.3), 1.4, 0.1, 0.2, 0.02, 30, 50, 0.65))});
}

}  // namespace

TEST(ModelValues, NamesParseBack) {
  for (BrdfValues v : {BrdfValues::table, BrdfValues::model}) {
    BrdfValues read = v == BrdfValues::table ? BrdfValues::model : BrdfValues::table;
    ASSERT_TRUE(parse_brdf_values(brdf_values_name(v), read));
    EXPECT_EQ(read, v);
  }
  BrdfValues read = BrdfValues::table;
  EXPECT_FALSE(parse_brdf_values("Model", read));
  EXPECT_FALSE(parse_brdf_values("", read));
}

// Each channel's value is the material's own eq. 11 sum for that channel's
// weights, and a texture scales the Lambertian term only.
TEST(ModelValues, EachChannelIsTheModelsWeightedSum) {
  auto m = std::make_shared<const Material>(two_references());
  std::array<ReferenceWeights, 3> w;
  for (int c = 0; c < 3; ++c) w[c] = m->weights_for(default_channels()[c]);
  const ChannelModel model(m, w);
  const Rgb texture{0.25, 1.0, 0.5};
  for (double ti : {0.0, 30.0, 75.0, 89.0})
    for (double tr : {5.0, 45.0, 88.0})
      for (double phi : {0.0, 90.0, 180.0}) {
        const Vec3 wi = direction(Degrees(ti), Degrees(0.0)), wo = direction(Degrees(tr), Degrees(phi));
        const Rgb f = model.eval(wo, wi, texture), plain = model.eval(wo, wi, {1, 1, 1});
        for (int c = 0; c < 3; ++c) {
          const BrdfTerms t = m->eval(w[c], BrdfGeometry::from_directions(wi, wo));
          EXPECT_NEAR(plain[c], t.total(), 1e-12 * t.total());
          EXPECT_NEAR(f[c], t.first_surface + t.volumetric + texture[c] * t.diffuse, 1e-12 * t.total());
        }
      }
  const Rgb below = model.eval(direction(Degrees(30.0), Degrees(0.0)), {0.0, 0.6, -0.8}, {1, 1, 1});
  EXPECT_EQ(below, (Rgb{0, 0, 0}));
  const Rgb a = model.diffuse_albedo(texture);
  for (int c = 0; c < 3; ++c) {
    const double rho_d = w[c].c[0] * 0.05 + w[c].c[1] * 0.2;
    EXPECT_NEAR(a[c], kPi * texture[c] * rho_d, 1e-12);
  }
}

}  // namespace nefbm
