// configs/measurements/: the catalog's metallic-flake paints against the
// paper's own measurements (its Tables 1 and 2, issue 28), as shipped and as
// the measurement files fit back.

#include <cmath>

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
};

const Paint kPaints[] = {{"0903-coarse-metallic-flake-paint", 0.087}, {"0902-fine-metallic-flake-paint", 0.174}};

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
    const Material m = load_material_file(kRoot + "/configs/materials/" + p.stem + ".yaml").material;
    const auto [ours, paper] = green_rms(m, f);
    EXPECT_NEAR(paper, p.target_rms, 0.0005) << "the table's own model column";
    EXPECT_LE(ours, p.target_rms);
    // Physically plausible: albedo at most 1 at normal incidence in every channel.
    for (const Channel& c : default_channels()) EXPECT_LE(m.albedo(m.weights_for(c), Degrees(0)).total(), 1.0) << c.name;
  }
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
    o.form = FirstSurface::Form::gaussian;
    o.fixed = parse_fix_option("n=1.5,k=0");
    o.ranges = parse_range_option("tau=3..40,omega=20..80");
    const MaterialFit fit = fit_material(f, read_dhr(base + "-dhr.csv"), o, base + ".csv");
    const Material refit = parse_material(fit.yaml, "refit.yaml").material;
    EXPECT_LE(green_rms(refit, f).first, p.target_rms);
    const ReferenceParams& a = refit.references().at(0).params();
    const Material shipped = load_material_file(kRoot + "/configs/materials/" + p.stem + ".yaml").material;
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
