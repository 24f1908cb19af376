#include "reports/grazing_energy.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "text_format.h"

namespace nefbm {

namespace {

const GrazingPoint& at(const std::vector<GrazingPoint>& points, double theta) {
  const auto p = std::find_if(points.begin(), points.end(), [&](const GrazingPoint& g) { return g.theta == theta; });
  if (p == points.end()) throw std::logic_error(format("grazing figures lack %g deg", theta));
  return *p;
}

}  // namespace

const std::vector<double>& grazing_angles() {
  static const std::vector<double> a{80, 85, 87, 88, 89, 89.5, 89.9};
  return a;
}

std::vector<GrazingPoint> grazing_points(const Material& m, const ReferenceWeights& w, const BrdfTable& t) {
  std::vector<double> angles{0.0};
  angles.insert(angles.end(), grazing_angles().begin(), grazing_angles().end());
  std::vector<GrazingPoint> points;
  for (double th : angles) {
    const BrdfTerms a = m.albedo(w, Degrees(th));
    points.push_back({th, a.total(), a.first_surface, table_albedo(t, th)});
  }
  return points;
}

std::string grazing_point_sentence(const GrazingPoint& normal, const GrazingPoint& p, const std::string& resolution) {
  const std::string above = p.albedo > 1.0 ? format(", above 1 by %.3g", p.albedo - 1.0) : std::string();
  return format("At %g deg the model's albedo is %.4g, x%.3g its value at normal incidence%s (first-surface term "
                "%.4g): that is the model's own grazing gain; the %s table's is %.4g, %+.2f%% off the model: that is "
                "table error.",
                p.theta, p.albedo, p.albedo / normal.albedo, above.c_str(), p.first_surface, resolution.c_str(), p.table,
                100.0 * p.table_error());
}

std::string grazing_explanation(const std::vector<GrazingPoint>& points, const std::string& channel,
                                const std::string& resolution, double tolerance) {
  const GrazingPoint &a0 = at(points, 0), &a80 = at(points, 80), &a85 = at(points, 85), &a90 = at(points, 89.9);
  const std::string gain = format(
      "From 80 to 89.9 deg the model's own %s albedo goes from %.4g to %.4g (%.4g at normal incidence), its "
      "first-surface term from %.4g to %.4g: that rise is the model's grazing gain (eq. 10's 1/cos theta_i, spec "
      "section 5), not an error.",
      channel.c_str(), a80.albedo, a90.albedo, a0.albedo, a80.first_surface, a90.first_surface);
  const std::string off = format("The %s table's albedo is %+.1f%%, %+.1f%% and %+.1f%% off it at 80, 85 and 89.9 deg",
                                 resolution.c_str(), 100.0 * a80.table_error(), 100.0 * a85.table_error(),
                                 100.0 * a90.table_error());
  const double worst = std::max({std::abs(a80.table_error()), std::abs(a85.table_error()), std::abs(a90.table_error())});
  if (worst <= tolerance) return gain + " " + off + ": table error, small here.";
  return gain + " " + off + ": that is table error, for a glossy lobe its ridge near the mirror direction, narrower "
                            "in |dphi| the nearer the horizon, against the grid's spacing (docs/model.md, section 9).";
}

}  // namespace nefbm
