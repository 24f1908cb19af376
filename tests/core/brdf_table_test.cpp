#include "tables/brdf_table.h"

#include <tuple>

#include <gtest/gtest.h>

#include "io/material_file.h"
#include "spectral/channel.h"
#include "support/tabulated.h"
#include "tables/table_error.h"

namespace nefbm {

TEST(BrdfTable, GridPointsAreModelValuesAtCellCentresAndAzimuthNodes) {
  const Material m = test::one_reference(FirstSurface::cauchy(0.05, 0.35));
  const Resolution res{6, 5, 8};
  const BrdfTable t = test::tabulate(m, res);
  // The azimuth nodes: both ends, closer together toward 180 deg.
  EXPECT_EQ(BrdfTable::phi_node_deg(0, 8), 0.0);
  EXPECT_EQ(BrdfTable::phi_node_deg(7, 8), 180.0);
  EXPECT_EQ(BrdfTable::phi_node_deg(0, 1), 90.0);
  for (int k = 1; k + 1 < 8; ++k)
    EXPECT_LT(BrdfTable::phi_node_deg(k + 1, 8) - BrdfTable::phi_node_deg(k, 8),
              BrdfTable::phi_node_deg(k, 8) - BrdfTable::phi_node_deg(k - 1, 8));
  for (int i = 0; i < res.m; ++i)
    for (int j = 0; j < res.n; ++j)
      for (int k = 0; k < res.r; ++k) {
        const double phi = BrdfTable::phi_node_deg(k, res.r);
        const SignedGeometry sg{Degrees((j + 0.5) * 18.0), Degrees((i + 0.5) * 15.0), Degrees(phi)};
        const double want = m.eval(m.weights_at(0.55), BrdfGeometry::from_directions(sg.wi(), sg.wr())).total();
        ASSERT_NEAR(t.value(i, j, k), want, 1e-15 * want);
        // Lookup at a grid point returns its value.
        ASSERT_NEAR(t.lookup(BrdfTable::coords((i + 0.5) * 15.0, (j + 0.5) * 18.0, phi, res)), want, 1e-13 * want);
      }
}

TEST(BrdfTable, ThetaCoordinateIsLinearButForItsBendNearThePoleAndSecantNearGrazing) {
  for (int n : {1, 4, 40, 80}) {
    const double d = 90.0 / n;
    for (int j = 0; j < n; ++j) EXPECT_NEAR(BrdfTable::theta_coord((j + 0.5) * d, n), j, 1e-12) << n << " " << j;
    double prev = BrdfTable::theta_coord(0.0, n);
    EXPECT_EQ(prev, -0.5);
    for (double t = 0.01; t <= 90.0; t += 0.01) {
      const double c = BrdfTable::theta_coord(t, n);
      EXPECT_GT(c, prev) << n << " " << t;  // increasing, and continuous:
      // (the secant's slope reaches 2.5 times the linear one at the top of
      // the last interval of 40 cells)
      EXPECT_LT(c - prev, 3.0 * 0.01 / d) << n << " " << t;
      // Linear once the lower centre lies at or beyond the bend's end, and
      // linear in sec(theta) between two centres beyond kSecantFromDeg.
      const int j = static_cast<int>(std::floor(t / d - 0.5));
      const double lower = (j + 0.5) * d;
      if (lower >= BrdfTable::kSecantFromDeg && j + 1 < n) {
        const double sec = 1.0 / std::cos(t * kRadPerDeg), sec0 = 1.0 / std::cos(lower * kRadPerDeg),
                     sec1 = 1.0 / std::cos((lower + d) * kRadPerDeg);
        EXPECT_NEAR(c, j + (sec - sec0) / (sec1 - sec0), 1e-9) << n << " " << t;
      } else if (lower >= BrdfTable::kPoleBendEndDeg) {
        EXPECT_NEAR(c, t / d - 0.5, 1e-12) << n << " " << t;
      }
      prev = c;
    }
  }
  // The bend: halfway between centres 0 and 1 of 40 the coordinate is 0.625
  // (s + s (1 - s) / 2 at s = 1/2), not 0.5.
  EXPECT_NEAR(BrdfTable::theta_coord(2.25, 40), 0.625, 1e-12);
}

TEST(BrdfTable, DiffuseSplitIsTheRowMinimum) {
  const Material m = test::one_reference(FirstSurface::gaussian(0.2, 0.1));
  const BrdfTable t = test::tabulate(m, {8, 8, 16});
  for (int i = 0; i < 8; ++i) {
    double lo = 1e300;
    for (int j = 0; j < 8; ++j)
      for (int k = 0; k < 16; ++k) {
        lo = std::min(lo, t.value(i, j, k));
        EXPECT_GE(t.residual(i, j, k), 0.0);
      }
    EXPECT_EQ(t.rho_d(i), lo);
  }
}

TEST(BrdfTable, LookupIsTrilinearAndClamped) {
  // A table whose values are a linear function of the grid indices is
  // reproduced exactly between grid points, and held beyond the outer ones.
  const Resolution res{4, 5, 6};
  std::vector<double> v(res.cells());
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 5; ++j)
      for (int k = 0; k < 6; ++k) v[(i * 5 + j) * 6 + k] = 1.0 + i + 2.0 * j + 3.0 * k;
  const BrdfTable t(res, v);
  EXPECT_NEAR(t.lookup({1.25, 2.5, 3.75}), 1.0 + 1.25 + 5.0 + 11.25, 1e-12);
  EXPECT_NEAR(t.lookup({-3.0, 0.0, 0.0}), 1.0, 1e-12);            // clamped below
  EXPECT_NEAR(t.lookup({9.0, 9.0, 9.0}), 1.0 + 3 + 8 + 15, 1e-12);  // clamped above
  // From directions: theta_r, theta_i, |dphi| and the sign of dphi.
  const Vec3 wr = direction(Degrees(33.75), Degrees(10.0)), wi = direction(Degrees(45.0), Degrees(10.0 + 75.0));
  const Vec3 wi_neg = direction(Degrees(45.0), Degrees(10.0 - 75.0));
  const TableCoords c = BrdfTable::coords(wr, wi, res);
  EXPECT_NEAR(c.row, 33.75 / 22.5 - 0.5, 1e-12);
  EXPECT_NEAR(c.column, 45.0 / 18.0 - 0.5, 1e-12);
  EXPECT_NEAR(c.azimuth, (1.0 - std::sqrt(1.0 - 75.0 / 180.0)) * 5, 1e-12);
  EXPECT_NEAR(t.lookup(c), t.lookup(BrdfTable::coords(wr, wi_neg, res)), 1e-12);
}

TEST(BrdfTable, OneBuildServesEveryChannel) {
  // Shared evaluations give the same tables as separate builds.
  const Material m = test::material({Reference(test::params(FirstSurface::cauchy(0.05, 0.35), 1.5, 0, 0.05, 0.01, 20, 40, 0.45)),
                                     Reference(test::params(FirstSurface::gaussian(0.2, 0.1), 1.6, 0, 0.1, 0.02, 10, 30, 0.65))});
  std::vector<ReferenceWeights> w;
  for (const Channel& c : default_channels()) w.push_back(m.weights_for(c));
  const Resolution res{5, 5, 10};
  const auto together = build_tables(m, w, res);
  for (size_t c = 0; c < 3; ++c) {
    const auto alone = build_tables(m, {w[c]}, res);
    EXPECT_EQ(together[c].values(), alone.front().values());
  }
}

// From 20 cells on the error sits near a floor (at 60 deg -1.08e-3 at 20
// cells, -1.29e-3 at 40, -0.83e-3 at 80; with the secant from 85 deg instead
// of 80 it changed sign there, +2.5e-3 and -7.7e-4), so its size need not
// fall at every doubling; over the whole range it must, and every finer
// table must be well inside the coarsest's error.
TEST(BrdfTable, TabulatedAlbedoConvergesToTheModel) {
  const Material m = test::one_reference(FirstSurface::cauchy(0.05, 0.35));
  const ReferenceWeights w = m.weights_at(0.55);
  for (double theta : {0.0, 30.0, 60.0}) {
    const double model = m.albedo(w, Degrees(theta)).total();
    std::vector<double> err;
    for (int s : {10, 20, 40, 80}) {
      const BrdfTable t = test::tabulate(m, {s, s, 2 * s});
      err.push_back(std::fabs(table_albedo(t, theta) - model) / model);
    }
    for (size_t k = 1; k < err.size(); ++k) EXPECT_LT(err[k], 0.5 * err[0]) << "theta " << theta << " step " << k;
    EXPECT_LT(err.back(), 0.25 * err[0]) << theta;
    EXPECT_LT(err.back(), 2e-3) << theta;
  }
}

// A glossy paint's lobe keeps its energy toward grazing at 40x40x80, where
// its peak lies on the forward plane |dphi| = 180 deg and is far narrower in
// |dphi| than in theta (0901 was -31% at 80 deg and -40% at 85 when the
// azimuth's last sample was a cell centre half a cell short of 180).
TEST(BrdfTable, AGlossyLobeKeepsItsEnergyTowardGrazing) {
  const Material m =
      load_material_file(std::string(NEFBM_SOURCE_DIR) + "/configs/materials/0901-gloss-paint-on-metal.yaml").material;
  const ReferenceWeights w = m.weights_for(default_channels()[1]);
  const BrdfTable t = std::move(build_tables(m, {w}, {40, 40, 80}).front());
  for (const auto& [theta, tolerance] : {std::pair{0.0, 0.01}, {30.0, 0.01}, {60.0, 0.01}, {70.0, 0.01}, {80.0, 0.03},
                                         {85.0, 0.05}}) {
    const double model = m.albedo(w, Degrees(theta)).total();
    EXPECT_LT(std::fabs(table_albedo(t, theta) / model - 1.0), tolerance) << theta << " deg";
  }
}

// A metal's and an enamel's lobes at normal incidence wrap around the pole,
// where linear interpolation in theta_i against the measure sin theta_i
// over-counts the lobe's tails by about h^2 / (12 sigma^2) of its albedo
// (0804 was +2.35% and 0905 +1.03% at 0 deg at 40x40x80, 0804 +1.16% at
// 5 deg): the theta coordinate's bend near the pole holds them within 1%,
// and every other angle where it was.
TEST(BrdfTable, LobesAtNormalIncidenceKeepTheirEnergy) {
  for (const char* file : {"0804-rolled-copper-sheet.yaml", "0905-semi-gloss-red-enamel.yaml"}) {
    const Material m = load_material_file(std::string(NEFBM_SOURCE_DIR) + "/configs/materials/" + file).material;
    const ReferenceWeights w = m.weights_for(default_channels()[1]);
    const BrdfTable t = std::move(build_tables(m, {w}, {40, 40, 80}).front());
    for (const auto& [theta, tolerance] : {std::pair{0.0, 0.01}, {5.0, 0.01}, {10.0, 0.01}, {20.0, 0.01}, {30.0, 0.01},
                                           {60.0, 0.01}, {80.0, 0.03}, {85.0, 0.05}}) {
      const double model = m.albedo(w, Degrees(theta)).total();
      EXPECT_LT(std::fabs(table_albedo(t, theta) / model - 1.0), tolerance) << file << " at " << theta << " deg";
    }
  }
}

// Near grazing the model grows like 1 / cos theta; linear interpolation in
// theta overshot it (0221 +22.9% at 88 deg at 40x40x80, 0902 +5.05% at
// 80x80x160), the secant coordinate follows it.
TEST(BrdfTable, GrazingRowsFollowTheModelsGrowth) {
  for (const char* file : {"0221-red-dirt.yaml", "0902-fine-metallic-flake-paint.yaml", "0901-gloss-paint-on-metal.yaml"}) {
    const Material m = load_material_file(std::string(NEFBM_SOURCE_DIR) + "/configs/materials/" + file).material;
    const ReferenceWeights w = m.weights_for(default_channels()[1]);
    for (const auto& [res, at85, at88] : {std::tuple{Resolution{40, 40, 80}, 0.05, 0.05}, {Resolution{80, 80, 160}, 0.02, 0.05}}) {
      const BrdfTable t = std::move(build_tables(m, {w}, res).front());
      for (const auto& [theta, tolerance] : {std::pair{85.0, at85}, {88.0, at88}}) {
        const double model = m.albedo(w, Degrees(theta)).total();
        EXPECT_LT(std::fabs(table_albedo(t, theta) / model - 1.0), tolerance) << file << " " << res.m << " at " << theta << " deg";
      }
    }
  }
}

// Broad materials, whose lookup error is mostly the theta axes' toward
// grazing (the 1 / cos growth the secant coordinate follows from 80 deg):
// l2_rel_85 (G, 40x40x80) below its value in the tree before the |dphi|
// nodes, the bend and the secant (a uniform azimuth of cell centres, linear
// in theta everywhere), which the secant from 85 deg alone did not reach
// (1101 0.00673, 0301 0.01763, 0602 0.01898, 0902 0.02123).
TEST(BrdfTable, BroadLobesLookupErrorIsBelowTheUniformGrids) {
  for (const auto& [file, before] : {std::pair{"1101-bare-construction-lumber.yaml", 0.00623},
                                     {"0301-green-camouflage-paint.yaml", 0.01637},
                                     {"0602-olive-drab-nylon-fabric.yaml", 0.01766},
                                     {"0902-fine-metallic-flake-paint.yaml", 0.02014}}) {
    const Material m = load_material_file(std::string(NEFBM_SOURCE_DIR) + "/configs/materials/" + file).material;
    const ReferenceWeights w = m.weights_for(default_channels()[1]);
    const TableError e = measure_table_error(m, w, build_tables(m, {w}, {40, 40, 80}).front());
    EXPECT_LT(e.l2_rel_85, before) << file;
  }
}

TEST(BrdfTable, TableErrorShrinksWithResolution) {
  const Material m = test::one_reference(FirstSurface::cauchy(0.05, 0.35));
  const ReferenceWeights w = m.weights_at(0.55);
  const TableError coarse = measure_table_error(m, w, test::tabulate(m, {10, 10, 20}));
  const TableError fine = measure_table_error(m, w, test::tabulate(m, {40, 40, 80}));
  EXPECT_LT(fine.l2_rel_85, coarse.l2_rel_85);
  EXPECT_LT(fine.max_rel_85, coarse.max_rel_85);
  EXPECT_LT(fine.l2_rel_85, 0.02);
  EXPECT_TRUE(std::isfinite(fine.l2_rel) && std::isfinite(fine.max_rel));
  EXPECT_GT(fine.points, 19000);
}

TEST(BrdfTable, StiffMaterialsStayFinite) {
  const std::vector<Material> stiff{
      test::one_reference(FirstSurface::gaussian(0.5, 0.005)),
      test::one_reference(FirstSurface::cauchy(0.5, 0.005)),
      test::one_reference(FirstSurface::cauchy(0.1, 0.3), 0.0, 40.0),
      test::one_reference(FirstSurface::table({{0, 50.0}, {1, 5.0}, {3, 0.05}, {10, 0.005}})),
  };
  for (const Material& m : stiff) {
    const BrdfTable t = test::tabulate(m, {10, 10, 20});
    for (double v : t.values()) {
      ASSERT_TRUE(std::isfinite(v));
      ASSERT_NE(std::fpclassify(v), FP_SUBNORMAL);
    }
    EXPECT_TRUE(std::isfinite(table_albedo(t, 45.0)));
  }
}

}  // namespace nefbm
