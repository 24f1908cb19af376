#include "reports/grazing_energy.h"

#include <gtest/gtest.h>

#include "io/material_file.h"
#include "spectral/channel.h"

namespace nefbm {

TEST(GrazingEnergy, PointsAreTheModelsAndTheTablesAlbedos) {
  const Material m =
      load_material_file(std::string(NEFBM_SOURCE_DIR) + "/configs/materials/0901-gloss-paint-on-metal.yaml").material;
  const ReferenceWeights w = m.weights_for(default_channels()[1]);
  const BrdfTable t = std::move(build_tables(m, {w}, {10, 10, 20}).front());
  const std::vector<GrazingPoint> p = grazing_points(m, w, t);
  ASSERT_EQ(p.size(), grazing_angles().size() + 1);
  EXPECT_EQ(p.front().theta, 0.0);
  for (size_t i = 0; i < p.size(); ++i) {
    if (i > 0) EXPECT_EQ(p[i].theta, grazing_angles()[i - 1]);
    const BrdfTerms a = m.albedo(w, Degrees(p[i].theta));
    EXPECT_EQ(p[i].albedo, a.total());
    EXPECT_EQ(p[i].first_surface, a.first_surface);
    EXPECT_EQ(p[i].table, table_albedo(t, p[i].theta));
  }
}

TEST(GrazingEnergy, ASentenceSaysWhatIsGainAndWhatIsTableError) {
  const GrazingPoint normal{0, 0.5, 0.4, 0.5};
  const std::string below = grazing_point_sentence(normal, {85, 0.8, 0.7, 0.88}, "40x40x80");
  EXPECT_NE(below.find("At 85 deg the model's albedo is 0.8, x1.6 its value at normal incidence (first-surface term 0.7)"),
            std::string::npos) << below;
  EXPECT_NE(below.find("the model's own grazing gain"), std::string::npos) << below;
  EXPECT_NE(below.find("the 40x40x80 table's is 0.88, +10.00% off the model: that is table error"), std::string::npos)
      << below;
  EXPECT_EQ(below.find("above 1"), std::string::npos) << below;
  const std::string above = grazing_point_sentence(normal, {89.9, 1.25, 1.2, 1.0}, "40x40x80");
  EXPECT_NE(above.find("above 1 by 0.25"), std::string::npos) << above;
  EXPECT_NE(above.find("-20.00% off the model"), std::string::npos) << above;
}

TEST(GrazingEnergy, TheExplanationCallsTableErrorSmallOnlyWithinTolerance) {
  std::vector<GrazingPoint> p{{0, 0.5, 0.4, 0.5}, {80, 0.6, 0.5, 0.6}, {85, 0.8, 0.7, 0.81}, {89.9, 2.0, 1.9, 2.0}};
  const std::string small = grazing_explanation(p, "G", "40x40x80", 0.05);
  EXPECT_NE(small.find("the model's own G albedo goes from 0.6 to 2 (0.5 at normal incidence)"), std::string::npos) << small;
  EXPECT_NE(small.find("table error, small here"), std::string::npos) << small;
  p[2].table = 0.7;  // -12.5% at 85 deg
  const std::string large = grazing_explanation(p, "G", "40x40x80", 0.05);
  EXPECT_NE(large.find("-12.5%"), std::string::npos) << large;
  EXPECT_NE(large.find("that is table error"), std::string::npos) << large;
  EXPECT_THROW(grazing_explanation({p[0], p[1]}, "G", "40x40x80", 0.05), std::logic_error);
}

}  // namespace nefbm
