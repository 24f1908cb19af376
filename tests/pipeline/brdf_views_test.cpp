#include "reports/brdf_views.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include "image/png_file.h"
#include "io/material_file.h"
#include "support/make_reference.h"
#include "support/temp_files.h"
#include "tables/brdf_table.h"

namespace nefbm {

namespace {

Material catalog_material(const std::string& file) {
  return load_material_file(std::string(NEFBM_SOURCE_DIR) + "/configs/materials/" + file).material;
}

// A very narrow lobe: Beckmann slopes with s = 0.003 (about 0.2 deg).
Material stiff_material() {
  return test::material({test::reference(FirstSurface::gaussian(0.5, 0.003), 1.5, 0.0, 0.02, 0.002, 20, 40)});
}

const Channel& green() { return *find_default_channel("G"); }

// The signed theta_r of the curve's largest total BRDF.
double peak_angle(const InPlaneCurve& c) {
  size_t best = 0;
  for (size_t i = 1; i < c.model.size(); ++i)
    if (c.model[i].total() > c.model[best].total()) best = i;
  return c.theta_r_deg[best];
}

void expect_views_written(const std::string& dir, const std::vector<BrdfFigure>& figures) {
  ASSERT_EQ(figures.size(), 3u);
  for (const BrdfFigure& f : figures) {
    const std::string path = dir + "/" + f.file;
    ASSERT_TRUE(std::filesystem::exists(path)) << path;
    EXPECT_NE(f.caption.find("1/sr"), std::string::npos) << f.caption;
    EXPECT_NE(f.caption.find("deg"), std::string::npos) << f.caption;
    if (f.file.ends_with(".svg")) {
      std::string text = test::read_bytes(path);
      std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return std::tolower(c); });
      EXPECT_EQ(text.find("nan"), std::string::npos) << path;
      EXPECT_EQ(text.find("inf"), std::string::npos) << path;
      EXPECT_NE(text.find("<path"), std::string::npos) << path;
    } else {
      const Image img = read_png(path, false);
      EXPECT_GT(img.width, 321);
      EXPECT_GT(img.height, 321);
    }
  }
}

}  // namespace

TEST(BrdfViews, AnglesSpanTheOpenPlaneAndHoldTheSpecularPair) {
  const std::vector<double> a = in_plane_angles(30, 0.1);
  EXPECT_EQ(a.front(), -89.9);
  EXPECT_EQ(a.back(), 89.9);
  EXPECT_TRUE(std::is_sorted(a.begin(), a.end()));
  EXPECT_TRUE(std::binary_search(a.begin(), a.end(), 30.0));
  EXPECT_TRUE(std::binary_search(a.begin(), a.end(), -30.0));
  const std::vector<double> b = in_plane_angles(12.34, 1.0);
  EXPECT_EQ(b.size(), 2u * 89 + 1 + 2);
  EXPECT_TRUE(std::binary_search(b.begin(), b.end(), 12.34));
  EXPECT_TRUE(std::binary_search(b.begin(), b.end(), -12.34));
}

TEST(BrdfViews, PositiveThetaRIsTheForwardSide) {
  const Material m = catalog_material("0221-red-dirt.yaml");
  const ReferenceWeights w = m.weights_for(green());
  const InPlaneCurve c = in_plane_curve(m, w, 30, {-30.0, 30.0}, nullptr);
  const Vec3 wi = direction(Degrees(30), Degrees(0));
  const double retro = m.eval(w, BrdfGeometry::from_directions(wi, wi)).total();
  const double mirror = m.eval(w, BrdfGeometry::from_directions(wi, direction(Degrees(30), Degrees(180)))).total();
  EXPECT_DOUBLE_EQ(c.model[0].total(), retro);
  EXPECT_DOUBLE_EQ(c.model[1].total(), mirror);
  EXPECT_NE(retro, mirror);
  EXPECT_TRUE(c.table.empty());
}

// Up to 60 deg the peak is the mirror direction itself. Nearer grazing the
// model's 1/cos theta_r and Fresnel factors move it a little past the mirror
// (the off-specular peak: 0901 peaks at 75.5 and 85.5 deg), well inside the
// lobe, whose f0 halves by theta_N = 1 deg (theta_r = theta_i + 2 deg).
TEST(BrdfViews, GlossyPeakLiesAtTheMirrorDirection) {
  for (const Material& m : {catalog_material("0901-gloss-paint-on-metal.yaml"), stiff_material()}) {
    const ReferenceWeights w = m.weights_for(green());
    for (double ti : kViewIncidences) {
      const InPlaneCurve c = in_plane_curve(m, w, ti, in_plane_angles(ti, 0.1), nullptr);
      if (ti <= 60) {
        EXPECT_EQ(peak_angle(c), ti) << m.info().name << " theta_i " << ti;
      } else {
        EXPECT_GE(peak_angle(c), ti) << m.info().name << " theta_i " << ti;
        EXPECT_LE(peak_angle(c), ti + 1.0) << m.info().name << " theta_i " << ti;
      }
      // Far from the lobe only the diffuse and volumetric terms remain.
      const size_t back = std::lower_bound(c.theta_r_deg.begin(), c.theta_r_deg.end(), -45.0) - c.theta_r_deg.begin();
      EXPECT_LT(c.model[back].first_surface, c.model[back].diffuse) << m.info().name << " theta_i " << ti;
    }
  }
}

TEST(BrdfViews, TableLookupsFollowTheModelAwayFromTheLobe) {
  const Material m = catalog_material("0221-red-dirt.yaml");
  const ReferenceWeights w = m.weights_for(green());
  const BrdfTable table = std::move(build_tables(m, {w}, {30, 30, 60}).front());
  const InPlaneCurve c = in_plane_curve(m, w, 40, in_plane_angles(40, 1.0), &table);
  ASSERT_EQ(c.table.size(), c.theta_r_deg.size());
  for (size_t i = 0; i < c.table.size(); ++i) {
    ASSERT_TRUE(std::isfinite(c.table[i]) && c.table[i] > 0) << c.theta_r_deg[i];
    if (std::fabs(c.theta_r_deg[i]) < 70 && std::fabs(c.theta_r_deg[i] + 40) > 5) {
      EXPECT_NEAR(c.table[i], c.model[i].total(), 0.1 * c.model[i].total()) << c.theta_r_deg[i];
    }
  }
}

TEST(BrdfViews, HemisphereIsADiscWithTheLobeAtTheMirrorSide) {
  const Material m = catalog_material("0901-gloss-paint-on-metal.yaml");
  const ReferenceWeights w = m.weights_for(green());
  const int n = 101;
  const std::vector<double> v = hemisphere_brdf(m, w, 60, n);
  ASSERT_EQ(v.size(), static_cast<size_t>(n * n));
  EXPECT_TRUE(std::isnan(v[0]));  // a corner lies outside the disc
  size_t best = n * (n / 2) + n / 2;
  for (size_t i = 0; i < v.size(); ++i) {
    const double x = 2.0 * (i % n + 0.5) / n - 1, y = 1 - 2.0 * (i / n + 0.5) / n;
    if (std::hypot(x, y) <= 1.0) {
      ASSERT_TRUE(std::isfinite(v[i]) && v[i] > 0) << i;
    }
    if (std::isfinite(v[i]) && v[i] > v[best]) best = i;
  }
  // The mirror direction of theta_i = 60 deg: right of centre at radius sqrt(2) sin(30 deg).
  const double expect_col = (1 + std::sqrt(2.0) * 0.5) / 2 * n;
  EXPECT_NEAR(static_cast<double>(best % n) + 0.5, expect_col, 1.5);
  EXPECT_NEAR(static_cast<double>(best / n) + 0.5, n / 2.0, 1.5);
  // The centre cell sees the normal: the model at theta_r = 0.
  const Vec3 wi = direction(Degrees(60), Degrees(0));
  const double normal = m.eval(w, BrdfGeometry::from_directions(wi, direction(Degrees(0), Degrees(0)))).total();
  EXPECT_NEAR(v[n * (n / 2) + n / 2], normal, 1e-9 * normal);
}

TEST(BrdfViews, WritesTheFiguresForCatalogMaterials) {
  test::TempDir dir("brdf_views");
  for (const char* file : {"0901-gloss-paint-on-metal.yaml", "0221-red-dirt.yaml"}) {
    const Material m = catalog_material(file);
    const BrdfTable table = std::move(build_tables(m, {m.weights_for(green())}, {12, 12, 24}).front());
    const std::vector<BrdfFigure> figures = write_brdf_views(dir.path, m, m.id(), green(), &table);
    expect_views_written(dir.path, figures);
    EXPECT_EQ(figures[0].file, "brdf_" + m.id() + "_G_in_plane.svg");
    EXPECT_EQ(figures[1].file, "brdf_" + m.id() + "_G_lobes.svg");
    EXPECT_EQ(figures[2].file, "brdf_" + m.id() + "_G_hemisphere_60.png");
    EXPECT_NE(figures[0].caption.find("12x12x24"), std::string::npos);
    EXPECT_NE(test::read_bytes(dir.path + "/" + figures[0].file).find("table lookup 12x12x24"), std::string::npos);
  }
}

TEST(BrdfViews, WritesTheFiguresForAStiffLobeWithoutATable) {
  test::TempDir dir("brdf_views");
  const std::vector<BrdfFigure> figures = write_brdf_views(dir.path, stiff_material(), "t/1", green(), nullptr);
  expect_views_written(dir.path, figures);
  EXPECT_EQ(figures[0].file, "brdf_t_1_G_in_plane.svg");  // no folder made of the id
  EXPECT_EQ(figures[0].caption.find("table"), std::string::npos);
}

}  // namespace nefbm
