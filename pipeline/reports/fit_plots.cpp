#include "reports/fit_plots.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "reports/xy_plot.h"
#include "util/number_text.h"

namespace nefbm {

namespace {

// The curve keeps off the horizon, where the model is 0 (no point on a log axis).
constexpr double kMaxCurveDeg = 89.9;

double model_at(const Material& m, const ReferenceWeights& w, const SignedGeometry& sg) {
  return m.eval(w, BrdfGeometry::from_directions(sg.wi(), sg.wr())).total();
}

// The model along an in-plane scan of the receiver from `lo` to `hi` (signed
// theta_r, deg) with the source at `source`: 400 steps, plus the mirror, the
// retroreflection and the measured angles `at`, so that a narrow lobe's peak
// is drawn and the curve passes through the model's value at each row.
Series scan_curve(const Material& m, const ReferenceWeights& w, double source, double lo, double hi,
                  const std::vector<double>& at) {
  if (hi - lo < 2.0) lo -= 1.0, hi += 1.0;  // a scan of one or two close rows still gets a line
  lo = std::max(lo, -kMaxCurveDeg), hi = std::min(hi, kMaxCurveDeg);
  std::vector<double> x = at;
  for (int i = 0; i <= 400; ++i) x.push_back(lo + (hi - lo) * i / 400.0);
  for (double special : {source, -source})
    if (special > lo && special < hi) x.push_back(special);
  std::sort(x.begin(), x.end());
  x.erase(std::unique(x.begin(), x.end()), x.end());
  Series s;
  for (double t : x) {
    s.x.push_back(t);
    s.y.push_back(model_at(m, w, {Degrees(source), Degrees(std::fabs(t)), Degrees(t >= 0 ? 180.0 : 0.0)}));
  }
  return s;
}

// The in-plane rows of one class at one wavelength, grouped by source angle.
struct Scan {
  std::vector<double> receiver, brdf;
};
std::map<double, Scan> in_plane_scans(const std::vector<RowResidual>& rows, double lambda_um, RowClass cls) {
  std::map<double, Scan> scans;
  for (const RowResidual& r : rows) {
    if (r.row.wavelength_um != lambda_um || r.cls != cls) continue;
    const auto a = in_plane_angles(r.row);
    if (!a) continue;
    scans[a->source_deg].receiver.push_back(a->receiver_deg);
    scans[a->source_deg].brdf.push_back(r.row.brdf);
  }
  return scans;
}

Plot log_brdf_plot(std::string title, std::string x_label) {
  Plot p;
  p.title = std::move(title);
  p.x.label = std::move(x_label);
  p.y.label = "BRDF (1/sr)";
  p.y.scale = Scale::log10;
  return p;
}

const char* kSignedThetaR = "theta_r (deg), + on the specular side";

}  // namespace

std::optional<InPlaneAngles> in_plane_angles(const MeasurementRow& r) {
  // Section 1's signs: a negative theta_i puts the source at azimuth 180, a
  // negative theta_r turns the receiver's azimuth by 180.
  const double source_azimuth = r.theta_i < 0 ? 180.0 : 0.0;
  const double receiver_azimuth = r.phi + (r.theta_r < 0 ? 180.0 : 0.0);
  const double dphi = std::remainder(receiver_azimuth - source_azimuth, 360.0);
  if (std::fabs(std::remainder(dphi, 180.0)) > 1e-9) return std::nullopt;
  const bool specular_side = std::fabs(dphi) > 90.0;
  return InPlaneAngles{std::fabs(r.theta_i), specular_side ? std::fabs(r.theta_r) : -std::fabs(r.theta_r)};
}

std::optional<std::string> write_near_zero_bistatic_plot(const std::string& dir, const Material& m,
                                                         const std::vector<RowResidual>& rows, double lambda_um) {
  Series measured;
  measured.name = "measured, near-zero-bistatic";
  measured.marks = Marks::points;
  std::vector<double> bistatic;
  for (const RowResidual& r : rows) {
    if (r.row.wavelength_um != lambda_um || r.cls != RowClass::near_zero_bistatic) continue;
    const SignedGeometry sg{Degrees(r.row.theta_i), Degrees(r.row.theta_r), Degrees(r.row.phi)};
    const BrdfGeometry g = BrdfGeometry::from_directions(sg.wi(), sg.wr());
    measured.x.push_back(g.theta_n_deg);
    measured.y.push_back(r.row.brdf);
    bistatic.push_back(2.0 * g.beta_deg);
  }
  if (bistatic.empty()) return std::nullopt;
  std::sort(bistatic.begin(), bistatic.end());
  const double b = bistatic[bistatic.size() / 2];
  Series model;
  model.name = "model at a bistatic angle of " + shortest_text(std::round(b * 100) / 100) + " deg";
  const ReferenceWeights w = m.weights_at(lambda_um);
  for (double t = 0.0; t <= 85.0; t += 0.25) {
    if (t + b / 2 >= 90.0) break;
    model.x.push_back(t);
    model.y.push_back(model_at(m, w, {Degrees(t - b / 2), Degrees(t + b / 2), Degrees(0.0)}));
  }
  Plot p = log_brdf_plot("near-zero-bistatic scan at " + shortest_text(lambda_um) + " um", "theta_N (deg)");
  p.series = {model, measured};
  const std::string name = "near_zero_bistatic_" + shortest_text(lambda_um) + "um.svg";
  write_svg_plot(dir + "/" + name, p);
  return name;
}

std::optional<std::string> write_specular_plot(const std::string& dir, const Material& m,
                                               const std::vector<RowResidual>& rows, double lambda_um) {
  const std::map<double, Scan> scans = in_plane_scans(rows, lambda_um, RowClass::specular);
  if (scans.empty()) return std::nullopt;
  const ReferenceWeights w = m.weights_at(lambda_um);
  Plot p = log_brdf_plot("specular scans at " + shortest_text(lambda_um) + " um", kSignedThetaR);
  std::vector<Series> points;
  for (const auto& [source, scan] : scans) {
    const auto [lo, hi] = std::minmax_element(scan.receiver.begin(), scan.receiver.end());
    Series curve = scan_curve(m, w, source, *lo, *hi, scan.receiver);
    curve.colour = kBlack;
    if (p.series.empty()) curve.name = "model";
    p.series.push_back(curve);
    Series s;
    s.name = "measured, theta_i " + shortest_text(source) + " deg";
    s.marks = Marks::points;
    s.colour = static_cast<int>(points.size() % 6);  // the palette's colours before black and grey
    s.x = scan.receiver;
    s.y = scan.brdf;
    points.push_back(s);
  }
  p.series.insert(p.series.end(), points.begin(), points.end());
  const std::string name = "specular_" + shortest_text(lambda_um) + "um.svg";
  write_svg_plot(dir + "/" + name, p);
  return name;
}

std::vector<std::string> write_fixed_source_plots(const std::string& dir, const Material& m,
                                                  const std::vector<RowResidual>& rows, double lambda_um) {
  const ReferenceWeights w = m.weights_at(lambda_um);
  std::vector<std::string> names;
  for (const auto& [source, scan] : in_plane_scans(rows, lambda_um, RowClass::other)) {
    const auto [lo, hi] = std::minmax_element(scan.receiver.begin(), scan.receiver.end());
    Series curve = scan_curve(m, w, source, *lo, *hi, scan.receiver);
    curve.name = "model";
    Series measured;
    measured.name = "measured";
    measured.marks = Marks::points;
    measured.x = scan.receiver;
    measured.y = scan.brdf;
    Plot p = log_brdf_plot("fixed-source scan, theta_i " + shortest_text(source) + " deg, at " + shortest_text(lambda_um) + " um",
                           kSignedThetaR);
    p.series = {curve, measured};
    names.push_back("fixed_source_" + shortest_text(lambda_um) + "um_theta_i_" + shortest_text(source) + ".svg");
    write_svg_plot(dir + "/" + names.back(), p);
  }
  return names;
}

std::vector<std::string> write_fit_plots(const std::string& dir, const Material& m, const MaterialFit& fit) {
  std::vector<std::string> names;
  for (const ReferenceSummary& s : fit.references) {
    const double lambda = s.fit.params.wavelength_um;
    if (auto n = write_near_zero_bistatic_plot(dir, m, fit.residuals, lambda)) names.push_back(*n);
    if (auto n = write_specular_plot(dir, m, fit.residuals, lambda)) names.push_back(*n);
    for (std::string& n : write_fixed_source_plots(dir, m, fit.residuals, lambda)) names.push_back(std::move(n));
  }
  return names;
}

}  // namespace nefbm
