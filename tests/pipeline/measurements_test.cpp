// configs/measurements/: the catalog's metallic-flake paints against the
// paper's own measurements (its Tables 1 and 2, issue 28), as shipped and as
// the measurement files fit back.

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "io/material_file.h"
#include "material_fit.h"
#include "spectral/channel.h"

namespace nefbm {

namespace {

const std::string kRoot = NEFBM_SOURCE_DIR;

struct Paint {
  const char* stem;
  double target_rms;  // the paper's own model's RMS of ln(model / measured)
  FirstSurface::Form form;  // as configs/measurements/fit.sh fits it
};

const Paint kPaints[] = {{"0903-coarse-metallic-flake-paint", 0.087, FirstSurface::Form::gaussian},
                         {"0902-fine-metallic-flake-paint", 0.174, FirstSurface::Form::cauchy}};

Material shipped_paint(const char* stem) {
  return load_material_file(kRoot + "/configs/materials/" + stem + ".yaml").material;
}

// The green BRDF at the protocol's near-zero-bistatic geometry: source and
// receiver in one plane on the same side, 6 deg apart about theta.
double near_zero_bistatic(const Material& m, double theta_deg) {
  const SignedGeometry s{Degrees(theta_deg + 3.0), Degrees(theta_deg - 3.0), Degrees(0.0)};
  return m.eval(m.weights_for(*find_default_channel("G")), BrdfGeometry::from_directions(s.wi(), s.wr())).total();
}

// RMS of ln(material / measured) over the rows at the green channel, and the
// same for the paper's model (the other_model column).
std::pair<double, double> green_rms(const Material& m, const MeasurementFile& f) {
  const ReferenceWeights w = m.weights_for(*find_default_channel("G"));
  double ours = 0, paper = 0;
  for (const MeasurementRow& r : f.rows) {
    const SignedGeometry s{Degrees(r.theta_i), Degrees(r.theta_r), Degrees(r.phi)};
    ours += std::pow(std::log(m.eval(w, BrdfGeometry::from_directions(s.wi(), s.wr())).total() / r.brdf), 2);
    paper += std::pow(std::log(r.other_model / r.brdf), 2);
  }
  return {std::sqrt(ours / f.rows.size()), std::sqrt(paper / f.rows.size())};
}

}  // namespace

TEST(Measurements, ShippedPaintsMatchThePapersTablesAtTheGreenChannel) {
  for (const Paint& p : kPaints) {
    SCOPED_TRACE(p.stem);
    const MeasurementFile f = read_measurements(kRoot + "/configs/measurements/" + p.stem + ".csv");
    ASSERT_EQ(f.rows.size(), 9u);
    const Material m = shipped_paint(p.stem);
    const auto [ours, paper] = green_rms(m, f);
    EXPECT_NEAR(paper, p.target_rms, 0.0005) << "the table's own model column";
    EXPECT_LE(ours, p.target_rms);
    // Physically plausible: albedo at most 1 at normal incidence in every channel.
    for (const Channel& c : default_channels()) EXPECT_LE(m.albedo(m.weights_for(c), Degrees(0)).total(), 1.0) << c.name;
  }
}

// The paper: the two paints' near-zero-bistatic curves cross at about 18 deg
// (the coarse one above below it). Held: one crossing, within 3 deg of that.
TEST(Measurements, NearZeroBistaticCurvesCrossOnceNearEighteenDegrees) {
  const Material coarse = shipped_paint(kPaints[0].stem), fine = shipped_paint(kPaints[1].stem);
  std::vector<double> crossings;
  double before = near_zero_bistatic(coarse, 3.0) - near_zero_bistatic(fine, 3.0);
  EXPECT_GT(before, 0.0) << "the coarse paint is the brighter near retroreflection";
  for (double theta = 3.5; theta <= 80.0; theta += 0.5) {
    const double d = near_zero_bistatic(coarse, theta) - near_zero_bistatic(fine, theta);
    if ((d > 0.0) != (before > 0.0)) crossings.push_back(theta);
    before = d;
  }
  ASSERT_EQ(crossings.size(), 1u);
  EXPECT_NEAR(crossings[0], 18.0, 3.0);
}

TEST(Measurements, MeasurementFilesFitBackToTheShippedPaints) {
  for (const Paint& p : kPaints) {
    SCOPED_TRACE(p.stem);
    const std::string base = kRoot + "/configs/measurements/" + p.stem;
    const MeasurementFile f = read_measurements(base + ".csv");
    MaterialFitOptions o;
    o.id = "refit";
    o.name = p.stem;
    o.category = "paint";
    o.form = p.form;
    o.fixed = parse_fix_option("n=1.5,k=0");
    o.ranges = parse_range_option("tau=3..40,omega=20..80");
    const MaterialFit fit = fit_material(f, read_dhr(base + "-dhr.csv"), o, base + ".csv");
    const Material refit = parse_material(fit.yaml, "refit.yaml").material;
    EXPECT_LE(green_rms(refit, f).first, p.target_rms);
    const ReferenceParams& a = refit.references().at(0).params();
    const Material shipped = shipped_paint(p.stem);
    const ReferenceParams& b = shipped.references().at(0).params();
    EXPECT_EQ(a.first_surface.b(), b.first_surface.b()) << "configs/measurements/fit.sh was not rerun";
    EXPECT_EQ(a.first_surface.s(), b.first_surface.s());
    EXPECT_EQ(a.rho_d, b.rho_d);
    EXPECT_EQ(a.tau_deg, b.tau_deg);
    EXPECT_GE(a.tau_deg, 3.0);
    EXPECT_LE(a.tau_deg, 40.0);
    EXPECT_GE(a.omega_deg, 20.0);
    EXPECT_LE(a.omega_deg, 80.0);
    EXPECT_LT(std::fabs(std::log(refit.reference_dhr().at(0) / shipped.reference_dhr().at(0))), 1e-4);
  }
}

}  // namespace nefbm
