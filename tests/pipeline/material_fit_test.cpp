// A whole material fitted: the file's bytes (deterministic, read back by the
// material reader), its source block, eq. 11's DHR constraint and --fix.

#include "material_fit.h"

#include <cmath>

#include <gtest/gtest.h>

#include "io/material_file.h"
#include "model/albedo.h"
#include "support/make_reference.h"
#include "support/measurement_protocol.h"
#include "util/error.h"

namespace nefbm {

namespace {

const Reference kTruth(test::params(FirstSurface::gaussian(0.05, 0.06), 1.5, 0.0, 0.05, 0.01, 30, 50));

MaterialFitOptions options(FirstSurface::Form form = FirstSurface::Form::gaussian) {
  MaterialFitOptions o;
  o.id = "fitted";
  o.name = "Fitted Paint";
  o.category = "paint";
  o.form = form;
  return o;
}

std::string csv(unsigned seed = 1) { return test::protocol_csv(kTruth, test::protocol_geometries(), 0.02, seed); }

std::string fix_refusal(const std::string& text) {
  try {
    parse_fix_option(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(MaterialFit, SameInputGivesTheSameBytesWhereverTheFileLies) {
  const std::string text = csv();
  const MaterialFit a = fit_material(parse_measurements(text, "/one/place/paint.csv"), std::nullopt, options(), "/one/place/paint.csv");
  const MaterialFit b = fit_material(parse_measurements(text, "/another/paint.csv"), std::nullopt, options(), "/another/paint.csv");
  EXPECT_EQ(a.yaml, b.yaml);
  const MaterialFit c = fit_material(parse_measurements(csv(2), "paint.csv"), std::nullopt, options(), "paint.csv");
  EXPECT_NE(a.yaml, c.yaml) << "other measurements, another file";
}

TEST(MaterialFit, TheFileReadsBackAsTheMaterialTheFiguresDescribe) {
  const MeasurementFile m = parse_measurements(csv(), "paint.csv");
  for (FirstSurface::Form form : {FirstSurface::Form::gaussian, FirstSurface::Form::table}) {
    const MaterialFit fit = fit_material(m, std::nullopt, options(form), "paint.csv");
    const LoadedMaterial back = parse_material(fit.yaml, "fitted.yaml");
    EXPECT_TRUE(back.warnings.empty());
    EXPECT_EQ(back.material.id(), "fitted");
    EXPECT_EQ(back.material.references().at(0).params().first_surface.form(), form);
    // The residuals reported are those of the file as read back.
    double sum = 0;
    for (const RowResidual& r : fit.residuals) {
      const SignedGeometry s{Degrees(r.row.theta_i), Degrees(r.row.theta_r), Degrees(r.row.phi)};
      const double model =
          back.material.eval(back.material.weights_at(0.55), BrdfGeometry::from_directions(s.wi(), s.wr())).total();
      EXPECT_EQ(model, r.model);
      sum += std::pow(std::log(model / r.row.brdf), 2);
    }
    EXPECT_NEAR(fit.references.at(0).figures.at("all").rms_log, std::sqrt(sum / m.rows.size()), 1e-12);
    EXPECT_LT(fit.references.at(0).figures.at("all").rms_log, 0.03);
    std::string kept;
    for (const auto& [key, text] : back.material.info().extra) kept += key + "=" + text + "\n";
    EXPECT_NE(kept.find("paint.csv"), std::string::npos) << kept;
    EXPECT_NE(kept.find(m.content_hash), std::string::npos) << kept;
    EXPECT_NE(kept.find("near_zero_bistatic"), std::string::npos) << kept;
  }
}

TEST(MaterialFit, LeftOutRowsAreListed) {
  const MeasurementFile m = parse_measurements(csv() + "0.55,10,20,180,0\n0.55,10,30,180,-0.001\n", "paint.csv");
  const MaterialFit fit = fit_material(m, std::nullopt, options(), "paint.csv");
  ASSERT_EQ(fit.left_out.size(), 2u);
  const int line = fit.left_out[0].line;
  EXPECT_EQ(fit.warnings.at(0), "paint.csv:" + std::to_string(line) + ": brdf 0 <= 0: left out of the log fit");
  EXPECT_NE(fit.yaml.find("left_out: 2"), std::string::npos);
}

TEST(MaterialFit, DhrHoldsEachReferenceAndTensionIsReported) {
  const MeasurementFile m = parse_measurements(csv(), "paint.csv");
  const double a_true = directional_albedo(kTruth, Degrees(8.0)).total();
  // A DHR file that agrees with the rows: held, no tension.
  const DhrFile agree = parse_dhr("wavelength_um,dhr,incidence_deg\n0.4,0.2,8\n0.55," + std::to_string(a_true) + ",8\n0.7,0.3,8\n",
                                  "dhr.csv");
  const MaterialFit fit = fit_material(m, agree, options(), "paint.csv");
  const Material back = parse_material(fit.yaml, "fitted.yaml").material;
  ASSERT_TRUE(back.dhr().has_value());
  EXPECT_EQ(back.dhr_incidence_deg(), 8.0);
  EXPECT_NEAR(back.reference_dhr().at(0) / a_true, 1.0, 0.01);
  EXPECT_LT(std::fabs(std::log(*fit.references.at(0).fit.dhr_free / a_true)), 0.02);
  for (const std::string& w : fit.warnings) EXPECT_EQ(w.find("DHR"), std::string::npos) << w;
  // One 30% above what the rows say: held to it, and the tension said.
  const DhrFile bright = parse_dhr("wavelength_um,dhr,incidence_deg\n0.6," + std::to_string(1.3 * a_true) + ",8\n", "dhr.csv");
  const MaterialFit held = fit_material(m, bright, options(), "paint.csv");
  EXPECT_NEAR(parse_material(held.yaml, "f.yaml").material.reference_dhr().at(0) / (1.3 * a_true), 1.0, 0.01);
  EXPECT_NEAR(std::log(*held.references.at(0).fit.dhr_free / (1.3 * a_true)), std::log(1 / 1.3), 0.02);
  std::string all;
  for (const std::string& w : held.warnings) all += w + "\n";
  EXPECT_NE(all.find("does not cover the reference at 0.55 um"), std::string::npos) << all;
  EXPECT_NE(all.find("the rows alone give a DHR of"), std::string::npos) << all;
  EXPECT_NE(held.yaml.find("tension_log: -0.26"), std::string::npos) << held.yaml;
}

TEST(MaterialFit, FixedParametersAreWrittenAsGiven) {
  MaterialFitOptions o = options();
  o.fixed = parse_fix_option("n=1.52,k=0,tau=25");
  const MaterialFit fit = fit_material(parse_measurements(csv(), "paint.csv"), std::nullopt, o, "paint.csv");
  const LoadedMaterial back = parse_material(fit.yaml, "f.yaml");
  const ReferenceParams& p = back.material.references().at(0).params();
  EXPECT_EQ(p.index.n, 1.52);
  EXPECT_EQ(p.index.k, 0.0);
  EXPECT_EQ(p.tau_deg, 25.0);
  EXPECT_NE(fit.yaml.find("fixed: {k: 0, n: 1.52, tau: 25}"), std::string::npos);
}

TEST(MaterialFit, RangesKeepParametersWithinThem) {
  MaterialFitOptions o = options();
  o.ranges = parse_range_option("tau=40..60,omega=10..12");  // the truth (30, 50) lies outside both
  const MaterialFit fit = fit_material(parse_measurements(csv(), "paint.csv"), std::nullopt, o, "paint.csv");
  const LoadedMaterial back = parse_material(fit.yaml, "f.yaml");
  const ReferenceParams& p = back.material.references().at(0).params();
  EXPECT_GE(p.tau_deg, 40.0);
  EXPECT_LE(p.tau_deg, 60.0);
  EXPECT_GE(p.omega_deg, 10.0);
  EXPECT_LE(p.omega_deg, 12.0);
  EXPECT_NE(fit.yaml.find("ranges: {omega: [10, 12], tau: [40, 60]}"), std::string::npos);
}

TEST(MaterialFit, LeaveOneOutPredictsEachRowFromTheOthers) {
  // Twelve rows of a smooth lobe: every row is predicted from the other
  // eleven about as well as the 2% noise allows.
  std::vector<SignedGeometry> geos;
  for (double ti : {-20.0, -40.0, -60.0})
    for (double phi : {30.0, 70.0, 110.0, 150.0}) geos.push_back({Degrees(ti), Degrees(40), Degrees(phi)});
  const MeasurementFile m = parse_measurements(test::protocol_csv(kTruth, geos, 0.02, 5), "oop.csv");
  MaterialFitOptions o = options();
  o.fixed = parse_fix_option("n=1.5,k=0,tau=30,omega=50");
  const std::vector<double> loo = leave_one_out(m, std::nullopt, o, "oop.csv");
  ASSERT_EQ(loo.size(), 12u);
  double sum = 0;
  for (double d : loo) sum += d * d;
  EXPECT_LT(std::sqrt(sum / 12), 0.06);
  EXPECT_GT(std::sqrt(sum / 12), 0.005) << "a left-out row's own noise is not fitted";
}

TEST(MaterialFit, FixOptionAndIdentityRefusals) {
  EXPECT_EQ(fix_refusal("n=1.5,x=2").rfind("<command line>: --fix: expected NAME=VALUE with NAME one of n, k, rho_d", 0), 0u);
  EXPECT_EQ(fix_refusal("n=-1"), "<command line>: --fix: n must be > 0");
  EXPECT_EQ(fix_refusal("n=1.5,n=1.6"), "<command line>: --fix: n given twice");
  EXPECT_EQ(fix_refusal("tau=abc"), "<command line>: --fix: tau: expected a finite decimal number");
  EXPECT_TRUE(fix_refusal("").empty());
  const auto ranges = parse_range_option("tau=3..40,omega=20..80");
  EXPECT_EQ(ranges.at("tau"), std::make_pair(3.0, 40.0));
  EXPECT_EQ(ranges.at("omega"), std::make_pair(20.0, 80.0));
  for (const char* bad : {"tau=40..3", "tau=3", "tau=a..4", "x=1..2"}) EXPECT_THROW(parse_range_option(bad), InputError) << bad;
  MaterialFitOptions o = options();
  o.category = "paints";
  try {
    fit_material(parse_measurements(csv(), "paint.csv"), std::nullopt, o, "paint.csv");
    FAIL() << "an unknown category was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("<command line>: --category: unknown category 'paints'", 0), 0u) << e.what();
  }
  o = options(FirstSurface::Form::table);
  o.fixed = {{"B", 0.1}};
  EXPECT_THROW(fit_material(parse_measurements(csv(), "paint.csv"), std::nullopt, o, "paint.csv"), InputError);
}

}  // namespace nefbm
