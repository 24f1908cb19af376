// One reference fitted to rows: the classes, the round trip from known
// parameters through noisy protocol measurements, refusals and warnings.

#include "reference_fit.h"

#include <array>
#include <cmath>

#include <gtest/gtest.h>

#include "support/make_reference.h"
#include "support/measurement_protocol.h"
#include "util/error.h"

namespace nefbm {

namespace {

// The three kinds: a paint with a narrow lobe, a metal with a complex
// index, a rough dielectric with tau and Omega far from the seeds (30, 50).
struct Case {
  const char* name;
  ReferenceParams truth;
  FirstSurface::Form form;
};

std::vector<Case> cases() {
  return {
      {"narrow-lobe paint", test::params(FirstSurface::gaussian(0.05, 0.04), 1.5, 0.0, 0.05, 0.01, 35, 60), FirstSurface::Form::gaussian},
      {"narrow-lobe paint, table f0", test::params(FirstSurface::gaussian(0.05, 0.04), 1.5, 0.0, 0.05, 0.01, 35, 60),
       FirstSurface::Form::table},
      {"metal", test::params(FirstSurface::cauchy(0.9, 0.15), 1.0, 6.6, 0.012, 0.0, 20, 60), FirstSurface::Form::cauchy},
      {"rough dielectric", test::params(FirstSurface::gaussian(0.2, 0.45), 1.6, 0.0, 0.03, 0.02, 8, 15), FirstSurface::Form::gaussian},
  };
}

std::vector<MeasurementRow> rows_of(const std::string& csv) { return parse_measurements(csv, "m.csv").rows; }

double eval(const Reference& r, const SignedGeometry& s) { return r.eval(BrdfGeometry::from_directions(s.wi(), s.wr())).total(); }

}  // namespace

TEST(ReferenceFit, RowsAreClassifiedByTheStatedThresholds) {
  auto cls = [](double ti, double tr, double phi) { return classify_row({Degrees(ti), Degrees(tr), Degrees(phi)}); };
  EXPECT_EQ(cls(27, 33, 0), RowClass::near_zero_bistatic);   // 6 deg bistatic
  EXPECT_EQ(cls(25, 35, 0), RowClass::near_zero_bistatic);   // 10 deg: the limit
  EXPECT_EQ(cls(24.9, 35.1, 0), RowClass::other);
  EXPECT_EQ(cls(40, 45, 180), RowClass::specular);           // 5 deg off the mirror: the limit
  EXPECT_EQ(cls(40, 45.2, 180), RowClass::other);
  EXPECT_EQ(cls(-30, 45, 45), RowClass::other);
  EXPECT_EQ(cls(2, 2, 180), RowClass::near_zero_bistatic);   // both: near-zero-bistatic first
}

TEST(ReferenceFit, RoundTripRecoversTheBrdfOutOfPlane) {
  for (const Case& c : cases()) {
    const Reference truth(c.truth);
    for (unsigned seed : {1u, 2u, 3u}) {
      SCOPED_TRACE(std::string(c.name) + ", seed " + std::to_string(seed));
      const auto geos = test::protocol_geometries();
      const std::vector<MeasurementRow> rows = rows_of(test::protocol_csv(truth, geos, 0.02, seed));
      ReferenceFitOptions o;
      o.form = c.form;
      const ReferenceFit fit = fit_reference(rows, 0.55, o, "m.csv");
      const Reference fitted(fit.params);
      double in_plane = 0;
      for (const MeasurementRow& r : rows) {
        const double d = std::log(eval(fitted, {Degrees(r.theta_i), Degrees(r.theta_r), Degrees(r.phi)}) / r.brdf);
        in_plane += d * d;
      }
      EXPECT_LT(std::sqrt(in_plane / rows.size()), 0.03) << "in-plane residuals at the 2% noise level";
      double sum = 0, worst = 0;
      const auto out = test::out_of_plane_geometries();
      for (const SignedGeometry& s : out) {
        const double rel = eval(fitted, s) / eval(truth, s) - 1.0;
        sum += rel * rel;
        worst = std::max(worst, std::fabs(rel));
      }
      EXPECT_LT(std::sqrt(sum / out.size()), 0.05);
      EXPECT_LT(worst, 0.10);
    }
  }
}

TEST(ReferenceFit, TooFewRowsAreRefusedNamingTheFreeParameters) {
  const Reference truth(cases()[0].truth);
  const std::vector<SignedGeometry> all = test::protocol_geometries();
  const std::vector<SignedGeometry> five(all.begin(), all.begin() + 5);
  ReferenceFitOptions o;
  o.form = FirstSurface::Form::gaussian;
  try {
    fit_reference(rows_of(test::protocol_csv(truth, five, 0.0, 1)), 0.55, o, "m.csv");
    FAIL() << "five rows for eight parameters were accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "m.csv: rows at 0.55 um: 5 rows cannot determine 8 free parameters (B, s, rho_d, rho_v, tau, omega, n, k): "
              "add rows or hold some with --fix");
  }
  o.fixed = {{"n", 1.5}, {"k", 0.0}, {"tau", 35}};
  EXPECT_NO_THROW(fit_reference(rows_of(test::protocol_csv(truth, five, 0.0, 1)), 0.55, o, "m.csv"));
}

TEST(ReferenceFit, FixedParametersAreHeldAndUndeterminedOnesWarned) {
  const Reference truth(cases()[3].truth);
  // Near-zero-bistatic rows only: no specular scan, so nothing sees the
  // Fresnel curve's shape at large beta.
  std::vector<SignedGeometry> nzb;
  for (const SignedGeometry& g : test::protocol_geometries())
    if (classify_row(g) == RowClass::near_zero_bistatic) nzb.push_back(g);
  ReferenceFitOptions o;
  o.form = FirstSurface::Form::gaussian;
  o.fixed = {{"rho_v", 0.02}, {"omega", 15.0}};
  const ReferenceFit fit = fit_reference(rows_of(test::protocol_csv(truth, nzb, 0.02, 4)), 0.55, o, "m.csv");
  EXPECT_EQ(fit.params.rho_v, 0.02);
  EXPECT_EQ(fit.params.omega_deg, 15.0);
  EXPECT_EQ(fit.rows_per_class.at(RowClass::specular), 0);
  bool n_warned = false;
  for (const std::string& w : fit.warnings)
    if (w.rfind("0.55 um: n = ", 0) == 0 || w.rfind("0.55 um: k = ", 0) == 0) {
      n_warned = true;
      EXPECT_NE(w.find("(no specular rows)"), std::string::npos) << w;
      EXPECT_NE(w.find("standard error"), std::string::npos) << w;
    }
  EXPECT_TRUE(n_warned);
  for (const FittedParameter& p : fit.parameters)
    if (p.name == "rho_v" || p.name == "omega") EXPECT_TRUE(p.fixed) << p.name;
    else if (p.name == "B" || p.name == "s") EXPECT_LT(p.stderr_, 0.2 * p.value) << p.name << " is determined by the lobe";
}

}  // namespace nefbm
